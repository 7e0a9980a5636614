"""Reading a map image (PGM, PNG, ...) with Pillow: the `maps` extra.

The size is read from the header and checked against `MAX_CELLS` before any pixel is
decoded, so a huge image is refused at once, never left to fill the memory.
"""

from __future__ import annotations

import os

import numpy as np

from ..errors import ScenarioError, require
from .cells import MAX_CELLS

__all__ = ["read_image"]


def read_image(path, where: str = "image") -> np.ndarray:
    """The pixels of an image file: (H, W) grey, or (H, W, C) with colour and alpha."""
    image_module = require("PIL.Image", "maps", "reading a map image")
    path = os.fspath(path)
    try:
        with image_module.open(path) as image:
            cols, rows = image.size
            if rows * cols > MAX_CELLS:
                raise ScenarioError(f"{path}: {rows} x {cols} cells exceed the limit of "
                                    f"{MAX_CELLS}; use a coarser map", where)
            if image.mode not in ("L", "LA", "RGB", "RGBA", "I", "I;16", "F"):
                image = image.convert("RGBA" if "A" in image.getbands() else "RGB")
            return np.asarray(image)
    except (OSError, image_module.UnidentifiedImageError, image_module.DecompressionBombError) \
            as e:
        raise ScenarioError(f"cannot read the image {path} ({e.strerror or e})"
                            if isinstance(e, OSError) and e.strerror
                            else f"cannot read the image {path} ({e})", where) from None
