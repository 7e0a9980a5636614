"""Who closed the gap: a collision is *caused* when, during the overlap, the gap was closing
while the robot moved towards the person; *suffered* when it stood still or moved away; and the online robot's own rule
that it never moves into a predicted disc (`online.gaps.step_allowed`)."""

import numpy as np
import pytest

from bitangent.motion import Mover, Trajectory
from bitangent.online import PREDICTORS, Sighting, predict_people
from bitangent.online.gaps import step_allowed
from bitangent.run.crowd_metrics import collisions

R = 0.3  # the robot's radius; every person below has 0.25


def walker(x0, vx, y=0.0):
    """A person at x0 at step 0, walking vx metres per step along y, recorded steps 0..40."""
    t = np.array([0.0, 40.0])
    return Mover("p", 0.25, t, np.array([[x0, y], [x0 + 40 * vx, y]]), extrapolate=False)


def robot(x0, x1, steps=10.0, y=0.0):
    """From x0 to x1 in `steps` steps, then standing there until step 45."""
    return Trajectory(np.array([0.0, steps, 45.0]), np.array([[x0, y], [x1, y], [x1, y]]))


def test_the_robot_driving_into_a_person_causes_the_collision():
    assert collisions(robot(0, 5), [walker(3, 0.0)], R) == (["p"], [])


def test_a_person_walking_into_a_standing_robot_is_suffered():
    assert collisions(robot(0, 0), [walker(3, -0.2)], R) == ([], ["p"])


def test_a_faster_person_overtaking_a_robot_that_moves_away_is_suffered():
    # the robot flees along +x at 0.1 m/step; the person comes from behind at 0.3 m/step and
    # walks on through it: once past, the robot moves towards them but the gap is opening
    assert collisions(robot(0, 4, steps=40), [walker(-3, 0.3)], R) == ([], ["p"])


def test_moving_sideways_into_a_person_who_walks_past_is_caused():
    # the robot steps into the lane of a person walking along y = 0.5; it moves up, towards
    # them, while they overlap: caused, even though the person also moves
    person = Mover("p", 0.25, np.array([0.0, 40.0]), np.array([[-4, 0.5], [12, 0.5]]), False)
    traj = Trajectory(np.array([0.0, 10.0, 45.0]), np.array([[0, -1.0], [0, 0.2], [0, 0.2]]))
    assert collisions(traj, [person], R) == (["p"], [])


def test_no_overlap_no_collision_and_a_near_miss_is_not_one():
    assert collisions(robot(0, 5), [walker(3, 0.0, y=0.56)], R) == ([], [])
    assert collisions(robot(0, 5), [walker(3, 0.0, y=0.54)], R) == (["p"], [])


# -- the robot's rule for one step -------------------------------------------------------------

def seen_at(x, vx, y=0.0, now=1.0):
    """A person seen at now - 0.4 and now, walking vx m/s along y."""
    s = Sighting("p", 0.25, np.array([now - 0.4, now]),
                 np.array([[x - 0.4 * vx, y], [x, y]]))
    return predict_people([s], now, PREDICTORS["smooth"])


STEPS = np.array([[0.12, 0.0], [-0.12, 0.0], [0.0, 0.12], [0.0, 0.0]])  # +x, -x, +y, stay


def test_a_step_is_allowed_when_clear_or_away_never_towards():
    people = seen_at(0.6, 0.0)  # 0.6 m ahead on +x, standing: +x and +y touch it
    assert step_allowed((0, 0), STEPS, people, 1.0, 0.1, R).tolist() == [False, True, False, True]
    far = seen_at(3.0, 0.0)
    assert step_allowed((0, 0), STEPS, far, 1.0, 0.1, R).all()


def test_an_old_sighting_grows_the_disc_that_the_step_must_clear():
    fresh = seen_at(1.2, 0.0, now=1.0)
    stale = seen_at(1.2, 0.0, now=0.2)  # the same person, last seen 0.8 s before now = 1.0
    step = np.array([[0.12, 0.0]])
    assert step_allowed((0, 0), step, fresh, 1.0, 0.1, R)[0]
    assert not step_allowed((0, 0), step, stale, 1.0, 0.1, R)[0]


@pytest.mark.parametrize("vx", [0.0, -1.0])
def test_inside_someone_s_disc_only_a_step_away_from_every_centre_they_may_have_is_allowed(vx):
    people = seen_at(0.45, vx)  # overlapping the robot's disc already
    allowed = step_allowed((0, 0), STEPS, people, 1.0, 0.1, R)
    assert allowed.tolist() == [False, True, False, True]


@pytest.mark.parametrize("name, sigma", [("last2", 0.79), ("smooth", 0.72)])
def test_a_predicted_disc_grows_from_the_last_sighting_at_the_fitted_rate(name, sigma):
    # seen at 0 and 0.4 s; at now = 0.5 the disc 1 s after the sighting is sigma m wider
    # (docs/crowds.md's fits), capped where asked, and a person seen once grows at 1.6 m/s
    s = Sighting("p", 0.25, np.array([0.0, 0.4]), np.array([[0.0, 0.0], [0.4, 0.0]]))
    people = predict_people([s], 0.5, PREDICTORS[name])
    assert people.radii(np.array([[0.4, 1.4]]))[0] == pytest.approx([0.25, 0.25 + sigma])
    assert people.capped(0.5).radii(np.array([[1.4]]))[0, 0] == pytest.approx(0.25 + sigma / 2)
    once = predict_people([s], 0.2, PREDICTORS[name])
    assert once.radii(np.array([[1.0]]))[0, 0] == pytest.approx(0.25 + 1.6)


def test_the_predicted_gap_over_the_horizon_takes_each_disc_at_its_largest():
    # a robot waiting out the horizon 2 m from someone standing, last seen at 0: the least
    # gap is at the horizon's end, the disc grown for 3 s (computed here, not by gaps.py)
    from bitangent.online.gaps import delay_gaps
    s = Sighting("p", 0.25, np.array([-0.4, 0.0]), np.array([[0.0, 2.0], [0.0, 2.0]]))
    people = predict_people([s], 0.0, PREDICTORS["smooth"])
    gap = delay_gaps([(0, 0), (10, 0)], 1.0, R, people, 0.0, np.array([30]), 0.1, 3.0)[0]
    assert gap == pytest.approx(2.0 - R - 0.25 - 0.72 * 3.0, abs=1e-9)
    # leaving at once along +x: the gap at each instant, sampled finely, is never smaller
    gap = delay_gaps([(0, 0), (10, 0)], 1.0, R, people, 0.0, np.array([0]), 0.1, 3.0)[0]
    t = np.linspace(0.0, 3.0, 3001)
    sampled = np.hypot(t, 2.0) - R - 0.25 - 0.72 * t
    assert gap <= sampled.min() + 1e-9


def test_personal_space_time_is_the_time_someone_is_within_half_a_metre():
    # a person walking past a standing robot 1 m to its side at 1 m/s: within 0.5 m of its
    # disc while sqrt(x^2 + 1) < 0.3 + 0.25 + 0.5, for 2 sqrt(1.05^2 - 1) seconds
    from bitangent.run.crowd_metrics import crowd_metrics
    person = Mover("p", 0.25, np.array([0.0, 100.0]), np.array([[-5.0, 1.0], [5.0, 1.0]]),
                   extrapolate=False)
    standing = Trajectory(np.array([0.0, 100.0]), np.array([[0.0, 0.0], [0.0, 0.0]]))
    fields = crowd_metrics(standing, (person,), R, 0.1, True, np.inf)
    assert fields["personal_space_time"] == pytest.approx(2 * np.sqrt(1.05 ** 2 - 1), abs=0.04)
    assert fields["caused_collisions"] == fields["suffered_collisions"] == 0


def test_a_person_whose_track_begins_at_the_robot_is_marked_as_appeared_into():
    # the robot drives along y = 0 at 0.1 m a step (dt 0.1 s) and meets three standing
    # people, each when their track has just begun: A at once, D 0.05 s later, C 0.3 s later
    # (overlap from x = 2.45, step 24.5; C's track begins at step 21.5). Within 0.2 s is
    # appeared; every one of them still counts as a collision
    from bitangent.run.crowd_metrics import crowd_metrics

    def standing(pid, x, first):
        return Mover(pid, 0.25, np.array([first, 90.0]), np.array([[x, 0.0], [x, 0.0]]),
                     extrapolate=False)
    people = (standing("A", 5.2, 50.0), standing("C", 3.0, 21.5), standing("D", 7.0, 64.0))
    drive = Trajectory(np.array([0.0, 100.0]), np.array([[0.0, 0.0], [10.0, 0.0]]))
    fields = crowd_metrics(drive, people, R, 0.1, True, np.inf)
    assert sorted(fields["caused_by"]) == ["A", "C", "D"]
    assert fields["appeared_into"] == ["A", "D"]
