"""Scoring a trajectory against a reference, and drifting odometry for logs that lack it.

- Relative pose error in the manner of Kümmerle et al. 2009 ("On measuring the accuracy of SLAM
  algorithms"): for pose pairs (i, j), δ_ij = ⊖x_i ⊕ x_j and δ*_ij likewise on the reference;
  the error is δ_ij ⊖ δ*_ij, reported as translation (m) and rotation (rad) magnitudes.
- The same over the relations of a file in the format of the Freiburg SLAM evaluation set
  (``[FIXED] t1 t2 x y z roll pitch yaw``), matched to the scans by their stamps.
- Absolute trajectory error after the best rigid 2D alignment (Umeyama / Kabsch, no scale).
- Synthetic wheel odometry: the reference increments with noise proportional to distance and turn
  plus a systematic scale and heading bias, integrated — see docs/slam.md for the model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from roverscan.errors import RoverscanError
from roverscan.session.records import Odometry
from roverscan.slam.config import SlamConfig
from roverscan.slam.se2 import compose, interpolate_se2, relative, wrap_angle

FloatArray = NDArray[np.float64]
IndexPairs = NDArray[np.intp]

# The SLAM settings for long-range scanners such as the SICK LMS of the CARMEN logs (the scanner
# reaches 80 m, its near returns start at centimetres, the maps span tens of metres); `roverscan
# slam` and `roverscan bench slam` take them for inputs whose lidar reaches beyond 15 m
# (slam.cli.config_for), bench/slam_carmen.py for the CARMEN logs.
SICK_LOG_CONFIG = SlamConfig(
    min_range_m=0.1,
    max_range_m=25.0,
    initial_map_size_m=40.0,
    # Robots carrying such scanners cover more ground between revisits, so the front end's drift
    # at a loop is larger: search twice as far (ACES loops 1.6 m → 0.033 m, Freiburg 079 the same
    # 0.037 m; docs/slam.md).
    loop_search_radius_m=5.0,
    loop_window_m=2.0,
    # A keyframe every 1 m or 0.5 rad instead of the rover's 0.3 m / 0.25 rad: a 25 m, 180° fan
    # 1 m further on still sees nearly all it saw (ACES's scans are 0.73 m apart, so every one was
    # a keyframe with its loop search). At 0cdfbc5 over odometry seeds default, 1, 2: Freiburg 079
    # 1440 → 542 keyframes, loops 0.0334–0.0399 → 0.0326–0.0337 m, consecutive 0.0037–0.0038 →
    # 0.0039 m, 0.176–0.178 → 0.175–0.179°; ACES (seeds default, 1–8) 439 → 320, loops
    # 0.029–0.043 → 0.025–0.032 m, consecutive 0.0166–0.0184 → 0.0163–0.0178 m, 0.27–0.29° either
    # way; CPU −25–40 % on both (0.6 m: Freiburg 724 keyframes, ACES consecutive 0.0179 m).
    keyframe_distance_m=1.0,
    keyframe_angle_rad=0.5,
    # Their wheel odometry's heading is good to a milliradian over a scan's few centimetres; the
    # rover's 5 mrad floor (40-count encoders) would throw that away (Freiburg 079 consecutive
    # 0.37° → 0.30°). A 2 mm translation floor as well broke ACES's loops (0.03 → 0.92 m), so that
    # floor stays at 5 mm.
    odometry_sigma_rotation_min_rad=0.001,
    # The grid match of their 0.7 m steps is noisier than such odometry along the travel: a
    # translation σ of 2 %/m instead of the rover's 5 %/m gave consecutive errors ACES 0.0318 →
    # 0.0233 m, Freiburg 079 0.0136 → 0.0121 m (loops 0.050 → 0.039 and 0.0390 → 0.0386 m), and
    # it still does with synthetic odometry 2.5× noisier (5 %/m, 3 % scale error: ACES 0.0344 →
    # 0.0308, Freiburg 0.0139 → 0.0122 m). At 1 %/m ACES's loops failed (2.4 m; docs/slam.md).
    odometry_sigma_translation_per_m=0.02,
    # A beam that passed a cell clears it by 0.1 instead of Hector's 0.4 (a return still marks
    # +2.2): their fans are 180 beams 1° apart reaching 25 m, whose polygon edges between far
    # returns likely cut across the structure in between, pass by pass. Consecutive errors ACES 0.0233 →
    # 0.0203 m, 0.39 → 0.34°, Freiburg 079 0.0121 → 0.0079 m, 0.29 → 0.24°, loops 0.039 → 0.040
    # and 0.0386 → 0.0348 m; ACES's loops within 0.05 m with 4 of 5 odometry seeds, as before
    # (−0.05: consecutive 0.019 m but 3 of 5; with 2.5× noisier odometry Freiburg 0.0122 →
    # 0.0087 m). The map keeps a passing person's cells ~20 passes instead of ~5.
    log_odds_free=-0.1,
    # Their range noise is flat (~1 cm at every range), not the rover's 1 % of range: the grid match
    # weighs a return 1/(1 + (r/15 m)²) instead of 1/(1 + (r/2 m)²), so the far returns, whose
    # lever arm fixes the heading, count (the weights only model the footprint and the map's
    # poorer far surfaces). The mean weight of a return goes from ~0.45 to ~0.95 on both logs, so
    # the grid residual σ goes 0.4 → 0.6 (0.4·√2.2) to keep the scan's total information against
    # the odometry prior's: only how it spreads over the returns changes. Consecutive errors over
    # odometry seeds default and 1–8, ACES 0.0175–0.0190 m / 0.34–0.37° → 0.0166–0.0184 m /
    # 0.27–0.29°, loops within 0.05 m with all nine; Freiburg 079 0.0056 → 0.0056 m, 0.20 → 0.22°,
    # loops 0.0322 → 0.0401 m. With odometry 2.5× noisier ACES's loop pairs are 0.041–0.061 m
    # over five seeds (were 0.21–8.0 m on four of them; docs/slam.md). Unweighted, the same σ:
    # ACES 0.27–0.30°, Freiburg 0.23°.
    range_weight_m=15.0,
    scan_residual_sigma=0.6,
    # That σ is for 1° beams (ACES, 180 over 180°); a 0.5° scan (Freiburg 079, 361) has twice the
    # returns per degree, whose neighbours share map cells: σ × √2 for it keeps the information per
    # degree of fan (Freiburg 079 0.0056 m / 0.224° → 0.0038 m / 0.177°, loops 0.0401 → 0.0399 m;
    # ACES unchanged).
    scan_residual_beam_spacing_rad=math.radians(1.0),
    # Their noise does not grow with range: the loop ICP weighs every return alike (range weights
    # lost ACES's loops, 0.049 → 0.23 m; Freiburg 079 0.0390 → 0.0395 m).
    loop_range_weight_m=None,
    # A rebuilt map draws one keyframe per 1.5 m (and 0.5 rad) instead of per 0.5 m: their keyframes
    # are 1 m apart, so 0.5 m drew nearly every one, and a 25 m fan 1.5 m on repeats nearly all of
    # the one before. After a loop search that found nothing the next waits for 2 m of travel
    # (every other keyframe) instead of 1 m. ACES over odometry seeds default and 1–8: fans drawn
    # 2344 → 1691, wide loop searches 73 → 55 (seed default), CPU −19 % in alternating runs;
    # consecutive 0.0169 m / 0.278° → 0.0169 m / 0.279° mean (seed 6 0.302 → 0.297°), loops
    # 0.0271 → 0.0279 m mean, ≤ 0.0341 m; Freiburg 079 (seeds default, 1) 0.0039 m, 0.178–0.180 →
    # 0.180–0.181°, loops 0.0323–0.0324 → 0.0308–0.0322 m (docs/slam.md, "Throughput round 7").
    map_keyframe_spacing_m=1.5,
    loop_retry_distance_m=2.0,
    # Real wheel odometry is not the synthetic model: the shared logs' own ODOM streams err by
    # 10–24° in turns on the spot (ACES) and 1.6° per 5 cm step (Freiburg 079), beyond the
    # Gauss-Newton match's reach and far beyond the prior's σ. Three guards, idle while the
    # odometry fits its model (the shared logs with synthetic odometry: ACES the same poses,
    # Freiburg 079 0.176 → 0.178°): the prior's covariance × κ², κ² estimated from the matches'
    # innovations (median of 50, applied from 2.5); a match reading < 0.8 × the recent median
    # occupancy, or after an odometry turn of more than 10°, is made again from a correlative
    # search (±0.4 m, ±0.6 rad around the prediction, coarsest level) with a Cauchy prior
    # (c = 3σ), kept if it reads 20 % more. With the logs' own odometry, consecutive / loop
    # errors ACES 0.0817 m, 1.43°, 0.32 m → 0.0615 m, 0.49°, 0.057 m;
    # Freiburg 079 0.0484 m, 1.35°, 0.059 m → 0.0339 m, 0.69°, 0.050 m (docs/slam.md,
    # "Generalisation").
    adaptive_odometry_noise=True,
    prediction_search_m=0.4,
    prediction_search_rad=0.6,
    prediction_search_below=0.8,
    prediction_search_turn_rad=0.17,
    robust_odometry_prior=3.0,
)


@dataclass(frozen=True)
class OdometryDriftModel:
    """How synthetic wheel odometry deviates from a reference increment (dx, dy, dψ), d = |(dx, dy)|.

    dx' = (1 + scale_error)·dx + N(0, (sigma_translation_per_m·d)²), likewise dy';
    dψ' = (1 + turn_scale_error)·dψ + heading_bias_rad_per_m·d
          + N(0, (sigma_rotation_per_rad·|dψ| + sigma_rotation_per_m·d)²).
    """

    sigma_translation_per_m: float = 0.02
    sigma_rotation_per_rad: float = 0.02
    sigma_rotation_per_m: float = 0.01
    scale_error: float = 0.01
    turn_scale_error: float = 0.01
    heading_bias_rad_per_m: float = 0.004
    seed: int = 20240611


def drifting_odometry(
    stamps: FloatArray, reference: FloatArray, model: OdometryDriftModel = OdometryDriftModel()
) -> list[Odometry]:
    """Wheel odometry that drifts from the reference poses (N, 3) at ``stamps`` (N,)."""
    rng = np.random.default_rng(model.seed)
    increments = relative(reference[:-1], reference[1:])
    distance = np.hypot(increments[:, 0], increments[:, 1])
    turn = np.abs(increments[:, 2])
    noisy = increments.copy()
    noisy[:, :2] *= 1.0 + model.scale_error
    noisy[:, :2] += (
        rng.normal(size=(len(increments), 2)) * (model.sigma_translation_per_m * distance)[:, None]
    )
    noisy[:, 2] = (
        increments[:, 2] * (1.0 + model.turn_scale_error)
        + model.heading_bias_rad_per_m * distance
        + rng.normal(size=len(increments))
        * (model.sigma_rotation_per_rad * turn + model.sigma_rotation_per_m * distance)
    )
    poses = np.zeros_like(reference)
    poses[0] = reference[0]
    for k, step in enumerate(noisy):
        poses[k + 1] = compose(poses[k], step)
    return [
        Odometry(stamp=float(t), x=float(p[0]), y=float(p[1]), yaw=float(p[2]))
        for t, p in zip(stamps, poses, strict=True)
    ]


def relative_pose_errors(
    poses: FloatArray, reference: FloatArray, pairs: IndexPairs
) -> tuple[FloatArray, FloatArray]:
    """Translation (m) and absolute rotation (rad) errors of δ_ij ⊖ δ*_ij for index pairs (P, 2)."""
    if len(pairs) == 0:
        return np.zeros(0), np.zeros(0)
    i, j = pairs[:, 0], pairs[:, 1]
    return _motion_errors(relative(reference[i], reference[j]), relative(poses[i], poses[j]))


def _motion_errors(true: FloatArray, estimated: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Translation (m) and absolute rotation (rad) of δ ⊖ δ* for motions (P, 3) estimated and true."""
    error = relative(true, estimated)
    return np.hypot(error[:, 0], error[:, 1]), np.abs(wrap_angle(error[:, 2]))


def consecutive_pairs(count: int) -> IndexPairs:
    """(k, k+1) for every scan."""
    k = np.arange(count - 1)
    return np.stack([k, k + 1], axis=-1)


def loop_pairs(reference: FloatArray, max_distance_m: float = 1.5, min_index_gap: int = 60) -> IndexPairs:
    """Pairs whose reference positions are closer than ``max_distance_m`` but more than
    ``min_index_gap`` scans apart: revisits, where drift shows."""
    tree = cKDTree(reference[:, :2])
    pairs = np.array(sorted(tree.query_pairs(max_distance_m)), dtype=np.intp).reshape(-1, 2)
    return pairs[np.abs(pairs[:, 1] - pairs[:, 0]) > min_index_gap]


def absolute_trajectory_error(positions: FloatArray, reference_positions: FloatArray) -> FloatArray:
    """Per-pose position error (m) after the rigid 2D alignment that minimises it (Umeyama 1991)."""
    a = np.asarray(positions, dtype=np.float64)[:, :2]
    b = np.asarray(reference_positions, dtype=np.float64)[:, :2]
    mean_a, mean_b = a.mean(axis=0), b.mean(axis=0)
    cov = (b - mean_b).T @ (a - mean_a)
    u, _, vt = np.linalg.svd(cov)
    d = np.sign(np.linalg.det(u @ vt))
    rotation = u @ np.diag([1.0, d]) @ vt
    aligned = (a - mean_a) @ rotation.T + mean_b
    return np.hypot(*(aligned - b).T)


# Relations in the format of the Freiburg SLAM evaluation set (Kümmerle et al. 2009): one relation
# per line, ``[FIXED] t1 t2 x y z roll pitch yaw`` — the pose at time t2 in the frame of the pose
# at time t1 (metres, radians; the published files are planar, z = roll = pitch = 0). Cartographer
# reads the same lines without the leading keyword; both are accepted.
RELATION_KEYWORDS = ("FIXED",)
# A relation's stamp counts as a scan's own when they agree to 10 µs (text written to 6 decimals).
EXACT_STAMP_S = 1e-5


@dataclass(frozen=True)
class Relations:
    """Relations read from a file: times (R,), (R,) and the relative poses (R, 3) of t2 in t1."""

    first: FloatArray
    second: FloatArray
    deltas: FloatArray
    lines: int  # relation lines in the file (readable or not; blank and # lines not counted)
    bad_lines: int
    first_bad: str = ""


def read_relations(path: str | Path) -> Relations:
    """Read a relations file; malformed lines are counted (``bad_lines``, the first in
    ``first_bad``), a file with no readable relation is a one-line error."""
    path = Path(path)
    try:
        text = path.read_text(encoding="ascii", errors="replace")
    except FileNotFoundError:
        raise RoverscanError(f"relations file {path} does not exist") from None
    except OSError as exc:
        raise RoverscanError(f"relations file {path} cannot be read: {exc.strerror}") from None
    rows: list[list[float]] = []
    lines = bad = 0
    first_bad = ""
    for number, line in enumerate(text.splitlines(), start=1):
        fields = line.split()
        if not fields or fields[0].startswith("#"):
            continue
        lines += 1
        if fields[0].upper() in RELATION_KEYWORDS:
            fields = fields[1:]
        try:
            if len(fields) != 8:
                raise ValueError(f"{len(fields)} numbers instead of 8 (t1 t2 x y z roll pitch yaw)")
            values = [float(v) for v in fields]
            if not all(math.isfinite(v) for v in values):
                raise ValueError("a value is not finite")
        except ValueError as exc:
            bad += 1
            first_bad = first_bad or f"line {number}: {exc}"
            continue
        rows.append(values)
    if not rows:
        raise RoverscanError(
            f"relations file {path} holds no readable relation "
            f"('[FIXED] t1 t2 x y z roll pitch yaw' per line){'; first: ' + first_bad if first_bad else ''}"
        )
    table = np.array(rows, dtype=np.float64)
    return Relations(
        first=table[:, 0],
        second=table[:, 1],
        deltas=np.stack([table[:, 2], table[:, 3], wrap_angle(table[:, 7])], axis=-1),
        lines=lines,
        bad_lines=bad,
        first_bad=first_bad,
    )


def write_relations(path: str | Path, stamps: FloatArray, reference: FloatArray, pairs: IndexPairs) -> None:
    """Write the reference's relations for index pairs (P, 2) in the Freiburg format (FIXED lines)."""
    i, j = pairs[:, 0], pairs[:, 1]
    deltas = relative(reference[i], reference[j])
    with open(path, "w", encoding="ascii") as f:
        for a, b, (x, y, yaw) in zip(stamps[i], stamps[j], deltas, strict=True):
            f.write(f"FIXED {a:.6f} {b:.6f} {x:.9f} {y:.9f} 0 0 0 {yaw:.9f}\n")


@dataclass(frozen=True)
class RelationMatch:
    """Relations matched to the scans' stamps: per kept relation the two (fractional) scan
    positions' times, and what was left out."""

    first: FloatArray  # matched times, each within the tolerance of a scan's stamp
    second: FloatArray
    deltas: FloatArray
    exact: int  # relations whose two stamps are both scans' own
    nearest: int  # the others kept: a stamp within the tolerance of a scan, pose interpolated
    max_offset_s: float  # the largest distance of a kept stamp to its nearest scan
    unmatched: int  # a stamp farther than the tolerance from every scan (outside the log, or a gap)
    same_scan: int  # both stamps nearest to the same scan (an empty relation)
    tolerance_s: float


def match_relations(stamps: FloatArray, relations: Relations, tolerance_s: float = 0.1) -> RelationMatch:
    """Keep the relations whose two times are within ``tolerance_s`` of a scan's stamp
    (``stamps`` increasing); the poses there are interpolated between the scans around them."""
    stamps = np.asarray(stamps, dtype=np.float64)

    def nearest(t: FloatArray) -> tuple[IndexPairs, FloatArray]:
        after = (
            np.clip(np.searchsorted(stamps, t), 1, len(stamps) - 1)
            if len(stamps) > 1
            else np.zeros(len(t), dtype=np.intp)
        )
        before = np.maximum(after - 1, 0)
        take_after = np.abs(stamps[after] - t) < np.abs(stamps[before] - t)
        index = np.where(take_after, after, before)
        return index, np.abs(stamps[index] - t)

    index_1, offset_1 = nearest(relations.first)
    index_2, offset_2 = nearest(relations.second)
    within = (offset_1 <= tolerance_s) & (offset_2 <= tolerance_s)
    same = within & (index_1 == index_2)
    keep = within & ~same
    exact = keep & (offset_1 <= EXACT_STAMP_S) & (offset_2 <= EXACT_STAMP_S)
    kept_offsets = np.maximum(offset_1, offset_2)[keep]
    return RelationMatch(
        first=relations.first[keep],
        second=relations.second[keep],
        deltas=relations.deltas[keep],
        exact=int(exact.sum()),
        nearest=int(keep.sum() - exact.sum()),
        max_offset_s=float(kept_offsets.max(initial=0.0)),
        unmatched=int((~within).sum()),
        same_scan=int(same.sum()),
        tolerance_s=tolerance_s,
    )


def poses_at_stamps(stamps: FloatArray, poses: FloatArray, times: FloatArray) -> FloatArray:
    """The poses (one per scan, at ``stamps``) at ``times``: a scan's own pose where a time is its
    stamp (to 10 µs), else interpolated on SE(2) between the scans around it."""
    stamps = np.asarray(stamps, dtype=np.float64)
    times = np.asarray(times, dtype=np.float64)
    result = interpolate_se2(stamps, poses, times)
    index = np.clip(np.searchsorted(stamps, times), 0, len(stamps) - 1)
    for candidate in (index, np.maximum(index - 1, 0)):
        own = np.abs(stamps[candidate] - times) <= EXACT_STAMP_S
        result[own] = poses[candidate[own]]
    return result


def relation_errors(
    stamps: FloatArray, poses: FloatArray, match: RelationMatch
) -> tuple[FloatArray, FloatArray]:
    """Translation (m) and absolute rotation (rad) errors δ_ij ⊖ δ*_ij over matched relations,
    δ_ij the trajectory's motion from time t1 to t2 in t1's frame, δ*_ij the relation's."""
    if len(match.deltas) == 0:
        return np.zeros(0), np.zeros(0)
    estimated = relative(
        poses_at_stamps(stamps, poses, match.first), poses_at_stamps(stamps, poses, match.second)
    )
    return _motion_errors(match.deltas, estimated)
