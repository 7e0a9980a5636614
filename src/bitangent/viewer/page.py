"""The page: one HTML file, its script and its style, shipped as package data; served as
three files, or written as one self-contained file with the data embedded."""

from __future__ import annotations

import json
from importlib.resources import files

__all__ = ["asset", "index_page", "standalone_page"]

_SCRIPTS = ("draw.js", "replay.js", "sketch.js", "viewer.js")  # in this order: each uses the one before
_ASSETS = {**{name: "text/javascript; charset=utf-8" for name in _SCRIPTS},
           "viewer.css": "text/css; charset=utf-8"}


def _text(name: str) -> str:
    return (files(__package__) / "static" / name).read_text(encoding="utf-8")


def asset(name: str) -> tuple[bytes, str] | None:
    """(bytes, content type) of one of the page's files, or None: nothing else is served."""
    if name not in _ASSETS:
        return None
    return _text(name).encode(), _ASSETS[name]


def _page(style: str, script: str, data: str = "") -> str:
    return (_text("index.html").replace("<!--STYLE-->", style)
            .replace("<!--DATA-->", data).replace("<!--SCRIPT-->", script))


def index_page() -> str:
    """The served page: its data comes from the API (the policy allows no inline script)."""
    scripts = "\n".join(f'<script src="/static/{name}" defer></script>' for name in _SCRIPTS)
    return _page('<link rel="stylesheet" href="/static/viewer.css">', scripts)


def _embedded(data: dict) -> str:
    """JSON safe inside <script>: no '<', so no '</script>' (and ASCII only, so no line
    separator either)."""
    text = json.dumps(data, ensure_ascii=True).replace("<", "\\u003c")
    return f'<script type="application/json" id="bitangent-data">{text}</script>'


def standalone_page(data: dict) -> str:
    """One file: the style and script inlined, `data` (the scene, the plans, the run)
    embedded; it needs no server."""
    scripts = "\n".join(f"<script>\n{_text(name)}</script>" for name in _SCRIPTS)
    return _page(f"<style>\n{_text('viewer.css')}</style>", scripts, _embedded(data))
