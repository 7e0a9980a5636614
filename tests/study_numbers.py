"""Shared by the tests that check a generated page's numbers against committed summaries."""

from __future__ import annotations

import re

NUMBER = re.compile(r"(?<![\w.])-?\d+(?:\.\d+)?(?:e[-+]?\d+)?(?![\w.])")
FORMATS = (".0f", ".1f", ".2f", ".3f", ".4f", ".2g")


def numbers_in(value):
    """Every number in a JSON-like value (bools are not numbers)."""
    if isinstance(value, bool):
        return
    if isinstance(value, (int, float)):
        yield value
    elif isinstance(value, dict):
        for v in value.values():
            yield from numbers_in(v)
    elif isinstance(value, list):
        for v in value:
            yield from numbers_in(v)


def spellings(value, percent: bool = False) -> set[str]:
    """Each number as str() and in each of FORMATS (and as a percentage, if `percent`)."""
    out = set()
    for x in numbers_in(value):
        out.add(str(x))
        out.update(format(v, spec) for v in ((x, 100 * x) if percent else (x,))
                   for spec in FORMATS)
    return out
