"""Per-module mutation scores from mutmut's results in mutants/ (run benchmarks/mutation.sh first).

score = killed / (killed + survived), where timeouts (and segfaults) count as killed. Mutants
that no selected test reaches ("no tests") are counted as survivors in the score and also shown
apart; "not checked" mutants (a run stopped early) are left out and shown, so a partial run says
it is partial.
"""

from __future__ import annotations

import json
import sys
from collections import Counter
from pathlib import Path

from mutmut.stats import status_by_exit_code


def main() -> int:
    root = Path(__file__).resolve().parent.parent / "mutants"
    metas = sorted(root.rglob("*.py.meta"))
    if not metas:
        print("no mutants/ results: run benchmarks/mutation.sh first", file=sys.stderr)
        return 1
    print(f"{'module':40} {'killed':>6} {'timeout':>7} {'surv':>5} {'notest':>6} "
          f"{'unchk':>5} {'score':>6}")
    for meta in metas:
        try:
            codes = json.loads(meta.read_text())["exit_code_by_key"]
        except ValueError:  # being rewritten by a running mutmut
            print(f"{meta.name}: unreadable now, try again")
            continue
        if not codes:
            continue
        c = Counter(status_by_exit_code[code] for code in codes.values())
        killed = c["killed"] + c["timeout"] + c["segfault"] + c["caught by type check"]
        survived = c["survived"] + c["no tests"]
        checked = killed + survived
        score = f"{100 * killed / checked:5.1f}%" if checked else "   -"
        name = str(meta.relative_to(root / "src"))[: -len(".py.meta")].replace("/", ".")
        print(f"{name:40} {c['killed']:6} {c['timeout']:7} {c['survived']:5} {c['no tests']:6} "
              f"{c['not checked']:5} {score:>6}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
