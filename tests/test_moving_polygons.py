"""Translating polygons planned and verified as polygons (issue 12): the exact clearance
between the robot's disc and a moving convex polygon, judged by shapely (`judge`), by dense
sampling in time, and against the disc clearance of a fine regular n-gon; every policy and
the run's verdict use it."""

import math

import numpy as np
import pytest

from bitangent import Scenario
from bitangent.errors import MotionError
from bitangent.motion import Mover, Trajectory, clearance, plan_delay, plan_wait
from bitangent.run import simulate

from judge import Walk, exact_gap, sampled_gap, timed_path

RNG_SEEDS = range(40)


def convex_polygon(rng, size):
    """A seeded random convex polygon around the origin (the hull of random points)."""
    angles = np.sort(rng.uniform(0, 2 * np.pi, rng.integers(3, 10)))
    radii = size * rng.uniform(0.3, 1.0, len(angles))
    return np.stack([radii * np.cos(angles), radii * np.sin(angles)], axis=-1)


def reach(vertices) -> float:
    return float(np.hypot(*np.asarray(vertices).T).max())


def polygon_case(rng):
    """A bent path and a few polygons walking at it: piecewise motions, some ending."""
    path = np.cumsum(rng.uniform(-10, 30, (rng.integers(2, 5), 2)), axis=0)
    speed, radius = rng.uniform(1, 3), rng.uniform(0.3, 2)
    movers, walks = [], []
    for j in range(rng.integers(1, 4)):
        outline = convex_polygon(rng, rng.uniform(1, 5))
        target = path[rng.integers(len(path))] + rng.normal(0, 3, 2)
        if rng.random() < 0.6:
            v = rng.normal(0, 1.5, 2)
            times, xy, ext = np.array([0.0, 1.0]), np.stack([target - 10 * v, target - 9 * v]), True
        else:
            times = np.cumsum(rng.uniform(1, 8, rng.integers(2, 6)))
            xy, ext = target + np.cumsum(rng.normal(0, 6, (len(times), 2)), axis=0), False
        movers.append(Mover(f"m{j}", reach(outline), times, xy, ext, outline))
        walks.append(Walk(f"m{j}", 0.0, times, xy, ext, tuple(map(tuple, outline))))
    return path, speed, radius, movers, walks


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_clearance_to_a_polygon_matches_shapely(seed):
    rng = np.random.default_rng(seed)
    path, speed, radius, movers, walks = polygon_case(rng)
    delay = float(rng.integers(0, 6))
    times, xy = timed_path(path, speed, delay)
    ours = clearance(Trajectory.along(path, speed, delay), movers, radius)
    gap, when, who = exact_gap(times, xy, walks, radius)
    scale = float(np.ptp(np.vstack([xy] + [w.positions for w in walks]), axis=0).max())
    tol = 1e-9 * scale
    if gap >= 0:  # shapely's distance is exact: so is ours
        assert ours.min_gap == pytest.approx(gap, abs=tol)
    else:  # shapely's depth is sampled along each piece: a bound from above
        longest = np.hypot(*np.diff(xy, axis=0).T).max(initial=0) + 20 * scale / 1e3
        assert gap - longest / 4000 - tol <= ours.min_gap <= gap + tol
    sampled, slack = sampled_gap(times, xy, walks, radius, 1e-3)
    assert sampled - slack - tol <= ours.min_gap <= sampled + tol  # densely sampled in time
    if math.isfinite(ours.min_gap) and abs(ours.min_gap - gap) < 1e-6 * scale:
        assert ours.mover_id == who


@pytest.mark.parametrize("n", [64, 512])
def test_a_fine_regular_polygon_is_nearly_its_circumscribed_disc(n):
    rng = np.random.default_rng(n)
    r = 2.0
    ngon = r * np.stack([np.cos(np.arange(n) * 2 * np.pi / n),
                         np.sin(np.arange(n) * 2 * np.pi / n)], axis=-1)
    inset = r * (1 - math.cos(math.pi / n))  # how far the n-gon's edges lie inside the disc
    for _ in range(30):
        p0, v = rng.uniform(-20, 20, 2), rng.normal(0, 1, 2)
        traj = Trajectory.along(np.cumsum(rng.uniform(-10, 10, (3, 2)), axis=0), 1.5,
                                rng.integers(0, 5))
        disc = clearance(traj, [Mover.linear("d", r, p0, v)], 0.5).min_gap
        poly = clearance(traj, [Mover.linear("p", r, p0, v, ngon)], 0.5).min_gap
        assert disc - 1e-12 <= poly <= disc + inset + 1e-9


@pytest.mark.parametrize("seed", RNG_SEEDS[:15])
def test_delay_with_polygons_equals_one_exact_check_per_delay(seed):
    path, speed, radius, movers, walks = polygon_case(np.random.default_rng(seed))
    fast = plan_delay(path, speed, radius, movers, d_max=60)
    # the brute force: the tests' own exact gap (judge.py, shapely) at every delay in order
    gaps = [exact_gap(*timed_path(path, speed, d), walks, radius)[0] for d in range(61)]
    safe = [d for d, g in enumerate(gaps) if g >= -1e-6]
    assert fast.status == ("arrived" if safe else "no_safe_schedule")
    if safe:  # the first safe delay, up to ties within the tolerance
        assert gaps[fast.delay_steps] >= -1e-6
        assert all(g < 1e-6 for g in gaps[:fast.delay_steps])
    else:  # the least bad delay
        assert gaps[fast.delay_steps] >= max(gaps) - 1e-6
    times, xy = timed_path(path, speed, fast.delay_steps)
    gap = exact_gap(times, xy, walks, radius)[0]
    if fast.status == "arrived":
        assert gap >= -1e-7 and not fast.collided
    assert fast.collided == (gap < -1e-6)


@pytest.mark.parametrize("seed", RNG_SEEDS[:15])
def test_wait_with_polygons_is_safe_and_never_later_than_delay(seed):
    path, speed, radius, movers, walks = polygon_case(np.random.default_rng(seed))
    delay = plan_delay(path, speed, radius, movers, d_max=80)
    wait = plan_wait(path, speed, radius, movers, t_max=80 + delay.trajectory.arrival)
    assert wait.arrival_time <= delay.arrival_time + 1e-9
    t, xy = wait.trajectory.times, wait.trajectory.positions  # its knots: the motion itself
    if wait.status == "arrived":
        sampled, slack = sampled_gap(t, xy, walks, radius, 1e-3)
        assert sampled >= -1e-7 and exact_gap(t, xy, walks, radius)[0] >= -1e-7


def test_a_thin_polygon_lets_the_robot_go_where_its_disc_would_not():
    # a 10 m x 0.4 m bar walking along y = 3: its disc covers the path, the bar passes 1.8 off it
    bar = [(-5, -0.2), (5, -0.2), (5, 0.2), (-5, 0.2)]
    polygon = Mover.linear("bar", 5.004, (30.0, 3.0), (-1.0, 0.0), bar)
    disc = Mover.linear("bar", 5.004, (30.0, 3.0), (-1.0, 0.0))
    path = [(0.0, 0.0), (40.0, 0.0)]
    assert plan_delay(path, 1.0, 1.0, [polygon]).delay_steps == 0
    as_disc = plan_delay(path, 1.0, 1.0, [disc])  # it covers the path's line all the time
    assert as_disc.status == "no_safe_schedule" and as_disc.collided
    c = clearance(Trajectory.along(path, 1.0), [polygon], 1.0)
    assert c.min_gap == pytest.approx(1.8) and not c.min_gap < 0


def test_a_mover_refuses_a_shape_its_radius_does_not_cover():
    with pytest.raises(MotionError, match="does not cover its shape"):
        Mover.linear("p", 1.0, (0, 0), (1, 0), [(-2, 0), (2, 0), (0, 1)])
    with pytest.raises(MotionError, match="needs an area"):
        Mover.linear("p", 3.0, (0, 0), (1, 0), [(-2, 0), (2, 0), (0, 0)])


def scene_with(person, dt=1.0):
    return Scenario.from_dict({
        "workspace": {"min": [-5, -20], "max": [45, 20]},
        "robot": {"start": [0, 0], "goal": [40, 0], "radius": 1.0, "speed": 1.0, "dt": dt},
        "moving": [person]})


@pytest.mark.parametrize("policy", ["delay", "wait", "paper", "paper_fixed", "replan"])
def test_every_policy_is_verified_on_the_polygon(policy):
    bar = [[-5, -0.2], [5, -0.2], [5, 0.2], [-5, 0.2]]
    s = scene_with({"id": "bar", "polygon": bar, "start": [30, 3], "velocity": [-1, 0]})
    run = simulate(s, "visibility", policy)
    t = np.array(run.schedule.trajectory.times) * s.robot.dt
    xy = np.array(run.schedule.trajectory.positions)
    walk = Walk("bar", 0.0, np.array([0.0, 1.0]), np.array([[30.0, 3.0], [29.0, 3.0]]), True,
                tuple(map(tuple, bar)))
    gap = exact_gap(t, xy, [walk], 1.0)[0]
    assert run.people_clearance == pytest.approx(gap, abs=1e-9)
    assert run.info["movers_as_discs"] == [] and not run.collided


def test_footprints_disc_keeps_the_enclosing_disc_and_says_so():
    bar = [[-5, -0.2], [5, -0.2], [5, 0.2], [-5, 0.2]]
    s = scene_with({"id": "bar", "polygon": bar, "start": [30, 3], "velocity": [-1, 0]})
    polygon, disc = simulate(s), simulate(s, footprints="disc")
    assert polygon.ok and polygon.delay_steps == 0 and disc.collided
    assert disc.info["movers_as_discs"][0]["id"] == "bar" and "footprints=disc" in disc.summary()
    with pytest.raises(MotionError, match="footprints must be one of"):
        simulate(s, footprints="square")


# -- who closed the gap, with a polygon person ---------------------------------------------------

SQUARE = [(-0.25, -0.25), (0.25, -0.25), (0.25, 0.25), (-0.25, 0.25)]


def square_walker(x0, vx, y=0.0):
    t = np.array([0.0, 40.0])
    return Mover("p", 0.36, t, np.array([[x0, y], [x0 + 40 * vx, y]]), False, SQUARE)


def robot_run(x0, x1, steps=10.0, y=0.0):
    return Trajectory(np.array([0.0, steps, 45.0]), np.array([[x0, y], [x1, y], [x1, y]]))


@pytest.mark.parametrize("traj, person, expected", [
    (robot_run(0, 5), square_walker(3, 0.0), (["p"], [])),           # drives into it
    (robot_run(0, 0), square_walker(3, -0.2), ([], ["p"])),          # it walks into the robot
    (robot_run(0, 4, steps=40), square_walker(-3, 0.3), ([], ["p"])),  # overtaken while fleeing
    (robot_run(0, 5), square_walker(3, 0.0, y=0.56), ([], [])),      # 0.01 clear of the square
    (robot_run(0, 5), square_walker(3, 0.0, y=0.54), (["p"], [])),   # 0.01 into it
    (robot_run(0, 5), square_walker(3, 0.0, y=0.6), ([], [])),       # its disc would overlap
])
def test_collisions_with_a_polygon_are_its_own_and_classed(traj, person, expected):
    from bitangent.run.crowd_metrics import collisions
    assert collisions(traj, [person], 0.3) == expected
