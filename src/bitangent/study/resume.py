"""A study's rows saved as they come in, so that an interrupted run resumes where it stopped.

`rows.partial.jsonl` in the output folder holds the config on its first line and then one line
per finished chunk of seeds. A rerun with the same config reads it back and runs only the
seeds that are missing; a different config starts afresh. The file is removed once rows.csv
is written.
"""

from __future__ import annotations

import json
import os

__all__ = ["Progress", "PARTIAL"]

PARTIAL = "rows.partial.jsonl"


class Progress:
    """The rows a study has finished so far, kept in `out_dir`."""

    def __init__(self, out_dir, config: dict):
        self.path = os.path.join(os.fspath(out_dir), PARTIAL)
        self.config = config
        self.rows: list[dict] = self._read()
        with open(self.path, "w", encoding="utf-8") as f:  # what was read, rewritten whole
            f.write(json.dumps({"config": config}) + "\n")
            if self.rows:
                f.write(json.dumps({"rows": self.rows}) + "\n")

    def _read(self) -> list[dict]:
        try:
            with open(self.path, encoding="utf-8") as f:
                lines = f.read().splitlines()
        except FileNotFoundError:
            return []
        records = []
        for line in lines:
            try:
                records.append(json.loads(line))
            except json.JSONDecodeError:  # a line cut short by the interruption, and after
                break
        if not records or records[0].get("config") != self.config:
            return []
        return [row for record in records[1:] for row in record.get("rows", ())]

    @property
    def seeds_done(self) -> frozenset:
        return frozenset(row["seed"] for row in self.rows)

    def add(self, rows: list[dict]) -> None:
        """Save one chunk's rows (every row of its seeds) at once."""
        with open(self.path, "a", encoding="utf-8") as f:
            f.write(json.dumps({"rows": rows}) + "\n")

    def finish(self) -> None:
        os.remove(self.path)
