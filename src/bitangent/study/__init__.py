"""The paper's study (the `study` extra): seeded scenes, rows, statistics, figures."""

from .config import ABLATIONS, ExperimentConfig
from .main import main_experiment, run_study
from .outputs import write_csv, write_outputs
from .runner import COLUMNS, CPU_COLUMNS, row_of, run_experiment, scene_for, seed_rows

__all__ = ["ExperimentConfig", "ABLATIONS", "run_experiment", "seed_rows", "scene_for",
           "row_of", "write_csv", "write_outputs", "run_study", "main_experiment", "COLUMNS",
           "CPU_COLUMNS"]
