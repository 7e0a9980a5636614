"""Tests that kill surviving mutants of planners (tangent_tree, tree_search, visibility,
options), found by benchmarks/mutation_stages.py (docs/testing.md).

Each states a property or a hand-worked value; where a path is judged, the oracle is the
tests' own (shapely, a hand-drawn scene), not the planner.
"""
