"""Among people, online: observe the past, predict, replan timing and path every step.
Seconds throughout (the motion layer's steps only inside its calls)."""

from .evaluate import evaluate_predictors
from .predict import PREDICTORS, Predictor
from .replan import HORIZON, OnlineRun, run_online
from .sightings import Sighting, predict_people, sightings_of
from .trace import StepRecord

__all__ = ["PREDICTORS", "Predictor", "evaluate_predictors", "run_online", "OnlineRun",
           "HORIZON", "Sighting", "predict_people", "sightings_of", "StepRecord"]
