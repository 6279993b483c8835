"""A room's faces are measured on the points after the per-stretch pose corrections: a stretch
placed with a wrong heading no longer pulls its far returns' layer off the face."""

from __future__ import annotations

import numpy as np

from roverscan.cloud.build import Cloud
from roverscan.measure.dimensions import layer_position
from roverscan.report.products import align_cloud
from roverscan.segment.planes import Plane, PlaneKind, Segmentation

NORMALS = np.array([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]])
OFFSETS = np.array([0.0, 8.0, 0.0, 6.0])  # the walls x = 0, x = 8, y = 0, y = 6


def _survey(
    rng: np.random.Generator, wrong_from: float, wrong_to: float, shift_m: float, degrees: float
) -> Cloud:
    """The four walls of an 8 × 6 m room seen by a rover driving round it twice in 60 s, one pose
    a second, 1 % range noise along each return's ray. The poses of ``wrong_from``–``wrong_to`` s
    (while the west wall is out of the rover's reach) are placed ``shift_m`` east and with their
    heading ``degrees`` off (about the rover): that stretch's returns put the east face off."""
    parts, sigmas, views, times = [], [], [], []
    for second in range(60):
        angle = 4 * np.pi * second / 60
        rover = np.array([4.0 + 2.5 * np.cos(angle), 3.0 + 1.5 * np.sin(angle)])
        wrong = wrong_from <= second < wrong_to
        wall = rng.integers(1 if wrong else 0, 4, 400)
        along = rng.uniform(0.1, 0.9, 400)
        xy = np.where(
            (wall < 2)[:, None],
            np.column_stack([OFFSETS[wall], 6.0 * along]),
            np.column_stack([8.0 * along, OFFSETS[wall]]),
        )
        ray = xy - rover
        rng_m = np.linalg.norm(ray, axis=1)
        sigma = 0.01 * rng_m
        xy = xy + ray / rng_m[:, None] * rng.normal(0.0, sigma)[:, None]
        if wrong:
            c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
            rel = xy - rover
            xy = rover + np.column_stack([c * rel[:, 0] - s * rel[:, 1], s * rel[:, 0] + c * rel[:, 1]])
            xy[:, 0] += shift_m
        parts.append(np.column_stack([xy, rng.uniform(0.2, 2.4, 400)]))
        sigmas.append(sigma)
        views.append(np.column_stack([-ray / rng_m[:, None], np.zeros(400)]))
        times.append(second + rng.uniform(0.0, 1.0, 400))
    points = np.vstack(parts)
    return Cloud(
        points,
        np.zeros(len(points), dtype=np.uint8),
        np.ones(len(points), dtype=np.int64),
        view=np.vstack(views),
        range_sigma_m=np.concatenate(sigmas),
        stamps=np.concatenate(times),
    )


def _segmentation(cloud: Cloud) -> Segmentation:
    """The four walls' planes as the segmentation fits them (each through its returns' mean)."""
    xy = cloud.points[:, :2]
    labels = np.where(
        np.abs(xy[:, 0]) < 0.3,
        0,
        np.where(np.abs(xy[:, 0] - 8) < 0.3, 1, np.where(np.abs(xy[:, 1]) < 0.3, 2, 3)),
    ).astype(np.int64)
    planes = []
    for k in range(4):
        inliers = np.flatnonzero(labels == k)
        centroid = cloud.points[inliers].mean(axis=0)
        normal = NORMALS[k]
        axes = np.vstack([np.cross([0.0, 0.0, 1.0], normal), [0.0, 0.0, 1.0]])
        planes.append(
            Plane(
                normal, float(centroid @ normal), PlaneKind.WALL, inliers, centroid, axes, np.zeros(4), 0.03
            )
        )
    return Segmentation(planes, labels)


def _width(seg: Segmentation, cloud: Cloud, points: np.ndarray) -> float:
    """The room's width along x from its two faces' layers (``layer_position``)."""
    x = np.array([1.0, 0.0, 0.0])
    y = np.array([0.0, 1.0, 0.0])

    def face(start: float, seen_from: np.ndarray) -> float:
        position = layer_position(
            seg, points, cloud.range_sigma_m, cloud.view, x, seen_from, start, y, (0.0, 6.0), (0.2, 2.4)
        )
        assert position is not None
        return position

    return face(8.0, -x) - face(0.0, x)


def test_a_wrongly_turned_stretch_leaves_the_width_measured_on_the_corrected_points() -> None:
    right = _survey(np.random.default_rng(11), 20, 35, 0.0, 0.0)
    wrong = _survey(np.random.default_rng(11), 20, 35, 0.03, 0.3)
    seg = _segmentation(wrong)
    aligned = align_cloud(wrong, seg)
    assert aligned is not None and aligned.segments == 12
    truth = _width(_segmentation(right), right, right.points)
    as_built = _width(seg, wrong, wrong.points)
    corrected = _width(seg, wrong, aligned.points)
    assert abs(as_built - truth) > 0.004
    assert abs(corrected - truth) < 0.5 * abs(as_built - truth)  # 1.24 -> 0.48 cm


def test_a_cloud_without_times_is_not_corrected() -> None:
    cloud = _survey(np.random.default_rng(12), 0, 0, 0.0, 0.0)
    untimed = Cloud(cloud.points, cloud.source, cloud.sample_counts, range_sigma_m=cloud.range_sigma_m)
    assert align_cloud(untimed, _segmentation(cloud)) is None
