"""Route following, speed limits, skid-steer slip, encoders and odometry."""

from __future__ import annotations

import math

import numpy as np
import pytest
from sim_worlds import standing

from roverscan.config.rover import DriveConfig
from roverscan.kinematics import body_velocity, integrate_wheel_ticks, wheel_speeds
from roverscan.session.records import WheelTicks
from roverscan.sim.encoders import encoder_counts, simulate_wheel_ticks
from roverscan.sim.motion import SlipSettings, Trajectory, drive_route
from roverscan.sim.world import RoverRoute

DRIVE = DriveConfig()
# An L: 4 m east, a left turn, 2 m north, then back towards the start.
ROUTE = RoverRoute(start=(0.0, 0.0, 0.0), waypoints=[(4.0, 0.0), (4.0, 2.0), (1.0, 2.0)], speed_mps=0.25)


@pytest.fixture(scope="module")
def trajectories() -> list[Trajectory]:
    return [drive_route(ROUTE, DRIVE, np.random.default_rng(seed)) for seed in range(4)]


def path_length(x: np.ndarray, y: np.ndarray) -> float:
    return float(np.sum(np.hypot(np.diff(x), np.diff(y))))


def test_reaches_every_waypoint_and_stops_at_the_last(trajectories: list[Trajectory]) -> None:
    for tr in trajectories:
        for wx, wy in ROUTE.waypoints:
            assert np.min(np.hypot(tr.x - wx, tr.y - wy)) < 0.1
        assert math.hypot(tr.x[-1] - 1.0, tr.y[-1] - 2.0) < 0.05
        assert abs(tr.v[-1]) < 1e-3 and abs(tr.w[-1]) < 1e-3
        # Stays near the legs: never more than 15 cm off the L.
        first_leg = slice(0, int(np.argmin(np.hypot(tr.x - 4.0, tr.y))))
        assert np.max(np.abs(tr.y[first_leg])) < 0.15


def test_speed_and_turn_rate_stay_within_limits(trajectories: list[Trajectory]) -> None:
    for tr in trajectories:
        assert np.max(np.abs(tr.v)) <= 0.3
        assert np.max(np.abs(tr.v)) == pytest.approx(ROUTE.speed_mps, rel=0.06)
        assert np.max(np.abs(tr.w)) <= math.radians(DRIVE.max_turn_rate_dps) * 1.1
        # Acceleration is limited: speed changes no faster than about 0.5 m/s² (plus slip wander).
        accel = np.diff(tr.v) / np.diff(tr.t)
        assert np.max(np.abs(accel)) < 0.8


def test_turns_in_place_when_the_heading_error_is_large() -> None:
    behind = RoverRoute(start=(0.0, 0.0, 180.0), waypoints=[(2.0, 0.0)], speed_mps=0.25)
    tr = drive_route(behind, DRIVE, np.random.default_rng(0))
    heading_error = np.abs((tr.yaw + np.pi) % (2 * np.pi) - np.pi)
    still_turning = heading_error > np.radians(30.0)
    assert still_turning.sum() > 100
    assert np.max(np.hypot(tr.x[still_turning], tr.y[still_turning])) < 0.02
    assert tr.x[-1] == pytest.approx(2.0, abs=0.05)


def test_start_delay_holds_the_rover() -> None:
    delayed = RoverRoute(start=(0.0, 0.0, 0.0), waypoints=[(1.0, 0.0)], start_delay_s=5.0)
    tr = drive_route(delayed, DRIVE, np.random.default_rng(0))
    np.testing.assert_allclose(tr.pose_at(np.array([0.0, 4.9]))[:, :2], 0.0, atol=1e-12)


def odometry_of(tr: Trajectory, seed: int):
    ticks = simulate_wheel_ticks(tr, DRIVE, 0.0, tr.end_time, np.random.default_rng(seed))
    return ticks, integrate_wheel_ticks(ticks, DRIVE)


def test_odometry_drifts_by_a_few_percent(trajectories: list[Trajectory]) -> None:
    distance_errors, heading_errors = [], []
    for seed, tr in enumerate(trajectories):
        _, odom = odometry_of(tr, seed)
        x = np.array([o.x for o in odom])
        y = np.array([o.y for o in odom])
        true_length = path_length(tr.x, tr.y)
        distance_errors.append(path_length(x, y) / true_length - 1.0)
        heading_errors.append(math.degrees(odom[-1].yaw - (tr.yaw[-1] - tr.yaw[0])))
    distance_errors_arr = np.abs(distance_errors)
    heading_arr = np.abs(heading_errors)
    # Slip is real (odometry is never exact) but bounded like a real rover's.
    assert np.all(distance_errors_arr < 0.08) and np.mean(distance_errors_arr) > 0.003
    assert np.all(heading_arr < 15.0) and np.mean(heading_arr) > 0.2


def test_odometry_without_slip_follows_the_truth() -> None:
    no_slip = SlipSettings(0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    tr = drive_route(ROUTE, DRIVE, np.random.default_rng(1), slip=no_slip)
    _, odom = odometry_of(tr, 1)
    # Only encoder quantisation remains (≈5 mm per count).
    assert odom[-1].x == pytest.approx(tr.x[-1], abs=0.05)
    assert odom[-1].y == pytest.approx(tr.y[-1], abs=0.05)
    assert math.degrees(odom[-1].yaw) == pytest.approx(math.degrees(tr.yaw[-1]), abs=2.0)


def test_encoder_reports_are_integer_counts_at_20_hz_matching_the_wheels(
    trajectories: list[Trajectory],
) -> None:
    tr = trajectories[0]
    ticks, _ = odometry_of(tr, 0)
    stamps = np.array([t.stamp for t in ticks])
    assert np.mean(np.diff(stamps)) == pytest.approx(0.05, rel=0.01)
    board = np.array([t.board_time_ms for t in ticks])
    assert np.all(np.diff(board) == 50)
    assert all(isinstance(t.left, int) and isinstance(t.right, int) for t in ticks)
    angles = tr.wheel_angles_at(stamps)  # stamps lag the counts by ~2 ms: allow a count
    per_rev = DRIVE.encoder_counts_per_rev
    left_expected = angles[:, 0] * per_rev / (2 * math.pi)
    assert np.max(np.abs(np.array([t.left for t in ticks]) - left_expected)) < 2.0
    assert ticks[-1].left > 0.9 * left_expected[-1]


def test_encoder_counts_floor_the_rotation() -> None:
    counts = encoder_counts(np.array([0.0, 2 * math.pi / 40 * 0.99, 2 * math.pi / 40 * 1.01, -0.01]), 40, 0.0)
    np.testing.assert_array_equal(counts, [0, 0, 1, -1])


def test_integrate_wheel_ticks_straight_and_in_place() -> None:
    per_tick = DRIVE.metres_per_tick
    straight = [WheelTicks(stamp=0.1 * k, left=10 * k, right=10 * k) for k in range(11)]
    odom = integrate_wheel_ticks(straight, DRIVE)
    assert odom[-1].x == pytest.approx(100 * per_tick) and odom[-1].y == pytest.approx(0.0)
    assert odom[-1].v == pytest.approx(10 * per_tick / 0.1)
    spin = [WheelTicks(stamp=0.1 * k, left=-5 * k, right=5 * k) for k in range(11)]
    odom = integrate_wheel_ticks(spin, DRIVE)
    assert odom[-1].yaw == pytest.approx(100 * per_tick / DRIVE.effective_track_m)
    assert odom[-1].x == pytest.approx(0.0, abs=1e-12)
    # A quarter circle by the midpoint rule: ends on the arc.
    arc = [WheelTicks(stamp=float(k), left=8 * k, right=12 * k) for k in range(200)]
    odom = integrate_wheel_ticks(arc, DRIVE)
    radius = DRIVE.effective_track_m / 2 * (12 + 8) / (12 - 8)
    yaw = odom[-1].yaw
    assert odom[-1].x == pytest.approx(radius * math.sin(yaw), rel=1e-3)
    assert odom[-1].y == pytest.approx(radius * (1 - math.cos(yaw)), rel=1e-3)


def test_wheel_speeds_and_body_velocity_are_inverse() -> None:
    left, right = wheel_speeds(0.2, 0.5, 0.224)
    assert body_velocity(left, right, 0.224) == pytest.approx((0.2, 0.5))


def test_standing_rover_reports_constant_ticks() -> None:
    ticks = simulate_wheel_ticks(standing(0, 0, 0, 5.0), DRIVE, 0.0, 5.0, np.random.default_rng(0))
    assert len({(t.left, t.right) for t in ticks}) == 1
