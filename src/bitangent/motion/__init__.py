"""Motion in time: movers, the robot's trajectory, the exact clearance between them, and the
timing policies that choose when the robot moves along a fixed path. Unit: steps."""

from .clearance import Clearance, clearance, conflicts, scene_tolerance
from .delay import plan_delay
from .movers import Mover, Trajectory
from .paper import plan_paper
from .policies import POLICIES, POLICY_HELP, check_timing, time_path
from .schedule import ScheduleResult, reverified
from .wait import plan_wait

__all__ = ["Mover", "Trajectory", "Clearance", "clearance", "conflicts", "scene_tolerance",
           "ScheduleResult", "reverified", "plan_delay", "plan_wait", "plan_paper", "POLICIES",
           "POLICY_HELP", "time_path", "check_timing"]
