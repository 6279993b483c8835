"""The back end's economies: per-keyframe normals, keyframes scanned in fast turns, map rebuilds
only where the correction bends the map near the rover, and rebuilt maps drawn once per place."""

from __future__ import annotations

import numpy as np
import pytest

from roverscan.slam import SlamConfig
from roverscan.slam.backend import KeyframeGraph, turn_during_scan
from roverscan.slam.loops import LoopSearchSettings, Submap, scan_normals, submap_normals
from roverscan.slam.se2 import compose


def wall_points(count: int = 60) -> np.ndarray:
    """A scan of two walls meeting in a corner: y = 2 for x in [-3, 0], then x = 0 down to y = -1."""
    along = np.linspace(-3.0, 0.0, count // 2, endpoint=False)
    down = np.linspace(2.0, -1.0, count // 2)
    return np.concatenate(
        [np.stack([along, np.full_like(along, 2.0)], -1), np.stack([np.zeros_like(down), down], -1)]
    )


def test_scan_normals_are_square_to_each_wall_and_turn_with_the_keyframe() -> None:
    rng = np.random.default_rng(1)
    points = wall_points() + rng.normal(scale=0.003, size=(60, 2))
    normals = scan_normals(points)
    np.testing.assert_allclose(np.hypot(normals[:, 0], normals[:, 1]), 1.0)
    # Away from the corner: (0, ±1) on the first wall, (±1, 0) on the second.
    assert np.all(np.abs(normals[2:25, 1]) > 0.99)
    assert np.all(np.abs(normals[35:58, 0]) > 0.99)
    # Seen from a keyframe turned by 90°, the normals turn with it.
    poses = np.array([[0.0, 0.0, 0.0], [1.0, 0.5, np.pi / 2]])
    rotated = submap_normals([normals[:3], normals[:3]], poses, 0)
    np.testing.assert_allclose(np.abs(rotated[3:, 0]), np.abs(normals[:3, 1]), atol=1e-9)


def test_a_keyframe_scanned_in_a_fast_turn_is_kept_out_of_loops_and_its_heading_is_uncertain() -> None:
    # 60°/s over a 0.18 s revolution: 10.8° turned while the scan was taken.
    turn = turn_during_scan(
        np.zeros(3), np.array([0.0, 0.0, np.radians(12.0)]), 0.2, np.linspace(0, 0.18, 360)
    )
    assert turn == pytest.approx(np.radians(10.8))
    # A scanner whose samples carry no times is never considered distorted.
    assert turn_during_scan(np.zeros(3), np.array([0.0, 0.0, 1.0]), 0.2, np.zeros(181)) == 0.0
    graph = KeyframeGraph(SlamConfig())
    points = wall_points()
    graph.add(0, np.zeros(3), points)
    graph.add(1, np.array([0.3, 0.0, 0.0]), points)
    graph.add(2, np.array([0.3, 0.0, 0.25]), points, turn_rad=turn)
    assert graph.loop_usable == [True, True, False]
    information = graph.graph._edge_information  # odometry edges 0→1 and 1→2
    heading_sigma = 1.0 / np.sqrt([info[2, 2] for info in information])
    assert heading_sigma[0] < np.radians(0.5)
    assert heading_sigma[1] >= turn


def keyframes_along_a_line(count: int = 12) -> KeyframeGraph:
    graph = KeyframeGraph(SlamConfig())
    for k in range(count):
        graph.add(k, np.array([0.3 * k, 0.0, 0.0]), wall_points())
    return graph


def test_a_rigid_correction_leaves_the_map_but_a_bent_one_rebuilds_it() -> None:
    graph = keyframes_along_a_line()
    drawn = graph.graph.poses
    assert not graph.local_map_disagrees()
    # The whole neighbourhood moved 0.5 m and turned 3° together: the map is as good as it was.
    for node, pose in enumerate(drawn):
        graph.graph.set_pose(node, compose(np.array([0.5, -0.2, np.radians(3.0)]), pose))
    assert not graph.local_map_disagrees()
    # The newest keyframe moved 0.2 m against its neighbours: the map must follow.
    graph.graph.set_pose(len(drawn) - 1, compose(graph.graph.poses[-1], np.array([0.0, 0.2, 0.0])))
    assert graph.local_map_disagrees()
    # After the rebuild the map has the keyframes where the graph has them.
    graph.restart_front_end()
    assert not graph.local_map_disagrees()


def test_a_rebuilt_map_draws_a_retraced_corridor_once_with_its_newest_keyframes() -> None:
    graph = KeyframeGraph(SlamConfig(map_keyframe_spacing_m=0.5))
    out = [np.array([0.3 * k, 0.0, 0.0]) for k in range(20)]
    back = [np.array([0.3 * k + 0.05, 0.02, 0.05]) for k in range(20)]
    across = [np.array([0.3 * k, 0.0, np.pi]) for k in range(20)]  # the same place facing the other way
    for k, pose in enumerate(out + back + across):
        graph.add(k, pose, wall_points())
    kept = graph.map_keyframes()
    assert kept == sorted(kept)
    assert all(k >= 20 for k in kept)  # the first pass is drawn over by the second
    assert sum(1 for k in kept if 20 <= k < 40) < 20
    assert sum(1 for k in kept if k >= 40) >= 10  # another heading is another view
    assert len(KeyframeGraph(SlamConfig(map_keyframe_spacing_m=0.0)).map_keyframes()) == 0


def test_a_return_without_close_neighbours_takes_its_normal_from_the_submap() -> None:
    # A wall y = 2 seen densely, plus one lone far return on the wall x = 6 (beams 1° apart at 8 m).
    wall = np.stack([np.linspace(-2.0, 2.0, 41), np.full(41, 2.0)], -1)
    lone = np.array([[6.0, 1.0]])
    scan = np.concatenate([wall, lone])
    normals = scan_normals(scan)
    assert np.all(np.isfinite(normals[:41]))
    assert np.isnan(normals[41]).all()
    # The submap holds another keyframe's dense view of the far wall: the lone return's normal
    # comes from there, square to x = 6.
    far_wall = np.stack([np.full(21, 6.0), np.linspace(0.0, 2.0, 21)], -1)
    points = np.concatenate([scan, far_wall])
    submap = Submap(points, LoopSearchSettings(), np.concatenate([normals, scan_normals(far_wall)]))
    assert np.all(np.isfinite(submap.normals))
    assert abs(submap.normals[41, 0]) > 0.99
