"""Range-weighted loop ICP: with returns whose noise grows with range (the RPLidar: 1 % of range
beyond 1.5 m), weighing each return 1/(1 + (r/2 m)²) places the loop closer to the truth than
counting every return alike, and the loop's information is that of the weighted returns."""

from __future__ import annotations

import numpy as np
from slam_synthetic import box, static_pose, synthetic_scan

from roverscan.slam.loops import LoopSearchSettings, Submap, match_loop, scan_normals
from roverscan.slam.se2 import relative


def hall_segments() -> np.ndarray:
    """A 12 m × 7 m hall with two pillars near the rover's path: returns from 0.5 m to ~9 m."""
    segments = box(-3.0, -3.5, 9.0, 3.5)
    segments += box(0.8, 0.9, 1.2, 1.3)
    segments += box(-0.6, -1.6, -0.2, -1.2)
    return np.array(segments, dtype=np.float64)


def noisy_points(pose: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """base_link returns of one revolution at ``pose``, range noise σ = max(0.5 mm, 1 % of range)."""
    scan = synthetic_scan(hall_segments(), static_pose(pose), 0.0, samples=360)
    ok = np.isfinite(scan.ranges)
    r, a = scan.ranges[ok], scan.angles[ok]
    r = r + rng.normal(size=len(r)) * np.maximum(0.0005, 0.01 * r)
    return np.stack([r * np.cos(a), r * np.sin(a)], axis=-1)


def loop_errors(range_weight_m: float | None, trials: int) -> np.ndarray:
    """Translation errors (m) of ``trials`` loops of a scan against a one-scan submap."""
    # Far returns 5–9 cm off their walls: the inlier check is loosened, the weighting is the test.
    settings = LoopSearchSettings(range_weight_m=range_weight_m, min_inlier_share=0.3)
    candidate = np.zeros(3)
    errors = []
    for trial in range(trials):
        rng = np.random.default_rng(100 + trial)
        query = np.array([0.4 + 0.05 * trial, -0.3, 0.1])
        submap_scan = noisy_points(candidate, rng)
        submap = Submap(submap_scan, settings, scan_normals(submap_scan))
        true_z = relative(candidate, query)
        match = match_loop(submap, noisy_points(query, rng), true_z + np.array([0.05, -0.04, 0.02]))
        assert match is not None
        errors.append(float(np.hypot(*(match.z[:2] - true_z[:2]))))
    return np.array(errors)


def test_range_weights_place_loops_closer_to_the_truth() -> None:
    weighted = loop_errors(2.0, trials=20)
    unweighted = loop_errors(None, trials=20)
    assert weighted.mean() < 0.9 * unweighted.mean()
    assert weighted.mean() < 0.008


def test_the_weighted_loop_information_is_that_of_the_weighted_returns() -> None:
    rng = np.random.default_rng(7)
    points = noisy_points(np.zeros(3), rng)
    query_points = noisy_points(np.array([0.3, 0.2, 0.05]), rng)
    guess = np.array([0.3, 0.2, 0.05])
    information = {}
    for weight_m in (None, 2.0):
        settings = LoopSearchSettings(range_weight_m=weight_m, effective_returns=1e6, min_inlier_share=0.3)
        match = match_loop(Submap(points, settings, scan_normals(points)), query_points, guess)
        assert match is not None
        information[weight_m] = match.information
    # With effective_returns above the return count the information is the (weighted) Hessian
    # itself / σ²: far returns weigh less, so it is smaller than the unweighted one.
    assert np.all(np.linalg.eigvalsh(information[2.0]) > 0)
    assert np.trace(information[2.0]) < 0.8 * np.trace(information[None])
