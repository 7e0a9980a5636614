"""What the viewer's tests share: a server in a thread, requests with urllib, the CLI."""

from __future__ import annotations

import contextlib
import json
import urllib.error
import urllib.request
from pathlib import Path

import pytest

from bitangent.cli import main
from bitangent.scenario import load
from bitangent.testing import benchmark_scene
from bitangent.viewer import make_server

ROOT = Path(__file__).resolve().parents[1]
CRATE = ROOT / "examples" / "crate.json"
CROSSING = ROOT / "examples" / "zara01_crossing.json"
SHOTS_KEY = pytest.StashKey[Path]()  # where the browser tests put their screenshots


@contextlib.contextmanager
def running_server(scenario_path=CRATE, **kwargs):
    server = make_server(load(scenario_path) if scenario_path else None, port=0, **kwargs)
    server.serve_in_thread()
    try:
        yield server
    finally:
        server.shutdown()
        server.server_close()


@contextlib.contextmanager
def time_limit(server, seconds: float):
    """The server's limit per request, for a while."""
    before, server.worker.limit_s = server.worker.limit_s, seconds
    try:
        yield
    finally:
        server.worker.limit_s = before


def slow_scene(polygons: int, **fields) -> dict:
    """A seeded scene of many polygons (`benchmark_scene`), as a scenario document."""
    box, shapes, start, goal = benchmark_scene(polygons, seed=3)
    return {**fields, "workspace": {"min": box[:2], "max": box[2:]},
            "robot": {"start": start, "goal": goal, "radius": 0.05},
            "obstacles": [{"polygon": p.tolist()} for p in shapes]}


def request(server, path, body=None, headers=None, data: bytes | None = None):
    """(status, parsed JSON or text) of one request; POST when a body or data is given."""
    if body is not None:
        data = json.dumps(body).encode()
    head = {"Content-Type": "application/json"} if data is not None else {}
    req = urllib.request.Request(server.url.rstrip("/") + path, data=data,
                                 headers={**head, **(headers or {})})
    try:
        with urllib.request.urlopen(req, timeout=30) as reply:
            status, raw, kind = reply.status, reply.read(), reply.headers.get_content_type()
    except urllib.error.HTTPError as e:
        status, raw, kind = e.code, e.read(), e.headers.get_content_type()
    return status, json.loads(raw) if kind == "application/json" else raw.decode()


def cli(*args, capsys) -> tuple[int, str, str]:
    code = main([str(a) for a in args])
    out = capsys.readouterr()
    return code, out.out, out.err
