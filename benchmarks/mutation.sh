#!/usr/bin/env bash
# Mutation testing of the core and reporting modules listed in [tool.mutmut] (pyproject.toml).
# Resumable: a second run continues where the first stopped. Survivors: `mutmut results`,
# then `mutmut show NAME`. Scores per module: benchmarks/mutation_scores.py.
set -euo pipefail
cd "$(dirname "$0")/.."
mutmut run --max-children "${MUTMUT_CHILDREN:-2}" "$@"
