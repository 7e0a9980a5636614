// The replay of a run: people with their predicted motion, the robot and its trail, a time
// slider, play and pause, and the moment of minimum clearance marked. An online run shows,
// at each step, the people as the robot predicted them then (discs growing with look-ahead).
"use strict";
(function (BT) {
  const $ = (id) => document.getElementById(id);
  let run = null, frame = 0, playing = false, lastTick = null, clock = 0;

  function fmt(x, digits) { return x == null ? "—" : Number(x).toFixed(digits); }

  // the step whose predictions hold at time t: the last one made at or before t
  function stepAt(t) { return Math.min(Math.floor(t / run.dt + 1e-9), run.predictions.length - 1); }

  function drawPredictions(g, step) {
    const seen = BT.el("g", { class: "seen", "data-step": step }, g);
    for (const person of run.predictions[step]) {
      const n = person.discs.length;
      person.discs.forEach(([x, y, r], k) => BT.el("circle", {
        cx: x, cy: y, r, class: "seen-disc", "data-id": person.id, "data-ahead": k,
        "fill-opacity": (0.22 * (n - k)) / n }, seen));
    }
  }

  function show(k) {
    frame = Math.max(0, Math.min(k, run.times.length - 1));
    clock = run.times[frame];
    $("slider").value = frame;
    const g = BT.clear("replay");
    const closest = run.clearance.frame;
    const step = run.predictions ? stepAt(clock) : null;
    if (step != null) drawPredictions(g, step);
    run.people.forEach((p) => {
      if (p.predicted.length > 1)
        BT.el("polyline", { points: BT.pointsText(p.predicted), class: "predicted" }, g);
      const at = p.xy[frame];
      const near = frame === closest && p.id === run.clearance.mover ? " closest" : "";
      if (at) BT.el("circle", { cx: at[0], cy: at[1], r: Math.max(p.radius, BT.scale * 0.2),
                                class: "person" + near, "data-id": p.id }, g);
    });
    const trail = run.robot.xy.slice(0, frame + 1);
    if (trail.length > 1) BT.el("polyline", { points: BT.pointsText(trail), class: "trail" }, g);
    if (closest != null) {
      const at = run.robot.xy[closest];
      BT.el("circle", { cx: at[0], cy: at[1], r: run.robot.radius, class: "closest-robot" }, g);
    }
    const here = run.robot.xy[frame];
    BT.el("circle", { cx: here[0], cy: here[1], r: Math.max(run.robot.radius, BT.scale * 0.2),
                      class: "robot" }, g);
    const atClosest = frame === closest;
    $("clock").textContent = `t = ${fmt(clock, 2)} s of ${fmt(run.arrival_time, 2)} s` +
      (step != null ? ` — predictions made at ${fmt(step * run.dt, 2)} s` : "") +
      (atClosest ? ` — closest approach: ${fmt(run.clearance.gap, 3)} to ${run.clearance.mover}` : "");
    document.body.dataset.replay = frame === run.times.length - 1 ? "end" : (playing ? "playing" : "paused");
  }

  function tick(now) {
    if (!playing) return;
    const speed = Number($("speed").value);
    if (lastTick != null) clock += ((now - lastTick) / 1000) * speed;
    lastTick = now;
    let k = frame;
    while (k < run.times.length - 1 && run.times[k + 1] <= clock) k++;
    const saved = clock;
    show(k);
    clock = saved;
    if (k >= run.times.length - 1) return pause();
    requestAnimationFrame(tick);
  }

  function play() {
    if (!run) return;
    if (frame >= run.times.length - 1) show(0);
    playing = true; lastTick = null;
    $("play").textContent = "Pause";
    document.body.dataset.replay = "playing";
    requestAnimationFrame(tick);
  }

  function pause() {
    playing = false;
    $("play").textContent = "Play";
    show(frame);
  }

  BT.replay = {
    load(data) {
      playing = false;
      run = data.times ? data : null;
      const enabled = !!run;
      for (const id of ["play", "slider"]) $(id).disabled = !enabled;
      $("to-closest").disabled = !(run && run.clearance.frame != null);
      BT.clear("replay");
      const mark = $("closest-mark");
      mark.hidden = true;
      // the run's outcome in words, marked when it did not arrive safely
      const outcome = $("outcome");
      outcome.textContent = data.summary || "";
      outcome.classList.toggle("failed", data.status !== "arrived" || !!data.collided);
      if (!run) {
        $("clock").textContent = "";
        document.body.dataset.replay = "none";
        return;
      }
      $("slider").max = run.times.length - 1;
      if (run.clearance.frame != null) {
        mark.hidden = false;
        mark.style.left = `${(100 * run.clearance.frame) / Math.max(1, run.times.length - 1)}%`;
      }
      show(0);
    },
    clear() { run = null; playing = false; BT.clear("replay"); document.body.dataset.replay = "none";
              for (const id of ["play", "slider", "to-closest"]) $(id).disabled = true;
              $("closest-mark").hidden = true; $("clock").textContent = "";
              $("outcome").textContent = ""; $("outcome").classList.remove("failed"); },
    toggle() { playing ? pause() : play(); },
    seek(k) { if (run) { playing = false; $("play").textContent = "Play"; show(k); } },
    toClosest() { if (run && run.clearance.frame != null) BT.replay.seek(run.clearance.frame); },
  };
})(window.BT);
