"""Optional dependencies: without an extra, the CLI and the library say which one to install.

Each CLI case runs `bitangent` in a fresh interpreter in which the packages named are made
unimportable, as they are after a plain `pip install .`.
"""

import json
import pathlib
import pkgutil
import re
import subprocess
import sys

import pytest

import bitangent

ROOT = pathlib.Path(__file__).resolve().parents[1]
SRC = pathlib.Path(bitangent.__file__).resolve().parent
OPTIONAL = ("matplotlib", "PIL", "scipy", "tqdm", "dask", "distributed")

# python -c PRELUDE BLOCKED [ARGS...]: hide the comma-separated packages, then run the CLI
PRELUDE = """
import sys

class Hide:
    blocked = set(sys.argv[1].split(","))

    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in self.blocked:
            raise ModuleNotFoundError(f"No module named {name!r}", name=name)

sys.meta_path.insert(0, Hide())
from bitangent.cli import main
sys.exit(main(sys.argv[2:]))
"""


def bitangent_without(blocked, *args, cwd=ROOT):
    return subprocess.run([sys.executable, "-c", PRELUDE, ",".join(blocked), *map(str, args)],
                          capture_output=True, text=True, timeout=120, cwd=cwd)


def assert_names_extra(out, extra: str):
    """Exit code 2, nothing on stdout, one line on stderr naming the extra, no traceback."""
    assert out.returncode == 2, out
    assert out.stdout == ""
    assert out.stderr.count("\n") == 1 and "Traceback" not in out.stderr, out.stderr
    assert out.stderr.startswith("bitangent: error: ")
    assert f"pip install 'bitangent[{extra}]'" in out.stderr


# -- the core needs no extra ---------------------------------------------------------------

def test_plan_needs_no_extra():
    out = bitangent_without(OPTIONAL, "plan", "examples/crate.json")
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("pst: solved")


def test_plan_json_needs_no_extra():
    out = bitangent_without(OPTIONAL, "plan", "examples/crate.json", "--json")
    assert out.returncode == 0, out.stderr
    assert json.loads(out.stdout)["status"] == "solved"


def test_every_module_imports_or_names_its_extra():
    """No module of bitangent fails with a bare ImportError when the extras are missing."""
    names = [m.name for m in pkgutil.walk_packages([str(SRC)], "bitangent.")
             if not m.name.endswith("__main__")]  # that one runs the CLI
    code = ("import importlib, sys\n"
            "from bitangent.errors import MissingExtraError\n"
            "bad = []\n"
            "for name in sys.argv[2:]:\n"
            "    try:\n"
            "        importlib.import_module(name)\n"
            "    except MissingExtraError:\n"
            "        pass\n"
            "    except ImportError as e:\n"
            "        bad.append(f'{name}: {e!r}')\n"
            "print(bad)\n")
    prelude = PRELUDE.split("from bitangent.cli")[0]
    out = subprocess.run([sys.executable, "-c", prelude + code, ",".join(OPTIONAL), *names],
                         capture_output=True, text=True, timeout=120, check=True)
    assert out.stdout.strip() == "[]"
    assert "bitangent.viz.plotting" in names and "bitangent.study.figures" in names


# -- pictures need the plot extra ----------------------------------------------------------

def test_plan_plot_names_the_plot_extra(tmp_path):
    picture = tmp_path / "x.png"
    assert_names_extra(bitangent_without(["matplotlib"], "plan", "examples/crate.json",
                                         "--plot", picture), "plot")
    assert not picture.exists()


def test_pillow_missing_also_names_the_plot_extra(tmp_path):
    out = bitangent_without(["PIL"], "plan", "examples/crate.json", "--plot", tmp_path / "x.png")
    assert_names_extra(out, "plot")
    assert "PIL" in out.stderr


@pytest.mark.parametrize("flag", ["--gif", "--frames"])
def test_simulate_pictures_name_the_plot_extra(tmp_path, flag):
    out = bitangent_without(["matplotlib"], "simulate", "src/bitangent/data/crossing.json",
                            flag, tmp_path / "run.out")
    assert_names_extra(out, "plot")


def test_demo_names_the_plot_extra(tmp_path):
    assert_names_extra(bitangent_without(["matplotlib"], "demo", "--out", tmp_path / "demo"),
                       "plot")


# -- the study needs the study extra, and says so before it runs ---------------------------

@pytest.mark.parametrize("missing", ["scipy", "tqdm", "matplotlib"])
def test_experiment_names_the_study_extra(tmp_path, missing):
    out = bitangent_without([missing], "experiment", "--config", "examples/study_small.yaml",
                            "--seeds", 2, "--out", tmp_path / "study")
    assert_names_extra(out, "study")
    assert not (tmp_path / "study").exists()


def test_a_quiet_study_needs_no_progress_bar(tmp_path):
    out = bitangent_without(["tqdm"], "experiment", "--config", "examples/study_small.yaml",
                            "--seeds", 2, "--out", tmp_path / "study", "--quiet")
    assert out.returncode == 0, out.stderr
    assert (tmp_path / "study").is_dir()


def test_the_dask_executor_names_the_dask_extra(tmp_path):
    out = bitangent_without(["dask", "distributed"], "experiment", "--config",
                            "examples/study_small.yaml", "--seeds", 2, "--executor", "dask",
                            "--out", tmp_path / "study")
    assert_names_extra(out, "dask")
    assert not (tmp_path / "study").exists()


# -- library pictures leave pyplot alone ---------------------------------------------------

def test_source_never_touches_pyplot_or_the_backend():
    pyplot_import = re.compile(r"^\s*(import matplotlib\.pyplot|from matplotlib\.pyplot import"
                               r"|from matplotlib import .*\bpyplot\b)", re.M)
    for path in SRC.rglob("*.py"):
        text = path.read_text(encoding="utf-8")
        assert "matplotlib.use(" not in text, path
        assert not pyplot_import.search(text), path


@pytest.fixture
def pyplot_on_another_backend():
    """pyplot imported (by the test only) and switched to a backend bitangent would not pick."""
    import matplotlib
    import matplotlib.pyplot as plt

    previous = matplotlib.get_backend()
    plt.close("all")
    plt.switch_backend("svg")
    yield matplotlib, plt
    plt.close("all")
    plt.switch_backend(previous)


def test_library_pictures_leave_pyplot_alone(pyplot_on_another_backend, tmp_path):
    from bitangent.study import ExperimentConfig
    from bitangent.study.figures import example_panels
    from bitangent.viz import animate, compare_figure, frames_figure

    matplotlib, plt = pyplot_on_another_backend
    scenario = bitangent.load(ROOT / "examples" / "crate.json")
    results = [bitangent.plan(scenario, p) for p in ("pst", "visibility")]
    compare_figure(scenario, results, tmp_path / "plan.png")
    run = bitangent.simulate(bitangent.Scenario.from_dict({
        "workspace": {"min": [-2, -6], "max": [12, 6]},
        "robot": {"start": [0, 0], "goal": [10, 0], "radius": 0.5, "dt": 0.5},
        "moving": [{"id": "p", "radius": 0.5, "start": [8, -5], "velocity": [0, 0.8]}]}))
    animate(run, tmp_path / "run.gif", max_frames=10)
    frames_figure(run, tmp_path / "panel.png", n=2, ncols=2)
    example_panels(ExperimentConfig(seeds=1, n_static=(2,), n_dynamic=(2,)), 0,
                   tmp_path / "panels.png")
    assert matplotlib.get_backend() == "svg"
    assert plt.get_fignums() == []
    assert all((tmp_path / f).stat().st_size > 0
               for f in ("plan.png", "run.gif", "panel.png", "panels.png"))
