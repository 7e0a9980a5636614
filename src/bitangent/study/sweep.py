"""The sweep's summary: the study's numbers per grid point (config `grid`), per static count.

The rest of summary.json pools every grid point; this section keeps them apart. A point's
seeds share their random draws with every other point's (seed i draws from the same
streams), so points differ by their scene values, not by luck of the draw alone.
"""

from __future__ import annotations

import numpy as np

from .intervals import cell_rng
from .invariants import groups_by

__all__ = ["grid_summary"]


def grid_summary(rows, cfg, paired, tol: float) -> list[dict]:
    """[{point, index, n_static, scenes, static_success, arrived, vct_minus_pst}] for each
    grid point and static count ([] without a grid). `paired` is stats.paired (passed in,
    not imported: stats imports this module)."""
    if not cfg.grid:
        return []
    points, first = cfg.grid_points, cfg.policies[0]
    out = []
    once = [r for r in rows if r["variant"] == "default" and r["policy"] == first]
    for (index, ns), group in groups_by(once, ("grid_point", "n_static")).items():
        by_planner = groups_by(group, ("planner",))
        lengths = {p: {(r["seed"], r["n_dynamic"]): r["path_length"] for r in g}
                   for (p,), g in by_planner.items()}
        both = [k for k in lengths.get("pst", {}) if k in lengths.get("vct", {})
                and lengths["pst"][k] is not None and lengths["vct"][k] is not None]
        label = f"grid/{index}/{ns}"
        diff = (paired([lengths["vct"][k] for k in both], [lengths["pst"][k] for k in both],
                       cell_rng(cfg.base_seed, label), cfg.bootstrap, tol)
                if both else {"n": 0})
        out.append({
            "index": index, "point": points[index], "n_static": ns,
            "scenes": len({(r["seed"], r["n_dynamic"]) for r in group}),
            "static_success": {p: float(np.mean([r["path_length"] is not None for r in g]))
                               for (p,), g in by_planner.items()},
            f"arrived_{first}": {p: float(np.mean([r["dynamic_status"] == "arrived"
                                                    for r in g]))
                                 for (p,), g in by_planner.items()},
            "vct_minus_pst": diff})
    return out
