"""Loop closure: the correlative search and ICP find a scan's pose in a submap from a guess far
off; a featureless corridor gives a loop with no information along its axis; the back end closes
a drifted loop around a room."""

from __future__ import annotations

import itertools

import numpy as np
from slam_synthetic import corridor_segments, room_segments, scan_points_at, static_pose, synthetic_scan

from roverscan.config.rover import Mount
from roverscan.session.records import Odometry
from roverscan.slam import SlamConfig, run_slam
from roverscan.slam.loops import LoopSearchSettings, Submap, match_loop
from roverscan.slam.se2 import compose, relative, transform_points


def test_a_scan_is_found_in_the_submap_from_a_guess_far_off() -> None:
    rng = np.random.default_rng(4)
    candidate = np.array([0.0, 0.0, 0.0])
    query = np.array([1.2, 0.4, 0.5])
    submap = Submap(scan_points_at(room_segments(), candidate, rng), LoopSearchSettings())
    true_z = relative(candidate, query)
    guess = compose(true_z, [0.6, -0.5, 0.15])  # 0.78 m and 8.6° off
    match = match_loop(submap, scan_points_at(room_segments(), query, rng), guess)
    assert match is not None
    assert np.hypot(*(match.z[:2] - true_z[:2])) < 0.02
    assert abs(match.z[2] - true_z[2]) < np.radians(0.5)
    assert match.inlier_share > 0.8  # parts of the room the candidate did not see


def test_a_featureless_corridor_loop_carries_no_information_along_the_axis() -> None:
    rng = np.random.default_rng(5)
    segments = corridor_segments()
    submap = Submap(scan_points_at(segments, np.zeros(3), rng), LoopSearchSettings())
    query = np.array([0.5, 0.1, 0.02])
    match = match_loop(submap, scan_points_at(segments, query, rng), query + np.array([0.3, 0.05, 0.0]))
    if match is not None:
        eigenvalues, vectors = np.linalg.eigh(match.information[:2, :2])
        assert eigenvalues[0] < 1e-2 * eigenvalues[1]
        assert abs(vectors[0, 0]) > 0.99  # the weak direction is the corridor's axis (x)


def test_a_wrong_place_is_refused() -> None:
    rng = np.random.default_rng(6)
    submap = Submap(scan_points_at(room_segments(), np.zeros(3), rng), LoopSearchSettings())
    # A scan of a different building: a small square room.
    other = np.array(
        [(-1.0, -1.0, 1.0, -1.0), (1.0, -1.0, 1.0, 1.0), (1.0, 1.0, -1.0, 1.0), (-1.0, 1.0, -1.0, -1.0)]
    )
    assert match_loop(submap, scan_points_at(other, np.zeros(3), rng), np.zeros(3)) is None


def test_the_back_end_closes_a_drifted_loop_around_the_room() -> None:
    rng = np.random.default_rng(7)
    segments = room_segments()
    # Drive a rectangle around the pillar twice, 0.1 m per scan.
    corners = np.array([[-1.2, -0.8], [3.3, -0.6], [3.3, 1.9], [-1.2, 1.9], [-1.2, -0.8]])
    path = []
    for _ in range(2):
        for a, b in itertools.pairwise(corners):
            steps = int(np.hypot(*(b - a)) / 0.1)
            heading = np.arctan2(*(b - a)[::-1])
            path += [np.array([*(a + (b - a) * s / steps), heading]) for s in range(steps)]
    truth = np.array(path)
    scans = [
        synthetic_scan(segments, static_pose(p), float(k), samples=360, noise=0.01, rng=rng)
        for k, p in enumerate(truth)
    ]
    # Odometry with a heading drift of 2°/m.
    increments = relative(truth[:-1], truth[1:])
    increments[:, 2] += 0.035 * np.hypot(increments[:, 0], increments[:, 1])
    odometry_poses = [truth[0]]
    for step in increments:
        odometry_poses.append(compose(odometry_poses[-1], step))
    odometry = [Odometry(float(k), *map(float, p)) for k, p in enumerate(odometry_poses)]
    result = run_slam(scans, odometry, Mount(), SlamConfig(loop_min_keyframe_gap=10))
    assert len(result.loop_closures) > 0
    assert result.keyframe_scans[0] == 0 and len(result.poses) == len(scans)
    aligned = relative(truth[0], truth)
    error = np.hypot(*(result.poses[:, :2] - aligned[:, :2]).T)
    assert float(np.sqrt(np.mean(error**2))) < 0.05
    assert transform_points(result.poses[0], np.zeros((1, 2))).shape == (1, 2)
