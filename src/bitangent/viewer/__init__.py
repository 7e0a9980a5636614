"""The viewer in the browser: a local server with a JSON API over the planners and the run,
and a page (vanilla JS drawing SVG) that plans as one drags; or the same page written as one
self-contained HTML file with the plans and the run embedded (docs/viewer.md)."""

from .server import MAX_BODY_BYTES, ViewerServer, make_server
from .standalone import write_html

__all__ = ["make_server", "ViewerServer", "MAX_BODY_BYTES", "write_html"]
