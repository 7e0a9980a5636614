"""The study's intervals and tests, shared by `stats` and `claims`: the percentile bootstrap,
the Wilson interval, the Wilcoxon signed-rank p, and the bootstrap's seeded generators.

Every bootstrap draws from a generator seeded by (bootstrap seed, a checksum of the cell's
name), so a cell's interval does not depend on which other cells were computed.
"""

from __future__ import annotations

import zlib

import numpy as np

from ..errors import require

__all__ = ["bootstrap_ci", "wilson", "wilcoxon_p", "cell_rng"]


def cell_rng(seed: int, label: str) -> np.random.Generator:
    return np.random.default_rng([seed, zlib.crc32(label.encode())])


def bootstrap_ci(values, rng: np.random.Generator, resamples: int, level: float = 0.95):
    """Percentile bootstrap interval of the mean at `level`; all-equal values are their own
    interval. As scipy's `bootstrap(method="percentile")`, but drawing int32 indices (half
    the memory), so the same generator gives other resamples than scipy's."""
    x = np.asarray(values, dtype=float)
    if len(x) == 0:
        return [None, None]
    if np.ptp(x) == 0:  # one value, or all equal: every resample has the same mean
        return [float(x[0])] * 2
    means = x[rng.integers(0, len(x), (resamples, len(x)), dtype=np.int32)].mean(axis=1)
    lo, hi = np.quantile(means, [(1 - level) / 2, (1 + level) / 2])
    return [float(lo), float(hi)]


def wilson(k: int, n: int, z: float = 1.959963984540054):
    """Wilson score interval of a binomial proportion k / n."""
    if n == 0:
        return [None, None]
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    lo = 0.0 if k == 0 else max(0.0, centre - half)  # the ends are exact, not rounded
    hi = 1.0 if k == n else min(1.0, centre + half)
    return [float(lo), float(hi)]


def wilcoxon_p(diff: np.ndarray, tol: float) -> float:
    """Two-sided Wilcoxon signed-rank p of paired differences; 1.0 when all are zero.

    Differences within `tol` are zeros (the planners tie) and are dropped, Wilcoxon's own
    rule (`zero_method="wilcox"`); tied |differences| share their average rank. With a zero
    or a tie, or more than 50 pairs, p is the normal approximation with the tie-corrected
    variance and no continuity correction; otherwise it is exact. The method is chosen here,
    so scipy never switches methods with a warning, and no warning is silenced.
    """
    diff = np.where(np.abs(diff) <= tol, 0.0, diff)
    nonzero = diff[diff != 0]
    if len(nonzero) == 0:
        return 1.0
    ties = len(np.unique(np.abs(nonzero))) < len(nonzero)
    exact = len(diff) <= 50 and len(nonzero) == len(diff) and not ties
    wilcoxon = require("scipy.stats", "study", "the study's statistics").wilcoxon
    return float(wilcoxon(diff, zero_method="wilcox", correction=False,
                          method="exact" if exact else "asymptotic").pvalue)
