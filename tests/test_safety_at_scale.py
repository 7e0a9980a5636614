"""Thousands of random scenes where the prediction is exact: delay and wait never collide.

The check is independent of the policies' own exact clearance: the robot's trajectory rows
and the people's true straight walks (from their samples, by the tests' own `judge`) are
sampled finely and compared with plain numpy distances (sampling can only overestimate the
minimum gap, so a sampled overlap is a real one).
"""

import numpy as np

from bitangent.motion import plan_delay, plan_wait

from judge import robot_at, walk_at, walk_of_mover
from test_schedule import paper_scene, small_case


def sampled_min_gap(result, movers, radius, samples=400):
    rows = np.array(result.to_rows(dt=1.0))
    t = np.linspace(0.0, rows[-1, 0], samples)
    robot = robot_at(rows[:, 0], rows[:, 1:], t)
    gaps = [np.hypot(*(robot - walk_at(w, t)).T) - radius - w.radius
            for w in map(walk_of_mover, movers) if w.extrapolate and len(w.times) == 2]
    return min((g.min() for g in gaps), default=np.inf)


def test_delay_never_collides_on_two_thousand_random_scenes():
    rng = np.random.default_rng(2021)
    arrived = 0
    for _ in range(2000):
        path, speed, radius, movers = small_case(rng)
        r = plan_delay(path, speed, radius, movers, d_max=300)
        if r.status == "arrived":
            arrived += 1
            assert not r.collided
            assert sampled_min_gap(r, movers, radius) >= -1e-6
        else:
            assert r.collided  # no safe delay: the collision is reported, never hidden
    assert arrived > 1500


def test_wait_never_collides_and_never_arrives_after_delay_on_a_thousand_scenes():
    rng = np.random.default_rng(2022)
    for _ in range(1000):
        path, movers = paper_scene(rng, n_people=int(rng.integers(1, 7)))
        by_delay = plan_delay(path, 4.0, 10.0, movers)
        by_wait = plan_wait(path, 4.0, 10.0, movers, t_max=3000, by_delay=by_delay)
        if by_wait.status == "arrived":
            assert not by_wait.collided
            assert sampled_min_gap(by_wait, movers, 10.0) >= -1e-6
        if by_delay.status == "arrived":
            assert by_wait.status == "arrived"
            assert by_wait.arrival_time <= by_delay.arrival_time + 1e-9
