"""The local server: the page, its assets, and the JSON API, on the standard library.

`http.server.ThreadingHTTPServer` is enough for one person's browser on loopback, and adds
no dependency (docs/viewer.md says why). What a server on a developer's machine must still
guard against: another site in the same browser (a page may send requests to 127.0.0.1, and
DNS rebinding can give it a name that resolves there), so a request whose Host is not this
server's, or whose Origin is another site's, is refused (403); a body too large to be a
scenario (413); and a scene too slow to plan: the API computes in a worker process with a
deadline (`worker`), and a request past it gets 503 and a message. The API answers JSON only,
to JSON requests only.
"""

from __future__ import annotations

import json
import sys
import threading
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from urllib.parse import urlsplit

from ..errors import BitangentError
from . import api
from .page import asset, index_page
from .worker import DEFAULT_LIMIT_S, TooSlow, Worker

__all__ = ["ViewerServer", "make_server", "MAX_BODY_BYTES"]

MAX_BODY_BYTES = 4 * 1024 * 1024  # a scenario the page sends, or a file dropped on it
LOOPBACK_NAMES = ("127.0.0.1", "localhost", "[::1]")

_ROUTES = {f"/api/{name}": name for name in ("plan", "simulate", "load", "scene")}

_SECURITY_HEADERS = {
    "X-Content-Type-Options": "nosniff",
    "Content-Security-Policy": "default-src 'self'; img-src 'self' data:; "
                               "frame-ancestors 'none'; form-action 'none'",
    "Referrer-Policy": "no-referrer",
    "Cache-Control": "no-store",
}


class ViewerServer(ThreadingHTTPServer):
    daemon_threads = True

    def __init__(self, host: str, port: int, initial: dict | None, max_body: int,
                 quiet: bool = True, time_limit_s: float = DEFAULT_LIMIT_S):
        self.worker = None  # a socket that cannot be had is closed before there is one
        super().__init__((host, port), _Handler)
        self.initial, self.max_body, self.quiet = initial, max_body, quiet
        self.worker = Worker(time_limit_s)
        bound = self.server_address[1]
        names = set(LOOPBACK_NAMES) | {host if ":" not in host else f"[{host}]"}
        self.hosts = {f"{name}:{bound}" for name in names}
        self.origins = {f"http://{h}" for h in self.hosts}

    @property
    def url(self) -> str:
        host, port = self.server_address[:2]
        return f"http://{'127.0.0.1' if host in ('0.0.0.0', '') else host}:{port}/"

    def server_close(self) -> None:
        super().server_close()
        if self.worker is not None:
            self.worker.close()

    def serve_in_thread(self) -> threading.Thread:
        thread = threading.Thread(target=self.serve_forever, daemon=True)
        thread.start()
        return thread


def make_server(scenario=None, host: str = "127.0.0.1", port: int = 0,
                max_body: int = MAX_BODY_BYTES, quiet: bool = True,
                time_limit_s: float = DEFAULT_LIMIT_S) -> ViewerServer:
    """A server for `scenario` (or an empty page), on loopback unless told otherwise; port 0
    takes a free one (`server.url` says which). A request may compute `time_limit_s`
    seconds."""
    initial = api.scene(scenario) if scenario is not None else None
    try:
        return ViewerServer(host, port, initial, max_body, quiet, time_limit_s)
    except (OSError, OverflowError) as e:  # taken, not ours to take, or not a port
        raise BitangentError(f"cannot listen on {host}:{port} "
                             f"({getattr(e, 'strerror', None) or e})") from None


class _Handler(BaseHTTPRequestHandler):
    server: ViewerServer
    timeout = 30  # seconds a client may take to send its request
    server_version = "bitangent-viewer"

    def log_message(self, format, *args):  # noqa: A002 (the base class's name)
        if not self.server.quiet:
            sys.stderr.write(f"{self.address_string()} {format % args}\n")

    def _send(self, status: int, body: bytes, content_type: str) -> None:
        self.send_response(status)
        self.send_header("Content-Type", content_type)
        self.send_header("Content-Length", str(len(body)))
        for key, value in _SECURITY_HEADERS.items():
            self.send_header(key, value)
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(body)

    def _json(self, status: int, payload: dict) -> None:
        self._send(status, json.dumps(payload).encode(), "application/json")

    def _refuse(self, status: HTTPStatus, message: str) -> None:
        self._json(status, {"error": message})

    def _foreign(self) -> str | None:
        """Why this request is not from this server's own page, or None."""
        host = self.headers.get("Host", "")
        if host not in self.server.hosts:
            return f"Host {host!r} is not this server"
        origin = self.headers.get("Origin")
        if origin is not None and origin not in self.server.origins:
            return f"Origin {origin!r} is not this server"
        return None

    def do_GET(self):
        if (why := self._foreign()) is not None:
            return self._refuse(HTTPStatus.FORBIDDEN, why)
        path = urlsplit(self.path).path
        if path == "/":
            return self._send(200, index_page().encode(),
                              "text/html; charset=utf-8")
        if path == "/api/initial":
            return self._json(200, {"scene": self.server.initial})
        found = asset(path.removeprefix("/static/")) if path.startswith("/static/") else None
        if found is None:
            return self._refuse(HTTPStatus.NOT_FOUND, f"no such page: {path}")
        return self._send(200, *found)

    do_HEAD = do_GET

    def do_POST(self):
        if (why := self._foreign()) is not None:
            return self._refuse(HTTPStatus.FORBIDDEN, why)
        route = _ROUTES.get(urlsplit(self.path).path)
        if route is None:
            return self._refuse(HTTPStatus.NOT_FOUND, f"no such API: {self.path}")
        body = self._body()
        if body is None:
            return
        try:
            self._json(200, self.server.worker.call(route, body))
        except TooSlow as e:
            self._json(HTTPStatus.SERVICE_UNAVAILABLE, {"error": api.error_line(str(e))})
        except BitangentError as e:
            self._json(HTTPStatus.BAD_REQUEST, {"error": api.error_line(str(e))})
        except Exception as e:  # a bug: the page says so, the server lives on
            self._json(HTTPStatus.INTERNAL_SERVER_ERROR,
                       {"error": f"bitangent: error: internal error ({type(e).__name__}: "
                                 f"{e}); please report it with the scenario"})

    def _body(self) -> dict | None:
        """The request's JSON object, or None after refusing it."""
        self.close_connection = True  # an unread body must not be read as the next request
        if self.headers.get_content_type() != "application/json":
            self._refuse(HTTPStatus.UNSUPPORTED_MEDIA_TYPE, "send application/json")
            return None
        try:
            size = int(self.headers.get("Content-Length", ""))
        except ValueError:
            self._refuse(HTTPStatus.LENGTH_REQUIRED, "Content-Length is required")
            return None
        if size > self.server.max_body or size < 0:
            self._refuse(HTTPStatus.REQUEST_ENTITY_TOO_LARGE,
                         f"a body of {size} bytes is over the {self.server.max_body}-byte "
                         f"limit")
            return None
        try:
            body = json.loads(self.rfile.read(size))
        except (ValueError, UnicodeDecodeError) as e:
            self._refuse(HTTPStatus.BAD_REQUEST, f"the body is not JSON: {e}")
            return None
        if not isinstance(body, dict):
            self._refuse(HTTPStatus.BAD_REQUEST, "the body must be a JSON object")
            return None
        self.close_connection = False
        return body
