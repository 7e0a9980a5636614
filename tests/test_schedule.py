"""Delay, wait and paper-literal schedules (spec §6, §10 item 8).

Every schedule is judged by `judge` (the tests' own motion and exact gap, from the path and
the movers' samples), never by bitangent's `clearance`, `Trajectory.along` or `_least_bad`.
"""

import numpy as np
import pytest
import shapely
from hypothesis import example, given
from hypothesis import strategies as st
from shapely.geometry import LineString

from bitangent.motion import Mover, plan_delay, plan_paper, plan_wait

from judge import exact_gap, sampled_gap, timed_path, tolerance_of, walk_of_mover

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


# --- the judge -----------------------------------------------------------------------------------

def gap_of(times, xy, movers, radius):
    """The smallest gap of a timed robot to the movers, by the tests' own exact judge."""
    return exact_gap(times, xy, [walk_of_mover(m) for m in movers], radius)[0]


def gaps_by_delay(path, speed, radius, movers, d_max):
    """Brute force: the exact gap of every start delay 0..d_max, from the path and the movers'
    samples alone."""
    walks = [walk_of_mover(m) for m in movers]
    return np.array([exact_gap(*timed_path(path, speed, d), walks, radius)[0]
                     for d in range(d_max + 1)])


def tolerance(path, movers):
    return tolerance_of(path, *[m.positions for m in movers])


def rows_of(result):
    rows = np.array(result.to_rows(dt=1.0))
    return rows[:, 0], rows[:, 1:]


def assert_delay_choice(result, gaps, tol, margin=0.0):
    """The delay policy against the brute force: the first delay whose gap keeps `margin`
    (within the tolerance) if there is one; else the delay with the largest gap, the earliest
    of near-ties. Gaps within a tolerance of a threshold may go either way (rounding)."""
    d, noise = result.delay_steps, tol
    assert result.min_clearance == pytest.approx(gaps[d], abs=1e-9 * max(1.0, abs(gaps[d])))
    if result.status == "arrived":
        assert gaps[d] >= margin - tol - noise, (d, gaps[d])
        assert np.all(gaps[:d] < margin - tol + noise), (d, gaps[:d + 1])  # the smallest
        assert not result.collided
    else:
        assert result.status == "no_safe_schedule"
        assert not np.any(gaps >= margin - tol + noise), gaps  # nothing was safe
        best = gaps.max()
        assert gaps[d] >= best - tol - noise, (d, gaps[d], int(np.argmax(gaps)), best)
        assert np.all(gaps[:d] < best - tol + noise), (d, gaps[:d + 1], best)  # earliest
        if abs(gaps[d] + tol) > noise:
            assert result.collided == (gaps[d] < -tol)


# --- spec §10 item 8 -----------------------------------------------------------------------------

def test_head_on_collinear_person_is_caught_exactly_and_missed_by_the_paper():
    # walks from G towards S along the path at 2 px/step and leaves the scene at x = 40, t = 30
    person = Mover("ped", 4.0, np.array([0.0, 30.0]), np.array([[100.0, 0.0], [40.0, 0.0]]), False)
    assert gap_of(*timed_path(PATH, 2.0), [person], 5.0) < 0  # leaving at once collides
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


def test_delay_equals_an_independent_brute_force_over_every_delay():
    rng = np.random.default_rng(20210001)
    statuses = set()
    for _ in range(300):
        path, speed, radius, movers = small_case(rng)
        r = plan_delay(path, speed, radius, movers, d_max=60)
        upto = r.delay_steps if r.status == "arrived" else 60  # what minimality needs
        assert_delay_choice(r, gaps_by_delay(path, speed, radius, movers, upto),
                            tolerance(path, movers))
        statuses.add((r.status, r.delay_steps > 0))
    assert {("arrived", False), ("arrived", True)} <= statuses  # the cases exercise both...
    assert any(status == "no_safe_schedule" for status, _ in statuses)  # ...and failure


def crowded_case(rng):
    """A short path that movers keep crossing: often no delay in a short budget is safe, and
    the clearance then differs from one delay to the next."""
    path, speed, radius, _ = small_case(rng)
    legs = np.diff(path, axis=0)
    movers = []
    for j in range(int(rng.integers(2, 7))):
        k = int(rng.integers(len(legs)))
        target = path[k] + rng.uniform(0, 1) * legs[k]
        v = rng.normal(0, 1.5, 2)
        p0 = target - v * rng.uniform(0, 30)
        movers.append(Mover.linear(f"m{j}", rng.uniform(0.5, 4), p0, v))
    return path, speed, radius, movers


def test_no_safe_delay_takes_the_delay_with_the_largest_clearance():
    """When no delay is safe, the run keeps the delay that comes least close (the earliest of
    ties), by a brute force that shares nothing with the policy's own choice."""
    rng = np.random.default_rng(10)
    chosen_not_first = spread = 0
    for _ in range(80):
        path, speed, radius, movers = crowded_case(rng)
        r = plan_delay(path, speed, radius, movers, d_max=12)
        gaps = gaps_by_delay(path, speed, radius, movers, 12)
        assert_delay_choice(r, gaps, tolerance(path, movers))
        if r.status == "no_safe_schedule":
            spread += gaps.max() - gaps.min() > 0.5
            chosen_not_first += r.delay_steps > 0
    assert spread >= 25 and chosen_not_first >= 20  # the choice mattered, often


@st.composite
def crossings(draw):
    """A path, a speed, a radius and movers aimed at the path at random times."""
    # a coordinate under 1e-6 is 0: a path 1e-299 long ends before the schedule's times,
    # rounded to 1e-12 of a step, can tell (the deep profile drew one)
    coord = st.floats(-30, 30, allow_nan=False).map(lambda v: v if abs(v) >= 1e-6 else 0.0)
    path = np.array(draw(st.lists(st.tuples(coord, coord), min_size=2, max_size=4)))
    speed, radius = draw(st.floats(0.5, 3.0)), draw(st.floats(0.0, 3.0))
    movers = []
    for j in range(draw(st.integers(1, 5))):
        k = draw(st.integers(0, len(path) - 1))
        v = np.array(draw(st.tuples(st.floats(-3, 3), st.floats(-3, 3))))
        lead = draw(st.floats(0.0, 40.0))
        offset = np.array(draw(st.tuples(st.floats(-4, 4), st.floats(-4, 4))))
        movers.append(Mover.linear(f"m{j}", draw(st.floats(0.0, 4.0)),
                                   path[k] + offset - v * lead, v))
    return path, speed, radius, movers, draw(st.integers(0, 25))


@given(crossings())
def test_property_delay_choice_agrees_with_the_brute_force(case):
    path, speed, radius, movers, d_max = case
    r = plan_delay(path, speed, radius, movers, d_max=d_max)
    assert_delay_choice(r, gaps_by_delay(path, speed, radius, movers, d_max),
                        tolerance(path, movers))


def test_margin_is_kept_by_the_delay_policy():
    crossing = Mover.linear("c", 1.0, p0=(50.0, -30.0), velocity=(0.0, 1.0))
    r = plan_delay(PATH, 2.0, 1.0, [crossing], margin=3.0)
    assert r.status == "arrived" and r.min_clearance >= 3.0 - 1e-9
    assert r.delay_steps > plan_delay(PATH, 2.0, 1.0, [crossing]).delay_steps


def test_no_safe_delay_reports_the_best_delay_and_the_collision():
    blocker = Mover("sitter", 5.0, np.array([0.0]), np.array([[50.0, 0.0]]), True)  # never moves
    r = plan_delay(PATH, 2.0, 5.0, [blocker], d_max=20)
    assert r.status == "no_safe_schedule" and r.collided and r.min_clearance == pytest.approx(-10.0)
    assert r.delay_steps == 0  # every delay meets the sitter alike: the earliest
    assert_delay_choice(r, gaps_by_delay(PATH, 2.0, 5.0, [blocker], 20),
                        tolerance(PATH, [blocker]))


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

def assert_wait_run(result, path, speed, radius, movers, t_max):
    """A wait schedule judged from its rows alone: it starts at S at t = 0, moves along the
    path and never back, never faster than `speed`, arrives at G within the budget, and its
    clearance, recomputed by the tests' exact judge and bounded by fine sampling, is the one
    reported (and, when it arrived, keeps clear of every mover)."""
    t, xy = rows_of(result)
    assert t[0] == 0.0 and np.allclose(xy[0], path[0]) and np.allclose(xy[-1], path[-1])
    assert t[-1] == pytest.approx(result.arrival_time, abs=1e-12)
    moved = np.hypot(*np.diff(xy, axis=0).T)
    # rows are rounded to 1e-12 (of a step, here): only a sub-tolerance move shares a time
    assert np.all((np.diff(t) > 0) | ((np.diff(t) == 0) & (moved <= 2e-12 * speed)))
    assert np.all(moved <= speed * np.diff(t) * (1 + 1e-9) + 1e-9)
    line, arc = LineString(path), np.concatenate([[0.0], np.cumsum(moved)])
    scale = 1e-9 * max(line.length, 1.0)
    # forward along the path: the distance travelled is where on the path each row is
    on_path = shapely.line_interpolate_point(line, arc)
    assert shapely.distance(shapely.points(xy), on_path).max() < 1e3 * scale
    # the whole way; a corner within the scene's tolerance of the next leg may be skipped,
    # which shortens it by up to twice that (hypothesis, deep: a 1e-9 turn back on a 1 m path).
    # The length by hypot: GEOS squares the legs, which loses digits on a path 5e-161 long
    tol = tolerance(path, movers)
    length = float(np.hypot(*np.diff(path, axis=0).T).sum())
    assert arc[-1] == pytest.approx(length, rel=1e-9, abs=3 * tol * (len(path) - 2))
    assert result.arrival_time <= t_max + 1e-9 or result.status != "arrived"
    exact = gap_of(t, xy, movers, radius)
    sampled, slack = sampled_gap(t, xy, [walk_of_mover(m) for m in movers], radius, 0.05)
    assert exact <= sampled + 1e-9 and sampled - exact <= slack + 1e-9
    assert result.min_clearance == pytest.approx(exact, abs=1e-9 * max(1.0, abs(exact)))
    if result.status == "arrived":
        assert sampled >= -tol and exact >= -tol and not result.collided
    else:
        assert result.collided == (exact < -tol)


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
        assert_wait_run(by_wait, path, 4.0, 10.0, movers, 3000)
    assert wins > 0


def test_wait_steps_forward_when_no_start_delay_is_safe():
    across = Mover.linear("across", 2.0, p0=(50.0, -25.0), velocity=(0.0, 1.0))  # at X near t=25
    through_start = Mover.linear("start", 2.0, p0=(0.0, -8.0), velocity=(0.0, 2.0))  # at S at t=4
    movers = [across, through_start]
    gaps = gaps_by_delay(PATH, 2.0, 2.0, movers, 200)
    assert gaps.max() < 0  # no start delay is safe, by the brute force
    assert plan_delay(PATH, 2.0, 2.0, movers, d_max=200).status == "no_safe_schedule"
    r = plan_wait(PATH, 2.0, 2.0, movers, t_max=250)
    assert r.status == "arrived" and r.policy == "wait" and not r.collided
    assert r.arrival_time < 70.0
    assert_wait_run(r, PATH, 2.0, 2.0, movers, 250)


@given(crossings())
@example((np.array([[0.0, 1.0], [0.0, 0.0], [0.0, 1e-9]]), 1.0, 0.0,
          [Mover.linear("m0", 0.0, (0.0, 1.0), (0.0, 0.0))], 0))  # a corner 1e-9 off its leg
def test_property_wait_is_safe_by_an_independent_judge(case):
    path, speed, radius, movers, budget = case
    length = float(np.hypot(*np.diff(path, axis=0).T).sum())
    t_max = budget + length / speed
    by_delay = plan_delay(path, speed, radius, movers, d_max=budget)
    r = plan_wait(path, speed, radius, movers, t_max=t_max, by_delay=by_delay)
    assert_wait_run(r, path, speed, radius, movers, t_max)
    if by_delay.status == "arrived":
        assert r.status == "arrived" and r.arrival_time <= by_delay.arrival_time + 1e-9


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
            exact = gap_of(*timed_path(path, 4.0, r.delay_steps), movers, 10.0)
            assert r.min_clearance == pytest.approx(exact, abs=1e-9)
            assert r.collided == (exact < -tolerance(path, movers))
            assert r.arrival_time == pytest.approx(r.delay_steps + LineString(path).length / 4)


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


def test_wait_never_arrives_after_its_budget():
    # found by the property test above (hypothesis, 2026-12-24): the search ran whole layers
    # of half a step up to the budget, so its earliest way arrived at 18.99 against a budget
    # of 18.85 steps and was returned as "arrived"; now there is no schedule within it
    path = np.array([[5.0, 8.0], [1.0, 1.0], [0.0, 17.0]])
    movers = [Mover("m0", 4.0, np.array([0.0, 1.0]), np.array([[-14.5, 3.5], [-13.5, 4.5]])),
              Mover("m1", 0.0, np.array([0.0, 1.0]), np.array([[6.0, 3.0], [6.0, 4.0]]))]
    t_max = 6 + float(np.hypot(*np.diff(path, axis=0).T).sum()) / 1.875
    r = plan_wait(path, 1.875, 2.0, movers, t_max=t_max)
    assert r.status == "no_safe_schedule" or r.arrival_time <= t_max + 1e-9
    assert_wait_run(r, path, 1.875, 2.0, movers, t_max)
    roomier = plan_wait(path, 1.875, 2.0, movers, t_max=t_max + 1.0)
    assert roomier.status == "arrived" and t_max < roomier.arrival_time <= t_max + 1.0
