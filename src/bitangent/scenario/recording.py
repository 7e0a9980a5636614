"""A pedestrian recording read: an obsmat file or a `t,id,x,y` CSV, as rows (t seconds, id,
x, y), each bad line named.

An obsmat file (ETH/BIWI layout, `frame id x z y vx vz vy`, see `ucy`) counts time in video
frames; `fps` turns them into seconds, and the velocity columns say whether it is the right
rate (a warning when they disagree). A CSV counts seconds and metres already.

>>> rec = parse_recording("t,id,x,y\\n0,1,0,0\\n0.4,1,0.5,0\\n", "walk.csv")
>>> rec.rows.tolist(), rec.warnings
([[0.0, 1.0, 0.0, 0.0], [0.4, 1.0, 0.5, 0.0]], ())
>>> parse_recording("0,1,0,0\\n", "one.csv")
Traceback (most recent call last):
...
bitangent.errors.ScenarioError: one.csv: person 1 has a single sample at t = 0 s; a track needs at least 2
"""

from __future__ import annotations

import io
import math
import os
from dataclasses import dataclass

import numpy as np

from ..errors import ScenarioError
from . import ucy

__all__ = ["Recording", "read_recording", "parse_recording"]

_FPS_AGREEMENT = 0.2  # the velocity columns and the frame rate may disagree by 20 %
_OBSMAT_COLUMNS, _CSV_COLUMNS = 8, 4
_CSV_NAMES = ("t", "id", "x", "y")
_WALKING = (0.05, 5.0)  # m/s: a crowd whose median speed lies outside is in other units
_UCY_SCENES = ("zara", "students", "uni_examples", "arxiepiskopi", "crowds_")


@dataclass(frozen=True)
class Recording:
    """Rows (t seconds, id, x, y) sorted by person then time; sentences worth a warning; the
    file it came from; a CSV's ids as written when they are words (id k is names[k]);
    whether it was a CSV (seconds) or obsmat (frames)."""
    rows: np.ndarray
    warnings: tuple[str, ...] = ()
    source: str = ""
    names: tuple[str, ...] | None = None
    csv: bool = False

    @property
    def credit(self) -> str:
        """Whose trajectories these are: UCY's credit for their scenes' files (by the file's
        or its folder's name, as the authors ask), else the file's name."""
        name = os.path.basename(self.source)
        folder = os.path.basename(os.path.dirname(self.source))  # OpenTraj's zara01/obsmat.txt
        if name.lower().startswith(_UCY_SCENES) or folder.lower().startswith(_UCY_SCENES):
            return ucy.CREDIT
        return f"Pedestrian trajectories from {name}." if name else "Pedestrian trajectories."


def read_recording(path: str | os.PathLike, fps: float = ucy.FPS) -> Recording:
    """An obsmat file (frames at `fps`), or a CSV `t,id,x,y` (seconds) when named .csv or
    when its first line has commas."""
    name = os.fspath(path)
    try:
        with open(name, encoding="utf-8") as f:
            text = f.read()
    except (OSError, UnicodeDecodeError) as e:
        raise ScenarioError(f"{name}: cannot read the recording ({e})") from None
    return parse_recording(text, name, fps)


def parse_recording(text: str, source: str, fps: float = ucy.FPS) -> Recording:
    if not (isinstance(fps, (int, float)) and math.isfinite(fps) and fps > 0):
        raise ScenarioError(f"{source}: fps must be a finite number > 0, got {fps!r}")
    first = next((line.rstrip("\r\n") for line in io.StringIO(text) if line.strip()), None)
    if first is None:
        raise ScenarioError(f"{source}: the recording is empty")
    as_csv = source.lower().endswith(".csv") or "," in first
    header = as_csv and not all(map(_parses, first.split(",")))
    if not as_csv:
        order, width = list(range(_OBSMAT_COLUMNS)), _OBSMAT_COLUMNS
    elif header:
        order, width = _csv_order(first, source)
    else:
        order, width = list(range(_CSV_COLUMNS)), _CSV_COLUMNS
    table, names = _fast_table(text, first, as_csv, header, width), None
    if table is None:  # words, or something wrong: read line by line, name it
        table, names = _table(_lines(text, header), source, as_csv, width, order)
    else:
        table = table[:, order]
    if not len(table):
        raise ScenarioError(f"{source}: the recording has a header and no rows")
    if as_csv:
        rows, warnings = table, ()
    else:
        if (table[:, 0] < 0).any():
            k = int(np.flatnonzero(table[:, 0] < 0)[0])
            raise ScenarioError(f"{source}: line {_lines(text, header)[k][0]}: frame "
                                f"{table[k, 0]:g} is negative")
        rows = np.column_stack([table[:, 0] / fps, table[:, 1], table[:, 2], table[:, 4]])
        warnings = _fps_check(table, fps, source)
    rows = rows[np.lexsort((rows[:, 0], rows[:, 1]))]
    _check_tracks(rows, source, names)
    return Recording(rows, warnings + (_speed_check(rows, source) if as_csv else ()), source,
                     names, as_csv)


def _csv_order(header: str, source: str) -> tuple[list[int], int]:
    """Where t (or time), id, x and y are among a CSV header's columns (in any order, any
    case; other columns, a tracker's vx or label, are left unread), and how many there are."""
    names = [name.strip().lower() for name in header.split(",")]
    names = ["t" if name == "time" else name for name in names]
    if any(names.count(name) != 1 for name in _CSV_NAMES):
        hint = (" (a CSV counts seconds: turn frames into t first)" if "frame" in names
                else "")
        raise ScenarioError(f"{source}: line 1: the header names the columns "
                            f"{','.join(names)}; a CSV recording needs t,id,x,y, each once, "
                            f"in any order{hint}")
    return [names.index(name) for name in _CSV_NAMES], len(names)


def _parses(text: str) -> bool:
    """Whether `text` reads as a float at all (a header's names do not; 'nan' does, and is
    then refused by `_numbers`)."""
    try:
        float(text)
    except ValueError:
        return False
    return True


def _numbers(fields, where: str, columns=None) -> list[float]:
    """The fields as floats; one that is not a finite number is refused, named at `where`
    and by its column (`columns`, 0-based, or its place among `fields`)."""
    out = []
    for k, text in zip(range(len(fields)) if columns is None else columns, fields):
        try:
            value = float(text)
        except ValueError:
            value = math.nan
        if not math.isfinite(value):
            raise ScenarioError(f"{where}, column {k + 1}: {text.strip()!r:.30} is not a "
                                f"finite number")
        out.append(value)
    return out


def _lines(text: str, header: bool) -> list[tuple[int, str]]:
    """(line number, line) of the data lines: blank ones and the header left out."""
    lines = [(k + 1, line) for k, line in enumerate(text.splitlines()) if line.strip()]
    return lines[1:] if header else lines


def _fast_table(text: str, first: str, as_csv: bool, header: bool,
                width: int) -> np.ndarray | None:
    """The table read by numpy, a few times faster and leaner than line by line (a recording
    of millions of rows), or None when a line is not as `_table` wants it (or a column holds
    words): then `_table` reads it, or says which line is wrong. `first` is the first
    non-blank line (the header, when there is one)."""
    if header:  # only blanks come before it
        text = text[text.index(first) + len(first):]
    if not text.strip():
        return None
    try:
        table = np.loadtxt(io.StringIO(text), delimiter="," if as_csv else None,
                           comments=None, ndmin=2)
    except ValueError:
        return None
    if table.shape[1] != width or not np.isfinite(table).all():
        return None
    return table


def _table(lines, source: str, as_csv: bool, width: int,
           order: list[int]) -> tuple[np.ndarray, tuple[str, ...] | None]:
    """The table line by line, a CSV's in t,id,x,y order (its other columns unread), and a
    CSV's ids as written when any is a word (a tracker's `ped_12`): then each id is its
    index among them."""
    layout = ("t,id,x,y" if width == _CSV_COLUMNS else "as its header") if as_csv else \
        "frame id x z y vx vz vy"
    out, ids = [], []
    for number, line in lines:
        fields = line.split(",") if as_csv else line.split()
        where = f"{source}: line {number}"
        if len(fields) != width:
            raise ScenarioError(f"{where}: expected {width} columns ({layout}), got "
                                f"{len(fields)}")
        fields = [fields[k] for k in order]
        if as_csv:
            ids.append(fields[1].strip())
            if not ids[-1]:
                raise ScenarioError(f"{where}, column {order[1] + 1}: the id is empty")
            if not _parses(ids[-1]):  # a word: coded below
                fields[1] = "0"
        out.append(_numbers(fields, where, order))
    table = np.array(out, dtype=float)
    if all(map(_parses, ids)):
        return table, None
    names, codes = np.unique(np.array(ids), return_inverse=True)
    table[:, 1] = codes
    return table, tuple(str(n) for n in names)


def _check_tracks(rows: np.ndarray, source: str, names: tuple[str, ...] | None) -> None:
    """Each id has at least two samples, at distinct times."""
    ids, first, counts = np.unique(rows[:, 1], return_index=True, return_counts=True)
    if (counts < 2).any():
        k = int(np.flatnonzero(counts < 2)[0])
        raise ScenarioError(f"{source}: person {ucy._id_text(ids[k], names)} has a single "
                            f"sample at t = {rows[first[k], 0]:g} s; a track needs at least 2")
    same = (np.diff(rows[:, 1]) == 0) & (np.diff(rows[:, 0]) == 0)
    if same.any():
        k = int(np.flatnonzero(same)[0])
        raise ScenarioError(f"{source}: person {ucy._id_text(rows[k, 1], names)} has two "
                            f"samples at t = {rows[k, 0]:g} s")


def _speed_check(rows: np.ndarray, source: str) -> tuple[str, ...]:
    """A warning when the people of a CSV (sorted by person, then time) walk at a median
    speed no person walks at (0.05 to 5 m/s): its units are not seconds and metres."""
    same = (np.diff(rows[:, 1]) == 0) & (np.diff(rows[:, 0]) > 0)
    speed = np.hypot(np.diff(rows[:, 2]), np.diff(rows[:, 3]))[same] / np.diff(rows[:, 0])[same]
    moving = speed[speed > 0]
    if len(moving) < 3:
        return ()
    median = float(np.median(moving))
    if _WALKING[0] <= median <= _WALKING[1]:
        return ()
    return (f"{source}: its people move at a median {median:.3g} m/s, if its units are "
            f"seconds and metres, as a CSV recording's are; convert them (centimetres? "
            f"milliseconds?)",)


def _fps_check(table: np.ndarray, fps: float, source: str) -> tuple[str, ...]:
    """Compare the speeds the frame rate implies with the velocity columns' speeds."""
    table = table[np.lexsort((table[:, 0], table[:, 1]))]
    same = np.diff(table[:, 1]) == 0
    step = np.hypot(np.diff(table[:, 2]), np.diff(table[:, 4]))[same]
    seconds = np.diff(table[:, 0])[same] / fps
    listed = np.hypot(table[:-1, 5], table[:-1, 7])[same]
    moving = listed > 0.1
    if moving.sum() < 3:
        return ()
    ratio = float(np.median(step[moving] / seconds[moving]) / np.median(listed[moving]))
    if abs(ratio - 1) <= _FPS_AGREEMENT:
        return ()
    return (f"{source}: at {fps:g} fps the positions move {ratio:.2f} times as fast as the "
            f"velocity columns say; the frame rate is probably about {fps / ratio:.3g} fps "
            f"(give --fps)",)
