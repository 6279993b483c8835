"""Keeping a surface's best measurements: far samples give way to precise ones along their ray."""

from __future__ import annotations

import math

import numpy as np
import pytest

from roverscan.cloud.build import build_cloud
from roverscan.cloud.voxel import best_measurements
from roverscan.config.rover import LidarSpec, RoverConfig
from roverscan.errors import RoverscanError
from roverscan.session.records import LaserScan, RoverStreams

PRECISE = 0.002


def wall_samples(origin: np.ndarray, n: int, wall_y: float, rng: np.random.Generator) -> tuple:
    """Samples of the wall y = wall_y from ``origin``, with the RPLidar's range noise along each ray."""
    targets = np.column_stack([rng.uniform(0.0, 1.0, n), np.full(n, wall_y), rng.uniform(0.5, 1.5, n)])
    rays = targets - origin
    ranges = np.linalg.norm(rays, axis=1)
    sigma = LidarSpec(near_sigma_m=0.0005, near_limit_m=1.5, far_sigma_fraction=0.01).range_sigma(ranges)
    measured = origin + rays / ranges[:, None] * (ranges + sigma * rng.standard_normal(n))[:, None]
    return measured, np.tile(origin, (n, 1)), sigma


def test_far_samples_of_a_wall_seen_from_near_are_dropped_the_near_ones_kept() -> None:
    rng = np.random.default_rng(3)
    near = wall_samples(np.array([0.5, 1.0, 1.0]), 4000, 2.0, rng)  # 1 m away: σ 0.5 mm
    far = wall_samples(np.array([0.5, -3.0, 1.0]), 4000, 2.0, rng)  # 5 m away: σ 5 cm
    points, origins, sigma = (np.concatenate([a, b]) for a, b in zip(near, far, strict=True))
    keep = best_measurements(points, origins, sigma, PRECISE)
    assert keep[:4000].all()
    assert keep[4000:].mean() < 0.05
    kept = points[keep]
    assert np.sqrt(np.mean((kept[:, 1] - 2.0) ** 2)) < 0.01  # all 8000: about 3.5 cm


def test_a_surface_seen_only_from_far_keeps_its_samples() -> None:
    rng = np.random.default_rng(4)
    near = wall_samples(np.array([0.5, 1.0, 1.0]), 3000, 2.0, rng)  # this wall is seen near ...
    far = wall_samples(np.array([0.5, 1.0, 1.0]), 3000, 6.0, rng)  # ... another one only from 5 m
    points, origins, sigma = (np.concatenate([a, b]) for a, b in zip(near, far, strict=True))
    keep = best_measurements(points, origins, sigma, PRECISE)
    assert keep.all()


def test_a_far_sample_beside_a_precise_surface_is_judged_only_along_its_own_ray() -> None:
    # A precise wall y = 2 for x in [0, 1]; two far samples on the line y = 2, z = 1 seen from
    # 5 m along +x (σ 5 cm, so ±15 cm along the ray): at x = 1.3 the ray stops short of the
    # wall's end and the sample is kept; at x = 1.1 it reaches the precise wall and is dropped.
    rng = np.random.default_rng(5)
    points, origins, sigma = wall_samples(np.array([0.5, 1.0, 1.0]), 3000, 2.0, rng)
    far_points = np.array([[1.3, 2.0, 1.0], [1.1, 2.0, 1.0]])
    keep = best_measurements(
        np.vstack([points, far_points]),
        np.vstack([origins, far_points + np.array([5.0, 0.0, 0.0])]),
        np.concatenate([sigma, [0.05, 0.05]]),
        PRECISE,
    )
    assert keep[:-2].all()
    assert keep[-2] and not keep[-1]


def test_bad_cell_size_is_a_clear_error() -> None:
    with pytest.raises(RoverscanError, match="positive"):
        best_measurements(np.zeros((2, 3)), np.ones((2, 3)), np.array([0.001, 0.05]), PRECISE, cell_m=0.0)


def test_build_cloud_keeps_the_best_measurements_by_default() -> None:
    # The horizontal lidar sees a point of a wall 1 m to its left at once from near, and the same
    # spot from 5 m (a sample 4 cm off the wall along its ray): the far one is dropped.
    rover = RoverConfig()
    near = LaserScan(0.0, np.array([math.pi / 2]), np.array([1.0]), np.zeros(1), np.zeros(1))
    far_angle = math.atan2(1.0, 4.9)
    far = LaserScan(
        1.0, np.array([far_angle]), np.array([math.hypot(1.0, 4.9) + 0.04]), np.zeros(1), np.zeros(1)
    )
    streams = RoverStreams("r1", horizontal_scans=[near, far])

    def poses(t: np.ndarray) -> np.ndarray:  # at t = 1 the rover stands 4.9 m behind
        return np.column_stack([np.where(t < 0.5, 0.0, -4.9), np.zeros_like(t), np.zeros_like(t)])

    cloud = build_cloud(streams, rover, poses, voxel_m=0.0)
    assert len(cloud.points) == 1 and cloud.raw_samples == 2
    everything = build_cloud(streams, rover, poses, voxel_m=0.0, best_of_cell_m=0.0)
    assert len(everything.points) == 2


def test_each_point_knows_the_direction_towards_the_lidar_that_measured_it() -> None:
    from roverscan.cloud.build import merge_clouds

    rover = RoverConfig()
    left = LaserScan(0.0, np.array([math.pi / 2]), np.array([1.0]), np.zeros(1), np.zeros(1))
    streams = RoverStreams("r1", horizontal_scans=[left])
    cloud = build_cloud(streams, rover, lambda t: np.zeros((len(t), 3)), voxel_m=0.02)
    assert cloud.view is not None
    np.testing.assert_allclose(cloud.view, [[0.0, -1.0, 0.0]], atol=1e-9)  # the wall at y = 1 seen from y = 0
    merged = merge_clouds([cloud, cloud])
    assert merged.view is not None and np.allclose(merged.view, [[0.0, -1.0, 0.0]])
    assert cloud.select(np.array([False])).view is not None


def test_the_precise_face_behind_a_thin_wall_does_not_cut_its_far_face() -> None:
    # A 15 cm partition: its corridor face y = 2.15 measured from 1.2 m (σ 0.5 mm), its room face
    # y = 2.0 only from 7 m (σ 7 cm). The room face's far samples behind it reach the corridor
    # face's cells along their rays and in front of it they do not: cut by it, the room face's
    # samples left lie in front of it. Measured from the other side, the corridor face is not the
    # surface those samples saw.
    rng = np.random.default_rng(6)
    corridor = wall_samples(np.array([0.5, 3.35, 1.0]), 6000, 2.15, rng)
    room = wall_samples(np.array([0.5, -5.0, 1.0]), 6000, 2.0, rng)
    points, origins, sigma = (np.concatenate([a, b]) for a, b in zip(corridor, room, strict=True))
    cut = best_measurements(points, origins, sigma, PRECISE, cell_m=0.025)
    assert np.mean(points[6000:][cut[6000:], 1]) < 2.0 - 0.03  # the bias the cut leaves
    keep = best_measurements(points, origins, sigma, PRECISE, cell_m=0.025, max_ray_angle_deg=90.0)
    assert keep[:6000].all() and keep[6000:].all()
    # ... while far samples of a face measured precisely from its own side still give way.
    near = wall_samples(np.array([0.5, 1.0, 1.0]), 4000, 2.0, rng)
    far = wall_samples(np.array([0.5, -3.0, 1.0]), 4000, 2.0, rng)
    points, origins, sigma = (np.concatenate([a, b]) for a, b in zip(near, far, strict=True))
    keep = best_measurements(points, origins, sigma, PRECISE, max_ray_angle_deg=90.0)
    assert keep[:4000].all() and keep[4000:].mean() < 0.05
