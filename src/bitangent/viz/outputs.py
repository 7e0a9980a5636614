"""Where pictures and animations may be written: checked before any work, so that a typo in a
path costs nothing (no planning, no study) and is named with the flag that gave it."""

from __future__ import annotations

import shutil

from matplotlib.backends.backend_agg import FigureCanvasAgg

from ..errors import OutputError
from ..exports import known_format as _known_format
from ..exports import writable_path as _writable

__all__ = ["picture_path", "animation_path", "PICTURE_FORMATS", "ANIMATION_FORMATS"]

PICTURE_FORMATS = tuple(sorted(FigureCanvasAgg.get_supported_filetypes()))
ANIMATION_FORMATS = ("gif", "mp4")  # gif by pillow; mp4 by ffmpeg, when it is on PATH


def picture_path(path, flag: str = "path") -> str:
    """`path` if a picture can be written there; else an OutputError naming `flag`."""
    path = _writable(path, flag)
    _known_format(path, flag, PICTURE_FORMATS, "pictures")
    return path


def animation_path(path, flag: str = "path") -> str:
    """`path` if an animation can be written there (.gif, or .mp4 with ffmpeg)."""
    path = _writable(path, flag)
    if _known_format(path, flag, ANIMATION_FORMATS, "animations") == "mp4" and not has_ffmpeg():
        raise OutputError(f"{flag} {path}: an .mp4 needs ffmpeg on PATH, which is not "
                          f"there; install ffmpeg or write a .gif")
    return path


def has_ffmpeg() -> bool:
    return shutil.which("ffmpeg") is not None
