// Drawing a polygon obstacle: each click on the map adds a corner; a click on the first
// corner (or Enter) closes it, Escape drops it. The polygon goes to `onClose`, unchecked:
// the server checks it as it checks any scenario, and the page shows its message.
"use strict";
(function (BT) {
  let points = null, onClose = null;

  function finish(closed) {
    const done = points, callback = onClose;
    points = null; onClose = null;
    BT.drawSketch(null);
    document.body.dataset.drawing = "off";
    document.getElementById("draw-polygon").setAttribute("aria-pressed", "false");
    if (closed && done.length >= 3) callback(done);
  }

  BT.sketch = {
    active: () => points !== null,
    start(callback) {
      points = []; onClose = callback;
      document.body.dataset.drawing = "on";
      document.getElementById("draw-polygon").setAttribute("aria-pressed", "true");
    },
    click(at) {  // near the first corner (in screen terms: a percent of the scene) closes
      const first = points[0];
      if (points.length >= 3 && Math.hypot(at[0] - first[0], at[1] - first[1]) < BT.scale * 1.2)
        return finish(true);
      points.push(at);
      BT.drawSketch(points);
    },
    key(event) {  // true when the key was the sketch's
      if (event.key === "Enter") finish(true);
      else if (event.key === "Escape") finish(false);
      else return false;
      return true;
    },
    cancel: () => { if (points !== null) finish(false); },
  };
})(window.BT);
