"""Straight walls as line landmarks of the joint graph: finding long walls among keyframe returns,
a keyframe's sighting of one as an edge, and that edge bending a drifted trajectory straight."""

from __future__ import annotations

import math

import numpy as np

from roverscan.config.rover import LidarSpec
from roverscan.slam.posegraph import PoseGraph
from roverscan.slam.se2 import inverse, relative, transform_points
from roverscan.team.wall_lines import (
    LINE_MIN_LENGTH_M,
    SIGHTING_STRIDE,
    KeyframeView,
    WallLine,
    find_wall_lines,
    line_candidates,
    line_facing,
    line_sightings,
    wall_sighting,
)

SPEC = LidarSpec()


def _wall(a: tuple[float, float], b: tuple[float, float], step: float = 0.02, gaps=()) -> np.ndarray:
    """Points every ``step`` m along the segment a–b, with the (start, end) stretches in ``gaps``
    (metres from a) left out, and 3 mm of noise across."""
    a_, b_ = np.asarray(a, float), np.asarray(b, float)
    length = float(np.linalg.norm(b_ - a_))
    s = np.arange(0.0, length, step)
    keep = np.ones(len(s), dtype=bool)
    for g0, g1 in gaps:
        keep &= ~((s >= g0) & (s <= g1))
    u = (b_ - a_) / length
    n = np.array([-u[1], u[0]])
    rng = np.random.default_rng(len(s))
    return a_ + s[keep, None] * u + rng.normal(0.0, 0.003, keep.sum())[:, None] * n


def _line_offset(pose: np.ndarray, point: np.ndarray) -> float:
    """Signed distance of ``point`` from the line through ``pose`` along its yaw."""
    return float(-(point[0] - pose[0]) * math.sin(pose[2]) + (point[1] - pose[1]) * math.cos(pose[2]))


def test_long_walls_are_found_and_short_ones_are_not() -> None:
    turn = math.radians(17.0)  # not along the axes
    rot = np.array([[math.cos(turn), -math.sin(turn)], [math.sin(turn), math.cos(turn)]])
    corridor = [
        _wall((0.0, 0.0), (30.0, 0.0), gaps=[(6.0, 6.9), (20.0, 20.9)]),  # doors
        _wall((0.0, 2.4), (30.0, 2.4)),
        _wall((10.0, 2.4), (10.0, 2.4 + LINE_MIN_LENGTH_M / 2)),  # a short wall
        np.random.default_rng(1).uniform([0.0, 0.3], [30.0, 2.1], (400, 2)),  # clutter
    ]
    points = np.concatenate(corridor) @ rot.T
    lines = find_wall_lines(points)
    assert len(lines) == 2
    by_offset = sorted(lines, key=lambda ln: _line_offset(np.array([0.0, 0.0, turn]), ln.pose[:2]))
    for line, y in zip(by_offset, (0.0, 2.4), strict=True):
        direction = math.remainder(line.pose[2] - turn, math.pi)
        assert abs(direction) < math.radians(0.05)
        assert abs(_line_offset(np.array([0.0, 0.0, turn]), line.pose[:2]) - y) < 0.005
        assert line.end_m - line.start_m > 29.0  # the doors do not cut it


def test_collinear_walls_far_apart_are_separate_lines() -> None:
    points = np.concatenate([_wall((0.0, 0.0), (10.0, 0.0)), _wall((14.0, 0.0), (24.0, 0.0))])
    lines = find_wall_lines(points)
    assert len(lines) == 2
    assert all(9.5 < ln.end_m - ln.start_m < 10.5 for ln in lines)


def test_a_sighting_places_the_keyframe_across_the_wall_and_in_heading_only() -> None:
    line = np.array([5.0, 1.0, math.radians(10.0)])  # the wall, in the survey frame
    truth = np.array([3.0, -0.2, math.radians(25.0)])  # the keyframe where it really is
    # The keyframe's returns of the wall, in base_link.
    wall = _wall((-5.0, 0.0), (5.0, 0.0))
    wall_survey = transform_points(line, wall)
    points = transform_points(inverse(truth), wall_survey)
    points = points[np.hypot(points[:, 0], points[:, 1]) < 3.0]
    # The graph's current estimate of the keyframe is off, mostly along the wall.
    estimate = truth + np.array([0.3, 0.05, math.radians(0.4)])
    result = wall_sighting(line, estimate, points, np.zeros(2), SPEC.range_sigma)
    assert result is not None
    z, information = result
    expected = relative(line, truth)
    assert abs(z[1] - expected[1]) < 0.002  # across the wall: where it truly is
    assert abs(math.remainder(z[2] - expected[2], 2 * math.pi)) < math.radians(0.05)
    along = np.array([math.cos(z[2]), -math.sin(z[2]), 0.0])  # along the wall in the error frame
    across = np.array([math.sin(z[2]), math.cos(z[2]), 0.0])
    assert along @ information @ along < 1e-3 * (across @ information @ across)


def test_line_edges_bend_a_drifted_route_back_onto_its_wall() -> None:
    # A rover drove 20 m along a straight wall 1.2 m to its left; its SLAM drifted 0.2° to the
    # left over the route, so its later poses lie up to ~3.5 cm off across the wall.
    n = 41
    xs = np.linspace(0.0, 20.0, n)
    truth = np.column_stack([xs, np.zeros(n), np.zeros(n)])
    drift = np.radians(0.2) * xs / 20.0
    slam = truth.copy()
    slam[:, 2] = drift
    slam[1:, 1] = np.cumsum(np.diff(xs) * np.sin(drift[:-1]))
    wall = _wall((-3.0, 1.2), (23.0, 1.2))
    views = []
    graph = PoseGraph()
    for k in range(n):
        graph.add_node(slam[k])
        local = transform_points(inverse(truth[k]), wall)
        local = local[np.hypot(local[:, 0], local[:, 1]) < 4.0]
        views.append(KeyframeView(k, local, transform_points(slam[k], local), np.zeros(2)))
    for k in range(n - 1):  # loose odometry: the wall is what straightens it
        z = relative(slam[k], slam[k + 1])
        graph.add_edge(k, k + 1, z, np.diag([1e4, 1e4, 1e6]))
    graph.anchor(0)
    lines = find_wall_lines(np.concatenate([v.survey for v in views]))
    assert len(lines) == 1
    line_node = graph.add_node(lines[0].pose)
    sightings = line_sightings(lines, views, graph.poses, SPEC.range_sigma)
    assert len(sightings) == len(range(0, n, SIGHTING_STRIDE))  # every keyframe tried sees it
    for s in sightings:
        graph.add_edge(line_node, s.node, s.z, s.information, robust=True)
    before = np.abs(slam[:, 1]).max()
    optimised = graph.optimize()
    # Seen from the wall as the graph has it, every pose is 1.2 m from it and parallel to it (the
    # wall's own direction in the survey frame is free up to the first pose's view of it).
    in_line = relative(optimised[line_node], optimised[:n])
    assert before > 0.03
    assert np.abs(in_line[:, 1] + 1.2).max() < 0.003
    assert np.abs(in_line[:, 2]).max() < math.radians(0.05)  # the drift was up to 0.2°


def test_a_face_is_sighted_only_from_the_side_it_was_mostly_seen_from() -> None:
    # A 15 cm wall along y = 0: its room face (y = -0.075) is one line, seen from the room below
    # it; from the corridor above, a few returns of the corridor face's far noise tail fall within
    # the band of the room face's line. Those views are no sightings of the room face.
    room_face = WallLine(np.array([10.0, -0.075, 0.0]), -10.0, 10.0)
    room = [np.array([x, -1.5, 0.0]) for x in np.arange(2.0, 18.0, 1.0)]
    corridor = [np.array([x, 1.5, 0.0]) for x in np.arange(2.0, 18.0, 1.0)]
    rng = np.random.default_rng(3)
    views = []
    for node, pose in enumerate(room + corridor):
        if pose[1] < 0.0:
            xs = np.linspace(pose[0] - 2.0, pose[0] + 2.0, 60)
            survey = np.column_stack([xs, -0.075 + rng.normal(0.0, 0.002, len(xs))])
        else:  # the corridor face's tail, 5-8 cm behind it (y = 0.075)
            xs = np.linspace(pose[0] - 2.0, pose[0] + 2.0, 12)
            survey = np.column_stack([xs, -0.03 + rng.normal(0.0, 0.01, len(xs))])
        views.append(KeyframeView(node, transform_points(inverse(pose), survey), survey, np.zeros(2)))
    poses = np.array(room + corridor)
    candidates = line_candidates([room_face], views, poses)
    assert {c.side for c in candidates} == {-1.0, 1.0}  # both sides have returns on the line
    assert line_facing(1, candidates).tolist() == [-1.0]
    sightings = line_sightings([room_face], views, poses, SPEC.range_sigma)
    assert sightings and all(poses[s.node][1] < 0.0 for s in sightings)
