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


def test_sigterm_stops_a_study_and_its_workers_and_it_resumes_saying_so(tmp_path):
    # a batch scheduler's or `timeout`'s SIGTERM: the command exits 143 with no worker left
    # running (they went on with PPID 1), the rows so far kept; the rerun says it resumes
    import os
    import signal
    import subprocess
    import sys
    import time
    config = tmp_path / "c.yaml"
    config.write_text("seeds: 150\nn_static: [2, 4]\nn_dynamic: [2, 4, 6]\n"
                      "planners: [pst, vct]\npolicies: [delay, wait]\nfigures: false\n")
    out = tmp_path / "o"
    argv = [sys.executable, "-m", "bitangent", "experiment", "--config", str(config),
            "--out", str(out), "--jobs", "2"]
    proc = subprocess.Popen(argv + ["--quiet"], stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    partial = out / "rows.partial.jsonl"
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and (not partial.exists()
                                           or partial.read_text().count("\n") < 3):
        time.sleep(0.1)
    children = [int(p) for p in subprocess.run(["pgrep", "-P", str(proc.pid)],
                                               capture_output=True, text=True).stdout.split()]
    assert len(children) >= 2 and proc.poll() is None
    proc.send_signal(signal.SIGTERM)
    assert proc.wait(timeout=30) == 143
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline and any(os.path.exists(f"/proc/{c}") for c in children):
        time.sleep(0.1)
    assert not any(os.path.exists(f"/proc/{c}") for c in children)
    done = partial.read_text().count("\n") - 1
    assert done >= 2
    rerun = subprocess.run(argv, capture_output=True, text=True, timeout=600)
    assert rerun.returncode == 0 and "resuming: " in rerun.stderr
