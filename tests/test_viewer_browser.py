"""The viewer in a real browser: headless Chromium driven by Playwright.

The browser is Debian's `chromium` (`.ci/run` installs it when it can), or the one named by
$BITANGENT_CHROMIUM; Playwright's own download is not needed. Where no browser can be had
these tests are skipped, and the run's summary says so and why. Each state the tests reach is
screenshotted into a temporary folder (named at the end of the run); with
$BITANGENT_VIEWER_SHOTS set, into that folder instead (docs/viewer/ holds copies).
"""

from __future__ import annotations

import json
import math
import os
import shutil
from pathlib import Path

import numpy as np
import pytest

from bitangent.scenario import Scenario, load
from bitangent.testing import assert_collision_free, polyline_length
from viewer_helpers import (CRATE, CROSSING, SHOTS_KEY, cli, request, running_server,
                            slow_scene, time_limit)

CHROMIUM_ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                 "--no-first-run", "--disable-background-networking",
                 "--disable-component-update", "--disable-sync"]
VIEWPORT = {"width": 1100, "height": 720}


def _chromium() -> str | None:
    named = os.environ.get("BITANGENT_CHROMIUM")
    return named or shutil.which("chromium") or shutil.which("chromium-browser")


@pytest.fixture(scope="module")
def browser():
    sync_api = pytest.importorskip("playwright.sync_api",
                                   reason="browser tests: playwright is not installed")
    executable = _chromium()
    if executable is None:
        pytest.skip("browser tests: no chromium on PATH (apt-get install chromium, or set "
                    "BITANGENT_CHROMIUM)")
    with sync_api.sync_playwright() as p:
        try:
            launched = p.chromium.launch(executable_path=executable, args=CHROMIUM_ARGS)
        except Exception as e:  # a browser that will not start is no browser
            pytest.skip(f"browser tests: {executable} did not start ({str(e).splitlines()[0]})")
        yield launched
        launched.close()


@pytest.fixture(scope="module")
def shots(request, tmp_path_factory) -> Path:
    folder = os.environ.get("BITANGENT_VIEWER_SHOTS")
    path = Path(folder) if folder else tmp_path_factory.mktemp("viewer-screenshots")
    path.mkdir(parents=True, exist_ok=True)
    request.config.stash[SHOTS_KEY] = path
    return path


@pytest.fixture(scope="module")
def server():
    with running_server() as s:
        yield s


@pytest.fixture
def page(server, browser):  # the server's worker imports while the browser starts
    context = browser.new_context(viewport=VIEWPORT, accept_downloads=True)
    page = context.new_page()
    errors = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(server.url)
    idle(page)
    yield page
    context.close()
    assert not errors, errors


def idle(page, timeout=20_000) -> None:
    page.wait_for_function("() => document.body.dataset.state === 'idle'", timeout=timeout)


def to_screen(page, point) -> tuple[float, float]:
    """A world point's position on the screen, by the map's own transform."""
    return tuple(page.evaluate("""([x, y]) => {
        const p = new DOMPoint(x, y).matrixTransform(
            document.getElementById('world').getScreenCTM());
        return [p.x, p.y]; }""", list(point)))


def drag(page, selector, to, steps=15) -> None:
    box = page.locator(selector).bounding_box()
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.down()
    page.mouse.move(*to, steps=steps)
    page.mouse.up()


def seek(page, frame) -> None:
    """Move the replay's slider to a frame, as a user's input does."""
    page.evaluate("(k) => { const s = document.getElementById('slider'); s.value = k; "
                  "s.dispatchEvent(new Event('input')); }", frame)


def drawn_path(page, planner="pst") -> list[list[float]]:
    points = page.get_attribute(f'polyline.path[data-planner="{planner}"]', "points")
    return [list(map(float, p.split(","))) for p in points.split()]


def handle(page, which) -> list[float]:
    return [float(page.get_attribute(f"#{which}", f"data-{axis}")) for axis in "xy"]


def shown_length(page, planner="pst") -> float:
    return float(page.inner_text(f'#results tr[data-planner="{planner}"] .length'))


def test_dragging_the_goal_replans_one_request_at_a_time(page, server, shots):
    page.screenshot(path=shots / "1-loaded.png")
    in_flight, most, plans = [0], [0], []

    def sent(req):
        if req.url.endswith("/api/plan"):
            plans.append(req)
            in_flight[0] += 1
            most[0] = max(most[0], in_flight[0])

    def done(req):
        if req.url.endswith("/api/plan"):
            in_flight[0] -= 1

    page.on("request", sent)
    page.on("requestfinished", done)
    drag(page, "#goal", to_screen(page, (85, 15)), steps=40)
    idle(page)
    assert 1 <= len(plans) <= 40 and most[0] == 1
    goal = handle(page, "goal")
    assert math.dist(goal, (85, 15)) < 1.0
    path = drawn_path(page)
    assert path[-1] == goal
    doc = load(CRATE).to_dict()
    _, reply = request(server, "/api/plan", {"scenario": doc, "goal": goal})
    assert polyline_length(path) == pytest.approx(reply["results"]["pst"]["length"], rel=1e-12)
    assert shown_length(page) == pytest.approx(polyline_length(path), abs=1e-4)
    assert_collision_free(path, load(CRATE).with_robot(goal=tuple(goal)))
    page.screenshot(path=shots / "2-goal-dragged.png")


def test_the_keyboard_moves_the_start(page):
    before = handle(page, "start")
    page.focus("#start")
    for _ in range(3):
        page.keyboard.press("ArrowRight")
    page.keyboard.press("Shift+ArrowUp")
    idle(page)
    after = handle(page, "start")
    scale = math.hypot(100, 100) / 100
    assert after == pytest.approx([before[0] + 3 * scale, before[1] + 10 * scale])
    assert drawn_path(page)[0] == after
    assert page.evaluate("document.activeElement.id") == "start"


def test_an_added_obstacle_changes_the_path_and_saves_as_the_cli_reads(page, tmp_path, shots,
                                                                      capsys):
    old_path = drawn_path(page)
    page.click("#add-obstacle")
    idle(page)
    a, b = old_path[0], old_path[1]
    drag(page, ".obstacle.selected", to_screen(page, ((a[0] + b[0]) / 2, (a[1] + b[1]) / 2)))
    idle(page)
    new_path = drawn_path(page)
    assert new_path != old_path and polyline_length(new_path) > polyline_length(old_path)
    with page.expect_download() as download:
        page.click("#save")
    saved = tmp_path / "saved.json"
    download.value.save_as(saved)
    assert len(json.loads(saved.read_text())["obstacles"]) == 4
    assert_collision_free(new_path, load(saved))
    code, out, _ = cli("plan", saved, "--json", capsys=capsys)
    assert code == 0 and json.loads(out)["length"] == pytest.approx(polyline_length(new_path))
    page.screenshot(path=shots / "3-obstacle-added.png")
    page.focus(".obstacle.selected")
    page.keyboard.press("Delete")
    idle(page)
    assert page.locator(".obstacle").count() == 3
    assert drawn_path(page) == old_path


def edited(page, action) -> dict:
    """The scenario the page last sent to be checked, after `action` (an edit)."""
    sent = []

    def scene(req):
        if req.url.endswith("/api/scene"):
            sent.append(req.post_data_json["scenario"])

    page.on("request", scene)
    action()
    idle(page)
    page.remove_listener("request", scene)
    return sent[-1]


def test_a_drawn_polygon_its_corners_and_a_crossing_one(page, tmp_path, shots, capsys):
    old_path = drawn_path(page)
    m = [(a + b) / 2 for a, b in zip(old_path[0], old_path[1])]
    corners = [(m[0] + dx, m[1] + dy) for dx, dy in ((-3, -3), (3, -3), (3, 3), (-3, 3))]

    def draw():
        page.click("#draw-polygon")
        for corner in corners + corners[:1]:  # the first corner again closes it
            page.mouse.click(*to_screen(page, corner))

    doc = edited(page, draw)
    assert np.array(doc["obstacles"][-1]["polygon"]) == pytest.approx(np.array(corners), abs=0.3)
    path = drawn_path(page)
    assert path != old_path
    assert_collision_free(path, Scenario.from_dict(doc).with_robot(start=tuple(path[0])))
    moved = (m[0] + 5, m[1] + 5)
    doc = edited(page, lambda: drag(page, '.vertex[data-vertex="2"]', to_screen(page, moved)))
    assert doc["obstacles"][-1]["polygon"][2] == pytest.approx(moved, abs=0.3)
    assert doc["obstacles"][-1]["polygon"][0] == pytest.approx(corners[0], abs=0.3)
    assert drawn_path(page) != path
    crossing = (m[0] + 6, m[1])  # corner 3 beyond the edge 1-2: the edges cross
    doc = edited(page, lambda: drag(page, '.vertex[data-vertex="3"]', to_screen(page, crossing)))
    bad = tmp_path / "crossing.json"
    bad.write_text(json.dumps(doc))
    code, _, err = cli("plan", bad, capsys=capsys)
    assert code == 2 and "cross" in err
    assert page.inner_text("#error").strip() == err.strip().replace(str(bad), "scenario")
    page.screenshot(path=shots / "3b-crossing-polygon.png")
    page.focus(".obstacle.selected")
    page.keyboard.press("Delete")
    idle(page)
    assert page.inner_text("#error") == "" and drawn_path(page) == old_path


def test_all_three_planners_side_by_side_with_their_models(page, shots):
    page.select_option("#planner", "all")
    page.check("#show-vct")
    page.check("#show-exact")
    idle(page)
    rows = page.locator("#results tbody tr")
    assert [rows.nth(k).get_attribute("data-planner") for k in range(3)] == \
           ["pst", "vct", "visibility"]
    lengths = {name: polyline_length(drawn_path(page, name))
               for name in ("pst", "vct", "visibility")}
    assert lengths["visibility"] <= min(lengths["pst"], lengths["vct"]) + 1e-9
    assert page.locator("circle.model.vct").count() == 3
    assert page.locator("line.tree.blocked").count() > 0
    page.screenshot(path=shots / "4-all-three.png")


def test_a_replay_plays_to_the_end_and_finds_the_closest_approach(page, shots):
    page.set_input_files("#file", str(CROSSING))
    idle(page)
    page.click("#simulate")
    idle(page)
    assert not page.is_disabled("#play")
    page.select_option("#speed", "64")
    page.click("#play")
    page.wait_for_function("() => document.body.dataset.replay === 'end'", timeout=30_000)
    last = int(page.get_attribute("#slider", "max"))
    assert int(page.input_value("#slider")) == last
    page.screenshot(path=shots / "5-replay-end.png")
    page.click("#to-closest")
    assert "closest approach" in page.inner_text("#clock")
    assert page.locator("circle.person").count() > 0
    page.screenshot(path=shots / "6-closest-approach.png")


def test_a_run_that_fails_says_so_on_the_page_not_only_in_a_tooltip(page, shots):
    # someone standing on the path for good: no start delay is safe, and the page says so
    # in red; the crossing, which arrives, says so plainly
    standing = Path(__file__).parent / "data" / "standing_on_the_path.json"
    page.set_input_files("#file", str(standing))
    idle(page)
    page.click("#simulate")
    idle(page)
    outcome = page.inner_text("#outcome")
    assert "no_safe_schedule" in outcome and "COLLIDED" in outcome
    assert "failed" in page.get_attribute("#outcome", "class")
    page.screenshot(path=shots / "5b-failed-run.png")
    page.set_input_files("#file", str(CROSSING))
    idle(page)
    page.click("#simulate")
    idle(page)
    assert "arrived" in page.inner_text("#outcome")
    assert "failed" not in (page.get_attribute("#outcome", "class") or "")


def test_an_online_replay_shows_the_predictions_of_each_step(page, server, shots):
    page.set_input_files("#file", str(CROSSING))
    idle(page)
    page.select_option("#policy", "replan")
    with page.expect_response("**/api/simulate") as reply:
        page.click("#simulate")
    run = reply.value.json()
    idle(page)
    times, dt = run["times"], run["dt"]
    def step_of(frame):
        return min(math.floor(times[frame] / dt + 1e-9), len(run["predictions"]) - 1)

    # three moments with someone in view (at the ends of a run there may be nobody)
    shown = [f for f in range(len(times)) if run["predictions"][step_of(f)]]
    seen = []
    for frame in (shown[0], shown[-1], shown[len(shown) // 2]):
        seek(page, frame)
        step = step_of(frame)
        assert int(page.get_attribute("g.seen", "data-step")) == step
        drawn = page.eval_on_selector_all("circle.seen-disc", """(discs) => discs.map(
            (d) => ["cx", "cy", "r"].map((a) => Number(d.getAttribute(a))))""")
        assert drawn == [d for person in run["predictions"][step] for d in person["discs"]]
        assert f"predictions made at {step * dt:.2f} s" in page.inner_text("#clock")
        seen.append(drawn)
    assert seen[0] != seen[1] != seen[2] != seen[0]
    page.screenshot(path=shots / "6b-online-predictions.png")  # the middle of the run


def test_a_broken_file_shows_the_cli_message(page, tmp_path, shots, capsys):
    broken = tmp_path / "broken.yaml"
    broken.write_text("workspace: {min: [0, 0], max: [10, 10]}\nrobot: {start: [1, 1], "
                      "goal: [9, 9], radius: 0.5}\nobstacles:\n  - polygon: [[1, 1], [2, 2]]\n")
    code, _, err = cli("plan", broken, capsys=capsys)
    assert code == 2
    page.set_input_files("#file", str(broken))
    page.wait_for_function("() => document.getElementById('error').textContent !== ''")
    shown = page.inner_text("#error").strip()
    assert shown == err.strip().replace(str(tmp_path) + "/", "")
    page.screenshot(path=shots / "7-broken-file.png")
    # dropped on the page, the same
    page.evaluate("""(text) => {
        const data = new DataTransfer();
        data.items.add(new File([text], 'dropped.json', {type: 'application/json'}));
        document.getElementById('drop').dispatchEvent(
            new DragEvent('drop', {dataTransfer: data, bubbles: true}));
    }""", "{\"workspace\": 1}")
    page.wait_for_function("() => document.getElementById('error').textContent.includes('dropped')")
    assert "workspace" in page.inner_text("#error")


def test_a_slow_scene_says_the_budget_ran_out_or_the_server_stopped_it(page, server,
                                                                        tmp_path, shots):
    slow = tmp_path / "slow.json"
    slow.write_text(json.dumps(slow_scene(800, name="800 polygons, a 1 µs budget")))
    page.fill("#budget", "0.000001")
    page.set_input_files("#file", str(slow))
    idle(page)
    assert page.get_attribute("#results tbody tr", "data-status") == "budget_exhausted"
    assert "budget ran out" in page.inner_text("#notice")
    page.screenshot(path=shots / "8-budget-ran-out.png")
    with time_limit(server, 0.05):  # the exact planner has no budget: the server's limit
        page.select_option("#planner", "visibility")
        page.wait_for_function("() => document.getElementById('error').textContent !== ''")
        idle(page)
    assert "stopped this request after its limit of 0.05 s" in page.inner_text("#error")
    assert page.locator("#results tbody tr").count() == 0
    assert page.locator("polyline.path").count() == 0
    page.screenshot(path=shots / "8b-server-limit.png")
    page.select_option("#planner", "pst")  # the server serves on
    idle(page)
    assert page.inner_text("#error") == "" and page.locator("#results tbody tr").count() == 1


def test_the_html_file_works_without_a_server(browser, tmp_path, shots, capsys):
    out = tmp_path / "crate.html"
    assert cli("view", CRATE, "--html", out, capsys=capsys)[0] == 0
    context = browser.new_context(viewport=VIEWPORT)
    page = context.new_page()
    asked = []
    page.on("request", lambda r: asked.append(r.url))
    page.goto(out.as_uri())
    idle(page)
    assert "precomputed" in page.inner_text("#mode")
    assert "Drag" not in page.inner_text("#hint") and "bitangent serve" in page.inner_text("#hint")
    assert "arrived" in page.inner_text("#outcome")  # the run's outcome, as served pages show it
    assert page.locator("#results tbody tr").count() == 3
    page.select_option("#speed", "64")
    last = int(page.get_attribute("#slider", "max"))
    seek(page, last - 40)  # 4 s before the end
    page.click("#play")
    page.wait_for_function("() => document.body.dataset.replay === 'end'", timeout=30_000)
    assert asked == [out.as_uri()]  # nothing else: no server, no network
    page.screenshot(path=shots / "9-html-file.png")
    context.close()
