"""The loop search's compiled loops (slam/loop_kernels.py) against their numpy / scipy
formulation: the same scan normals, the same unclosed paths."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from roverscan.slam import loop_kernels, loops

pytestmark = pytest.mark.skipif(not loop_kernels.AVAILABLE, reason="numba is not installed")


def test_compiled_scan_normals_equal_the_numpy_ones(monkeypatch: pytest.MonkeyPatch) -> None:
    rng = np.random.default_rng(2)
    # A room's corner seen by a 180-beam scan, with noise, a gap and a lone far return.
    angles = np.radians(np.linspace(-90, 90, 180))
    ranges = np.where(np.abs(angles) < 0.6, 3.0 / np.cos(angles), 2.0 / np.abs(np.sin(angles)))
    ranges = np.minimum(ranges, 12.0) + rng.normal(scale=0.005, size=len(angles))
    points = np.stack([ranges * np.cos(angles), ranges * np.sin(angles)], axis=-1)
    points = np.delete(points, np.arange(60, 70), axis=0)
    points[100] = [20.0, 0.0]
    compiled = loops.scan_normals(points)
    monkeypatch.setattr(loop_kernels, "AVAILABLE", False)
    reference = loops.scan_normals(points)
    np.testing.assert_array_equal(np.isnan(compiled), np.isnan(reference))
    assert np.isnan(reference[100]).all()  # the lone return has no close neighbours
    finite = np.isfinite(reference[:, 0])
    assert finite.sum() > 150
    np.testing.assert_allclose(compiled[finite], reference[finite], atol=1e-9)


def test_compiled_unclosed_path_equals_scipys_dijkstra() -> None:
    rng = np.random.default_rng(5)
    count = 300
    steps = rng.uniform(0.0, 0.5, size=count - 1)
    steps[::17] = 0.0  # standing keyframes (the back end floors them at 1e-6 m)
    steps = np.maximum(steps, 1e-6)
    first = rng.integers(0, count - 25, size=12)
    second = np.minimum(first + rng.integers(20, 200, size=12), count - 1)
    for node in (count - 1, 150):
        compiled = loop_kernels.unclosed_path(steps, first.astype(np.int64), second.astype(np.int64), node)
        chain = np.arange(count - 1)
        rows = np.concatenate([chain, first])
        cols = np.concatenate([chain + 1, second])
        weights = np.concatenate([steps, np.full(len(first), 1e-6)])
        graph = coo_matrix((weights, (rows, cols)), shape=(count, count)).tocsr()
        reference = dijkstra(graph, directed=False, indices=node)
        np.testing.assert_allclose(compiled, reference, rtol=1e-12, atol=1e-12)
        assert compiled.max() > 5.0  # the far end of the chain is metres away


def test_compiled_likelihood_field_equals_the_distance_transform_one(monkeypatch: pytest.MonkeyPatch) -> None:
    """loop_kernels.gaussian_field (one cell's field laid at every return's cell, the largest kept):
    the field of cv2's distance transform bit for bit wherever that is above 1e-7 (within 6σ of a
    return), at most ~1e-8 elsewhere, on the same grid with the same origin — fine and coarse."""
    rng = np.random.default_rng(5)
    angles = rng.uniform(-np.pi, np.pi, 400)
    ranges = rng.uniform(0.5, 6.0, 400)
    points = np.stack([ranges * np.cos(angles), ranges * np.sin(angles)], axis=-1)
    for res, sigma in ((0.1, 0.1), (0.3, 0.3)):
        monkeypatch.setattr(loop_kernels, "AVAILABLE", True)
        field, origin = loops._likelihood_field(points, res, sigma, 1.5)
        monkeypatch.setattr(loop_kernels, "AVAILABLE", False)
        reference, reference_origin = loops._likelihood_field(points, res, sigma, 1.5)
        np.testing.assert_array_equal(origin, reference_origin)
        assert field.shape == reference.shape and field.dtype == np.float32
        near = reference > 1e-7
        np.testing.assert_array_equal(field[near], reference[near])
        assert np.abs(field - reference).max() < 1e-7
        assert near.mean() > 0.2 and (~near).mean() > 0.1  # both kinds of cells are there


def test_compiled_rotation_peaks_equal_one_rotation_at_a_time() -> None:
    """kernels.correlation_peaks (every rotation's scores and peak in one call) and the best of them
    with its runner-up (loops._compiled_peaks): the same pose, score and runner-up as
    kernels.cell_correlation, loops._rotation_peak (cv2.minMaxLoc's first maximum) and
    loops._best_and_runner_up rotation by rotation, also on a field where every score ties at 0."""
    from roverscan.slam import kernels

    rng = np.random.default_rng(3)
    angles = np.radians(np.linspace(-90, 90, 181))
    ranges = np.minimum(
        np.where(np.abs(angles) < 0.7, 4.0 / np.cos(angles), 2.5 / np.maximum(np.abs(np.sin(angles)), 1e-3)),
        10.0,
    )
    scan = np.stack([ranges * np.cos(angles), ranges * np.sin(angles)], axis=-1)
    field, origin = loops._likelihood_field(scan + rng.normal(scale=0.01, size=scan.shape), 0.1, 0.1, 1.5)
    origin_xy = (float(origin[0]), float(origin[1]))
    guess = np.array([0.13, -0.21, 0.04])
    for grid in (field, np.zeros_like(field)):
        for half, steps, exclusion in ((6, 2, 3), (20, 7, 3), (0, 0, 1)):
            pose, score, runner_up = loops._compiled_peaks(
                scan, guess, 0.035, steps, grid, origin_xy, 0.1, half, exclusion, 0.3
            )
            peaks = []
            for k in range(-steps, steps + 1):
                yaw = guess[2] + k * 0.035
                scores = kernels.cell_correlation(scan, 0.13, -0.21, yaw, grid, *origin_xy, 0.1, half)
                peaks.append(loops._rotation_peak(scores, guess, yaw, 0.1, half, exclusion))
            ref_pose, ref_score, ref_runner_up = loops._best_and_runner_up(peaks, 0.3)
            assert score == ref_score and runner_up == ref_runner_up
            np.testing.assert_array_equal(pose, ref_pose)
    assert loops._compiled_peaks(scan, guess, 0.035, 7, field, origin_xy, 0.1, 20, 3, 0.3)[1] > 0.5


def test_compiled_nearest_neighbours_equal_the_k_d_tree_ones() -> None:
    """loop_kernels.nearest_k (the normals a keyframe's scan left undefined) finds the same k
    nearest points, nearest first, as scipy's k-d tree: clustered and sparse points, queries far
    from the rest, fewer points than cells, k equal to the number of points."""
    from scipy.spatial import cKDTree

    rng = np.random.default_rng(11)
    for trial in range(60):
        count = int(rng.integers(6, 1500))
        points = rng.normal(0.0, rng.uniform(0.3, 15.0), (count, 2))
        points[: count // 3] *= 0.05  # a dense cluster among sparse returns
        at = rng.choice(count, size=min(count, int(rng.integers(1, 250))), replace=False).astype(np.intp)
        k = 6 if trial % 10 else count if count <= 8 else 6
        _, expected = cKDTree(points).query(points[at], k=k)
        found = loop_kernels.nearest_k(points, at, k, 0.5)
        np.testing.assert_array_equal(found, np.asarray(expected).reshape(len(at), k))


def test_submap_normals_of_undefined_returns_equal_the_k_d_tree_ones(monkeypatch: pytest.MonkeyPatch) -> None:
    """A submap's returns without a scan normal take theirs from their 6 nearest submap points:
    the same normals through the compiled search as through a k-d tree."""
    rng = np.random.default_rng(12)
    points = rng.uniform(-10.0, 10.0, (900, 2))
    given = np.tile([0.0, 1.0], (900, 1))
    given[rng.choice(900, 200, replace=False)] = np.nan
    compiled = loops.Submap(points, loops.LoopSearchSettings(), given).normals
    monkeypatch.setattr(loop_kernels, "AVAILABLE", False)
    reference = loops.Submap(points, loops.LoopSearchSettings(), given).normals
    np.testing.assert_array_equal(compiled, reference)
    assert np.isfinite(compiled).all()


def test_compiled_submap_returns_cell_index_and_peaks_equal_the_numpy_ones(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """A submap's returns and normals moved into the centre keyframe's frame, the ICP's cell index
    of its points, and the best correlative peak with its runner-up: compiled the same numbers as
    the numpy formulation."""
    rng = np.random.default_rng(13)
    poses = np.column_stack([rng.uniform(-5, 5, 7), rng.uniform(-5, 5, 7), rng.uniform(-3, 3, 7)])
    points = [rng.uniform(-12.0, 12.0, (int(rng.integers(20, 200)), 2)) for _ in range(7)]
    normals = [loops.scan_normals(p) for p in points]
    moved, rotated = loops.submap_points_and_normals(points, normals, poses, 3)
    np.testing.assert_array_equal(moved, loops.submap_points(points, poses, 3))
    np.testing.assert_array_equal(rotated, loops.submap_normals(normals, poses, 3))
    compiled_index = loops._cell_index(moved, 0.15)
    field_points = moved[:400]
    settings = loops.LoopSearchSettings()
    submap = loops.Submap(field_points, settings)
    scan = field_points[::3] + rng.normal(scale=0.01, size=(len(field_points[::3]), 2))
    guess = np.array([0.08, -0.05, 0.0])
    compiled_fine = submap.correlative_search(scan, guess, (0.3, 0.1))
    compiled_coarse = submap.coarse_search(scan, guess, 2.0, 0.2)
    monkeypatch.setattr(loop_kernels, "AVAILABLE", False)
    reference_index = loops._cell_index(moved, 0.15)
    for a, b in zip(compiled_index, reference_index, strict=True):
        np.testing.assert_array_equal(np.asarray(a), np.asarray(b))
    from roverscan.slam import kernels

    monkeypatch.setattr(kernels, "AVAILABLE", False)
    for compiled, reference in (
        (compiled_fine, submap.correlative_search(scan, guess, (0.3, 0.1))),
        (compiled_coarse, submap.coarse_search(scan, guess, 2.0, 0.2)),
    ):
        np.testing.assert_allclose(compiled[0], reference[0], atol=1e-12)
        assert compiled[1] == pytest.approx(reference[1], rel=1e-5)
        assert compiled[2] == pytest.approx(reference[2], rel=1e-5)
    assert compiled_fine[1] > 0.5
