"""Plant issue 10's, issue 11's and the map loaders' bugs one at a time and check that a
test catches each (docs/testing.md).

    python benchmarks/planted_bugs.py [NAME ...]    # every plant, or only those named

Each plant is a one-line edit made in a scratch `git worktree` of HEAD (your checkout is not
touched), then the tests named for it run with that tree's `src` first on the path. Exit 0 when
every plant is caught (pytest exits 1), 1 otherwise. About a minute on 2 cores.
"""
import os
import subprocess
import sys
import tempfile

# (name, file, the line as it is, the line planted, the tests that must catch it)
P = [
    ("least_bad worst", "src/bitangent/motion/delay.py",
     "return int(np.flatnonzero(gaps >= gaps.max() - tol)[0])", "return int(np.argmin(gaps))",
     ["tests/test_reported_outcomes.py"]),
    ("limit 1e300", "src/bitangent/scenario/checks.py",
     "MAX_MAGNITUDE = 1e12", "MAX_MAGNITUDE = 1e300", ["tests/test_values_check_themselves.py"]),
    ("json collided no static", "src/bitangent/run/result.py",
     '"collided": self.collided,', '"collided": bool(self.schedule and self.schedule.collided),',
     ["tests/test_one_run_path.py"]),
    ("property collided no static", "src/bitangent/run/result.py",
     "(bool(self.schedule.collided) or self.hit_static)",
     "bool(self.schedule.collided)",
     ["tests/test_one_run_path.py", "tests/test_simulate.py"]),
    ("paired sign", "src/bitangent/study/stats.py",
     "diff = np.asarray(vct, float) - np.asarray(pst, float)",
     "diff = np.asarray(pst, float) - np.asarray(vct, float)", ["tests/test_study_stats.py"]),
    ("bootstrap 90", "src/bitangent/study/intervals.py",
     "level: float = 0.95", "level: float = 0.90", ["tests/test_study_stats.py"]),
    ("length invariant no-op", "src/bitangent/study/invariants.py",
     '    return _check("Λ identical', '    bad = []\n    return _check("Λ identical',
     ["tests/test_study_invariants.py"]),
    ("rows collided False", "src/bitangent/study/runner.py",
     '"collided": run.collided,', '"collided": False,', ["tests/test_experiments.py"]),
    ("opt_gap +0.1", "src/bitangent/study/runner.py",
     "plan.length / optimum - 1 if", "plan.length / optimum - 1 + 0.1 if",
     ["tests/test_experiments.py"]),
    ("plan exits 0", "src/bitangent/cli/commands.py",
     '        print(f"export: {args.export}")\n    return _exit_code(result)',
     '        print(f"export: {args.export}")\n    return EXIT_OK',
     ["tests/test_reported_outcomes.py"]),
]

# issue 11's online mode: what it sees, how it keeps clear, its limit, and how a run is judged
P += [
    ("robot sees 1 s ahead", "src/bitangent/online/sightings.py",
     'np.searchsorted(self.times, now + _EPS, side="right")',
     'np.searchsorted(self.times, now + 1.0, side="right")',
     ["tests/test_crowds.py::test_the_robot_sees_only_samples_already_recorded",
      "tests/test_crowds.py::test_the_motion_up_to_t_ignores_the_recording_after_t"]),
    ("every step allowed", "src/bitangent/online/gaps.py",
     "return (clear | away.all(axis=2)).all(axis=0) | (length == 0)",
     "return np.ones(len(targets), bool)", ["tests/test_crowd_safety.py"]),
    ("discs never grow", "src/bitangent/online/sightings.py",
     "v, growth = s.velocity(predictor, n), predictor.sigma * metre",
     "v, growth = s.velocity(predictor, n), 0.0", ["tests/test_crowd_safety.py"]),
    ("disc at the piece's start", "src/bitangent/online/gaps.py",
     "radii = people.radii(times[None])[..., 1:]", "radii = people.radii(times[None])[..., :-1]",
     ["tests/test_crowd_safety.py"]),
    ("no acceleration limit", "src/bitangent/online/accel.py",
     "change = clip_length(clip_length(move / self.dt, cap) - v0, self.max_accel * self.dt)",
     "change = clip_length(move / self.dt, cap) - v0", ["tests/test_accel.py"]),
    ("room to brake before a clear way", "src/bitangent/online/accel.py",
     "keys += (score < 0,) if CLEAR_WAY_FIRST else ()", "keys += ()",
     ["tests/test_accel.py"]),
    ("every overlap caused", "src/bitangent/run/crowd_metrics.py",
     "towards = _overlap_towards(rel, velocity, radius + m.radius - tol)",
     "towards = _overlap_towards(rel, None, radius + m.radius - tol)",
     ["tests/test_crowd_safety.py"]),
    ("FDE is the ADE", "src/bitangent/online/evaluate.py",
     '"fde": round(float(err[:, -1].mean()), 4)', '"fde": round(float(err.mean()), 4)',
     ["tests/test_crowds.py::test_predict_eval_reports_ade_fde_over_8_and_12_steps"]),
    ("personal space 0.6 m", "src/bitangent/run/crowd_metrics.py",
     "PERSONAL, SAMPLE = 0.5, 0.02", "PERSONAL, SAMPLE = 0.6, 0.02",
     ["tests/test_crowd_safety.py"]),
    ("appeared within 0.5 s", "src/bitangent/run/crowd_metrics.py",
     "APPEARED = 0.2  #", "APPEARED = 0.5  #", ["tests/test_crowd_safety.py"]),
    ("frames read as seconds", "src/bitangent/scenario/recording.py",
     "rows = np.column_stack([table[:, 0] / fps,", "rows = np.column_stack([table[:, 0],",
     ["tests/test_crowds.py", "tests/test_ucy.py"]),
    ("tracks split by UCY's interval", "src/bitangent/scenario/ucy.py",
     "_runs(keep, t, max(step, own))", "_runs(keep, t, 10 / FPS)",
     ["tests/test_crowds.py::test_a_recording_sampled_every_second_keeps_every_person_whole"]),
    ("tracks split by the file's interval", "src/bitangent/scenario/ucy.py",
     "_runs(keep, t, max(step, own))", "_runs(keep, t, step)",
     ["tests/test_crowds.py::test_a_person_sampled_less_often_than_the_rest_is_kept_whole"]),
    ("csv columns by position", "src/bitangent/scenario/recording.py",
     "order, width = _csv_order(first, source)",
     "order, width = list(range(_CSV_COLUMNS)), _csv_order(first, source)[1]",
     ["tests/test_crowds.py::test_a_csv_header_names_its_columns_in_any_order"]),
    ("word ids as one person", "src/bitangent/scenario/recording.py",
     "table[:, 1] = codes", "table[:, 1] = 0",
     ["tests/test_crowds.py::test_a_csvs_ids_may_be_words_as_a_tracker_writes_them"]),
    ("zara01's map known by its name", "src/bitangent/scenario/crowd.py",
     "if ucy.is_zara01_map(segments) else",
     'if "zara01" in os.path.basename(os.fspath(path)) else', ["tests/test_ucy.py"]),
    ("replan's rows in the length invariant", "src/bitangent/study/invariants.py",
     'rows = [r for r in rows if r.get("policy") != REPLAN]', "rows = list(rows)",
     ["tests/test_study_replan.py::"
      "test_replan_among_several_people_counts_keeps_the_length_invariant"]),
    ("a piece's holes not looked at", "src/bitangent/models/separation.py",
     "if Polygon(ring).contains(other)]", "if False]", ["tests/test_failure_reasons.py"]),
    ("a crossing path exits 0", "src/bitangent/cli/commands.py",
     ' or plan_result.info.get("crossings"):', ":",
     ["tests/test_literal.py::test_plan_exits_1_on_a_path_that_crosses_an_obstacle"]),
    ("not a Scenario let through", "src/bitangent/planners/base.py",
     "        scenario_given(scenario)\n", "",
     ["tests/test_public_api.py::"
      "test_what_is_not_a_scenario_is_refused_by_name_not_an_attribute_error"]),
    ("replan ignores options", "src/bitangent/run/simulation.py",
     "    if given:\n", "    if False:\n", ["tests/test_online_options.py"]),
]

# maps in: a GeoJSON file's units
P += [
    ("degrees planned as metres", "src/bitangent/scenario/geojson.py",
     "    if inside and max(width, height) < DEGREES_SPAN:", "    if False:",
     ["tests/test_geojson.py"]),
    ("ROS -1 read as free", "src/bitangent/maps/cells.py",
     "(value > 100) | (value < 0)", "value > 100", ["tests/test_maps.py"]),
]


def main(names=()) -> int:
    repo = subprocess.run(["git", "rev-parse", "--show-toplevel"], capture_output=True,
                          text=True, check=True).stdout.strip()
    missed = 0
    with tempfile.TemporaryDirectory() as tmp:
        root = os.path.join(tmp, "plants")
        subprocess.run(["git", "-C", repo, "worktree", "add", "-q", "--detach", root, "HEAD"],
                       check=True)
        try:
            for name, f, old, new, tests in P:
                if not names or name in names:
                    missed += not _caught(root, name, f, old, new, tests)
        finally:
            subprocess.run(["git", "-C", repo, "worktree", "remove", "--force", root], check=True)
    print("every plant caught" if not missed else f"{missed} plant(s) not caught")
    return int(missed > 0)


def _caught(root, name, f, old, new, tests) -> bool:
    path = os.path.join(root, f)
    with open(path) as fh:
        src = fh.read()
    if src.count(old) != 1:
        print(f"{name:30s} cannot plant: the line is not there once ({f})")
        return False
    with open(path, "w") as fh:
        fh.write(src.replace(old, new))
    env = dict(os.environ, PYTHONPATH=os.path.join(root, "src"))
    run = subprocess.run([sys.executable, "-m", "pytest", "-q", "-x", "-p", "no:cacheprovider",
                          *tests], cwd=root, env=env, capture_output=True, text=True)
    with open(path, "w") as fh:
        fh.write(src)
    first = next((line for line in run.stdout.splitlines() if line.startswith("FAILED")), "")
    caught = run.returncode == 1
    print(f"{name:30s} {'caught' if caught else 'NOT CAUGHT'} {first}", flush=True)
    return caught


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
