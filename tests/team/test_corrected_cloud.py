"""Moving a placed rover's cloud by the joint graph's local corrections."""

from __future__ import annotations

import math

import numpy as np

from roverscan.slam.se2 import transform_points
from roverscan.team.merge import NEAREST_POSE_CELL_M, _nearest_pose


def test_each_point_gets_the_scan_pose_nearest_to_it() -> None:
    positions = np.array([[0.0, 0.0], [5.0, 0.0], [10.0, 0.0]])
    rng = np.random.default_rng(3)
    points = rng.uniform([-2.0, -2.0], [12.0, 2.0], size=(5000, 2))
    nearest = _nearest_pose(positions, points)
    exact = np.argmin(np.linalg.norm(points[:, None, :] - positions[None], axis=2), axis=1)
    # Looked up per cell: only points within a cell's reach of a boundary between two poses may
    # differ, and then by one pose.
    boundary = np.min(np.abs(points[:, :1] - np.array([[2.5, 7.5]])), axis=1)
    assert np.all((nearest == exact) | (boundary < NEAREST_POSE_CELL_M))


def test_each_point_moves_by_its_own_pose() -> None:
    points = np.array([[1.0, 0.0], [1.0, 0.0]])
    poses = np.array([[0.0, 0.0, math.pi / 2], [2.0, 1.0, 0.0]])
    moved = transform_points(poses, points)
    assert np.allclose(moved, [[0.0, 1.0], [3.0, 1.0]])
