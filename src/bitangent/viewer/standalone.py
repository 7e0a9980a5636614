"""`bitangent view`: the viewer as one HTML file, needing no server; the plans for the
scenario's own start and goal, with every planner, and its run are computed here and
embedded."""

from __future__ import annotations

import os

from ..errors import OutputError
from ..planners import PLANNERS
from ..scenario import Scenario
from . import api
from .page import standalone_page

__all__ = ["write_html", "precomputed"]


def precomputed(scenario: Scenario, planner: str = "pst", policy: str = "delay") -> dict:
    """{scene, plans, run, planner}: what the file's page shows without a server."""
    scene = api.scene(scenario)
    body = {"scenario": scene["scenario"], "planners": sorted(PLANNERS)}
    plans = api.plan(body, api.Prepared())["results"]
    run = api.simulate_run({**body, "planner": planner, "policy": policy})
    return {"scene": scene, "plans": plans, "run": run, "planner": planner}


def write_html(scenario: Scenario, out: str | os.PathLike, planner: str = "pst",
               policy: str = "delay") -> str:
    """Write the self-contained viewer of `scenario` to `out` (.html); returns the path."""
    out = os.fspath(out)
    if not out.lower().endswith((".html", ".htm")):
        raise OutputError(f"--html {out}: expected a .html file")
    parent = os.path.dirname(os.path.abspath(out))
    if not os.path.isdir(parent):
        raise OutputError(f"--html {out}: its folder {parent} does not exist")
    page = standalone_page(precomputed(scenario, planner, policy))
    try:
        with open(out, "w", encoding="utf-8") as f:
            f.write(page)
    except OSError as e:
        raise OutputError(f"--html {out}: cannot write it ({e.strerror or e})") from None
    return out
