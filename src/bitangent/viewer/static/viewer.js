// The viewer: state, the server's API, dragging, editing, loading and saving.
"use strict";
(function (BT) {
  const $ = (id) => document.getElementById(id);
  const S = { scenario: null, shapes: null, start: null, goal: null, results: {},
              selected: null, precomputed: null, added: 0 };
  // replanning: one request in flight, moves coalesced to one per animation frame
  const Q = { inFlight: false, planDirty: false, sceneDirty: false, frameAsked: false, other: 0 };

  function setState() {
    const busy = Q.inFlight || Q.planDirty || Q.sceneDirty || Q.frameAsked || Q.other > 0;
    document.body.dataset.state = busy ? "busy" : "idle";
  }

  function showError(message) { $("error").textContent = message || ""; }

  async function api(path, body) {
    const reply = await fetch(path, { method: "POST", headers: { "Content-Type": "application/json" },
                                      body: JSON.stringify(body) });
    const data = await reply.json();
    if (!reply.ok) throw new Error(data.error || `${reply.status} ${reply.statusText}`);
    return data;
  }

  function plannersShown() {
    const p = $("planner").value;
    return p === "all" ? ["pst", "vct", "visibility"] : [p];
  }

  function document_() {
    const doc = JSON.parse(JSON.stringify(S.scenario));
    doc.robot.start = S.start.slice(); doc.robot.goal = S.goal.slice();
    return doc;
  }

  // -- drawing ---------------------------------------------------------------------------
  function shown() { return { pst: $("show-pst").checked, vct: $("show-vct").checked,
                              exact: $("show-exact").checked }; }

  function drawHandles() {
    const g = BT.clear("handles"), r = Math.max(S.scenario.robot.radius, BT.scale * 0.8);
    const fixed = S.precomputed ? " fixed" : "";
    BT.el("circle", { cx: S.start[0], cy: S.start[1], r, class: "handle start" + fixed, tabindex: 0,
                      id: "start", role: "button", "data-x": S.start[0], "data-y": S.start[1],
                      "aria-label": "start; arrow keys move it" }, g);
    BT.el("polygon", { points: BT.star(BT.scale * 1.6), class: "handle goal" + fixed, tabindex: 0,
                       id: "goal", role: "button", "data-x": S.goal[0], "data-y": S.goal[1],
                       transform: `translate(${S.goal[0]} ${S.goal[1]})`,
                       "aria-label": "goal; arrow keys move it" }, g);
  }

  function drawScene() {
    BT.drawModels(S.shapes, shown());
    BT.drawObstacles(S.scenario.obstacles, S.selected);
    $("delete-obstacle").disabled = S.selected == null || !!S.precomputed;
  }

  function fmtMs(r) {
    const own = `${r.ms.toFixed(2)} ms`;
    return r.prepare_ms != null ? `${own} (+${r.prepare_ms.toFixed(1)} ms prepare)` : own;
  }

  function showResults(results) {
    S.results = results;
    BT.drawPlans(results, $("show-tree").checked);
    const body = $("results").querySelector("tbody");
    body.textContent = "";
    const notes = [];
    for (const [name, r] of Object.entries(results)) {
      const row = body.insertRow();
      row.dataset.planner = name;
      row.dataset.status = r.status;
      const cells = [BT.NAMES[name], r.status.replace("_", " "),
                     r.length == null ? "—" : r.length.toFixed(4), fmtMs(r), String(r.nodes)];
      cells.forEach((text, k) => { const c = row.insertCell(); c.textContent = text;
                                   c.className = ["planner", "status", "length", "ms", "nodes"][k]; });
      row.cells[0].style.color = BT.COLORS[name];
      if (r.reason || r.status === "budget_exhausted")
        notes.push(`${BT.NAMES[name]}: ${r.reason || "the search budget ran out"}`);
      for (const w of r.warnings) notes.push(`${BT.NAMES[name]}: ${w}`);
    }
    $("notice").textContent = notes.join("\n");
  }

  // -- the request loop ------------------------------------------------------------------
  function ask(what) {
    if (S.precomputed) return;
    if (what === "scene") Q.sceneDirty = true;
    Q.planDirty = true;
    if (!Q.frameAsked) { Q.frameAsked = true; requestAnimationFrame(() => { Q.frameAsked = false; pump(); }); }
    setState();
  }

  async function pump() {
    if (Q.inFlight || !(Q.planDirty || Q.sceneDirty)) return setState();
    Q.inFlight = true; setState();
    try {
      if (Q.sceneDirty) {
        Q.sceneDirty = false;
        const scene = await api("/api/scene", { scenario: document_() });
        S.shapes = scene.shapes;
        drawScene();
      }
      Q.planDirty = false;
      const budget = Number($("budget").value);
      const options = {};
      if (budget > 0) for (const p of ["pst", "vct"]) options[p] = { time_limit_s: budget };
      const reply = await api("/api/plan", { scenario: document_(), planners: plannersShown(),
                                             start: S.start, goal: S.goal, options });
      showResults(reply.results);
      showError("");
    } catch (e) {
      Q.planDirty = false;  // an invalid scene or a stopped request: no plan to show
      showResults({});
      showError(e.message);
    } finally {
      Q.inFlight = false;
      if (Q.planDirty || Q.sceneDirty) pump(); else setState();
    }
  }

  // -- a scene ---------------------------------------------------------------------------
  function setScene(scene) {
    BT.sketch.cancel();
    S.scenario = scene.scenario; S.shapes = scene.shapes; S.selected = null;
    S.start = S.scenario.robot.start.slice(); S.goal = S.scenario.robot.goal.slice();
    $("scene-name").textContent = S.scenario.name;
    BT.fit(S.scenario.workspace);
    drawScene(); drawHandles();
    BT.replay.clear();
    showError("");
  }

  function toWorld(event) {
    const m = document.getElementById("world").getScreenCTM().inverse();
    const p = new DOMPoint(event.clientX, event.clientY).matrixTransform(m);
    return [p.x, p.y];
  }

  // -- dragging: the start, the goal, or an obstacle --------------------------------------
  let drag = null;

  function translate(o, dx, dy) {
    const move = (ring) => ring.map(([x, y]) => [x + dx, y + dy]);
    o.polygon = move(o.polygon);
    if (o.holes) o.holes = o.holes.map(move);
  }

  function moveBy(target, dx, dy) {
    if (target === "start" || target === "goal") {
      S[target] = [S[target][0] + dx, S[target][1] + dy];
      drawHandles(); ask("plan");
      return;
    }
    if (typeof target === "number") translate(S.scenario.obstacles[target], dx, dy);
    else {  // one corner of the selected obstacle
      const ring = S.scenario.obstacles[S.selected].polygon, [x, y] = ring[target.vertex];
      ring[target.vertex] = [x + dx, y + dy];
    }
    BT.drawObstacles(S.scenario.obstacles, S.selected); ask("scene");
  }

  // what an event is about: "start", "goal", an obstacle's index, {vertex}, or null
  function targetOf(t) {
    if (t.id === "start" || t.id === "goal") return t.id;
    if (!t.classList) return null;
    if (t.classList.contains("obstacle")) return Number(t.dataset.index);
    if (t.classList.contains("vertex")) return { vertex: Number(t.dataset.vertex) };
    return null;
  }

  function onPointerDown(event) {
    if (S.precomputed) return;
    if (BT.sketch.active()) { BT.sketch.click(toWorld(event)); event.preventDefault(); return; }
    const target = targetOf(event.target);
    if (target === null) { if (S.selected != null) { S.selected = null; drawScene(); } return; }
    if (typeof target === "number" && S.selected !== target) { S.selected = target; drawScene(); }
    drag = { target, at: toWorld(event) };
    $("map").setPointerCapture(event.pointerId);
    event.preventDefault();
  }

  function onPointerMove(event) {
    if (!drag) return;
    const at = toWorld(event);
    const dx = at[0] - drag.at[0], dy = at[1] - drag.at[1];
    drag.at = at;
    moveBy(drag.target, dx, dy);
  }

  function onPointerUp() { drag = null; }

  function onKey(event) {
    if (S.precomputed) return;
    const target = targetOf(event.target);
    if (target === null) return;
    const step = BT.scale * (event.shiftKey ? 10 : 1);
    const moves = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] };
    if (moves[event.key]) {
      moveBy(target, ...moves[event.key]);
      event.preventDefault();
      refocus(target);
    } else if (event.key === "Delete" || event.key === "Backspace") {
      if (typeof target === "number") { S.selected = target; deleteSelected(); }
      else if (typeof target === "object") deleteVertex(target.vertex);
      event.preventDefault();
    }
  }

  function refocus(target) {  // the redrawn element takes the focus back
    const node = typeof target === "number"
      ? document.querySelector(`.obstacle[data-index="${target}"]`)
      : typeof target === "object" ? document.querySelector(`.vertex[data-vertex="${target.vertex}"]`)
      : $(target);
    if (node) node.focus();
  }

  // -- editing, saving, loading ------------------------------------------------------------
  function addObstacle(polygon) {
    const ids = new Set(S.scenario.obstacles.map((o) => o.id));
    let id; do { id = `added-${++S.added}`; } while (ids.has(id));
    S.scenario.obstacles.push({ id, polygon });
    S.selected = S.scenario.obstacles.length - 1;
    drawScene();
    ask("scene");
    refocus(S.selected);
  }

  function addSquare() {
    const ws = S.scenario.workspace;
    const side = 0.08 * Math.min(ws.max[0] - ws.min[0], ws.max[1] - ws.min[1]);
    const cx = (ws.min[0] + ws.max[0]) / 2, cy = (ws.min[1] + ws.max[1]) / 2, h = side / 2;
    addObstacle([[cx - h, cy - h], [cx + h, cy - h], [cx + h, cy + h], [cx - h, cy + h]]);
  }

  function drawPolygon() {
    if (BT.sketch.active()) return BT.sketch.key({ key: "Enter" });
    S.selected = null; drawScene();
    BT.sketch.start(addObstacle);
  }

  function deleteVertex(k) {  // a polygon keeps three corners at least
    const ring = S.scenario.obstacles[S.selected].polygon;
    if (ring.length <= 3) return showError("a polygon needs three corners; Delete the obstacle instead");
    ring.splice(k, 1);
    BT.drawObstacles(S.scenario.obstacles, S.selected); ask("scene");
    refocus({ vertex: Math.min(k, ring.length - 1) });
  }

  function deleteSelected() {
    if (S.selected == null) return;
    S.scenario.obstacles.splice(S.selected, 1);
    S.selected = null;
    BT.drawObstacles(S.scenario.obstacles, null);
    ask("scene");
  }

  function save() {
    const blob = new Blob([JSON.stringify(document_(), null, 2) + "\n"], { type: "application/json" });
    const a = document.createElement("a");
    a.href = URL.createObjectURL(blob);
    a.download = `${(S.scenario.name || "scenario").replace(/[^\w.-]+/g, "_")}.json`;
    document.body.appendChild(a); a.click(); a.remove();
    setTimeout(() => URL.revokeObjectURL(a.href), 1000);
  }

  async function busyWith(work) {  // the page is busy (not idle) until `work` is done
    Q.other++; setState();
    try { await work(); } catch (e) { showError(e.message); } finally { Q.other--; setState(); }
  }

  function loadFile(file) {
    if (S.precomputed) return showError("loading a file needs the server: bitangent serve FILE");
    return busyWith(async () => {
      const scene = await api("/api/load", { name: file.name, text: await file.text() });
      setScene(scene);
      ask("plan");
    });
  }

  function simulate() {
    if (S.precomputed) return BT.replay.load(S.precomputed.run);
    const planner = $("planner").value === "all" ? "pst" : $("planner").value;
    return busyWith(async () => {
      BT.replay.load(await api("/api/simulate", { scenario: document_(), planner,
                                                   policy: $("policy").value }));
      showError("");
    });
  }

  // -- wiring --------------------------------------------------------------------------------
  function wire() {
    const map = $("map");
    map.addEventListener("pointerdown", onPointerDown);
    map.addEventListener("pointermove", onPointerMove);
    map.addEventListener("pointerup", onPointerUp);
    map.addEventListener("pointercancel", onPointerUp);
    map.addEventListener("keydown", onKey);
    $("planner").addEventListener("change", () => S.precomputed ? showPrecomputed() : ask("plan"));
    $("budget").addEventListener("change", () => ask("plan"));
    for (const id of ["show-pst", "show-vct", "show-exact"])
      $(id).addEventListener("change", () => BT.drawModels(S.shapes, shown()));
    $("show-tree").addEventListener("change", () => BT.drawPlans(S.results, $("show-tree").checked));
    $("add-obstacle").addEventListener("click", addSquare);
    $("draw-polygon").addEventListener("click", drawPolygon);
    document.addEventListener("keydown", (e) => { if (BT.sketch.active() && BT.sketch.key(e)) e.preventDefault(); });
    $("delete-obstacle").addEventListener("click", deleteSelected);
    $("save").addEventListener("click", save);
    $("simulate").addEventListener("click", simulate);
    $("play").addEventListener("click", () => BT.replay.toggle());
    $("slider").addEventListener("input", () => BT.replay.seek(Number($("slider").value)));
    $("to-closest").addEventListener("click", () => BT.replay.toClosest());
    $("file").addEventListener("change", () => { const f = $("file").files[0]; if (f) loadFile(f); });
    document.addEventListener("dragover", (e) => { e.preventDefault(); $("drop").classList.add("over"); });
    document.addEventListener("dragleave", () => $("drop").classList.remove("over"));
    document.addEventListener("drop", (e) => {
      e.preventDefault(); $("drop").classList.remove("over");
      const f = e.dataTransfer.files[0]; if (f) loadFile(f);
    });
  }

  function showPrecomputed() {
    const keep = {};
    for (const p of plannersShown()) keep[p] = S.precomputed.plans[p];
    showResults(keep);
  }

  async function start() {
    wire();
    BT.makeLayers();
    const embedded = document.getElementById("bitangent-data");
    if (embedded) {
      S.precomputed = JSON.parse(embedded.textContent);
      setScene(S.precomputed.scene);
      $("planner").value = "all";
      $("mode").textContent = "precomputed: the plans for the file's own start and goal; " +
                              "`bitangent serve` to drag and edit";
      for (const id of ["add-obstacle", "draw-polygon", "delete-obstacle", "budget", "file", "policy"])
        $(id).disabled = true;
      $("hint").textContent = "This page was computed by `bitangent view`: it replays the " +
        "file's own plans and run. To drag the start or the goal, or to edit the obstacles, " +
        "open the scenario with `bitangent serve`.";
      showPrecomputed();
      BT.replay.load(S.precomputed.run);
      if (S.precomputed.run.policy) $("policy").value = S.precomputed.run.policy;
      return setState();
    }
    $("mode").textContent = "live";
    try {
      const reply = await (await fetch("/api/initial")).json();
      if (reply.scene) { setScene(reply.scene); ask("plan"); }
      else { showError("no scenario yet: drop a scenario file here"); setState(); }
    } catch (e) { showError(e.message); setState(); }
  }

  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
})(window.BT);
