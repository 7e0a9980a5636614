"""Where an output may be written: checked before any work, so that a typo in a path costs
nothing (no planning, no study) and is named with the flag that gave it. Pictures (viz) and
exports share the check."""

from __future__ import annotations

import os

from ..errors import OutputError, require

__all__ = ["writable_path", "known_format", "export_path", "EXPORT_FORMATS"]

EXPORT_FORMATS = ("geojson", "csv", "mcap")


def writable_path(path, flag: str) -> str:
    """`path` if a file can be written there (its folder exists and is writable)."""
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    if os.path.isdir(path):
        raise OutputError(f"{flag} {path}: is a folder; give a file name")
    if not os.path.isdir(folder):
        raise OutputError(f"{flag} {path}: the folder {folder} does not exist")
    if not os.access(folder, os.W_OK):
        raise OutputError(f"{flag} {path}: cannot write into the folder {folder}")
    return path


def known_format(path: str, flag: str, formats: tuple[str, ...], what: str) -> str:
    """The extension of `path`, if it is one of `formats`."""
    ext = os.path.splitext(path)[1].lower().lstrip(".")
    if ext not in formats:
        got = f"cannot write .{ext} {what}" if ext else "has no extension"
        raise OutputError(f"{flag} {path}: {got}; use one of "
                          f"{', '.join('.' + f for f in formats)}")
    return ext


def export_path(path, flag: str = "--export") -> str:
    """`path` if an export can be written there (.geojson, .csv, or .mcap with the extra)."""
    path = writable_path(path, flag)
    if known_format(path, flag, EXPORT_FORMATS, "exports") == "mcap":
        require("mcap", "maps", "writing an .mcap file")
    return path
