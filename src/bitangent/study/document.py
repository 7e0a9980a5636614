"""docs/study.md, generated from the committed runs under docs/study/<run>/ (each with its
summary.json, config.yaml, commit and timing.json) and nothing else:

    python -m bitangent.study.document docs/study docs/study.md

Every number it prints is read from those files (tests/test_study_document.py checks it);
what it says of each of the paper's claims is decided by `claims.verdict`, per design.
"""

from __future__ import annotations

import argparse
import os
import sys

from .document_extra import (ci_text, load_rrtstar, load_run, rrtstar_section, summary_of,
                             sweep_section, timing_sentences)

from .document_claims import claims_section
from .document_shapes import SHAPE_RUNS, people_shapes

__all__ = ["load_runs", "render_document", "write_document", "RUNS"]

# run folder -> what it is; the order is the document's
RUNS = {
    "default-200": "the default study, nested (PST model hull_cut)",
    "nested": "nested design (PST model hull_cut)",
    "independent": "independent scenes per cell (PST model hull_cut)",
    "hull": "nested, PST on the spec's mitre hull (model hull), delay policy",
    "literal": "nested, `--paper-literal`",
    "noise1": "nested, observation noise (px, per observation)",
    "noise3": "nested, observation noise (px, per observation)",
    "bounce": "nested, people bounce off the border",
    "sweep": "the large sweep: a grid of robot radius and people speed, up to 16 obstacles",
    **SHAPE_RUNS,
}
def load_runs(folder) -> dict:
    """{run name: {"summary", "config", "commit", "timing"}} for each run folder present."""
    runs = {name: load_run(os.path.join(folder, name)) for name in RUNS}
    return {name: run for name, run in runs.items() if run is not None}


def _pct(x) -> str:
    return f"{100 * x:.1f} %"


def _runs_table(runs) -> list[str]:
    out = ["| run | what | seeds | rows | wall time | CPU (user + sys) | commit |",
           "|" + "---|" * 7]
    for name, run in runs.items():
        t, noise = run["timing"], run["config"].get("scene", {}).get("obs_noise_px")
        what = RUNS[name] + (f": {noise:.0f}" if noise else "")
        out.append(f"| `{name}` | {what} | {run['config']['seeds']} | {t['rows']} | "
                   f"{t['wall_s']:.0f} s | "
                   f"{t['cpu_s']:.0f} s | `{run['commit']}` |")
    return out


def _length_rows(name, run) -> list[str]:
    """PST vs VCT path length (VCT − PST, px) per static count, one people count."""
    s, out = run["summary"], []
    fewest = min(run["config"]["n_dynamic"])
    for p in s["paired_vct_minus_pst"]:
        if (p["metric"], p["subset"], p["variant"], p["n_dynamic"]) != (
                "path_length", "all", "default", fewest) or p["policy"] != run["config"]["policies"][0]:
            continue
        model = s.get("reading", {}).get("pst_model") or "hull_cut"  # older runs: the default
        if not p["n"]:
            out.append(f"| `{name}` | {model} | {p['n_static']} | 0 | – | – | – |")
            continue
        out.append(f"| `{name}` | {model} | {p['n_static']} | {p['n']} | {p['mean_diff']:+.2f} "
                   f"{ci_text(p['ci95'])} | {p['wilcoxon_p']:.2g} | {_pct(p['pst_better'])} / "
                   f"{_pct(p['equal'])} / {_pct(p['pst_worse'])} |")
    return out


def _length_at_most_static(run):
    """The paired length entry at the most static obstacles and the fewest people."""
    cfg = run["config"]
    for p in run["summary"]["paired_vct_minus_pst"]:
        if (p["metric"], p["subset"], p["variant"], p["policy"], p["n_static"], p["n_dynamic"]) == (
                "path_length", "all", "default", cfg["policies"][0], max(cfg["n_static"]),
                min(cfg["n_dynamic"])):
            return p
    return None


def _summary_lines(runs, folder) -> list[str]:
    out = ["**In short.**", *timing_sentences(runs, folder)]
    for name, model in (("default-200", "hull_cut"), ("hull", "hull")):
        p = _length_at_most_static(runs[name]) if name in runs else None
        if p and p["n"]:
            out.append(f"- PST model `{model}`, {p['n_static']} static obstacles: VCT is longer "
                       f"than PST by {p['mean_diff']:.2f} px on average {ci_text(p['ci95'])}, PST "
                       f"shorter in {_pct(p['pst_better'])} of {p['n']} scenes and longer in "
                       f"{_pct(p['pst_worse'])} (p = {p['wilcoxon_p']:.2g}).")
    if "literal" in runs:
        out.append("- `--paper-literal`: the tree planners plan only where the straight "
                   "start-goal line is free, and there PST and VCT agree (section 1): the "
                   "paper as printed cannot tell them apart.")
    return out + [""]


def _literal_sentence(run) -> str:
    """What the paper as printed plans: success per static count, and whether any solved
    scene needed to turn (its straight start-goal segment blocked)."""
    s, cfg = run["summary"], run["config"]
    first = (min(cfg["n_dynamic"]), cfg["policies"][0])
    rates = [f"{c['planner']} {_pct(c['static_success'])} with {c['n_static']} static"
             for c in s["cells"] if (c["n_dynamic"], c["policy"]) == first
             and c["variant"] == "default" and c["planner"] in ("pst", "vct")]
    turned = sum(p["n"] for p in s["paired_vct_minus_pst"] if p["subset"] == "direct_blocked"
                 and p["metric"] == "path_length" and (p["n_dynamic"], p["policy"]) == first)
    return ("Under `--paper-literal` the tree planners find a path in " + ", ".join(rates) +
            f"; solved scenes whose straight start-goal segment is blocked: {turned}. The "
            "printed rule plans only where no turn is needed: from an obstacle's corner the "
            "infinite-line blocking test always meets that obstacle's own circle, so no "
            "tangent point can be left. Where it does plan, PST and VCT return the same "
            "straight path, so the paper as printed cannot tell the two apart.")


def _headline(runs) -> list[str]:
    out = ["## 1. PST against VCT: path length, under each PST model", "",
           "VCT − PST in px, paired by scene (positive: PST shorter); 95 % bootstrap CI; "
           "Wilcoxon signed-rank p. `hull_cut` is PST's inflated hull cut by VCT's 64-gon "
           "(so PST's obstacle is inside VCT's by construction); `hull` is the spec's mitre "
           "hull alone; `--paper-literal` is the paper as printed.", "",
           "| run | PST model | static | n | VCT − PST [95 % CI] | p | PST shorter / equal / longer |",
           "|" + "---|" * 7]
    for name in ("default-200", "hull", "literal", "independent"):
        if name in runs:
            out += _length_rows(name, runs[name])
    if "hull" in runs:
        invariants = runs["hull"]["summary"]["invariants"]
        vct = invariants["unbounded_not_shorter_than_optimum"]
        pst = invariants["tree_not_shorter_than_optimum"]
        out += ["", f"Under `hull` a VCT path is shorter than the exact planner's on the same "
                f"hull model in {vct['violations']} of {vct['checked']} rows, a PST path in "
                f"{pst['violations']} of {pst['checked']}. The mitre hull's sharp corners reach "
                "beyond VCT's 64-gon, so the hull-model optimum is no lower bound for VCT "
                "(whose paths still keep the robot's radius from every polygon), and the "
                "study asserts it for PST alone there: \"no heuristic beats the exact "
                "planner\" holds under `hull_cut`, and under `hull` for PST only. Under "
                "`hull_cut` PST's obstacle lies inside VCT's by construction, which is where "
                "the near-100 % PST-shorter share comes from; under `hull` PST is still "
                "shorter on average, but not in every scene."]
    if "literal" in runs:
        out += ["", _literal_sentence(runs["literal"])]
    return out + [""]


def _times(runs) -> list[str]:
    out = ["Time of arrival (steps, delay policy), VCT − PST paired over scenes where both "
           "arrive; the gap split into the part from the longer walk and the part from a "
           "different start delay.", "",
           "| run | static | people | n | VCT − PST [95 % CI] | p | from length / from delay |",
           "|" + "---|" * 7]
    for name in ("default-200", "hull"):
        for p in summary_of(runs, name, "paired_vct_minus_pst", []):
            if (p["metric"], p["subset"], p["variant"], p["policy"]) == (
                    "T_arr_steps", "all", "default", "delay") and p["n"]:
                out.append(f"| `{name}` | {p['n_static']} | {p['n_dynamic']} | {p['n']} | "
                           f"{p['mean_diff']:+.2f} {ci_text(p['ci95'])} | {p['wilcoxon_p']:.2g} | "
                           f"{p['length_part']:.2f} / {p['delay_part']:.2f} |")
    return out + [""]


def _cpu(runs) -> list[str]:
    out = ["## 3. CPU time of static planning, paired", "",
           "Each planner's CPU time minus PST's on the same scenes (ms), bootstrap CI, "
           "Wilcoxon p, median ratio. CPU times come from a shared machine and vary run to "
           "run; the sign and the ratio are what carries over.", "",
           "| run | static | planner | n | mean ms (PST) | other − PST [95 % CI] | p | "
           "median ratio | slower in |", "|" + "---|" * 9]
    for name in ("nested", "independent"):
        for c in summary_of(runs, name, "cpu_paired", []):
            out.append(f"| `{name}` | {c['n_static']} | {c['planner']} | {c['n']} | "
                       f"{c['mean_ms']:.2f} ({c['baseline_mean_ms']:.2f}) | "
                       f"{c['mean_diff_ms']:+.2f} {ci_text(c['ci95'])} | {c['wilcoxon_p']:.2g} | "
                       f"{c['median_ratio']:.2f} | {_pct(c['share_slower'])} |")
    return out + [""]


def _collisions(runs) -> list[str]:
    out = ["## 4. Collisions when people are predicted inexactly", "",
           "The policies time the path on the prediction; the exact check verifies the run "
           "on the true motion. Collision rate over every cell, Wilson 95 % interval.", "",
           "| run | planner | policy | collided | rate [95 % CI] |", "|" + "---|" * 5]
    for name in ("nested", "noise1", "noise3", "bounce"):
        for c in summary_of(runs, name, "collisions_by_policy", []):
            if c["planner"] == "visibility":
                continue
            out.append(f"| `{name}` | {c['planner']} | {c['policy']} | {c['k']} / {c['n']} | "
                       f"{_pct(c['rate'])} {ci_text([100 * w for w in c['wilson95']], 1)} |")
    return out + ["", *_collision_sentences(runs), ""]


def _collision_sentences(runs) -> list[str]:
    """How many arrived runs of the exact policies collided, per run (the invariant's count);
    the table counts every run, also those with no safe start delay within the cap (D8: run
    with the best delay found and the collision reported)."""
    out = ["The table counts every run, also those where no start delay within the cap is "
           "safe (those are run with the best delay found and their collision reported). "
           "Arrived runs of `delay` and `wait` that collided:"]
    for name in ("nested", "noise1", "noise3", "bounce"):
        inv = summary_of(runs, name, "invariants", {})
        if "no_collision_when_arrived" in inv:
            c = inv["no_collision_when_arrived"]
            out.append(f"- `{name}`: {c['violations']} of {c['checked']}.")
    return out + ["", "So the exact check's zero holds for the people the robot predicts; where "
                  "the prediction is wrong the true motion decides, and these counts measure "
                  "it. A person's velocity is the difference of two observations one step "
                  "apart, so noise on each becomes a velocity error carried over the whole "
                  "run: even the smaller noise voids the prediction, and then no timing policy "
                  "is safer than another. A bounce voids it only after the bounce, which the "
                  "exact policies often avoid by passing first; the paper's single-instant "
                  "rule collides about as often as with exact prediction."]


def _invariants(runs) -> list[str]:
    out = ["## 5. Invariants of each run", "", "| run | invariant | violations / checked |",
           "|" + "---|" * 3]
    for name, run in runs.items():
        for inv in run["summary"]["invariants"].values():
            out.append(f"| `{name}` | {inv['name']} | {inv['violations']} / {inv['checked']} |")
    return out + [""]


def render_document(folder) -> str:
    runs = load_runs(folder)
    head = ["<!-- generated by `python -m bitangent.study.document docs/study docs/study.md` "
            "from the runs under docs/study/; do not edit -->", "",
            "# The study: PST against VCT, with people", "",
            "The paper's experiment (its section IV) on seeded random scenes. Each run below is "
            "committed under `docs/study/<run>/` (summary.json, config.yaml, the source commit, "
            "timing.json); this page is generated from them alone. Rerun one with "
            "`bitangent experiment --config docs/study/<run>/config.yaml --out DIR`. Units: "
            "px and robot steps.", "", *_runs_table(runs), "",
            "Wall times are on this shared 2-core machine, run under `nice` beside other "
            "work (each run's timing.json says how), so they are upper bounds.", "",
            "**On a cluster.** Start a scheduler (`dask scheduler`, `dask-scheduler` in older "
            "releases; it listens on port 8786) and a worker on each machine (`dask worker "
            "tcp://HOST:8786 --nthreads 1 --nworkers N`, each with the same bitangent: `pip "
            "install 'bitangent[dask]'`), then `bitangent experiment --config "
            "docs/study/sweep/config.yaml --executor dask --scheduler tcp://HOST:8786 --out "
            "DIR`. Without `--scheduler` a LocalCluster of `--jobs` workers is started. Each "
            "task is a chunk of at most 8 seeds; the rows equal the local executor's (a test "
            "on a LocalCluster of 2 workers); an interrupted run resumes from its `--out` "
            "folder without recomputing the rows it wrote; the progress bar (stderr) shows on "
            "a terminal, `--quiet` turns it off.", ""]
    body = (_summary_lines(runs, folder) + _headline(runs) + _times(runs) + claims_section(runs)
            + _cpu(runs) + _collisions(runs) + _invariants(runs) + sweep_section(runs)
            + rrtstar_section(load_rrtstar(folder)) + people_shapes(runs))
    tail = ["## Not run here", "",
            "`local_wait` (spec A25) is "
            "subsumed by the `wait` policy, whose rows are in every run above "
            "(docs/method.md says why). The exact-arc VCT (`arcs=exact`) is compared with the "
            "64-gon VCT in docs/method.md (`benchmarks/vct_arcs.py`).", ""]
    return "\n".join(head + body + tail)


def write_document(folder, path) -> str:
    """Write the page of the runs under `folder` to `path`; a folder holding none of them
    is refused (a typo wrote a page of empty tables over docs/study.md)."""
    if not load_runs(folder):
        raise FileNotFoundError(f"{folder}: no study run in it (one folder per run: "
                                f"{', '.join(list(RUNS)[:3])}, ...)")
    text = render_document(folder)
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)
    return path


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bitangent.study.document",
                                 description="the study's page from its committed runs")
    ap.add_argument("folder", nargs="?", default="docs/study", help="default docs/study")
    ap.add_argument("out", nargs="?", default="docs/study.md", help="default docs/study.md")
    args = ap.parse_args(argv)
    try:
        print(write_document(args.folder, args.out))
    except OSError as e:
        print(f"document: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":  # pragma: no cover - the command line above
    sys.exit(main())
