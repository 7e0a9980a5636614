"""The API's work in a worker process with a deadline, so no scene can hang the server.

PST and VCT have budgets of their own; the exact planner (and an online run, which calls it
every step) has none. So every request the API computes goes to one worker process, which
keeps the prepared maps; a request not answered within `limit_s` seconds gets its worker
killed (the only way to stop a computation in Python) and a `TooSlow` error, and the next
request starts a fresh worker. Requests take turns: the page sends one at a time anyway.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
from multiprocessing.connection import Connection

from ..errors import BitangentError

__all__ = ["Worker", "TooSlow", "DEFAULT_LIMIT_S", "serve"]

DEFAULT_LIMIT_S = 10.0  # seconds a request may compute; `bitangent serve --time-limit`

# A plain subprocess, not multiprocessing: its spawn re-runs the caller's main script (a
# script without `if __name__ == "__main__"` would start servers without end), and fork is
# unsafe in a threaded server. Messages are JSON, framed by multiprocessing's Connection.
_COMMAND = "from bitangent.viewer.worker import serve; serve()"


class TooSlow(BitangentError):
    """A request took longer than the server's limit and was stopped."""


class Worker:
    """One worker process answering API routes; `call` waits at most `limit_s` seconds."""

    def __init__(self, limit_s: float = DEFAULT_LIMIT_S):
        self.limit_s = limit_s
        self._lock = threading.Lock()
        self._start()  # it imports while the server starts; that time is not counted

    def _start(self) -> None:
        env = {**os.environ, "PYTHONPATH": os.pathsep.join(p for p in sys.path if p)}
        self._process = subprocess.Popen([sys.executable, "-c", _COMMAND], env=env,
                                         stdin=subprocess.PIPE, stdout=subprocess.PIPE)
        self._to = Connection(os.dup(self._process.stdin.fileno()), readable=False)
        self._from = Connection(os.dup(self._process.stdout.fileno()), writable=False)
        self._process.stdin.close()
        self._process.stdout.close()
        self._ready = False

    def _stop(self) -> None:
        self._process.kill()
        self._process.wait()
        self._to.close()
        self._from.close()

    @property
    def pid(self) -> int:
        return self._process.pid

    def call(self, route: str, body: dict) -> dict:
        """The route's reply, or the BitangentError it raised, or TooSlow."""
        with self._lock:
            if self._process.poll() is not None:  # it died (a crash): start another
                self._stop()
                self._start()
            if not self._ready:
                self._ready = self._from.recv_bytes() == b"ready"
            self._to.send_bytes(json.dumps([route, body]).encode())
            if not self._from.poll(self.limit_s):
                self._stop()
                self._start()
                raise TooSlow(f"the server stopped this request after its limit of "
                              f"{self.limit_s:g} s (the exact planner has no budget of its "
                              f"own); try a smaller scene, PST or VCT with a time budget, or "
                              f"`bitangent serve --time-limit`")
            kind, payload = json.loads(self._from.recv_bytes())
        if kind == "refused":
            raise BitangentError(payload)
        if kind == "bug":
            raise RuntimeError(payload)
        return payload

    def close(self) -> None:
        with self._lock:
            self._stop()


def serve() -> None:
    """The worker's loop, in its own process: [route, body] in, [kind, reply] out."""
    replies = Connection(os.dup(1), readable=False)
    os.dup2(2, 1)  # a stray print must not break the messages
    requests = Connection(os.dup(0), writable=False)
    from . import api  # the planners are imported here, once

    prepared = api.Prepared()
    routes = {"plan": lambda body: api.plan(body, prepared), "simulate": api.simulate_run,
              "load": api.load_text, "scene": api.scene_of}
    replies.send_bytes(b"ready")
    while True:
        try:
            route, body = json.loads(requests.recv_bytes())
        except EOFError:  # the server closed
            return
        try:
            reply = ["ok", routes[route](body)]
        except BitangentError as e:
            reply = ["refused", str(e)]
        except Exception as e:  # a bug: the server says so and serves on
            reply = ["bug", f"{type(e).__name__}: {e}"]
        replies.send_bytes(json.dumps(reply).encode())
