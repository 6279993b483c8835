"""Guards against wheel odometry worse than its model: the prior's covariance scaled by κ² from the
innovations, the correlative prediction search, and both in the SLAM on the shared ACES log with
odometry whose turns err far beyond the model."""

from __future__ import annotations

import math

import numpy as np
import pytest
from shared_logs import shared_log
from slam_synthetic import room_segments, static_pose, synthetic_scan
from test_slam_matching import CONFIG, build_map

from roverscan.config.rover import Mount
from roverscan.session.carmen import read_carmen
from roverscan.slam import run_slam
from roverscan.slam.deskew import scan_to_base
from roverscan.slam.evaluation import (
    SICK_LOG_CONFIG,
    OdometryDriftModel,
    consecutive_pairs,
    drifting_odometry,
    relative_pose_errors,
)
from roverscan.slam.pipeline import OdometryNoise, innovation_nis, prediction_search

ACES = shared_log("aces-corrected.log.gz")
GUARDS_OFF = {
    "adaptive_odometry_noise": False,
    "prediction_search_m": None,
    "prediction_search_below": None,
    "robust_odometry_prior": None,
}


def test_innovation_nis_is_the_scan_only_pose_against_the_prediction() -> None:
    omega = np.diag([1 / 0.02**2, 1 / 0.02**2, 1 / 0.01**2])
    scan = np.array([[4e4, 1e3, 0.0], [1e3, 2e4, 0.0], [0.0, 0.0, 5e4]])
    error = np.array([0.01, -0.02, 0.004])  # posterior − prediction
    scan_only = np.linalg.solve(scan, (scan + omega) @ error)  # scan-only pose − prediction
    covariance = np.linalg.inv(omega) + np.linalg.inv(scan)
    expected = scan_only @ np.linalg.solve(covariance, scan_only)
    assert innovation_nis(error, omega, scan) == pytest.approx(expected, rel=1e-9)


def test_innovation_nis_floors_a_degenerate_scan_as_its_eigen_decomposition_does() -> None:
    rng = np.random.default_rng(4)
    for k in range(200):
        a = rng.normal(size=(3, 3))
        scan = a @ a.T * 10.0 ** rng.uniform(-1, 5)
        if k % 2:  # nearly free along one direction: the floor of 1e-6 of the largest applies
            v = np.linalg.eigh(scan)[1]
            scan = v @ np.diag([1e-9, 1.0, 3.0]) @ v.T * 1e4
        b = rng.normal(size=(3, 3))
        omega = b @ b.T
        error = rng.normal(size=3) * 0.02
        values, vectors = np.linalg.eigh(scan)
        inverse = (vectors / np.maximum(values, max(values.max() * 1e-6, 1e-12))) @ vectors.T
        expected = float(error @ (omega + omega @ inverse @ omega) @ error)
        assert innovation_nis(error, omega, scan) == pytest.approx(expected, rel=1e-8)


def test_the_odometry_scale_follows_the_innovations_and_never_drops_below_one() -> None:
    rng = np.random.default_rng(3)
    omega = np.diag([1 / 0.01**2, 1 / 0.01**2, 1 / 0.005**2])
    scan = np.diag([1e12, 1e12, 1e12])  # a scan that pins the pose: the error is the odometry's
    for factor, low, high in ((1.0, 1.0, 1.0), (0.3, 1.0, 1.0), (5.0, 15.0, 40.0)):
        noise = OdometryNoise(window=50, max_scale=400.0, min_scale=2.5)
        for _ in range(200):
            sigma = factor * np.sqrt(1 / np.diag(omega))  # the odometry errs factor × its model
            error = rng.normal(size=3) * sigma
            # The match as made with the scaled prior: the posterior sits at the scan's pose.
            noise.observe(error, omega / noise.scale2, scan)
        assert low <= noise.scale2 <= high, (factor, noise.scale2)


def test_the_prediction_search_finds_a_pose_twenty_degrees_off() -> None:
    truth = np.array([1.0, 0.3, 0.4])
    levels = build_map(room_segments(), truth)
    scan = synthetic_scan(room_segments(), static_pose(truth), 0.0)
    points = scan_to_base(scan, np.zeros(3), 0.15, 12.0).points
    config = CONFIG.model_copy(update={"prediction_search_m": 0.4, "prediction_search_rad": 0.6})
    predicted = truth + np.array([0.15, -0.1, math.radians(20.0)])
    found = prediction_search(levels[-1], points, None, predicted, config)
    # A start within the Gauss-Newton match's reach (its heading found at the predicted position:
    # 2.06° off here, from 20°).
    assert abs(found[2] - truth[2]) < math.radians(3.0)
    assert np.hypot(*(found[:2] - truth[:2])) < 0.15
    # At the truth the search keeps the prediction (nothing reads more).
    np.testing.assert_array_equal(prediction_search(levels[-1], points, None, truth, config), truth)


@pytest.mark.skipif(not ACES.exists(), reason="the shared ACES log is not on this machine")
def test_aces_with_odometry_erring_in_turns_keeps_its_heading() -> None:
    log = read_carmen(ACES)
    scans, reference = log.scans[:250], log.reference[:250]
    stamps = np.array([s.stamp for s in scans])
    turns = OdometryDriftModel(sigma_rotation_per_rad=0.25, turn_scale_error=0.1)
    odometry = drifting_odometry(stamps, reference, turns)
    pairs = consecutive_pairs(len(scans))
    guarded = run_slam(scans, odometry, Mount(), SICK_LOG_CONFIG)
    unguarded = run_slam(scans, odometry, Mount(), SICK_LOG_CONFIG.model_copy(update=GUARDS_OFF))
    _, rotation = relative_pose_errors(guarded.poses, reference, pairs)
    _, rotation_off = relative_pose_errors(unguarded.poses, reference, pairs)
    # Measured: guarded 0.555°, without the guards 1.381° (failed matches in turns on the spot).
    assert math.degrees(rotation.mean()) < 0.8
    assert math.degrees(rotation_off.mean()) > 1.1
    # With odometry that fits its model the guards change nothing.
    plain = drifting_odometry(stamps, reference)
    a = run_slam(scans, plain, Mount(), SICK_LOG_CONFIG).poses
    b = run_slam(scans, plain, Mount(), SICK_LOG_CONFIG.model_copy(update=GUARDS_OFF)).poses
    np.testing.assert_array_equal(a, b)
