"""The viewer's server and API without a browser: the same answers as the CLI, the tree's
labels, the time budget, the loader's messages, and the server's refusals."""

from __future__ import annotations

import http.client
import json
import math
import time

import numpy as np
import pytest

from bitangent import get_planner
from bitangent.online import PREDICTORS, predict_people, sightings_of
from bitangent.scenario import load
from bitangent.testing import assert_collision_free, polyline_length
from bitangent.viewer.replay import LOOK_AHEADS
from bitangent.viewer.standalone import precomputed
from viewer_helpers import (CRATE, CROSSING, cli, request, running_server, slow_scene,
                            time_limit)


@pytest.fixture(scope="module")
def server():
    with running_server() as s:
        yield s


@pytest.fixture(scope="module")
def crate_doc():
    return load(CRATE).to_dict()


@pytest.mark.parametrize("planner", ["pst", "vct", "visibility"])
def test_plan_answers_as_the_cli_does(server, crate_doc, planner, tmp_path, capsys):
    goal = [80.0, 30.0]
    status, reply = request(server, "/api/plan", {"scenario": crate_doc, "planners": [planner],
                                                  "goal": goal})
    assert status == 200
    got = reply["results"][planner]
    moved = {**crate_doc, "robot": {**crate_doc["robot"], "goal": goal}}
    (tmp_path / "moved.json").write_text(json.dumps(moved))
    code, out, _ = cli("plan", tmp_path / "moved.json", "--planner", planner, "--json",
                       capsys=capsys)
    assert code == 0 and got["status"] == "solved"
    assert got["length"] == pytest.approx(json.loads(out)["length"], rel=1e-12)
    assert got["path"][-1] == goal
    assert polyline_length(got["path"]) == pytest.approx(got["length"], rel=1e-12)
    assert_collision_free(got["path"], load(tmp_path / "moved.json"))


def test_the_tree_says_what_was_expanded_blocked_and_chosen(server, crate_doc):
    _, reply = request(server, "/api/plan", {"scenario": crate_doc, "planners": ["pst"]})
    tree = reply["results"]["pst"]["tree"]
    scenario = load(CRATE)
    plain = get_planner("pst").plan(scenario)
    assert reply["results"]["pst"]["path"] == [list(p) for p in plain.path]  # unchanged
    assert tree["blocked"], "the straight line start -> goal is blocked in crate"
    assert [list(scenario.robot.start), list(scenario.robot.goal)] in tree["blocked"]
    chosen = tree["chosen"]
    assert chosen[0] == list(scenario.robot.start) and chosen[-1] == list(scenario.robot.goal)
    edges = {tuple(map(tuple, e)) for e in tree["expanded"]}
    assert all((tuple(a), tuple(b)) in edges for a, b in zip(chosen, chosen[1:]))
    assert not edges & {tuple(map(tuple, e)) for e in tree["blocked"]}


def test_a_slow_scene_returns_budget_exhausted_with_the_reason(server):
    doc = slow_scene(200)
    status, reply = request(server, "/api/plan", {
        "scenario": doc, "planners": ["pst", "vct"],
        "options": {"pst": {"time_limit_s": 1e-6}, "vct": {"max_nodes": 3}}})
    assert status == 200
    for name, result in reply["results"].items():
        assert result["status"] == "budget_exhausted", name
        assert "budget" in result["reason"], name


def test_a_request_past_the_servers_limit_is_stopped_and_the_server_serves_on(server,
                                                                           crate_doc):
    doc = slow_scene(800)  # the exact planner: about 0.5 s (2026 machine), no budget of its own
    before = server.worker.pid
    with time_limit(server, 0.05):
        clock = time.perf_counter()
        status, reply = request(server, "/api/plan", {"scenario": doc,
                                                      "planners": ["visibility"]})
        waited = time.perf_counter() - clock
    assert status == 503 and "limit of 0.05 s" in reply["error"]
    assert reply["error"].startswith("bitangent: error: ")
    assert waited < 0.3 + 0.25  # the limit, not the plan's time
    assert server.worker.pid != before  # the computation was stopped with its worker
    status, reply = request(server, "/api/plan", {"scenario": crate_doc})
    assert status == 200 and reply["results"]["pst"]["status"] == "solved"


def test_a_bad_file_gets_the_cli_message(server, tmp_path, capsys):
    text = '{"workspace": {"min": [0, 0], "max": [10, 10]}, "robot": {"start": [1, 1], ' \
           '"goal": [9, 9], "radius": -1}}'
    (tmp_path / "broken.json").write_text(text)
    code, _, err = cli("plan", tmp_path / "broken.json", capsys=capsys)
    status, reply = request(server, "/api/load", {"name": str(tmp_path / "broken.json"),
                                                  "text": text})
    assert code == 2 and status == 400
    assert reply["error"] == err.strip()
    assert "radius" in reply["error"]


def test_a_good_file_loads_with_every_model(server):
    status, reply = request(server, "/api/load", {"name": "crate.yaml",
                                                  "text": (CRATE.with_suffix(".yaml")).read_text()})
    assert status == 200
    shapes = reply["shapes"]
    assert len(shapes["pst"]) == len(shapes["vct"]) == len(shapes["exact"]) == 3
    assert reply["scenario"]["obstacles"][0]["id"] == "crate"


@pytest.mark.parametrize("body, words", [
    ({"planners": ["pst"]}, "'scenario'"),
    ({"scenario": {"workspace": 3}}, "workspace"),
    ({"scenario": "CRATE", "planners": ["astar"]}, "astar"),
    ({"scenario": "CRATE", "goal": [1, "x"]}, "'goal'"),
    ({"scenario": "CRATE", "options": {"pst": {"max_nodes": -1}}}, "max_nodes"),
])
def test_a_bad_request_is_refused_by_name(server, crate_doc, body, words):
    body = {k: crate_doc if v == "CRATE" else v for k, v in body.items()}
    status, reply = request(server, "/api/plan", body)
    assert status == 400 and words in reply["error"]
    assert reply["error"].startswith("bitangent: error: ")


def test_simulate_replays_the_run_with_its_closest_approach(server):
    doc = load(CROSSING).to_dict()
    status, run = request(server, "/api/simulate", {"scenario": doc, "planner": "pst"})
    assert status == 200 and run["status"] == "arrived"
    times, robot = run["times"], run["robot"]["xy"]
    assert times[0] == 0 and times[-1] == pytest.approx(run["arrival_time"])
    assert robot[0] == doc["robot"]["start"] and robot[-1] == pytest.approx(doc["robot"]["goal"])
    k = run["clearance"]["frame"]
    assert times[k] == pytest.approx(run["clearance"]["time"])
    person = next(p for p in run["people"] if p["id"] == run["clearance"]["mover"])
    gap = math.dist(robot[k], person["xy"][k]) - run["robot"]["radius"] - person["radius"]
    assert gap == pytest.approx(run["clearance"]["gap"], abs=1e-6)


def test_an_online_replay_brings_the_predictions_of_every_step(server):
    scenario = load(CROSSING)
    status, run = request(server, "/api/simulate", {"scenario": scenario.to_dict(),
                                                    "policy": "replan"})
    assert status == 200 and run["status"] == "arrived" and run["policy"] == "replan"
    steps, dt = run["predictions"], run["dt"]
    assert len(steps) == math.ceil(run["arrival_time"] / dt - 1e-9)  # one per control step
    sightings = sightings_of(scenario, run["arrival_time"] + dt)
    margin = scenario.robot.people_margin
    for k in (0, 1, len(steps) // 2, len(steps) - 1):  # what the robot saw at k * dt
        then = predict_people(sightings, k * dt, PREDICTORS["smooth"], margin)
        t = k * dt + LOOK_AHEADS
        assert [p["id"] for p in steps[k]] == list(then.ids)
        for person, centres, radii in zip(steps[k], then.centres(t[None]), then.radii(t[None])):
            discs = np.array(person["discs"])
            assert discs[:, :2] == pytest.approx(centres, abs=1e-4)
            assert discs[:, 2] == pytest.approx(radii, abs=1e-4)
            assert np.all(np.diff(discs[:, 2]) > 0)  # growing with look-ahead
    assert all(p["predicted"] == [] for p in run["people"])


@pytest.mark.parametrize("headers, status", [
    ({"Host": "evil.example:80"}, 403),
    ({"Host": "127.0.0.1.evil.example"}, 403),
    ({"Origin": "http://evil.example"}, 403),
    ({"Origin": "null"}, 403),
])
def test_a_foreign_host_or_origin_is_refused(server, crate_doc, headers, status):
    for path, body in (("/", None), ("/api/plan", {"scenario": crate_doc})):
        got, reply = request(server, path, body, headers=headers)
        assert got == status, (path, headers)


def test_its_own_origin_and_localhost_are_served(server, crate_doc):
    port = server.server_address[1]
    for headers in ({"Origin": f"http://127.0.0.1:{port}"}, {"Host": f"localhost:{port}"}):
        got, _ = request(server, "/api/plan", {"scenario": crate_doc}, headers=headers)
        assert got == 200, headers


def test_a_big_body_is_refused_unread():
    with running_server(max_body=1000) as small:
        status, reply = request(small, "/api/plan", data=b"{" + b" " * 5000 + b"}")
        assert status == 413 and "1000-byte limit" in reply["error"]
        # a declared size is refused before the body is sent
        conn = http.client.HTTPConnection(*small.server_address[:2], timeout=10)
        conn.putrequest("POST", "/api/plan")
        for key, value in (("Content-Type", "application/json"),
                           ("Content-Length", str(10**9))):
            conn.putheader(key, value)
        conn.endheaders()
        assert conn.getresponse().status == 413
        conn.close()


@pytest.mark.parametrize("path, data, headers, status", [
    ("/api/plan", b"[1, 2]", {}, 400),
    ("/api/plan", b"{not json", {}, 400),
    ("/api/plan", b"{}", {"Content-Type": "text/plain"}, 415),
    ("/api/nothing", b"{}", {}, 404),
])
def test_malformed_requests_get_a_status_not_a_crash(server, path, data, headers, status):
    got, reply = request(server, path, data=data, headers=headers)
    assert got == status and reply["error"]
    assert request(server, "/api/initial")[0] == 200  # and the server lives on


def test_only_the_pages_own_files_are_served(server):
    assert request(server, "/static/viewer.js")[0] == 200
    for path in ("/static/../page.py", "/static/index.html", "/static/%2e%2e/api.py", "/etc"):
        assert request(server, path)[0] == 404, path


def test_the_page_loads_nothing_from_the_network(server):
    _, page = request(server, "/")
    for tag in ("src=", "href="):
        for piece in page.split(tag)[1:]:
            assert not piece.lstrip("\"'").startswith(("http:", "https:", "//")), piece[:60]


def test_view_writes_one_self_contained_file(tmp_path, capsys):
    out = tmp_path / "crate.html"
    code, printed, _ = cli("view", CRATE, "--html", out, capsys=capsys)
    assert code == 0 and str(out) in printed
    page = out.read_text()
    assert "/static/" not in page and 'src="' not in page
    start = page.index('id="bitangent-data">') + len('id="bitangent-data">')
    data = json.loads(page[start:page.index("</script>", start)])
    assert _untimed(data) == _untimed(json.loads(json.dumps(precomputed(load(CRATE)))))
    assert sorted(data["plans"]) == ["pst", "vct", "visibility"]
    assert data["run"]["status"] == "arrived"


def _untimed(value):
    """The value without its timings, which differ from run to run."""
    if isinstance(value, dict):
        return {k: _untimed(v) for k, v in value.items() if not k.endswith("ms")}
    return [_untimed(v) for v in value] if isinstance(value, list) else value


@pytest.mark.parametrize("args, words", [
    (["view", CRATE, "--html", "out.png"], "expected a .html file"),
    (["view", CRATE, "--html", "/no/such/folder/x.html"], "does not exist"),
    (["serve", CRATE, "--port", "70000"], "cannot listen"),
    (["serve", "missing.json"], "cannot read the file"),
    (["serve", CRATE, "--time-limit", "0"], "--time-limit"),
])
def test_viewer_commands_refuse_bad_input_with_exit_2(args, words, capsys):
    code, _, err = cli(*args, capsys=capsys)
    assert code == 2 and words in err and "Traceback" not in err
