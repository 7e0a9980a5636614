"""A seeded random sample of one layer's mutants, run by mutmut and scored (docs/testing.md).

    python benchmarks/mutation_stages.py planners             # generate, sample, run, report
    python benchmarks/mutation_stages.py motion_run --sub 60  # a seeded 60 of the 160 a group
    python benchmarks/mutation_stages.py planners --report    # the report again, no run
    python benchmarks/mutation_stages.py planners --survivors  # re-run the sample's survivors

Each stage (a few layers sharing their tests) runs in its own directory, .mutation/<stage>/:
symlinks to src/, tests/ and examples/, and the repository's pyproject.toml with [tool.mutmut]
replaced by the stage's modules and tests. So each stage keeps its results apart, and the
committed [tool.mutmut] is left as it is. The sample is `random.Random(seed).sample` of the
sorted names of each group's mutants; the score is killed / (killed + survived + no tests),
timeouts counting as killed, with a Wilson 95 % interval (scipy.stats.binomtest).
"""

from __future__ import annotations

import argparse
import json
import os
import random
import re
import subprocess
import sys
from collections import Counter
from pathlib import Path

from mutation_sample import KILLED, SURVIVED, draw, exit_codes, wilson

ROOT = Path(__file__).resolve().parent.parent
SEED = 20261218
_NOT_SUBPROCESS = ["-k", "not subprocess and not exits_1"]  # a subprocess runs unmutated code
STAGES = {
    "motion_run": {
        "groups": {"motion": ["clearance", "delay", "schedule", "wait"],
                   "run": ["verify", "simulation", "result"]},
        "tests": ["tests/test_dynamics.py", "tests/test_schedule.py", "tests/test_simulate.py",
                  "tests/test_one_run_path.py", "tests/test_reported_outcomes.py",
                  "tests/test_values_check_themselves.py", "tests/test_mutants_motion.py",
                  "tests/test_mutants.py::"
                  "test_static_clearance_through_an_obstacle_is_minus_its_depth",
                  "tests/test_mutants.py::"
                  "test_static_clearance_touching_is_zero_depth_and_outside_is_the_distance",
                  "src/bitangent/motion/clearance.py", "src/bitangent/motion/delay.py",
                  "src/bitangent/run/simulation.py", *_NOT_SUBPROCESS],
    },
    "planners": {
        "groups": {"planners": ["tangent_tree", "tree_search", "visibility", "options"]},
        "tests": ["tests/test_tree.py", "tests/test_visibility.py", "tests/test_vct.py",
                  "tests/test_freespace.py", "tests/test_failure_reasons.py",
                  "tests/test_mutants_planners.py", "src/bitangent/planners/options.py"],
    },
}


def stage_dir(stage: str) -> Path:
    """.mutation/<stage>/, made (or refreshed) from the repository."""
    spec, out = STAGES[stage], ROOT / ".mutation" / stage
    out.mkdir(parents=True, exist_ok=True)
    for name in ("src", "tests", "examples", "README.md"):
        link = out / name
        if not link.exists():
            link.symlink_to(ROOT / name)
    modules = [f"src/bitangent/{g}/{m}.py" for g, ms in spec["groups"].items() for m in ms]
    section = "\n".join([
        "[tool.mutmut]", 'source_paths = ["src/bitangent"]',
        f"only_mutate = {json.dumps(modules)}",
        'also_copy = ["examples/", "README.md"]',
        f"pytest_add_cli_args_test_selection = {json.dumps(spec['tests'])}",
        'pytest_add_cli_args = ["-p", "no:cacheprovider", "--hypothesis-seed=0"]',
        "use_git_change_detection = false",
        # the clean run only re-checks that the selected tests pass unmutated, which costs a
        # whole run of them under load; run them once by pytest instead (docs/testing.md)
        'pytest_add_cli_args_clean_run = ["-W", "ignore::pytest.PytestAssertRewriteWarning",'
        ' "--collect-only"]', ""])
    text = (ROOT / "pyproject.toml").read_text()
    text = re.sub(r"^\[tool\.mutmut\]\n(?:(?!\[).*\n)*", section, text, flags=re.M)
    if (out / "pyproject.toml").exists() and (out / "pyproject.toml").read_text() == text:
        return out
    (out / "pyproject.toml").write_text(text)
    return out


def mutmut(stage: str, *args: str) -> int:
    """mutmut in the stage's directory, niced, two workers (MUTMUT_CHILDREN overrides)."""
    cmd = ["nice", "-n", "19", str(Path(sys.executable).with_name("mutmut")), "run",
           "--max-children", os.environ.get("MUTMUT_CHILDREN", "2"), *args]
    return subprocess.call(cmd, cwd=stage_dir(stage))


def generate(stage: str) -> None:
    """Write the stage's mutants (no tests run): mutmut's own first step of `mutmut run`."""
    code = ("import os, mutmut.__main__ as m\n"
            "m.set_mutant_under_test('mutant_generation'); m.config()\n"
            "os.makedirs(m.get_mutants_dir(), exist_ok=True)\n"
            "m.copy_src_dir(); m.copy_also_copy_files(); m.setup_source_paths()\n"
            "m.store_lines_covered_by_tests(); m.create_mutants(2)\n")
    subprocess.run(["nice", "-n", "19", sys.executable, "-c", code], cwd=stage_dir(stage),
                   check=True, stdout=subprocess.DEVNULL)


def verdicts(stage: str) -> dict[str, int | None]:
    """Every mutant of the stage -> mutmut's exit code (None: not checked). mutmut forgets
    the verdicts of a function's mutants once a test of it changes; only tests are added
    here, which cannot revive a killed mutant, so a verdict it forgot is kept from the last
    look, in .mutation/<stage>/verdicts.json."""
    out = exit_codes(stage_dir(stage))
    kept = stage_dir(stage) / "verdicts.json"
    last = json.loads(kept.read_text()) if kept.exists() else {}
    out = {k: last.get(k) if v is None else v for k, v in out.items()}
    kept.write_text(json.dumps(out, indent=0, sort_keys=True))
    return out


def sample(stage: str, n: int, seed: int) -> dict[str, list[str]]:
    """Per group, n names drawn without replacement from the sorted names of its mutants;
    kept in benchmarks/mutation_samples/, so a later change of the code (which renames or
    drops mutants) does not change the sample that was measured."""
    path = ROOT / "benchmarks" / "mutation_samples" / f"{stage}-seed{seed}-n{n}.txt"
    if path.exists():
        kept = path.read_text().split()
        return {g: [k for k in kept if k.startswith(f"bitangent.{g}.")]
                for g in STAGES[stage]["groups"]}
    names = sorted(verdicts(stage))
    picked = {g: draw(mine, n, seed) for g in STAGES[stage]["groups"]
              for mine in [[k for k in names if k.startswith(f"bitangent.{g}.")]]}
    path.parent.mkdir(exist_ok=True)
    path.write_text("".join(f"{k}\n" for names in picked.values() for k in names))
    return picked


def status(code: int | None | str) -> str:
    from mutmut.stats import status_by_exit_code

    return code if code == "removed" else status_by_exit_code[code]


LEFT = ("survived", "no tests", "suspicious")


def report(stage: str, picked: dict[str, list[str]], file=sys.stdout) -> None:
    """A markdown table of the sample's verdicts, then its survivors. A sampled mutant whose
    code is gone since (dead code deleted) is "removed" and left out of the score."""
    codes = verdicts(stage)
    print("| group | mutants | sampled | killed | survived | no tests | unchecked | removed "
          "| score | Wilson 95 % |\n|---|---|---|---|---|---|---|---|---|---|", file=file)
    left = []
    for group, names in picked.items():
        c = Counter(status(codes.get(k, "removed")) for k in names)
        killed = sum(c[s] for s in KILLED)
        checked = killed + sum(c[s] for s in SURVIVED)
        total = sum(k.startswith(f"bitangent.{group}.") for k in codes)
        cell = "- | -"
        if checked:
            ci = wilson(killed, checked)
            cell = f"{100 * killed / checked:.1f} % | {100 * ci.low:.1f}-{100 * ci.high:.1f} %"
        print(f"| {group} | {total} | {len(names)} | {killed} | {c['survived']} | "
              f"{c['no tests']} | {c['not checked']} | {c['removed']} | {cell} |", file=file)
        left += [f"{k}: {status(codes[k])}" for k in names if status(codes.get(k)) in LEFT]
    print("\nsurvivors in the sample:" if left else "\nno survivors in the sample", file=file)
    for line in left:
        print("   ", line, file=file)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("stage", choices=STAGES)
    ap.add_argument("--n", type=int, default=160, help="mutants sampled per group")
    ap.add_argument("--seed", type=int, default=SEED)
    ap.add_argument("--sub", type=int, help="measure a seeded random subset of this many of "
                    "each group's sample (still a uniform sample of the group's mutants)")
    ap.add_argument("--report", action="store_true", help="only print the sample's scores")
    ap.add_argument("--survivors", action="store_true", help="re-run the sample's survivors")
    args = ap.parse_args()
    if not (stage_dir(args.stage) / "mutants").exists():
        generate(args.stage)
    picked = sample(args.stage, args.n, args.seed)
    if args.sub:
        picked = {g: sorted(random.Random(args.seed).sample(ks, min(args.sub, len(ks))))
                  for g, ks in picked.items()}
    codes = verdicts(args.stage)
    wanted = LEFT if args.survivors else ("not checked",)  # a rerun resumes where it stopped
    names = [k for ks in picked.values() for k in ks
             if k in codes and status(codes[k]) in wanted]
    if not args.report and names:
        mutmut(args.stage, *names)
    report(args.stage, picked)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
