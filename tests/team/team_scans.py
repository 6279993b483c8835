"""Synthetic scans for the team detectors: rays cast in a rectangular room with round objects."""

from __future__ import annotations

import numpy as np

from roverscan.session.records import LaserScan


def cast_scan(
    circles: list[tuple[float, float, float]],
    room: tuple[float, float, float, float] = (-3.0, 6.0, -2.0, 2.0),
    stamp: float = 100.0,
    noise_m: float = 0.0,
    seed: int = 0,
) -> LaserScan:
    """One 360-sample revolution from the origin in a room (x0, x1, y0, y1) with circles (x, y, r)."""
    rng = np.random.default_rng(seed)
    angles = np.radians(np.arange(0.0, 360.0, 1.0)) - np.pi
    d = np.column_stack([np.cos(angles), np.sin(angles)])
    x0, x1, y0, y1 = room
    with np.errstate(divide="ignore", invalid="ignore"):
        tx = np.where(d[:, 0] > 0, x1 / d[:, 0], x0 / d[:, 0])
        ty = np.where(d[:, 1] > 0, y1 / d[:, 1], y0 / d[:, 1])
    ranges = np.minimum(np.where(tx > 0, tx, np.inf), np.where(ty > 0, ty, np.inf))
    for cx, cy, r in circles:
        b = d @ np.array([cx, cy])
        disc = b * b - (cx * cx + cy * cy - r * r)
        hit = np.where(disc >= 0, b - np.sqrt(np.maximum(disc, 0.0)), np.inf)
        ranges = np.where((hit > 0) & (hit < ranges), hit, ranges)
    ranges = ranges + noise_m * rng.standard_normal(ranges.size)
    n = ranges.size
    return LaserScan(
        stamp=stamp,
        angles=angles,
        ranges=ranges,
        intensities=np.full(n, 40.0),
        time_offsets=np.linspace(0.0, 0.18, n),
    )
