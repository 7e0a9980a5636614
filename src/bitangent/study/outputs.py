"""What a study writes: rows.csv, config.yaml, summary.json, summary.md and the figures."""

from __future__ import annotations

import csv
import json
import os

import numpy as np
import yaml

from ..errors import require
from .config import ExperimentConfig
from .runner import COLUMNS
from .stats import summarise, summary_markdown

__all__ = ["write_csv", "write_outputs"]


def _cell(value) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return format(value, ".10g")
    return str(value)


def write_csv(rows: list[dict], path) -> None:
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f, lineterminator="\n")
        writer.writerow(COLUMNS)
        writer.writerows([_cell(row.get(k)) for k in COLUMNS] for row in rows)


def write_outputs(rows: list[dict], cfg: ExperimentConfig, out_dir) -> dict:
    """rows.csv, config.yaml, summary.json, summary.md and (with cfg.figures) figures/."""
    os.makedirs(out_dir, exist_ok=True)
    write_csv(rows, os.path.join(out_dir, "rows.csv"))
    with open(os.path.join(out_dir, "config.yaml"), "w", encoding="utf-8") as f:
        yaml.safe_dump(cfg.to_dict(), f, sort_keys=False)
    summary = summarise(rows, cfg)
    with open(os.path.join(out_dir, "summary.json"), "w", encoding="utf-8") as f:
        json.dump(summary, f, indent=1, allow_nan=False, default=_json_default)
    with open(os.path.join(out_dir, "summary.md"), "w", encoding="utf-8") as f:
        f.write(summary_markdown(summary))
    if cfg.figures:
        require("matplotlib", "plot", "the study's figures (or figures: false)")
        from .figures import write_figures  # imported only when pictures are wanted

        write_figures(rows, summary, cfg, os.path.join(out_dir, "figures"))
    return summary


def _json_default(value):
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"not JSON serialisable: {value!r}")
