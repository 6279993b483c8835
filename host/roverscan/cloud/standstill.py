"""A lidar's repeated sweeps while the rover stands still, combined per beam direction.

While the rover stands still (at the start, waiting, at a meeting) each lidar sweeps the same
slice of the room 5.5 times a second. Its samples are not independent measurements of new
surface: they repeat the same rays, each with the datasheet's range noise (1 % of the range
beyond 1.5 m, ±7 cm on a wall 6.8 m away). Entered one by one, a 140 s wait puts hundreds of
noisy samples on every spot of that slice, which the voxels average only where they happen to fall
in one voxel, and the far ones scatter 15–60 cm about the face.

``standstill_runs`` finds runs of consecutive scans of one lidar during which base_link's pose
(at every sample's time) stays within a small box around the run's first pose. ``combine_runs``
groups a run's samples by beam direction (angle bins of ``bin_deg``), takes the median range of
each bin, keeps the samples within a gate of it (the range noise, plus what the range may change
across the bin on an oblique surface) and replaces them by one sample: the mean of their map
points, origins and times, standing for all of them, with range σ = σ(median range) / √n, no
smaller than the lidar's near σ (0.5 mm) and, beyond the near range, no smaller than its σ at
the near limit (1.5 cm): averaging removes the range noise, not the pose's error at 6–12 m, and a
far slice taken as σ ≤ 5 mm "near" returns by the segmentation cost the single-rover surveys
building widths (docs/processing.md, "Standstills"). Samples of another surface in the same bin
(an edge, a rover passing through the beam) fall outside the gate and are dropped.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


@dataclass(frozen=True)
class StandstillParams:
    """When a run of scans counts as a standstill and how its samples are combined."""

    # base_link may move this far (m, each axis) and turn this far (deg) from the run's first pose.
    max_shift_m: float = 0.01
    max_turn_deg: float = 0.2
    # Fewer consecutive still scans than this are left as they are.
    min_scans: int = 3
    # Width of a beam-direction bin (the A1's samples are ~1° apart, at angles that differ from
    # one revolution to the next, so a long standstill fills finer bins).
    bin_deg: float = 0.25
    # Samples within this many σ of the bin's median range (plus the bin's oblique spread) are kept.
    gate_sigmas: float = 3.0
    # The range may change across a bin by up to range · bin · this (surfaces up to ~70° oblique).
    oblique_slope: float = 3.0


def standstill_runs(
    scan_of_sample: IntArray, poses: FloatArray, n_scans: int, params: StandstillParams
) -> IntArray:
    """The standstill run of each scan (−1 when the rover moved): ``poses`` (M, 3) are base_link's
    (x, y, yaw) at each sample's time, ``scan_of_sample`` (M,) each sample's scan, in time order."""
    run_of_scan = np.full(n_scans, -1, dtype=np.int64)
    if len(poses) == 0 or n_scans == 0:
        return run_of_scan
    finite = np.asarray(np.isfinite(poses).all(axis=1), dtype=bool)
    yaw = np.unwrap(np.where(finite, poses[:, 2], 0.0))
    values = np.column_stack([poses[:, 0], poses[:, 1], yaw])
    lo = np.full((n_scans, 3), np.inf)
    hi = np.full((n_scans, 3), -np.inf)
    np.minimum.at(lo, scan_of_sample, np.where(finite[:, None], values, np.inf))
    np.maximum.at(hi, scan_of_sample, np.where(finite[:, None], values, -np.inf))
    bad = np.zeros(n_scans, dtype=bool)
    np.logical_or.at(bad, scan_of_sample, ~finite)
    has = np.zeros(n_scans, dtype=bool)
    has[scan_of_sample] = True
    usable = has & ~bad
    tol = np.array([params.max_shift_m, params.max_shift_m, np.radians(params.max_turn_deg)])
    next_run = 0
    start = 0
    while start < n_scans:
        if not usable[start]:
            start += 1
            continue
        # The box around the first scan's mean pose that every pose of the run stays in.
        anchor = 0.5 * (lo[start] + hi[start])
        end = start - 1
        while (
            end + 1 < n_scans
            and usable[end + 1]
            and (hi[end + 1] - anchor <= tol).all()
            and (anchor - lo[end + 1] <= tol).all()
        ):
            end += 1
        if end - start + 1 >= params.min_scans:
            run_of_scan[start : end + 1] = next_run
            next_run += 1
            start = end + 1
        else:
            start += 1
    return run_of_scan


@dataclass
class Combined:
    """The samples of the standstill runs, one per (run, beam direction)."""

    points: FloatArray  # (K, 3) map frame
    origins: FloatArray  # (K, 3) the lidar's mean position
    times: FloatArray  # (K,)
    sigmas: FloatArray  # (K,) reduced range σ
    counts: IntArray  # (K,) samples behind each
    runs: IntArray  # (K,) the run each belongs to
    dropped: int  # samples outside their bin's gate


def combine_runs(
    run: IntArray,
    angles: FloatArray,
    ranges: FloatArray,
    points: FloatArray,
    origins: FloatArray,
    times: FloatArray,
    range_sigma: FloatArray,
    near_sigma_m: float,
    params: StandstillParams,
    far_floor_m: float = 0.0,
) -> Combined:
    """Combine samples of the same run (``run`` ≥ 0 each) and beam direction (``angles``, rad).

    A bin's σ is σ(median range) / √n, no smaller than ``near_sigma_m`` and, for a bin beyond the
    near range, no smaller than ``far_floor_m``."""
    n = len(run)
    if n == 0:
        z = np.empty((0, 3))
        e = np.empty(0, np.int64)
        return Combined(z, z.copy(), np.empty(0), np.empty(0), e, e.copy(), 0)
    bin_rad = np.radians(params.bin_deg)
    bins = int(np.ceil(2.0 * np.pi / bin_rad))
    direction = np.floor(np.mod(angles, 2.0 * np.pi) / bin_rad).astype(np.int64) % bins
    key = run.astype(np.int64) * bins + direction
    order = np.lexsort((ranges, key))
    sorted_key = key[order]
    starts = np.flatnonzero(np.r_[True, sorted_key[1:] != sorted_key[:-1]])
    sizes = np.diff(np.r_[starts, n])
    median_range = ranges[order][starts + (sizes - 1) // 2]
    group = np.empty(n, dtype=np.int64)
    group[order] = np.repeat(np.arange(len(starts)), sizes)
    # The σ at the median range: the sample of that range carries it.
    median_sigma = range_sigma[order][starts + (sizes - 1) // 2]
    gate = params.gate_sigmas * median_sigma + median_range * bin_rad * params.oblique_slope
    kept = np.abs(ranges - median_range[group]) <= gate[group]
    g = group[kept]
    m = len(starts)
    counts = np.bincount(g, minlength=m).astype(np.int64)

    def mean(values: FloatArray) -> FloatArray:
        cols = values.reshape(len(values), -1)[kept]
        out = np.column_stack([np.bincount(g, weights=cols[:, k], minlength=m) for k in range(cols.shape[1])])
        return np.asarray(out / counts[:, None], dtype=np.float64)

    # No better than the datasheet's best of its kind: a far bin no better than a far sample at
    # the near limit (its σ floor ``far_floor_m``), a near bin no better than a near sample.
    floor = np.where(median_sigma <= near_sigma_m, near_sigma_m, max(far_floor_m, near_sigma_m))
    sigma = np.maximum(median_sigma / np.sqrt(counts), floor)
    return Combined(
        mean(points),
        mean(origins),
        mean(times)[:, 0],
        np.minimum(sigma, median_sigma),
        counts,
        sorted_key[starts] // bins,
        int(n - kept.sum()),
    )
