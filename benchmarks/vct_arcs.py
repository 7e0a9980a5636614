"""VCT with exact arcs (arcs=exact, spec §5.4) against the 64-gon VCT, on the default study's
scenes (base seed 20210001, 200 seeds, 2 and 4 static obstacles):

    python benchmarks/vct_arcs.py --seeds 200 --out docs/vct_arcs.json

For each scene: both lengths, their ratio, whether the exact path was had (or why the
n-gon path was kept), and the exact path checked by the collision oracle. The scenes are
the study's (`scene_for`), so the seed is the study's.
"""

from __future__ import annotations

import argparse
import json
import statistics

import bitangent
from bitangent.study import ExperimentConfig, scene_for
from bitangent.testing import path_violations


def compare(seeds: int, n_static=(2, 4)) -> dict:
    cfg = ExperimentConfig(seeds=seeds)
    rows = []
    for seed in range(seeds):
        study = scene_for(seed, cfg)
        for ns in n_static:
            scene = study.scenario(ns, 0)
            ngon = bitangent.plan(scene, "vct")
            arcs = bitangent.plan(scene, "vct", arcs="exact")
            if not ngon.path:
                rows.append({"seed": seed, "n_static": ns, "status": ngon.status.value})
                continue
            ws = scene.workspace
            unsafe = path_violations(arcs.path, (*ws.min, *ws.max),
                                     [o.polygon for o in scene.obstacles], scene.robot.radius)
            rows.append({"seed": seed, "n_static": ns, "status": arcs.status.value,
                         "ngon": ngon.length, "exact": arcs.info["arc_length"],
                         "kept_polygon": arcs.info.get("arcs_kept_polygon"),
                         "unsafe": bool(unsafe)})
    done = [r for r in rows if r.get("exact") is not None]
    saving = [r["ngon"] - r["exact"] for r in done]
    rel = [r["exact"] / r["ngon"] - 1 for r in done]
    return {"base_seed": cfg.base_seed, "seeds": seeds, "n_static": list(n_static),
            "scenes": len(rows), "solved": len([r for r in rows if "ngon" in r]),
            "exact": len(done), "kept_polygon": sum(bool(r.get("kept_polygon")) for r in rows),
            "unsafe": sum(bool(r.get("unsafe")) for r in rows),
            "longer_than_ngon": sum(s < -1e-9 for s in saving),
            "saving_px": {"mean": statistics.fmean(saving), "max": max(saving),
                          "median": statistics.median(saving)},
            "relative": {"mean": statistics.fmean(rel), "min": min(rel), "max": max(rel)},
            "rows": rows}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=200)
    ap.add_argument("--out", help="write the comparison as JSON here")
    args = ap.parse_args()
    result = compare(args.seeds)
    brief = {k: v for k, v in result.items() if k != "rows"}
    print(json.dumps(brief, indent=1))
    if args.out:
        with open(args.out, "w", encoding="utf-8") as f:
            json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
