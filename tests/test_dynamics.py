"""Movers, the robot's trajectory, and the exact continuous clearance (spec §6.3)."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from bitangent.motion import Mover, Trajectory, clearance, conflicts, plan_delay

from judge import robot_at, walk_at, walk_of_mover


def sampled_min_gap(traj, movers, robot_radius, t1, n=20001):
    """Independent check: the smallest gap over a fine sample of [0, t1], the positions
    interpolated by the tests' own `judge` from the knots and the movers' samples."""
    t = np.linspace(0.0, t1, n)
    robot = robot_at(traj.times, traj.positions, t)
    gaps = np.concatenate([np.linalg.norm(robot - walk_at(walk_of_mover(m), t), axis=1)
                           - robot_radius - m.radius for m in movers])
    gaps = gaps[~np.isnan(gaps)]  # NaN where a mover is absent
    return float(gaps.min()) if len(gaps) else math.inf


# --- movers ------------------------------------------------------------------------------------

def test_linear_mover_moves_at_constant_velocity_in_both_time_directions():
    m = Mover.linear("a", 1.0, p0=(1.0, 2.0), velocity=(0.5, -1.0))
    np.testing.assert_allclose(m.position([-2.0, 0.0, 3.0]), [[0.0, 4.0], [1.0, 2.0], [2.5, -1.0]])
    np.testing.assert_allclose(m.velocity(7.0), [0.5, -1.0])


def test_observed_mover_extrapolates_the_last_step():
    m = Mover.from_observed("a", 1.0, p_prev=(0.0, 0.0), p_now=(2.0, 1.0))
    np.testing.assert_allclose(m.position(0.0), [2.0, 1.0])
    np.testing.assert_allclose(m.position(2.0), [6.0, 3.0])


def test_recorded_track_is_piecewise_linear_and_absent_outside_its_span():
    m = Mover("ped", 0.3, np.array([1.0, 3.0, 4.0]), np.array([[0, 0], [2, 0], [2, 3]]), False)
    np.testing.assert_allclose(m.position([2.0, 3.5]), [[1.0, 0.0], [2.0, 1.5]])
    assert np.isnan(m.position(0.5)).all() and np.isnan(m.position(4.5)).all()
    assert m.span == (1.0, 4.0) and m.max_speed == pytest.approx(3.0)


def test_extrapolated_track_continues_with_its_end_velocities():
    m = Mover("ped", 0.3, np.array([1.0, 3.0, 4.0]), np.array([[0, 0], [2, 0], [2, 3]]), True)
    np.testing.assert_allclose(m.position([0.0, 5.0]), [[-1.0, 0.0], [2.0, 6.0]])


@pytest.mark.parametrize("times, positions, radius, message", [
    ([0.0, 0.0], [[0, 0], [1, 1]], 1.0, "strictly increasing"),
    ([0.0, 1.0], [[0, 0]], 1.0, "2 times but 1 positions"),
    ([0.0, 1.0], [[0, 0], [1, 1]], -1.0, "radius"),
    ([0.0, 1.0], [[0, 0], [np.nan, 1]], 1.0, "finite"),
])
def test_malformed_mover_is_refused_with_its_id_and_the_problem(times, positions, radius, message):
    with pytest.raises(ValueError, match=message) as info:
        Mover("bob", radius, np.array(times), np.array(positions, dtype=float), True)
    assert "'bob'" in str(info.value)


# --- trajectory --------------------------------------------------------------------------------

def test_trajectory_waits_then_moves_at_full_speed():
    traj = Trajectory.along([(0, 0), (3, 4), (3, 4), (3, 10)], speed=2.0, delay=3)
    np.testing.assert_allclose(traj.times, [0.0, 3.0, 5.5, 8.5])
    assert traj.arrival == 8.5
    np.testing.assert_allclose(traj.position([-1.0, 2.0, 4.25, 9.0]),
                               [[0, 0], [0, 0], [1.5, 2.0], [3, 10]])


def test_rows_hold_every_step_every_turn_and_the_arrival():
    traj = Trajectory.along([(0, 0), (3, 0), (3, 2.5)], speed=2.0, delay=1)
    rows = np.array(traj.rows(dt=0.1))
    np.testing.assert_allclose(rows[:, 0], [0, 0.1, 0.2, 0.25, 0.3, 0.375])
    np.testing.assert_allclose(rows[3, 1:], [3.0, 0.0])
    assert np.all(np.diff(rows[:, 0]) > 0)


def test_rows_never_exceed_the_speed_per_step():
    rng = np.random.default_rng(3)
    for _ in range(50):
        path = rng.uniform(0, 50, (rng.integers(2, 6), 2))
        rows = np.array(Trajectory.along(path, 1.7, int(rng.integers(0, 5))).rows(dt=1.0))
        moved = np.linalg.norm(np.diff(rows[:, 1:], axis=0), axis=1)
        assert np.all(moved <= 1.7 * np.diff(rows[:, 0]) + 1e-9)


def test_vertical_path_crossed_by_a_horizontal_walker():
    traj = Trajectory.along([(5.0, 0.0), (5.0, 20.0)], speed=1.0)
    walker = Mover.linear("w", 1.0, p0=(-5.0, 10.0), velocity=(1.0, 0.0))  # both at (5, 10) at t=10
    c = clearance(traj, [walker], robot_radius=1.0)
    assert (c.min_gap, c.time, c.mover_id) == (pytest.approx(-2.0), pytest.approx(10.0), "w")
    late = Mover.linear("w", 1.0, p0=(-30.0, 10.0), velocity=(1.0, 0.0))  # x=5 at t=35: too late
    assert clearance(traj, [late], 1.0).min_gap == pytest.approx(math.hypot(15.0, 10.0) - 2.0)


# --- clearance ---------------------------------------------------------------------------------

def test_touching_is_allowed_and_overlap_is_not():
    traj = Trajectory.along([(0.0, 0.0), (10.0, 0.0)], speed=1.0)
    post = Mover("post", 1.0, np.array([0.0]), np.array([[5.0, 3.0]]), True)  # stands still
    assert clearance(traj, [post], robot_radius=2.0).min_gap == 0.0
    assert not conflicts(traj, [post], robot_radius=2.0)
    assert conflicts(traj, [post], robot_radius=2.0 + 1e-6)
    assert conflicts(traj, [post], robot_radius=1.5, margin=1.0)


def test_absent_mover_cannot_collide_where_it_is_not():
    traj = Trajectory.along([(0.0, 0.0), (10.0, 0.0)], speed=1.0)  # at (5, 0) at t = 5
    track = np.array([[5.0, 0.0], [5.0, 0.5]])
    recorded = Mover("ped", 1.0, np.array([10.0, 20.0]), track, extrapolate=False)
    assert not conflicts(traj, [recorded], 1.0)
    assert conflicts(traj, [Mover("ped", 1.0, np.array([10.0, 20.0]), track, True)], 1.0)
    assert conflicts(traj, [recorded], 1.0, t1=15.0) is False  # robot is at (10, 0) by then


def test_a_person_present_for_an_instant_only_is_seen():
    """A span is closed: a track that ends at t = 0, or begins as the robot arrives, meets
    the robot at that instant (the exact check once saw nobody: found by Hypothesis)."""
    traj = Trajectory.along([(0.0, 0.0), (10.0, 0.0)], speed=1.0)
    leaving = Mover("gone", 1.0, np.array([-3.0, 0.0]), np.array([[5.0, 0.0], [0.5, 0.0]]), False)
    arriving = Mover("late", 1.0, np.array([10.0, 20.0]), np.array([[10.0, 0.5], [20, 20]]), False)
    for person, when in ((leaving, 0.0), (arriving, 10.0)):
        c = clearance(traj, [person], robot_radius=1.0)
        assert (c.min_gap, c.time) == (pytest.approx(-1.5), when)
    r = plan_delay([(0.0, 0.0), (10.0, 0.0)], 1.0, 1.0, [leaving], d_max=5)
    assert (r.status, r.delay_steps, r.min_clearance) == ("no_safe_schedule", 0,
                                                          pytest.approx(-1.5))


def test_robot_counts_after_arrival_only_up_to_t1():
    traj = Trajectory.along([(0.0, 0.0), (10.0, 0.0)], speed=1.0)
    late = Mover.linear("late", 1.0, p0=(10.0, -50.0), velocity=(0.0, 1.0))  # reaches G at t=50
    assert not conflicts(traj, [late], 1.0)
    assert conflicts(traj, [late], 1.0, t1=60.0)


def test_no_movers_means_infinite_clearance():
    traj = Trajectory.along([(0.0, 0.0), (1.0, 0.0)], speed=1.0)
    c = clearance(traj, [], 1.0)
    assert c.min_gap == math.inf and math.isnan(c.time) and c.mover_id is None


coord = st.floats(-50, 50, allow_nan=False)
point = st.tuples(coord, coord)


@st.composite
def movers(draw):
    kind = draw(st.sampled_from(["linear", "track", "recorded"]))
    radius = draw(st.floats(0.0, 5.0))
    if kind == "linear":
        v = draw(st.tuples(st.floats(-3, 3), st.floats(-3, 3)))
        return Mover.linear("m", radius, draw(point), v)
    k = draw(st.integers(2, 5))
    times = np.cumsum(draw(st.lists(st.floats(0.5, 10.0), min_size=k, max_size=k))) - 5.0
    positions = np.array(draw(st.lists(point, min_size=k, max_size=k)))
    return Mover("m", radius, times, positions, kind == "track")


@given(path=st.lists(point, min_size=2, max_size=5), speed=st.floats(0.5, 4.0),
       delay=st.one_of(st.integers(0, 10), st.floats(0.0, 10.0)), radius=st.floats(0.0, 5.0),
       people=st.lists(movers(), min_size=1, max_size=3))
def test_exact_clearance_is_below_and_close_to_fine_sampling(path, speed, delay, radius, people):
    people = [Mover(f"m{i}", m.radius, m.times, m.positions, m.extrapolate)
              for i, m in enumerate(people)]
    traj = Trajectory.along(path, speed, delay)
    t1 = max(traj.arrival, 1.0)
    exact = clearance(traj, people, radius, 0.0, t1)
    sampled = sampled_min_gap(traj, people, radius, t1)
    if not math.isfinite(exact.min_gap):
        assert not math.isfinite(sampled)
        return
    slope = speed + max(m.max_speed for m in people)  # how fast a gap can change per step
    assert exact.min_gap <= sampled + 1e-9
    assert sampled - exact.min_gap <= slope * t1 / 20000 + 1e-9
    mover = next(m for m in people if m.id == exact.mover_id)
    here = robot_at(traj.times, traj.positions, exact.time)
    at = np.linalg.norm(here - walk_at(walk_of_mover(mover), exact.time)) - radius - mover.radius
    assert at == pytest.approx(exact.min_gap, abs=1e-9)
