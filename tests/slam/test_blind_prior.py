"""The blind odometry prior: odometry whose travel is measured (the floor views) is trusted more
only after a scan that left the position poorly held (a corridor's blind stretch); where the scans
hold the position, the wheels' prior stays."""

from __future__ import annotations

import numpy as np
import pytest
from slam_synthetic import corridor_segments, moving_pose, room_segments, synthetic_scan

from roverscan.config.rover import Mount
from roverscan.session.records import Odometry
from roverscan.slam import SlamConfig, run_slam
from roverscan.slam import pipeline as slam_pipeline
from roverscan.slam.floor_odometry import FLOOR_ODOMETRY_SLAM_SETTINGS
from roverscan.slam.pipeline import odometry_information

REVOLUTION_S = 0.18
SPEED = 0.25
START = np.array([-1.2, 0.4, 0.0])
BASE = {"loop_closure": False}


def straight_run(segments: np.ndarray, config: SlamConfig) -> np.ndarray:
    """The SLAM's poses over 7 s of straight driving at 0.25 m/s on exact odometry, and the true
    poses at the scans: (2, N, 3)."""
    truth = moving_pose(START, 0.0, SPEED, 0.0)
    stamps = np.arange(0.0, 7.0, REVOLUTION_S)
    rng = np.random.default_rng(5)
    scans = [synthetic_scan(segments, truth, t, duration=REVOLUTION_S, noise=0.003, rng=rng) for t in stamps]
    odo_times = np.arange(0.0, 7.2, 0.02)
    travel = SPEED * odo_times
    odometry = [
        Odometry(float(t), float(d), 0.0, 0.0, SPEED, 0.0) for t, d in zip(odo_times, travel, strict=True)
    ]
    result = run_slam(scans, odometry, Mount(), config)
    true = truth(result.stamps)
    # The map frame is base_link at the first scan.
    true_in_map = true.copy()
    true_in_map[:, 0] -= true[0, 0]
    true_in_map[:, 1] -= true[0, 1]
    return np.stack([result.poses, true_in_map])


def test_the_blind_sigma_applies_only_where_configured() -> None:
    increment = np.array([0.045, 0.0, 0.0])
    wheels = SlamConfig()
    floor = SlamConfig().model_copy(update=FLOOR_ODOMETRY_SLAM_SETTINGS)
    np.testing.assert_array_equal(
        odometry_information(increment, wheels, True), odometry_information(increment, wheels)
    )
    np.testing.assert_array_equal(
        odometry_information(increment, floor, False), odometry_information(increment, wheels)
    )
    blind = odometry_information(increment, floor, True)
    assert blind[0, 0] == pytest.approx(1.0 / 0.001**2)  # 1 % of 4.5 cm is below the 1 mm floor
    assert blind[2, 2] == odometry_information(increment, wheels)[2, 2]  # the heading is the wheels'


def test_blind_steps_are_told_by_the_scans_degeneracy(monkeypatch: pytest.MonkeyPatch) -> None:
    seen: list[bool] = []

    def recording(increment: np.ndarray, config: SlamConfig, blind: bool = False) -> np.ndarray:
        seen.append(blind)
        return odometry_information(increment, config, blind)

    monkeypatch.setattr(slam_pipeline, "odometry_information", recording)
    config = SlamConfig().model_copy(update={**FLOOR_ODOMETRY_SLAM_SETTINGS, **BASE})
    straight_run(room_segments(), config)
    room = seen[1:]  # the first step follows the first scan, which is not matched
    seen.clear()
    straight_run(corridor_segments(), config)
    corridor = seen[1:]
    assert sum(room) <= 0.1 * len(room)
    assert sum(corridor) >= 0.9 * len(corridor)


def test_in_a_featureless_corridor_the_measured_travel_holds_the_rover() -> None:
    wheels = SlamConfig().model_copy(update={"odometry_scale_calibration": False, **BASE})
    blind_only = SlamConfig().model_copy(update={**FLOOR_ODOMETRY_SLAM_SETTINGS, **BASE})
    errors = {}
    for name, config in (("wheels", wheels), ("blind", blind_only)):
        poses, true = straight_run(corridor_segments(), config)  # the travel measured exactly
        errors[name] = float(np.abs(poses[:, 0] - true[:, 0]).max())
    # Under the wheels' prior the matcher wanders along the axis (~2 cm in 1.75 m); the blind
    # prior holds the measured travel.
    assert errors["blind"] < 0.005 < 0.01 < errors["wheels"], errors
