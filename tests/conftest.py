"""Shared named maps and the Hypothesis profiles.

Scene builders, random scenes and the independent collision check live in `bitangent.testing`,
shared with the benchmarks; every planner test checks its paths with
`bitangent.testing.assert_collision_free`, which measures them against the *raw* obstacles.

Hypothesis explores: each run draws new examples from a seed it prints first and last
(`hypothesis seed N`), so a failure is reproduced by `--hypothesis-seed=N`, or exactly by
the `@reproduce_failure` blob printed with it. Profiles (`--hypothesis-profile=NAME`):

* `ci` (the default): randomized, a bounded 50 examples per property, no example database;
* `deep`: the same with 5,000 examples per property, for a long run by hand or at night.
"""

from __future__ import annotations

import os
import random

import pytest
from hypothesis import HealthCheck, Phase, settings

from bitangent.testing import make_scenario, rect
from viewer_helpers import SHOTS_KEY

_EXPLORING = dict(
    derandomize=False, database=None, print_blob=True, deadline=None,
    # no 'explain' phase: it imports libcst, whose DeprecationWarning filterwarnings=error
    # turns fatal
    phases=[Phase.explicit, Phase.reuse, Phase.generate, Phase.shrink],
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much],
)
settings.register_profile("ci", max_examples=50, **_EXPLORING)
settings.register_profile("deep", max_examples=5000, **_EXPLORING)
settings.load_profile("ci")
# the large runs behind `pytest -m fuzz`: many examples (BITANGENT_FUZZ_EXAMPLES, else 2,500),
# each fuzz test drawn from a fixed `@seed` of its own, so a run's figures can be reproduced.
# Not `derandomize`: Hypothesis warns that the per-run seed below has no effect on such a test,
# and filterwarnings=error made that warning fail the test before it drew a case
settings.register_profile("bitangent-fuzz", **{
    **_EXPLORING, "max_examples": int(os.environ.get("BITANGENT_FUZZ_EXAMPLES", 2500))})


@pytest.hookimpl(tryfirst=True)
def pytest_configure(config):
    """One seed per run, drawn here unless `--hypothesis-seed` gave one; Hypothesis' plugin
    then seeds every property with it."""
    if config.getoption("hypothesis_seed", None) is None:
        config.option.hypothesis_seed = str(random.SystemRandom().randrange(2 ** 32))


def _seed_line(config) -> str:
    seed = config.getoption("hypothesis_seed")
    return f"hypothesis seed {seed} (rerun with --hypothesis-seed={seed})"


def pytest_report_header(config):
    return _seed_line(config)


def pytest_terminal_summary(terminalreporter, config):
    """The seed again at the end, where -q (the default here) still shows it; and why the
    browser tests were skipped, if they were (never silently), and where their screenshots
    went."""
    terminalreporter.write_line(_seed_line(config))
    skipped = [r for r in terminalreporter.stats.get("skipped", [])
               if "test_viewer_browser" in r.nodeid]
    if skipped:
        reason = str(skipped[0].longrepr[-1]).removeprefix("Skipped: ")
        terminalreporter.write_line(f"SKIPPED {len(skipped)} browser tests: {reason}")
    if (shots := config.stash.get(SHOTS_KEY, None)) is not None:
        terminalreporter.write_line(f"viewer screenshots: {shots}")


PLANNER_NAMES = ("pst", "vct", "visibility")


# -- named scenes --------------------------------------------------------------------------

@pytest.fixture
def empty_scene():
    return make_scenario([], (1, 2), (9, 7), lo=(0, 0), hi=(10, 10))


@pytest.fixture
def square_scene():
    """A 2x2 square centred on the line S-G; the shortest path is analytic."""
    return make_scenario([rect(4, -1, 6, 1)], (0, 0), (10, 0), lo=(-5, -5), hi=(15, 5))


@pytest.fixture
def nonconvex_scene():
    """A U-shaped obstacle opening towards the start, and a star beyond it."""
    u = [(4, -3), (7, -3), (7, 3), (4, 3), (4, 2), (6, 2), (6, -2), (4, -2)]
    star = [(12, -1), (13, -3), (14, -1), (16, 0), (14, 1), (13, 3), (12, 1), (10, 0)]
    return make_scenario([u, star], (0, 0.3), (18, 0.2), lo=(-2, -8), hi=(20, 8))


@pytest.fixture
def touching_scene():
    """Squares sharing an edge and a corner, plus two overlapping rectangles."""
    return make_scenario([rect(4, -2, 6, 0), rect(4, 0, 6, 2), rect(6, 2, 8, 4),
                          rect(10, -3, 13, 1), rect(12, -1, 14, 3)],
                         (0, 0.5), (18, 0.5), lo=(-2, -8), hi=(20, 8))


@pytest.fixture
def holes_scene():
    """A square ring (polygon with a hole) in the way, and a goal inside a second ring."""
    ring = {"polygon": rect(4, -3, 10, 3), "holes": [rect(5, -2, 9, 2)]}
    return make_scenario([ring], (0, 0), (14, 1), lo=(-2, -8), hi=(18, 8))


@pytest.fixture
def enclosed_goal_scene():
    """The goal sits in the hole of a closed ring: no path exists."""
    ring = {"polygon": rect(8, -3, 14, 3), "holes": [rect(9, -2, 13, 2)]}
    return make_scenario([ring, rect(3, -1, 4, 1)], (0, 0), (11, 0), lo=(-2, -8), hi=(18, 8))

