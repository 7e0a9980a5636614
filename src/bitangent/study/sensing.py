"""What the robot sees of people, and how people really move (spec D12, D13).

The robot predicts a person from two observed positions, one step apart, as a straight walk
at their difference. With `obs_noise_px` each observation carries Gaussian noise of that
standard deviation (px, per axis), so the prediction is wrong from the start; with `bounce`
the true walk reflects off the workspace border, so a straight prediction is wrong after the
first bounce. Timing is planned on the prediction and verified against the truth. The
online robot (policy `replan`) senses a track at its samples, as it senses a recording, so
its truth is resampled at every robot step (`sensed_every_step`): it sees a bouncing person
as often as a straight walker.

>>> times, points = bounced_walk((5.0, 5.0), (1.0, 0.0), 1.0, (10.0, 10.0), 20.0)
>>> times.tolist(), points.tolist()
([0.0, 4.0, 12.0, 20.0], [[5.0, 5.0], [9.0, 5.0], [1.0, 5.0], [9.0, 5.0]])
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

__all__ = ["observed_walk", "bounced_walk", "sensed_every_step"]


def observed_walk(rng: np.random.Generator, p0, velocity, noise_px: float):
    """(position at t = 0, velocity per step) as predicted from two noisy observations."""
    p0, v = np.asarray(p0, float), np.asarray(velocity, float)
    seen0, seen1 = p0 + rng.normal(0.0, noise_px, 2), p0 + v + rng.normal(0.0, noise_px, 2)
    return tuple(map(float, seen0)), tuple(map(float, seen1 - seen0))


def bounced_walk(p0, velocity, radius: float, size, horizon: float):
    """(knot times in steps, centres) of a disc walking at `velocity` from `p0` and reflecting
    off the walls of [0, w] × [0, h] (its disc touching them), until `horizon` steps.

    A disc that starts outside the box on an axis walks straight on that axis until it is
    inside (D13: people may walk in from outside)."""
    p, v = np.asarray(p0, float), np.asarray(velocity, float)
    low, high = np.full(2, radius), np.asarray(size, float) - radius
    t, times, points = 0.0, [0.0], [p.copy()]
    while t < horizon:
        hits = [_time_to_wall(p[k], v[k], low[k], high[k]) for k in range(2)]
        dt = min(min(hits), horizon - t)
        p, t = p + v * dt, t + dt
        for k in range(2):
            if hits[k] <= dt and low[k] - 1e-9 <= p[k] <= high[k] + 1e-9:
                v[k] = -v[k]
        times.append(t), points.append(p.copy())
    return np.array(times), np.array(points)


def _time_to_wall(x: float, v: float, low: float, high: float) -> float:
    """Steps until a coordinate moving at `v` reaches the wall it moves towards (inf if it
    never does, or is outside and moving away)."""
    if v > 0 and x < high:
        return max((high - x) / v, 1e-12) if x >= low else (high - x) / v
    if v < 0 and x > low:
        return max((low - x) / v, 1e-12) if x <= high else (low - x) / v
    return np.inf


def sensed_every_step(scenario):
    """The scenario with each track (not extrapolated) sampled at every robot step between
    its first and last sample too, its knots kept: the same motion, sensed as often as the
    online robot senses a straight walker (it sees a track only at its samples)."""
    dt, moving = scenario.robot.dt, []
    for m in scenario.moving:
        if not m.extrapolate:
            times = np.asarray(m.times, float)
            steps = np.arange(np.ceil(times[0] / dt - 1e-9), np.floor(times[-1] / dt + 1e-9) + 1)
            grid = steps * dt
            apart = np.abs(grid[:, None] - times[None]).min(axis=1) > 1e-9 * dt
            dense = np.union1d(times, grid[apart])
            xy = np.asarray(m.positions, float)
            points = np.column_stack([np.interp(dense, times, xy[:, i]) for i in (0, 1)])
            m = replace(m, times=tuple(map(float, dense)), positions=tuple(map(tuple, points)))
        moving.append(m)
    return replace(scenario, moving=tuple(moving))
