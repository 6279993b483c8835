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


def test_corrections_are_interpolated_on_se2_between_the_nodes() -> None:
    from roverscan.slam.se2 import interpolate_se2

    # A quarter turn about (1, 0): halfway in time is an eighth turn about the same point, which
    # interpolating x, y and yaw apart would not give.
    stamps = np.array([0.0, 2.0])
    poses = np.array([[0.0, 0.0, 0.0], [1.0, -1.0, math.pi / 2]])
    half = interpolate_se2(stamps, poses, np.array([-1.0, 1.0, 2.0, 3.0]))
    c = math.cos(math.pi / 4)
    assert np.allclose(half[1], [1.0 - c, -c, math.pi / 4])
    assert np.allclose(half[[0, 2, 3]], poses[[0, 1, 1]])  # the ends, and no extrapolation beyond them
    centre = transform_points(half[1], np.array([[1.0, 0.0]]))
    assert np.allclose(centre, [[1.0, 0.0]])


def test_a_point_moves_by_the_correction_at_the_time_it_was_seen() -> None:
    from types import SimpleNamespace

    from roverscan.cloud.build import Cloud
    from roverscan.team.joint_graph import JointGraph, RoverChain
    from roverscan.team.merge import rebuilt_cloud

    # A rover drives along x for 10 s and back; the graph moves its nodes across the route by
    # 0, 5 and 10 cm at t = 0, 10, 20 s. The same spot of a wall, seen on the way out (t = 5 s)
    # and back (t = 15 s), moves by 2.5 and 7.5 cm: by its time, not by the pose nearest to it.
    stamps = np.array([0.0, 10.0, 20.0])
    initial = np.array([[0.0, 0.0, 0.0], [10.0, 0.0, 0.0], [0.0, 0.0, math.pi]])
    corrected = initial + np.array([[0.0, 0.0, 0.0], [0.0, 0.05, 0.0], [0.0, 0.1, 0.0]])
    chain = RoverChain("r1", stamps, np.arange(3), initial, [], np.arange(3))
    joint = JointGraph({"r1": chain}, {"r1": corrected}, {}, {}, {}, 0, 0.0, 0.0)
    points = np.array([[5.0, 1.0, 1.0], [5.0, 1.0, 1.0]])
    cloud = Cloud(points, np.zeros(2, np.uint8), np.ones(2, np.int64), stamps=np.array([5.0, 15.0]))
    rover = SimpleNamespace(rover_id="r1", cloud=cloud)
    moved = rebuilt_cloud(rover, joint, np.zeros(3))  # type: ignore[arg-type]
    assert np.allclose(moved.points[:, 1], [1.025, 1.075])
    assert np.allclose(moved.points[:, [0, 2]], points[:, [0, 2]])
    assert moved.stamps is not None and np.allclose(moved.stamps, [5.0, 15.0])


def test_a_cloud_point_carries_the_mean_time_of_its_samples() -> None:
    from roverscan.cloud.build import build_cloud
    from roverscan.config.rover import RoverConfig
    from roverscan.session.records import LaserScan, RoverStreams

    # The same spot 1 m to the left seen at t = 2 s and t = 4 s falls in one voxel: its time is 3 s;
    # a spot seen only at t = 4 s keeps 4 s.
    left = np.array([math.pi / 2])
    scans = [
        LaserScan(2.0, left, np.array([1.0]), np.zeros(1), np.zeros(1)),
        LaserScan(4.0, np.array([math.pi / 2, -math.pi / 2]), np.array([1.0, 1.0]), np.zeros(2), np.zeros(2)),
    ]
    streams = RoverStreams("r1", horizontal_scans=scans)
    cloud = build_cloud(streams, RoverConfig(), lambda t: np.zeros((len(t), 3)), voxel_m=0.02)
    assert cloud.stamps is not None and len(cloud.points) == 2
    by_side = cloud.stamps[np.argsort(cloud.points[:, 1])]
    assert np.allclose(by_side, [4.0, 3.0])
    every = build_cloud(streams, RoverConfig(), lambda t: np.zeros((len(t), 3)), voxel_m=0.0)
    assert every.stamps is not None and np.allclose(np.sort(every.stamps), [2.0, 4.0, 4.0])
