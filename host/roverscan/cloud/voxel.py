"""Voxel downsampling that keeps a label per point: one averaged point per (voxel, label).

A numpy voxel hash: each point's integer voxel coordinates and its label are packed into one
int64 key, ``np.unique`` groups equal keys and ``np.bincount`` averages each group. On this
machine it is faster than open3d's ``voxel_down_sample`` run once per label (0.20 s against
0.29 s for 0.7 M points, ``bench/segment_scale.py --voxel``), and unlike it keeps the labels.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from roverscan.errors import RoverscanError

FloatArray = NDArray[np.float64]


def _voxel_groups(
    points: FloatArray, labels: NDArray[np.uint8], voxel_m: float
) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """The (voxel, label) keys present, sorted, and each point's index into them."""
    if not voxel_m > 0:
        raise RoverscanError(f"voxel size must be positive, not {voxel_m} m")
    cell = np.floor(points / voxel_m).astype(np.int64)
    cell -= cell.min(axis=0)
    dims = cell.max(axis=0) + 1
    if float(np.prod(dims.astype(np.float64))) * 256 >= 2.0**62:
        raise RoverscanError(
            f"cloud spans {dims.tolist()} voxels of {voxel_m} m: too large for one voxel grid, "
            "use a larger voxel size"
        )
    key = ((cell[:, 0] * dims[1] + cell[:, 1]) * dims[2] + cell[:, 2]) * 256 + labels
    unique_keys, inverse = np.unique(key, return_inverse=True)
    return unique_keys, inverse.ravel()


def voxel_downsample(
    points: FloatArray,
    labels: NDArray[np.uint8],
    voxel_m: float,
    weights: NDArray[np.int64] | None = None,
) -> tuple[FloatArray, NDArray[np.uint8], NDArray[np.int64]]:
    """Average the points of each voxel of edge ``voxel_m``, separately for every label.

    Returns the averaged points (M, 3), their labels (M,) and how many input samples each one
    stands for (M,). ``weights`` gives the samples behind each input point (default one each),
    so already downsampled clouds merge without bias towards the sparser one. Voxels are aligned
    to multiples of ``voxel_m`` in the input frame, so the result does not depend on the order or
    extent of the input.
    """
    if not voxel_m > 0:
        raise RoverscanError(f"voxel size must be positive, not {voxel_m} m")
    p = np.asarray(points, dtype=np.float64)
    lab = np.asarray(labels, dtype=np.uint8)
    if len(p) == 0:
        return np.empty((0, 3)), np.empty(0, dtype=np.uint8), np.empty(0, dtype=np.int64)
    unique_keys, inverse = _voxel_groups(p, lab, voxel_m)
    averaged, totals = _group_means(p, inverse, len(unique_keys), weights)
    return averaged, (unique_keys % 256).astype(np.uint8), np.rint(totals).astype(np.int64)


def voxel_downsample_with_values(
    points: FloatArray,
    labels: NDArray[np.uint8],
    voxel_m: float,
    values: FloatArray,
    weights: NDArray[np.int64] | None = None,
) -> tuple[FloatArray, NDArray[np.uint8], NDArray[np.int64], FloatArray]:
    """:func:`voxel_downsample`, and the weighted means (M, k) of per-point ``values`` (N, k) over
    the same voxels in the same order, from one grouping of the points."""
    if not voxel_m > 0:
        raise RoverscanError(f"voxel size must be positive, not {voxel_m} m")
    p = np.asarray(points, dtype=np.float64)
    v = np.asarray(values, dtype=np.float64)
    if len(p) == 0:
        return (
            np.empty((0, 3)),
            np.empty(0, dtype=np.uint8),
            np.empty(0, dtype=np.int64),
            np.empty((0, v.shape[1])),
        )
    unique_keys, inverse = _voxel_groups(p, np.asarray(labels, dtype=np.uint8), voxel_m)
    means, totals = _group_means(np.hstack([p, v]), inverse, len(unique_keys), weights)
    counts = np.rint(totals).astype(np.int64)
    return means[:, :3], (unique_keys % 256).astype(np.uint8), counts, means[:, 3:]


def _group_means(
    values: FloatArray, inverse: NDArray[np.int64], groups: int, weights: NDArray[np.int64] | None
) -> tuple[FloatArray, FloatArray]:
    """Weighted means of ``values`` per group and the groups' total weights."""
    w = np.ones(len(values)) if weights is None else np.asarray(weights, dtype=np.float64)
    totals = np.asarray(np.bincount(inverse, weights=w, minlength=groups), dtype=np.float64)
    means = np.empty((groups, values.shape[1]))
    for k in range(values.shape[1]):
        means[:, k] = np.bincount(inverse, weights=values[:, k] * w, minlength=groups) / totals
    return means, totals


def best_measurements(
    points: FloatArray,
    origins: FloatArray,
    sigma: FloatArray,
    precise_sigma_m: float,
    cell_m: float = 0.05,
    reach_sigmas: float = 3.0,
    steps: int = 25,
    chunk: int = 100_000,
    max_ray_angle_deg: float | None = None,
) -> NDArray[np.bool_]:
    """Which samples to keep so that a surface seen from near is not blurred by its far samples.

    An RPLidar's range noise grows with range (±0.5 mm below 1.5 m, 1 % beyond: ±4 cm at 4 m)
    and lies along the ray. The samples are ranked by their σ in classes: precise (σ up to
    ``precise_sigma_m``), then classes doubling in σ from there. A sample is dropped when, within
    ±``reach_sigmas`` σ of it along its own ray (``origins`` are the lidar's positions at each
    sample), a cell of ``cell_m`` holds precise samples or samples two classes better: the same
    surface was measured there at least 2–4 times as precisely, and this sample only scatters
    about it. A surface seen
    only from far keeps its best samples, whatever their range, and a sample is never judged by
    a different surface beside it, only by one along its ray.

    With ``max_ray_angle_deg``, a cell's better samples count only when the sample's ray is within
    that angle of their mean ray: the precise face behind a thin wall, measured from its other
    side, is not the surface this sample saw.
    """
    p = np.asarray(points, dtype=np.float64)
    o = np.asarray(origins, dtype=np.float64)
    s = np.asarray(sigma, dtype=np.float64)
    keep = np.ones(len(p), dtype=bool)
    if len(p) == 0:
        return keep
    if not (cell_m > 0 and precise_sigma_m > 0):
        raise RoverscanError(
            f"best-measurement cell and precise σ must be positive, not {cell_m} m, {precise_sigma_m} m"
        )
    # Class 0: precise; class k ≥ 1: σ in (precise · 2^(k−1)·5, precise · 2^k·5], so the first
    # far class starts where the lidar's far noise does (about 10 × the near σ).
    ratio = np.maximum(s / (5.0 * precise_sigma_m), 1e-12)
    rank = np.where(s <= precise_sigma_m, 0, 1 + np.maximum(np.ceil(np.log2(ratio)), 0)).astype(np.int64)
    if rank.min() == rank.max():
        return keep
    margin = reach_sigmas * float(s.max()) + cell_m
    lo = p.min(axis=0) - margin
    dims = np.floor((p.max(axis=0) + margin - lo) / cell_m).astype(np.int64) + 1
    if float(np.prod(dims.astype(np.float64))) >= 2.0**62:
        raise RoverscanError(f"cloud spans {dims.tolist()} cells of {cell_m} m: too large for one grid")

    def cell_keys(q: FloatArray) -> NDArray[np.int64]:
        c = np.floor((q - lo) / cell_m).astype(np.int64)
        return np.asarray((c[..., 0] * dims[1] + c[..., 1]) * dims[2] + c[..., 2], dtype=np.int64)

    keys_all = cell_keys(p)
    offsets = np.linspace(-reach_sigmas, reach_sigmas, steps)
    classes = np.unique(rank)
    rays = p - o
    rays /= np.maximum(np.linalg.norm(rays, axis=1), 1e-9)[:, None]
    if max_ray_angle_deg is not None:
        cos_limit = float(np.cos(np.radians(max_ray_angle_deg)))
    for k in classes[1:]:
        better = rank <= max(k - 2, 0)
        better_cells, inverse = np.unique(keys_all[better], return_inverse=True)
        if max_ray_angle_deg is not None:
            cell_ray: FloatArray = np.column_stack(
                [
                    np.bincount(inverse.ravel(), weights=rays[better, j], minlength=len(better_cells))
                    for j in range(3)
                ]
            ).astype(np.float64)
            cell_ray /= np.maximum(np.linalg.norm(cell_ray, axis=1), 1e-12)[:, None]
        members = np.flatnonzero(rank == k)
        for start in range(0, len(members), chunk):
            idx = members[start : start + chunk]
            ray = rays[idx]
            along = offsets[:, None, None] * (s[idx, None] * ray)[None]  # (steps, m, 3)
            keys = cell_keys(p[idx][None] + along)
            at = np.minimum(np.searchsorted(better_cells, keys), len(better_cells) - 1)
            hit = better_cells[at] == keys
            if max_ray_angle_deg is not None:
                hit &= np.einsum("smj,mj->sm", cell_ray[at], ray) >= cos_limit
            keep[idx] = ~hit.any(axis=0)
    return keep
