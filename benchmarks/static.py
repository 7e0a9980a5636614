"""Static-planner benchmark: bitangent's planners against the peers, on the same scenes.

    python benchmarks/static.py                      # N = 2 .. 512, every peer installed
    python benchmarks/static.py --n 16 64 --repeats 3 --out results/bench

For each N and seed it builds one scene (bitangent.testing.benchmark_scene), runs every
planner on it, times preparation and one query separately (medians over repetitions), checks
each path with the independent collision oracle (bitangent.testing), and compares its
length with the exact optimum. It prints a table with the ratios ours/peer, writes a CSV and
a log-log plot of one-shot time against N with each planner's fitted growth exponent.
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

from peers import (EXACT_PEERS, PEER_MODULES, available_peers, peer_import_error,  # noqa: E402
                   run_peer)

import bitangent  # noqa: E402
from bitangent.testing import (benchmark_scene, make_scenario, path_violations,  # noqa: E402
                               polyline_length)

OURS = ("visibility", "pst", "vct")
DEFAULT_N = (2, 4, 8, 16, 32, 64, 128, 256, 512)


def scenario_of(box, holes, start, goal) -> bitangent.Scenario:
    """A benchmark scene as a point robot's Scenario."""
    return make_scenario([{"id": f"h{i}", "polygon": h} for i, h in enumerate(holes)],
                         start, goal, lo=box[:2], hi=box[2:])


def run_ours(name, scenario, repeats):
    """Median preparation and query wall time of one of our planners, and its path."""
    planner = bitangent.get_planner(name)
    prep, query, result = [], [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        prepared = planner.prepare(scenario)
        t1 = time.perf_counter()
        result = prepared.query(scenario.robot.start, scenario.robot.goal)
        t2 = time.perf_counter()
        prep.append(t1 - t0), query.append(t2 - t1)
    return statistics.median(prep), statistics.median(query), list(result.path)


def run_peer_median(name, scene, repeats, ompl_time):
    runs = [run_peer(name, *scene, time_limit=ompl_time, seed=1) for _ in range(repeats)]
    ok = [r for r in runs if r.error is None] or runs
    return (statistics.median(r.prepare_s for r in ok), statistics.median(r.query_s for r in ok),
            ok[0].path, ok[0].error)


def bench_scene(n, seed, peers, args):
    scene = benchmark_scene(n, seed)
    scenario = scenario_of(*scene)
    rows = []
    for name in OURS:
        prep, query, path = run_ours(name, scenario, args.repeats)
        rows.append(dict(planner=name, ours=True, prepare_s=prep, query_s=query, path=path))
    for name in peers:
        big = n >= args.peer_repeat_limit
        prep, query, path, error = run_peer_median(name, scene, 1 if big else args.repeats,
                                                   args.ompl_time)
        rows.append(dict(planner=name, ours=False, prepare_s=prep, query_s=query, path=path,
                         error=error))
    optimum = next(polyline_length(r["path"]) for r in rows if r["planner"] == "visibility")
    exact_peer = [polyline_length(r["path"]) for r in rows
                  if r["planner"] in EXACT_PEERS and r["path"]]
    for r in rows:
        r.update(n=n, seed=seed, vertices=sum(len(h) for h in scene[1]),
                 total_s=r["prepare_s"] + r["query_s"], length=polyline_length(r["path"]),
                 valid=bool(r["path"]) and not path_violations(r["path"], scene[0], scene[1]))
        r["ratio_to_optimum"] = r["length"] / optimum
        r["exact_agrees"] = all(abs(x / optimum - 1) <= 1e-9 for x in exact_peer)
    return rows


def fitted_exponent(points):
    """Least-squares slope of log(time) against log(N) over N >= 16."""
    pts = [(math.log(n), math.log(t)) for n, t in points if n >= 16 and t > 0]
    if len(pts) < 2:
        return float("nan")
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    sxx = sum((x - mx) ** 2 for x, _ in pts)
    return sum((x - mx) * (y - my) for x, y in pts) / sxx


def summarise(rows, peers):
    """Per N: the medians over seeds of each planner, and ours/peer ratios."""
    by = {}
    for r in rows:
        by.setdefault((r["n"], r["planner"]), []).append(r)
    table = []
    for n in sorted({r["n"] for r in rows}):
        entry = {"n": n}
        for (m, name), rs in by.items():
            if m == n:
                entry[name] = {k: statistics.median(x[k] for x in rs)
                               for k in ("prepare_s", "query_s", "total_s", "ratio_to_optimum")}
                entry[name]["valid"] = all(x["valid"] for x in rs)
                entry[name]["vertices"] = rs[0]["vertices"]
        table.append(entry)
    return table


def print_table(table, peers):
    ours = table[0]["visibility"]
    exact = [p for p in peers if p in EXACT_PEERS]
    print(f"\n{'N':>4} {'verts':>6} {'planner':<20} {'prepare ms':>11} {'query ms':>10} "
          f"{'total ms':>10} {'len/opt':>10} valid")
    for e in table:
        for name in (*OURS, *peers):
            if name in e:
                s = e[name]
                print(f"{e['n']:>4} {s['vertices']:>6} {name:<20} {s['prepare_s'] * 1e3:>11.2f} "
                      f"{s['query_s'] * 1e3:>10.2f} {s['total_s'] * 1e3:>10.2f} "
                      f"{s['ratio_to_optimum']:>10.6f} {s['valid']}")
    if not exact:
        return
    print("\nspeed-up of visibility (ours) = peer time / our time; 'query' on prepared maps")
    print(f"{'N':>4} " + " ".join(f"{p + ' one-shot':>30} {p + ' query':>26}" for p in exact))
    for e in table:
        ours = e["visibility"]
        cells = []
        for p in exact:
            if p in e:
                cells.append(f"{e[p]['total_s'] / ours['total_s']:>30.1f} "
                             f"{e[p]['query_s'] / ours['query_s']:>26.2f}")
        print(f"{e['n']:>4} " + " ".join(cells))


def markdown_tables(table, peers) -> str:
    """The one-shot and prepared-query tables of docs/performance.md."""
    exact = [p for p in peers if p in EXACT_PEERS]

    def ms(e, name, key):
        if name not in e:
            return "-"
        v = e[name][key] * 1e3
        return f"{v:,.0f}" if v >= 100 else (f"{v:.1f}" if v >= 10 else f"{v:.2f}")

    lines = ["| N | vertices | " + " | ".join(f"`{n}`" for n in OURS) + " | "
             + " | ".join(exact) + " | ours / fastest exact peer |",
             "|" + "---|" * (3 + len(OURS) + len(exact))]
    for e in table:
        fastest = min(e[p]["total_s"] for p in exact if p in e) if exact else float("nan")
        lines.append(f"| {e['n']} | {e['visibility']['vertices']:,} | "
                     + " | ".join(ms(e, n, "total_s") for n in (*OURS, *exact))
                     + f" | {fastest / e['visibility']['total_s']:.1f}x |")
    lines += ["", "| N | `visibility` | " + " | ".join(exact) + " | fastest peer / ours |",
              "|" + "---|" * (3 + len(exact))]
    for e in table:
        if e["n"] < 16:
            continue
        fastest = min(e[p]["query_s"] for p in exact if p in e) if exact else float("nan")
        lines.append(f"| {e['n']} | " + " | ".join(ms(e, n, "query_s")
                                                 for n in ("visibility", *exact))
                     + f" | {fastest / e['visibility']['query_s']:.2f} |")
    return "\n".join(lines)


def write_csv(rows, path):
    keys = ["n", "seed", "vertices", "planner", "ours", "prepare_s", "query_s", "total_s",
            "length", "ratio_to_optimum", "valid", "exact_agrees"]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, keys, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)


def plot(table, planners, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 5.5))
    for name in planners:
        pts = [(e["n"], e[name]["total_s"]) for e in table if name in e]
        if pts:
            k = fitted_exponent(pts)
            label = f"bitangent {name}" if name in OURS else name
            ax.loglog(*zip(*pts), "o-" if name in OURS else "s--", label=f"{label} (N^{k:.2f})")
    ax.set_xlabel("number of polygons N")
    ax.set_ylabel("one-shot time: preparation + one query (s)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def read_csv(path) -> list[dict]:
    """Rows of a CSV written by `write_csv`, typed again (to re-plot a finished run)."""
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            rows.append({**r, "n": int(r["n"]), "seed": int(r["seed"]),
                         "vertices": int(r["vertices"]), "valid": r["valid"] == "True",
                         **{k: float(r[k]) for k in ("prepare_s", "query_s", "total_s",
                                                     "length", "ratio_to_optimum")}})
    return rows


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, nargs="+", default=list(DEFAULT_N))
    ap.add_argument("--seeds", type=int, default=1, help="scenes per N (seeds 0..k-1)")
    ap.add_argument("--repeats", type=int, default=5, help="timing repetitions (median)")
    ap.add_argument("--peer-repeat-limit", type=int, default=64,
                    help="from this N on, peers run once (their preparation takes seconds)")
    ap.add_argument("--peers", nargs="*", default=None, choices=sorted(PEER_MODULES),
                    help="default: every installed peer")
    ap.add_argument("--ompl-time", type=float, default=0.5, help="OMPL time budget (s)")
    ap.add_argument("--out", default="results/benchmark")
    ap.add_argument("--replot", metavar="CSV", help="only redraw the table and plot of a run")
    args = ap.parse_args(argv)
    if args.replot:
        os.makedirs(args.out, exist_ok=True)
        rows = read_csv(args.replot)
        names = list(dict.fromkeys(r["planner"] for r in rows))
        peers = [p for p in names if p not in OURS]
        table = summarise(rows, peers)
        print_table(table, peers)
        print("\n" + markdown_tables(table, peers))
        plot(table, names, os.path.join(args.out, "static.png"))
        return 0
    peers = args.peers if args.peers is not None else available_peers()
    missing = [f"{name} ({peer_import_error(name)})" for name in peers
               if peer_import_error(name)]
    if missing:  # asked for by name: a row of nan would say nothing
        print(f"static.py: error: --peers asks for peers that cannot run: "
              f"{'; '.join(missing)}", file=sys.stderr)
        return 2
    if not peers:
        print("static.py: warning: no peer is installed (pip install -e '.[bench]'): only "
              "our planners run, and no ratio is printed", file=sys.stderr)
    for name in sorted(set(EXACT_PEERS) | {"ompl_rrtstar", "ompl_prmstar"}):
        if name not in peers and peer_import_error(name):
            print(f"skipping {name}: {peer_import_error(name)}")
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for n in args.n:
        for seed in range(args.seeds):
            rows += bench_scene(n, seed, peers, args)
            print(f"N={n} seed={seed} done", flush=True)
    table = summarise(rows, peers)
    print_table(table, peers)
    write_csv(rows, os.path.join(args.out, "static.csv"))
    plot(table, (*OURS, *peers), os.path.join(args.out, "static.png"))
    print("\ngrowth exponents (one-shot time ~ N^k, fitted over N >= 16):")
    for name in (*OURS, *peers):
        print(f"  {name:<20} k = {fitted_exponent([(e['n'], e[name]['total_s']) for e in table if name in e]):.2f}")
    bad = [r for r in rows if r["path"] and not r["valid"]]
    disagree = [r for r in rows if not r["exact_agrees"]]
    print(f"\nCSV {os.path.join(args.out, 'static.csv')}, plot {os.path.join(args.out, 'static.png')}")
    print(f"invalid paths: {len(bad)}; scenes where an exact peer disagrees with ours: "
          f"{len({(r['n'], r['seed']) for r in disagree})}")
    return 1 if bad or disagree else 0


if __name__ == "__main__":
    sys.exit(main())
