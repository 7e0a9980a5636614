"""`bitangent experiment`: run the grid, write its outputs, print the headline."""

from __future__ import annotations

import os
import time
from dataclasses import asdict

from ..errors import require
from .config import ABLATIONS, ExperimentConfig
from .outputs import write_outputs
from .runner import run_experiment
from .stats import headline

__all__ = ["run_study", "main_experiment"]


def run_study(cfg: ExperimentConfig, out_dir, jobs: int | None = None,
              progress: bool = True) -> tuple[list[dict], dict]:
    """Run the grid and write every output into `out_dir`; returns (rows, summary)."""
    _require_study_extra(cfg)
    rows = run_experiment(cfg, jobs, progress)
    return rows, write_outputs(rows, cfg, out_dir)


def _require_study_extra(cfg: ExperimentConfig) -> None:
    """Say which extra is missing before the grid runs, not after it (which can take hours)."""
    require("tqdm", "study", "the study's progress bar")
    require("scipy.stats", "study", "the study's statistics")
    if cfg.figures:
        require("matplotlib", "study", "the study's figures (or figures: false in the config)")


def main_experiment(config_path=None, seeds=None, jobs=None, out_dir="study_results",
                    ablations: bool = False) -> int:
    """The `bitangent experiment` command: run, write, print a short summary; exit code 0/1."""
    cfg = ExperimentConfig.from_file(config_path) if config_path else ExperimentConfig()
    changes = {**asdict(cfg), **({"seeds": seeds} if seeds else {}),
               **({"ablations": tuple(ABLATIONS)} if ablations else {})}
    cfg = ExperimentConfig(**changes)
    t0 = time.perf_counter()
    rows, summary = run_study(cfg, out_dir, jobs)
    print(headline(summary))
    print(f"{len(rows)} rows in {time.perf_counter() - t0:.1f} s -> {os.path.abspath(out_dir)}")
    return 0 if all(c["holds"] for c in summary["invariants"].values()) else 1
