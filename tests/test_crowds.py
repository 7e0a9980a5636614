"""Recorded crowds: `import-crowd`, the predictors and `predict-eval`, the online mode
(`--online`, policy `replan`) judged by the tests' own exact gap, and its causality: the
robot's motion up to T does not depend on the recording after T.

Data: a 12 s excerpt of UCY zara01 (tests/data/README.md has the authors' credit: Lerner,
Chrysanthou, Lischinski, "Crowds by Example", Eurographics 2007)."""

import json
from pathlib import Path

import numpy as np
import pytest

import bitangent
from bitangent.cli.main import main
from bitangent.online import PREDICTORS, evaluate_predictors, predict_people, sightings_of
from bitangent.scenario import crowd
from bitangent.scenario.crowd import crowd_scenario_dict, parse_recording, read_recording
from judge import exact_gap, static_gap, walks_of_document

DATA = Path(__file__).parent / "data"
OBSMAT, WALLS = DATA / "zara01_excerpt.obsmat.txt", DATA / "zara01.map.xml"


def cli(*args, capsys):
    code = main([str(a) for a in args])
    out = capsys.readouterr()
    return code, out.out, out.err


def judge_online(result, doc):
    """The tests' own verdict on a driven run: its exact gap to the true people and walls."""
    rows = np.array(result.rows())
    gap, _, _ = exact_gap(rows[:, 0], rows[:, 1:], walks_of_document(doc),
                          doc["robot"]["radius"])
    wall_gap, _ = static_gap(rows[:, 1:], doc)
    return gap, wall_gap


# -- import-crowd --------------------------------------------------------------------------

def test_import_crowd_writes_a_scenario_of_tracks_with_the_defaults(tmp_path, capsys):
    out = tmp_path / "s.json"
    code, text, _ = cli("import-crowd", OBSMAT, "--map", WALLS, "--start", -6, 12, "--goal",
                        0.5, 12, "--t0", 2, "--out", out, capsys=capsys)
    assert code == 0 and "5 people, 7 walls" in text
    doc = json.loads(out.read_text())
    s = bitangent.Scenario.from_dict(doc)
    assert s.robot.radius == 0.3 and s.robot.max_speed == pytest.approx(1.2)
    assert s.robot.dt == 0.1 and {m.radius for m in s.moving} == {0.25}
    assert all(m.form == "track" for m in s.moving)
    assert "Lerner" in doc["description"]
    # recording time 2 s is time 0; the sample before it is kept so people walk in
    raw = np.loadtxt(OBSMAT)
    first = raw[raw[:, 1] == 1][0]
    ped1 = next(m for m in s.moving if m.id == "ped-1")
    assert ped1.times[0] < 0 <= ped1.times[1]
    assert ped1.positions[0][1] <= first[4] + 1e-9
    xs = [p[0] for m in s.moving for p in m.positions]
    assert s.workspace.min[0] <= min(xs) - 1.0 + 1e-6  # the box of the tracks plus a margin


def test_people_gone_by_t0_are_dropped_and_late_ones_appear_later():
    text = "t,id,x,y\n0,1,0,0\n0.4,1,1,0\n5,2,0,1\n5.4,2,1,1\n5.8,2,2,1\n"
    doc = crowd_scenario_dict(parse_recording(text, "r.csv"), (0, -3), (3, -3), 1.0)
    assert [m["id"] for m in doc["moving"]] == ["ped-2"]
    assert doc["moving"][0]["track"][0][0] == pytest.approx(4.0)


def test_a_recording_sampled_every_second_keeps_every_person_whole(tmp_path, capsys):
    # a track splits where a sample is missing: more than 1.5 of the recording's own
    # interval between two samples (it once assumed UCY's 0.4 s, and a 1 Hz CSV lost everyone)
    rows = [f"{t},{pid},{0.8 * t},{pid}" for pid in (1, 2) for t in range(10)]
    rows += ["12,1,9.6,1", "13,1,10.4,1"]  # person 1 missing for 3 s: a second mover
    csv = tmp_path / "walk.csv"
    csv.write_text("t,id,x,y\n" + "\n".join(rows) + "\n")
    code, text, err = cli("import-crowd", csv, "--start", 0, -3, "--goal", 5, -3, "--t0", 0,
                          "--out", tmp_path / "s.json", capsys=capsys)
    doc = json.loads((tmp_path / "s.json").read_text())
    tracks = {m["id"]: [s[0] for s in m["track"]] for m in doc["moving"]}
    assert code == 0 and "3 people" in text and "warning" not in err
    assert tracks == {"ped-1": list(range(10)), "ped-1b": [12, 13], "ped-2": list(range(10))}


def test_a_person_sampled_less_often_than_the_rest_is_kept_whole():
    # person 2 is seen every 0.8 s where everyone else is seen every 0.4 s: split by the
    # recording's interval alone, every gap of theirs was a missing sample and they vanished
    rows = [f"{0.4 * k:.1f},1,{0.5 * k},0" for k in range(20)]
    rows += [f"{0.8 * k:.1f},2,{k},1" for k in range(10)]
    rows += ["1.2,3,0,2", "1.6,3,0.5,2", "2.0,3,1,2"]
    doc = crowd_scenario_dict(parse_recording("\n".join(rows), "mixed.csv"), (0, -3),
                              (3, -3), 0.0)
    tracks = {m["id"]: len(m["track"]) for m in doc["moving"]}
    assert tracks == {"ped-1": 20, "ped-2": 10, "ped-3": 3}


def test_a_sample_no_track_can_hold_is_named_on_import(tmp_path, capsys):
    # person 1 leaves for 1.2 s, is seen once, leaves for 1.5 s and comes back: the lone
    # sample at 2 s can be no track (two samples at least) and was dropped without a word
    csv = tmp_path / "lone.csv"
    csv.write_text("t,id,x,y\n0,1,0,0\n0.4,1,0.5,0\n0.8,1,1,0\n2.0,1,2,0\n3.5,1,3,0\n"
                   "3.9,1,3.5,0\n0,2,0,1\n0.4,2,0.5,1\n")
    code, text, err = cli("import-crowd", csv, "--start", 0, 3, "--goal", 3, 3, "--t0", 0,
                          "--out", tmp_path / "s.json", capsys=capsys)
    assert code == 0 and "3 people" in text
    assert "1 sample of a person seen once between gaps left out" in err
    assert "ped-1 at 2 s" in err and "ped-2" not in err
    code, _, err = cli("import-crowd", OBSMAT, "--start", -6, 12, "--goal", 0.5, 12, "--t0",
                       2, "--out", tmp_path / "z.json", capsys=capsys)
    assert code == 0 and "left out" not in err


@pytest.mark.parametrize("header", ["t,id,x,y", "x,y,t,id", " ID , T,Y,X"])
def test_a_csv_header_names_its_columns_in_any_order(header):
    names = [h.strip().lower() for h in header.split(",")]
    sample = {"t": [0, 0.4], "id": [7, 7], "x": [1, 2], "y": [5, 6]}
    text = header + "\n" + "\n".join(",".join(str(sample[n][k]) for n in names)
                                      for k in (0, 1))
    assert parse_recording(text, "cols.csv").rows.tolist() == [[0, 7, 1, 5], [0.4, 7, 2, 6]]


def test_fps_given_for_a_csv_is_said_to_be_unused(tmp_path, capsys):
    csv = tmp_path / "walk.csv"
    csv.write_text("t,id,x,y\n0,1,0,0\n0.4,1,0.5,0\n")
    code, _, err = cli("import-crowd", csv, "--fps", 10, "--start", 0, 3, "--goal", 3, 3,
                       "--t0", 0, "--out", tmp_path / "s.json", capsys=capsys)
    assert code == 0 and "is a CSV, which counts seconds: --fps 10 is not used" in err
    code, _, err = cli("import-crowd", csv, "--start", 0, 3, "--goal", 3, 3, "--t0", 0,
                       "--out", tmp_path / "s.json", capsys=capsys)
    assert code == 0 and "--fps" not in err


def test_a_csvs_other_columns_are_left_unread_and_time_may_name_t(tmp_path, capsys):
    # a tracker's output: velocities and a label beside t, id, x and y; a bad value in a
    # column that is read is still named by its own column, one in a column unread is not
    text = ("frame_no,time,id,x,y,vx,label\n1,0,7,1,5,0.1,walking\n2,0.4,7,2,6,,standing\n")
    assert parse_recording(text, "tracker.csv").rows.tolist() == [[0, 7, 1, 5], [0.4, 7, 2, 6]]
    numeric = "t,id,x,y,vx\n0,7,1,5,0.1\n0.4,7,2,6,0.2\n"
    assert parse_recording(numeric, "v.csv").rows.tolist() == [[0, 7, 1, 5], [0.4, 7, 2, 6]]
    with pytest.raises(bitangent.ScenarioError, match="line 3, column 4: 'nan'"):
        parse_recording("id,t,x,y,vx\n7,0,1,5,0\n7,0.4,2,nan,0\n", "bad.csv")
    with pytest.raises(bitangent.ScenarioError, match=r"line 3: expected 5 columns \(as its "
                                                      r"header\), got 4"):
        parse_recording(numeric.replace("0.4,7,2,6,0.2", "0.4,7,2,6"), "short.csv")


@pytest.mark.parametrize("header, hint", [("frame,id,x,y", "turn frames into t"),
                                          ("t,id,x,z", "t,id,x,y, each once, in any order"),
                                          ("t,id,x,y,x", "t,id,x,y, each once")])
def test_a_csv_header_without_t_id_x_y_is_refused_by_its_names(tmp_path, capsys, header,
                                                               hint):
    csv = tmp_path / "h.csv"
    csv.write_text(header + "\n0,1,0,0\n10,1,1,0\n")
    code, _, err = cli("import-crowd", csv, "--start", 0, 0, "--goal", 1, 1, "--t0", 0,
                       "--out", tmp_path / "s.json", capsys=capsys)
    assert code == 2 and f"line 1: the header names the columns {header}" in err
    assert hint in err and not (tmp_path / "s.json").exists()


def test_a_csvs_ids_may_be_words_as_a_tracker_writes_them(tmp_path, capsys):
    # ids read as written: word ids and number ids side by side, each its own person, the
    # tracks where the file puts them, and a word id named in the lone-sample warning and
    # in a single-sample error
    csv = tmp_path / "tracker.csv"
    csv.write_text("id,t,x,y\nped_12,0,0,0\nped_12,0.4,0.5,0\n7,0,3,0\n7,0.4,3,0.5\n"
                   "ped_12,0.8,1,0\nb,0,0,2\nb,0.4,0,2.5\nb,2,0,3\nb,4,0,4\nb,4.4,0,4.5\n")
    code, text, err = cli("import-crowd", csv, "--start", -2, -2, "--goal", 5, 2, "--t0", 0,
                          "--out", tmp_path / "s.json", capsys=capsys)
    moving = {m["id"]: m["track"] for m in json.loads((tmp_path / "s.json").read_text())["moving"]}
    assert code == 0 and "4 people" in text and "ped-b at 2 s" in err
    assert sorted(moving) == ["ped-7", "ped-b", "ped-bb", "ped-ped_12"]
    assert moving["ped-ped_12"] == [[0, 0, 0], [0.4, 0.5, 0], [0.8, 1, 0]]
    assert moving["ped-7"] == [[0, 3, 0], [0.4, 3, 0.5]]
    for rows, message in [("ped_12,0,0,0\nped_12,0.4,1,0\nbob,0,3,0\n",
                           "person bob has a single sample"),
                          ("ped_12,0,0,0\n,0.4,1,0\n", "line 3, column 1: the id is empty")]:
        csv.write_text("id,t,x,y\n" + rows)
        code, _, err = cli("import-crowd", csv, "--start", 0, 0, "--goal", 1, 1, "--t0", 0,
                           "--out", tmp_path / "e.json", capsys=capsys)
        assert code == 2 and message in err and "Traceback" not in err


def test_a_person_seen_in_many_pieces_gets_one_readable_id_per_piece():
    # 30 runs of 3 samples a second apart, 8 s between runs: ids ped-1, ped-1b ... ped-1z,
    # then ped-1_26 ... (a letter past z was "{")
    rows = "".join(f"{10 * j + k},1,{k},0\n" for j in range(30) for k in range(3))
    doc = crowd_scenario_dict(parse_recording(rows, "pieces.csv"), (0, -3), (3, -3), 0.0)
    ids = [m["id"] for m in doc["moving"]]
    assert len(ids) == len(set(ids)) == 30
    assert ids[:3] == ["ped-1", "ped-1b", "ped-1c"] and ids[25:27] == ["ped-1z", "ped-1_26"]


def test_an_obsmat_file_at_another_frame_rate_keeps_its_people(tmp_path, capsys):
    # a sample every frame at 1 fps, the velocity columns agreeing: no warning, and each
    # person one mover of all their samples
    lines = [f"{k} {pid} {1.2 * k:.3f} 0 {pid:.1f} 1.2 0 0" for pid in (1, 2)
             for k in range(12)]
    rec = tmp_path / "other.obsmat.txt"
    rec.write_text("\n".join(lines) + "\n")
    code, text, err = cli("import-crowd", rec, "--fps", 1, "--start", 0, -3, "--goal", 5, -3,
                          "--t0", 1, "--out", tmp_path / "s.json", capsys=capsys)
    doc = json.loads((tmp_path / "s.json").read_text())
    assert code == 0 and "2 people" in text and "warning" not in err
    assert [len(m["track"]) for m in doc["moving"]] == [12, 12]  # from 0 s, one before t0


def test_predict_eval_takes_every_fourth_sample_of_a_10_hz_recording(tmp_path, capsys):
    # a 10 Hz CSV has runs of samples 0.4 s apart in it: every 4th, from each of 4 phases
    # (it was refused: "no person has 20 samples 0.4 s apart")
    csv = tmp_path / "ten_hz.csv"
    csv.write_text("t,id,x,y\n" + "".join(f"{0.1 * k:.1f},1,{0.12 * k:.2f},0\n"
                                          for k in range(100)))
    code, out, _ = cli("predict-eval", csv, "--json", capsys=capsys)
    report = json.loads(out)
    assert code == 0 and report["windows"] == 4 * (25 - 20 + 1)  # 25 samples in each phase
    assert report["predictors"]["last2"]["ade"] == pytest.approx(0.0, abs=1e-9)


def test_predict_eval_without_a_window_of_the_standard_split_says_why(tmp_path, capsys):
    # 20 samples a second apart: no run of 20 samples 0.4 s apart to evaluate on
    csv = tmp_path / "slow.csv"
    csv.write_text("t,id,x,y\n" + "\n".join(f"{t},1,{t},0" for t in range(20)) + "\n")
    for json_flag in ((), ("--json",)):
        code, out, err = cli("predict-eval", csv, *json_flag, capsys=capsys)
        assert code == 2 and "Traceback" not in err and "internal" not in err
        assert "20 samples 0.4 s apart" in err and "samples every 1 s" in err
    assert json.loads(out)["status"] == "error"


def test_a_window_of_too_many_samples_is_refused_before_it_is_built(tmp_path, capsys,
                                                                     monkeypatch):
    monkeypatch.setattr(crowd, "MAX_VERTICES", 30)  # as a recording of millions of rows
    csv = tmp_path / "long.csv"
    csv.write_text("t,id,x,y\n" + "\n".join(walker(1, 0, 16, (0, 1), (0.5, 0))
                                             + walker(2, 0, 16, (0, 2), (0.5, 0))) + "\n")
    args = ("import-crowd", csv, "--start", 0, -3, "--goal", 5, -3, "--t0", 0, "--out",
            tmp_path / "s.json")
    code, _, err = cli(*args, capsys=capsys)
    assert code == 2 and "--duration: 82 samples of people from t0 to the end exceed the " \
        "limit of 30; give a shorter --duration (about 5.268 s fits)" in err
    assert not (tmp_path / "s.json").exists()
    code, text, _ = cli(*args, "--duration", 5, capsys=capsys)
    assert code == 0 and "2 people" in text


def test_only_ucy_scenes_are_credited_to_ucy_and_an_empty_window_is_said(tmp_path, capsys):
    csv = tmp_path / "lab.csv"
    csv.write_text("t,id,x,y\n0,1,0,0\n0.4,1,1,0\n10,2,0,1\n10.4,2,1,1\n")
    code, text, err = cli("import-crowd", csv, "--start", 0, -3, "--goal", 3, -3, "--t0", 2,
                          "--duration", 3, "--out", tmp_path / "s.json", capsys=capsys)
    doc = json.loads((tmp_path / "s.json").read_text())
    assert code == 0 and "0 people" in text and doc["moving"] == []
    assert "no one is in" in err and "t0 = 2 s and t0 + 3 s" in err
    assert "Lerner" not in doc["description"] and "lab.csv" in doc["description"]
    opentraj = tmp_path / "zara01"  # OpenTraj's layout: zara01/obsmat.txt
    opentraj.mkdir()
    (opentraj / "obsmat.txt").write_text(OBSMAT.read_text())
    assert "Lerner" in read_recording(opentraj / "obsmat.txt").credit


@pytest.mark.parametrize("text, message", [
    ("1 2 3\n", "expected 8 columns"),
    ("1 1 0 0 x 0 0 0\n11 1 0 0 1 0 0 0\n", "column 5: 'x' is not a finite number"),
    ("-10 1 0 0 0 0 0 0\n0 1 0 0 1 0 0 0\n", "frame -10 is negative"),
    ("0 1 0 0 0 0 0 0\n10 1 0 0 1 0 0 0\n10 2 0 0 1 0 0 0\n", "person 2 has a single sample"),
    ("", "empty"),
])
def test_bad_recordings_are_refused_by_name_with_exit_2(tmp_path, capsys, text, message):
    bad = tmp_path / "bad.txt"
    bad.write_text(text)
    code, _, err = cli("import-crowd", bad, "--start", 0, 0, "--goal", 1, 1, "--t0", 0,
                       "--out", tmp_path / "s.json", capsys=capsys)
    assert code == 2 and message in err and "Traceback" not in err


def test_bad_csv_t0_and_output_are_refused_with_exit_2(tmp_path, capsys):
    csv = tmp_path / "r.csv"
    csv.write_text("t,id,x,y\n0,1,0,0\n0.4,1,1\n")
    args = ["--start", 0, 0, "--goal", 1, 1, "--out", tmp_path / "s.json"]
    code, _, err = cli("import-crowd", csv, "--t0", 0, *args, capsys=capsys)
    assert code == 2 and "line 3: expected 4 columns (t,id,x,y), got 3" in err
    for text in ("0,1,nan,0\n0.4,1,1,0\n", "t,id,x,y\n0,1,nan,0\n0.4,1,1,0\n"):
        csv.write_text(text)  # a first row with a NaN is a row, not a header
        code, _, err = cli("import-crowd", csv, "--t0", 0, *args, capsys=capsys)
        assert code == 2 and "column 3: 'nan' is not a finite number" in err
    csv.write_text("t,id,x,y\n")
    code, _, err = cli("import-crowd", csv, "--t0", 0, *args, capsys=capsys)
    assert code == 2 and "a header and no rows" in err
    code, _, err = cli("import-crowd", OBSMAT, "--t0", 99, *args, capsys=capsys)
    assert code == 2 and "--t0" in err and "outside the recording" in err
    code, _, err = cli("import-crowd", OBSMAT, "--t0", 1, *args[:-1], tmp_path / "no/s.json",
                       capsys=capsys)
    assert code == 2 and "does not exist" in err


def test_a_csv_in_centimetres_or_milliseconds_gets_a_warning(tmp_path, capsys):
    rows = {"cm": [(0.4 * k, 50 * k) for k in range(5)],  # 125 m/s if read as metres
            "ms": [(400 * k, 0.5 * k) for k in range(5)],  # 0.00125 m/s as seconds
            "m": [(0.4 * k, 0.5 * k) for k in range(5)]}
    for name, samples in rows.items():
        csv = tmp_path / f"{name}.csv"
        csv.write_text("t,id,x,y\n" + "".join(f"{t},1,{x},0\n" for t, x in samples))
        code, _, err = cli("predict-eval", csv, capsys=capsys)  # refused: too few samples
        warned = "convert them (centimetres? milliseconds?)" in err
        assert warned == (name != "m"), (name, err)


def test_a_wrong_frame_rate_is_caught_by_the_velocity_columns(tmp_path, capsys):
    assert read_recording(OBSMAT).warnings == ()
    code, _, err = cli("import-crowd", OBSMAT, "--fps", 10, "--start", -6, 12, "--goal", 0.5,
                       12, "--t0", 2, "--out", tmp_path / "s.json", capsys=capsys)
    assert code == 0 and "warning" in err and "about 25 fps" in err


# -- predictors ----------------------------------------------------------------------------

def test_predict_eval_reports_ade_fde_over_8_and_12_steps(capsys):
    code, out, _ = cli("predict-eval", OBSMAT, "--json", capsys=capsys)
    report = json.loads(out)
    assert code == 0 and report["observed"] == 8 and report["predicted"] == 12
    assert report["windows"] > 0 and set(report["predictors"]) == set(PREDICTORS)
    for r in report["predictors"].values():
        assert 0 < r["ade"] < r["fde"]


def test_a_straight_walker_is_predicted_exactly_and_a_turner_is_not():
    t = np.arange(30) * 0.4
    straight = np.column_stack([t, np.ones(30), 1.3 * t, 0.5 * t])
    turner = straight.copy()
    turner[15:, 2] = 2 * turner[14, 2] - turner[15:, 2]  # walks back the way it came
    assert evaluate_predictors(straight)["predictors"]["smooth"]["fde"] == pytest.approx(0)
    assert evaluate_predictors(turner)["predictors"]["smooth"]["fde"] > 1.0


def test_the_robot_sees_only_samples_already_recorded():
    doc = crowd_scenario_dict(parse_recording("0,1,0,0\n0.4,1,1,0\n0.8,1,2,0\n", "r.csv"),
                              (0, -3), (3, -3), 0.0)
    [seen] = sightings_of(bitangent.Scenario.from_dict(doc), 10.0)
    people = predict_people([seen], 0.7, PREDICTORS["last2"])
    assert people.last_xy.tolist() == [[1.0, 0.0]] and people.last_t.tolist() == [0.4]


# -- online --------------------------------------------------------------------------------

def crossing_doc(text: str, start=(-4.0, 0.0), goal=(4.0, 0.0), walls=()):
    return crowd_scenario_dict(parse_recording(text, "crowd.csv"), start, goal, 0.0,
                               walls=walls)


def walker(pid, t0, t1, p0, v, stop_at=None, back_at=None):
    """CSV rows of one person walking from p0 at v (m/s), sampled every 0.4 s; stopping
    (standing) from `stop_at`, or turning back from `back_at`."""
    rows, p, vel = [], np.array(p0, float), np.array(v, float)
    for t in np.arange(t0, t1 + 1e-9, 0.4):
        rows.append(f"{t:.1f},{pid},{p[0]:.4f},{p[1]:.4f}")
        if stop_at is not None and t >= stop_at:
            vel = np.zeros(2)
        if back_at is not None and abs(t - back_at) < 1e-9:
            vel = -vel
        p = p + 0.4 * vel
    return rows


def on_steps(times, dt: float) -> np.ndarray:
    """Which knot times fall on a whole step (the others: corners turned within a step, and
    the arrival)."""
    steps = np.asarray(times, float) / dt
    return np.isclose(steps, np.round(steps), rtol=0, atol=1e-6)


def run_and_judge(doc, predictor="smooth"):
    result = bitangent.simulate(bitangent.Scenario.from_dict(doc), policy="replan",
                                predictor=predictor)
    gap, wall_gap = judge_online(result, doc)
    return result, gap, wall_gap


SURPRISES = {
    # head-on along the robot's line, then stands still in the way
    "stops": walker(1, 0, 12, (4, 0.0), (-1.0, 0), stop_at=2.0),
    # comes towards the robot, then turns back
    "turns back": walker(1, 0, 12, (3, 0.2), (-1.0, 0), back_at=1.6),
    # steps out from behind the wall (x = 0, y 0.6..3) into the robot's way
    "appears": walker(1, 1.2, 12, (0.4, 1.5), (0.0, -1.2)) + walker(2, 0, 12, (9, 9), (0, 0)),
}


@pytest.mark.parametrize("case", SURPRISES)
@pytest.mark.parametrize("predictor", sorted(PREDICTORS))
def test_online_causes_no_collision_when_truth_departs_from_prediction(case, predictor):
    walls = [(0.0, 0.6, 0.0, 3.0)] if case == "appears" else []
    doc = crossing_doc("t,id,x,y\n" + "\n".join(SURPRISES[case]) + "\n", walls=walls)
    result, gap, wall_gap = run_and_judge(doc, predictor)
    assert result.status == "arrived"
    assert result.crowd["caused_collisions"] == 0
    assert gap >= -1e-6 and wall_gap >= -1e-6  # the tests' own judge agrees
    assert result.crowd["min_people_clearance"] == pytest.approx(gap, abs=1e-6)


def test_online_follows_its_plan_round_a_wall_end_and_does_not_cut_into_it():
    # the shortest way bends round the wall's end through the corners of its grown outline,
    # which fall between the robot's steps; the first version drove the chord of each step
    # and cut 1.2 mm into the wall (the benchmark's runs, 0.1 mm); it now passes each
    # corner at its own time, touching the grown outline and no more
    doc = crossing_doc("t,id,x,y\n" + "\n".join(walker(9, 0, 30, (9, 9), (0, 0))) + "\n",
                       walls=[(0.0, -3.0, 0.0, 0.5)])
    result, _, wall_gap = run_and_judge(doc)
    rows = np.array(result.rows())
    between = ~on_steps(rows[:, 0], doc["robot"]["dt"])
    assert result.status == "arrived" and wall_gap >= -1e-9  # the tests' judge, raw wall
    assert between[:-1].sum() >= 3  # knots at corners, within steps


def test_online_on_the_zara01_excerpt_arrives_clear_of_people_and_walls(tmp_path, capsys):
    out = tmp_path / "s.json"
    cli("import-crowd", OBSMAT, "--map", WALLS, "--start", -6, 12, "--goal", 0.5, 12,
        "--t0", 1, "--out", out, capsys=capsys)
    code, text, _ = cli("simulate", out, "--online", "--json", capsys=capsys)
    js = json.loads(text)
    assert code == 0 and js["policy"] == "replan" and js["status"] == "arrived"
    doc = json.loads(out.read_text())
    rows = np.array(js["trajectory"])
    gap, _, _ = exact_gap(rows[:, 0], rows[:, 1:], walks_of_document(doc), 0.3)
    assert gap >= -1e-6 and js["crowd"]["caused_collisions"] == 0
    assert js["crowd"]["planning_ms_median"] is not None
    for field in ("time_to_goal", "path_length", "personal_space_time", "suffered_collisions"):
        assert field in js["crowd"]


def test_the_same_crowd_fields_come_out_of_a_plan_once_run():
    doc = crossing_doc("t,id,x,y\n" + "\n".join(walker(1, 0, 12, (4, 0.0), (-1.0, 0))) + "\n")
    offline = bitangent.simulate(bitangent.Scenario.from_dict(doc), "visibility", "delay")
    online = bitangent.simulate(bitangent.Scenario.from_dict(doc), policy="replan")
    assert set(offline.crowd) == set(online.crowd)


# -- causality -----------------------------------------------------------------------------

def excerpt_rows():
    return read_recording(OBSMAT).rows


def driven(rows, until=None):
    """The knots (s, x, y) of the online run on the excerpt, up to `until` seconds. The
    workspace is the whole excerpt's (import-crowd draws it round every track): it is the
    map the robot is given, not something it sees, so it stays when the recording changes."""
    doc = crowd_scenario_dict(type(read_recording(OBSMAT))(rows), (-6, 12), (0.5, 12), 1.0,
                              duration=10.0, walls=[])
    doc["workspace"] = crowd_scenario_dict(read_recording(OBSMAT), (-6, 12), (0.5, 12), 1.0,
                                           duration=10.0, walls=[])["workspace"]
    result = bitangent.simulate(bitangent.Scenario.from_dict(doc), policy="replan")
    knots = np.array(result.rows())
    return knots if until is None else knots[knots[:, 0] <= until + 1e-9]


@pytest.mark.parametrize("cut", [3.0, 5.0])
def test_the_motion_up_to_t_ignores_the_recording_after_t(cut):
    rows = excerpt_rows()
    whole = driven(rows)
    T = 1.0 + cut  # recording time
    before = rows[rows[:, 0] <= T + 1e-9]
    altered = rows.copy()
    later = altered[:, 0] > T + 1e-9
    # after T everyone jumps onto the robot's line, just ahead of where it was at T
    ahead = whole[np.searchsorted(whole[:, 0], cut), 1] + 0.8
    altered[later, 2:4] = np.column_stack([ahead + 0.3 * altered[later, 1],
                                           np.full(later.sum(), 12.0)])
    # cutting the recording ends every track at T (a track ending, unknown to the robot)
    ids, counts = np.unique(before[:, 1], return_counts=True)
    before = before[np.isin(before[:, 1], ids[counts >= 2])]
    for changed in (before, altered):
        assert np.array_equal(driven(changed, cut), whole[whole[:, 0] <= cut + 1e-9])


def test_altering_the_recording_does_change_the_run_after_the_change():
    """The alteration matters to the robot once it is seen: the check above is not vacuous."""
    rows = excerpt_rows()
    altered = rows.copy()
    altered[altered[:, 0] > 2.0, 2:4] += 3.0
    assert not np.array_equal(driven(altered), driven(rows))


def test_an_online_run_says_when_a_track_is_seen_seldom(tmp_path, capsys):
    # a track written by hand with waypoints 4 s apart: the online robot sees a track only
    # at its samples, as a recording's, so the run says so (summary, JSON notes), naming the
    # person; a recording's 0.4 s samples and the offline policies get no such note
    sparse = {"workspace": {"min": [-5, -4], "max": [5, 4]},
              "robot": {"start": [-4, 0], "goal": [4, 0], "radius": 0.3, "max_speed": 1.2,
                        "dt": 0.1},
              "moving": [{"id": "ped-7", "radius": 0.25,
                          "track": [[0, 0, -3], [4, 0, 3], [8, 0, -3]]}]}
    path = tmp_path / "sparse.json"
    path.write_text(json.dumps(sparse))
    code, out, _ = cli("simulate", path, "--online", capsys=capsys)
    assert code == 0 and "note: the online robot sees a track only at its samples" in out
    assert "'ped-7' (4 s)" in out
    result = bitangent.simulate(bitangent.Scenario.from_dict(sparse), policy="replan")
    assert any("'ped-7' (4 s)" in n for n in result.info["notes"])
    offline = bitangent.simulate(bitangent.Scenario.from_dict(sparse), "visibility", "delay")
    assert not any("only at its samples" in n for n in offline.info["notes"])
    dense = crossing_doc("t,id,x,y\n" + "\n".join(walker(1, 0, 8, (0.0, -3.0), (0.0, 1.5))))
    assert dense["moving"]
    result = bitangent.simulate(bitangent.Scenario.from_dict(dense), policy="replan")
    assert not any("only at its samples" in n for n in result.info["notes"])
    # a 1 Hz recording cut at t0 = 0.3 s: gaps of 1.0000000000000002 s are 1 s, not more
    second = "t,id,x,y\n" + "".join(f"{k},1,0,{k - 4}\n" for k in range(9))
    doc = crowd_scenario_dict(parse_recording(second, "hz.csv"), (-4, 0), (4, 0), 0.3)
    result = bitangent.simulate(bitangent.Scenario.from_dict(doc), policy="replan")
    assert not any("only at its samples" in n for n in result.info["notes"])


def test_an_online_run_that_never_waits_reports_no_delay_not_rounding_noise():
    # nobody near: the robot drives straight at top speed, so it lost no time; the time lost
    # is the arrival minus the driven length at top speed, and the sums' rounding once
    # showed as "delay 1.421e-15 s" (or its negative) in the run's line
    doc = crossing_doc("t,id,x,y\n" + "\n".join(walker(9, 0, 30, (9, 9), (0, 0))) + "\n",
                       start=(-4.0, 0.3), goal=(3.7, -0.2))
    result = bitangent.simulate(bitangent.Scenario.from_dict(doc), policy="replan")
    assert result.status == "arrived" and result.delay_time == 0.0
    assert result.arrival_time == pytest.approx(np.hypot(7.7, 0.5) / 1.2, rel=1e-12)
    assert "delay 0 s" in result.summary()


def test_a_person_on_the_start_at_time_0_is_named_on_import_and_in_the_run(tmp_path, capsys):
    # a recording cut where someone stands on the chosen start: no robot avoids that, so the
    # import warns and the run says so, and its line names them as walked into (suffered),
    # not just "COLLIDED"; the tests' own gap confirms the overlap at time 0
    rows = walker(1, 0, 12, (-4.1, 0.2), (0, 0)) + walker(2, 0, 12, (0.0, 3.0), (0, 0))
    csv = tmp_path / "r.csv"
    csv.write_text("t,id,x,y\n" + "\n".join(rows) + "\n")
    out = tmp_path / "s.json"
    ends = ["--start", -4, 0, "--goal", 4, 0, "--t0", 0, "--out", out]
    code, _, err = cli("import-crowd", csv, *ends, capsys=capsys)
    assert code == 0 and "warning: the robot's start overlaps moving obstacle 'ped-1'" in err
    assert "ped-2" not in err
    doc = json.loads(out.read_text())
    result = bitangent.simulate(bitangent.Scenario.from_dict(doc), policy="replan")
    gap, _ = judge_online(result, doc)
    assert gap < 0 and result.crowd["suffered_from"] == result.crowd["appeared_into"] == ["ped-1"]
    code, text, _ = cli("simulate", out, "--online", capsys=capsys)
    assert code == 1 and "COLLIDED: suffered ped-1 (appeared at the robot)\n" in text
    assert "note: the robot's start overlaps moving obstacle 'ped-1' (gap -0.326)" in text
    # a start 0.18 m clear of them: no warning, no note
    code, _, err = cli("import-crowd", csv, *ends[:2], -4.8, *ends[3:], capsys=capsys)
    assert code == 0 and "warning" not in err
    doc = json.loads(out.read_text())
    result = bitangent.simulate(bitangent.Scenario.from_dict(doc), policy="replan")
    assert not any("start overlaps" in n for n in result.info["notes"])


def test_a_run_that_moves_into_someone_names_them_as_caused(capsys):
    # the paper's literal rule on the built-in crossing drives into 'dan'
    crossing = Path(bitangent.__file__).parent / "data" / "crossing.json"
    code, text, _ = cli("simulate", crossing, "--policy", "paper", capsys=capsys)
    assert code == 1 and text.splitlines()[0].endswith("COLLIDED: caused dan")


@pytest.mark.parametrize("y, footprints, gap", [
    (0.6, "polygon", None), (0.6, "disc", 0.7 - 0.5 - np.hypot(2, 0.1)), (0.4, "polygon", -0.1)])
def test_the_start_note_judges_a_polygon_mover_as_it_is_checked(y, footprints, gap):
    # a bar 4 x 0.2 whose near edge is 0.6 (then 0.4) from the start of a robot of radius
    # 0.5: clear as a polygon, inside its enclosing disc (radius 2.005, centre 0.7 away)
    s = bitangent.Scenario.from_dict({
        "workspace": {"min": [-6, -6], "max": [12, 6]},
        "robot": {"start": [0, 0], "goal": [10, 0], "radius": 0.5, "speed": 1.0, "dt": 0.5},
        "moving": [{"id": "bar", "polygon": [[0, 0], [4, 0], [4, 0.2], [0, 0.2]],
                    "start": [-2, y], "velocity": [0, 0.5]}]})
    notes = [n for n in bitangent.simulate(s, policy="delay", footprints=footprints)
             .info["notes"] if "start overlaps" in n]
    if gap is None:
        assert notes == []
    else:
        assert len(notes) == 1 and f"'bar' (gap {gap:.3g})" in notes[0]
