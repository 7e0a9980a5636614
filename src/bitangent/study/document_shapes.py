"""The section of docs/study.md on polygon people: the same small study with disc people
and with polygon people (`scene.people_shape`), every number read from the two committed
summaries (`bitangent.study.document`)."""

from __future__ import annotations

__all__ = ["SHAPE_RUNS", "people_shapes"]

SHAPE_RUNS = {"people-disc": "small study, disc people",
              "people-polygon": "small study, polygon people (`scene.people_shape: polygon`)"}


def _cell(summary, planner, policy, n_static, n_dynamic):
    for c in summary["cells"]:
        if (c["planner"], c["policy"], c["variant"], c["n_static"], c["n_dynamic"]) == (
                planner, policy, "default", n_static, n_dynamic):
            return c
    return None


def people_shapes(runs) -> list[str]:
    """The table and its paragraph, or nothing if either run is missing."""
    if not all(name in runs for name in SHAPE_RUNS):
        return []
    disc = runs["people-disc"]
    ns, nd = max(disc["config"]["n_static"]), max(disc["config"]["n_dynamic"])
    out = ["## 8. Polygon people", "",
           "The paper's people are polygons. With `scene.people_shape: polygon` each person "
           "is a seeded convex polygon on an ellipse as long as the disc person's diameter "
           "and narrower, turned at random (`study/people_shapes.py`), inside the disc "
           "person of the same seed, on the same walk, translating without turning; the "
           "policies time the path on the polygon and the run is verified on it, exactly "
           "(`motion/footprint.py`). Collisions over every cell; arrival, delay and length "
           f"means in the cell with {ns} static obstacles and {nd} people.", "",
           "| people | planner | policy | collided | T_arr (steps) | delay (steps) | "
           "length (px) |", "|" + "---|" * 7]
    for name in SHAPE_RUNS:
        s = runs[name]["summary"]
        shape = s["reading"]["people_shape"]
        for c in s["collisions_by_policy"]:
            cell = _cell(s, c["planner"], c["policy"], ns, nd)
            out.append(f"| {shape} | {c['planner']} | {c['policy']} | {c['k']} / {c['n']} | "
                       f"{cell['T_arr_steps']['mean']:.2f} | {cell['delay_steps_mean']:.2f} | "
                       f"{cell['path_length']['mean']:.2f} |")
    return out + ["", *_shape_sentences(runs), ""]


def _shape_sentences(runs) -> list[str]:
    paper = {name: max(c["k"] for c in runs[name]["summary"]["collisions_by_policy"]
                       if c["policy"] == "paper") for name in SHAPE_RUNS}
    safe = {name: runs[name]["summary"]["invariants"]["no_collision_when_arrived"]
            for name in SHAPE_RUNS}
    return [f"Paths do not depend on people, so lengths are equal. `delay` and `wait` never "
            f"collide with either shape ({safe['people-disc']['violations']} of "
            f"{safe['people-disc']['checked']} and {safe['people-polygon']['violations']} of "
            f"{safe['people-polygon']['checked']} arrived runs), and wait a little less for "
            f"polygons, which leave gaps their discs would fill. The paper's single-instant "
            f"rule collides less often with polygon people (at most {paper['people-polygon']} "
            f"runs per planner against {paper['people-disc']}), because a polygon is smaller "
            f"than its disc; its own test still measures the disc, so it is no safer by "
            f"design."]
