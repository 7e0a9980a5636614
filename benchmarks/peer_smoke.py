"""Quick cross-check of the peers on a few random scenes (not the main driver).

    python benchmarks/peer_smoke.py --sizes 2 16 64 --seeds 0 1 2 --ompl-time 0.5

Prints one line per (scene, peer): prepare/query seconds, path length, whether the
collision oracle (``bitangent.testing.path_violations``) accepts the path, and for the exact
peers the relative difference to the best exact length of that scene.  Exits non-zero if
the exact peers disagree by more than ``--rtol`` or return an invalid path.
"""

from __future__ import annotations

import argparse
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from peers import EXACT_PEERS, PEER_MODULES, available_peers, peer_import_error, run_peer  # noqa: E402

from bitangent.testing import benchmark_scene, path_violations  # noqa: E402


def parse_args(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[2, 16, 64])
    parser.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    parser.add_argument("--peers", nargs="+", default=list(PEER_MODULES))
    parser.add_argument("--ompl-time", type=float, default=0.5, help="RRT*/PRM* budget in seconds")
    parser.add_argument("--rtol", type=float, default=1e-9)
    parser.add_argument("--repeats", type=int, default=1, help="keep the fastest of R runs (exact peers)")
    return parser.parse_args(argv)


def report_unavailable(names):
    usable = available_peers()
    for name in names:
        if name not in usable:
            print(f"SKIP {name}: {peer_import_error(name)}")
    return [n for n in names if n in usable]


def fastest_of(repeats, name, *scene, **kw):
    """Min over repeats of prepare and query separately: the least-disturbed run
    on a shared 2-core machine.  OMPL runs a fixed budget, so once is enough."""
    runs = [run_peer(name, *scene, **kw) for _ in range(1 if name.startswith("ompl") else repeats)]
    best = runs[0]
    best.prepare_s = min(r.prepare_s for r in runs)
    best.query_s = min(r.query_s for r in runs)
    return best


def run_scene(n, seed, names, ompl_time, rtol, repeats):
    box, holes, start, goal = benchmark_scene(n, seed)
    results = [fastest_of(repeats, name, box, holes, start, goal, time_limit=ompl_time, seed=seed) for name in names]
    exact = [r.length for r in results if r.name in EXACT_PEERS and r.error is None]
    best = min(exact, default=math.inf)
    failures = []
    for r in results:
        problems = path_violations(r.path, box, holes) if r.path else ["no path"]
        rel = (r.length - best) / best if math.isfinite(best) and math.isfinite(r.length) else math.nan
        print(
            f"N={n:<4d} seed={seed} {r.name:<20s} prepare={r.prepare_s * 1e3:9.2f} ms "
            f"query={r.query_s * 1e3:9.2f} ms length={r.length:.12f} rel={rel:+.2e} "
            f"valid={not problems} {r.error or ''}"
        )
        if r.name in EXACT_PEERS and (r.error or problems or not abs(rel) <= rtol):
            failures.append(f"N={n} seed={seed} {r.name}: error={r.error} problems={problems} rel={rel}")
    return failures


def main(argv=None) -> int:
    args = parse_args(argv)
    names = report_unavailable(args.peers)
    failures = []
    for n in args.sizes:
        for seed in args.seeds:
            failures += run_scene(n, seed, names, args.ompl_time, args.rtol, args.repeats)
    for line in failures:
        print("FAIL", line)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
