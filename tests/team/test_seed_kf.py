"""The seed's filter (eq. 5–8) and its transform (eq. 9–10)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from roverscan.cloud.build import Cloud
from roverscan.slam.se2 import compose, relative
from roverscan.team.observations import PeerSighting
from roverscan.team.seed_kf import SeedKalmanFilter, accumulate_maps, run_seed_kf, transform_cloud


def sighting(t: float, r: float, b: float) -> PeerSighting:
    return PeerSighting(t, r, b, 0.01, math.radians(1.0), "lidar")


def test_filter_converges_on_a_steady_measurement_and_shrinks_its_covariance() -> None:
    rng = np.random.default_rng(1)
    kf = SeedKalmanFilter.start(sighting(0.0, 1.3, 0.2))
    p0 = np.trace(kf.p)
    for _ in range(200):
        kf.step(np.array([1.0 + 0.02 * rng.standard_normal(), 0.05 + 0.017 * rng.standard_normal()]))
    assert kf.x[0] == pytest.approx(1.0, abs=0.02)
    assert kf.x[1] == pytest.approx(0.05, abs=0.015)
    assert np.trace(kf.p) < p0


def test_face_to_face_meeting_gives_the_true_transform() -> None:
    # A at (5, 2) heading 30°, B exactly facing it 1 m ahead; B's map is somewhere else.
    pose_a = np.array([5.0, 2.0, math.radians(30.0)])
    b_in_a = np.array([1.0, 0.0, math.pi])
    true_map_b = np.array([-3.0, 7.0, math.radians(100.0)])
    pose_b_world = compose(pose_a, b_in_a)
    pose_b = relative(true_map_b, pose_b_world)  # B's pose in its own map
    est = run_seed_kf([sighting(float(t), 1.0, 0.0) for t in range(10)], pose_a, pose_b)
    np.testing.assert_allclose(est.map_transform[:2], true_map_b[:2], atol=1e-9)
    assert math.remainder(est.map_transform[2] - true_map_b[2], 2 * math.pi) == pytest.approx(0.0, abs=1e-9)


def test_seed_heading_is_wrong_when_the_rovers_are_not_face_to_face() -> None:
    # B 1 m ahead but turned 10° off the line of sight: the seed's eq. 9 cannot know.
    pose_a = np.zeros(3)
    b_in_a = np.array([1.0, 0.0, math.pi + math.radians(10.0)])
    est = run_seed_kf([sighting(0.0, 1.0, 0.0)], pose_a, np.zeros(3))
    assert abs(math.degrees(math.remainder(est.map_transform[2] - b_in_a[2], 2 * math.pi))) == pytest.approx(
        10.0, abs=1e-6
    )


def test_eq9_moves_points_and_eq10_accumulates() -> None:
    cloud = Cloud.from_points(np.array([[1.0, 0.0, 0.5], [0.0, 2.0, 1.0]]))
    moved = transform_cloud(cloud, np.array([10.0, -1.0, math.pi / 2]))
    np.testing.assert_allclose(moved.points, [[10.0, 0.0, 0.5], [8.0, -1.0, 1.0]], atol=1e-12)
    merged = accumulate_maps(cloud, [moved])
    assert len(merged) == 4


def test_eq9_turns_the_directions_towards_the_lidar_and_keeps_the_range_sigmas() -> None:
    points = np.array([[1.0, 0.0, 0.5], [0.0, 2.0, 1.0]])
    view = np.array([[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
    sigma = np.array([0.0005, 0.02])
    cloud = Cloud(points, np.zeros(2, np.uint8), np.ones(2, np.int64), 0.0, 2, view, sigma)
    moved = transform_cloud(cloud, np.array([10.0, -1.0, math.pi / 2]))
    assert moved.view is not None
    np.testing.assert_allclose(moved.view, [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0]], atol=1e-12)
    assert moved.range_sigma_m is not None  # the ranges behind the points do not change with the move
    np.testing.assert_array_equal(moved.range_sigma_m, sigma)


def test_no_lidar_sighting_is_a_clear_error() -> None:
    from roverscan.errors import RoverscanError

    with pytest.raises(RoverscanError, match="lidar sightings"):
        run_seed_kf([], np.zeros(3), np.zeros(3))
