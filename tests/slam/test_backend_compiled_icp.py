"""The loop search's compiled point-to-line ICP (kernels.loop_icp) against its k-d tree
formulation in loops.Submap.refine: the same refined pose, Hessian, inlier share and rms."""

from __future__ import annotations

import numpy as np
import pytest
from slam_synthetic import room_segments, static_pose, synthetic_scan

from roverscan.slam import kernels
from roverscan.slam.deskew import scan_to_base
from roverscan.slam.loops import LoopSearchSettings, Submap, scan_normals, submap_normals, submap_points
from roverscan.slam.se2 import relative

pytestmark = pytest.mark.skipif(not kernels.AVAILABLE, reason="numba is not installed")


def _returns(pose: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    scan = synthetic_scan(room_segments(), static_pose(pose), 0.0, noise=0.005, rng=rng)
    return scan_to_base(scan, np.zeros(3), 0.15, 12.0).points


def test_compiled_loop_icp_equals_the_tree_formulation_and_finds_the_pose() -> None:
    rng = np.random.default_rng(11)
    frames = np.array([[1.0 + 0.15 * k, 0.5, 0.1 + 0.03 * k] for k in range(5)])
    keyframes = [_returns(f, rng) for f in frames]
    points = submap_points(keyframes, frames, 2)
    normals = submap_normals([scan_normals(p) for p in keyframes], frames, 2)
    submap = Submap(points, LoopSearchSettings(), normals)
    query_pose = np.array([1.4, 0.9, 0.3])
    query = _returns(query_pose, rng)  # a new scan (its own noise) from a pose between the keyframes
    truth = relative(frames[2], query_pose)
    guess = truth + np.array([0.07, -0.05, 0.03])

    compiled = submap.refine(query, guess)
    submap._cells = None  # the k-d tree formulation
    reference = submap.refine(query, guess)

    np.testing.assert_allclose(compiled[0], reference[0], atol=1e-9)
    np.testing.assert_allclose(compiled[1], reference[1], rtol=1e-9, atol=1e-6)
    assert compiled[2] == pytest.approx(reference[2])
    assert compiled[3] == pytest.approx(reference[3], rel=1e-9)
    assert np.hypot(*(compiled[0][:2] - truth[:2])) < 0.01
    assert abs(compiled[0][2] - truth[2]) < 0.005
    assert compiled[2] >= LoopSearchSettings().min_inlier_share  # it would pass the loop check


def test_compiled_loop_icp_reports_no_inliers_far_from_the_submap() -> None:
    rng = np.random.default_rng(12)
    frames = np.array([[1.0, 0.5, 0.1], [1.2, 0.5, 0.1], [1.4, 0.5, 0.1]])
    keyframes = [_returns(f, rng) for f in frames]
    submap = Submap(submap_points(keyframes, frames, 1), LoopSearchSettings())
    far = np.array([40.0, -30.0, 0.0])  # no submap point within the pairing limits
    _, _, share, rms = submap.refine(keyframes[1], far)
    assert share == 0.0
    assert rms == float("inf")


def test_compiled_point_image_gives_the_same_correlative_search(monkeypatch: pytest.MonkeyPatch) -> None:
    rng = np.random.default_rng(13)
    frames = np.array([[1.0 + 0.15 * k, 0.5, 0.1 + 0.03 * k] for k in range(5)])
    keyframes = [_returns(f, rng) for f in frames]
    submap = Submap(submap_points(keyframes, frames, 2), LoopSearchSettings())
    query_pose = np.array([1.4, 0.9, 0.3])
    query = _returns(query_pose, rng)
    truth = relative(frames[2], query_pose)
    guess = truth + np.array([0.45, -0.3, 0.12])  # a drifted guess, inside the ±1 m / ±15° window
    compiled = submap.correlative_search(query, guess)
    monkeypatch.setattr(kernels, "AVAILABLE", False)
    reference = submap.correlative_search(query, guess)
    np.testing.assert_array_equal(compiled[0], reference[0])
    assert compiled[1:] == pytest.approx(reference[1:], rel=1e-6)
    assert np.hypot(*(compiled[0][:2] - truth[:2])) < 0.1  # the peak is the true pose's cell
    assert compiled[2] < compiled[1]  # the runner-up stands below the peak
