// Drawing on the SVG map, in world coordinates (a group flips y so that y points up).
"use strict";
window.BT = window.BT || {};
(function (BT) {
  const NS = "http://www.w3.org/2000/svg";
  BT.COLORS = { pst: "#1f77b4", vct: "#e67300", visibility: "#2ca02c" };
  BT.NAMES = { pst: "PST", vct: "VCT", visibility: "exact" };

  BT.el = function (tag, attrs, parent) {
    const node = document.createElementNS(NS, tag);
    for (const [key, value] of Object.entries(attrs || {})) node.setAttribute(key, value);
    if (parent) parent.appendChild(node);
    return node;
  };

  BT.layer = function (name) {
    const world = document.getElementById("world");
    let g = world.querySelector(`g[data-layer="${name}"]`);
    if (!g) g = BT.el("g", { "data-layer": name }, world);
    return g;
  };

  BT.clear = function (name) {
    const g = BT.layer(name);
    while (g.firstChild) g.removeChild(g.firstChild);
    return g;
  };

  BT.pointsText = (pts) => pts.map((p) => `${p[0]},${p[1]}`).join(" ");
  BT.ringsPath = (rings) => rings.map((r) => "M" + BT.pointsText(r) + "Z").join(" ");

  // The layers, bottom to top, made once so that redrawing one keeps the order.
  BT.makeLayers = function () {
    for (const name of ["border", "exact", "pst", "vct", "obstacles", "tree", "paths",
                        "replay", "handles", "sketch"]) BT.layer(name);
  };

  // Fit the view to the workspace; `scale` is one percent of its diagonal.
  BT.fit = function (ws) {
    const [x0, y0] = ws.min, [x1, y1] = ws.max;
    const margin = 0.03 * Math.max(x1 - x0, y1 - y0);
    const svg = document.getElementById("map");
    svg.setAttribute("viewBox", `${x0 - margin} ${y0 - margin} ${x1 - x0 + 2 * margin} ` +
                                `${y1 - y0 + 2 * margin}`);
    document.getElementById("world").setAttribute("transform", `matrix(1 0 0 -1 0 ${y0 + y1})`);
    BT.scale = Math.hypot(x1 - x0, y1 - y0) / 100;
    const border = BT.clear("border");
    BT.el("rect", { x: x0, y: y0, width: x1 - x0, height: y1 - y0, class: "border" }, border);
  };

  BT.drawModels = function (shapes, shown) {
    const exact = BT.clear("exact"), pst = BT.clear("pst"), vct = BT.clear("vct");
    exact.style.display = shown.exact ? "" : "none";
    pst.style.display = shown.pst ? "" : "none";
    vct.style.display = shown.vct ? "" : "none";
    shapes.exact.forEach((rings) => BT.el("path", { d: BT.ringsPath(rings), class: "model exact" }, exact));
    BT.el("rect", { x: shapes.box[0], y: shapes.box[1], width: Math.max(0, shapes.box[2] - shapes.box[0]),
                    height: Math.max(0, shapes.box[3] - shapes.box[1]), class: "model exact box" }, exact);
    shapes.pst.forEach((ring) => BT.el("polygon", { points: BT.pointsText(ring), class: "model pst" }, pst));
    shapes.vct.forEach(([x, y, r]) => BT.el("circle", { cx: x, cy: y, r: r, class: "model vct" }, vct));
  };

  BT.drawObstacles = function (obstacles, selected) {
    const g = BT.clear("obstacles");
    obstacles.forEach((o, i) => {
      const rings = [o.polygon, ...(o.holes || [])];
      const node = BT.el("path", { d: BT.ringsPath(rings), class: "obstacle", tabindex: 0,
                                   "data-index": i, "data-id": o.id, role: "button",
                                   "aria-label": `obstacle ${o.id}; arrow keys move it, Delete removes it` }, g);
      if (i === selected) node.classList.add("selected");
    });
    if (selected != null && obstacles[selected]) {  // the selected one's corners, to drag
      const r = BT.scale * 0.7;
      obstacles[selected].polygon.forEach(([x, y], k) => BT.el("circle", {
        cx: x, cy: y, r, class: "vertex", tabindex: 0, role: "button", "data-vertex": k,
        "aria-label": `corner ${k + 1}; arrow keys move it, Delete removes it` }, g));
    }
  };

  // The polygon being drawn: its corners so far, the first one larger (click it to close).
  BT.drawSketch = function (points) {
    const g = BT.clear("sketch");
    if (!points) return;
    if (points.length > 1) BT.el("polyline", { points: BT.pointsText(points), class: "sketch" }, g);
    points.forEach(([x, y], k) => BT.el("circle", { cx: x, cy: y, r: BT.scale * (k ? 0.5 : 1.0),
                                                   class: "sketch-corner" + (k ? "" : " first") }, g));
  };

  function drawTree(g, name, tree) {
    const color = BT.COLORS[name];
    for (const [a, b] of tree.expanded)
      BT.el("line", { x1: a[0], y1: a[1], x2: b[0], y2: b[1], class: "tree expanded", stroke: color,
                      "data-planner": name }, g);
    for (const [a, b] of tree.blocked)
      BT.el("line", { x1: a[0], y1: a[1], x2: b[0], y2: b[1], class: "tree blocked", "data-planner": name }, g);
    if (tree.chosen.length)
      BT.el("polyline", { points: BT.pointsText(tree.chosen), class: "tree chosen", stroke: color,
                          "data-planner": name }, g);
  }

  BT.drawPlans = function (results, showTree) {
    const paths = BT.clear("paths"), tree = BT.clear("tree");
    tree.style.display = showTree ? "" : "none";
    for (const [name, r] of Object.entries(results)) {
      drawTree(tree, name, r.tree);
      if (!r.path.length) continue;
      BT.el("polyline", { points: BT.pointsText(r.path), class: "path", stroke: BT.COLORS[name],
                          "data-planner": name, "data-length": r.length }, paths);
    }
  };

  BT.star = function (size) {
    const pts = [];
    for (let k = 0; k < 10; k++) {
      const a = Math.PI / 2 + (k * Math.PI) / 5, r = k % 2 ? size * 0.45 : size;
      pts.push([r * Math.cos(a), r * Math.sin(a)]);
    }
    return BT.pointsText(pts);
  };
})(window.BT);
