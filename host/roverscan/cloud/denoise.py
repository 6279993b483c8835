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
``consistency_k`` times their own σ, at least ``consistency_floor_m``: a door's jamb face swept
from near inside the band of a far room face) neither move nor count in the means. Points on
no plane are left as they are.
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


@dataclass
class DenoiseResult:
    """The filtered points and how far the filter moved them."""

    points: FloatArray
    moved: int  # points moved
    moved_rms_m: float  # rms of their moves (along their plane's normal)
    window_m: float

    def summary(self) -> dict[str, float | int]:
        """Plain numbers for the report."""
        return {
            "window_m": self.window_m,
            "points_moved": self.moved,
            "moved_rms_m": round(self.moved_rms_m, 5),
        }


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
        idx, d, s = idx[consistent], d[consistent], sigma[idx[consistent]]
        if len(idx) < 3:
            continue
        helper = np.array([0.0, 0.0, 1.0]) if abs(n[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
        u = np.cross(helper, n)
        u /= np.linalg.norm(u)
        v = np.cross(n, u)
        uv = pts[idx] @ np.column_stack((u, v))
        ij = np.floor((uv - uv.min(axis=0)) / p.cell_m).astype(np.int64)
        shape = tuple(int(m) + 1 for m in ij.max(axis=0))
        flat = ij[:, 0] * shape[1] + ij[:, 1]
        w = 1.0 / s**2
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
            mean[open_] = sum_wd / sum_w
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
