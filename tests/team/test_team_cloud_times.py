"""A team's merged cloud keeps each point's time and rover, and what uses the times keeps to one rover."""

from __future__ import annotations

import math

import numpy as np

from roverscan.cloud.build import Cloud, merge_clouds
from roverscan.report.products import _align_each_rover
from roverscan.team.seed_kf import accumulate_maps, transform_cloud


def timed_cloud(points: np.ndarray, stamps: np.ndarray, sigma_m: float = 0.001) -> Cloud:
    n = len(points)
    return Cloud(
        points, np.zeros(n, np.uint8), np.ones(n, np.int64), 0.02, n, None, np.full(n, sigma_m), stamps
    )


def test_a_moved_cloud_keeps_its_times_and_rover() -> None:
    merged = merge_clouds(
        [timed_cloud(np.zeros((1, 3)), np.array([3.0])), timed_cloud(np.ones((1, 3)), np.array([4.0]))]
    )
    moved = transform_cloud(merged, np.array([1.0, 0.0, math.pi / 2]))
    assert moved.stamps is not None and moved.stamps.tolist() == [3.0, 4.0]
    assert moved.rover is not None and moved.rover.tolist() == [0, 1]


def test_accumulated_team_maps_tell_the_rovers_apart() -> None:
    a = timed_cloud(np.zeros((2, 3)), np.array([1.0, 1.0]))
    b = transform_cloud(a, np.array([0.001, 0.0, 0.0]))  # the same voxel, another rover
    merged = accumulate_maps(a, [b])
    assert len(merged) == 2 and merged.rover is not None and sorted(merged.rover.tolist()) == [0, 1]


def test_track_stretches_are_aligned_per_rover() -> None:
    # One wall x = 0 seen by two rovers over the same 4 s: rover 0's stretch placed 1 cm in front
    # of it, rover 1's 1 cm behind. Fitted per rover each comes onto the wall; one stretch of both
    # rovers' points would balance the two and move neither.
    y = np.linspace(0.0, 4.0, 200)
    side = np.column_stack([np.zeros_like(y), y, np.full_like(y, 1.0)])
    shift = np.array([0.01, 0.0, 0.0])
    a = timed_cloud(side + shift, np.linspace(0.0, 4.0, len(y)))
    b = timed_cloud(side - shift, np.linspace(0.0, 4.0, len(y)))
    merged = merge_clouds([a, b], voxel_m=0.0)
    labels = np.zeros(len(merged), np.int64)
    normals, offsets, walls = np.array([[1.0, 0.0, 0.0]]), np.array([0.0]), np.array([0])
    aligned = _align_each_rover(merged, labels, normals, offsets, walls)
    assert aligned.segments == 2
    assert np.abs(aligned.points[:, 0]).max() < 0.001
    one = merge_clouds([a, b], voxel_m=0.0)
    one.rover = None  # as if one rover's
    together = _align_each_rover(one, labels, normals, offsets, walls)
    assert np.abs(together.points[:, 0]).min() > 0.009
