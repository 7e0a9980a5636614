#!/usr/bin/env bash
# Mutation testing of the core and reporting modules listed in [tool.mutmut] (pyproject.toml).
# Resumable: a second run continues where the first stopped. Pass mutant-name globs to restrict
# it, e.g. `benchmarks/mutation.sh "bitangent.geometry.*"`. Survivors: `mutmut results`, then
# `mutmut show NAME`. Scores per module: benchmarks/mutation_scores.py.
# Niced, two workers: the machine is shared (MUTMUT_CHILDREN overrides the two).
set -euo pipefail
cd "$(dirname "$0")/.."
exec nice -n 19 mutmut run --max-children "${MUTMUT_CHILDREN:-2}" "$@"
