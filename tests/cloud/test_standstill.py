"""A standing rover's repeated sweeps combined per beam direction; a moving rover's kept apart."""

from __future__ import annotations

import math

import numpy as np

from roverscan.cloud.build import build_cloud
from roverscan.cloud.standstill import StandstillParams, standstill_runs
from roverscan.config.rover import RoverConfig
from roverscan.session.records import LaserScan, RoverStreams

ROVER = RoverConfig()  # horizontal lidar 0.02 m ahead of base_link, 0.245 m up
WALL_X = 6.0  # a wall 6 m ahead of the horizontal lidar: range noise 6 cm (1 %)
REVOLUTIONS = 200
PERIOD = 1.0 / 5.5


def wall_scans(seed: int, intruder: bool = False) -> list[LaserScan]:
    """Revolutions of the horizontal lidar at angles that differ each time, all on the wall
    x = WALL_X (lidar frame) within ±30°; with ``intruder``, in 10 % of them something stands 2 m
    ahead within ±2° (a rover passing through the beam)."""
    rng = np.random.default_rng(seed)
    scans = []
    for k in range(REVOLUTIONS):
        angles = np.radians(np.sort(rng.uniform(-30.0, 30.0, 60)))
        true = WALL_X / np.cos(angles)
        if intruder and k % 10 == 0:
            true = np.where(np.abs(angles) < np.radians(2.0), 2.0, true)
        ranges = true + ROVER.horizontal_lidar.spec.range_sigma(true) * rng.standard_normal(len(true))
        offsets = (angles - angles[0]) / (2 * math.pi) * PERIOD
        scans.append(LaserScan(k * PERIOD, angles, ranges, np.zeros(len(angles)), offsets))
    return scans


def standing(times: np.ndarray) -> np.ndarray:
    return np.zeros((len(times), 3))


def moving(times: np.ndarray) -> np.ndarray:
    """Drives sideways along the wall (+y) at 0.3 m/s: each revolution 5.5 cm further."""
    return np.column_stack((np.zeros_like(times), 0.3 * times, np.full_like(times, 0.0)))


def wall_rms(x: np.ndarray) -> float:
    return float(np.sqrt(np.mean((x - (WALL_X + 0.02)) ** 2)))


def test_standstill_sweeps_are_combined_with_their_reduced_noise() -> None:
    streams = RoverStreams("r1", horizontal_scans=wall_scans(3))
    raw = build_cloud(streams, ROVER, standing, voxel_m=0.0, best_of_cell_m=0.0, standstill=None)
    cloud = build_cloud(streams, ROVER, standing, voxel_m=0.0, best_of_cell_m=0.0)
    samples = REVOLUTIONS * 60
    assert len(raw) == samples and wall_rms(raw.points[:, 0]) > 0.05
    # One point per 0.25° bin over 60°: 240, each standing for ~50 samples.
    assert 200 <= len(cloud) <= 241
    assert cloud.sample_counts.sum() >= 0.99 * samples
    assert wall_rms(cloud.points[:, 0]) < 0.015
    # The recorded σ is the datasheet's at that range over √n (~6 cm / 7 ≈ 9 mm), no smaller than
    # the datasheet's σ at the near limit (1.5 cm), not 6 cm.
    assert cloud.range_sigma_m is not None and cloud.stamps is not None
    np.testing.assert_allclose(cloud.range_sigma_m, 0.015)
    # Over ten revolutions (2–3 samples a bin) the σ / √n is above that floor.
    short = RoverStreams("r1", horizontal_scans=wall_scans(3)[:10])
    few = build_cloud(short, ROVER, standing, voxel_m=0.0, best_of_cell_m=0.0)
    assert few.range_sigma_m is not None
    ranges = np.hypot(few.points[:, 0] - 0.02, few.points[:, 1])
    expected = np.maximum(0.01 * ranges / np.sqrt(few.sample_counts), 0.015)
    np.testing.assert_allclose(few.range_sigma_m, expected, rtol=0.05)
    assert (few.sample_counts > 1).mean() > 0.5 and few.range_sigma_m.min() < 0.04
    # Combined points keep the mean time of their samples, inside the standstill.
    assert 0.0 < cloud.stamps.min() and cloud.stamps.max() < REVOLUTIONS * PERIOD


def test_a_return_from_something_else_in_the_beam_is_dropped_not_averaged() -> None:
    streams = RoverStreams("r1", horizontal_scans=wall_scans(4, intruder=True))
    cloud = build_cloud(streams, ROVER, standing, voxel_m=0.0, best_of_cell_m=0.0)
    ahead = np.abs(cloud.points[:, 1]) < 0.1
    assert ahead.any()
    # A mean with 10 % of samples at 2 m would sit ~40 cm before the wall.
    assert np.abs(cloud.points[ahead, 0] - (WALL_X + 0.02)).max() < 0.03


def test_a_moving_rover_keeps_every_sample() -> None:
    streams = RoverStreams("r1", horizontal_scans=wall_scans(5))
    cloud = build_cloud(streams, ROVER, moving, voxel_m=0.0, best_of_cell_m=0.0)
    assert len(cloud) == REVOLUTIONS * 60
    assert (cloud.sample_counts == 1).all()
    assert cloud.range_sigma_m is not None
    ranges = np.hypot(cloud.points[:, 0] - 0.02, cloud.points[:, 1] - 0.3 * cloud.stamps)
    np.testing.assert_allclose(cloud.range_sigma_m, 0.01 * ranges, rtol=0.2)


def test_runs_are_the_still_stretches_of_at_least_min_scans() -> None:
    # 10 scans of 5 samples: still for scans 0-3, driving in 4-6, still in 7-8 (too short), the
    # pose jittering by 2 mm / 0.05° while still.
    rng = np.random.default_rng(0)
    scan_of = np.repeat(np.arange(10), 5)
    x = np.where(
        scan_of < 4, 0.0, np.where(scan_of < 7, 0.1 * (scan_of - 3) + 0.02 * np.tile(np.arange(5), 10), 1.0)
    )
    poses = np.column_stack([x, np.zeros(50), np.zeros(50)])
    poses[:, :2] += rng.uniform(-0.002, 0.002, (50, 2))
    poses[:, 2] += np.radians(rng.uniform(-0.05, 0.05, 50))
    poses[scan_of == 9] = np.nan  # no pose: not still
    runs = standstill_runs(scan_of, poses, 10, StandstillParams())
    assert runs.tolist() == [0, 0, 0, 0, -1, -1, -1, -1, -1, -1]
    # A slow creep of 4 cm over the ten scans stays in no 1 cm box for more than three of them.
    creep = np.column_stack([np.linspace(0, 0.04, 50), np.zeros(50), np.zeros(50)])
    crept = standstill_runs(scan_of, creep, 10, StandstillParams())
    assert np.bincount(crept[crept >= 0]).max() <= 3


def test_a_near_surface_keeps_the_near_sigma() -> None:
    # A wall 1 m ahead (σ 0.5 mm): the combined samples stay at the datasheet's near σ.
    rng = np.random.default_rng(6)
    scans = []
    for k in range(20):
        angles = np.radians(np.sort(rng.uniform(-20.0, 20.0, 40)))
        ranges = 1.0 / np.cos(angles) + 0.0005 * rng.standard_normal(40)
        offsets = (angles - angles[0]) / (2 * math.pi) * PERIOD
        scans.append(LaserScan(k * PERIOD, angles, ranges, np.zeros(40), offsets))
    cloud = build_cloud(
        RoverStreams("r1", horizontal_scans=scans), ROVER, standing, voxel_m=0.0, best_of_cell_m=0.0
    )
    assert len(cloud) < 200 and cloud.range_sigma_m is not None
    np.testing.assert_allclose(cloud.range_sigma_m, 0.0005)
    assert np.abs(cloud.points[:, 0] - 1.02).max() < 0.002
