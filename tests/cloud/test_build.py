"""Building a cloud from scans: per-sample poses, both lidars, voxels, bad input."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from roverscan.cloud.build import Cloud, PointSource, build_cloud, merge_clouds
from roverscan.cloud.voxel import voxel_downsample, voxel_downsample_with_values
from roverscan.config.rover import RoverConfig
from roverscan.errors import RoverscanError
from roverscan.session.records import LaserScan, RoverStreams

ROVER = RoverConfig()  # horizontal lidar at (0.02, 0, 0.245); vertical at (−0.05, 0, −0.045) from it


def scan(stamp: float, angles: list[float], ranges: list[float], offsets: list[float]) -> LaserScan:
    n = len(angles)
    return LaserScan(stamp, np.array(angles), np.array(ranges), np.zeros(n), np.array(offsets))


def driving_along_x(times: np.ndarray) -> np.ndarray:
    """base_link drives along +x at 1 m/s from x = 0, heading 0."""
    return np.column_stack((times, np.zeros_like(times), np.zeros_like(times)))


def test_moving_rover_places_each_sample_where_it_was_measured() -> None:
    # Every sample looks left (a = 90°) at 2 m, taken 0, 0.1, …, 0.9 s into the revolution.
    # In base_link: (0.02, 2, 0.245); in the map at time t: (t + 0.02, 2, 0.245).
    offsets = [0.1 * i for i in range(10)]
    streams = RoverStreams("r1", horizontal_scans=[scan(5.0, [math.pi / 2] * 10, [2.0] * 10, offsets)])
    cloud = build_cloud(streams, ROVER, driving_along_x, voxel_m=0.0)
    order = np.argsort(cloud.points[:, 0])
    expected_x = 5.0 + np.array(offsets) + 0.02
    np.testing.assert_allclose(cloud.points[order, 0], expected_x, atol=1e-12)
    np.testing.assert_allclose(cloud.points[:, 1:], np.tile([2.0, 0.245], (10, 1)), atol=1e-12)
    assert (cloud.source == PointSource.HORIZONTAL).all()


def test_vertical_sample_reaches_the_floor_through_eq2_mount_and_eq4() -> None:
    # Vertical lidar, a = 0 (straight down), r = 0.2: eq. 2 → (x2, y2, z2 − 0.2) = (−0.05, 0, −0.245);
    # horizontal mount → base (−0.03, 0, 0.0): the floor. Pose (3, 4, 90°) turns base x into map y:
    # → (3 − 0, 4 − 0.03, 0) = (3, 3.97, 0).
    streams = RoverStreams("r1", vertical_scans=[scan(1.0, [0.0], [0.2], [0.0])])
    cloud = build_cloud(streams, ROVER, lambda t: np.tile([3.0, 4.0, math.pi / 2], (len(t), 1)), voxel_m=0.0)
    np.testing.assert_allclose(cloud.points, [[3.0, 3.97, 0.0]], atol=1e-12)
    assert cloud.source.tolist() == [PointSource.VERTICAL]


def test_invalid_samples_and_samples_without_pose_are_dropped() -> None:
    # Sample 1 has no return (inf), sample 2 is below range_min; sample 3's time has no pose.
    streams = RoverStreams(
        "r1",
        horizontal_scans=[scan(0.0, [0.0, 0.1, 0.2, 0.3], [1.0, math.inf, 0.05, 1.0], [0.0, 0.1, 0.2, 0.3])],
    )

    def pose_at(t: np.ndarray) -> np.ndarray:
        poses = np.zeros((len(t), 3))
        poses[t > 0.25] = np.nan
        return poses

    cloud = build_cloud(streams, ROVER, pose_at, voxel_m=0.0)
    np.testing.assert_allclose(cloud.points, [[1.02, 0.0, 0.245]], atol=1e-12)
    assert cloud.size_info()["raw_samples"] == 1


def test_no_valid_samples_is_a_clear_error() -> None:
    streams = RoverStreams("r7", horizontal_scans=[scan(0.0, [0.0], [math.inf], [0.0])])
    with pytest.raises(
        RoverscanError, match="rover 'r7': no valid lidar samples in 1 horizontal and 0 vertical"
    ):
        build_cloud(streams, ROVER, driving_along_x)


def test_trajectory_of_wrong_shape_is_a_clear_error() -> None:
    streams = RoverStreams("r1", horizontal_scans=[scan(0.0, [0.0, 1.0], [1.0, 1.0], [0.0, 0.1])])
    with pytest.raises(RoverscanError, match="poses of shape \\(1, 3\\) for 2 sample times"):
        build_cloud(streams, ROVER, lambda t: np.zeros((1, 3)))


def test_voxels_average_per_source_and_keep_sources_apart() -> None:
    points = np.array(
        [[0.001, 0.001, 0.001], [0.009, 0.009, 0.009], [0.005, 0.005, 0.005], [0.031, 0.0, 0.0]]
    )
    labels = np.array([0, 0, 1, 0], dtype=np.uint8)
    # Voxel 1 cm: points 0 and 1 share voxel (0, 0, 0) and label 0 → their mean (0.005, …);
    # point 2 is in the same voxel but label 1 → kept apart; point 3 is in voxel (3, 0, 0).
    averaged, out_labels, counts = voxel_downsample(points, labels, 0.01)
    rows = {
        (int(lab), round(float(p[0]), 6)): int(c)
        for p, lab, c in zip(averaged, out_labels, counts, strict=True)
    }
    assert rows == {(0, 0.005): 2, (1, 0.005): 1, (0, 0.031): 1}


def test_values_are_averaged_over_the_same_voxels_as_the_points() -> None:
    points = np.array([[0.001, 0.0, 0.0], [0.009, 0.0, 0.0], [0.031, 0.0, 0.0]])
    labels = np.zeros(3, dtype=np.uint8)
    values = np.array([[1.0, 0.0], [0.0, 1.0], [2.0, 2.0]])
    weights = np.array([3, 1, 1])
    averaged, out_labels, counts, means = voxel_downsample_with_values(points, labels, 0.01, values, weights)
    expected = voxel_downsample(points, labels, 0.01, weights=weights)
    np.testing.assert_array_equal(averaged, expected[0])
    np.testing.assert_array_equal(out_labels, expected[1])
    np.testing.assert_array_equal(counts, expected[2])
    np.testing.assert_allclose(means, [[0.75, 0.25], [2.0, 2.0]])


def test_merge_weights_points_by_the_samples_behind_them() -> None:
    a = Cloud(
        np.array([[0.002, 0.0, 0.0], [0.010, 0.0, 0.0]]), np.zeros(2, np.uint8), np.array([3, 1]), 0.0, 4
    )
    merged = merge_clouds([a], voxel_m=0.02)
    # (3 × 0.002 + 1 × 0.010) / 4 = 0.004, standing for 4 samples.
    np.testing.assert_allclose(merged.points, [[0.004, 0.0, 0.0]], atol=1e-12)
    assert merged.sample_counts.tolist() == [4]
    assert merged.rover is None  # one cloud: one rover's


def test_merge_averages_no_voxel_across_rovers_and_keeps_each_points_time_and_rover() -> None:
    def cloud(x: list[float], t: list[float]) -> Cloud:
        n = len(x)
        points = np.column_stack([x, np.zeros(n), np.zeros(n)])
        sigma = np.full(n, 0.001)
        return Cloud(points, np.zeros(n, np.uint8), np.ones(n, np.int64), 0.02, n, None, sigma, np.array(t))

    a = cloud([0.002, 0.010], [100.0, 102.0])  # one voxel: averaged
    b = cloud([0.006, 0.5], [100.05, 300.0])  # beside a's voxel mates, measured by another rover
    merged = merge_clouds([a, b])
    assert merged.rover is not None and merged.stamps is not None
    order = np.argsort(merged.points[:, 0])
    np.testing.assert_allclose(merged.points[order, 0], [0.006, 0.006, 0.5], atol=1e-12)
    assert merged.rover[order].tolist() == [0, 1, 1] or merged.rover[order].tolist() == [1, 0, 1]
    by_rover = {
        int(r): float(t)
        for r, t, x in zip(merged.rover, merged.stamps, merged.points[:, 0], strict=True)
        if x < 0.1
    }
    assert by_rover == pytest.approx({0: 101.0, 1: 100.05})
    assert merged.raw_samples == 4 and merged.sample_counts.sum() == 4
    # The rover index follows the points through a selection, and is dropped with replaced points.
    picked = merged.select(merged.rover == 1)
    assert picked.rover is not None and picked.rover.tolist() == [1, 1]
    assert (
        Cloud(merged.points[:1], merged.source[:1], merged.sample_counts[:1], rover=merged.rover).rover
        is None
    )
    # A cloud without times merges into one without times; the rover index is still there.
    untimed = merge_clouds([a, Cloud.from_points(np.array([[1.0, 0.0, 0.0]]))])
    assert untimed.stamps is None and untimed.rover is not None and untimed.rover.tolist() == [0, 1]


def test_ply_round_trip(tmp_path: Path) -> None:
    import open3d as o3d

    cloud = Cloud.from_points(np.random.default_rng(1).random((50, 3)))
    path = cloud.write_ply(tmp_path / "cloud.ply")
    assert path.read_bytes().startswith(b"ply\nformat binary_little_endian")
    back = np.asarray(o3d.io.read_point_cloud(str(path)).points)
    np.testing.assert_allclose(back, cloud.points, atol=1e-9)


def test_ply_into_missing_directory_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(RoverscanError, match="does not exist"):
        Cloud.from_points(np.zeros((1, 3))).write_ply(tmp_path / "nope" / "cloud.ply")
