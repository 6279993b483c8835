"""The joint graph's edge models: SLAM motion information between dense nodes, sighting
information from range and bearing."""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np

from roverscan.slam.config import SlamConfig
from roverscan.slam.se2 import PoseTrack, compose, inverse
from roverscan.team.graph import MapRelation
from roverscan.team.joint_graph import (
    MATCH_CORRELATION_M,
    MIN_PAIR_EDGES,
    PLACEMENT_MAX_SIGMA,
    TRAJECTORY_SIGMA_SCALE,
    MatchEdge,
    RoverChain,
    _independent_shares,
    _motion_information,
    _relation_edge,
    _sighting_information,
    _standstill_turns,
    placement_departures,
    position_only,
    trajectory_fit,
    well_constrained,
)


def test_short_steps_add_up_to_one_keyframe_step() -> None:
    config = SlamConfig()
    whole = np.array([config.keyframe_distance_m, 0.0, 0.0])
    one = np.linalg.inv(_motion_information(whole, config))
    tenth = np.linalg.inv(_motion_information(whole / 10.0, config))
    # The floors are shared out: ten tenth-steps carry about the variance of the whole step.
    assert 0.5 * one[0, 0] < 10 * tenth[0, 0] < 1.5 * one[0, 0]
    assert 0.5 * one[2, 2] < 10 * tenth[2, 2] < 1.5 * one[2, 2]


def test_a_rover_standing_still_stays_stiff() -> None:
    config = SlamConfig()
    still = np.linalg.inv(_motion_information(np.zeros(3), config))
    moving = np.linalg.inv(_motion_information(np.array([config.keyframe_distance_m, 0.0, 0.0]), config))
    # A hundred standstill nodes together turn the rover less than one keyframe step may.
    assert 100 * still[2, 2] < 0.2 * moving[2, 2]


def test_sighting_information_follows_range_and_bearing() -> None:
    r, b, sigma_r, sigma_b = 2.0, math.radians(90.0), 0.01, math.radians(1.0)
    (info,) = _sighting_information(np.array([[0.0, r, b, sigma_r, sigma_b]]))
    assert np.allclose(info[2], 0.0) and np.allclose(info[:, 2], 0.0)  # nothing on the heading
    cov = np.linalg.inv(info[:2, :2])
    # The peer straight to the left: range σ along y, bearing σ × range across (along x).
    assert math.isclose(math.sqrt(cov[1, 1]), sigma_r, rel_tol=1e-3)
    assert math.isclose(math.sqrt(cov[0, 0]), r * sigma_b, rel_tol=1e-3)


def test_degenerate_step_is_free_along_the_travel_only() -> None:
    config = SlamConfig()
    step = np.array([config.keyframe_distance_m, 0.0, 0.0])
    stiff = np.linalg.inv(_motion_information(step, config))
    free = np.linalg.inv(_motion_information(step, config, degenerate=True))
    # Along the travel (x) the full keyframe σ (100× the variance of the scaled-down σ) …
    assert math.isclose(free[0, 0], stiff[0, 0] / TRAJECTORY_SIGMA_SCALE**2, rel_tol=1e-6)
    # … across it and in heading unchanged.
    assert math.isclose(free[1, 1], stiff[1, 1], rel_tol=1e-6)
    assert math.isclose(free[2, 2], stiff[2, 2], rel_tol=1e-6)


def test_a_sliding_match_keeps_only_its_strong_direction_and_heading() -> None:
    rotation = np.array([[math.cos(0.3), -math.sin(0.3)], [math.sin(0.3), math.cos(0.3)]])
    info = np.zeros((3, 3))
    info[:2, :2] = rotation @ np.diag([20000.0, 400.0]) @ rotation.T  # weak along rotation[:, 1]
    info[2, 2] = 50000.0
    kept = well_constrained(info)
    weak, strong = rotation[:, 1], rotation[:, 0]
    assert abs(weak @ kept[:2, :2] @ weak) < 1e-6
    assert math.isclose(strong @ kept[:2, :2] @ strong, 20000.0, rel_tol=1e-9)
    assert kept[2, 2] == 50000.0
    # A well-constrained match is left as it is.
    info[:2, :2] = np.diag([20000.0, 10000.0])
    assert np.array_equal(well_constrained(info), info)


def test_matches_close_along_the_travel_share_one_matchs_information() -> None:
    def edge(travel_m: float) -> MatchEdge:
        return MatchEdge(0, 1, np.zeros(3), np.eye(3), travel_m)

    close = [edge(0.1 * k) for k in range(5)]  # five matches within half a metre of each other
    far = edge(10.0 + 3.0 * MATCH_CORRELATION_M)  # one on a stretch of its own
    shares = _independent_shares([*close, far])
    assert np.allclose(shares[:5], 0.2)  # together they weigh what one match does
    assert shares[5] == 1.0
    # Spread evenly over a long shared stretch, each keeps a share that grows with the spacing.
    spread = _independent_shares([edge(k * 0.6 * MATCH_CORRELATION_M) for k in range(10)])
    assert np.all(spread[1:-1] == 1.0 / 3.0) and spread[0] == spread[-1] == 0.5


def test_position_only_keeps_the_marginal_position_information() -> None:
    covariance = np.array([[0.01, 0.002, 0.003], [0.002, 0.02, -0.001], [0.003, -0.001, 0.004]])
    info = position_only(np.linalg.inv(covariance))
    assert np.allclose(info[2], 0.0) and np.allclose(info[:, 2], 0.0)
    # What is left is the inverse of the position's marginal covariance.
    assert np.allclose(info[:2, :2], np.linalg.inv(covariance[:2, :2]))


def test_a_slam_turn_while_the_wheels_stand_still_loosens_only_that_step() -> None:
    stamps = np.arange(0.0, 4.0, 1.0)
    # Odometry: still for two seconds, then turning 10 degrees in the last second.
    odometry = np.array([[0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, math.radians(10.0)]])
    rover = SimpleNamespace(slam=SimpleNamespace(odometry_track=PoseTrack(stamps, odometry)))
    # The SLAM: a 0.8 degree swing in the second step while the wheels stood still, then the turn.
    slam = odometry.copy()
    slam[2:, 2] += math.radians(0.8)
    doubt = _standstill_turns(rover, stamps, slam)
    assert np.allclose(doubt, [0.0, math.radians(0.8), 0.0])
    config = SlamConfig()
    stiff = np.linalg.inv(_motion_information(np.zeros(3), config))
    loose = np.linalg.inv(_motion_information(np.zeros(3), config, heading_doubt_rad=float(doubt[1])))
    assert math.isclose(loose[2, 2], stiff[2, 2] + doubt[1] ** 2)
    assert np.allclose(loose[:2, :2], stiff[:2, :2])
    # Without odometry nothing is doubted.
    no_odometry = SimpleNamespace(slam=SimpleNamespace(odometry_track=None))
    assert np.all(_standstill_turns(no_odometry, stamps, slam) == 0.0)


def test_trajectory_fit_recovers_a_rigid_motion_and_centres_a_stretch() -> None:
    x = np.linspace(0.0, 20.0, 41)
    poses = np.column_stack([x, 0.02 * x, np.full_like(x, 0.3)])
    motion = np.array([1.5, -2.0, math.radians(30.0)])
    np.testing.assert_allclose(trajectory_fit(poses, compose(motion, poses)), motion, atol=1e-9)
    # A trajectory the graph stretched by 1 % along x: the best rigid fit lays the SLAM's middle
    # onto the stretched middle (0.1 m on), not its first pose (which stays put).
    stretched = poses.copy()
    stretched[:, 0] *= 1.01
    fit = trajectory_fit(poses, stretched)
    assert abs(fit[0] - 0.1) < 1e-9 and abs(fit[1]) < 1e-9 and abs(fit[2]) < 1e-12


def test_a_short_survey_keeps_enough_keyframes_tried_for_scan_matches() -> None:
    from roverscan.team.joint_graph import SCAN_MATCH_MIN_TRIED, SCAN_MATCH_STRIDE, _match_stride

    assert _match_stride(400) == SCAN_MATCH_STRIDE
    for count in (3, 12, 14, 17, 30):
        tried = len(range(0, count, _match_stride(count)))
        assert tried >= min(count, SCAN_MATCH_MIN_TRIED)


def _straight_chain(rover_id: str, start: int, placement: np.ndarray, count: int = 5) -> RoverChain:
    """A rover driving 1.2 m along x in its map frame, placed at ``placement``: its nodes' stamps,
    graph indices and placed poses (every node a keyframe)."""
    local = np.column_stack([np.linspace(0.0, 1.2, count), np.zeros(count), np.zeros(count)])
    nodes = np.arange(start, start + count)
    return RoverChain(rover_id, np.arange(count, dtype=float), nodes, compose(placement, local), [], nodes)


def test_a_turn_far_beyond_the_placement_on_a_few_matches_keeps_the_placement() -> None:
    relation_pose = np.array([0.05, 0.2, math.pi])
    covariance = np.diag([0.1**2, 0.1**2, math.radians(1.0) ** 2])  # a grid registration's σ
    relation = MapRelation("r1", "r2", relation_pose, covariance, "map_registration", "low")
    placements = {"r1": np.zeros(3), "r2": relation_pose}
    chains = {"r1": _straight_chain("r1", 0, placements["r1"]), "r2": _straight_chain("r2", 5, relation_pose)}
    # The graph turned r2 by 24° about its first pose (0.5 m at its far end), r1 left where it was.
    turned = {
        "r1": chains["r1"].initial,
        "r2": compose(
            relation_pose, compose(np.array([0.0, 0.0, math.radians(24.0)]), inverse(relation_pose))
        ),
    }
    turned["r2"] = compose(turned["r2"], chains["r2"].initial)
    (thin,) = placement_departures([relation], placements, chains, turned, {"r1-r2": 4}).values()
    assert thin.sigma > 20.0 and math.isclose(math.degrees(thin.change[2]), 24.0, abs_tol=1e-6)
    assert thin.refused and "placement is kept" in thin.reason()
    # The same turn backed by many inter-rover edges (a meeting's sightings, wall lines) is the graph's.
    (backed,) = placement_departures(
        [relation], placements, chains, turned, {"r1-r2": MIN_PAIR_EDGES}
    ).values()
    assert not backed.refused
    # A correction within the relation's own uncertainty is kept whatever the evidence.
    nudged = {
        "r1": chains["r1"].initial,
        "r2": compose(np.array([0.03, -0.02, math.radians(0.5)]), chains["r2"].initial),
    }
    (small,) = placement_departures([relation], placements, chains, nudged, {"r1-r2": 4}).values()
    assert small.sigma < PLACEMENT_MAX_SIGMA and not small.refused


def test_a_relation_becomes_an_edge_between_the_rovers_first_poses() -> None:
    relation_pose = np.array([2.0, -1.0, math.radians(30.0)])
    covariance = np.diag([0.02**2, 0.03**2, math.radians(0.5) ** 2])
    relation = MapRelation("r1", "r2", relation_pose, covariance, "map_registration", "low")
    first_a, first_b = np.array([0.3, 0.1, 0.2]), np.array([0.0, 0.0, 0.0])

    def rover(first: np.ndarray) -> SimpleNamespace:
        return SimpleNamespace(slam=SimpleNamespace(pose_at=lambda t: np.repeat(first[None], len(t), axis=0)))

    a, b = _straight_chain("r1", 0, np.zeros(3)), _straight_chain("r2", 5, relation_pose)
    z, information = _relation_edge(relation, rover(first_a), rover(first_b), a, b)
    # B's first pose placed by the relation, seen from A's first pose.
    np.testing.assert_allclose(compose(first_a, z), compose(relation_pose, first_b), atol=1e-12)
    # B's first pose is its map frame's origin: the relation's covariance, turned into A's first pose.
    c, s = math.cos(first_a[2]), math.sin(first_a[2])
    turn = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
    np.testing.assert_allclose(np.linalg.inv(information), turn @ covariance @ turn.T, rtol=1e-6, atol=1e-14)


def test_position_fit_lays_positions_onto_positions_and_refuses_a_rover_in_place() -> None:
    from roverscan.team.joint_graph import position_fit

    x = np.linspace(0.0, 25.0, 60)
    # A route with a slight bow (its headings differ from the chord's direction along it).
    poses = np.column_stack([x, 0.002 * (x - 12.5) ** 2, 0.004 * (x - 12.5)])
    motion = np.array([3.0, -1.0, math.radians(-20.0)])
    fit = position_fit(poses, compose(motion, poses))
    assert fit is not None
    np.testing.assert_allclose(fit, motion, atol=1e-9)
    # Headings turned by 0.1° along a bow and positions unchanged: the positions' fit stays put,
    # where the headings' mean would turn the map by the mean difference.
    turned = poses.copy()
    turned[:, 2] += math.radians(0.1)
    fit = position_fit(poses, turned)
    assert fit is not None and np.allclose(fit, 0.0, atol=1e-12)
    assert math.isclose(trajectory_fit(poses, turned)[2], math.radians(0.1), rel_tol=1e-9)
    # A rover waiting in place: the rotation is not defined by its positions.
    still = np.zeros((30, 3))
    still[:, :2] = np.random.default_rng(1).normal(0.0, 0.01, size=(30, 2))
    assert position_fit(still, still) is None
