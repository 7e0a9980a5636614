"""The timing policies by name: one registry, used by `simulate` and by the study alike.

>>> from bitangent.motion import Mover
>>> crossing = Mover.linear("p", 1.0, p0=(10.0, -10.0), velocity=(0.0, 1.0))
>>> time_path("delay", [(0, 0), (20, 0)], 1.0, 1.0, [crossing]).delay_steps
3
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from numbers import Real

from ..errors import MotionError
from .delay import plan_delay
from .movers import Mover, arc_lengths
from .paper import plan_paper
from .schedule import ScheduleResult, check_inputs
from .wait import plan_wait

__all__ = ["POLICIES", "POLICY_HELP", "time_path", "check_timing"]

POLICY_HELP = {
    "delay": "the smallest whole-step start delay with no conflict anywhere (default)",
    "wait": "may stop or slow down anywhere on the path; never later than delay",
    "paper": "the paper's literal single-instant rule, verified exactly",
    "paper_fixed": "the paper's rule with its threshold, sign and rounding fixed",
    "paper_straight": "the paper's literal rule on the straight start-goal line, as §III "
                      "prints it (not per path segment, D6), verified exactly",
}
POLICIES = tuple(POLICY_HELP)
MAX_D_MAX = 1_000_000  # steps: the largest start delay cap (the search is linear in it)


def check_timing(policy: str, d_max: int, people_margin: float = 0.0) -> None:
    """Refuse an unknown policy, a delay cap that is not a whole number of steps >= 0, or a
    people margin that is not a finite number >= 0."""
    if policy not in POLICIES:
        raise MotionError(f"unknown policy {policy!r}; choose one of {', '.join(POLICIES)}")
    if isinstance(d_max, bool) or not isinstance(d_max, int) or d_max < 0:
        raise MotionError(f"d_max must be an integer >= 0, got {d_max!r}")
    if d_max > MAX_D_MAX:  # the delay search is linear in it: 1e8 steps ran for minutes
        raise MotionError(f"the start delay cap is {float(d_max):.4g} steps, more than "
                          f"{MAX_D_MAX}; give a smaller d_max (--d-max, steps) or "
                          f"max_delay (--max-delay, seconds; it counts steps of the robot's dt)")
    if (isinstance(people_margin, bool) or not isinstance(people_margin, Real)
            or not math.isfinite(people_margin) or people_margin < 0):
        raise MotionError(f"people_margin must be a finite number >= 0, got {people_margin!r}")


def time_path(policy: str, path, speed: float, robot_radius: float, movers: Sequence[Mover],
              *, d_max: int = 2000, people_margin: float = 0.0,
              by_delay: ScheduleResult | None = None) -> ScheduleResult:
    """Time a fixed path among movers by `policy` (steps inside; see ScheduleResult).

    `d_max` caps the start delay, and the wait policy's time beyond the free run;
    `people_margin` is the clearance demanded from movers beyond touching; `by_delay` is the
    delay policy's result for the same inputs, which `wait` starts from when given.
    """
    check_timing(policy, d_max, people_margin)
    args = (path, speed, robot_radius, movers)
    if policy == "delay":
        return plan_delay(*args, d_max=d_max, margin=people_margin)
    if policy == "wait":  # the same time budget as the delay policy
        pts = check_inputs(path, speed, robot_radius, d_max, "d_max")
        free_time = float(arc_lengths(pts)[-1]) / speed
        return plan_wait(*args, t_max=d_max + free_time, margin=people_margin, by_delay=by_delay)
    if policy == "paper_straight":
        return plan_paper(*args, d_max=d_max, margin=people_margin, line="straight")
    return plan_paper(*args, d_max=d_max, margin=people_margin, dyn_check=policy)
