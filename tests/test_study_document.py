"""docs/study.md is generated from the committed runs, and every number in it is one of theirs."""

from __future__ import annotations

import json
import re
from pathlib import Path

import yaml

from bitangent.study.document import load_runs, render_document
from bitangent.study.document_extra import load_rrtstar, load_sweep_timing
from study_numbers import NUMBER, spellings

ROOT = Path(__file__).resolve().parents[1]
STUDIES, DOCUMENT = ROOT / "docs" / "study", ROOT / "docs" / "study.md"
# numbers of the method, not of a run: the 95 % level, alpha, VCT's 64-gon, nice's niceness,
# the Dask scheduler's default port
CONSTANTS = {"95", "0.05", "64", "10", "8786"}


def _spellings() -> set[str]:
    out = set(CONSTANTS)
    extra = load_rrtstar(STUDIES)
    for run in [*load_runs(STUDIES).values(), *([extra] if extra else [])]:
        out |= spellings([run["summary"], run["config"], run["timing"]], percent=True)
    return out | spellings(load_sweep_timing(STUDIES) or {})


def _document_numbers(text: str) -> list[str]:
    text = re.sub(r"`[0-9a-f]{7,40}`", "", text)  # commits
    return NUMBER.findall(text)


def test_the_committed_document_is_what_the_committed_runs_render():
    assert DOCUMENT.read_text(encoding="utf-8") == render_document(STUDIES)


def test_every_number_in_the_document_is_in_a_committed_run():
    spelled, numbers = _spellings(), _document_numbers(DOCUMENT.read_text(encoding="utf-8"))
    assert len(numbers) > 200
    missing = sorted({n for n in numbers if n not in spelled})
    assert not missing, f"numbers in docs/study.md in no committed run: {missing[:10]}"


def test_a_forged_number_is_caught():
    forged = DOCUMENT.read_text(encoding="utf-8").replace("| `nested` |", "| `nested` | 4321.9 |", 1)
    assert "4321.9" in _document_numbers(forged) and "4321.9" not in _spellings()


def test_each_run_names_its_design_and_reading():
    for name, run in load_runs(STUDIES).items():
        summary = run["summary"]
        if "design" in summary:  # every run made since the designs exist
            assert summary["design"] == run["config"]["design"], name
            assert json.dumps(summary["reading"])
        assert yaml.safe_dump(run["config"])
