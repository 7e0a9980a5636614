"""Each run in docs/study/<run>/ is reproducible from what is committed: its report is rendered
from its summary.json (every number in it is one of the summary's), and a small run of its
committed config.yaml, made afresh, keeps every invariant the committed summary claims."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest
import yaml

from bitangent.study.config import ExperimentConfig
from bitangent.study.document import RUNS
from bitangent.study.report import REPORT, render
from bitangent.study.runner import run_experiment
from bitangent.study.stats import summarise
from study_numbers import NUMBER, spellings

STUDIES = Path(__file__).resolve().parents[1] / "docs" / "study"
COMMITTED = [name for name in RUNS if (STUDIES / name / "summary.json").is_file()]
STUDY = STUDIES / "default-200"


def _spellings(summary) -> set[str]:
    return spellings(summary)


def _reported_numbers(report: str) -> list[str]:
    """Numbers in table rows and after an invariant's name; headings and labels are words."""
    found, lines = [], report.split("# Study summary", 1)[1].splitlines()[1:]
    for line, after in zip(lines, lines[1:] + [""]):
        if line.startswith("|") and not after.startswith("|---") and "---" not in line:
            found += NUMBER.findall(line)
        elif line.startswith("- "):
            found += NUMBER.findall(line.rsplit(":", 1)[1])
    return found


def _summary(study=STUDY) -> dict:
    return json.loads((study / "summary.json").read_text(encoding="utf-8"))


@pytest.mark.parametrize("name", COMMITTED)
def test_the_committed_report_is_rendered_from_the_committed_summary(name):
    assert (STUDIES / name / REPORT).read_text(encoding="utf-8") == render(STUDIES / name)


@pytest.mark.parametrize("name", COMMITTED)
def test_every_number_in_the_report_is_in_the_summary(name):
    spelled = _spellings(_summary(STUDIES / name))
    numbers = _reported_numbers(render(STUDIES / name))
    assert len(numbers) > 50
    missing = [n for n in numbers if n not in spelled]
    assert not missing, f"numbers in the report that are not in summary.json: {missing[:10]}"


def test_a_number_not_in_the_summary_is_caught():
    report = render(STUDY)
    row = next(line for line in report.splitlines() if line.startswith("| 2 | 2 | pst"))
    forged = report.replace(row, row.replace("|", "| 123456.7 |", 1), 1)
    assert "123456.7" in _reported_numbers(forged)
    assert "123456.7" not in _spellings(_summary())


@pytest.mark.parametrize("name", [n for n in ("default-200", "independent", "bounce",
                                            "people-polygon") if n in COMMITTED])
def test_a_fresh_small_run_of_the_committed_config_keeps_its_invariants(name):
    committed = yaml.safe_load((STUDIES / name / "config.yaml").read_text(encoding="utf-8"))
    cfg = ExperimentConfig.from_dict({**committed, "seeds": 3, "n_dynamic": [2, 6],
                                      "figures": False, "bootstrap": 200})
    fresh = summarise(run_experiment(cfg, jobs=1, progress=False), cfg)["invariants"]
    claimed = _summary(STUDIES / name)["invariants"]
    assert set(fresh) == set(claimed)
    for name, inv in claimed.items():
        if inv["holds"]:
            assert fresh[name]["holds"], f"{name}: holds in the committed run, not afresh"


@pytest.mark.parametrize("name", COMMITTED)
def test_the_commit_it_ran_on_is_recorded(name):
    assert re.fullmatch(r"[0-9a-f]{7,40}", (STUDIES / name / "commit").read_text().strip())


def test_the_regenerators_refuse_a_folder_without_its_runs(tmp_path, capsys):
    # a typo in the folder wrote a page of empty tables (exit 0); the report left an empty
    # report.md and a traceback
    from bitangent.study import document, report
    out = tmp_path / "study.md"
    assert document.main([str(tmp_path / "docs" / "sutdy"), str(out)]) == 2
    assert "no study run in it" in capsys.readouterr().err and not out.exists()
    assert report.main([str(tmp_path)]) == 2
    assert "summary.json" in capsys.readouterr().err
    assert not (tmp_path / "report.md").exists()
