"""The CSV export: one tidy table, `kind,id,t,x,y`, a row per sample.

`kind` is "robot" or "person", `id` the robot's ("robot") or the person's id, `t` seconds
from the start, `x, y` world coordinates. The robot's rows come first, then the people's by
time. `df[df.kind == "robot"][["t", "x", "y"]]` is the robot's trajectory in pandas.
"""

from __future__ import annotations

import csv

__all__ = ["write_csv", "COLUMNS"]

COLUMNS = ("kind", "id", "t", "x", "y")


def write_csv(record, path: str) -> None:
    with open(path, "w", newline="", encoding="utf-8") as f:
        out = csv.writer(f)
        out.writerow(COLUMNS)
        out.writerows(("robot", "robot", repr(t), repr(x), repr(y)) for t, x, y in record.robot)
        out.writerows(("person", pid, repr(t), repr(x), repr(y))
                      for t, pid, x, y in record.people)
