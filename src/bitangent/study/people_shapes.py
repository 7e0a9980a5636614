"""Polygon people for the study (`scene.people_shape: polygon`): the paper's "dynamic polygon
obstacles such as peoples", drawn seeded and translating without turning.

A person is 5 to 8 points on an ellipse with semi-axes `radius` and 0.4 to 0.8 of it, at
evenly spaced angles jittered by up to 0.3 of their spacing, turned at random: convex, inside
the disc person of the same radius (so its walls and start checks stay valid), as long as
that disc across one axis.

>>> poly = person_polygon(np.random.default_rng(0), 10.0)
>>> 5 <= len(poly) <= 8, max(math.hypot(*p) for p in poly) <= 10.0
(True, True)
"""

from __future__ import annotations

import math

import numpy as np

__all__ = ["person_polygon"]


def person_polygon(rng: np.random.Generator, radius: float) -> tuple:
    """Vertices (relative to the person's centre) of one seeded ellipse-like polygon."""
    k = int(rng.integers(5, 9))
    angles = (np.arange(k) + rng.uniform(-0.3, 0.3, k)) * 2 * np.pi / k
    minor = radius * rng.uniform(0.4, 0.8)
    turn = rng.uniform(0, np.pi)
    x, y = radius * np.cos(angles), minor * np.sin(angles)
    c, s = math.cos(turn), math.sin(turn)
    return tuple((float(c * a - s * b), float(s * a + c * b)) for a, b in zip(x, y))
