"""Range-noise filter of the points on each segmented surface.

An RPLidar's range noise is about 1 % of the range: a wall seen from 5 m is a layer of points
±5 cm thick. Each point on a plane of the segmentation is moved, along that plane's normal only,
to the weighted mean offset of the plane's points around it: those within ``window_m`` along
the surface (a square window on a grid of ``cell_m`` in the plane's own axes), each weighted by
the inverse variance of its datasheet range σ (``Cloud.range_sigma_m``). Where that mean is not
yet known to ``target_sigma_m`` (its standard error 1/√Σw: a face seen from 6–8 m holds about a
dozen points in 0.25 m), the window grows to 0.55 m and then 1.15 m (``max_window_m``), so how
far the filter averages follows how noisy and how sparse the surface is. This is the local
average of measurements of one surface, not a snap onto the fitted plane: the plane only tells
which points belong to one surface and which way "across" is; a point keeps its position along
the surface, and a bend, bow or step of the surface wider than the window stays in the cloud.
A point measured from near (σ 0.5 mm) outweighs a far one (σ 5 cm) ten thousand times, so near
surfaces keep their own points and far ones take the precise points beside them where there are
some.

Points that cannot be on the surface they are labelled with (farther from the plane than
``consistency_k`` times their own σ, at least ``consistency_floor_m``) do not count in the means;
the precise ones among them (a door's jamb face swept from near inside the band of a far room
face) do not move either, the others (σ above ``move_inconsistent_above_m``: placed by a pose off
at their time) move to the local mean like the rest. Points on no plane are left as they are.

Before the filter, ``align_to_planes`` corrects one rover's cloud stretch by stretch (a team's
cloud rover by rover, ``report.products.denoise_cloud``): each
segment of the points' times gets the rigid 2D correction that brings its wall points onto their
planes, so a stretch placed with a heading a few tenths of a degree off no longer leaves its far
returns centimetres off the face.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class DenoiseParams:
    """Window and weights of the surface filter."""

    window_m: float = 0.25  # side of the square window along the surface ...
    # ... about doubled (0.55 m, 1.15 m), up to max_window_m, where the weighted mean within it is
    # not yet known to target_sigma_m (its standard error 1/√Σw): a face seen from 6–8 m
    # (σ 6–8 cm) holds a dozen points in 0.25 m, whose mean is still ±2 cm off.
    max_window_m: float = 1.2
    target_sigma_m: float = 0.003
    cell_m: float = 0.05  # grid in the plane on which the window's sums are taken
    min_sigma_m: float = 0.001  # a point's σ is taken no smaller than this in its weight
    consistency_k: float = 3.0
    consistency_floor_m: float = 0.01
    # Points less precise than this (σ) that fail the consistency test still move to their
    # surface's local mean, without counting in it (None: they are left as built): a far return
    # more than 3 σ off its face was placed by a pose off at its time (or is a stray), while a
    # precise one there is another surface (a jamb face inside a far face's band). 2 mm is the
    # cloud's precise class (``cloud.build.PRECISE_SIGMA_FACTOR`` × 0.5 mm).
    move_inconsistent_above_m: float | None = 0.002


@dataclass
class DenoiseResult:
    """The filtered points and how far the filter moved them."""

    points: FloatArray
    moved: int  # points moved
    moved_rms_m: float  # rms of their moves (along their plane's normal)
    window_m: float
    # The per-segment corrections against the wall planes applied before it (``align_to_planes``).
    aligned: AlignResult | None = None

    def summary(self) -> dict[str, float | int]:
        """Plain numbers for the report."""
        out: dict[str, float | int] = {
            "window_m": self.window_m,
            "points_moved": self.moved,
            "moved_rms_m": round(self.moved_rms_m, 5),
        }
        if self.aligned is not None:
            out.update({f"aligned_{k}": v for k, v in self.aligned.summary().items()})
        return out


def denoise_surfaces(
    points: FloatArray,
    labels: NDArray[np.int64],
    normals: FloatArray,
    offsets: FloatArray,
    range_sigma_m: FloatArray,
    params: DenoiseParams | None = None,
    planes: NDArray[np.int64] | None = None,
) -> DenoiseResult:
    """The points with those on each plane filtered across it; see the module text.

    ``labels`` is the plane index of every point (−1: none), ``normals`` (P, 3) and ``offsets``
    (P,) the planes (n · p = offset), ``range_sigma_m`` (N,) each point's datasheet σ; ``planes``
    limits the filter to those plane indices (default: every plane).
    """
    from scipy import ndimage

    p = params or DenoiseParams()
    pts = np.asarray(points, dtype=np.float64)
    out = pts.copy()
    labels = np.asarray(labels)
    sigma = np.maximum(np.asarray(range_sigma_m, dtype=np.float64), p.min_sigma_m)
    chosen = range(len(normals)) if planes is None else [int(i) for i in planes]
    order = np.argsort(labels, kind="stable")
    starts = np.searchsorted(labels[order], np.arange(len(normals) + 1))
    moves: list[FloatArray] = []
    size = max(1, round(p.window_m / p.cell_m))
    for k in chosen:
        idx = order[starts[k] : starts[k + 1]]
        if len(idx) < 3:
            continue
        n = np.asarray(normals[k], dtype=np.float64)
        d = pts[idx] @ n - float(offsets[k])
        consistent = np.abs(d) <= p.consistency_k * np.maximum(sigma[idx], p.consistency_floor_m)
        if consistent.sum() < 3:
            continue
        movable = consistent.copy()
        if p.move_inconsistent_above_m is not None:
            movable |= sigma[idx] > p.move_inconsistent_above_m
        idx, d, s, counts = idx[movable], d[movable], sigma[idx[movable]], consistent[movable]
        helper = np.array([0.0, 0.0, 1.0]) if abs(n[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
        u = np.cross(helper, n)
        u /= np.linalg.norm(u)
        v = np.cross(n, u)
        uv = pts[idx] @ np.column_stack((u, v))
        ij = np.floor((uv - uv.min(axis=0)) / p.cell_m).astype(np.int64)
        shape = tuple(int(m) + 1 for m in ij.max(axis=0))
        flat = ij[:, 0] * shape[1] + ij[:, 1]
        w = np.where(counts, 1.0 / s**2, 0.0)
        cells = shape[0] * shape[1]
        cell_w = np.bincount(flat, weights=w, minlength=cells).reshape(shape)
        cell_wd = np.bincount(flat, weights=w * d, minlength=cells).reshape(shape)
        mean = np.zeros(len(idx))
        open_ = np.ones(len(idx), dtype=bool)  # points whose window is still growing
        side = size
        while True:
            # Box sums over the window: the mean filter times the window's cell count.
            sum_w = ndimage.uniform_filter(cell_w, size=side, mode="constant").ravel()[flat[open_]] * side**2
            sum_wd = (
                ndimage.uniform_filter(cell_wd, size=side, mode="constant").ravel()[flat[open_]] * side**2
            )
            # (a window holding no counted point keeps the point where it is: its box sum is 0 but
            # for rounding)
            mean[open_] = np.where(sum_w > 1.0, sum_wd / np.maximum(sum_w, 1.0), d[open_])
            known = sum_w >= 1.0 / p.target_sigma_m**2
            open_[np.flatnonzero(open_)[known]] = False
            side = 2 * side + 1  # an odd count of cells keeps the window centred on its cell
            if not open_.any() or side * p.cell_m > p.max_window_m + 1e-9:
                break
        move = mean - d
        out[idx] += move[:, None] * n[None, :]
        moves.append(move)
    moved = np.concatenate(moves) if moves else np.zeros(0)
    rms = float(np.sqrt(np.mean(moved**2))) if moved.size else 0.0
    return DenoiseResult(out, int(moved.size), rms, p.window_m)


@dataclass(frozen=True)
class AlignParams:
    """Per-segment rigid corrections of the cloud against its wall planes (``align_to_planes``)."""

    segment_s: float = 5.0  # the points' times are cut into segments of this many seconds
    # A point's weight is 1 / (σ² + floor²): a near return (σ 0.5 mm) does not pin its segment to
    # its own plane, whose place the same pose put there; the far returns turn the segment.
    sigma_floor_m: float = 0.02
    # Gaussian prior on each segment's correction (position, heading): a segment that sees one
    # face, or few points, stays near the trajectory it was built with.
    prior_position_m: float = 0.02
    prior_heading_deg: float = 0.3
    iterations: int = 3
    consistency_k: float = 3.0  # points farther from their plane than k σ (≥ floor) take no part
    consistency_floor_m: float = 0.01
    min_points: int = 30  # a segment with fewer wall points is not corrected


@dataclass
class AlignResult:
    """The corrected points and the segments' corrections."""

    points: FloatArray
    segments: int  # segments corrected
    shift_rms_m: float  # rms of the points' horizontal moves
    heading_rms_deg: float  # rms of the segments' heading corrections

    def summary(self) -> dict[str, float | int]:
        """Plain numbers for the report."""
        return {
            "segments": self.segments,
            "shift_rms_m": round(self.shift_rms_m, 5),
            "heading_rms_deg": round(self.heading_rms_deg, 4),
        }


def align_to_planes(
    points: FloatArray,
    labels: NDArray[np.int64],
    normals: FloatArray,
    offsets: FloatArray,
    range_sigma_m: FloatArray,
    stamps: FloatArray,
    planes: NDArray[np.int64],
    params: AlignParams | None = None,
) -> AlignResult:
    """Every point moved by a rigid 2D correction of the pose it was placed with, one per segment
    of ``params.segment_s`` seconds of the points' times (``stamps``), interpolated between the
    segments' middles at each point's own time.

    A segment's correction (x, y, heading) is the weighted least-squares fit that brings its
    points of the wall ``planes`` (indices into ``normals`` / ``offsets``) onto those planes
    (n · p = offset), each point weighted by 1 / (σ² + floor²), with a Gaussian prior towards no
    correction; points farther from their plane than ``consistency_k`` of their σ take no part.
    A plane fitted to the returns of several passes of the rover lies between them; a pass
    placed with a heading off by a few tenths of a degree puts its far returns centimetres off
    that plane, and the fit takes back the part the pass's near and far returns agree on.
    """
    p = params or AlignParams()
    pts = np.asarray(points, dtype=np.float64)
    out = pts.copy()
    labels = np.asarray(labels)
    t = np.asarray(stamps, dtype=np.float64)
    none = AlignResult(out, 0, 0.0, 0.0)
    if len(pts) == 0 or len(planes) == 0 or not np.isfinite(t).all():
        return none
    is_plane = np.zeros(len(normals) + 1, dtype=bool)
    is_plane[np.asarray(planes, dtype=np.int64)] = True
    member = np.flatnonzero(is_plane[np.where(labels >= 0, labels, len(normals))])
    if len(member) < p.min_points:
        return none
    sigma = np.asarray(range_sigma_m, dtype=np.float64)[member]
    n3 = np.asarray(normals, dtype=np.float64)[labels[member]]
    n = n3[:, :2]
    # What the correction leaves of n · p − offset: the height's share of it.
    offset = np.asarray(offsets, dtype=np.float64)[labels[member]] - n3[:, 2] * pts[member, 2]
    xy0 = pts[member, :2]
    t0 = float(t.min())
    seg_all = np.floor((t - t0) / p.segment_s).astype(np.int64)
    segments = int(seg_all.max()) + 1
    seg = seg_all[member]
    w = 1.0 / (sigma**2 + p.sigma_floor_m**2)
    limit = p.consistency_k * np.maximum(sigma, p.consistency_floor_m)
    # Each segment's correction about its wall points' mean: δ(q) = (dx, dy) + dθ · ẑ × (q − c).
    count = np.bincount(seg, minlength=segments)
    centre = np.column_stack(
        [np.bincount(seg, weights=xy0[:, k], minlength=segments) / np.maximum(count, 1) for k in range(2)]
    )
    prior = np.diag(
        [1.0 / p.prior_position_m**2, 1.0 / p.prior_position_m**2, 1.0 / np.radians(p.prior_heading_deg) ** 2]
    )
    delta = np.zeros((segments, 3))
    for _ in range(p.iterations):
        rel = xy0 - centre[seg]
        moved = xy0 + delta[seg, :2] + delta[seg, 2:3] * np.column_stack([-rel[:, 1], rel[:, 0]])
        r = np.einsum("ij,ij->i", moved, n) - offset
        use = np.abs(r) <= limit
        # d r / d (dx, dy, dθ) = (nx, ny, nx·(−rel_y) + ny·rel_x)
        jac = np.column_stack([n[:, 0], n[:, 1], -n[:, 0] * rel[:, 1] + n[:, 1] * rel[:, 0]])
        wu = np.where(use, w, 0.0)
        hess = np.zeros((segments, 3, 3))
        grad = np.zeros((segments, 3))
        for a in range(3):
            grad[:, a] = np.bincount(seg, weights=wu * jac[:, a] * r, minlength=segments)
            for b in range(a, 3):
                hess[:, a, b] = hess[:, b, a] = np.bincount(
                    seg, weights=wu * jac[:, a] * jac[:, b], minlength=segments
                )
        # Gauss–Newton step with the prior on the total correction.
        step = np.linalg.solve(hess + prior, -(grad + delta @ prior)[..., None])[..., 0]
        delta += step
    used = np.bincount(seg, weights=use.astype(np.float64), minlength=segments) >= p.min_points
    delta[~used] = 0.0
    # Linear in (translation about the origin, heading): interpolate those between the segments'
    # middles at each point's time (held at the ends).
    translation = delta[:, :2] - delta[:, 2:3] * np.column_stack([-centre[:, 1], centre[:, 0]])
    middles = t0 + (np.arange(segments) + 0.5) * p.segment_s
    at = [np.interp(t, middles, translation[:, k]) for k in range(2)]
    heading = np.interp(t, middles, delta[:, 2])
    shift = np.column_stack(at) + heading[:, None] * np.column_stack([-pts[:, 1], pts[:, 0]])
    out[:, :2] += shift
    return AlignResult(
        out,
        int(used.sum()),
        float(np.sqrt(np.mean(np.sum(shift**2, axis=1)))),
        float(np.degrees(np.sqrt(np.mean(delta[used, 2] ** 2)))) if used.any() else 0.0,
    )
