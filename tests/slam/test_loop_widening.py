"""The loop search widened with the drift the front end can have gathered between two keyframes
(the path between them that no accepted loop shortens): a coarse search over the wide window
first, then the usual search and checks around its peak."""

from __future__ import annotations

import numpy as np
import pytest
from slam_synthetic import room_segments, scan_points_at

from roverscan.slam import SlamConfig
from roverscan.slam.backend import KeyframeGraph, LoopClosure
from roverscan.slam.loops import LoopSearchSettings, Submap, match_loop, match_loop_wide
from roverscan.slam.se2 import compose, relative


def room_points(pose: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    return scan_points_at(room_segments(), pose, rng)


def test_a_guess_metres_off_is_found_by_the_widened_search_only() -> None:
    rng = np.random.default_rng(4)
    candidate = np.array([0.0, 0.0, 0.0])
    query = np.array([1.2, 0.4, 0.5])
    submap = Submap(room_points(candidate, rng), LoopSearchSettings())
    true_z = relative(candidate, query)
    guess = compose(true_z, [1.9, -1.1, 0.2])  # 2.2 m and 11° off: beyond the ±1 m window
    scan = room_points(query, rng)
    assert match_loop(submap, scan, guess) is None
    match = match_loop_wide(submap, scan, guess, (3.0, 0.3))
    assert match is not None
    assert np.hypot(*(match.z[:2] - true_z[:2])) < 0.02
    assert abs(match.z[2] - true_z[2]) < np.radians(0.5)


def test_the_unclosed_path_takes_accepted_loops_as_shortcuts() -> None:
    graph = KeyframeGraph(SlamConfig())
    points = room_points(np.zeros(3), np.random.default_rng(1))
    for k in range(30):
        graph.add(k, np.array([0.3 * k, 0.0, 0.0]), points)
    np.testing.assert_allclose(graph._unclosed_path(29)[[0, 10, 29]], [8.7, 5.7, 0.0], atol=1e-5)
    graph.loops.append(LoopClosure(2, 28, np.zeros(3), 1.0, 1.0))
    path = graph._unclosed_path(29)
    assert path[0] == pytest.approx(0.9, abs=1e-5)  # 29 → 28, the loop to 2, then 2 → 0
    assert path[10] == pytest.approx(0.3 + 2.4, abs=1e-5)


def test_a_wrong_place_is_refused_by_the_widened_search_too() -> None:
    rng = np.random.default_rng(6)
    submap = Submap(room_points(np.zeros(3), rng), LoopSearchSettings())
    other = np.array(
        [(-1.0, -1.0, 1.0, -1.0), (1.0, -1.0, 1.0, 1.0), (1.0, 1.0, -1.0, 1.0), (-1.0, 1.0, -1.0, -1.0)]
    )
    points = scan_points_at(other, np.zeros(3), rng)
    assert match_loop_wide(submap, points, np.zeros(3), (4.0, 0.4)) is None


def test_the_coarse_scores_without_numba_are_the_compiled_ones() -> None:
    from roverscan.slam import kernels
    from roverscan.slam.loops import _pointwise_scores

    if not kernels.AVAILABLE:
        pytest.skip("numba is not installed")
    rng = np.random.default_rng(2)
    scan = room_points(np.array([0.5, 0.2, 0.3]), rng)
    field = rng.random((60, 80)).astype(np.float32)
    guess = np.array([1.0, 0.5, 0.1])
    compiled = kernels.cell_correlation(scan, 1.0, 0.5, 0.2, field, -5.0, -3.0, 0.3, 6)
    np.testing.assert_allclose(
        _pointwise_scores(scan, guess, 0.2, field, (-5.0, -3.0), 0.3, 6), compiled, atol=1e-5
    )


def test_the_cell_weighted_correlation_scores_as_every_return_alone() -> None:
    from roverscan.slam import kernels
    from roverscan.slam.loops import _pointwise_scores

    rng = np.random.default_rng(3)
    scan = room_points(np.array([0.2, -0.3, 0.1]), rng)
    scan = np.concatenate([scan, scan[:40] + 0.01])  # returns sharing cells
    field = rng.random((90, 110)).astype(np.float32)
    for yaw in (0.0, 0.4, -1.3):
        every = _pointwise_scores(scan, np.array([0.3, -0.2, yaw]), yaw, field, (-4.0, -4.5), 0.1, 12)
        cells = kernels.cell_correlation(scan, 0.3, -0.2, yaw, field, -4.0, -4.5, 0.1, 12)
        np.testing.assert_allclose(cells, every, atol=1e-5)  # float32 sums in another order


def test_the_pose_graph_hands_out_its_current_poses_as_copies() -> None:
    from roverscan.slam.posegraph import PoseGraph

    graph = PoseGraph()
    graph.add_node([0.0, 0.0, 0.0])
    graph.add_node([1.1, 0.0, 0.0])
    first = graph.poses
    first[1, 0] = 9.0  # the caller's copy only
    assert graph.poses[1, 0] == 1.1
    graph.set_pose(1, [1.2, 0.1, 0.0])
    assert graph.poses[1, 1] == 0.1
    graph.add_node([2.0, 0.0, 0.0])
    graph.add_edge(0, 1, [1.0, 0.0, 0.0], np.eye(3) * 100)
    graph.add_edge(1, 2, [1.0, 0.0, 0.0], np.eye(3) * 100)
    graph.optimize()
    np.testing.assert_allclose(graph.poses, [[0, 0, 0], [1, 0, 0], [2, 0, 0]], atol=1e-6)


def test_a_map_turned_against_the_newest_keyframe_is_rebuilt_by_how_far_its_returns_move() -> None:
    def neighbourhood(radius: float) -> KeyframeGraph:
        angles = np.linspace(-np.pi, np.pi, 180, endpoint=False)
        ring = radius * np.stack([np.cos(angles), np.sin(angles)], axis=-1)
        graph = KeyframeGraph(SlamConfig())  # a 12 m lidar: headings judged at 6 m at most
        for k in range(8):
            graph.add(k, np.array([0.25 * k, 0.0, 0.0]), ring)
        # The older keyframes turned 1.5° about the newest one (moved by at most 4.6 cm).
        newest = graph.graph.poses[-1]
        turn = np.array([0.0, 0.0, np.radians(1.5)])
        for node in range(7):
            moved = compose(compose(newest, turn), relative(newest, graph.graph.poses[node]))
            graph.graph.set_pose(node, moved)
        return graph

    assert not neighbourhood(1.5).local_map_disagrees()  # its returns move 4 cm
    assert neighbourhood(9.0).local_map_disagrees()  # 16 cm at 6 m
