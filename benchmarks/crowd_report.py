"""benchmarks/crowds.py's tables: each method's success, collisions, time and planning over
its runs (one row a run, as `crowds._runs` makes them), and our time against the others'."""

from __future__ import annotations

import statistics

import numpy as np

IN_VIEW = 20  # people predicted at a step: the planning target's crowd (issue 11)
WALL_TOL = 1e-6  # metres: a run whose disc overlaps a wall by more has hit it (the exact
#                  planner's paths touch its grown outline to about 1e-11 m)


def crowded_planning(rows, most: int = IN_VIEW) -> str:
    """Each online method's planning ms per step (median / p95) over the steps at which it
    predicted at least `most` people, pooled over its runs."""
    lines = []
    for method in dict.fromkeys(r["method"] for r in rows if r.get("_in_view")):
        steps = [(m, n) for r in rows if r["method"] == method
                 for m, n in zip(r["_ms"], r["_in_view"])]
        ms = [m for m, n in steps if n >= most]
        figures = (f"{np.median(ms):.2f} / {np.percentile(ms, 95):.2f} ms (median / p95)"
                   if ms else "no such step")
        lines.append(f"{method}: planning with {most} or more people in view: {figures} "
                     f"over {len(ms)} of {len(steps)} steps")
    return "\n".join(lines)


def table(rows) -> str:
    head = ("| method | runs | success | collided (runs) | caused (runs) | suffered (runs) | "
            "walls hit (runs) | time to goal median / p90 s | path m | personal space s | "
            "planning ms median / p95 |")
    lines = [head, "|" + "---|" * 11]
    for method in dict.fromkeys(r["method"] for r in rows):
        mine = [r for r in rows if r["method"] == method]
        ok = [r for r in mine if succeeded(r)]
        times = [r["time_to_goal"] for r in mine if r["arrived"]]
        ms = [m for r in mine for m in r["_ms"]]
        pct = lambda xs, q: f"{np.percentile(xs, q):.1f}" if xs else "-"  # noqa: E731
        lines.append(
            f"| {method} | {len(mine)} | {100 * len(ok) / len(mine):.0f} % | "
            f"{sum(r['caused_collisions'] + r['suffered_collisions'] > 0 for r in mine)} | "
            f"{sum(r['caused_collisions'] > 0 for r in mine)} | "
            f"{sum(r['suffered_collisions'] > 0 for r in mine)} | "
            f"{sum(map(hit_wall, mine))} | {pct(times, 50)} / {pct(times, 90)} | "
            f"{statistics.median(r['path_length'] for r in mine):.1f} | "
            f"{statistics.mean(r['personal_space_time'] for r in mine):.2f} | "
            f"{np.median(ms):.2f} / {np.percentile(ms, 95):.2f} |")
    return "\n".join(lines)


def pair_of(r) -> tuple:
    """Which pair a row ran: a short recording's pairs share their t0 (rows read back from a
    CSV, without start and goal, go by scene and t0)."""
    return r["scene"], r["t0"], str(r.get("start")), str(r.get("goal"))


def succeeded(r) -> bool:
    """Arrived, touching no person and no wall."""
    return (r["arrived"] and not r["caused_collisions"] and not r["suffered_collisions"]
            and not hit_wall(r))


def hit_wall(r) -> bool:
    return r["min_static_clearance"] < -WALL_TOL


def against_peers(rows, ours: str = "online-smooth") -> str:
    """Each method's success with its Wilson 95 % interval, and our median time to goal
    against each other method's: over all arrived runs (the table's medians), and paired
    over the runs both succeeded in (the same pairs, so a peer's fast collided runs do not
    count)."""
    from scipy.stats import binomtest
    lines, by = [], {}
    for r in rows:
        by.setdefault(pair_of(r), {})[r["method"]] = r
    for method in dict.fromkeys(r["method"] for r in rows):
        mine = [r for r in rows if r["method"] == method]
        k = sum(map(succeeded, mine))
        ci = binomtest(k, len(mine)).proportion_ci(method="wilson")
        line = (f"{method}: success {k}/{len(mine)} = {100 * k / len(mine):.1f} % "
                f"[{100 * ci.low:.1f}, {100 * ci.high:.1f}]")
        both = [(d[ours]["time_to_goal"], d[method]["time_to_goal"]) for d in by.values()
                if ours in d and method in d and succeeded(d[ours]) and succeeded(d[method])]
        arrived = [r["time_to_goal"] for r in mine if r["arrived"]]
        own = [r["time_to_goal"] for r in rows if r["method"] == ours and r["arrived"]]
        if method != ours and both and arrived and own:
            a = np.array(both)
            line += (f"; {ours} time to goal / its: medians {np.median(own) / np.median(arrived):.2f}"
                     f", paired median {np.median(a[:, 0] / a[:, 1]):.2f} over the {len(a)} "
                     f"pairs both succeeded in")
        lines.append(line)
    return "\n".join(lines)
