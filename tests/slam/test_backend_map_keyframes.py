"""Which keyframes a rebuilt map draws (KeyframeGraph.map_keyframes): where the path passed the same
place again only the newest keyframe there, checked against the definition pair by pair."""

from __future__ import annotations

import numpy as np

from roverscan.slam.backend import KeyframeGraph
from roverscan.slam.config import SlamConfig
from roverscan.slam.se2 import wrap_angle


def _by_definition(poses: np.ndarray, spacing: float, angle: float) -> list[int]:
    kept: list[int] = []
    for k in range(len(poses) - 1, -1, -1):
        close = [
            j
            for j in kept
            if np.hypot(*(poses[j, :2] - poses[k, :2])) < spacing
            and abs(float(wrap_angle(poses[j, 2] - poses[k, 2]))) < angle
        ]
        if not close:
            kept.append(k)
    return sorted(kept)


def test_map_keyframes_keep_the_newest_of_each_revisited_place() -> None:
    rng = np.random.default_rng(4)
    # A random walk folded into a 4 m × 3 m room: it passes every place many times.
    poses = np.cumsum(rng.normal(size=(400, 3)) * [0.25, 0.25, 0.2], axis=0) % [4.0, 3.0, 2 * np.pi]
    graph = KeyframeGraph(SlamConfig())
    for pose in poses:
        graph.graph.add_node(pose)
    drawn = graph.map_keyframes()
    config = graph.config
    assert drawn == _by_definition(poses, config.map_keyframe_spacing_m, config.keyframe_angle_rad)
    assert drawn[-1] == len(poses) - 1  # the newest keyframe is always drawn
    assert 20 < len(drawn) < len(poses) // 2  # the revisits are left out


def test_map_keyframes_draw_every_keyframe_of_a_path_that_never_returns() -> None:
    graph = KeyframeGraph(SlamConfig())
    for x in np.arange(0.0, 10.0, 0.6):  # farther apart than the spacing
        graph.graph.add_node(np.array([x, 0.0, 0.0]))
    assert graph.map_keyframes() == list(range(graph.graph.node_count))


def test_map_box_holds_every_drawn_return_and_little_more() -> None:
    rng = np.random.default_rng(8)
    graph = KeyframeGraph(SlamConfig())
    for k in range(30):
        pose = np.array([0.3 * k, 0.1 * np.sin(k), rng.uniform(-np.pi, np.pi)])
        points = rng.uniform(-4.0, 4.0, size=(200, 2)) * [1.0, 0.5]
        graph.add(k, pose, points if k != 7 else np.zeros((0, 2)))
    drawn = [k for k in range(30) if k % 3]
    lower, upper = graph.map_box(drawn)
    poses = graph.graph.poses
    moved = np.concatenate(
        [
            np.stack(
                [
                    poses[k, 0] + np.cos(poses[k, 2]) * p[:, 0] - np.sin(poses[k, 2]) * p[:, 1],
                    poses[k, 1] + np.sin(poses[k, 2]) * p[:, 0] + np.cos(poses[k, 2]) * p[:, 1],
                ],
                axis=-1,
            )
            for k in drawn
            for p in [graph.points[k]]
        ]
    )
    exact_lower = np.minimum(moved.min(axis=0), poses[:, :2].min(axis=0))
    exact_upper = np.maximum(moved.max(axis=0), poses[:, :2].max(axis=0))
    assert np.all(lower <= exact_lower + 1e-12) and np.all(upper >= exact_upper - 1e-12)
    # The keyframes' rotated boxes reach beyond their returns by at most the boxes' half-diagonal.
    assert np.all(exact_lower - lower < 4.5) and np.all(upper - exact_upper < 4.5)
