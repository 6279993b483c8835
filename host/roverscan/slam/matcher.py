"""Scan-to-map matching by Gauss-Newton on a multi-resolution occupancy grid, with the wheel
odometry as a prior (Kohlbrecher et al. 2011, "A Flexible and Scalable SLAM System with Full 3D
Motion Estimation", Sect. IV, eq. 4–11, extended by a prior term).

The Hector objective (eq. 4) is ξ* = argmin_ξ Σ_i [1 − M(S_i(ξ))]², with the scan endpoints s_i
moved by the pose ξ = (p_x, p_y, ψ) (eq. 5). We minimise

    (1/σ²) Σ_i [1 − M(S_i(ξ))]²  +  (ξ − ξ_odo)ᵀ Ω (ξ − ξ_odo)

where ξ_odo is the pose the odometry increment predicts and Ω its information. Linearising M
(eq. 6–7) and setting the derivative to zero (eq. 8) gives the normal equations

    (H/σ² + Ω) Δξ = (1/σ²) Σ_i [∇M ∂S_i/∂ξ]ᵀ [1 − M(S_i(ξ))] − Ω (ξ − ξ_odo)

with H = Σ_i [∇M ∂S_i/∂ξ]ᵀ [∇M ∂S_i/∂ξ] (eq. 10) and ∂S_i/∂ξ from eq. 11. Without the prior this
is exactly Hector's step (eq. 9). Along a featureless corridor H is nearly singular in the axis
direction, and Ω fills the missing direction so the estimate follows the odometry.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from roverscan.slam import kernels
from roverscan.slam.grid import LogOddsGrid
from roverscan.slam.se2 import moved_beyond, transform_points, wrap_angle

FloatArray = NDArray[np.float64]


@dataclass
class MatchResult:
    """The matched pose and what the scan alone says about it (on the finest level)."""

    pose: FloatArray
    scan_hessian: FloatArray  # H of eq. 10 at the solution, per m² / rad², not divided by σ²
    iterations: int


def scan_hessian_and_gradient(
    grid: LogOddsGrid, points: FloatArray, pose: FloatArray, weights: FloatArray | None = None
) -> tuple[FloatArray, FloatArray, float]:
    """H (eq. 10), the right-hand side Σ [∇M ∂S/∂ξ]ᵀ [1 − M] (eq. 9) and Σ [1 − M]² at ``pose``.

    ``points`` are the scan endpoints s_i in base_link (N, 2); optional per-point ``weights``
    turn the sums into weighted ones (noisier far returns count less).
    """
    c, s = np.cos(pose[2]), np.sin(pose[2])
    sx, sy = points[:, 0], points[:, 1]
    world = np.empty_like(points)
    world[:, 0] = pose[0] + c * sx - s * sy  # eq. 5
    world[:, 1] = pose[1] + s * sx + c * sy
    m, grad = grid.interpolate(world)
    residual = 1.0 - m
    # ∇M · ∂S_i/∂ξ (eq. 11): [gx, gy, gx(−sinψ sx − cosψ sy) + gy(cosψ sx − sinψ sy)]
    jacobian = np.empty((len(points), 3))
    jacobian[:, 0] = grad[:, 0]
    jacobian[:, 1] = grad[:, 1]
    jacobian[:, 2] = grad[:, 0] * (-s * sx - c * sy) + grad[:, 1] * (c * sx - s * sy)
    weighted = jacobian if weights is None else jacobian * weights[:, None]
    hessian = weighted.T @ jacobian
    rhs = weighted.T @ residual
    return hessian, rhs, float(residual @ residual)


def match_scan(
    levels: Sequence[LogOddsGrid],
    points: FloatArray,
    initial_pose: FloatArray,
    prior_pose: FloatArray | None,
    prior_information: FloatArray | None,
    residual_sigma: float,
    iterations_coarse: int,
    iterations_finest: int,
    convergence_m: float,
    convergence_rad: float,
    max_step_m: float,
    max_step_rad: float,
    weights: FloatArray | None = None,
) -> MatchResult:
    """Match the scan ``points`` (base_link, N×2) against the map levels, coarsest first.

    ``levels`` is ordered finest first (as they are stored). Each level refines the pose the
    coarser one found (Sect. IV.C). ``prior_pose``/``prior_information`` add the odometry prior;
    pass ``None`` for pure scan matching.
    """
    pose = np.array(initial_pose, dtype=np.float64)
    weight = 1.0 / (residual_sigma * residual_sigma)
    if kernels.AVAILABLE:
        return _match_compiled(
            levels,
            points,
            pose,
            prior_pose,
            prior_information,
            weight,
            iterations_coarse,
            iterations_finest,
            (convergence_m, convergence_rad, max_step_m, max_step_rad),
            weights,
        )
    hessian = np.zeros((3, 3))
    total_iterations = 0
    for level_index in range(len(levels) - 1, -1, -1):
        grid = levels[level_index]
        iterations = iterations_finest if level_index == 0 else iterations_coarse
        for _ in range(iterations):
            hessian, rhs, _ = scan_hessian_and_gradient(grid, points, pose, weights)
            total_iterations += 1
            normal = weight * hessian
            b = weight * rhs
            if prior_pose is not None and prior_information is not None:
                error = pose - prior_pose
                error[2] = wrap_angle(error[2])
                normal = normal + prior_information
                b = b - prior_information @ error
            # A whisper of damping keeps a scan-only step finite when H is singular.
            normal = normal + np.eye(3) * (1e-9 * np.trace(normal) + 1e-12)
            step = np.linalg.solve(normal, b)
            translation = float(np.hypot(step[0], step[1]))
            if translation > max_step_m:
                step[:2] *= max_step_m / translation
            step[2] = float(np.clip(step[2], -max_step_rad, max_step_rad))
            pose = pose + step
            pose[2] = wrap_angle(pose[2])
            if (
                abs(step[0]) < convergence_m
                and abs(step[1]) < convergence_m
                and abs(step[2]) < convergence_rad
            ):
                break
    # The scan's own information at the solution (finest level), for the degeneracy report.
    hessian, _, _ = scan_hessian_and_gradient(levels[0], points, pose, weights)
    return MatchResult(pose=pose, scan_hessian=hessian, iterations=total_iterations)


def _match_compiled(
    levels: Sequence[LogOddsGrid],
    points: FloatArray,
    pose: FloatArray,
    prior_pose: FloatArray | None,
    prior_information: FloatArray | None,
    residual_weight: float,
    iterations_coarse: int,
    iterations_finest: int,
    limits: tuple[float, float, float, float],
    weights: FloatArray | None,
) -> MatchResult:
    """:func:`match_scan` by the compiled level loop (kernels.py): the same equations, no numpy
    temporaries per iteration."""
    points = np.ascontiguousarray(points, dtype=np.float64)
    point_weights = (
        np.ones(len(points)) if weights is None else np.ascontiguousarray(weights, dtype=np.float64)
    )
    if prior_pose is None or prior_information is None:
        prior = np.zeros(3)
        information = np.zeros((3, 3))
    else:
        prior = np.asarray(prior_pose, dtype=np.float64)
        information = np.ascontiguousarray(prior_information, dtype=np.float64)
    convergence_m, convergence_rad, max_step_m, max_step_rad = limits
    if 1 <= len(levels) <= 3:
        # Every level and the finest one's Hessian in one compiled call (the same arithmetic).
        grids = [grid.probability for grid in levels]
        hessian = np.zeros((3, 3))
        total_iterations = kernels.match_levels(
            grids[0],
            grids[1 % len(grids)],
            grids[2 % len(grids)],
            len(levels),
            np.array([grid.origin for grid in levels], dtype=np.float64),
            np.array([grid.resolution for grid in levels], dtype=np.float64),
            points,
            pose,
            prior,
            information,
            residual_weight,
            iterations_coarse,
            iterations_finest,
            convergence_m,
            convergence_rad,
            max_step_m,
            max_step_rad,
            point_weights,
            hessian,
        )
        return MatchResult(pose=pose, scan_hessian=hessian, iterations=int(total_iterations))
    total_iterations = 0
    for level_index in range(len(levels) - 1, -1, -1):
        grid = levels[level_index]
        total_iterations += kernels.gauss_newton_level(
            grid.probability,
            float(grid.origin[0]),
            float(grid.origin[1]),
            grid.resolution,
            points,
            pose,
            prior,
            information,
            residual_weight,
            iterations_finest if level_index == 0 else iterations_coarse,
            convergence_m,
            convergence_rad,
            max_step_m,
            max_step_rad,
            point_weights,
        )
    hessian = np.zeros((3, 3))
    grid = levels[0]
    kernels.hessian_kernel(
        grid.probability,
        float(grid.origin[0]),
        float(grid.origin[1]),
        grid.resolution,
        points,
        float(pose[0]),
        float(pose[1]),
        float(pose[2]),
        point_weights,
        hessian,
        np.zeros(3),
    )
    return MatchResult(pose=pose, scan_hessian=hessian, iterations=total_iterations)


def translation_constraint(scan_hessian: FloatArray) -> tuple[float, float]:
    """What the scan says about the position once the heading is left free.

    The Schur complement H_tt − H_tψ H_ψψ⁻¹ H_ψt is the information on (x, y) after marginalising
    the heading. Returns its smallest eigenvalue (per m²) and the ratio smallest/largest
    eigenvalue: near 0 in a featureless corridor (one direction unconstrained), near 1 in a room.
    """
    (xx, xy, xr), (_, yy, yr), (_, _, rr) = np.asarray(scan_hessian, dtype=np.float64).tolist()
    if rr > 1e-12:
        xx, xy, yy = xx - xr * xr / rr, xy - xr * yr / rr, yy - yr * yr / rr
    # The eigenvalues of the symmetric 2×2 in closed form (LAPACK's dlae2: the smaller one from the
    # determinant, without the cancellation of mean − spread); eigvalsh cost ~40 µs per scan.
    mean = 0.5 * (xx + yy)
    spread = math.hypot(0.5 * (xx - yy), xy)
    largest = mean + spread
    if largest > 1e-300:
        smallest = (xx * yy - xy * xy) / largest
    else:
        smallest = mean - spread
    smallest = max(smallest, 0.0)
    return smallest, (smallest / largest if largest > 1e-12 else 0.0)


def surface_normals(points: FloatArray, ranges: FloatArray) -> tuple[FloatArray, NDArray[np.bool_]]:
    """Unit normals of the surfaces under a scan's returns (base_link, in beam order) by local PCA.

    Each return and its two neighbours either side form a window; the normal is the eigenvector of
    the window's smallest covariance eigenvalue (closed form for 2×2). A window is usable when it
    spans no more than a surface could at that range (neighbouring returns of a 1° lidar are
    ~1.7 cm per metre of range apart; glancing incidence stretches that), and its points lie on
    a line (smallest/largest eigenvalue ≤ 0.05); corners, edges and gaps are not.
    """
    count = len(points)
    normals = np.zeros((count, 2))
    usable = np.zeros(count, dtype=bool)
    if count < 5:
        return normals, usable
    # Window sums of x, y, x², y², xy by cumulative sums: the covariance of every window at once.
    x, y = points[:, 0], points[:, 1]
    sums = np.zeros((count + 1, 5))
    np.cumsum(np.stack([x, y, x * x, y * y, x * y], axis=1), axis=0, out=sums[1:])
    window = (sums[5:] - sums[:-5]) / 5.0
    mean_x, mean_y = window[:, 0], window[:, 1]
    sxx = window[:, 2] - mean_x * mean_x
    syy = window[:, 3] - mean_y * mean_y
    sxy = window[:, 4] - mean_x * mean_y
    half_trace = 0.5 * (sxx + syy)
    spread = np.sqrt(np.maximum(0.25 * (sxx - syy) ** 2 + sxy**2, 0.0))
    smallest = half_trace - spread
    largest = half_trace + spread
    # The eigenvector of the smallest eigenvalue: perpendicular to the principal direction.
    angle = 0.5 * np.arctan2(2.0 * sxy, sxx - syy)
    inner = slice(2, count - 2)
    normals[inner, 0] = -np.sin(angle)
    normals[inner, 1] = np.cos(angle)
    span = np.hypot(x[4:] - x[:-4], y[4:] - y[:-4])
    limit = 0.05 + 0.15 * ranges[inner]
    usable[inner] = (span > 1e-6) & (span < limit) & (smallest <= 0.05 * np.maximum(largest, 1e-12))
    return normals, usable


class LocalPointMap:
    """The returns of the last few keyframes in the map frame with their surface normals, for the
    point-to-line refinement after the grid match (:func:`refine_point_to_line`).

    A keyframe is taken when the pose moved ``keyframe_distance_m`` or turned
    ``keyframe_angle_rad`` since the last one; the ``capacity`` newest are kept. When a keyframe
    comes or goes the points are indexed for nearest-neighbour search within ``pair_distance_m``:
    bucketed in square cells of that side for the compiled search (kernels.py), or in a k-d tree.
    """

    def __init__(
        self, capacity: int, keyframe_distance_m: float, keyframe_angle_rad: float, pair_distance_m: float
    ) -> None:
        self.capacity = capacity
        self.keyframe_distance_m = keyframe_distance_m
        self.keyframe_angle_rad = keyframe_angle_rad
        self.pair_distance_m = pair_distance_m
        self._points: list[FloatArray] = []
        self._normals: list[FloatArray] = []
        self._last_pose: FloatArray | None = None
        self.points = np.zeros((0, 2))
        self.normals = np.zeros((0, 2))
        self._tree: cKDTree | None = None
        self._cell_origin = np.zeros(2)
        self._cell_shape = (0, 0)  # columns, rows
        self._cell_first = np.zeros(1, dtype=np.int64)
        self._cell_order = np.zeros(0, dtype=np.int64)

    def clear(self) -> None:
        """Forget every keyframe (after the back end moved the trajectory under them)."""
        self._points.clear()
        self._normals.clear()
        self._last_pose = None
        self.points = np.zeros((0, 2))
        self.normals = np.zeros((0, 2))
        self._tree = None

    @property
    def empty(self) -> bool:
        """True while no keyframe is held."""
        return len(self.points) == 0

    def is_due(self, pose: FloatArray) -> bool:
        """Whether a scan at ``pose`` should become a keyframe."""
        return moved_beyond(self._last_pose, pose, self.keyframe_distance_m, self.keyframe_angle_rad)

    def add(self, pose: FloatArray, points: FloatArray, ranges: FloatArray, max_range_m: float) -> None:
        """Keep a scan's returns (base_link, beam order, their ``ranges``) seen from ``pose``, those
        within ``max_range_m`` and on a surface (far returns are too noisy for a surface's normal)."""
        normals, usable = surface_normals(points, ranges)
        usable &= ranges <= max_range_m
        if np.count_nonzero(usable) < 10:
            return
        c, s = np.cos(pose[2]), np.sin(pose[2])
        rotation = np.array([[c, -s], [s, c]])
        self._points.append(points[usable] @ rotation.T + pose[:2])
        self._normals.append(normals[usable] @ rotation.T)
        self._last_pose = np.array(pose, dtype=np.float64)
        if len(self._points) > self.capacity:
            del self._points[0], self._normals[0]
        self.points = np.ascontiguousarray(np.concatenate(self._points))
        self.normals = np.ascontiguousarray(np.concatenate(self._normals))
        if kernels.AVAILABLE:
            self._index_cells()
        else:
            self._tree = cKDTree(self.points)

    def _index_cells(self) -> None:
        size = self.pair_distance_m
        self._cell_origin = self.points.min(axis=0) - size
        cells = np.floor((self.points - self._cell_origin) / size).astype(np.int64)
        columns = int(cells[:, 0].max()) + 2
        rows = int(cells[:, 1].max()) + 2
        flat = cells[:, 1] * columns + cells[:, 0]
        self._cell_order = np.argsort(flat, kind="stable").astype(np.int64)
        counts = np.bincount(flat, minlength=columns * rows)
        self._cell_first = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
        self._cell_shape = (columns, rows)

    def _cell_index(self) -> tuple[NDArray[np.int64], NDArray[np.int64], float, float, float, int, int]:
        """The cell index of the kept returns as the compiled kernels take it: first entry of each
        cell, returns in cell order, the grid's origin (x, y), cell size, columns and rows."""
        return (
            self._cell_first,
            self._cell_order,
            float(self._cell_origin[0]),
            float(self._cell_origin[1]),
            self.pair_distance_m,
            self._cell_shape[0],
            self._cell_shape[1],
        )

    def refine_compiled(
        self,
        points: FloatArray,
        weights: FloatArray,
        pose: FloatArray,
        inverse_variance: float,
        cauchy_c2: float,
        iterations: int,
        degenerate_ratio: float,
    ) -> None:
        """:func:`refine_point_to_line` (remapped steps) by one compiled call, ``pose`` in place."""
        kernels.refine_point_to_line(
            points,
            weights,
            pose,
            self.points,
            self.normals,
            *self._cell_index(),
            inverse_variance,
            cauchy_c2,
            iterations,
            degenerate_ratio,
            10,
        )

    def nearest(self, points: FloatArray, pose: FloatArray) -> NDArray[np.int64]:
        """Index of the nearest kept return within the pairing distance of each scan point (base_link,
        moved by ``pose``), −1 where there is none."""
        if self.empty:
            return np.full(len(points), -1, dtype=np.int64)
        if kernels.AVAILABLE:
            nearest = np.empty(len(points), dtype=np.int64)
            kernels.nearest_in_cells(
                np.ascontiguousarray(points, dtype=np.float64),
                float(pose[0]),
                float(pose[1]),
                float(pose[2]),
                self.points,
                *self._cell_index(),
                self.pair_distance_m,
                nearest,
            )
            return nearest
        assert self._tree is not None
        distance, index = self._tree.query(
            transform_points(pose, points), distance_upper_bound=self.pair_distance_m
        )
        return np.where(np.isfinite(distance), index, -1).astype(np.int64)


def point_to_line_normal_equations(
    scan: FloatArray,
    target: FloatArray,
    normal: FloatArray,
    weights: FloatArray,
    pose: FloatArray,
    inverse_variance: float,
    cauchy_c2: float,
) -> tuple[FloatArray, FloatArray]:
    """H = Σ w JᵀJ and b = −Σ w J r of the point-to-line residuals r_i = n_i·(S_i(ξ) − q_i) of
    paired returns (eq. 5; Jacobian [n_x, n_y, n·∂S_i/∂ψ], eq. 11 with n in place of ∇M),
    w_i = weight_i / σ² / (1 + r_i²/c²) (Cauchy)."""
    hessian = np.zeros((3, 3))
    rhs = np.zeros(3)
    if kernels.AVAILABLE:
        kernels.point_to_line_normal_equations(
            scan,
            target,
            normal,
            weights,
            float(pose[0]),
            float(pose[1]),
            float(pose[2]),
            inverse_variance,
            cauchy_c2,
            hessian,
            rhs,
        )
        return hessian, rhs
    c, s = np.cos(pose[2]), np.sin(pose[2])
    moved_x = pose[0] + c * scan[:, 0] - s * scan[:, 1]
    moved_y = pose[1] + s * scan[:, 0] + c * scan[:, 1]
    residual = normal[:, 0] * (moved_x - target[:, 0]) + normal[:, 1] * (moved_y - target[:, 1])
    jacobian = np.empty((len(scan), 3))
    jacobian[:, 0] = normal[:, 0]
    jacobian[:, 1] = normal[:, 1]
    jacobian[:, 2] = normal[:, 0] * (-s * scan[:, 0] - c * scan[:, 1]) + normal[:, 1] * (
        c * scan[:, 0] - s * scan[:, 1]
    )
    w = weights * inverse_variance / (1.0 + residual * residual / cauchy_c2)
    weighted = jacobian * w[:, None]
    return weighted.T @ jacobian, -(weighted.T @ residual)


def refine_point_to_line(
    local_map: LocalPointMap,
    points: FloatArray,
    pose: FloatArray,
    sigma_m: float,
    iterations: int,
    degenerate_ratio: float,
    weights: FloatArray | None = None,
) -> FloatArray:
    """The grid-matched pose refined by point-to-line ICP against the local keyframes' returns.

    The grid matcher aims at occupied cell centres, not at the surfaces (up to ~0.4 cell off);
    the keyframes' returns lie on the surfaces. Each return s_i of the scan, moved by the pose
    (Hector eq. 5), is paired once with its nearest keyframe return q_i within the map's pairing
    distance; the residual is its distance to the line through q_i along that surface,
    r_i = n_i·(S_i(ξ) − q_i). Gauss-Newton on Σ w_i r_i² / σ² with Cauchy weights (c = 2σ)
    against wrong pairs, the pairs kept for all ``iterations`` (the grid match is already within
    a few centimetres).

    Degeneracy by solution remapping (Zhang, Kaess & Singh 2016): the step is taken only along
    the eigenvectors of H whose eigenvalue is at least ``degenerate_ratio`` of the largest; along
    the others — a corridor's axis, where the lines say nothing and their normals' noise would
    say something false — the grid-matched pose, which holds the odometry prior, is kept.
    """
    if local_map.empty or len(points) < 10:
        return pose
    pose = np.array(pose, dtype=np.float64)
    if kernels.AVAILABLE:
        local_map.refine_compiled(
            np.ascontiguousarray(points, dtype=np.float64),
            np.ones(len(points)) if weights is None else np.ascontiguousarray(weights, dtype=np.float64),
            pose,
            1.0 / (sigma_m * sigma_m),
            (2.0 * sigma_m) ** 2,
            iterations,
            degenerate_ratio,
        )
        return pose
    nearest = local_map.nearest(points, pose)
    paired = nearest >= 0
    if np.count_nonzero(paired) < 10:
        return pose
    scan = np.ascontiguousarray(points[paired])
    target = local_map.points[nearest[paired]]
    normal = local_map.normals[nearest[paired]]
    point_weights = np.ones(len(scan)) if weights is None else np.ascontiguousarray(weights[paired])
    inverse_variance = 1.0 / (sigma_m * sigma_m)
    cauchy_c2 = (2.0 * sigma_m) ** 2
    for _ in range(iterations):
        hessian, rhs = point_to_line_normal_equations(
            scan, target, normal, point_weights, pose, inverse_variance, cauchy_c2
        )
        eigenvalues, eigenvectors = np.linalg.eigh(hessian)
        if eigenvalues[-1] <= 0:
            break
        strong = eigenvalues >= degenerate_ratio * eigenvalues[-1]
        basis = eigenvectors[:, strong]
        step = basis @ ((basis.T @ rhs) / eigenvalues[strong])
        pose = pose + step
        pose[2] = wrap_angle(pose[2])
    return pose
