"""The study in docs/study/ is reproducible from what is committed: its report is rendered from
its summary.json (every number in it is one of the summary's), and the small config, run
afresh from the committed config.yaml, keeps every invariant the committed summary claims."""

from __future__ import annotations

import json
import re
from pathlib import Path

import yaml

from bitangent.study.config import ExperimentConfig
from bitangent.study.report import REPORT, render
from bitangent.study.runner import run_experiment
from bitangent.study.stats import summarise

STUDY = Path(__file__).resolve().parents[1] / "docs" / "study"
NUMBER = re.compile(r"(?<![\w.])-?\d+(?:\.\d+)?(?:e[-+]?\d+)?(?![\w.])")
FORMATS = (".0f", ".1f", ".2f", ".3f", ".4f", ".2g")


def _numbers(value):
    if isinstance(value, bool):
        return
    if isinstance(value, (int, float)):
        yield value
    elif isinstance(value, dict):
        for v in value.values():
            yield from _numbers(v)
    elif isinstance(value, list):
        for v in value:
            yield from _numbers(v)


def _spellings(summary) -> set[str]:
    out = set()
    for x in _numbers(summary):
        out.add(str(x))
        out.update(format(x, spec) for spec in FORMATS)
    return out


def _reported_numbers(report: str) -> list[str]:
    """Numbers in table rows and after an invariant's name; headings and labels are words."""
    found, lines = [], report.split("# Study summary", 1)[1].splitlines()[1:]
    for line, after in zip(lines, lines[1:] + [""]):
        if line.startswith("|") and not after.startswith("|---") and "---" not in line:
            found += NUMBER.findall(line)
        elif line.startswith("- "):
            found += NUMBER.findall(line.rsplit(":", 1)[1])
    return found


def _summary() -> dict:
    return json.loads((STUDY / "summary.json").read_text(encoding="utf-8"))


def test_the_committed_report_is_rendered_from_the_committed_summary():
    assert (STUDY / REPORT).read_text(encoding="utf-8") == render(STUDY)


def test_every_number_in_the_report_is_in_the_summary():
    spelled = _spellings(_summary())
    numbers = _reported_numbers(render(STUDY))
    assert len(numbers) > 100
    missing = [n for n in numbers if n not in spelled]
    assert not missing, f"numbers in the report that are not in summary.json: {missing[:10]}"


def test_a_number_not_in_the_summary_is_caught():
    report = render(STUDY)
    row = next(line for line in report.splitlines() if line.startswith("| 2 | 2 | pst"))
    forged = report.replace(row, row.replace("|", "| 123456.7 |", 1), 1)
    assert "123456.7" in _reported_numbers(forged)
    assert "123456.7" not in _spellings(_summary())


def test_a_fresh_small_run_of_the_committed_config_keeps_its_invariants():
    committed = yaml.safe_load((STUDY / "config.yaml").read_text(encoding="utf-8"))
    cfg = ExperimentConfig.from_dict({**committed, "seeds": 4, "n_dynamic": [2, 6],
                                      "figures": False, "bootstrap": 200})
    fresh = summarise(run_experiment(cfg, jobs=1, progress=False), cfg)["invariants"]
    claimed = _summary()["invariants"]
    assert set(fresh) == set(claimed)
    for name, inv in claimed.items():
        if inv["holds"]:
            assert fresh[name]["holds"], f"{name}: holds in the committed run, not afresh"


def test_the_commit_it_ran_on_is_recorded():
    assert re.fullmatch(r"[0-9a-f]{7,40}", (STUDY / "commit").read_text().strip())
