"""Synthetic 2D worlds for the SLAM tests: walls as segments and an exact ray caster."""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from numpy.typing import NDArray

from roverscan.session.records import LaserScan
from roverscan.slam.se2 import compose

FloatArray = NDArray[np.float64]
PoseFunction = Callable[[FloatArray], FloatArray]


def box(x0: float, y0: float, x1: float, y1: float) -> list[tuple[float, float, float, float]]:
    """The four sides of an axis-aligned rectangle as segments."""
    return [(x0, y0, x1, y0), (x1, y0, x1, y1), (x1, y1, x0, y1), (x0, y1, x0, y0)]


def room_segments() -> FloatArray:
    """A 6 m × 4 m room with a pillar and a recess: every direction constrained."""
    segments = box(-2.0, -1.5, 4.0, 2.5)
    segments += box(1.0, 0.8, 1.4, 1.2)  # pillar
    segments += [(2.5, -1.5, 2.5, -1.0), (2.5, -1.0, 3.2, -1.0), (3.2, -1.0, 3.2, -1.5)]  # box on the wall
    return np.array(segments, dtype=np.float64)


def corridor_segments(length: float = 200.0, half_width: float = 1.23) -> FloatArray:
    """Two long parallel walls and nothing else: position along the axis is unobservable."""
    return np.array(
        [
            (-length / 2, -half_width, length / 2, -half_width),
            (-length / 2, half_width, length / 2, half_width),
        ]
    )


def cast(segments: FloatArray, origins: FloatArray, angles: FloatArray, max_range: float) -> FloatArray:
    """Range from each origin (N, 2) along each world angle (N,) to the nearest segment (inf: none)."""
    d = np.stack([np.cos(angles), np.sin(angles)], axis=-1)[:, None, :]
    a = segments[None, :, 0:2]
    e = segments[None, :, 2:4] - a
    o = origins[:, None, :]
    denom = d[..., 0] * e[..., 1] - d[..., 1] * e[..., 0]
    with np.errstate(divide="ignore", invalid="ignore"):
        diff = a - o
        t = (diff[..., 0] * e[..., 1] - diff[..., 1] * e[..., 0]) / denom
        u = (diff[..., 0] * d[..., 1] - diff[..., 1] * d[..., 0]) / denom
    hit = (np.abs(denom) > 1e-12) & (t > 0) & (u >= 0) & (u <= 1)
    r = np.where(hit, t, np.inf).min(axis=1)
    return np.where(r <= max_range, r, np.inf)


def synthetic_scan(
    segments: FloatArray,
    pose_at: PoseFunction,
    stamp: float,
    samples: int = 360,
    duration: float = 0.18,
    noise: float = 0.0,
    rng: np.random.Generator | None = None,
    max_range: float = 12.0,
) -> LaserScan:
    """One revolution of a lidar at base_link (no mount offset) taken while base_link moves along
    ``pose_at(times) -> (N, 3)``; each sample is cast from the pose at its own time."""
    offsets = np.linspace(0.0, duration, samples, endpoint=False)
    angles = -math.pi + 2 * math.pi * np.arange(samples) / samples
    poses = pose_at(stamp + offsets)
    world_angles = poses[:, 2] + angles
    ranges = cast(segments, poses[:, :2], world_angles, max_range)
    if noise > 0 and rng is not None:
        ranges = ranges + rng.normal(0.0, noise, samples)
    return LaserScan(
        stamp=stamp,
        angles=angles,
        ranges=ranges,
        intensities=np.zeros(samples),
        time_offsets=offsets,
        range_min=0.15,
        range_max=max_range,
    )


def scan_points_at(segments: FloatArray, pose: FloatArray, rng: np.random.Generator) -> FloatArray:
    """The finite returns (N, 2, base_link) of a 360-sample scan with 5 mm noise taken standing at
    ``pose``."""
    scan = synthetic_scan(segments, static_pose(pose), 0.0, samples=360, noise=0.005, rng=rng)
    ok = np.isfinite(scan.ranges)
    r, a = scan.ranges[ok], scan.angles[ok]
    return np.stack([r * np.cos(a), r * np.sin(a)], axis=-1)


def static_pose(pose: FloatArray) -> PoseFunction:
    """A pose function for a rover standing still."""
    return lambda t: np.repeat(np.asarray(pose, dtype=np.float64)[None, :], len(np.atleast_1d(t)), axis=0)


def moving_pose(start: FloatArray, stamp0: float, v: float, w: float) -> PoseFunction:
    """A pose function for constant forward speed v and turn rate w from ``start`` at ``stamp0``."""

    def at(t: FloatArray) -> FloatArray:
        dt = np.atleast_1d(np.asarray(t, dtype=np.float64)) - stamp0
        wt = w * dt
        small = abs(w) < 1e-12
        x = v * dt if small else v / w * np.sin(wt)
        y = np.zeros_like(dt) if small else v / w * (1 - np.cos(wt))
        local = np.stack([x, y, wt], axis=-1)
        return compose(np.asarray(start, dtype=np.float64), local)

    return at
