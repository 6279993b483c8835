"""The RPLidar A1 model against its datasheet figures (LidarSpec)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from sim_worlds import room, standing

from roverscan.config.rover import LidarSpec, RoverConfig
from roverscan.devices.rplidar_samples import (
    NativeScanSamples,
    revolution_to_laser_scan,
    split_revolutions,
)
from roverscan.frames import horizontal_lidar_transform, planar_directions_to_world, planar_poses_to_world
from roverscan.sim.geometry import WorldGeometry
from roverscan.sim.lidar import simulate_lidar
from roverscan.sim.motion import Trajectory
from roverscan.sim.world import World

SPEC = LidarSpec()
ROVER = RoverConfig()
TRANSFORM = horizontal_lidar_transform(ROVER)


def run(
    world: World, trajectory: Trajectory, duration: float, seed: int = 7
) -> tuple[WorldGeometry, NativeScanSamples]:
    geometry = WorldGeometry.from_world(world)
    samples = simulate_lidar(
        geometry, SPEC, TRANSFORM, trajectory, 0.0, duration, np.random.default_rng(seed)
    )
    return geometry, samples


def truth_of(geometry: WorldGeometry, trajectory: Trajectory, samples: NativeScanSamples):
    """True range and incidence (degrees) of each sample, cast along its reported angle."""
    poses = trajectory.pose_at(samples.time)
    a = -np.radians(samples.angle_deg)
    local = np.stack([np.cos(a), np.sin(a), np.zeros_like(a)], axis=-1)
    origins = planar_poses_to_world(poses, TRANSFORM, np.zeros_like(local))
    hits = geometry.cast(origins, planar_directions_to_world(poses, TRANSFORM, local))
    return hits.range, np.degrees(np.arccos(np.clip(hits.cos_incidence, 0, 1)))


def test_revolution_rate_and_samples_per_revolution() -> None:
    _, samples = run(room(), standing(3.0, 2.0, 0.0), 30.0)
    revolutions = split_revolutions(samples)
    starts = np.array([r.time[0] for r in revolutions])
    periods = np.diff(starts)
    assert np.mean(periods) == pytest.approx(1.0 / SPEC.scan_rate_hz, rel=0.01)
    assert np.std(periods) > 0.002 * np.mean(periods)  # the motor speed varies
    counts = np.array([len(r) for r in revolutions])
    assert np.mean(counts) == pytest.approx(SPEC.sample_rate_hz / SPEC.scan_rate_hz, rel=0.01)
    # Every revolution sweeps the full circle clockwise, angles rising within it.
    for r in revolutions[:20]:
        assert np.all(np.diff(r.angle_q6.astype(int)) >= 0)
        assert r.angle_deg[0] < 2.0 and r.angle_deg[-1] > 358.0


def test_angles_are_not_integral_and_differ_between_revolutions() -> None:
    _, samples = run(room(), standing(3.0, 2.0, 0.0), 10.0)
    assert np.mean(samples.angle_q6 % 64 != 0) > 0.9
    first_angles = np.array([r.angle_deg[0] for r in split_revolutions(samples)])
    assert np.unique(first_angles).size > 0.5 * first_angles.size
    assert np.ptp(first_angles) > 0.3


def near_normal(
    geometry: WorldGeometry, trajectory: Trajectory, samples: NativeScanSamples, max_deg: float = 10.0
):
    true_range, incidence = truth_of(geometry, trajectory, samples)
    valid = samples.distance_q2 > 0
    keep = valid & (incidence < max_deg) & np.isfinite(true_range)
    return samples.distance_mm[keep] / 1000.0 - true_range[keep], true_range[keep]


def test_distance_noise_near_matches_spec() -> None:
    world = room(width=2.0, depth=2.0)  # every wall ≈ 1 m away: below near_limit_m
    trajectory = standing(0.98, 1.0, 0.0)
    geometry, samples = run(world, trajectory, 20.0)
    error, true_range = near_normal(geometry, trajectory, samples)
    assert error.size > 1000 and np.all(true_range < SPEC.near_limit_m)
    # q2 steps (0.25 mm) add their uniform rounding error to the Gaussian noise.
    expected = math.hypot(SPEC.near_sigma_m, 0.00025 / math.sqrt(12))
    assert np.std(error) == pytest.approx(expected, rel=0.15)
    assert abs(np.mean(error)) < 0.1 * expected


def test_distance_noise_far_is_a_fraction_of_range() -> None:
    world = room(width=10.0, depth=10.0)  # walls ≈ 5 m away
    trajectory = standing(4.98, 5.0, 0.0)
    geometry, samples = run(world, trajectory, 20.0)
    error, true_range = near_normal(geometry, trajectory, samples)
    assert error.size > 1000
    assert np.std(error / true_range) == pytest.approx(SPEC.far_sigma_fraction, rel=0.1)
    assert abs(np.mean(error)) < 0.005


def test_dropouts_rise_towards_glancing_incidence() -> None:
    world = room(width=11.0, depth=2.0)  # a long narrow room: the side walls are seen at every incidence
    trajectory = standing(1.0, 1.0, 0.0)
    geometry, samples = run(world, trajectory, 30.0)
    true_range, incidence = truth_of(geometry, trajectory, samples)
    side = np.isfinite(true_range) & (true_range < 11.0)
    returned = samples.distance_q2 > 0

    def loss(lo: float, hi: float) -> float:
        band = side & (incidence >= lo) & (incidence < hi)
        assert band.sum() > 200
        return float(1.0 - returned[band].mean())

    assert loss(0, 50) < 0.01
    assert loss(70, 78) > 3 * loss(0, 50) + 0.1
    assert loss(SPEC.glancing_limit_deg, 89.5) == 1.0


def test_dark_surfaces_lose_most_returns() -> None:
    trajectory = standing(3.0, 2.0, 0.0)
    _, dark = run(room(reflectivity=0.03), trajectory, 10.0)
    _, bright = run(room(reflectivity=0.7), trajectory, 10.0)
    assert np.mean(dark.distance_q2 > 0) < 0.3
    assert np.mean(bright.distance_q2 > 0) > 0.97


def test_range_limits_and_no_return_are_zero() -> None:
    # A pillar whose face is 0.13 m to the right of the lidar, and an open door to nowhere ahead.
    world = room(
        width=20.0,
        depth=4.0,
        pillars=[{"x_m": 1.02, "y_m": 0.8, "size_x_m": 0.14, "size_y_m": 0.14}],
        openings=[{"kind": "door", "start_m": 20.2 + 0.1 + 2.0, "width_m": 1.0}],  # east side, y 2.0..3.0
    )
    trajectory = standing(1.0, 1.0, 0.0)
    geometry, samples = run(world, trajectory, 10.0)
    true_range, _ = truth_of(geometry, trajectory, samples)
    returned = samples.distance_q2 > 0
    assert not np.any(returned & (true_range < SPEC.range_min_m - 0.01))
    assert np.any(true_range < SPEC.range_min_m)
    assert not np.any(returned & (true_range > SPEC.range_max_m + 0.5))
    assert not np.any(returned & ~np.isfinite(true_range))
    assert np.any(~np.isfinite(true_range))
    assert np.all(samples.quality[~returned] == 0)
    assert np.all((samples.quality[returned] >= 1) & (samples.quality[returned] <= 63))


def test_each_sample_is_cast_from_the_pose_at_its_time() -> None:
    # Driving at 0.25 m/s towards a wall within the near range: holding one pose per revolution
    # would misplace the wall by up to 4.5 cm; per-sample poses leave only the 0.5 mm noise.
    world = room(width=3.0, depth=4.0)
    t = np.linspace(0.0, 4.0, 81)
    x = 1.5 + 0.25 * t
    moving = Trajectory(t, x, 2.0 + 0 * t, 0 * t, 0.25 + 0 * t, 0 * t, 0 * t, 0 * t)
    _, samples = run(world, moving, 4.0)
    forward = (samples.distance_q2 > 0) & ((samples.angle_deg < 2.0) | (samples.angle_deg > 358.0))
    sensor_x = np.interp(samples.time[forward], t, x) + TRANSFORM[0, 3]
    a = np.radians(samples.angle_deg[forward])
    expected = (3.0 - sensor_x) / np.cos(a)
    residual = samples.distance_mm[forward] / 1000.0 - expected
    assert forward.sum() > 50
    assert np.max(np.abs(residual)) < 0.003


def test_revolution_to_laser_scan_conventions() -> None:
    times = np.array([10.0, 10.001, 10.002, 10.003])
    revolution = NativeScanSamples(
        time=times,
        angle_q6=np.array([0, 90 * 64, 180 * 64 + 1, 270 * 64], dtype=np.uint16),
        distance_q2=np.array([4000, 0, 8001, 40], dtype=np.uint16),
        quality=np.array([15, 0, 20, 30], dtype=np.uint8),
        start_flag=np.array([True, False, False, False]),
    )
    scan = revolution_to_laser_scan(revolution, 0.15, 12.0)
    np.testing.assert_allclose(scan.angles, [0.0, -math.pi / 2, math.pi - math.radians(1 / 64), math.pi / 2])
    assert scan.ranges[0] == 1.0 and scan.ranges[2] == pytest.approx(2.00025)
    assert np.isinf(scan.ranges[1]) and np.isinf(scan.ranges[3])  # no return; 10 mm is below range_min
    assert scan.stamp == 10.0
    np.testing.assert_allclose(scan.time_offsets, [0.0, 0.001, 0.002, 0.003], atol=1e-9)
    np.testing.assert_array_equal(scan.intensities, [15, 0, 20, 30])


def test_native_samples_are_quantised() -> None:
    _, samples = run(room(), standing(3.0, 2.0, 0.3), 2.0)
    assert samples.angle_q6.dtype == np.uint16 and samples.distance_q2.dtype == np.uint16
    assert samples.angle_q6.max() < 360 * 64
    scan = revolution_to_laser_scan(split_revolutions(samples)[0], SPEC.range_min_m, SPEC.range_max_m)
    finite = np.isfinite(scan.ranges)
    np.testing.assert_allclose(np.round(scan.ranges[finite] * 4000) / 4000, scan.ranges[finite], atol=1e-12)
    np.testing.assert_allclose(
        np.round(-np.degrees(scan.angles) * 64) % (360 * 64),
        split_revolutions(samples)[0].angle_q6,
        atol=1e-6,
    )
