"""A seeded random sample of mutants, run by mutmut, scored with a Wilson 95 % interval.

    python benchmarks/mutation_sample.py "bitangent.geometry.hull.*" --size 150 --seed 1
    python benchmarks/mutation_sample.py "bitangent.geometry.hull.*" --size 150 --seed 1 --report

Lists every generated mutant (the keys of mutants/**/*.py.meta, written by any `mutmut run`)
whose name matches the glob, draws `--size` of them with `random.Random(seed)` from the sorted
names, runs `nice -n 19 mutmut run --max-children N NAMES...` on them (with `--report`, only
reads the results), and prints killed / checked, the Wilson 95 % interval of the killed share
(`scipy.stats.binomtest(...).proportion_ci`) and every sampled survivor. Scoring is
mutation_scores.py's: timeouts count as killed, "no tests" as survived. `--names` prints the
sample and stops; `--resume` runs only the sampled mutants with no result yet (the others'
results stand: right only if neither the code nor the selection changed since they were run).
The test selection is `[tool.mutmut]`'s (pyproject.toml): set it to the group's tests first
(docs/testing.md).
"""

from __future__ import annotations

import argparse
import fnmatch
import json
import os
import random
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
KILLED = {"killed", "timeout", "segfault", "caught by type check"}
SURVIVED = {"survived", "no tests"}


def exit_codes(root: Path = ROOT) -> dict:
    """{mutant name: mutmut's exit code, or None if not checked} over every mutant generated
    under root/mutants/ (mutation_stages.py passes a stage's own folder)."""
    out = {}
    for meta in sorted((root / "mutants").rglob("*.py.meta")):
        for _ in range(20):  # a running mutmut rewrites the file now and then
            try:
                out.update(json.loads(meta.read_text())["exit_code_by_key"])
                break
            except ValueError:
                time.sleep(0.5)
        else:
            raise SystemExit(f"{meta} stays unreadable")
    return out


def wilson(killed: int, checked: int):
    """The Wilson 95 % interval of the killed share (scipy's)."""
    from scipy.stats import binomtest

    return binomtest(killed, checked).proportion_ci(0.95, method="wilson")


def draw(names, size: int, seed: int) -> list[str]:
    names = sorted(names)
    return sorted(random.Random(seed).sample(names, min(size, len(names))))


def report(sample, codes) -> int:
    from mutmut.stats import status_by_exit_code

    status = {n: status_by_exit_code[codes.get(n)] for n in sample}
    killed = sum(s in KILLED for s in status.values())
    survivors = sorted(n for n, s in status.items() if s in SURVIVED)
    checked = killed + len(survivors)
    print(f"sample {len(sample)}: killed {killed}, survived {len(survivors)}, "
          f"unchecked {len(sample) - checked}")
    if checked:
        ci = wilson(killed, checked)
        print(f"killed share {killed / checked:.3f}, Wilson 95 % [{ci.low:.3f}, {ci.high:.3f}]")
    for n in survivors:
        print(f"  {status[n]}: {n}")
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("glob", help='mutant names to sample from, e.g. "bitangent.study.stats.*"')
    ap.add_argument("--size", type=int, default=150)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--children", type=int, default=int(os.environ.get("MUTMUT_CHILDREN", 2)))
    ap.add_argument("--report", action="store_true", help="read the results, do not run")
    ap.add_argument("--names", action="store_true", help="print the sample and stop")
    ap.add_argument("--resume", action="store_true", help="run only the unchecked ones")
    args = ap.parse_args(argv)
    codes = exit_codes()
    if not codes:
        print("no mutants/: run benchmarks/mutation.sh once to generate them", file=sys.stderr)
        return 1
    sample = draw([n for n in codes if fnmatch.fnmatchcase(n, args.glob)], args.size, args.seed)
    if not sample:
        print(f"no mutant matches {args.glob!r}", file=sys.stderr)
        return 1
    if args.names:
        print("\n".join(sample))
        return 0
    todo = [n for n in sample if codes[n] is None] if args.resume else sample
    if not args.report and todo:
        subprocess.run(["nice", "-n", "19", "mutmut", "run", "--max-children",
                        str(args.children), *todo], cwd=ROOT, check=False)
        codes = exit_codes()
    return report(sample, codes)


if __name__ == "__main__":
    raise SystemExit(main())
