"""The compiled scan-matching and map-update loops (slam/kernels.py) against the numpy formulation
of the same equations: the same map, the same matched pose and Hessian."""

from __future__ import annotations

import numpy as np
import pytest
from slam_synthetic import room_segments, static_pose, synthetic_scan
from test_slam_matching import build_map

from roverscan.slam import kernels
from roverscan.slam.config import SlamConfig
from roverscan.slam.deskew import scan_to_base, sensor_position
from roverscan.slam.grid import LogOddsGrid
from roverscan.slam.matcher import match_scan, translation_constraint
from roverscan.slam.pipeline import fan_outline, new_map_levels, update_map
from roverscan.slam.se2 import transform_points

pytestmark = pytest.mark.skipif(not kernels.AVAILABLE, reason="numba is not installed")


def test_compiled_map_update_and_matching_equal_the_numpy_ones(monkeypatch: pytest.MonkeyPatch) -> None:
    truth = np.array([1.0, 0.5, 0.1])
    compiled_levels = build_map(room_segments(), truth)
    monkeypatch.setattr(kernels, "AVAILABLE", False)
    numpy_levels = build_map(room_segments(), truth)
    for compiled, reference in zip(compiled_levels, numpy_levels, strict=True):
        np.testing.assert_allclose(compiled.log_odds, reference.log_odds, atol=1e-5)
        np.testing.assert_allclose(compiled.probability, reference.probability, atol=1e-6)
        assert np.abs(compiled.log_odds).max() > 1.0  # the map holds walls and free space

    scan = synthetic_scan(room_segments(), static_pose(truth), 0.0, noise=0.003, rng=np.random.default_rng(1))
    points = scan_to_base(scan, np.zeros(3), 0.15, 12.0).points
    start = truth + np.array([0.12, -0.08, 0.05])
    prior_information = np.diag([400.0, 400.0, 1000.0])
    arguments = (points, start, start, prior_information, 0.3, 4, 8, 1e-5, 1e-5, 0.3, 0.3)
    reference = match_scan(numpy_levels, *arguments)
    monkeypatch.setattr(kernels, "AVAILABLE", True)
    compiled_result = match_scan(compiled_levels, *arguments)
    np.testing.assert_allclose(compiled_result.pose, reference.pose, atol=1e-6)
    np.testing.assert_allclose(compiled_result.scan_hessian, reference.scan_hessian, rtol=1e-4, atol=1e-3)
    assert np.hypot(*(compiled_result.pose[:2] - truth[:2])) < 0.02


def test_compiled_scan_to_base_equals_the_numpy_one(monkeypatch: pytest.MonkeyPatch) -> None:
    rng = np.random.default_rng(3)
    mount = np.array([0.12, -0.03, 0.2])
    for count in (361, 360, 361):  # the beam directions kept, made again, and for a new count
        scan = synthetic_scan(room_segments(), static_pose(np.zeros(3)), 0.0, noise=0.003, rng=rng)
        angles = np.linspace(-np.pi / 2, np.pi / 2, count)
        ranges = rng.uniform(0.0, 14.0, count)
        ranges[::17] = np.nan
        ranges[5::19] = np.inf
        ranges[7::23] = -1.0
        scan.angles, scan.ranges = angles, ranges
        scan.intensities = scan.time_offsets = np.zeros(count)
        compiled = scan_to_base(scan, mount, 0.3, 11.0)
        monkeypatch.setattr(kernels, "AVAILABLE", False)
        reference = scan_to_base(scan, mount, 0.3, 11.0)
        monkeypatch.setattr(kernels, "AVAILABLE", True)
        assert 0 < len(reference.beam_order) < count
        np.testing.assert_array_equal(compiled.beam_order, reference.beam_order)
        np.testing.assert_array_equal(compiled.points, reference.points)
        assert compiled.sample_count == reference.sample_count == count


def test_map_update_of_all_levels_at_once_equals_level_by_level() -> None:
    config = SlamConfig()
    scan = synthetic_scan(
        room_segments(), static_pose(np.zeros(3)), 0.0, noise=0.003, rng=np.random.default_rng(4)
    )
    returns = scan_to_base(scan, np.zeros(3), 0.15, 12.0)
    mount = np.array([0.1, 0.0, 0.0])
    fused = new_map_levels(config, (0.0, 0.0))
    separate = new_map_levels(config, (0.0, 0.0))
    for pose in (np.array([0.2, 0.1, 0.05]), np.array([3.5, -2.0, 1.0]), np.array([-9.0, 7.0, -2.5])):
        update_map(fused, pose, returns.points, returns.beam_order, returns.sample_count, mount)
        endpoints = transform_points(pose, returns.points)
        sensor = sensor_position(pose, mount)
        for grid in separate:
            outline = fan_outline(
                sensor, endpoints, returns.beam_order, returns.sample_count, grid.resolution
            )
            grid.update(sensor, endpoints, outline)
    for a, b in zip(fused, separate, strict=True):
        np.testing.assert_array_equal(a.origin, b.origin)  # both grew to the far poses
        np.testing.assert_array_equal(a.log_odds, b.log_odds)
        np.testing.assert_array_equal(a.probability, b.probability)
        assert np.abs(a.log_odds).max() > 1.0


def test_the_reused_fan_mask_is_left_zero_and_gives_the_maps_of_fresh_masks(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """Each grid draws its fans into one buffer the compiled cell update leaves zero: the maps of
    fans drawn one after the other (overlapping, different windows) are those of a fresh zeroed
    mask per fan."""
    config = SlamConfig()
    scan = synthetic_scan(
        room_segments(), static_pose(np.zeros(3)), 0.0, noise=0.003, rng=np.random.default_rng(6)
    )
    returns = scan_to_base(scan, np.zeros(3), 0.15, 12.0)
    mount = np.array([0.1, 0.0, 0.0])
    poses = [np.array([0.2, 0.1, 0.05]), np.array([1.5, -0.5, 1.2]), np.array([-3.0, 2.0, -2.5])]
    reused = new_map_levels(config, (0.0, 0.0))
    for pose in poses:
        update_map(reused, pose, returns.points, returns.beam_order, returns.sample_count, mount)
        for grid in reused:
            assert len(grid._mask_buffer) > 0
            assert not grid._mask_buffer.any()  # every word zero again, hit cells' marks too

    def fresh(self: LogOddsGrid, rows: int, columns: int) -> np.ndarray:
        return kernels.fan_mask(rows, columns)

    monkeypatch.setattr(LogOddsGrid, "_fan_mask", fresh)
    separate = new_map_levels(config, (0.0, 0.0))
    for pose in poses:
        update_map(separate, pose, returns.points, returns.beam_order, returns.sample_count, mount)
    for a, b in zip(reused, separate, strict=True):
        np.testing.assert_array_equal(a.log_odds, b.log_odds)
        np.testing.assert_array_equal(a.probability, b.probability)
        assert np.abs(a.log_odds).max() > 1.0


def test_translation_constraint_equals_the_eigenvalues_of_the_schur_complement() -> None:
    rng = np.random.default_rng(5)
    for scale in (1e-3, 1.0, 1e4):
        for _ in range(20):
            root = rng.normal(size=(3, 3)) * scale
            hessian = root @ root.T
            schur = hessian[:2, :2] - np.outer(hessian[:2, 2], hessian[:2, 2]) / hessian[2, 2]
            expected = np.linalg.eigvalsh(schur)
            smallest, ratio = translation_constraint(hessian)
            assert smallest == pytest.approx(max(expected[0], 0.0), rel=1e-9, abs=1e-12 * expected[1])
            assert ratio == pytest.approx(max(expected[0], 0.0) / expected[1], rel=1e-9, abs=1e-12)
    corridor = np.diag([0.0, 50.0, 0.0])  # nothing along x, nothing on the heading
    assert translation_constraint(corridor) == (0.0, 0.0)
    assert translation_constraint(np.zeros((3, 3))) == (0.0, 0.0)


def test_deferred_probabilities_give_the_same_map_as_kept_ones() -> None:
    """A rebuilt map's update (probabilities computed once at the end) and the front end's (kept in
    step cell by cell) write the same log-odds; the probabilities agree to float32 rounding. The
    fans' windows here are 0–7 cells wider than a multiple of 8 (the mask's padding)."""
    config = SlamConfig()
    scan = synthetic_scan(
        room_segments(), static_pose(np.zeros(3)), 0.0, noise=0.003, rng=np.random.default_rng(5)
    )
    returns = scan_to_base(scan, np.zeros(3), 0.15, 12.0)
    kept = new_map_levels(config, (0.0, 0.0))
    deferred = new_map_levels(config, (0.0, 0.0))
    for grid in deferred:
        grid.defer_probability()
    poses = [np.array([0.01 * k, -0.02 * k, 0.3 * k]) for k in range(9)]
    for pose in poses:
        for levels in (kept, deferred):
            update_map(levels, pose, returns.points, returns.beam_order, returns.sample_count, np.zeros(3))
    for grid in deferred:
        grid.refresh_probability()
    for a, b in zip(kept, deferred, strict=True):
        np.testing.assert_array_equal(a.log_odds, b.log_odds)
        np.testing.assert_allclose(a.probability, b.probability, atol=2e-6)
        assert (a.log_odds < 0).sum() > 200 and (a.log_odds > 2.0).sum() > 20


def test_a_pooled_level_holds_the_largest_of_the_fine_cells_it_covers(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """A rebuilt map's coarse levels are pooled from the finest (grid.LogOddsGrid.pooled_from):
    each cell the largest log-odds of its 2 × 2 fine cells, its probability 1 / (1 + e^−l) of
    that, on the fine lattice; compiled and numpy the same; the walls where a drawn level has them."""
    config = SlamConfig()
    scan = synthetic_scan(
        room_segments(), static_pose(np.zeros(3)), 0.0, noise=0.003, rng=np.random.default_rng(6)
    )
    returns = scan_to_base(scan, np.zeros(3), 0.15, 12.0)
    levels = new_map_levels(config, (0.0, 0.0))
    for pose in (np.array([0.1, 0.0, 0.2]), np.array([1.2, 0.4, -0.5])):
        update_map(levels, pose, returns.points, returns.beam_order, returns.sample_count, np.zeros(3))
    grid = levels[0]
    grid.log_odds = grid.log_odds[:-1, :-3].copy()  # odd sizes: the last coarse row and column half off
    grid.probability = np.full_like(grid.log_odds, 0.5)
    grid.refresh_probability()
    coarse = LogOddsGrid.pooled_from(grid, margin_cells=4)
    monkeypatch.setattr(kernels, "AVAILABLE", False)
    reference = LogOddsGrid.pooled_from(grid, margin_cells=4)
    monkeypatch.setattr(kernels, "AVAILABLE", True)
    np.testing.assert_array_equal(coarse.log_odds, reference.log_odds)
    np.testing.assert_array_equal(coarse.probability, reference.probability)
    assert coarse.resolution == 2 * grid.resolution
    np.testing.assert_allclose(coarse.origin, grid.origin - 4 * coarse.resolution)
    rows, cols = grid.log_odds.shape
    for r, c in ((100, 120), (rows // 2, cols // 2), (rows - 1, cols - 1), (37, 211)):
        block = grid.log_odds[r - r % 2 : r - r % 2 + 2, c - c % 2 : c - c % 2 + 2]
        expected = block.max() if block.size == 4 else max(block.max(), 0.0)
        assert coarse.log_odds[4 + r // 2, 4 + c // 2] == expected
    exact = 1.0 / (1.0 + np.exp(-coarse.log_odds.astype(np.float64)))
    np.testing.assert_allclose(coarse.probability, exact, atol=1e-7)
    # Every wall cell of the level drawn at that resolution is a wall of the pooled one.
    drawn = levels[1]
    walls = np.argwhere(drawn.log_odds > 2.0)
    assert len(walls) > 20
    centres = drawn.origin + (walls[:, ::-1] + 0.5) * drawn.resolution
    cells = np.floor((centres - coarse.origin) / coarse.resolution).astype(int)
    assert (coarse.log_odds[cells[:, 1], cells[:, 0]] > 2.0).mean() > 0.9


def test_all_levels_fans_at_once_equal_each_level_alone() -> None:
    """LogOddsGrid.update_fans (every level's polygon from one compiled call) writes the same map
    as each level's update with its own fan outline (pipeline.fan_outline at the level's
    resolution), also where the grids grow."""
    config = SlamConfig()
    scan = synthetic_scan(
        room_segments(), static_pose(np.zeros(3)), 0.0, noise=0.003, rng=np.random.default_rng(7)
    )
    returns = scan_to_base(scan, np.zeros(3), 0.15, 12.0)
    together = new_map_levels(config, (0.0, 0.0))
    alone = new_map_levels(config, (0.0, 0.0))
    mount = np.array([0.1, 0.05, 0.1])
    for pose in (np.array([0.2, 0.1, 0.05]), np.array([6.5, -4.0, 2.0]), np.array([-12.0, 9.0, -2.5])):
        endpoints = transform_points(pose, returns.points)
        sensor = sensor_position(pose, mount)
        lower, upper = kernels.box_around(endpoints, sensor)
        LogOddsGrid.update_fans(
            together, sensor, endpoints, returns.beam_order, returns.sample_count, lower, upper
        )
        for grid in alone:
            outline = fan_outline(
                sensor, endpoints, returns.beam_order, returns.sample_count, grid.resolution
            )
            grid.update(sensor, endpoints, outline)
    for a, b in zip(together, alone, strict=True):
        np.testing.assert_array_equal(a.origin, b.origin)
        np.testing.assert_array_equal(a.log_odds, b.log_odds)
        np.testing.assert_array_equal(a.probability, b.probability)
        assert (a.log_odds > 2.0).sum() > 20


def test_compiled_fan_endpoints_and_probabilities_equal_the_numpy_ones(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    """kernels.fan_endpoints moves the returns as se2.transform_points does and boxes them with the
    sensor as kernels.box_around; a refreshed grid's probabilities (compiled gather, numpy's
    exponential) are the numpy formulation's bit for bit; a grid grown while still empty is the
    grid grown by copying its unknown cells."""
    rng = np.random.default_rng(8)
    points = rng.uniform(-20.0, 20.0, (181, 2))
    for pose in (np.array([0.3, -1.2, 0.7]), np.array([-15.0, 4.0, -2.9]), np.array([0.0, 0.0, np.pi])):
        sensor = np.array([pose[0] + 0.1, pose[1] - 0.05])
        moved, lower, upper = kernels.fan_endpoints(
            pose[0], pose[1], float(np.cos(pose[2])), float(np.sin(pose[2])), points, sensor[0], sensor[1]
        )
        np.testing.assert_array_equal(moved, transform_points(pose, points))
        expected_lower, expected_upper = kernels.box_around(transform_points(pose, points), sensor)
        np.testing.assert_array_equal(lower, expected_lower)
        np.testing.assert_array_equal(upper, expected_upper)

    config = SlamConfig()
    scan = synthetic_scan(
        room_segments(), static_pose(np.zeros(3)), 0.0, noise=0.003, rng=np.random.default_rng(9)
    )
    returns = scan_to_base(scan, np.zeros(3), 0.15, 12.0)
    levels = new_map_levels(config, (0.0, 0.0))
    for grid in levels:
        grid.defer_probability()
    for pose in (np.array([0.1, 0.0, 0.2]), np.array([1.2, 0.4, -0.5]), np.array([-0.4, 0.9, 2.0])):
        update_map(levels, pose, returns.points, returns.beam_order, returns.sample_count, np.zeros(3))
    grid = levels[0]
    grid.refresh_probability()
    compiled = grid.probability.copy()
    monkeypatch.setattr(kernels, "AVAILABLE", False)
    grid.refresh_probability()
    monkeypatch.setattr(kernels, "AVAILABLE", True)
    np.testing.assert_array_equal(compiled, grid.probability)
    assert (compiled < 0.45).sum() > 200 and (compiled > 0.8).sum() > 20 and (compiled == 0.5).sum() > 200

    box = (np.array([-31.0, -7.5]), np.array([12.0, 26.0]))
    copied = new_map_levels(config, (1.0, -2.0))[0]
    fresh = new_map_levels(config, (1.0, -2.0))[0]
    copied.ensure_contains(*box, margin_m=0.2)
    fresh.ensure_contains(*box, margin_m=0.2, empty=True)
    np.testing.assert_array_equal(copied.origin, fresh.origin)
    np.testing.assert_array_equal(copied.log_odds, fresh.log_odds)
    np.testing.assert_array_equal(copied.probability, fresh.probability)


def test_fans_drawn_in_one_batch_equal_fan_by_fan() -> None:
    """LogOddsGrid.draw_fans (the returns, windows, polygons and cells of all fans in one compiled
    call, as a rebuilt map draws its keyframes) writes the same log-odds and probabilities as
    update_map fan by fan, also where a fan does not fit in the grid and it grows mid-batch, and
    with an empty fan among them."""
    config = SlamConfig()
    mount = np.array([0.12, -0.03, 0.05])
    rng = np.random.default_rng(10)
    fans = []
    for k in range(7):
        pose = np.array([1.5 * k - 3.0, 0.4 * k, 0.35 * k])
        if k == 4:
            pose = np.array([35.0, -20.0, 1.0])  # beyond the 20 m grid: grown mid-batch
        scan = synthetic_scan(room_segments(), static_pose(pose % 1.0), 0.0, noise=0.003, rng=rng)
        returns = scan_to_base(scan, np.zeros(3), 0.15, 12.0)
        points, order = returns.points, returns.beam_order
        if k == 2:
            points, order = points[:0], order[:0]
        fans.append((pose, points, order, returns.sample_count))
    for deferred in (False, True):
        batched = new_map_levels(config, (0.0, 0.0))
        alone = new_map_levels(config, (0.0, 0.0))
        for grid in (*batched, *alone):
            if deferred:
                grid.defer_probability()
        for pose, points, order, count in fans:
            if len(points):
                update_map(alone, pose, points, order, count, mount)
        starts = np.zeros(len(fans) + 1, dtype=np.int64)
        starts[1:] = np.cumsum([len(f[1]) for f in fans])
        LogOddsGrid.draw_fans(
            batched,
            np.array([f[0] for f in fans]),
            np.array([sensor_position(f[0], mount) for f in fans]),
            np.concatenate([f[1] for f in fans]),
            starts,
            np.concatenate([f[2] for f in fans]).astype(np.intp),
            np.array([f[3] for f in fans], dtype=np.int64),
        )
        for a, b in zip(batched, alone, strict=True):
            np.testing.assert_array_equal(a.origin, b.origin)
            np.testing.assert_array_equal(a.log_odds, b.log_odds)
            np.testing.assert_array_equal(a.probability, b.probability)
        assert batched[0].log_odds.shape[1] > 400  # the grid grew for the far fan
        assert (batched[0].log_odds > 2.0).sum() > 100


def test_all_levels_matched_in_one_call_equal_level_by_level() -> None:
    """kernels.match_levels (every level's Gauss-Newton iterations and the finest level's Hessian
    in one call, as match_scan runs them) gives the pose and Hessian of gauss_newton_level level by
    level and hessian_kernel, bit for bit, with three levels and with the finest alone."""
    truth = np.array([1.0, 0.5, 0.1])
    levels = build_map(room_segments(), truth)
    scan = synthetic_scan(room_segments(), static_pose(truth), 0.0, noise=0.003, rng=np.random.default_rng(4))
    points = scan_to_base(scan, np.zeros(3), 0.15, 12.0).points
    start = truth + np.array([0.1, -0.06, 0.04])
    prior = np.diag([400.0, 400.0, 1000.0])
    weights = 1.0 / (1.0 + (np.hypot(points[:, 0], points[:, 1]) / 6.0) ** 2)
    for used in (levels, levels[:1]):
        fused = match_scan(used, points, start, start, prior, 0.3, 4, 8, 1e-5, 1e-5, 0.3, 0.3, weights)
        pose = start.copy()
        for k in range(len(used) - 1, -1, -1):
            grid = used[k]
            kernels.gauss_newton_level(
                grid.probability, float(grid.origin[0]), float(grid.origin[1]), grid.resolution,
                points, pose, start, prior, 1.0 / (0.3 * 0.3), 8 if k == 0 else 4,
                1e-5, 1e-5, 0.3, 0.3, weights,
            )  # fmt: skip
        hessian = np.zeros((3, 3))
        grid = used[0]
        kernels.hessian_kernel(
            grid.probability, float(grid.origin[0]), float(grid.origin[1]), grid.resolution,
            points, float(pose[0]), float(pose[1]), float(pose[2]), weights, hessian, np.zeros(3),
        )  # fmt: skip
        np.testing.assert_array_equal(fused.pose, pose)
        np.testing.assert_array_equal(fused.scan_hessian, hessian)
        assert np.hypot(*(pose[:2] - truth[:2])) < 0.03
