"""Delay, wait and paper-literal schedules (spec §6, §10 item 8)."""

import numpy as np
import pytest

from bitangent.motion import Mover, Trajectory, clearance, conflicts, scene_tolerance
from bitangent.motion import plan_paper
from bitangent.motion import plan_delay, plan_wait
from bitangent.motion.delay import _plan_delay_bruteforce

PATH = np.array([[0.0, 0.0], [100.0, 0.0]])


def small_case(rng):
    """A short path and a few movers aimed at it: cheap enough for brute force over delays."""
    path = np.cumsum(rng.uniform(-10, 30, (rng.integers(2, 5), 2)), axis=0)
    speed, radius = rng.uniform(1, 3), rng.uniform(0.5, 3)
    movers = []
    for j in range(rng.integers(1, 5)):
        target = path[rng.integers(len(path))] + rng.normal(0, 5, 2)
        v = rng.normal(0, 1.5, 2)
        if rng.random() < 0.6:
            p0 = target - v * rng.uniform(0, 40)
            movers.append(Mover.linear(f"m{j}", rng.uniform(0.5, 3), p0, v))
        else:
            times = np.cumsum(rng.uniform(1, 8, rng.integers(2, 6)))
            positions = target + np.cumsum(rng.normal(0, 6, (len(times), 2)), axis=0)
            movers.append(Mover(f"m{j}", rng.uniform(0.5, 3), times, positions, rng.random() < 0.5))
    return path, speed, radius, movers


def paper_scene(rng, n_people=6):
    """Spec §7.3-like: S=(60,60), G=(740,540) via one bend, people crossing SG at speed ~4."""
    s, g = np.array([60.0, 60.0]), np.array([740.0, 540.0])
    path = np.array([s, s + (g - s) * rng.uniform(0.3, 0.7) + rng.uniform(-100, 100, 2), g])
    free_time = np.linalg.norm(np.diff(path, axis=0), axis=1).sum() / 4.0
    movers = []
    for j in range(n_people):
        crossing = s + (g - s) * rng.uniform(0.1, 0.9)
        heading = rng.uniform(0, 2 * np.pi)
        v = rng.uniform(2, 6) * np.array([np.cos(heading), np.sin(heading)])
        p0 = crossing - v * rng.uniform(0.2, 1.2) * free_time
        movers.append(Mover.linear(f"p{j}", 10.0, p0, v))
    return path, movers


# --- spec §10 item 8 -----------------------------------------------------------------------------

def test_head_on_collinear_person_is_caught_exactly_and_missed_by_the_paper():
    # walks from G towards S along the path at 2 px/step and leaves the scene at x = 40, t = 30
    person = Mover("ped", 4.0, np.array([0.0, 30.0]), np.array([[100.0, 0.0], [40.0, 0.0]]), False)
    assert conflicts(Trajectory.along(PATH, 2.0, 0), [person], 5.0)
    exact = plan_delay(PATH, 2.0, 5.0, [person])
    assert (exact.status, exact.delay_steps, exact.collided) == ("arrived", 15, False)
    for check in ("paper", "paper_fixed"):
        paper = plan_paper(PATH, 2.0, 5.0, [person], dyn_check=check)
        assert (paper.policy, paper.delay_steps, paper.collided) == (check, 0, True)


def test_person_walking_away_causes_no_delay_except_in_the_literal_paper_rule():
    away = Mover.linear("away", 5.0, p0=(50.0, 25.0), velocity=(0.0, 1.0))  # X = (50, 0), behind it
    assert plan_delay(PATH, 2.0, 5.0, [away]).delay_steps == 0
    assert plan_paper(PATH, 2.0, 5.0, [away], dyn_check="paper_fixed").delay_steps == 0
    literal = plan_paper(PATH, 2.0, 5.0, [away])  # unsigned n = 25: robot's step 25 is at X
    assert literal.delay_steps == 5 and not literal.collided


def test_fast_delay_equals_brute_force_and_is_minimal():
    rng = np.random.default_rng(20210001)
    statuses = set()
    for _ in range(300):
        path, speed, radius, movers = small_case(rng)
        fast = plan_delay(path, speed, radius, movers, d_max=60)
        slow = _plan_delay_bruteforce(path, speed, radius, movers, d_max=60)
        assert (fast.status, fast.delay_steps) == (slow.status, slow.delay_steps)
        assert fast.min_clearance == pytest.approx(slow.min_clearance, abs=1e-9)
        d = fast.delay_steps
        if fast.status == "arrived" and d > 0:
            assert conflicts(Trajectory.along(path, speed, d - 1), movers, radius)
        statuses.add((fast.status, d > 0))
    assert {("arrived", False), ("arrived", True)} <= statuses  # the cases exercise both...
    assert any(status == "no_safe_schedule" for status, _ in statuses)  # ...and failure


def test_margin_is_kept_by_the_delay_policy():
    crossing = Mover.linear("c", 1.0, p0=(50.0, -30.0), velocity=(0.0, 1.0))
    r = plan_delay(PATH, 2.0, 1.0, [crossing], margin=3.0)
    assert r.status == "arrived" and r.min_clearance >= 3.0 - 1e-9
    assert r.delay_steps > plan_delay(PATH, 2.0, 1.0, [crossing]).delay_steps


def test_no_safe_delay_reports_the_best_delay_and_the_collision():
    blocker = Mover("sitter", 5.0, np.array([0.0]), np.array([[50.0, 0.0]]), True)  # never moves
    r = plan_delay(PATH, 2.0, 5.0, [blocker], d_max=20)
    assert r.status == "no_safe_schedule" and r.collided and r.min_clearance == pytest.approx(-10.0)
    assert r.delay_steps == _plan_delay_bruteforce(PATH, 2.0, 5.0, [blocker], d_max=20).delay_steps


def test_arrival_is_delay_plus_free_travel_time():
    crossing = Mover.linear("c", 2.0, p0=(30.0, -40.0), velocity=(0.0, 2.0))
    r = plan_delay(PATH, 3.0, 2.0, [crossing])
    assert r.arrival_time == pytest.approx(r.delay_steps + 100 / 3.0)
    assert r.arrival_step == r.delay_steps + 34


def test_absent_recorded_pedestrian_causes_no_delay():
    # stood on the path, but only before t = 0
    gone = Mover("gone", 5.0, np.array([-50.0, -1.0]), np.array([[50.0, 0.0], [50.0, 0.0]]), False)
    assert plan_delay(PATH, 2.0, 5.0, [gone]).delay_steps == 0
    assert plan_paper(PATH, 2.0, 5.0, [gone]).delay_steps == 0


def test_vertical_path_schedules():
    path = np.array([[10.0, 0.0], [10.0, 100.0]])
    crossing = Mover.linear("c", 3.0, p0=(-40.0, 50.0), velocity=(2.0, 0.0))  # at (10, 50) at t=25
    for r in (plan_delay(path, 2.0, 3.0, [crossing]), plan_wait(path, 2.0, 3.0, [crossing], 500)):
        assert r.status == "arrived" and not r.collided and r.arrival_time > 50.0


def test_nesting_more_people_never_arrive_earlier():
    rng = np.random.default_rng(7)
    for _ in range(20):
        path, movers = paper_scene(rng)
        arrivals = [plan_delay(path, 4.0, 10.0, movers[:n]) for n in (2, 4, 6)]
        ok = [r.arrival_time for r in arrivals if r.status == "arrived"]
        assert ok == sorted(ok)


# --- wait policy ----------------------------------------------------------------------------------

def test_wait_is_safe_never_later_than_delay_and_within_the_speed():
    rng = np.random.default_rng(11)
    wins = 0
    for _ in range(40):
        path, movers = paper_scene(rng)
        by_delay = plan_delay(path, 4.0, 10.0, movers)
        by_wait = plan_wait(path, 4.0, 10.0, movers, t_max=3000)
        if by_delay.status == "arrived":
            assert by_wait.status == "arrived"
            assert by_wait.arrival_time <= by_delay.arrival_time + 1e-9
            wins += by_wait.arrival_time < by_delay.arrival_time - 1e-9
        if by_wait.status == "arrived":
            assert not by_wait.collided and not conflicts(by_wait.trajectory, movers, 10.0)
        rows = np.array(by_wait.to_rows(dt=1.0))
        assert np.all(np.diff(rows[:, 0]) > 0)
        moved = np.linalg.norm(np.diff(rows[:, 1:], axis=0), axis=1)
        assert np.all(moved <= 4.0 * np.diff(rows[:, 0]) + 1e-9)
    assert wins > 0


def test_wait_steps_forward_when_no_start_delay_is_safe():
    across = Mover.linear("across", 2.0, p0=(50.0, -25.0), velocity=(0.0, 1.0))  # at X near t=25
    through_start = Mover.linear("start", 2.0, p0=(0.0, -8.0), velocity=(0.0, 2.0))  # at S at t=4
    movers = [across, through_start]
    assert plan_delay(PATH, 2.0, 2.0, movers, d_max=200).status == "no_safe_schedule"
    r = plan_wait(PATH, 2.0, 2.0, movers, t_max=250)
    assert r.status == "arrived" and r.policy == "wait" and not r.collided
    assert r.arrival_time < 70.0
    assert clearance(r.trajectory, movers, 2.0).min_gap >= 0.0


def test_wait_takes_the_path_corners():
    path = np.array([[0.0, 0.0], [40.0, 0.0], [40.0, 40.0]])
    crossing = Mover.linear("c", 2.0, p0=(20.0, -30.0), velocity=(0.0, 1.5))
    r = plan_wait(path, 2.0, 2.0, [crossing], t_max=300)
    assert r.status == "arrived"
    assert any(np.allclose(p, [40.0, 0.0]) for p in r.trajectory.positions)


# --- paper checks -------------------------------------------------------------------------------

def test_paper_results_are_verified_exactly():
    rng = np.random.default_rng(13)
    for _ in range(20):
        path, movers = paper_scene(rng)
        for check in ("paper", "paper_fixed"):
            r = plan_paper(path, 4.0, 10.0, movers, dyn_check=check)
            exact = clearance(r.trajectory, movers, 10.0)
            tol = scene_tolerance(path, movers)
            assert r.min_clearance == exact.min_gap and r.collided == (exact.min_gap < -tol)
            assert r.trajectory.times[0] == 0.0 and r.arrival_time >= r.delay_steps


@pytest.mark.parametrize("call, message", [
    (lambda: plan_delay(PATH, 0.0, 1.0, []), "speed"),
    (lambda: plan_delay(PATH, 1.0, -1.0, []), "robot_radius"),
    (lambda: plan_delay(PATH, 1.0, 1.0, [], d_max=-1), "d_max"),
    (lambda: plan_wait(PATH, 1.0, 1.0, [], t_max=float("nan")), "t_max"),
    (lambda: plan_paper(PATH, 1.0, 1.0, [], dyn_check="exact"), "dyn_check"),
    (lambda: plan_delay([[0.0, 0.0, 0.0]], 1.0, 1.0, []), "path"),
])
def test_misuse_is_an_error_that_names_the_argument(call, message):
    with pytest.raises(ValueError, match=message):
        call()
