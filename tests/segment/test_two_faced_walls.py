"""Both faces of a thin wall, each seen from its own side with a far lidar's noise, are two planes."""

from __future__ import annotations

import numpy as np

from roverscan.cloud.build import Cloud, PointSource
from roverscan.segment.planes import PlaneKind, SegmentationParams, segment_planes


def partition(rng: np.random.Generator, sigma: float) -> Cloud:
    """A 0.15 m partition: face x = 0 seen from x < 0, face x = 0.15 seen from x > 0 (4 × 3 m
    each), range noise ``sigma`` along x, and each point's view vector towards its lidar."""
    n = 20_000
    faces = []
    views = []
    for x0, towards in ((0.0, -1.0), (0.15, 1.0)):
        pts = np.column_stack(
            [x0 + rng.normal(0.0, sigma, n), rng.uniform(0.0, 4.0, n), rng.uniform(0.0, 3.0, n)]
        )
        faces.append(pts)
        views.append(np.tile([towards, 0.0, 0.0], (n, 1)))
    points = np.vstack(faces)
    return Cloud(
        points,
        np.full(len(points), PointSource.VERTICAL, np.uint8),
        np.ones(len(points), np.int64),
        0.02,
        len(points),
        np.vstack(views),
    )


def purities(cloud: Cloud, split: bool) -> list[float]:
    """Per large wall plane, the share of its points seen from its majority side."""
    assert cloud.view is not None
    walls = segment_planes(cloud, SegmentationParams(split_by_view=split)).of_kind(PlaneKind.WALL)
    shares = []
    for w in walls:
        if len(w.inliers) > 3000:
            towards = cloud.view[w.inliers] @ w.normal
            shares.append(float(max(np.mean(towards > 0), np.mean(towards < 0))))
    return shares


def test_a_plane_holding_both_faces_of_a_thin_wall_is_split_by_the_side_each_point_was_seen_from() -> None:
    # 6 cm of range noise on faces 15 cm apart: RANSAC takes a slab across both faces.
    cloud = partition(np.random.default_rng(2), 0.06)
    assert min(purities(cloud, split=False)) < 0.85  # one plane holds points of both sides (18 %)
    assert min(purities(cloud, split=True)) > 0.95  # every plane is one side's
