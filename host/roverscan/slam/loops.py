"""Loop closure: find where a keyframe's scan lies in an older part of the map, and check it.

For a new keyframe and an older candidate keyframe close to it in the current graph estimate:
1. **Submap**: the candidate's and its neighbours' returns, moved into the candidate's frame,
   rasterised and turned into a likelihood field L = exp(−d²/2σ²) of the distance d to the nearest
   return (Olson 2009, "Real-Time Correlative Scan Matching", Sect. III).
2. **Correlative search** over a window of poses around the graph's guess: for every rotation on
   a grid, the score of every translation on the grid is one cross-correlation of the rotated
   scan's point image with L (``cv2.matchTemplate``) — exhaustive, so a drifted guess is found.
3. **Refinement** by point-to-line ICP (Censi 2008 "An ICP variant using a point-to-line metric";
   k-d tree correspondences, maximum distance 0.15 m then 0.05 m as in Nüchter et al.'s Kurt3D).
4. **Geometric verification**: enough returns must lie on the submap after refinement (inlier
   share and rms), and the correlative peak must stand out from the best pose elsewhere in the
   window along the directions the scan constrains; a repetitive or featureless place gives a flat
   or doubled peak and is refused.
The constraint's information is the ICP's point-to-line Hessian divided by the residual variance:
along a featureless corridor it is near zero in the axis direction, so a loop there only fixes
the directions it can see.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from roverscan.slam import kernels, loop_kernels
from roverscan.slam.se2 import relative, transform_points, wrap_angle

FloatArray = NDArray[np.float64]

# The ICP's pairing limit in its two stages (m): wide from the correlative peak, then tight.
_ICP_STAGE_DISTANCES_M = (0.15, 0.05)
# A return this close to the submap after the ICP is an inlier (m).
_INLIER_DISTANCE_M = 0.05
# Search windows up to ±this many cells are scored at the returns only (kernels.cell_correlation:
# the returns sharing a field cell read the window once, weighted by their number);
# wider ones by correlating the scan's whole point image with the field (cv2.matchTemplate), whose
# cost grows less with the window. Measured (CPU, same searches): the simulated academic block's
# 44 searches (±0.3 m and ±1 m) 95 → 10 ms; 300 of Freiburg 079's (191 of them ±2 m) 800 → 560 ms.
_POINTWISE_MAX_HALF_CELLS = 25
# A search window wider than the settings' (the front end travelled far since the last loop) is
# first searched on a coarse field: cells and σ of this size (m), its peak within this share of
# the best elsewhere (farther than _COARSE_EXCLUSION_M) refused as ambiguous.
_COARSE_RESOLUTION_M = 0.3
_COARSE_EXCLUSION_M = 1.0
# A window wider than this (m) is searched coarse first, also within the settings' window: the SICK
# logs' ±2 m (every search not tracking a closed loop; the rover's window is 1 m, unchanged). On
# ACES (odometry seeds default, 1–8) the exhaustive ±2 m search on the 0.1 m field took ~1.7 ms a
# candidate; coarse first, the wide matches' CPU 0.13 → 0.09 s, consecutive 0.0169 → 0.0167 m,
# 0.279 → 0.277°, loops 0.0279 → 0.0267 m mean (max 0.0341 → 0.0315 m), with 31–42 loops accepted
# instead of 46–55 (the coarse peak's ambiguity check refuses more).
_COARSE_FIRST_ABOVE_M = 1.0
# Cells (m) of the compiled nearest-neighbour search for the normals a keyframe's scan left
# undefined (loop_kernels.nearest_k).
_NEIGHBOUR_CELL_M = 0.5
# The compiled likelihood field reaches this many σ from each return (e^−18 ≈ 1.5·10⁻⁸ there).
_FIELD_RADIUS_SIGMAS = 6.0


# Points bucketed in square cells for the compiled nearest-point search (see _cell_index).
_CellIndex = tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.int64], float, float, float, int, int]


@dataclass(frozen=True)
class LoopSearchSettings:
    """Parameters of the loop search and its checks (lengths in metres, angles in radians)."""

    # The exhaustive search runs on a 0.1 m field in 2° steps (16× fewer cells than 0.05 m and 1°,
    # measured 89 → ~10 ms per candidate); the point-to-line ICP then recovers the fine pose.
    field_resolution_m: float = 0.1
    field_sigma_m: float = 0.1
    window_m: float = 1.0
    window_rad: float = 0.26
    angle_step_rad: float = 0.035
    max_scan_points: int = 400
    icp_iterations: int = 8
    # A refinement stage ends when a step moves the pose less than this (m, and rad).
    icp_convergence: float = 5e-4
    min_inlier_share: float = 0.65
    max_inlier_rms_m: float = 0.04
    min_score: float = 0.45
    max_peak_ratio: float = 0.9
    peak_exclusion_m: float = 0.3
    residual_sigma_m: float = 0.03
    # Neighbouring returns' errors are correlated (the same wall, the same grid of the submap), so
    # the ICP Hessian of N returns is scaled to this many independent ones.
    effective_returns: float = 25.0
    # The ICP weighs each return 1 / (1 + (r / r½)²) by its range r from base_link (the lidar's
    # noise grows with range, as in the front end's matching); None weighs all returns alone.
    # Against submaps drawn at the true poses (simulated academic-block and new-building seeds 1
    # and 3) r½ = 2 m cut the loop edges' translation error 1.21/1.02/1.60/1.34 cm →
    # 0.98/0.74/1.30/1.09 cm, the heading error the same (0.17–0.19°).
    range_weight_m: float | None = None


@dataclass(frozen=True)
class LoopMatch:
    """A verified match: ``z`` is the query keyframe seen from the candidate, with ``information``."""

    z: FloatArray
    information: FloatArray
    score: float
    inlier_share: float
    inlier_rms_m: float


class Submap:
    """Returns of a few keyframes in one frame, as a likelihood field and a k-d tree with normals."""

    def __init__(
        self, points: FloatArray, settings: LoopSearchSettings, normals: FloatArray | None = None
    ) -> None:
        """``points`` (N, 2) in the submap's frame; ``normals`` (N, 2) their surface normals when
        known (:func:`scan_normals` of each keyframe, moved rigidly), else estimated here from
        the points' nearest neighbours (unordered points, an occupancy grid's cells)."""
        self.settings = settings
        # The fine likelihood field is made on the first fine search: a candidate searched coarse
        # first and refused there (a low or ambiguous coarse peak) never reads it.
        self._field: tuple[NDArray[np.float32], FloatArray] | None = None
        self._coarse: tuple[float, NDArray[np.float32], tuple[float, float]] | None = None
        self.points = np.ascontiguousarray(points, dtype=np.float64)
        self._tree: cKDTree | None = None
        # The normals and the ICP's cell index are made on the first refinement: about a third of
        # the candidates fail the correlative search before it (Freiburg 079: 204 of 645).
        self._given_normals = normals
        self._normals: FloatArray | None = None
        self._cells: _CellIndex | str | None = "pending"

    @property
    def field(self) -> NDArray[np.float32]:
        """The likelihood field of the submap's points (rows y, columns x; made on first use)."""
        return self._fine_field()[0]

    @property
    def origin(self) -> FloatArray:
        """The field's origin (x, y of its first cell's corner)."""
        return self._fine_field()[1]

    @property
    def _field_origin(self) -> tuple[float, float]:
        origin = self._fine_field()[1]
        return float(origin[0]), float(origin[1])

    def _fine_field(self) -> tuple[NDArray[np.float32], FloatArray]:
        if self._field is None:
            s = self.settings
            margin = s.window_m + 0.5
            self._field = _likelihood_field(self.points, s.field_resolution_m, s.field_sigma_m, margin)
        return self._field

    @property
    def normals(self) -> FloatArray:
        """The points' unit surface normals (N, 2): the ones given, those missing (NaN) and all of
        them when none were given estimated from the submap's nearest points."""
        if self._normals is None:
            normals = self._given_normals
            if normals is None:
                normals = _normals(self.points, self.tree)
            else:
                # Returns whose scan gave no neighbours close enough for a normal (sparse beams
                # far away, a lone return) take theirs from the submap's nearest points.
                missing = np.flatnonzero(~np.isfinite(normals[:, 0]))
                if len(missing):
                    normals = normals.copy()
                    normals[missing] = _normals(self.points, None, at=missing)
            self._normals = np.ascontiguousarray(normals, dtype=np.float64)
        return self._normals

    @property
    def tree(self) -> cKDTree:
        """A k-d tree of the submap's points (built on first use)."""
        if self._tree is None:
            # Sliding-midpoint splits (no median search) and no shrinking of the nodes' boxes: the
            # same nearest points, built ~1.5× faster on a submap's 1000-6000 points (most trees
            # serve only the few normals a keyframe's scan left undefined).
            self._tree = cKDTree(self.points, balanced_tree=False, compact_nodes=False)
        return self._tree

    def correlative_search(
        self, scan: FloatArray, guess: FloatArray, window: tuple[float, float] | None = None
    ) -> tuple[FloatArray, float, float]:
        """Best pose of ``scan`` (base_link points) near ``guess`` by exhaustive search, its mean
        field score, and the best score at least ``peak_exclusion_m`` away in translation.
        ``window`` (m, rad) narrows the settings' search window."""
        s = self.settings
        res = s.field_resolution_m
        window_m, window_rad = window if window is not None else (s.window_m, s.window_rad)
        half = round(min(window_m, s.window_m) / res)
        steps = round(min(window_rad, s.window_rad) / s.angle_step_rad)
        exclusion = int(np.ceil(s.peak_exclusion_m / res))
        peaks: list[tuple[float, FloatArray, float]] = []  # per rotation: top, its pose, best elsewhere
        scan = np.ascontiguousarray(scan, dtype=np.float64)
        if kernels.AVAILABLE and half <= _POINTWISE_MAX_HALF_CELLS:
            # Every rotation's scores and peak in one compiled call (the same numbers).
            return _compiled_peaks(
                scan,
                guess,
                s.angle_step_rad,
                steps,
                self.field,
                self._field_origin,
                res,
                half,
                exclusion,
                s.peak_exclusion_m,
            )
        for k in range(-steps, steps + 1):
            yaw = guess[2] + k * s.angle_step_rad
            template, col, row = self._point_image(scan, np.array([guess[0], guess[1], yaw]))
            r0, r1 = row - half, row + template.shape[0] + half
            c0, c1 = col - half, col + template.shape[1] + half
            window_field = self._field_window(r0, r1, c0, c1)
            scores = cv2.matchTemplate(window_field, template, cv2.TM_CCORR) / len(scan)
            peaks.append(_rotation_peak(scores, guess, yaw, res, half, exclusion))
        if not peaks:
            return guess.copy(), 0.0, 0.0
        return _best_and_runner_up(peaks, s.peak_exclusion_m)

    def coarse_search(
        self, scan: FloatArray, guess: FloatArray, window_m: float, window_rad: float
    ) -> tuple[FloatArray, float, float]:
        """Best pose of ``scan`` within ±``window_m`` / ±``window_rad`` of ``guess`` on a coarse
        likelihood field (_COARSE_RESOLUTION_M cells and σ), its mean field score and the best
        score farther than _COARSE_EXCLUSION_M from it — the start of a fine search when the
        guess may be metres off."""
        res = _COARSE_RESOLUTION_M
        if self._coarse is None or self._coarse[0] < window_m:
            field, origin = _likelihood_field(self.points, res, res, window_m + 1.0)
            self._coarse = (window_m, field, (float(origin[0]), float(origin[1])))
        _, field, origin_xy = self._coarse
        half = round(window_m / res)
        steps = round(window_rad / self.settings.angle_step_rad)
        exclusion = int(np.ceil(_COARSE_EXCLUSION_M / res))
        scan = np.ascontiguousarray(scan, dtype=np.float64)
        step = self.settings.angle_step_rad
        if kernels.AVAILABLE:
            return _compiled_peaks(
                scan, guess, step, steps, field, origin_xy, res, half, exclusion, _COARSE_EXCLUSION_M
            )
        peaks = []
        for k in range(-steps, steps + 1):
            yaw = guess[2] + k * step
            scores = _pointwise_scores(scan, guess, yaw, field, origin_xy, res, half)
            peaks.append(_rotation_peak(scores, guess, yaw, res, half, exclusion))
        return _best_and_runner_up(peaks, _COARSE_EXCLUSION_M)

    def _point_image(self, scan: FloatArray, pose: FloatArray) -> tuple[NDArray[np.float32], int, int]:
        """The scan at ``pose`` counted into the field's cells, cropped to the cells it occupies,
        with the column and row of its first cell."""
        res = self.settings.field_resolution_m
        if kernels.AVAILABLE:
            image, col, row = kernels.point_image(
                scan, float(pose[0]), float(pose[1]), float(pose[2]), *self._field_origin, res
            )
            return image, int(col), int(row)
        cells = np.floor((transform_points(pose, scan) - self.origin) / res).astype(np.intp)
        lo = cells.min(axis=0)
        hi = cells.max(axis=0)
        image = np.zeros((hi[1] - lo[1] + 1, hi[0] - lo[0] + 1), dtype=np.float32)
        np.add.at(image, (cells[:, 1] - lo[1], cells[:, 0] - lo[0]), 1.0)
        return image, int(lo[0]), int(lo[1])

    def _field_window(self, r0: int, r1: int, c0: int, c1: int) -> NDArray[np.float32]:
        """Rows r0:r1, columns c0:c1 of the field, zero (no surface) outside it."""
        window = np.zeros((r1 - r0, c1 - c0), dtype=np.float32)
        rows, cols = self.field.shape
        a0, a1, b0, b1 = max(r0, 0), min(r1, rows), max(c0, 0), min(c1, cols)
        if a0 < a1 and b0 < b1:
            window[a0 - r0 : a1 - r0, b0 - c0 : b1 - c0] = self.field[a0:a1, b0:b1]
        return window

    def refine(
        self, scan: FloatArray, pose: FloatArray, weights: FloatArray | None = None
    ) -> tuple[FloatArray, FloatArray, float, float]:
        """Point-to-line ICP from ``pose``, each return's pair counted with its ``weights`` entry
        (all 1 when None): the refined pose, its weighted Hessian JᵀWJ (3, 3, per m²), the share
        of returns within 0.05 m of the submap and their rms distance."""
        s = self.settings
        pose = pose.copy()
        hessian = np.zeros((3, 3))
        if weights is None:
            weights = np.ones(len(scan))
        stage_iterations = max(s.icp_iterations // 2, 1)
        if isinstance(self._cells, str):
            # The compiled ICP pairs returns through square cells as wide as its widest limit.
            self._cells = _cell_index(self.points, _ICP_STAGE_DISTANCES_M[0]) if kernels.AVAILABLE else None
        if self._cells is not None:
            share, rms = kernels.loop_icp(
                np.ascontiguousarray(scan, dtype=np.float64),
                np.ascontiguousarray(weights, dtype=np.float64),
                pose,
                self.points,
                self.normals,
                *self._cells,
                np.array(_ICP_STAGE_DISTANCES_M),
                stage_iterations,
                s.icp_convergence,
                _INLIER_DISTANCE_M,
                hessian,
            )
            return pose, hessian, share, rms
        # Two stages of at most half the iterations each: wide correspondences (0.15 m) from the
        # correlative peak, then tight ones (0.05 m); each stage ends once a step is below
        # icp_convergence, far below the 0.1 m / 2° grid of the search it starts from.
        stage, stage_iteration = 0, 0
        while stage < 2:
            max_distance = _ICP_STAGE_DISTANCES_M[stage]
            stage_iteration += 1
            moved = transform_points(pose, scan)
            distance, index = self.tree.query(moved, distance_upper_bound=max_distance)
            ok = np.isfinite(distance)
            if ok.sum() < 10:
                return pose, hessian, 0.0, float("inf")
            n = self.normals[index[ok]]
            p = moved[ok]
            q = self.points[index[ok]]
            w = weights[ok]
            residual = np.einsum("ij,ij->i", n, p - q)
            # ∂(n·(R p_b + t − q))/∂(tx, ty, ψ) with the rotation about the pose's position.
            arm = p - pose[:2]
            jacobian = np.stack([n[:, 0], n[:, 1], n[:, 1] * arm[:, 0] - n[:, 0] * arm[:, 1]], axis=-1)
            weighted = jacobian * w[:, None]
            hessian = weighted.T @ jacobian
            step = np.linalg.solve(hessian + np.eye(3) * 1e-6, -weighted.T @ residual)
            pose = pose + step
            pose[2] = float(wrap_angle(pose[2]))
            if np.abs(step).max() < s.icp_convergence or stage_iteration >= stage_iterations:
                stage, stage_iteration = stage + 1, 0
        moved = transform_points(pose, scan)
        distance, _ = self.tree.query(moved, distance_upper_bound=_INLIER_DISTANCE_M)
        ok = np.isfinite(distance)
        share = float(ok.mean())
        rms = float(np.sqrt(np.mean(distance[ok] ** 2))) if ok.any() else float("inf")
        return pose, hessian, share, rms


def match_loop(
    submap: Submap, scan: FloatArray, guess: FloatArray, window: tuple[float, float] | None = None
) -> LoopMatch | None:
    """Search, refine and verify ``scan`` (base_link) against ``submap`` from ``guess`` (the scan's
    pose in the submap frame by the current graph); None when the checks fail. ``window`` (m, rad)
    narrows the search where the guess is already good (a loop was closed a keyframe ago)."""
    s = submap.settings
    if len(scan) > s.max_scan_points:
        scan = scan[np.linspace(0, len(scan) - 1, s.max_scan_points).astype(np.intp)]
    if len(scan) < 20:
        return None
    coarse, score, runner_up = submap.correlative_search(scan, guess, window)
    if score < s.min_score:
        return None
    weights = np.ones(len(scan))
    if s.range_weight_m is not None:
        weights = 1.0 / (1.0 + (np.hypot(scan[:, 0], scan[:, 1]) / s.range_weight_m) ** 2)
    pose, hessian, share, rms = submap.refine(scan, coarse, weights)
    if share < s.min_inlier_share or rms > s.max_inlier_rms_m:
        return None
    if float(np.hypot(*(pose[:2] - coarse[:2]))) > 0.15:
        return None
    eigenvalues = np.linalg.eigvalsh(hessian[:2, :2])
    well_constrained = eigenvalues[0] > 0.1 * eigenvalues[1]
    # A doubled peak is only a false-loop risk where the scan constrains the position; along a
    # featureless corridor the flat direction carries (almost) no information anyway.
    if well_constrained and runner_up > s.max_peak_ratio * score:
        return None
    # The weighted Hessian of Σw returns, scaled to effective_returns returns of full weight.
    scale = min(1.0, s.effective_returns / float(weights.sum())) / s.residual_sigma_m**2
    information = _information_in_measurement_frame(hessian * scale, pose)
    return LoopMatch(pose, information, score, share, rms)


def _likelihood_field(
    points: FloatArray, res: float, sigma: float, margin: float
) -> tuple[NDArray[np.float32], FloatArray]:
    """Gaussian likelihood field (σ ``sigma``) of the distance to the nearest of ``points`` on a
    grid of ``res`` cells reaching ``margin`` beyond them; the field and its origin (x, y)."""
    origin = points.min(axis=0) - margin
    size = np.ceil((points.max(axis=0) + margin - origin) / res).astype(int) + 1
    cells = np.floor((points - origin) / res).astype(np.intp)
    if loop_kernels.AVAILABLE:
        # One occupied cell's field laid at every occupied cell, the largest value kept: the same
        # field within _FIELD_RADIUS_SIGMAS σ of the returns (the transform's distance to a set is
        # its least distance to any member), 0 beyond, in one compiled pass over the returns
        # instead of a transform and an exponential of every cell (ACES: 0.9 → 0.2 ms a field).
        kernel = _field_kernel(res, sigma)
        return loop_kernels.gaussian_field(cells, int(size[1]), int(size[0]), kernel), origin
    occupied = np.full((size[1], size[0]), 255, dtype=np.uint8)
    occupied[cells[:, 1], cells[:, 0]] = 0
    return _gaussian_of_distance(occupied, res, sigma), origin


def _gaussian_of_distance(occupied: NDArray[np.uint8], res: float, sigma: float) -> NDArray[np.float32]:
    """exp(−d²/2σ²) of every cell's distance d to the nearest zero cell of ``occupied``
    (cv2's 5 × 5 mask distance transform)."""
    distance = cv2.distanceTransform(occupied, cv2.DIST_L2, 5) * res
    return np.exp(-0.5 * (distance / sigma) ** 2).astype(np.float32)


@functools.lru_cache(maxsize=8)
def _field_kernel(res: float, sigma: float) -> NDArray[np.float32]:
    """The likelihood field of one occupied cell reaching _FIELD_RADIUS_SIGMAS σ from it, made as
    a whole field is (:func:`_gaussian_of_distance`), for loop_kernels.gaussian_field."""
    radius = math.ceil(_FIELD_RADIUS_SIGMAS * sigma / res)
    occupied = np.full((2 * radius + 1, 2 * radius + 1), 255, dtype=np.uint8)
    occupied[radius, radius] = 0
    kernel = _gaussian_of_distance(occupied, res, sigma)
    kernel.flags.writeable = False
    return kernel


def _rotation_peak(
    scores: NDArray[np.floating[Any]], guess: FloatArray, yaw: float, res: float, half: int, exclusion: int
) -> tuple[float, FloatArray, float]:
    """One rotation's top score of a search window centred on ``guess``, its pose, and the
    window's best score more than ``exclusion`` cells from it (a second bay of a corridor, …);
    ``scores`` is zeroed around the top."""
    _, top, _, (col, row) = cv2.minMaxLoc(scores)
    pose = np.array([guess[0] + (col - half) * res, guess[1] + (row - half) * res, yaw])
    scores[max(row - exclusion, 0) : row + exclusion + 1, max(col - exclusion, 0) : col + exclusion + 1] = 0
    return float(top), pose, float(scores.max())


def _compiled_peaks(
    scan: FloatArray,
    guess: FloatArray,
    angle_step: float,
    steps: int,
    field: NDArray[np.float32],
    origin: tuple[float, float],
    res: float,
    half: int,
    exclusion: int,
    exclusion_m: float,
) -> tuple[FloatArray, float, float]:
    """:func:`_best_and_runner_up` of :func:`_rotation_peak` of ``kernels.cell_correlation``'s
    scores at every rotation guess + k·angle_step (k = −steps … steps), all of them in one
    compiled call (``kernels.correlation_peaks``): the same best pose, score and runner-up
    without a Python round per rotation."""
    tops, cols, rows, elsewhere = kernels.correlation_peaks(
        scan,
        float(guess[0]),
        float(guess[1]),
        float(guess[2]),
        angle_step,
        steps,
        field,
        *origin,
        res,
        half,
        exclusion,
    )
    # The rotations' peak poses and the best of them with its runner-up in array arithmetic: the
    # same numbers as a pose and a distance per rotation in Python (~0.1 ms a search).
    xs = guess[0] + (cols - half) * res
    ys = guess[1] + (rows - half) * res
    yaws = guess[2] + np.arange(-steps, steps + 1) * angle_step
    best = int(np.argmax(tops))  # the first of equal tops, as max() takes it
    far = np.hypot(xs - xs[best], ys - ys[best]) > exclusion_m
    runner_up = max(0.0, float(np.where(far, tops, elsewhere).max()))
    return np.array([xs[best], ys[best], yaws[best]]), float(tops[best]), runner_up


def _best_and_runner_up(
    peaks: list[tuple[float, FloatArray, float]], exclusion_m: float
) -> tuple[FloatArray, float, float]:
    """The best of the rotations' peaks (pose, score) and the best score farther than
    ``exclusion_m`` from it: another rotation's top, or the best one's own best elsewhere."""
    best_score, best_pose, _ = max(peaks, key=lambda peak: peak[0])
    runner_up = 0.0
    for top, pose, elsewhere in peaks:
        far = float(np.hypot(*(pose[:2] - best_pose[:2]))) > exclusion_m
        runner_up = max(runner_up, top if far else elsewhere)
    return best_pose, best_score, runner_up


def match_loop_wide(
    submap: Submap, scan: FloatArray, guess: FloatArray, window: tuple[float, float]
) -> LoopMatch | None:
    """:func:`match_loop` over a window (m, rad) wider than the settings' search window or than
    _COARSE_FIRST_ABOVE_M: a coarse search over all of it, refused when its peak is not unique,
    then the settings' search and checks within ±2 coarse cells and ±2 angle steps of the coarse
    peak. A narrower window is searched by :func:`match_loop` alone."""
    s = submap.settings
    if window[0] <= min(s.window_m, _COARSE_FIRST_ABOVE_M) and window[1] <= s.window_rad:
        return match_loop(submap, scan, guess, window)
    if len(scan) > s.max_scan_points:
        scan = scan[np.linspace(0, len(scan) - 1, s.max_scan_points).astype(np.intp)]
    if len(scan) < 20:
        return None
    coarse, score, runner_up = submap.coarse_search(scan, guess, window[0], window[1])
    if score < s.min_score or runner_up > s.max_peak_ratio * score:
        return None
    return match_loop(submap, scan, coarse, (2 * _COARSE_RESOLUTION_M, 2 * s.angle_step_rad))


def _pointwise_scores(
    scan: FloatArray,
    guess: FloatArray,
    yaw: float,
    field: NDArray[np.float32],
    origin: tuple[float, float],
    res: float,
    half: int,
) -> NDArray[np.float32]:
    """kernels.cell_correlation in numpy (where numba is absent): the mean field value of the
    scan at ``guess``'s position and ``yaw``, shifted by every translation of ±``half`` cells."""
    moved = transform_points(np.array([guess[0], guess[1], yaw]), scan)
    cols = np.floor((moved[:, 0] - origin[0]) / res).astype(np.intp)
    rows = np.floor((moved[:, 1] - origin[1]) / res).astype(np.intp)
    shifts = np.arange(-half, half + 1)
    r = rows[:, None, None] + shifts[None, :, None]
    c = cols[:, None, None] + shifts[None, None, :]
    inside = (r >= 0) & (c >= 0) & (r < field.shape[0]) & (c < field.shape[1])
    values = np.where(
        inside, field[np.clip(r, 0, field.shape[0] - 1), np.clip(c, 0, field.shape[1] - 1)], 0.0
    )
    return (values.sum(axis=0) / len(scan)).astype(np.float32)


def submap_points_and_normals(
    keyframe_points: list[FloatArray], keyframe_normals: list[FloatArray], poses: FloatArray, centre: int
) -> tuple[FloatArray, FloatArray]:
    """:func:`submap_points` and :func:`submap_normals` together, in one compiled pass where numba
    is present (the same numbers: the frames' and turns' cosines and sines from numpy, the same
    arithmetic per return)."""
    if not loop_kernels.AVAILABLE:
        return submap_points(keyframe_points, poses, centre), submap_normals(keyframe_normals, poses, centre)
    frames = relative(poses[centre], poses)
    turns = wrap_angle(poses[:, 2] - poses[centre, 2])
    starts = np.zeros(len(keyframe_points) + 1, dtype=np.int64)
    starts[1:] = np.cumsum([len(p) for p in keyframe_points])
    return loop_kernels.submap_returns(
        np.ascontiguousarray(np.concatenate(keyframe_points), dtype=np.float64),
        np.ascontiguousarray(np.concatenate(keyframe_normals), dtype=np.float64),
        starts,
        np.ascontiguousarray(frames, dtype=np.float64),
        np.cos(frames[:, 2]),
        np.sin(frames[:, 2]),
        np.cos(turns),
        np.sin(turns),
    )


def submap_points(keyframe_points: list[FloatArray], poses: FloatArray, centre: int) -> FloatArray:
    """Returns of the keyframes with ``poses`` (K, 3) moved into keyframe ``centre``'s frame."""
    frames = relative(poses[centre], poses)
    return np.concatenate([transform_points(f, p) for f, p in zip(frames, keyframe_points, strict=True)])


def submap_normals(keyframe_normals: list[FloatArray], poses: FloatArray, centre: int) -> FloatArray:
    """The keyframes' return normals (:func:`scan_normals`) rotated into keyframe ``centre``'s
    frame, in the order of :func:`submap_points`."""
    turns = wrap_angle(poses[:, 2] - poses[centre, 2])
    rotated = []
    for turn, n in zip(turns, keyframe_normals, strict=True):
        c, s = np.cos(turn), np.sin(turn)
        rotated.append(np.stack([c * n[:, 0] - s * n[:, 1], s * n[:, 0] + c * n[:, 1]], axis=-1))
    return np.concatenate(rotated)


def _information_in_measurement_frame(information: FloatArray, z: FloatArray) -> FloatArray:
    """The ICP Hessian is on the query's pose in the candidate's frame; the pose graph's error is
    e = diag(R_zᵀ, 1)(q − z) (posegraph module), so its information is B Ω Bᵀ with B = diag(R_zᵀ, 1)."""
    c, s = np.cos(z[2]), np.sin(z[2])
    rotation = np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])
    rotated = rotation @ information @ rotation.T
    return 0.5 * (rotated + rotated.T)


def scan_normals(points: FloatArray, half_window: int = 3, max_gap_m: float = 0.3) -> FloatArray:
    """Unit surface normals of one scan's returns (N, 2, in beam order) from the scatter of each
    return's neighbours along the scan (±``half_window`` returns, those within ``max_gap_m`` of
    it), as point-to-line ICP takes them from the reference scan (Censi 2008). Computed once per
    keyframe and moved with it, so a submap needs no neighbour search of its own. NaN where fewer
    than two neighbours are that close (the submap then finds the normal among its points): on
    the 180-beam SICK scans of ACES such returns, given an arbitrary normal, lost its loops."""
    count = len(points)
    if count < 3:
        return np.full((count, 2), np.nan)
    if loop_kernels.AVAILABLE:
        return loop_kernels.scan_normals(
            np.ascontiguousarray(points, dtype=np.float64), half_window, max_gap_m
        )
    offsets = np.arange(-half_window, half_window + 1)
    unclipped = np.arange(count)[:, None] + offsets[None, :]
    index = np.clip(unclipped, 0, count - 1)
    patch = points[index] - points[:, None, :]
    # Past either end of the scan the window repeats the end return: those do not count.
    inside = (unclipped >= 0) & (unclipped < count)
    near = ((np.hypot(patch[..., 0], patch[..., 1]) <= max_gap_m) & inside).astype(np.float64)
    weight = near.sum(axis=1, keepdims=True)
    mean = np.einsum("nk,nkd->nd", near, patch) / weight
    centred = (patch - mean[:, None, :]) * near[..., None]
    sxx = np.einsum("nk,nk->n", centred[..., 0], centred[..., 0])
    syy = np.einsum("nk,nk->n", centred[..., 1], centred[..., 1])
    sxy = np.einsum("nk,nk->n", centred[..., 0], centred[..., 1])
    direction = 0.5 * np.arctan2(2.0 * sxy, sxx - syy)
    normals = np.stack([-np.sin(direction), np.cos(direction)], axis=-1)
    normals[weight[:, 0] < 3] = np.nan
    return normals


def _normals(
    points: FloatArray, tree: cKDTree | None, neighbours: int = 6, at: NDArray[np.intp] | None = None
) -> FloatArray:
    """Unit normals of the surface through each point (or the points ``at``) from its nearest
    neighbours' scatter; ``tree`` a k-d tree of the points, or None to find the neighbours of
    the points ``at`` in a compiled search of square cells (the same neighbours: a submap's
    k-d tree of ~1200 points, built for the ~250 returns its keyframes' scans left without a
    normal, took ~0.35 ms and its query ~0.25 ms; the compiled search ~0.1 ms)."""
    k = min(neighbours, len(points))
    if tree is None and at is not None and loop_kernels.AVAILABLE:
        index = loop_kernels.nearest_k(points, np.ascontiguousarray(at, dtype=np.intp), k, _NEIGHBOUR_CELL_M)
    else:
        if tree is None:
            tree = cKDTree(points, balanced_tree=False, compact_nodes=False)
        _, index = tree.query(points if at is None else points[at], k=k)
    patch = points[index] - points[index].mean(axis=1, keepdims=True)
    sxx = np.einsum("nk,nk->n", patch[:, :, 0], patch[:, :, 0])
    syy = np.einsum("nk,nk->n", patch[:, :, 1], patch[:, :, 1])
    sxy = np.einsum("nk,nk->n", patch[:, :, 0], patch[:, :, 1])
    # The scatter's major axis (closed form for 2×2) is the surface direction; the normal is
    # perpendicular to it.
    direction = 0.5 * np.arctan2(2.0 * sxy, sxx - syy)
    return np.stack([-np.sin(direction), np.cos(direction)], axis=-1)


def _cell_index(points: FloatArray, cell_size: float) -> _CellIndex:
    """Points bucketed in square cells of side ``cell_size`` as the compiled nearest-point search
    takes them (kernels.nearest_in_sparse_cells): the occupied cells' ids (row · columns +
    column, sorted), where each one's run starts, point indices in cell order, the cells' origin
    (x, y), cell size, columns and rows."""
    origin = points.min(axis=0) - cell_size
    extent = (points.max(axis=0) - origin) / cell_size + 2
    if loop_kernels.AVAILABLE and float(extent[0]) * float(extent[1]) < 4e6:  # a counting sort's cells
        ids, run_starts, order, columns, rows = loop_kernels.cell_index(
            points, float(origin[0]), float(origin[1]), float(cell_size)
        )
        return (
            ids,
            run_starts,
            order,
            float(origin[0]),
            float(origin[1]),
            float(cell_size),
            int(columns),
            int(rows),
        )
    cells = np.floor((points - origin) / cell_size).astype(np.int64)
    columns = int(cells[:, 0].max()) + 2
    rows = int(cells[:, 1].max()) + 2
    flat = cells[:, 1] * columns + cells[:, 0]
    order = np.argsort(flat, kind="stable").astype(np.int64)
    ids, starts = np.unique(flat[order], return_index=True)
    starts = np.append(starts, len(flat)).astype(np.int64)
    return (
        ids.astype(np.int64),
        starts,
        order,
        float(origin[0]),
        float(origin[1]),
        float(cell_size),
        columns,
        rows,
    )
