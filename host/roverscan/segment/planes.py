"""RANSAC plane segmentation of a map cloud into floor, ceiling, walls and other planes.

The steps (the seed segments with RANSAC in MATLAB; this is its reproducible form):

1. Iterative RANSAC (seeded, our own: ``_ransac_plane``; the same cloud gives the same planes):
   find the largest plane in the points not yet assigned, take its inliers out, repeat until
   what remains is small or the largest plane left is below the minimum support. RANSAC runs on
   a random subset of at most
   ``ransac_sample_points``; inliers are then selected among all remaining points.
2. Each RANSAC plane is refined by least squares (SVD of the centred inliers) with an adaptive
   inlier band of three robust standard deviations, so the far, noisier returns of an RPLidar
   (about 1 % of range) are neither cut off nor left behind as a parallel ghost plane.
3. Coplanar fragments (normals within ``merge_angle_deg``, offsets within ``merge_offset_m``)
   are merged and refitted.
4. Classification: near-horizontal planes are floor (the lowest large one), ceiling (the highest
   large one) or other; near-vertical planes are walls; the rest are other. Walls are refitted
   plumb (normal in the x–y plane) unless ``plumb_walls`` is off: the SLAM frame is level, and
   the vertical prior removes the tilt a plane fitted to a few vertical scan lines can pick up.
5. Rows: a wall the vertical lidar never swept (an end wall the rover drove at head on and
   stopped in front of) is one row of horizontal-lidar returns at the scanner's height. The
   returns measured from near (datasheet σ, ``Cloud.range_sigma_m``) that no plane took, or that
   a far face or the plane at the scanner's height took, are searched for straight rows by 2D
   RANSAC; each row of at least a metre becomes a plumb wall plane (``Plane.horizontal_row``),
   unless its line carries on past one of its ends, not at a corner, in the other horizontal-lidar
   returns (a room face beside a door, measured from near in the doorway only).

A plane is stored as a unit normal n and an offset d with n · p = d for points p on it; floor and
ceiling normals point up (+z).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

import numpy as np
from numpy.typing import NDArray

from roverscan.cloud.build import Cloud, PointSource
from roverscan.errors import RoverscanError
from roverscan.progress import ProgressCallback
from roverscan.segment.paths import FOOTPRINT_RADIUS_M, near_paths

FloatArray = NDArray[np.float64]
IndexArray = NDArray[np.int64]

UP = np.array([0.0, 0.0, 1.0])


class PlaneKind(StrEnum):
    """What a plane is in the building."""

    FLOOR = "floor"
    CEILING = "ceiling"
    WALL = "wall"
    OTHER = "other"


@dataclass(frozen=True)
class SegmentationParams:
    """Tuning of the segmentation; defaults suit 2 cm voxel clouds from RPLidar A1 scans."""

    distance_threshold_m: float = 0.03  # RANSAC inlier distance
    ransac_iterations: int = 1000
    ransac_sample_points: int = 20_000
    min_band_m: float = 0.005  # the refined inlier band is never narrower than this ...
    max_band_m: float = 0.08  # ... nor wider than this
    min_plane_points: int = 200
    min_plane_fraction: float = 0.001  # of the whole cloud; the larger of the two limits applies
    stop_remaining_fraction: float = 0.002
    max_planes: int = 80
    # RANSAC planes in a row without a large enough connected patch before the search ends: walls seen
    # only from far (academic block end walls, 11 m) come after up to ~10 such (5 lost them).
    max_failed_attempts: int = 12
    connectivity_cell_m: float = 0.1  # grid in the plane on which inliers must connect
    min_patch_points: int = 50  # inliers of one connected patch, to be a surface
    horizontal_tolerance_deg: float = 10.0
    vertical_tolerance_deg: float = 10.0
    merge_angle_deg: float = 3.0
    merge_offset_m: float = 0.05
    large_horizontal_fraction: float = 0.2  # of the biggest horizontal plane, to be floor/ceiling
    min_room_height_m: float = 1.0  # floor and ceiling are at least this far apart
    plumb_walls: bool = True
    # A wall plane whose points were seen from both its sides (the cloud's view directions) is
    # split into one plane per side when each side holds this share of its points.
    split_by_view: bool = True
    split_min_share: float = 0.2
    split_min_sigma_m: float = 0.01  # only planes this noisy (robust σ of their points) are split
    # Walls seen by the horizontal lidar alone (one row of returns at the scanner's height: an end
    # wall the rover approaches head on and never turns in front of) are fitted as plumb planes to
    # their row: a line of at least this many points and this length, with gaps below row_gap_m.
    row_walls: bool = True
    # Only returns measured from near (the cloud's mean datasheet σ per point, ``Cloud.range_sigma_m``)
    # form rows: a wall the rover drove up to; walls seen only from far through doors are a scatter.
    max_row_sigma_m: float = 0.005
    row_distance_m: float = 0.01  # 2D RANSAC inlier distance of a row hypothesis
    row_iterations: int = 400
    min_row_points: int = 40
    min_row_length_m: float = 1.0
    row_gap_m: float = 0.25
    # A row is the surface only when it holds this share of the returns within row_scatter_m of
    # it: a thin strip through the thick scatter of a wall seen from far (σ 1 % of range) is not.
    min_row_share: float = 0.6
    # A row is a wall's own run only when its line does not carry on past either end of the run
    # for this long in the other horizontal-lidar returns (gaps below row_gap_m): the room face
    # beside a door, seen from near in the doorway and from farther along the room, is a piece of
    # a longer face there, not a wall of its own.
    max_row_continuation_m: float = 0.5
    # ... unless the face it is a piece of can be followed along the line in returns no wall
    # plane took (a room face seen by the horizontal lidar alone): the row is then the precise
    # piece, which places it and alone is labelled with it, bounded by the farther returns along
    # the face, which give its extent and heading (``Plane.reach``).
    extend_row_pieces: bool = True
    # A piece so followed is a straight run (min_row_share) of at least this many precise returns
    # over at least this length: a room face beside a door is 45-71 returns over 0.9-1 m, an outer
    # wall seen near the far end of a room 15-18 over 0.26-0.35 m; the other rover at a meeting
    # left 4 over 0.51 m.
    min_row_piece_length_m: float = 0.25
    min_row_piece_points: int = 10
    # No row is drawn through returns this close to a rover's path (``segment_planes(paths_xy=)``).
    rover_footprint_m: float = FOOTPRINT_RADIUS_M
    row_scatter_m: float = 0.1
    max_row_failures: int = 8
    # Rows are also searched among the near returns of far faces: vertical planes whose members
    # spread by this much or more across them (robust σ); a row found there leaves the far face.
    row_in_far_face_sigma_m: float = 0.01
    # A plane's spread, wherever it tells a far face, is taken in stretches this long along the
    # wall (the median of theirs): a near wall drawn slightly bowed by the poses spreads over its
    # whole length as a far face does, but not over a metre of it.
    far_face_stretch_m: float = 1.0
    # A wall's final fit keeps only the points whose distance from it is within this many of their
    # own datasheet range σ (``Cloud.range_sigma_m``), that σ taken no smaller than
    # consistency_floor_m: a far face's plane can hold precise returns of something else inside
    # its band (a door's jamb faces, swept from near, spanning the wall's thickness behind it),
    # which pull it off the face they are not on.
    consistent_fit: bool = True
    shared_edge_margin_m: float = 0.2  # a plane shares the points in its band this far beyond its extent
    # Parallel wall planes seen from the same side, overlapping along the wall and no further apart
    # than this many times their points' spread across them (robust σ, both at least
    # same_surface_min_sigma_m), are one far face whose range noise RANSAC cut into slices.
    merge_same_surface: bool = True
    same_surface_k: float = 3.0
    same_surface_min_sigma_m: float = 0.01
    # Slices of a face seen from 6–8 m (σ 6–8 cm) lie up to 0.18 m apart (new building, seed 7).
    same_surface_max_m: float = 0.2
    consistency_k: float = 3.0
    consistency_floor_m: float = 0.01
    # A far face (a wall plane whose members spread by far_face_sigma_m or more, robust σ in
    # stretches of far_face_stretch_m along the wall) is
    # fitted, last, to its whole layer of returns: every point within its members' extent, seen
    # from its side, that no other plane holds but the scanner-height plane and parallel walls, within
    # consistency_k of its own σ across the plane (iterated), not only to its band.
    whole_layer_fit: bool = True
    far_face_sigma_m: float = 0.01
    far_face_parallel_deg: float = 10.0  # wall planes this parallel may hold parts of its layer
    # A far face seen by the horizontal lidar alone is a layer of returns at the scanner's height,
    # which the scanner-height plane holds: straight runs of its far returns (far_face_sigma_m or
    # more), within far_strip_k of their σ of a line, seen from one side, at least this long and
    # this many, become wall planes of their own.
    far_strips: bool = True
    far_strip_k: float = 2.5
    far_strip_min_points: int = 300
    far_strip_min_length_m: float = 2.0
    far_strip_gap_m: float = 0.5
    far_strip_min_side_share: float = 0.9
    seed: int = 0


@dataclass
class Plane:
    """One plane: n · p = offset_m, its inliers and its extent along two in-plane axes."""

    normal: FloatArray
    offset_m: float
    kind: PlaneKind
    inliers: IndexArray
    centroid: FloatArray
    axes: FloatArray  # (2, 3): in-plane unit axes u, v (for walls: along the wall, up)
    extent: FloatArray  # (4,): u_min, u_max, v_min, v_max of the inliers, metres
    rms_m: float
    # Fitted to the horizontal lidar's row alone (taken plumb): its extent up the wall is one row.
    horizontal_row: bool = False
    # A row followed along its face (``extend_row_pieces``): the farther returns there, which
    # bound it and give its heading but are not labelled with it. They count in ``extent`` and in
    # the plane's wall segments.
    reach: IndexArray | None = None
    # Fitted to the far returns of the horizontal lidar alone (``far_strips``): a far face at the
    # scanner's height, one row high.
    far_strip: bool = False

    @property
    def size_m(self) -> tuple[float, float]:
        """Extent along u and along v."""
        return float(self.extent[1] - self.extent[0]), float(self.extent[3] - self.extent[2])

    def signed_distance(self, points: FloatArray) -> FloatArray:
        """Signed distance of points (N, 3) from the plane, positive on the normal's side."""
        return np.asarray(points) @ self.normal - self.offset_m

    def summary(self) -> dict[str, Any]:
        """The plane as plain numbers, for reports."""
        u, v = self.size_m
        return {
            "kind": str(self.kind),
            "normal": [round(float(c), 5) for c in self.normal],
            "offset_m": round(self.offset_m, 4),
            "points": len(self.inliers),
            "size_m": [round(u, 3), round(v, 3)],
            "centroid_m": [round(float(c), 3) for c in self.centroid],
            "rms_m": round(self.rms_m, 4),
            **({"seen_by": "horizontal lidar row"} if self.horizontal_row else {}),
            **({"seen_by": "horizontal lidar from far"} if self.far_strip else {}),
        }


@dataclass
class Segmentation:
    """The planes found and, per input point, the index of its plane (−1: none)."""

    planes: list[Plane]
    labels: IndexArray
    reason: str = ""  # why nothing (or no floor/ceiling) was found, when that happens
    params: SegmentationParams = field(default_factory=SegmentationParams)

    def of_kind(self, kind: PlaneKind) -> list[Plane]:
        """The planes of one kind, largest first."""
        return [p for p in self.planes if p.kind == kind]

    @property
    def floor(self) -> Plane | None:
        """The floor plane, if one was found."""
        return next(iter(self.of_kind(PlaneKind.FLOOR)), None)

    @property
    def ceiling(self) -> Plane | None:
        """The ceiling plane, if one was found."""
        return next(iter(self.of_kind(PlaneKind.CEILING)), None)

    def point_kinds(self) -> NDArray[np.str_]:
        """The kind of every input point ('' for points on no plane)."""
        names = np.array([str(p.kind) for p in self.planes] + [""])
        return names[self.labels]  # label −1 picks the trailing ''


def fit_plane(points: FloatArray, plumb: bool = False) -> tuple[FloatArray, float, float]:
    """Least-squares plane through points (total least squares): (normal, offset, rms).

    With ``plumb`` the normal is constrained to the x–y plane (a vertical plane): the 2D line
    through the points' x, y is fitted instead.
    """
    p = np.asarray(points, dtype=np.float64)
    centroid = p.mean(axis=0)
    centred = p - centroid
    # The normal is the direction of least spread: the smallest right singular vector of the
    # centred points, taken as the eigenvector of their 3×3 (or 2×2) scatter matrix, which is the
    # same vector at a fraction of an SVD's cost on millions of points.
    if plumb:
        _, vectors = np.linalg.eigh(centred[:, :2].T @ centred[:, :2])
        normal = np.array([vectors[0, 0], vectors[1, 0], 0.0])
    else:
        _, vectors = np.linalg.eigh(centred.T @ centred)
        normal = vectors[:, 0].copy()
    normal /= np.linalg.norm(normal)
    residuals = centred @ normal
    return normal, float(centroid @ normal), float(np.sqrt(np.mean(residuals**2)))


# RANSAC stops early once a plane this likely to be the best has been seen (open3d's default).
_RANSAC_CONFIDENCE = 0.99999999
_RANSAC_BATCH = 50


def _ransac_plane(
    points: FloatArray, params: SegmentationParams, rng: np.random.Generator
) -> tuple[FloatArray, float]:
    """The plane through three points with the most inliers, refitted to them by least squares.

    The hypotheses are drawn from ``rng`` and scored in their drawing order, in batches, so the
    same points and generator give the same plane on any machine and thread count (open3d's
    multithreaded ``segment_plane`` does not: its threads share one generator and stop early at
    whichever iteration a thread reaches, so two runs differ). It stops early as open3d does: once
    the iterations done reach log(1 - p) / log(1 - fitness³) for the best fitness so far.
    """
    p = np.asarray(points, dtype=np.float64)
    n = len(p)
    centre = p.mean(axis=0)
    centred = p - centre
    q = np.ascontiguousarray(centred.T, dtype=np.float32)
    triples = rng.integers(0, n, size=(params.ransac_iterations, 3))
    a, b, c = centred[triples[:, 0]], centred[triples[:, 1]], centred[triples[:, 2]]
    normals = np.cross(b - a, c - a)
    length = np.linalg.norm(normals, axis=1)
    valid = length > 1e-12
    normals[valid] /= length[valid, None]
    offsets = np.einsum("ij,ij->i", normals, a)
    normals32 = normals.astype(np.float32)
    offsets32 = offsets.astype(np.float32)
    threshold = np.float32(params.distance_threshold_m)
    best, best_count = -1, 0
    required = float(params.ransac_iterations)
    done = 0
    while done < min(required, params.ransac_iterations):
        batch = np.arange(done, min(done + _RANSAC_BATCH, params.ransac_iterations))
        batch = batch[valid[batch]]
        done += _RANSAC_BATCH
        if not len(batch):
            continue
        nb = normals32[batch]
        d = np.outer(q[0], nb[:, 0])
        d += np.outer(q[1], nb[:, 1])
        d += np.outer(q[2], nb[:, 2])
        d -= offsets32[batch]
        np.abs(d, out=d)
        counts = np.count_nonzero(d < threshold, axis=0)
        top = int(np.argmax(counts))
        if counts[top] > best_count:
            best, best_count = int(batch[top]), int(counts[top])
            fitness = best_count / n
            if fitness >= 1.0:
                break
            miss = 1.0 - fitness**3
            if 0.0 < miss < 1.0:
                required = np.log(1.0 - _RANSAC_CONFIDENCE) / np.log(miss)
    if best < 0:
        return UP.copy(), float(centre[2])
    inliers = np.abs(centred @ normals[best] - offsets[best]) < params.distance_threshold_m
    if np.count_nonzero(inliers) < 3:
        return normals[best], float(offsets[best] + centre @ normals[best])
    normal, offset, _ = fit_plane(centred[inliers])
    return normal, offset + float(centre @ normal)


def _refine(
    points: FloatArray, pool: IndexArray, normal: FloatArray, offset: float, params: SegmentationParams
) -> tuple[FloatArray, float, IndexArray, IndexArray]:
    """Refit a RANSAC plane by SVD with an adaptive band: (normal, offset, fit set, removal set)."""
    candidates = points[pool]
    band = params.distance_threshold_m
    fit_mask = np.abs(candidates @ normal - offset) < band
    for _ in range(3):
        if np.count_nonzero(fit_mask) < 3:
            break
        normal, offset, _ = fit_plane(candidates[fit_mask])
        residual = np.abs(candidates @ normal - offset)
        sigma = 1.4826 * float(np.median(residual[fit_mask]))
        band = float(np.clip(3.0 * sigma, params.min_band_m, params.max_band_m))
        fit_mask = residual < band
    # Members reach 1.5 bands (4.5 sigma): the tails left outside would form a ghost plane.
    removal_mask = np.abs(candidates @ normal - offset) < max(1.5 * band, params.distance_threshold_m)
    return normal, offset, pool[fit_mask], pool[removal_mask]


def _orient(normal: FloatArray) -> FloatArray:
    """A canonical sign: up for horizontal-ish planes, else the largest horizontal component positive."""
    if abs(normal[2]) > np.hypot(normal[0], normal[1]):
        return normal if normal[2] > 0 else -normal
    key = normal[0] if abs(normal[0]) >= abs(normal[1]) else normal[1]
    return normal if key > 0 else -normal


def _connected_region(
    points: FloatArray,
    pool: IndexArray,
    normal: FloatArray,
    offset: float,
    params: SegmentationParams,
    min_points: int,
    largest_only: bool = False,
) -> IndexArray:
    """The pool points near a plane that lie in its connected patches of ``min_patch_points`` or more.

    With ``largest_only``, the points of the best-supported patch only.

    The points within ``max_band_m`` of the plane are binned on a grid of ``connectivity_cell_m``
    in the plane; 8-connected occupied cells form patches. Patches whose inliers (within the
    RANSAC distance) are fewer than ``min_patch_points`` are scattered returns, not a surface; a
    patch may be one scan line (a vertical scan across an end wall while the rover turns).
    """
    from scipy import ndimage

    distance = np.abs(points[pool] @ normal - offset)
    close = distance < params.max_band_m
    near = pool[close]
    if len(near) < min_points:
        return near[:0]
    inlier = distance[close] < params.distance_threshold_m
    u = np.cross(UP if abs(normal[2]) < 0.9 else np.array([1.0, 0.0, 0.0]), normal)
    u /= np.linalg.norm(u)
    v = np.cross(normal, u)
    uv = points[near] @ np.column_stack((u, v))
    cell = params.connectivity_cell_m
    span = uv.max(axis=0) - uv.min(axis=0)
    cell = max(cell, float(np.sqrt(span[0] * span[1] / 2.0e7)))  # keep the grid ≤ 20 M cells
    ij = np.floor((uv - uv.min(axis=0)) / cell).astype(np.int64)
    grid = np.zeros(tuple(ij.max(axis=0) + 1), dtype=bool)
    grid[ij[inlier, 0], ij[inlier, 1]] = True
    patches, count = ndimage.label(grid, structure=np.ones((3, 3), dtype=bool))
    patch_of = patches[ij[:, 0], ij[:, 1]]
    support = np.bincount(patch_of[inlier], minlength=count + 1)
    support[0] = 0
    if largest_only:
        best = int(np.argmax(support))
        return near[patch_of == best] if support[best] > 0 else near[:0]
    return near[support[patch_of] >= min(params.min_patch_points, min_points)]


def _spans_an_area(points: FloatArray) -> bool:
    """Whether points spread over an area (not along one line), so they fix a plane's tilt."""
    if len(points) < 3:
        return False
    spread = np.linalg.svd(points - points.mean(axis=0), compute_uv=False) / np.sqrt(len(points))
    return bool(spread[1] > max(0.05, 3.0 * spread[2]))


@dataclass
class _Fragment:
    normal: FloatArray
    offset: float
    fit: IndexArray  # points the least-squares fit uses
    members: IndexArray  # every point labelled with this plane
    horizontal_row: bool = False  # a plumb plane through one row of horizontal-lidar returns
    reach: IndexArray | None = None  # farther returns along a row's face: its extent, no label
    # The points its rms is taken over when not its fit: a far face fitted to its whole layer is
    # as rough as its own labelled points, not as the layer's far tails.
    rms_of: IndexArray | None = None
    far_strip: bool = False  # through the far returns of the horizontal lidar alone


def _extract(
    points: FloatArray,
    params: SegmentationParams,
    progress: ProgressCallback | None,
    may_hypothesise: NDArray[np.bool_],
) -> list[_Fragment]:
    """Iterative RANSAC with connected patches and refinement (steps 1–3 of the module text)."""
    n = len(points)
    rng = np.random.default_rng(params.seed)
    ransac_rng = np.random.default_rng([params.seed, 2])
    min_points = max(params.min_plane_points, int(params.min_plane_fraction * n))
    pool = np.arange(n, dtype=np.int64)
    fragments: list[_Fragment] = []
    failures = 0
    while len(fragments) < params.max_planes:
        candidates = pool[may_hypothesise[pool]]
        if len(candidates) <= max(params.stop_remaining_fraction * n, min_points):
            break
        if len(candidates) > params.ransac_sample_points:
            sample = np.sort(rng.choice(candidates, params.ransac_sample_points, replace=False))
        else:
            sample = candidates
        normal, offset = _ransac_plane(points[sample], params, ransac_rng)
        # The RANSAC plane can string together separate faces of one orientation (two pillar
        # sides, a window reveal) at a slight tilt. Its best connected patch alone fixes the
        # plane, when that patch spans an area; then every patch near that plane joins it.
        seed = _connected_region(points, pool, normal, offset, params, min_points, largest_only=True)
        if len(seed) >= params.min_patch_points and _spans_an_area(points[seed]):
            normal, offset, _, _ = _refine(points, seed, normal, offset, params)
        region = _connected_region(points, pool, normal, offset, params, min_points)
        members = region[:0]
        if len(region) >= min_points:
            normal, offset, fit, members = _refine(points, region, normal, offset, params)
        if len(members) < min_points:
            # The best plane left is scattered points, not a surface (e.g. the far tail of a
            # noisy ceiling): its points no longer seed hypotheses; after a few such, stop.
            failures += 1
            if failures >= params.max_failed_attempts:
                break
            scattered = candidates[np.abs(points[candidates] @ normal - offset) < params.distance_threshold_m]
            may_hypothesise = may_hypothesise.copy() if failures == 1 else may_hypothesise
            may_hypothesise[scattered] = False
            continue
        failures = 0
        fragments.append(_Fragment(normal, offset, fit, members))
        keep = np.ones(n, dtype=bool)
        keep[members] = False
        pool = pool[keep[pool]]
        if progress:
            progress("segmentation", 0.9 * (1.0 - len(pool) / n))
    return fragments


def _line_hypotheses(xy: FloatArray, count: int, rng: np.random.Generator) -> tuple[FloatArray, FloatArray]:
    """``count`` 2D lines through random pairs of points: unit normals (count, 2) and offsets (count,)."""
    i, j = rng.integers(0, len(xy), (2, count))
    direction = xy[j] - xy[i]
    length = np.hypot(direction[:, 0], direction[:, 1])
    ok = length > 1e-6
    normals = np.column_stack([-direction[ok, 1], direction[ok, 0]]) / length[ok, None]
    return normals, np.einsum("ij,ij->i", normals, xy[i[ok]])


def _row_continuation(
    u_run: FloatArray, u_context: FloatArray, gap_m: float, closed: tuple[bool, bool] = (False, False)
) -> float:
    """How far the returns ``u_context`` (positions along a row's line) carry on past either end
    of the run ``u_run`` with gaps below ``gap_m``: the longer of the two continuations (m). An
    end marked ``closed`` (a corner: a wall crosses the line there) carries on nowhere."""
    start, end = float(u_run.min()), float(u_run.max())
    longest = 0.0
    ends = (np.sort(start - u_context[u_context < start]), np.sort(u_context[u_context > end] - end))
    for beyond, shut in zip(ends, closed, strict=True):
        reached = 0 if shut else _connected_count(beyond, gap_m)
        if reached:
            longest = max(longest, float(beyond[reached - 1]))
    return longest


def _connected_count(beyond: FloatArray, gap_m: float) -> int:
    """How many of the distances ``beyond`` an end (ascending, m) follow on from it with no gap of
    ``gap_m`` or more: the first, if nearer than ``gap_m``, then each one nearer than that to the last."""
    if len(beyond) == 0 or beyond[0] >= gap_m:
        return 0
    breaks = np.flatnonzero(np.diff(beyond) >= gap_m)
    return int(breaks[0]) + 1 if len(breaks) else len(beyond)


def _whole_face(
    indices: IndexArray,
    u: FloatArray,
    run_u: FloatArray,
    closed: tuple[bool, bool],
    extendable: NDArray[np.bool_],
    gap_m: float,
) -> IndexArray | None:
    """The returns of the face a row's run is a piece of: those of ``indices`` (positions ``u``
    along the run's line) that ``extendable`` marks, followed from the run's ends outwards while
    consecutive returns lie within ``gap_m`` (not past a ``closed`` end: a corner); None when the
    face carries on past neither end."""
    ok = extendable[indices]
    idx, pos = indices[ok], u[ok]
    order = np.argsort(pos)
    idx, pos = idx[order], pos[order]
    lo, hi = float(run_u.min()), float(run_u.max())
    start, end = lo, hi
    if not closed[0]:
        before = pos[pos < lo][::-1]
        reached = _connected_count(lo - before, gap_m)
        start = float(before[reached - 1]) if reached else lo
    if not closed[1]:
        after = pos[pos > hi]
        reached = _connected_count(after - hi, gap_m)
        end = float(after[reached - 1]) if reached else hi
    if start == lo and end == hi:
        return None
    return idx[(pos >= start) & (pos <= end)]


def _corner(
    points: FloatArray,
    walls: list[_Fragment],
    end_xy: FloatArray,
    normal2: FloatArray,
    params: SegmentationParams,
) -> bool:
    """Whether one of ``walls`` (vertical planes) runs across a row's line at its end ``end_xy``:
    it crosses the line at 45° or more, passes within ``row_gap_m`` of the end, and has points
    within ``row_gap_m`` of where it crosses."""
    cos_limit = np.cos(np.radians(45.0))
    for f in walls:
        n2 = f.normal[:2]
        length = float(np.linalg.norm(n2))
        if length < 0.9 or abs(float(n2 @ normal2)) / length > cos_limit:
            continue
        n2 = n2 / length
        miss = float(end_xy @ n2) - f.offset / length
        if abs(miss) > params.row_gap_m:
            continue
        cross = end_xy - miss * n2
        if np.any(np.linalg.norm(points[f.members, :2] - cross, axis=1) < params.row_gap_m):
            return True
    return False


def _row_walls(
    points: FloatArray,
    candidates: IndexArray,
    params: SegmentationParams,
    rng: np.random.Generator,
    context: IndexArray | None = None,
    crossing: list[_Fragment] | None = None,
    extendable: NDArray[np.bool_] | None = None,
) -> list[_Fragment]:
    """Plumb wall planes through rows of horizontal-lidar returns that no plane took.

    A wall the vertical lidar never swept (the rover drives at it head on and stops) is one row
    of returns at the scanner's height: a line in x–y. Lines are found by 2D RANSAC
    (``row_distance_m``), refitted by least squares with a band of three robust σ (5 mm to 3 cm),
    and cut where the row has gaps of ``row_gap_m``; the longest run of at least
    ``min_row_length_m`` and ``min_row_points`` becomes a wall, a vertical plane through the line,
    when it holds ``min_row_share`` of the returns within ``row_scatter_m`` of the line along the
    run: a wall seen from near is a thin row, one seen only from far (σ several centimetres) a
    scatter in which RANSAC also finds thin, dense strips that are no surface. The search ends
    after ``max_row_failures`` lines in a row without such a run. With ``context`` (the indices
    of every horizontal-lidar return), a run whose line carries on past one of its ends for
    ``max_row_continuation_m`` or more in those returns (within ``row_scatter_m`` of the line) is
    a piece of a longer face measured from near at one place, not a wall's own row; an end where
    one of the ``crossing`` planes (the walls found before) runs across the line is a corner, and
    what lies past it (the same outer wall's face in the next room) is not counted.
    """
    context_xy = points[context, :2] if context is not None else None
    extendable = None if extendable is None else extendable.copy()
    pool = candidates
    fragments: list[_Fragment] = []
    failures = 0
    while len(pool) >= params.min_row_points and failures < params.max_row_failures:
        xy = points[pool, :2]
        sample = (
            xy
            if len(xy) <= params.ransac_sample_points
            else xy[rng.choice(len(xy), params.ransac_sample_points, replace=False)]
        )
        normals, offsets = _line_hypotheses(sample, params.row_iterations, rng)
        if len(normals) == 0:
            break
        support = np.count_nonzero(np.abs(sample @ normals.T - offsets) < params.row_distance_m, axis=0)
        best = int(np.argmax(support))
        normal2, offset = normals[best], float(offsets[best])
        band = params.row_distance_m
        for _ in range(3):
            near = np.abs(xy @ normal2 - offset) < band
            if np.count_nonzero(near) < 3:
                break
            normal3, offset, _ = fit_plane(points[pool[near]], plumb=True)
            normal2 = normal3[:2]
            residual = np.abs(xy @ normal2 - offset)
            sigma = 1.4826 * float(np.median(residual[near]))
            band = float(np.clip(3.0 * sigma, params.min_band_m, 3.0 * params.row_distance_m))
        on_line = np.flatnonzero(np.abs(xy @ normal2 - offset) < band)
        tangent = np.array([-normal2[1], normal2[0]])
        u = xy[on_line] @ tangent
        order = np.argsort(u)
        breaks = np.flatnonzero(np.diff(u[order]) > params.row_gap_m) + 1
        runs = np.split(order, breaks)
        longest = max(runs, key=lambda r: float(u[r].max() - u[r].min()) if len(r) else 0.0)
        run_length = float(u[longest].max() - u[longest].min()) if len(longest) else 0.0
        taken = np.zeros(len(pool), dtype=bool)
        share = 0.0
        if len(longest):
            all_u = xy @ tangent
            scatter = (np.abs(xy @ normal2 - offset) < max(params.row_scatter_m, band)) & (
                (all_u >= u[longest].min()) & (all_u <= u[longest].max())
            )
            share = len(longest) / max(int(np.count_nonzero(scatter)), 1)
        own = True
        if context_xy is not None and len(longest):
            beside = np.abs(context_xy @ normal2 - offset) < max(params.row_scatter_m, band)
            u_context = context_xy[beside] @ tangent
            foot = normal2 * offset
            run_u = u[longest]
            closed = (
                _corner(points, crossing or [], foot + tangent * float(run_u.min()), normal2, params),
                _corner(points, crossing or [], foot + tangent * float(run_u.max()), normal2, params),
            )
            continuation = _row_continuation(run_u, u_context, params.row_gap_m, closed)
            own = continuation < params.max_row_continuation_m
            # A piece is followed along its face only when it is shown to be a piece of a wall
            # face: straight and long enough in precise returns (min_row_piece_points,
            # min_row_piece_length_m), not a few returns that happen to lie in line with farther
            # ones; ``segment_planes`` has kept the returns where a rover drove out of both.
            piece_of_a_face = (
                len(longest) >= params.min_row_piece_points
                and run_length >= params.min_row_piece_length_m
                and share >= params.min_row_share
            )
            if (
                not own
                and piece_of_a_face
                and context is not None
                and extendable is not None
                and params.extend_row_pieces
            ):
                whole = _whole_face(context[beside], u_context, run_u, closed, extendable, params.row_gap_m)
                if whole is not None and len(whole) >= params.min_row_points:
                    piece = pool[on_line[longest]]
                    extended = np.union1d(piece, whole)
                    extendable[extended] = False
                    normal3, _, _ = fit_plane(points[extended], plumb=True)
                    normal = np.array([normal3[0], normal3[1], 0.0])
                    # The farther returns give the face's heading and bound it, but the precise
                    # piece alone places it and is labelled with it (they stay with whatever
                    # took them before).
                    fragments.append(
                        _Fragment(
                            normal,
                            float(points[piece].mean(axis=0) @ normal),
                            piece,
                            piece,
                            True,
                            np.setdiff1d(whole, piece),
                        )
                    )
                    failures = 0
                    taken[on_line[longest]] = True
                    pool = pool[~taken]
                    pool = pool[~np.isin(pool, extended)]
                    continue
        if (
            len(longest) >= params.min_row_points
            and run_length >= params.min_row_length_m
            and share >= params.min_row_share
            and own
        ):
            failures = 0
            members = pool[on_line[longest]]
            normal = np.array([normal2[0], normal2[1], 0.0])
            fragments.append(
                _Fragment(normal, float(points[members].mean(axis=0) @ normal), members, members, True)
            )
            taken[on_line[longest]] = True
        else:
            failures += 1
            taken[on_line] = True  # a scatter of returns along a line, not a wall: no more hypotheses
        pool = pool[~taken]
    return fragments


def _far_strips(
    points: FloatArray,
    candidates: IndexArray,
    sigma: FloatArray,
    view: FloatArray | None,
    params: SegmentationParams,
    rng: np.random.Generator,
) -> list[_Fragment]:
    """Plumb wall planes through straight runs of far horizontal-lidar returns (``far_strips``).

    A face the vertical lidar never swept, seen by the horizontal lidar from 5–8 m, is one layer
    of returns at the scanner's height, ±5–8 cm across (σ along the ray): a line in x–y through a
    scatter, which the scanner-height plane takes. Lines are found by 2D RANSAC with each return's
    own σ as its inlier distance (``far_strip_k`` of it, at least ``consistency_floor_m``), refitted
    to those within it, kept to the returns seen from the side most of them were seen from (the two
    faces of a partition are seen from opposite sides), and cut at gaps of ``far_strip_gap_m``;
    the longest run of at least ``far_strip_min_length_m`` and ``far_strip_min_points`` becomes a
    wall plane through the line.
    """
    pool = candidates
    fragments: list[_Fragment] = []
    failures = 0
    while len(pool) >= params.far_strip_min_points and failures < params.max_row_failures:
        xy = points[pool, :2]
        limit = params.far_strip_k * np.maximum(sigma[pool], params.consistency_floor_m)
        pick = (
            np.arange(len(pool))
            if len(pool) <= params.ransac_sample_points
            else rng.choice(len(pool), params.ransac_sample_points, replace=False)
        )
        normals, offsets = _line_hypotheses(xy[pick], params.row_iterations, rng)
        if len(normals) == 0:
            break
        support = np.count_nonzero(np.abs(xy[pick] @ normals.T - offsets) < limit[pick, None], axis=0)
        best = int(np.argmax(support))
        normal2, offset = normals[best], float(offsets[best])
        on_line = np.flatnonzero(np.abs(xy @ normal2 - offset) < limit)
        for _ in range(5):
            if len(on_line) < 3:
                break
            if view is not None:
                on_line = on_line[_seen_from_major_side(view[pool[on_line], :2], normal2)]
            if len(on_line) < 3:
                break
            normal3, offset, _ = fit_plane(points[pool[on_line]], plumb=True)
            normal2 = normal3[:2]
            on_line = np.flatnonzero(np.abs(xy @ normal2 - offset) < limit)
        if view is not None and len(on_line):
            major = _seen_from_major_side(view[pool[on_line], :2], normal2)
            one_sided = bool(np.count_nonzero(major) >= params.far_strip_min_side_share * len(on_line))
            on_line = on_line[major]
        else:
            one_sided = True
        tangent = np.array([-normal2[1], normal2[0]])
        u = xy[on_line] @ tangent
        order = np.argsort(u)
        runs = np.split(order, np.flatnonzero(np.diff(u[order]) > params.far_strip_gap_m) + 1)
        longest = max(runs, key=lambda r: float(u[r].max() - u[r].min()) if len(r) else 0.0)
        run_length = float(u[longest].max() - u[longest].min()) if len(longest) else 0.0
        taken = np.zeros(len(pool), dtype=bool)
        if (
            one_sided
            and len(longest) >= params.far_strip_min_points
            and run_length >= params.far_strip_min_length_m
        ):
            failures = 0
            members = pool[on_line[longest]]
            normal = np.array([normal2[0], normal2[1], 0.0])
            fragments.append(
                _Fragment(
                    normal, float(points[members].mean(axis=0) @ normal), members, members, far_strip=True
                )
            )
            taken[on_line[longest]] = True
        else:
            failures += 1
            taken[on_line] = True
        pool = pool[~taken]
    return fragments


def _seen_from_major_side(view_xy: FloatArray, normal2: FloatArray) -> NDArray[np.bool_]:
    """Which returns were seen from the side of a line (normal ``normal2``) that most of them were
    seen from (``view_xy``: their directions towards the lidar; ties go to the front)."""
    front = view_xy @ normal2 > 0.0
    return front if np.count_nonzero(front) * 2 >= len(front) else ~front


def _hand_over(fragments: list[_Fragment], to: list[_Fragment], n: int) -> None:
    """The points of the fragments ``to`` leave the members and fits of ``fragments`` (of ``n``
    points in all)."""
    moved = np.zeros(n, dtype=bool)
    for g in to:
        moved[g.members] = True
    for f in fragments:
        f.members = f.members[~moved[f.members]]
        f.fit = f.fit[~moved[f.fit]]


def _merge_coplanar(
    points: FloatArray, fragments: list[_Fragment], params: SegmentationParams
) -> list[_Fragment]:
    cos_limit = np.cos(np.radians(params.merge_angle_deg))
    merged = True
    while merged:
        merged = False
        for i in range(len(fragments)):
            for j in range(i + 1, len(fragments)):
                a, b = fragments[i], fragments[j]
                cos = float(a.normal @ b.normal)
                if abs(cos) < cos_limit:
                    continue
                # Offsets compared where the planes are: each centroid against the other plane.
                ca, cb = points[a.fit].mean(axis=0), points[b.fit].mean(axis=0)
                gap = max(abs(float(cb @ a.normal) - a.offset), abs(float(ca @ b.normal) - b.offset))
                if gap > params.merge_offset_m:
                    continue
                fit = np.concatenate([a.fit, b.fit])
                normal, offset, _ = fit_plane(points[fit])
                fragments[i] = _Fragment(normal, offset, fit, np.concatenate([a.members, b.members]))
                del fragments[j]
                merged = True
                break
            if merged:
                break
    return fragments


def _axes_and_extent(
    points: FloatArray, normal: FloatArray, kind: PlaneKind
) -> tuple[FloatArray, FloatArray]:
    if kind in (PlaneKind.FLOOR, PlaneKind.CEILING) or abs(normal[2]) > 0.9:
        xy = points[:, :2] - points[:, :2].mean(axis=0)
        _, _, vt = np.linalg.svd(xy, full_matrices=False)
        u = np.array([vt[0, 0], vt[0, 1], 0.0])
        u -= (u @ normal) * normal
    else:
        u = np.cross(UP, normal)
    u /= np.linalg.norm(u)
    v = np.cross(normal, u)
    pu, pv = points @ u, points @ v
    return np.vstack([u, v]), np.array([pu.min(), pu.max(), pv.min(), pv.max()])


def _classify(
    points: FloatArray, fragments: list[_Fragment], params: SegmentationParams
) -> tuple[list[PlaneKind], str]:
    cos_h = np.cos(np.radians(params.horizontal_tolerance_deg))
    sin_v = np.sin(np.radians(params.vertical_tolerance_deg))
    kinds = []
    for f in fragments:
        nz = abs(float(f.normal[2]))
        kinds.append(PlaneKind.OTHER if nz >= cos_h else (PlaneKind.WALL if nz <= sin_v else PlaneKind.OTHER))
    horizontal = [i for i, f in enumerate(fragments) if abs(float(f.normal[2])) >= cos_h]
    if not horizontal:
        return kinds, "no horizontal plane: neither floor nor ceiling found"
    biggest = max(len(fragments[i].members) for i in horizontal)
    large = [i for i in horizontal if len(fragments[i].members) >= params.large_horizontal_fraction * biggest]
    heights = {i: float(points[fragments[i].fit, 2].mean()) for i in large}
    lowest, highest = min(large, key=heights.__getitem__), max(large, key=heights.__getitem__)
    if heights[highest] - heights[lowest] >= params.min_room_height_m:
        kinds[lowest], kinds[highest] = PlaneKind.FLOOR, PlaneKind.CEILING
        return kinds, ""
    # One large horizontal plane: the floor if most of the cloud lies above it, else the ceiling.
    above = np.count_nonzero(points[:, 2] > heights[lowest])
    if above >= len(points) / 2:
        kinds[lowest] = PlaneKind.FLOOR
        return kinds, "no ceiling: one large horizontal plane only, below most points"
    kinds[lowest] = PlaneKind.CEILING
    return kinds, "no floor: one large horizontal plane only, above most points"


def _fit_fragment(points: FloatArray, fit: IndexArray, plumb: bool) -> tuple[FloatArray, float]:
    normal, _, _ = fit_plane(points[fit], plumb=plumb)
    normal = _orient(normal)
    return normal, float(points[fit].mean(axis=0) @ normal)


def _consistent_with_sigma(
    points: FloatArray,
    own: IndexArray,
    sigma: FloatArray,
    plumb: bool,
    params: SegmentationParams,
) -> tuple[IndexArray, FloatArray, float]:
    """The points of ``own`` that lie within ``consistency_k`` of their own σ across the plane fitted
    to them (iterated; at least ``consistency_floor_m``), and that plane (normal, offset)."""
    normal, offset = _fit_fragment(points, own, plumb)
    fit = own
    for _ in range(5):
        limit = params.consistency_k * np.maximum(sigma[own], params.consistency_floor_m)
        keep = own[np.abs(points[own] @ normal - offset) <= limit]
        if len(keep) < 3 or (len(keep) == len(fit) and np.array_equal(keep, fit)):
            break
        fit = keep
        normal, offset = _fit_fragment(points, fit, plumb)
    return fit, normal, offset


def _refit_unambiguous(
    points: FloatArray,
    fragments: list[_Fragment],
    kinds: list[PlaneKind],
    params: SegmentationParams,
    range_sigma: FloatArray | None = None,
    source: Any = None,
    view: FloatArray | None = None,
) -> None:
    """Final least-squares fit of every plane on the points that lie near it and near no other plane.

    Where two planes meet (floor and wall, wall and pillar side), the plane extracted first takes
    the other one's points within its inlier band, all on one side of it; that would pull it
    off by a millimetre or more. Points inside the bands of two planes are left out of both fits,
    which removes the bias symmetrically. Planes through horizontal-lidar rows keep their own
    fit and take no part: a row in line with a wall plane (returns beyond the patches the wall
    took) would otherwise take the wall's own points out of its fit (corridor width +0.01 →
    −2.73 cm, new building, seed 7). Neither does a plane at the scanner's own height (horizontal,
    made mostly of horizontal-lidar returns, with ``source``): every horizontal-lidar return
    within its extent lies in its band, so it took the horizontal returns of the far faces out
    of their fits, leaving their vertical-lidar returns and the precise returns of the door
    reveals behind them (new building, true path, seed 7: a room face 4 cm into its wall).
    """
    aside = [f.horizontal_row for f in fragments]
    if source is not None:
        horizontal = np.asarray(source) == PointSource.HORIZONTAL
        aside = [
            a or _at_scanner_height(f, horizontal, params) for a, f in zip(aside, fragments, strict=True)
        ]
    bands = []
    for f, kind in zip(fragments, kinds, strict=True):
        plumb = kind == PlaneKind.WALL and params.plumb_walls
        if f.reach is not None and len(f.reach):  # heading along the whole face, placed by the fit
            f.normal = _fit_fragment(points, np.union1d(f.fit, f.reach), plumb)[0]
            f.offset = float(points[f.fit].mean(axis=0) @ f.normal)
        else:
            f.normal, f.offset = _fit_fragment(points, f.fit, plumb)
        residual = np.abs(points[f.fit] @ f.normal - f.offset)
        sigma = 1.4826 * float(np.median(residual))
        bands.append(float(np.clip(3.0 * sigma, params.min_band_m, params.max_band_m)))
    near = np.zeros(len(points), dtype=np.int16)
    for f, kind, band, apart in zip(fragments, kinds, bands, aside, strict=True):
        if apart:
            continue
        inside = np.flatnonzero(np.abs(points @ f.normal - f.offset) < band)
        # Only where the plane is: within its members' extent along its axes, plus a margin. A
        # plane that is no surface (the scanner's height, a strip of horizontal-lidar returns
        # that RANSAC drew through the corridor) would otherwise take every horizontal-lidar
        # return of every wall out of that wall's fit.
        members = points[f.members]
        axes, _ = _axes_and_extent(members[:: max(1, len(members) // 50_000)], f.normal, kind)
        along = members @ axes.T
        extent = np.array([along[:, 0].min(), along[:, 0].max(), along[:, 1].min(), along[:, 1].max()])
        uv = points[inside] @ axes.T
        margin = params.shared_edge_margin_m
        within = (
            (uv[:, 0] >= extent[0] - margin)
            & (uv[:, 0] <= extent[1] + margin)
            & (uv[:, 1] >= extent[2] - margin)
            & (uv[:, 1] <= extent[3] + margin)
        )
        near[inside[within]] += 1
    for f, kind, band, apart in zip(fragments, kinds, bands, aside, strict=True):
        if apart:
            continue
        own = f.members[(np.abs(points[f.members] @ f.normal - f.offset) < band) & (near[f.members] == 1)]
        if len(own) >= 3:
            f.fit = own
            f.normal, f.offset = _fit_fragment(points, own, kind == PlaneKind.WALL and params.plumb_walls)
            if range_sigma is not None and kind == PlaneKind.WALL and params.consistent_fit:
                f.fit, f.normal, f.offset = _consistent_with_sigma(
                    points, own, range_sigma, params.plumb_walls, params
                )
    if range_sigma is not None and params.whole_layer_fit:
        _fit_far_faces_to_layer(points, fragments, kinds, aside, params, range_sigma, view)


def _fit_far_faces_to_layer(
    points: FloatArray,
    fragments: list[_Fragment],
    kinds: list[PlaneKind],
    aside: list[bool],
    params: SegmentationParams,
    range_sigma: FloatArray,
    view: FloatArray | None,
) -> None:
    """Fit every far face to its whole layer of returns (``SegmentationParams.whole_layer_fit``).

    A face seen from 6–8 m is a layer of returns ±6–8 cm thick (σ along the ray); its band (at
    most ``max_band_m``) holds the middle of the layer where RANSAC first placed it, and other
    planes (the scanner-height plane, an end wall) hold parts of it: the fit follows the band,
    not the face. Here a far face takes every point of its side within its members' extent that
    no other plane holds but the scanner-height plane and the walls parallel to it (within
    ``far_face_parallel_deg``: slices of its layer, a plane through a door's jambs that took the
    layer's back tail), trimmed symmetrically at
    ``consistency_k`` of each point's own σ across the face (σ · |cos incidence|, at least
    ``consistency_floor_m``), iterated from its plane.
    """
    owner = np.full(len(points), -1, dtype=np.int64)
    for i, f in enumerate(fragments):
        if not (aside[i] and not f.horizontal_row):
            owner[f.members] = i
    cos_parallel = np.cos(np.radians(params.far_face_parallel_deg))
    for i, (f, kind) in enumerate(zip(fragments, kinds, strict=True)):
        if kind != PlaneKind.WALL or f.horizontal_row or len(f.fit) < 3:
            continue
        if _local_sigma(points, f, params.far_face_stretch_m) < params.far_face_sigma_m:
            continue
        normal, offset = f.normal, f.offset
        members = points[f.members]
        u = np.cross(UP, _plumb(normal))
        along, up = members @ u, members[:, 2]
        free = (owner == -1) | (owner == i)
        # Parallel wall planes hold parts of the same layer (a slice of its back tail, a plane
        # through a door's jambs inside the wall that took the tail behind it): left out, the
        # layer is cut on one side. Perpendicular ones (end walls) lie in front of the face near
        # the corners, and floor and ceiling in front of it at its foot and head: they stay out.
        for j, g in enumerate(fragments):
            if j != i and kinds[j] == PlaneKind.WALL and not g.horizontal_row:
                if abs(float(_plumb(g.normal) @ _plumb(normal))) >= cos_parallel:
                    free[g.members] = True
        if view is not None:
            front = float(np.mean(view[f.members] @ normal > 0.0)) >= 0.5
            free &= (view @ normal > 0.0) == front
        pu, pz = points @ u, points[:, 2]
        free &= (pu >= along.min()) & (pu <= along.max()) & (pz >= up.min()) & (pz <= up.max())
        candidates = np.flatnonzero(free)
        across = range_sigma[candidates]
        if view is not None:
            across = across * np.abs(view[candidates] @ normal)
        limit = params.consistency_k * np.maximum(across, params.consistency_floor_m)
        fit = f.fit
        for _ in range(8):
            keep = candidates[np.abs(points[candidates] @ normal - offset) <= limit]
            if len(keep) < 3 or np.array_equal(keep, fit):
                break
            fit = keep
            normal, offset = _fit_fragment(points, fit, params.plumb_walls)
        f.fit, f.normal, f.offset = fit, normal, offset
        f.rms_of = np.intersect1d(fit, f.members)


def _at_scanner_height(f: _Fragment, horizontal: NDArray[np.bool_], params: SegmentationParams) -> bool:
    """Whether the plane is the horizontal lidar's own scan height: horizontal, and made mostly of
    horizontal-lidar returns (``horizontal`` marks them), which all lie in it."""
    cos_h = np.cos(np.radians(params.horizontal_tolerance_deg))
    return abs(float(f.normal[2])) >= cos_h and float(np.mean(horizontal[f.members])) >= 0.5


def _plumb(normal: FloatArray) -> FloatArray:
    """The horizontal unit normal of a wall's plumb plane (the normal's z dropped)."""
    horizontal = np.array([normal[0], normal[1], 0.0])
    return horizontal / np.linalg.norm(horizontal)


def _robust_sigma(points: FloatArray, f: _Fragment) -> float:
    """The spread of the plane's members across it (1.4826 × median absolute deviation, m)."""
    distance = points[f.members] @ f.normal - f.offset
    return 1.4826 * float(np.median(np.abs(distance - np.median(distance))))


def _local_sigma(points: FloatArray, f: _Fragment, stretch_m: float, min_points: int = 30) -> float:
    """The spread of a wall plane's members across it, taken in stretches ``stretch_m`` long
    along the wall (1.4826 × median absolute deviation about each stretch's median, m): the
    median over the stretches with at least ``min_points`` members, the whole plane's
    :func:`_robust_sigma` when none has. A bow along the wall (a near face drawn by poses a
    centimetre off over its length) leaves it small; a far face's range noise does not."""
    members = points[f.members]
    distance = members @ f.normal - f.offset
    along = members @ np.cross(UP, _plumb(f.normal))
    stretch = np.floor((along - along.min()) / stretch_m).astype(np.int64)
    order = np.argsort(stretch, kind="stable")
    stretch, distance = stretch[order], distance[order]
    starts = np.flatnonzero(np.r_[True, stretch[1:] != stretch[:-1]])
    ends = np.r_[starts[1:], len(stretch)]
    spreads = [
        1.4826 * float(np.median(np.abs(d - np.median(d))))
        for d in (distance[a:b] for a, b in zip(starts, ends, strict=True) if b - a >= min_points)
    ]
    return float(np.median(spreads)) if spreads else _robust_sigma(points, f)


def _merge_same_surface(
    points: FloatArray,
    view: FloatArray | None,
    fragments: list[_Fragment],
    kinds: list[PlaneKind],
    params: SegmentationParams,
) -> None:
    """Merge parallel wall planes that are slices of one far face.

    A face seen only from 5–8 m is a layer of returns ±5–8 cm thick; RANSAC (3 cm) and the
    refined band (at most 8 cm) cut it into two or three parallel planes a band apart, each
    holding one tail of the layer and lying off the face by several centimetres. Two wall planes
    are one face when their normals are within ``merge_angle_deg``, they overlap along the wall,
    both are noisy (robust σ ≥ ``same_surface_min_sigma_m``), their offsets differ by at most
    ``same_surface_k`` times the quadratic sum of their σ (and ``same_surface_max_m``) and, when
    the cloud carries view vectors, most points of both were seen from the same side (the two
    faces of a partition are seen from opposite sides and never merged).
    """
    cos_limit = np.cos(np.radians(params.merge_angle_deg))
    # id(fragment) -> (the fragment, σ across, share seen from the front); the fragment is held so
    # that its id is not reused by a merged fragment made after it was dropped.
    stats: dict[int, tuple[_Fragment, float, float]] = {}

    def stat(f: _Fragment) -> tuple[float, float]:
        if id(f) not in stats:
            front = float(np.mean(view[f.members] @ f.normal > 0.0)) if view is not None else 1.0
            stats[id(f)] = (f, _robust_sigma(points, f), front)
        _, sigma, front = stats[id(f)]
        return sigma, front

    merged = True
    while merged:
        merged = False
        walls = [i for i, k in enumerate(kinds) if k == PlaneKind.WALL and not fragments[i].horizontal_row]
        for ai, i in enumerate(walls):
            for j in walls[ai + 1 :]:
                a, b = fragments[i], fragments[j]
                # Walls are fitted plumb in the end: a strip of mostly horizontal-lidar returns
                # (one height) is tilted at random until then, so only the headings are compared.
                na, nb = (_plumb(a.normal), _plumb(b.normal)) if params.plumb_walls else (a.normal, b.normal)
                if float(na @ nb) < cos_limit:
                    continue
                (sigma_a, front_a), (sigma_b, front_b) = stat(a), stat(b)
                if min(sigma_a, sigma_b) < params.same_surface_min_sigma_m:
                    continue
                if (front_a - 0.5) * (front_b - 0.5) <= 0.0:
                    continue  # seen from opposite sides: the two faces of one wall
                ca, cb = points[a.fit].mean(axis=0), points[b.fit].mean(axis=0)
                gap = max(abs(float((cb - ca) @ na)), abs(float((ca - cb) @ nb)))
                limit = params.same_surface_k * float(np.hypot(sigma_a, sigma_b))
                if gap > min(limit, params.same_surface_max_m):
                    continue
                u = np.cross(UP, na)
                u /= np.linalg.norm(u)
                ua, ub = points[a.members] @ u, points[b.members] @ u
                if min(ua.max(), ub.max()) - max(ua.min(), ub.min()) <= 0.0:
                    continue
                fit = np.concatenate([a.fit, b.fit])
                normal = _orient(fit_plane(points[fit], plumb=params.plumb_walls)[0])
                members = np.concatenate([a.members, b.members])
                fragments[i] = _Fragment(
                    normal,
                    float(points[fit].mean(axis=0) @ normal),
                    fit,
                    members,
                    far_strip=a.far_strip and b.far_strip,
                )
                del fragments[j]
                del kinds[j]
                merged = True
                break
            if merged:
                break


def _split_by_view(
    points: FloatArray,
    view: FloatArray,
    fragments: list[_Fragment],
    kinds: list[PlaneKind],
    params: SegmentationParams,
) -> None:
    """Split a wall plane holding both faces of a thin wall into one plane per face.

    A partition 0.15 m thick seen from both rooms, its faces seen from 4–8 m with several
    centimetres of range noise, can be extracted as one plane between its faces. Every point
    knows the side its lidar stood on (``view``: towards the lidar); the points seen from each
    side of the plane, when both sides hold at least ``split_min_share`` of them and
    ``min_patch_points``, become two planes, refitted afterwards.
    """
    for i in range(len(fragments)):
        f = fragments[i]
        if kinds[i] != PlaneKind.WALL:
            continue
        if _robust_sigma(points, f) < params.split_min_sigma_m:
            continue  # a precise face: its other side, if seen, is a plane of its own already
        side = view[f.members] @ f.normal > 0.0
        front, back = f.members[side], f.members[~side]
        smaller = min(len(front), len(back))
        if smaller < max(params.min_patch_points, params.split_min_share * len(f.members)):
            continue
        fit_side = view[f.fit] @ f.normal > 0.0
        for members, fit, j in ((front, f.fit[fit_side], i), (back, f.fit[~fit_side], -1)):
            if len(fit) < 3:
                fit = members
            offset = float(points[fit].mean(axis=0) @ f.normal)
            fragment = _Fragment(
                f.normal.copy(), offset, fit, members, f.horizontal_row, far_strip=f.far_strip
            )
            if j == i:
                fragments[i] = fragment
            else:
                fragments.append(fragment)
                kinds.append(PlaneKind.WALL)


def segment_planes(
    points: FloatArray | Cloud,
    params: SegmentationParams | None = None,
    progress: ProgressCallback | None = None,
    *,
    source: NDArray[np.uint8] | None = None,
    paths_xy: Sequence[FloatArray] | None = None,
) -> Segmentation:
    """Segment a map-frame cloud (a ``Cloud`` or points (N, 3)) into planes; see the module text.

    A ``Cloud`` that carries each point's range σ also gets plumb walls through the rows of
    horizontal-lidar returns measured from near that no plane took (``Plane.horizontal_row``).

    With the source lidar of each point (a ``Cloud`` carries it, or pass ``source``), RANSAC draws
    its plane hypotheses from vertical-lidar points only: every horizontal-lidar point lies in the
    one horizontal plane at the scanner's height, which is where the scanner was, not a surface.
    Horizontal-lidar points still count as inliers of the walls they hit.

    ``paths_xy`` are the rovers' paths in the cloud's frame: the returns within a rover's footprint
    of them (``segment.paths``) are the other rovers' bodies, never a row wall.

    An empty or too small cloud gives a ``Segmentation`` without planes and a ``reason``;
    malformed input raises ``RoverscanError``.
    """
    params = params or SegmentationParams()
    view = None
    range_sigma = None
    if isinstance(points, Cloud):
        source = points.source if source is None else source
        view, range_sigma = points.view, points.range_sigma_m
        points = points.points
    p = np.asarray(points, dtype=np.float64)
    if p.ndim != 2 or p.shape[1] != 3:
        raise RoverscanError(f"segmentation needs points of shape (N, 3), got {p.shape}")
    if not np.isfinite(p).all():
        raise RoverscanError(
            f"segmentation input has {np.count_nonzero(~np.isfinite(p).all(axis=1))} non-finite points"
        )
    labels = np.full(len(p), -1, dtype=np.int64)
    min_points = max(params.min_plane_points, int(params.min_plane_fraction * len(p)))
    if len(p) < min_points:
        return Segmentation(
            [], labels, f"cloud has {len(p)} points, fewer than a plane needs ({min_points})", params
        )

    if source is not None and len(source) != len(p):
        raise RoverscanError(f"segmentation got {len(source)} source labels for {len(p)} points")
    # Which points the horizontal lidar measured (none when the sources are not known).
    horizontal = (
        np.zeros(len(p), dtype=bool) if source is None else np.asarray(source) == PointSource.HORIZONTAL
    )
    may_hypothesise = ~horizontal
    fragments = _merge_coplanar(p, _extract(p, params, progress, may_hypothesise), params)
    if source is not None and range_sigma is not None and params.row_walls:
        # Open to rows: the returns no plane took, and those taken by a plane that is not their
        # surface as measured: a far face (a vertical plane whose members spread by
        # ``row_in_far_face_sigma_m`` or more), in whose band (up to 12 cm) the row of an end
        # wall measured from 1 m can lie when the rest of that outer wall was seen from 5–8 m
        # through a door; and the scanner's own height (a horizontal plane made mostly of
        # horizontal-lidar returns, which all lie in it), which a hypothesis drawn from
        # vertical-lidar returns at that height can grow into.
        taken = np.zeros(len(p), dtype=bool)
        sin_v = np.sin(np.radians(params.vertical_tolerance_deg))
        for f in fragments:
            far_face = (
                abs(float(f.normal[2])) <= sin_v
                and _local_sigma(p, f, params.far_face_stretch_m) >= params.row_in_far_face_sigma_m
            )
            if not (far_face or _at_scanner_height(f, horizontal, params)):
                taken[f.members] = True
        near = range_sigma <= params.max_row_sigma_m
        # What a rover saw where a rover drove was a rover: the other one at a meeting, face to
        # face, or driving along its path (a straight row of returns, precise when near).
        body = np.zeros(len(p), dtype=bool)
        if paths_xy:
            body[horizontal] = near_paths(p[horizontal, :2], paths_xy, params.rover_footprint_m)
        left = np.flatnonzero(~taken & near & horizontal & ~body)
        in_wall = np.zeros(len(p), dtype=bool)
        for f in fragments:
            if abs(float(f.normal[2])) <= sin_v:
                in_wall[f.members] = True
        rows = _row_walls(
            p,
            left,
            params,
            np.random.default_rng(params.seed + 1),
            np.flatnonzero(horizontal),
            fragments,
            horizontal & ~in_wall & ~body,
        )
        _hand_over(fragments, rows, len(p))
        # A plane left with too few points to fit (all its fit was rows) is dropped.
        fragments = [f for f in fragments if len(f.fit) >= 3] + rows
    if source is not None and range_sigma is not None and params.far_strips:
        # A far face seen by the horizontal lidar alone lies in the scanner-height plane.
        strips: list[_Fragment] = []
        for f in fragments:
            if f.horizontal_row or not _at_scanner_height(f, horizontal, params):
                continue
            far = f.members[horizontal[f.members] & (range_sigma[f.members] >= params.far_face_sigma_m)]
            found = _far_strips(p, far, range_sigma, view, params, np.random.default_rng(params.seed + 2))
            _hand_over([f], found, len(p))
            strips += found
        fragments = [f for f in fragments if len(f.fit) >= 3] + strips
    for f in fragments:
        f.normal = _orient(f.normal)
        f.offset = float(p[f.fit].mean(axis=0) @ f.normal)
    kinds, reason = _classify(p, fragments, params)
    if view is not None and params.split_by_view:
        _split_by_view(p, view, fragments, kinds, params)

    if params.merge_same_surface:
        _merge_same_surface(p, view, fragments, kinds, params)
    _refit_unambiguous(p, fragments, kinds, params, range_sigma, source, view)
    planes: list[Plane] = []
    order = sorted(range(len(fragments)), key=lambda i: -len(fragments[i].members))
    for i in order:
        f, kind = fragments[i], kinds[i]
        fit_points = p[f.fit]
        rough = p[f.rms_of] if f.rms_of is not None and len(f.rms_of) >= 3 else fit_points
        rms = float(np.sqrt(np.mean((rough @ f.normal - f.offset) ** 2)))
        members = np.sort(f.members)
        reach = f.reach if f.reach is not None else np.zeros(0, dtype=np.int64)
        axes, extent = _axes_and_extent(p[np.union1d(members, reach)], f.normal, kind)
        labels[members] = len(planes)
        planes.append(
            Plane(
                f.normal,
                f.offset,
                kind,
                members,
                fit_points.mean(axis=0),
                axes,
                extent,
                rms,
                f.horizontal_row,
                reach if len(reach) else None,
                f.far_strip,
            )
        )
    if not planes:
        reason = "no plane with enough support"
    if progress:
        progress("segmentation", 1.0)
    return Segmentation(planes, labels, reason, params)
