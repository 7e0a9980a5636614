"""The API's work in a worker process with a deadline, so no scene can hang the server.

PST and VCT have budgets of their own; the exact planner (and an online run, which calls it
every step) has none. So every request the API computes goes to one worker process, which
keeps the prepared maps; a request not answered within `limit_s` seconds gets its worker
killed (the only way to stop a computation in Python) and a `TooSlow` error, and the next
request starts a fresh worker. Requests take turns: the page sends one at a time anyway.
"""

from __future__ import annotations

import multiprocessing
import threading

from ..errors import BitangentError

__all__ = ["Worker", "TooSlow", "DEFAULT_LIMIT_S"]

DEFAULT_LIMIT_S = 10.0  # seconds a request may compute; `bitangent serve --time-limit`


class TooSlow(BitangentError):
    """A request took longer than the server's limit and was stopped."""


class Worker:
    """One worker process answering API routes; `call` waits at most `limit_s` seconds."""

    def __init__(self, limit_s: float = DEFAULT_LIMIT_S):
        self.limit_s = limit_s
        self._lock = threading.Lock()
        self._process = self._conn = None
        self._ready = False
        self._start()  # it imports while the server starts; that time is not counted

    def _start(self) -> None:
        context = multiprocessing.get_context("spawn")  # no fork of a threaded server
        self._conn, child = context.Pipe()
        self._process = context.Process(target=_serve, args=(child,), daemon=True,
                                        name="bitangent-viewer-worker")
        self._process.start()
        child.close()
        self._ready = False

    def _stop(self) -> None:
        self._process.kill()
        self._process.join()
        self._conn.close()

    @property
    def pid(self) -> int:
        return self._process.pid

    def call(self, route: str, body: dict) -> dict:
        """The route's reply, or the BitangentError it raised, or TooSlow."""
        with self._lock:
            if not self._process.is_alive():
                self._stop()
                self._start()
            if not self._ready:
                self._ready = self._conn.recv() == "ready"
            self._conn.send((route, body))
            if not self._conn.poll(self.limit_s):
                self._stop()
                self._start()
                raise TooSlow(f"the server stopped this request after its limit of "
                              f"{self.limit_s:g} s (the exact planner has no budget of its "
                              f"own); try a smaller scene, PST or VCT with a time budget, or "
                              f"`bitangent serve --time-limit`")
            kind, payload = self._conn.recv()
        if kind == "refused":
            raise BitangentError(payload)
        if kind == "bug":
            raise RuntimeError(payload)
        return payload

    def close(self) -> None:
        with self._lock:
            self._stop()


def _serve(conn) -> None:
    """The worker's loop: (route, body) in, (kind, reply or message) out."""
    from . import api  # in the worker: the planners are imported here, once

    prepared = api.Prepared()
    routes = {"plan": lambda body: api.plan(body, prepared), "simulate": api.simulate_run,
              "load": api.load_text, "scene": api.scene_of}
    conn.send("ready")
    while True:
        try:
            route, body = conn.recv()
        except EOFError:  # the server closed
            return
        try:
            conn.send(("ok", routes[route](body)))
        except BitangentError as e:
            conn.send(("refused", str(e)))
        except Exception as e:  # a bug: the server says so and serves on
            conn.send(("bug", f"{type(e).__name__}: {e}"))
