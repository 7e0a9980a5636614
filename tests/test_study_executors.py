"""The study's executors and presets: a Dask cluster gives the rows the local processes give
(apart from CPU times), and `experiment --paper-literal` runs end to end."""

from __future__ import annotations

import csv
import json

import pytest

from bitangent.cli import main
from bitangent.study.config import ExperimentConfig
from bitangent.study.runner import CPU_COLUMNS, run_experiment

SMALL = dict(seeds=3, n_static=(2,), n_dynamic=(2, 4), figures=False, bootstrap=200)


def _without_cpu(rows):
    return [{k: v for k, v in r.items() if k not in CPU_COLUMNS} for r in rows]


def test_dask_rows_equal_local_rows():
    distributed = pytest.importorskip("dask.distributed")
    cfg = ExperimentConfig(**SMALL)
    local = run_experiment(cfg, jobs=1, progress=False)
    with distributed.LocalCluster(n_workers=2, processes=False, threads_per_worker=1,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        remote = run_experiment(cfg, jobs=2, progress=False, executor="dask", scheduler=client)
    assert len(remote) == len(local) > 0
    assert _without_cpu(remote) == _without_cpu(local)


def test_skipped_seeds_are_not_run_and_each_chunk_is_handed_over():
    cfg = ExperimentConfig(**SMALL)
    handed = []
    rows = run_experiment(cfg, jobs=1, progress=False, done=handed.append, skip={0, 2})
    assert {r["seed"] for r in rows} == {1}
    assert sum(map(len, handed)) == len(rows)


@pytest.mark.parametrize("args, words", [
    (["--scheduler", "tcp://127.0.0.1:1"], "--scheduler needs --executor dask"),
    (["--executor", "spark"], "--executor"),
])
def test_bad_executor_flags_exit_2(args, words, tmp_path, capsys):
    assert main(["experiment", "--out", str(tmp_path / "o"), *args]) == 2
    assert words in capsys.readouterr().err


def test_experiment_paper_literal_runs_and_reports_its_failures(tmp_path, capsys):
    config = tmp_path / "small.json"
    config.write_text(json.dumps({**SMALL, "n_static": [2], "n_dynamic": [2, 4]}))
    out = tmp_path / "literal"
    code = main(["experiment", "--config", str(config), "--paper-literal", "--jobs", "1",
                 "--out", str(out)])
    assert code == 0, capsys.readouterr()
    with open(out / "rows.csv", encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    assert {r["policy"] for r in rows} >= {"paper_straight", "delay"}
    trees = [r for r in rows if r["planner"] in ("pst", "vct")]
    # eqs. 1-4 as printed never let a branch that turned at an obstacle see the goal
    assert all(r["static_status"] == "no_path" for r in trees if r["direct_blocked"] == "true")
    summary = json.loads((out / "summary.json").read_text(encoding="utf-8"))
    assert all(c["holds"] for c in summary["invariants"].values())
    assert "paper_literal: true" in (out / "config.yaml").read_text(encoding="utf-8")


def test_an_interrupted_study_resumes_without_redoing_its_rows(tmp_path, monkeypatch):
    from bitangent.study import main as study_main, runner

    cfg = ExperimentConfig(**{**SMALL, "seeds": 4})
    real, ran = runner.seed_rows, []

    def flaky(index, c):
        if index == 2 and not ran.count("stop"):
            ran.append("stop")
            raise KeyboardInterrupt
        ran.append(index)
        return real(index, c)

    monkeypatch.setattr(runner, "seed_rows", flaky)
    out = tmp_path / "study"
    with pytest.raises(KeyboardInterrupt):
        study_main.run_study(cfg, out, jobs=1, progress=False)
    assert (out / "rows.partial.jsonl").exists() and ran == [0, 1, "stop"]
    rows, _ = study_main.run_study(cfg, out, jobs=1, progress=False)
    assert ran[3:] == [2, 3]  # seeds 0 and 1 were not run again
    assert not (out / "rows.partial.jsonl").exists()
    assert _without_cpu(rows) == _without_cpu(run_experiment(cfg, jobs=1, progress=False))
