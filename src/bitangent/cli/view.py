"""`bitangent serve` and `bitangent view`: the viewer in the browser (bitangent.viewer)."""

from __future__ import annotations

import sys

from ..scenario import load
from ..viewer import make_server, write_html

__all__ = ["cmd_serve", "cmd_view"]


def cmd_serve(args) -> int:
    scenario = load(args.scenario) if args.scenario else None
    server = make_server(scenario, host=args.host, port=args.port, quiet=not args.verbose,
                         time_limit_s=args.time_limit)
    if args.host not in ("127.0.0.1", "localhost", "::1"):
        print(f"bitangent: warning: listening on {args.host}, beyond this machine; the page "
              f"answers only requests addressed to {args.host} or loopback", file=sys.stderr)
    print(f"bitangent viewer: {server.url}  (Ctrl-C stops it)", flush=True)
    try:
        server.serve_forever()
    finally:
        server.server_close()
    return 0


def cmd_view(args) -> int:
    out = write_html(load(args.scenario), args.html, planner=args.planner)
    print(f"viewer: {out}")
    return 0
