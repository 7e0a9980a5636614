"""Tests that kill surviving mutants of motion (clearance, delay, schedule, wait) and run
(verify, simulation), found by benchmarks/mutation_stages.py (docs/testing.md).

Each states a property or a hand-worked value; where a result is judged, the oracle is the
tests' own (`judge`, shapely), not the code under test.
"""
