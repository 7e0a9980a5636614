"""`bitangent experiment`: run the grid, write its outputs, print the headline."""

from __future__ import annotations

import os
import signal
import sys
import threading
import time
from dataclasses import asdict

from ..errors import OutputError, require
from .config import ABLATIONS, ExperimentConfig
from .outputs import write_outputs
from .resume import PARTIAL, Progress
from .runner import check_executor, run_experiment, sort_key
from .scenes import count
from .stats import headline

__all__ = ["run_study", "main_experiment", "check_run", "check_executor"]


def run_study(cfg: ExperimentConfig, out_dir, jobs: int | None = None,
              progress: bool = True, executor: str = "local",
              scheduler: str | None = None) -> tuple[list[dict], dict]:
    """Run the grid and write every output into `out_dir`; returns (rows, summary).

    `jobs` (None: all cores), `out_dir` and the executor are checked before any work."""
    check_run(jobs, out_dir)
    check_executor(executor, scheduler)
    _require_study_extra(cfg, progress)
    os.makedirs(out_dir, exist_ok=True)
    saved = Progress(out_dir, cfg.to_dict())  # rows of an interrupted run are not redone
    if saved.rows and progress:
        print(f"resuming: {len(saved.seeds_done)} seeds done before, read from "
              f"{os.path.join(out_dir, PARTIAL)}", file=sys.stderr)
    rows = saved.rows + run_experiment(cfg, jobs, progress, executor=executor,
                                       scheduler=scheduler, done=saved.add,
                                       skip=saved.seeds_done)
    rows.sort(key=sort_key)
    summary = write_outputs(rows, cfg, out_dir)
    saved.finish()
    return rows, summary


def check_run(jobs, out_dir, flags: tuple[str, str] = ("jobs", "out_dir")) -> None:
    """Refuse a number of worker processes below 1, and an output folder that is a file or
    whose parent folder is missing (the folder itself is made if missing)."""
    if jobs is not None:
        count(jobs, flags[0], 1)
    out_dir = os.fspath(out_dir)
    parent = os.path.dirname(os.path.abspath(out_dir))
    if os.path.exists(out_dir) and not os.path.isdir(out_dir):
        raise OutputError(f"{flags[1]} {out_dir}: is a file, not a folder")
    if not os.path.isdir(parent):
        raise OutputError(f"{flags[1]} {out_dir}: its parent folder {parent} does not exist")


def _require_study_extra(cfg: ExperimentConfig, progress: bool = True) -> None:
    """Say which extra is missing before the grid runs, not after it (which can take hours)."""
    if progress:
        require("tqdm", "study", "the study's progress bar")
    require("scipy.stats", "study", "the study's statistics")
    if cfg.figures:
        require("matplotlib", "study", "the study's figures (or figures: false in the config)")


def main_experiment(config_path=None, seeds=None, jobs=None, out_dir="study_results",
                    ablations: bool = False, paper_literal: bool = False,
                    executor: str = "local", scheduler: str | None = None,
                    design: str | None = None, quiet: bool = False) -> int:
    """The `bitangent experiment` command: run, write, print a short summary; exit code 0/1.
    Every argument is checked, named by its flag, before any work. The progress bar (on
    stderr, only if it is a terminal) is off with `quiet`."""
    if seeds is not None:
        count(seeds, "--seeds", 1)
    check_run(jobs, out_dir, ("--jobs", "--out"))
    check_executor(executor, scheduler)
    cfg = ExperimentConfig.from_file(config_path) if config_path else ExperimentConfig()
    changes = {**asdict(cfg), **({"seeds": seeds} if seeds is not None else {}),
               **({"ablations": tuple(ABLATIONS)} if ablations else {}),
               **({"paper_literal": True} if paper_literal else {}),
               **({"design": design} if design else {})}
    cfg = ExperimentConfig(**changes)
    # SIGTERM (a batch scheduler, `timeout`) unwinds as Ctrl-C does: the workers are stopped
    # and the rows so far stay in rows.partial.jsonl, which a rerun picks up
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGTERM, lambda number, frame: sys.exit(128 + number))
    t0 = time.perf_counter()
    rows, summary = run_study(cfg, out_dir, jobs, progress=not quiet, executor=executor,
                              scheduler=scheduler)
    print(headline(summary))
    print(f"{len(rows)} rows in {time.perf_counter() - t0:.1f} s -> {os.path.abspath(out_dir)}")
    return 0 if all(c["holds"] for c in summary["invariants"].values()) else 1
