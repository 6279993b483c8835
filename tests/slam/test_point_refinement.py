"""The point-to-line refinement after the grid match (matcher.refine_point_to_line): surface
normals, the keyframe index, sub-cell accuracy in a room, the corridor's axis left alone, the
compiled and numpy searches agreeing; and the de-skew that follows the odometry in a fast turn."""

from __future__ import annotations

import math

import numpy as np
import pytest
from slam_synthetic import corridor_segments, moving_pose, room_segments, static_pose, synthetic_scan

from roverscan.session.records import Odometry
from roverscan.slam import kernels
from roverscan.slam.config import SlamConfig
from roverscan.slam.deskew import scan_to_base
from roverscan.slam.matcher import LocalPointMap, refine_point_to_line, surface_normals
from roverscan.slam.pipeline import deskewed_returns, odometry_track, refine_and_remember

CONFIG = SlamConfig()


def keyframe_map(segments: np.ndarray, poses: list[np.ndarray], seed: int = 3) -> LocalPointMap:
    """A local point map of noisy scans taken at ``poses``."""
    rng = np.random.default_rng(seed)
    local_map = LocalPointMap(10, 0.25, 0.15, 0.1)
    for pose in poses:
        scan = synthetic_scan(segments, static_pose(pose), 0.0, noise=0.003, rng=rng)
        returns = scan_to_base(scan, np.zeros(3), 0.15, 12.0)
        local_map.add(pose, returns.points, scan.ranges[returns.beam_order], 6.0)
    return local_map


def returns_at(segments: np.ndarray, pose: np.ndarray, seed: int) -> np.ndarray:
    """A noisy scan's returns in base_link at ``pose``."""
    scan = synthetic_scan(segments, static_pose(pose), 0.0, noise=0.003, rng=np.random.default_rng(seed))
    return scan_to_base(scan, np.zeros(3), 0.15, 12.0).points


def test_surface_normals_are_square_to_walls_and_refused_at_corners_and_gaps() -> None:
    pose = np.array([0.0, 0.0, 0.0])
    scan = synthetic_scan(room_segments(), static_pose(pose), 0.0)
    returns = scan_to_base(scan, np.zeros(3), 0.15, 12.0)
    normals, usable = surface_normals(returns.points, scan.ranges[returns.beam_order])
    assert usable.mean() > 0.8
    # Returns on the wall y = 2.5 (straight ahead left of the pillar's shadow): normal along ±y.
    on_top_wall = usable & (np.abs(returns.points[:, 1] - 2.5) < 1e-6) & (np.abs(returns.points[:, 0]) < 1.5)
    assert on_top_wall.sum() > 10
    assert np.all(np.abs(np.abs(normals[on_top_wall, 1]) - 1.0) < 1e-6)
    # Returns at the room's corners are not on one line.
    corner = np.hypot(returns.points[:, 0] - 4.0, returns.points[:, 1] - 2.5) < 0.05
    assert not usable[corner].any()


def test_refinement_removes_a_sub_cell_offset_in_a_room() -> None:
    truth = np.array([0.5, 0.3, 0.05])
    local_map = keyframe_map(room_segments(), [truth + np.array([-0.3 * k, 0.0, 0.0]) for k in range(3)])
    points = returns_at(room_segments(), truth, seed=11)
    start = truth + np.array([0.02, -0.015, 0.004])  # what a grid match at 5 cm cells can be off
    refined = refine_point_to_line(local_map, points, start, 0.01, 3, 0.01)
    assert np.hypot(*(refined[:2] - truth[:2])) < 0.003
    assert abs(refined[2] - truth[2]) < 0.001


def test_refinement_keeps_the_grid_pose_along_a_featureless_corridor() -> None:
    truth = np.array([0.0, 0.2, 0.0])
    local_map = keyframe_map(corridor_segments(), [truth + np.array([-0.3 * k, 0.0, 0.0]) for k in range(4)])
    points = returns_at(corridor_segments(), truth, seed=12)
    start = truth + np.array([0.08, 0.02, 0.0])  # 8 cm off along the axis, 2 cm across
    refined = refine_point_to_line(local_map, points, start, 0.01, 3, 0.01)
    assert abs(refined[1] - truth[1]) < 0.003  # across: fixed by the walls
    assert abs(refined[0] - start[0]) < 0.005  # along: nothing says where, the grid's pose stays


def test_compiled_and_numpy_pairing_agree(monkeypatch: pytest.MonkeyPatch) -> None:
    if not kernels.AVAILABLE:
        pytest.skip("numba is not installed")
    truth = np.array([0.5, 0.3, 0.05])
    poses = [truth + np.array([-0.3 * k, 0.0, 0.0]) for k in range(3)]
    points = returns_at(room_segments(), truth, seed=13)
    start = truth + np.array([0.03, 0.02, -0.01])
    compiled_map = keyframe_map(room_segments(), poses)
    compiled = refine_point_to_line(compiled_map, points, start, 0.01, 3, 0.01)
    compiled_pairs = compiled_map.nearest(points, start)
    monkeypatch.setattr(kernels, "AVAILABLE", False)
    numpy_map = keyframe_map(room_segments(), poses)
    np.testing.assert_array_equal(numpy_map.nearest(points, start), compiled_pairs)
    np.testing.assert_allclose(
        refine_point_to_line(numpy_map, points, start, 0.01, 3, 0.01), compiled, atol=1e-9
    )
    assert (compiled_pairs >= 0).mean() > 0.8


def test_deskew_follows_the_odometry_in_a_fast_turn_and_the_slam_velocity_otherwise() -> None:
    start = np.array([0.5, 0.3, 0.0])
    motion = moving_pose(start, 10.0, 0.0, math.radians(60))  # the rover's turn in place
    scan = synthetic_scan(room_segments(), motion, 10.0)
    times = np.linspace(9.0, 11.0, 201)
    track = odometry_track([Odometry(float(t), *(float(v) for v in motion(np.array([t]))[0])) for t in times])
    ideal = synthetic_scan(room_segments(), static_pose(start), 10.0)  # the scan without the motion
    order = np.argsort(ideal.angles)
    still = np.zeros(3)  # the SLAM velocity at the start of the turn: the rover stood still
    for source, expect_close in (("odometry_when_turning", True), ("slam_velocity", False)):
        _, points = deskewed_returns(scan, np.zeros(3), SlamConfig(deskew_source=source), track, still)
        # Each de-skewed return should lie where the still scan sees along its bearing.
        bearing = np.arctan2(points[:, 1], points[:, 0])
        expected = np.interp(bearing, ideal.angles[order], ideal.ranges[order])
        error = float(np.median(np.abs(np.hypot(points[:, 0], points[:, 1]) - expected)))
        assert (error < 0.01) == expect_close, (source, error)


def test_a_standing_rover_keeps_its_grid_pose_and_a_moving_one_is_refined() -> None:
    truth = np.array([0.5, 0.3, 0.05])
    local_map = keyframe_map(room_segments(), [truth + np.array([-0.3 * k, 0.0, 0.0]) for k in range(3)])
    scan = synthetic_scan(
        room_segments(), static_pose(truth), 0.0, noise=0.003, rng=np.random.default_rng(14)
    )
    returns = scan_to_base(scan, np.zeros(3), 0.15, 12.0)
    grid_pose = truth + np.array([0.02, -0.015, 0.004])
    standing = refine_and_remember(
        local_map, scan, returns, returns.points, grid_pose, CONFIG, np.array([0.0, 0.0, 0.0])
    )
    np.testing.assert_array_equal(standing, grid_pose)
    moving = refine_and_remember(
        local_map, scan, returns, returns.points, grid_pose, CONFIG, np.array([0.045, 0.0, 0.0])
    )
    assert np.hypot(*(moving[:2] - truth[:2])) < 0.003
