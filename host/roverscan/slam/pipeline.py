"""The 2D SLAM front end: Hector-style scan-to-map matching with the wheel odometry as a prior.

For every horizontal scan, in order:
1. predict the pose from the odometry increment (or constant velocity without odometry);
2. take the returns into base_link and de-skew them to the scan's stamp;
3. match them against the multi-resolution map by Gauss-Newton with the odometry prior;
4. record how well the scan alone constrains the pose (degeneracy);
5. update the map when the pose moved far enough since the last update.
"""

from __future__ import annotations

import statistics
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from types import EllipsisType

import numpy as np
from numpy.typing import ArrayLike, NDArray

from roverscan.config.rover import Mount
from roverscan.errors import RoverscanError
from roverscan.session.records import LaserScan, Odometry
from roverscan.slam import kernels
from roverscan.slam.backend import KeyframeGraph, LoopClosure, turn_during_scan
from roverscan.slam.config import SlamConfig
from roverscan.slam.deskew import (
    ScanPoints,
    deskew,
    motion_from_odometry,
    motion_from_velocity,
    mount_pose_array,
    scan_to_base,
    sensor_position,
)
from roverscan.slam.grid import LogOddsGrid, OccupancyGrid
from roverscan.slam.matcher import (
    LocalPointMap,
    MatchResult,
    match_scan,
    refine_point_to_line,
    translation_constraint,
)
from roverscan.slam.se2 import (
    PoseTrack,
    compose,
    exp_twist,
    inverse,
    log_pose,
    moved_beyond,
    relative,
    transform_points,
    wrap_angle,
)

FloatArray = NDArray[np.float64]

# A rebuilt map's keyframes are drawn this many at a time (LogOddsGrid.draw_fans' arrays).
_REBUILD_BATCH = 128
# Scans with fewer usable returns than this are not matched (the prediction is kept).
_MIN_POINTS_TO_MATCH = 10


@dataclass
class SlamResult:
    """Poses of base_link in the map frame (base_link at the first scan) and the map.

    ``degeneracy[k]`` is smallest/largest eigenvalue of the scan's information on the position
    (heading marginalised, finest level): near 0 where the scan leaves a direction unconstrained
    (a featureless corridor), near 1 in a well-structured room. ``min_information[k]`` is the
    smallest eigenvalue itself (per m², of the un-weighted Hessian of eq. 10).
    """

    stamps: FloatArray
    poses: FloatArray
    degeneracy: FloatArray
    min_information: FloatArray
    grid: OccupancyGrid
    odometry_track: PoseTrack | None = field(default=None, repr=False)
    keyframe_scans: NDArray[np.intp] = field(default_factory=lambda: np.zeros(0, dtype=np.intp))
    loop_closures: list[LoopClosure] = field(default_factory=list)
    front_end_poses: FloatArray | None = field(default=None, repr=False)

    def pose_at(self, times: ArrayLike) -> FloatArray:
        """base_link in the map frame at any times (M,) → (M, 3).

        With odometry: pose = C(t) ⊕ odom(t), where C_k = pose_k ⊕ ⊖odom(t_k) is the map←odom
        correction at scan k, interpolated between scans — so the motion between scans follows
        the odometry and the result is continuous and equal to pose_k at t_k. Without odometry
        the scan poses are interpolated linearly. Times outside the scans hold the end correction.
        """
        t = np.atleast_1d(np.asarray(times, dtype=np.float64))
        if self.odometry_track is None:
            return PoseTrack(self.stamps, self.poses).at(t)
        odometry_at_scans = self.odometry_track.at(self.stamps)
        corrections = compose(self.poses, inverse(odometry_at_scans))
        return compose(PoseTrack(self.stamps, corrections).at(t), self.odometry_track.at(t))


def odometry_track(odometry: Sequence[Odometry] | None) -> PoseTrack | None:
    """The odometry as an interpolable track, sorted by time; None when there is none."""
    if odometry is None or len(odometry) == 0:
        return None
    stamps = np.array([o.stamp for o in odometry], dtype=np.float64)
    poses = np.array([(o.x, o.y, o.yaw) for o in odometry], dtype=np.float64)
    if not np.all(np.isfinite(stamps)) or not np.all(np.isfinite(poses)):
        raise RoverscanError("odometry holds a non-finite stamp or pose")
    order = np.argsort(stamps, kind="stable")
    stamps, poses = stamps[order], poses[order]
    keep = np.concatenate([[True], np.diff(stamps) > 0])
    return PoseTrack(stamps[keep], poses[keep])


def odometry_information(increment: FloatArray, config: SlamConfig, blind: bool = False) -> FloatArray:
    """Information (3×3) of an odometry increment (dx, dy, dψ): σ grows with distance and turn.

    The translation σ is the same along and across the motion, so the translation block does not
    depend on the frame it is written in. ``blind``: the scan before left the position poorly
    held, and the blind translation σ applies where configured
    (``odometry_blind_sigma_translation_*``).
    """
    distance = float(np.hypot(increment[0], increment[1]))
    turn = abs(float(increment[2]))
    per_m, floor = config.odometry_sigma_translation_per_m, config.odometry_sigma_translation_min_m
    if blind and config.odometry_blind_sigma_translation_per_m is not None:
        per_m = config.odometry_blind_sigma_translation_per_m
        floor = config.odometry_blind_sigma_translation_min_m or floor
    sigma_t = max(per_m * distance, floor)
    sigma_r = max(
        config.odometry_sigma_rotation_per_rad * turn + config.odometry_sigma_rotation_per_m * distance,
        config.odometry_sigma_rotation_min_rad,
    )
    return np.diag([1.0 / sigma_t**2, 1.0 / sigma_t**2, 1.0 / sigma_r**2])


def range_weights(ranges: FloatArray, half_weight_range_m: float | None) -> FloatArray | None:
    """Weights 1 / (1 + (r / r½)²) of returns at ranges r: a lidar's noise grows with range, so a
    return at r½ counts half as much as a near one. None (unweighted, as Hector) when r½ is None."""
    if half_weight_range_m is None:
        return None
    return 1.0 / (1.0 + (ranges / half_weight_range_m) ** 2)


def scan_weights(scan: LaserScan, scan_points: ScanPoints, config: SlamConfig) -> FloatArray | None:
    """The grid match's :func:`range_weights` of a scan's usable returns (in ``scan_points``' order)."""
    return range_weights(scan.ranges[scan_points.beam_order], config.range_weight_m)


class _BeamSpacingMemo:
    """The median beam step of the last scan's angles, kept with the angles' bytes: a scanner's
    scans nearly always share their angles, and the median of a 361-beam scan's steps cost ~60 µs
    per scan (~10 % of the Freiburg 079 front end). Held as one tuple, read and replaced whole."""

    def __init__(self) -> None:
        self._entry: tuple[bytes, float] = (b"", 0.0)

    def of(self, angles: FloatArray) -> float:
        key = np.ascontiguousarray(angles, dtype=np.float64).tobytes()
        entry = self._entry
        if entry[0] != key:
            entry = (key, float(np.median(np.abs(np.diff(angles)))))
            self._entry = entry
        return entry[1]


_BEAM_SPACING = _BeamSpacingMemo()


def residual_sigma(scan: LaserScan, config: SlamConfig) -> float:
    """The grid residual σ for a scan: ``scan_residual_sigma``, scaled by √(reference / spacing)
    where the scan's beams (median angle step) are closer than ``scan_residual_beam_spacing_rad``
    — returns closer than a map cell read the same cells, so a denser scan says no more per
    degree of fan than the reference one."""
    reference = config.scan_residual_beam_spacing_rad
    if reference is None or len(scan.angles) < 2:
        return config.scan_residual_sigma
    spacing = _BEAM_SPACING.of(scan.angles)
    if spacing <= 0.0 or spacing >= 0.99 * reference:
        return config.scan_residual_sigma
    return config.scan_residual_sigma * float(np.sqrt(reference / spacing))


def _check_scans(scans: Sequence[LaserScan]) -> FloatArray:
    if len(scans) == 0:
        raise RoverscanError("run_slam needs at least one horizontal scan, got none")
    stamps = np.array([s.stamp for s in scans], dtype=np.float64)
    if not np.all(np.isfinite(stamps)):
        raise RoverscanError("a horizontal scan has a non-finite stamp")
    bad = np.flatnonzero(np.diff(stamps) <= 0)
    if len(bad):
        k = int(bad[0]) + 1
        raise RoverscanError(
            f"horizontal scan {k} (stamp {stamps[k]:.6f}) is not later than the scan before it"
        )
    return stamps


def fan_outline(
    sensor_xy: FloatArray,
    endpoints: FloatArray,
    beam_order: NDArray[np.intp],
    sample_count: int,
    clearance_m: float,
) -> FloatArray:
    """The closed free-space polygon of a scan: sensor, then every beam in scan order — its return
    pulled back towards the sensor, or the sensor itself without a return.

    Each return is pulled back until it is ``clearance_m`` off the surface it hit, measured
    across the surface (its direction estimated from the neighbouring returns): a beam meeting a
    wall at a glancing angle is pulled back farther, so the fan's edge between returns does not
    run inside the wall's cells and erase them — which would carve false structure along a
    corridor's walls.
    """
    if kernels.AVAILABLE:
        return kernels.fan_outline(
            float(sensor_xy[0]), float(sensor_xy[1]), endpoints, beam_order, sample_count, clearance_m
        )
    outline = np.repeat(sensor_xy[None, :], sample_count + 1, axis=0)
    offset = endpoints - sensor_xy
    length = np.maximum(np.hypot(offset[:, 0], offset[:, 1]), 1e-9)
    beam = offset / length[:, None]
    if len(endpoints) >= 3:
        tangent = np.empty_like(endpoints)
        tangent[1:-1] = endpoints[2:] - endpoints[:-2]
        tangent[0] = endpoints[1] - endpoints[0]
        tangent[-1] = endpoints[-1] - endpoints[-2]
        tangent /= np.maximum(np.hypot(tangent[:, 0], tangent[:, 1]), 1e-9)[:, None]
        sin_incidence = np.abs(beam[:, 0] * tangent[:, 1] - beam[:, 1] * tangent[:, 0])
    else:
        sin_incidence = np.ones(len(endpoints))
    pull_back = clearance_m / np.maximum(sin_incidence, 0.1)
    outline[beam_order + 1] = endpoints - beam * np.minimum(pull_back, 0.5 * length)[:, None]
    return outline


def facing_returns(points: FloatArray, direction: FloatArray, max_angle_rad: float = np.radians(30)) -> int:
    """How many returns (base_link, in beam order) lie on a surface that faces ``direction`` (unit,
    base_link): its tangent, from the neighbouring returns, within ``max_angle_rad`` of square to
    the direction. Such returns — an end wall, a door jamb, a pillar's face — fix the position
    along the direction; walls parallel to it do not."""
    if len(points) < 3:
        return 0
    if kernels.AVAILABLE:  # the same arithmetic in one compiled loop
        return int(
            kernels.facing_returns(
                np.ascontiguousarray(points, dtype=np.float64),
                float(direction[0]),
                float(direction[1]),
                float(np.sin(max_angle_rad)),
            )
        )
    tangent = points[2:] - points[:-2]
    length = np.hypot(tangent[:, 0], tangent[:, 1])
    on_a_surface = (length > 1e-6) & (length < 0.5)  # neighbours 0.5 m apart are an edge, not a surface
    along = np.abs(tangent[:, 0] * direction[0] + tangent[:, 1] * direction[1]) / np.maximum(length, 1e-9)
    return int(np.count_nonzero(on_a_surface & (along < np.sin(max_angle_rad))))


@dataclass
class OdometryScale:
    """Online calibration of the odometry's length scale (wheel slip, effective radius).

    Where the scans fix the position along the direction of travel (enough facing returns, on
    this scan and the one before, so the step is not a snap back after an unobserved stretch),
    the SLAM's step along the odometry's direction is summed against the odometry's length. The
    scale is their ratio, with a prior of 1 worth ``prior_m`` metres (0.1 m with the point-to-line
    refinement, else 2 m), clamped to ±20 %. Along a featureless corridor the prediction then
    follows the calibrated odometry; where the scans fix the position it keeps the raw odometry
    (:attr:`prediction_scale`).
    """

    prior_m: float
    travelled_m: float = 0.0
    matched_m: float = 0.0
    previous_observed: bool = False
    previous_featureless: bool = False

    @property
    def prediction_scale(self) -> float:
        """The scale the prediction uses: the calibrated one where the last scan saw (almost) no
        surface facing the travel, else 1 — where the scans do (partly) fix it, a
        calibrated prior pulls the match and feeds back into the calibration itself (measured on
        the simulated corridor: ATE 2.8 → 9.2 cm when applied everywhere)."""
        return self.scale if self.previous_featureless else 1.0

    @property
    def scale(self) -> float:
        """The current scale of the odometry's translation."""
        ratio = (self.prior_m + self.matched_m) / (self.prior_m + self.travelled_m)
        return float(np.clip(ratio, 0.8, 1.2))

    def observe(
        self,
        odometry_step: FloatArray,
        slam_step: FloatArray,
        points: FloatArray,
        config: SlamConfig,
    ) -> None:
        """Account one scan: the odometry's raw step and the SLAM's step (both in the previous
        pose's frame) and the scan's base_link returns."""
        length = float(np.hypot(odometry_step[0], odometry_step[1]))
        if length < 1e-3:
            return
        direction = odometry_step[:2] / length
        facing = facing_returns(points, direction)
        observed = facing >= config.scale_calibration_min_returns
        self.previous_featureless = facing < config.scale_calibration_featureless_returns
        if observed and self.previous_observed:
            self.travelled_m += length
            self.matched_m += float(slam_step[0] * direction[0] + slam_step[1] * direction[1])
        self.previous_observed = observed


def deskewed_returns(
    scan: LaserScan,
    mount: FloatArray,
    config: SlamConfig,
    track: PoseTrack | None,
    body_twist: FloatArray,
    velocity_known: bool = True,
    scan_points: ScanPoints | None = None,
) -> tuple[ScanPoints, FloatArray]:
    """A scan's usable returns in base_link, moved to the scan's stamp by the motion during the
    revolution: from the odometry, or from the SLAM's own constant velocity ``body_twist``, or
    (``odometry_when_turning``) from the odometry only where it turns fast — the SLAM velocity of
    the last two poses misses the first scans of a turn in place, which cost the corridor's map
    ~4° of heading. Before the SLAM has two poses (``velocity_known`` False) the odometry is used
    whatever the source, since there is no velocity yet. ``scan_points``: the scan's returns in
    base_link from an earlier call (a scan de-skewed again), else taken from the scan."""
    if scan_points is None:
        scan_points = scan_to_base(scan, mount, config.min_range_m, min(config.max_range_m, scan.range_max))
    points = scan_points.points
    # A scanner without per-sample times (CARMEN logs: offsets all 0) needs no de-skew.
    if config.deskew and len(points) and np.any(scan.time_offsets):
        offsets = scan.time_offsets[scan_points.beam_order]
        motion: FloatArray | None = None
        use_odometry = track is not None and (config.deskew_source != "slam_velocity" or not velocity_known)
        if track is not None and use_odometry and config.deskew_source == "odometry_when_turning":
            if velocity_known:
                first, last = float(offsets.min()), float(offsets.max())
                ends = track.at(scan.stamp + np.array([first, last]))
                turn = abs(float(wrap_angle(ends[1, 2] - ends[0, 2])))
                use_odometry = last > first and turn >= config.deskew_turn_rate_rad_s * (last - first)
        if track is not None and use_odometry:
            motion = motion_from_odometry(track, scan.stamp, offsets)
        if motion is not None:
            points = deskew(points, motion)
        elif kernels.AVAILABLE:  # the same arithmetic in one compiled loop
            points = kernels.deskew_by_velocity(points, np.asarray(body_twist, dtype=np.float64), offsets)
        else:
            points = deskew(points, motion_from_velocity(body_twist, offsets))
    return scan_points, points


def match_with_prior(
    levels: Sequence[LogOddsGrid],
    scan: LaserScan,
    scan_points: ScanPoints,
    points: FloatArray,
    predicted: FloatArray,
    prior_information: FloatArray | None,
    config: SlamConfig,
    start: FloatArray | None = None,
    search: bool | None = None,
    robust: bool | None = None,
    weights: FloatArray | EllipsisType | None = ...,
) -> MatchResult:
    """Scan-to-map matching from the prediction (or from ``start``), with the odometry prior at
    the prediction when it has information (Hector eq. 4–11), far returns down-weighted. With
    ``search`` it starts from :func:`prediction_search`'s pose (when ``prediction_search_m`` is
    set and no ``start`` is given); with ``robust`` a match that ends χ² > c² from the prediction
    is made again with the prior's information × 1 / (1 + χ²/c²) (``robust_odometry_prior`` c).
    ``weights``: the returns' :func:`scan_weights` when the caller has them already."""
    if isinstance(weights, EllipsisType):
        weights = scan_weights(scan, scan_points, config)
    # By default the prediction search and the robust prior run on every match unless they are
    # kept for recovering poor matches (prediction_search_below, run_slam's recover_poor_match).
    if search is None:
        search = config.prediction_search_below is None
    if robust is None:
        robust = config.prediction_search_below is None
    if search and start is None and config.prediction_search_m is not None and len(levels) > 0:
        start = prediction_search(levels[-1], points, weights, predicted, config)

    def match(information: FloatArray | None) -> MatchResult:
        return match_scan(
            levels,
            points,
            predicted if start is None else start,
            predicted if information is not None else None,
            information,
            residual_sigma(scan, config),
            config.iterations_per_level,
            config.iterations_finest,
            config.convergence_m,
            config.convergence_rad,
            config.max_step_m,
            config.max_step_rad,
            weights,
        )

    result = match(prior_information)
    if robust and config.robust_odometry_prior is not None and prior_information is not None:
        error = result.pose - predicted
        error[2] = wrap_angle(error[2])
        chi2 = float(error @ prior_information @ error)
        if chi2 > config.robust_odometry_prior**2:
            result = match(prior_information / (1.0 + chi2 / config.robust_odometry_prior**2))
    return result


# The median of a χ² variable with 3 degrees of freedom.
_CHI2_3_MEDIAN = 2.366


class OdometryNoise:
    """How much noisier the odometry is than the prior's model, from the matches it was given.

    For a match with prior information Ω (as used, already scaled) and scan information I_s that
    ended e = pose − prediction away from the prediction, the scan-only pose is
    prediction + I_s⁻¹(I_s + Ω) e (linearised), and its normalised innovation against the
    prediction is NIS = e'(Ω + Ω I_s⁻¹ Ω) e — χ²(3) if both models are right. κ²·NIS over the last
    ``window`` matches, its median / 2.366, is the scale κ² of the odometry covariance that would
    make them consistent (clipped to [1, max_scale])."""

    def __init__(self, window: int, max_scale: float, min_scale: float = 1.0) -> None:
        self.window = window
        self.max_scale = max_scale
        self.min_scale = min_scale
        self.values: list[float] = []
        self.estimate = 1.0  # κ² from the recent innovations
        self.scale2 = 1.0  # the κ² applied: 1 while the estimate is below min_scale

    def observe(self, error: FloatArray, prior_information: FloatArray, scan_information: FloatArray) -> None:
        nis = innovation_nis(error, prior_information, scan_information)
        if not np.isfinite(nis):
            return
        self.values.append(self.scale2 * nis)
        if len(self.values) > self.window:
            del self.values[0]
        if len(self.values) >= 10:
            self.estimate = min(max(statistics.median(self.values) / _CHI2_3_MEDIAN, 1.0), self.max_scale)
            self.scale2 = self.estimate if self.estimate >= self.min_scale else 1.0


def pose_scores(grid: LogOddsGrid, points: FloatArray, weights: FloatArray, poses: FloatArray) -> FloatArray:
    """Σ w·M of the returns at each candidate pose (K, 3) on one map level (bilinear M)."""
    if kernels.AVAILABLE:
        scores = np.empty(len(poses))
        kernels.pose_scores(
            grid.probability,
            float(grid.origin[0]),
            float(grid.origin[1]),
            grid.resolution,
            np.ascontiguousarray(points, dtype=np.float64),
            np.ascontiguousarray(weights, dtype=np.float64),
            np.ascontiguousarray(poses, dtype=np.float64),
            scores,
        )
        return scores
    c, s = np.cos(poses[:, 2]), np.sin(poses[:, 2])
    xs = c[:, None] * points[None, :, 0] - s[:, None] * points[None, :, 1] + poses[:, :1]
    ys = s[:, None] * points[None, :, 0] + c[:, None] * points[None, :, 1] + poses[:, 1:2]
    m, _ = grid.interpolate(np.stack([xs.ravel(), ys.ravel()], axis=-1))
    return np.asarray(m.reshape(len(poses), len(points)) @ weights, dtype=np.float64)


def prediction_search(
    grid: LogOddsGrid,
    points: FloatArray,
    weights: FloatArray | None,
    predicted: FloatArray,
    config: SlamConfig,
) -> FloatArray:
    """A start for the matching near ``predicted``: on ``grid`` (the coarsest level), the heading
    within ±prediction_search_rad (steps of prediction_search_step_rad) at which the scan's
    returns read the highest weighted sum of occupancy, then at that heading the shift within
    ±prediction_search_m (steps of half a cell) that reads the most. The prediction itself
    unless a candidate reads more: wheel odometry can err by tens of degrees in a turn on the spot,
    beyond the Gauss-Newton matching's reach."""
    assert config.prediction_search_m is not None
    w = np.ones(len(points)) if weights is None else weights
    count_r = int(np.floor(config.prediction_search_rad / config.prediction_search_step_rad))
    turns = np.arange(-count_r, count_r + 1) * config.prediction_search_step_rad
    candidates = np.repeat(np.asarray(predicted, dtype=np.float64)[None, :], len(turns), axis=0)
    candidates[:, 2] += turns
    heading_scores = pose_scores(grid, points, w, candidates)
    best_score, best = float(heading_scores[count_r]), np.array(predicted, dtype=np.float64)
    step_m = grid.resolution / 2
    count_t = int(np.floor(config.prediction_search_m / step_m))
    offsets = np.arange(-count_t, count_t + 1) * step_m
    dx, dy = np.meshgrid(offsets, offsets, indexing="ij")
    h = int(np.argmax(heading_scores))  # the first of equal readings
    shifted = np.stack(
        [predicted[0] + dx.ravel(), predicted[1] + dy.ravel(), np.full(dx.size, candidates[h, 2])], axis=-1
    )
    scores = pose_scores(grid, points, w, shifted)
    k = int(np.argmax(scores))
    if scores[k] > best_score + 1e-9:
        best = shifted[k]
    return best


# A recovered match must read this much more than the poor one to replace it.
_RECOVERY_GAIN = 1.2


def innovation_nis(error: FloatArray, prior_information: FloatArray, scan_information: FloatArray) -> float:
    """The normalised innovation e'(Ω + Ω I_s⁻¹ Ω) e of a match that ended e = pose − prediction
    from the prediction, under prior information Ω and scan information I_s: the scan-only pose is
    prediction + I_s⁻¹(I_s + Ω) e (linearised), and this its χ² against the prediction with the
    covariance Ω⁻¹ + I_s⁻¹ — χ²(3) when both models hold. I_s's eigenvalues are floored at 1e-6 of
    its largest (a degenerate scan says nothing along its free direction)."""
    # In Python floats with the adjugate where no eigenvalue can be under the floor (λmin ≥
    # det / trace², λmax ≤ trace): one call per scan, and numpy's small-array calls cost ~30 µs.
    (a, b, c), (_, d, e), (_, _, f) = np.asarray(scan_information, dtype=np.float64).tolist()
    trace = a + d + f
    adj = (d * f - e * e, c * e - b * f, b * e - c * d, a * f - c * c, b * c - a * e, a * d - b * b)
    det = a * adj[0] + b * adj[1] + c * adj[2]
    ex, ey, eh = np.asarray(error, dtype=np.float64).tolist()
    rows = np.asarray(prior_information, dtype=np.float64).tolist()
    g = [r[0] * ex + r[1] * ey + r[2] * eh for r in rows]  # Ω e
    if trace > 0 and det > 1e-6 * trace**3 and trace > 1e-6:
        ix, iy, ih = (
            (adj[0] * g[0] + adj[1] * g[1] + adj[2] * g[2]) / det,
            (adj[1] * g[0] + adj[3] * g[1] + adj[4] * g[2]) / det,
            (adj[2] * g[0] + adj[4] * g[1] + adj[5] * g[2]) / det,
        )
        return ex * g[0] + ey * g[1] + eh * g[2] + g[0] * ix + g[1] * iy + g[2] * ih
    eigenvalues, vectors = np.linalg.eigh(scan_information)
    floor = max(float(eigenvalues.max()) * 1e-6, 1e-12)
    inverse = (vectors / np.maximum(eigenvalues, floor)) @ vectors.T
    omega = prior_information
    return float(error @ (omega + omega @ inverse @ omega) @ error)


def recover_poor_match(
    levels: Sequence[LogOddsGrid],
    scan: LaserScan,
    scan_points: ScanPoints,
    points: FloatArray,
    predicted: FloatArray,
    prior_information: FloatArray | None,
    config: SlamConfig,
    result: MatchResult,
    recent_scores: list[float],
    turn_rad: float = 0.0,
    weights: FloatArray | EllipsisType | None = ...,
) -> MatchResult:
    """``result``, or the match made again from the prediction search's best pose with the robust
    prior when ``result`` reads less than ``prediction_search_below`` × the median of the recent
    scans' weighted mean occupancy on the finest level (or ``turn_rad`` exceeds
    ``prediction_search_turn_rad``); the new match is kept if it reads ``_RECOVERY_GAIN`` (20 %) more.
    ``recent_scores`` (the last 20) gets the kept match's reading; ``weights`` as for
    :func:`match_with_prior`."""
    assert config.prediction_search_below is not None
    if isinstance(weights, EllipsisType):
        weights = scan_weights(scan, scan_points, config)
    w = np.ones(len(points)) if weights is None else weights
    total = float(w.sum())

    def score(pose: FloatArray) -> float:
        return float(pose_scores(levels[0], points, w, pose[None, :])[0]) / max(total, 1e-12)

    value = score(result.pose)
    # The first scans have no history to compare with: their matches are always checked.
    poor = len(recent_scores) < 10 or value < config.prediction_search_below * statistics.median(
        recent_scores
    )
    if config.prediction_search_turn_rad is not None and turn_rad > config.prediction_search_turn_rad:
        poor = True  # wheel odometry errs most in turns
    if poor:
        start = prediction_search(levels[-1], points, weights, predicted, config)
        coarse = pose_scores(levels[-1], points, w, np.stack([result.pose, start]))
        # Matched again only when the search found a pose reading more than the match on the
        # coarsest level (in a turn the match mostly stands, and the re-match costs a match).
        if coarse[1] > coarse[0]:
            again = match_with_prior(
                levels,
                scan,
                scan_points,
                points,
                predicted,
                prior_information,
                config,
                start=start,
                search=False,
                robust=True,
                weights=weights,
            )
            again_value = score(again.pose)
            if again_value > value * _RECOVERY_GAIN:
                result, value = again, again_value
    recent_scores.append(value)
    if len(recent_scores) > 20:
        del recent_scores[0]
    return result


def refit_motion(
    previous_pose: FloatArray,
    matched_pose: FloatArray,
    interval_s: float,
    used_twist: FloatArray,
    time_offsets: FloatArray,
    config: SlamConfig,
) -> FloatArray | None:
    """The body twist from the previous scan's pose to this scan's matched one, when de-skewing
    with it instead of ``used_twist`` (the velocity of the two poses before, a scan older) would
    change the scan's turn over its revolution by more than ``deskew_refit_rad`` or its travel by
    more than ``deskew_refit_m``; else None (also for scanners without per-sample times, and when
    the SLAM velocity is never used to de-skew).

    The scan's samples span [stamp, stamp + revolution] and the next scan starts where it ends, so
    the newest motion estimate is a scan closer to the revolution's own than the prediction's.
    """
    if config.deskew_refit_rad is None or not config.deskew or config.deskew_source == "odometry":
        return None
    if interval_s <= 0 or len(time_offsets) == 0:
        return None
    span = float(np.max(time_offsets) - np.min(time_offsets))
    if span <= 0:
        return None
    twist = log_pose(relative(previous_pose, matched_pose)) / interval_s
    change = (twist - used_twist) * span
    if abs(float(change[2])) > config.deskew_refit_rad or float(np.hypot(change[0], change[1])) > (
        config.deskew_refit_m
    ):
        return twist
    return None


def new_local_point_map(config: SlamConfig, scanner_range_m: float) -> LocalPointMap | None:
    """The keyframe returns the point-to-line refinement matches against; None when it is off or the
    scanner reaches farther than ``refinement_max_scanner_range_m`` (``scanner_range_m``: its
    range_max)."""
    if not config.point_refinement or scanner_range_m > config.refinement_max_scanner_range_m:
        return None
    return LocalPointMap(
        config.refinement_keyframes,
        config.refinement_keyframe_distance_m,
        config.refinement_keyframe_angle_rad,
        config.refinement_max_distance_m,
    )


def new_odometry_scale(config: SlamConfig, local_map: LocalPointMap | None) -> OdometryScale:
    """The odometry's online length calibration, its prior lighter where the point-to-line
    refinement runs (``local_map`` not None)."""
    if local_map is None:
        return OdometryScale(config.scale_calibration_prior_m)
    return OdometryScale(config.scale_calibration_prior_refined_m)


def refine_and_remember(
    local_map: LocalPointMap | None,
    scan: LaserScan,
    scan_points: ScanPoints,
    points: FloatArray,
    pose: FloatArray,
    config: SlamConfig,
    odometry_step: FloatArray | None = None,
) -> FloatArray:
    """The grid-matched ``pose`` refined point-to-line against the local keyframes (returns within
    the refinement's range, range-weighted as in the grid match), and the scan kept as a keyframe
    when one is due."""
    if local_map is None:
        return pose
    if odometry_step is not None and _standing(odometry_step):
        # A standing rover's pose is its last: refining the same scene against the same keyframe
        # scan after scan let the refinement's small bias accumulate (a waiting rover crept 2.6 cm
        # and 1.3° in 7 s, then snapped back at the correction limit).
        return pose
    ranges = scan.ranges[scan_points.beam_order]
    near = ranges <= config.refinement_max_range_m
    refined = refine_point_to_line(
        local_map,
        points[near],
        pose,
        config.refinement_sigma_m,
        config.refinement_iterations,
        config.refinement_degenerate_ratio,
        range_weights(ranges[near], config.range_weight_m),
    )
    moved = float(np.hypot(refined[0] - pose[0], refined[1] - pose[1]))
    if moved > config.refinement_max_correction_m or abs(float(wrap_angle(refined[2] - pose[2]))) > (
        config.refinement_max_correction_rad
    ):
        refined = pose  # more than a sub-cell correction: wrong pairs, the grid's pose stands
    if local_map.is_due(refined):
        local_map.add(refined, points, ranges, config.refinement_max_range_m)
    return refined


def _standing(odometry_step: FloatArray) -> bool:
    """Whether an odometry step (dx, dy, dψ) is no motion at all (below 1 mm and 1 mrad)."""
    return bool(np.hypot(odometry_step[0], odometry_step[1]) < 1e-3 and abs(odometry_step[2]) < 1e-3)


def run_slam(
    scans: Sequence[LaserScan],
    odometry: Sequence[Odometry] | None,
    lidar_mount: Mount,
    config: SlamConfig = SlamConfig(),
    progress: Callable[[int, int], None] | None = None,
) -> SlamResult:
    """Estimate base_link's pose at every horizontal scan and build the occupancy map.

    ``scans`` in time order; ``odometry`` the wheel odometry (any rate, any frame) or None;
    ``lidar_mount`` the horizontal lidar on base_link (x, y, yaw used). ``progress(done, total)``
    is called after every scan.
    """
    stamps = _check_scans(scans)
    track = odometry_track(odometry)
    mount = mount_pose_array(lidar_mount.x_m, lidar_mount.y_m, lidar_mount.yaw)
    levels = new_map_levels(config, (0.0, 0.0))
    count = len(scans)
    poses = np.zeros((count, 3))
    degeneracy = np.zeros(count)
    min_information = np.zeros(count)
    odometry_at_scans = track.at(stamps) if track is not None else None
    last_update_pose: FloatArray | None = None
    keyframes = KeyframeGraph(config) if config.loop_closure else None
    keyframe_beams: list[tuple[NDArray[np.intp], int]] = []
    scan_keyframe = np.zeros(count, dtype=np.intp)
    scan_offsets = np.zeros((count, 3))
    local_map = new_local_point_map(config, float(np.median([s.range_max for s in scans])))
    odometry_scale = new_odometry_scale(config, local_map)
    match_scores: list[float] = []
    # With the recovery configured, the search and the robust prior are kept for the matches that
    # need them (a poor match, or odometry that the scan contradicts).
    recovery = config.prediction_search_m is not None and config.prediction_search_below is not None
    odometry_noise = (
        OdometryNoise(
            config.odometry_noise_window, config.odometry_noise_max_scale, config.odometry_noise_min_scale
        )
        if config.adaptive_odometry_noise
        else None
    )

    for k, scan in enumerate(scans):
        # 1. Prediction: odometry increment (its length calibrated), or constant velocity.
        prior_information = None
        raw_increment: FloatArray | None = None
        # Constant body velocity of the last two SLAM poses (prediction and de-skew without odometry).
        body_twist = np.zeros(3)
        if k >= 2:
            body_twist = log_pose(relative(poses[k - 2], poses[k - 1])) / (stamps[k - 1] - stamps[k - 2])
        if k == 0:
            predicted = np.zeros(3)
        elif odometry_at_scans is not None:
            raw_increment = relative(odometry_at_scans[k - 1], odometry_at_scans[k])
            increment = raw_increment.copy()
            increment[:2] *= odometry_scale.prediction_scale
            predicted = compose(poses[k - 1], increment)
            if config.use_odometry_prior:
                blind = bool(degeneracy[k - 1] < config.odometry_blind_degeneracy)
                prior_information = odometry_information(increment, config, blind)
                if odometry_noise is not None:
                    prior_information = prior_information / odometry_noise.scale2
        else:
            predicted = compose(poses[k - 1], exp_twist(body_twist * (stamps[k] - stamps[k - 1])))

        # 2. Returns in base_link, de-skewed to the stamp.
        scan_points, points = deskewed_returns(scan, mount, config, track, body_twist, k >= 2)

        # 3. Scan-to-map matching with the odometry prior.
        pose = predicted
        if k > 0 and len(points) >= _MIN_POINTS_TO_MATCH:
            # The returns' range weights once for the scan's matches (the de-skew again below
            # keeps the returns' order).
            weights = scan_weights(scan, scan_points, config)
            result = match_with_prior(
                levels,
                scan,
                scan_points,
                points,
                predicted,
                prior_information,
                config,
                search=not recovery,
                robust=not recovery,
                weights=weights,
            )
            if recovery:
                # A turn is checked only while the matches show odometry noisier than its model
                # (κ² ≥ prediction_search_turn_min_noise): odometry that fits it turns as the
                # matches do, and ACES's synthetic odometry turned > 10° before 234 of its 440
                # scans (the searches cost 0.11 s of its ~0.96 s, the poses the same).
                noisy = (
                    odometry_noise is None
                    or odometry_noise.estimate >= config.prediction_search_turn_min_noise
                )
                turn = abs(float(raw_increment[2])) if raw_increment is not None and noisy else 0.0
                result = recover_poor_match(
                    levels,
                    scan,
                    scan_points,
                    points,
                    predicted,
                    prior_information,
                    config,
                    result,
                    match_scores,
                    turn,
                    weights,
                )
            twist = refit_motion(
                poses[k - 1], result.pose, stamps[k] - stamps[k - 1], body_twist, scan.time_offsets, config
            )
            if twist is not None and k >= 2:
                # De-skewed again with the newer motion and matched on the finest level from there
                # (the odometry de-skew of fast turns and of the first scans is kept as it is).
                scan_points, points = deskewed_returns(scan, mount, config, track, twist, True, scan_points)
                result = match_with_prior(
                    levels[:1],
                    scan,
                    scan_points,
                    points,
                    predicted,
                    prior_information,
                    config,
                    result.pose,
                    robust=not recovery,
                    weights=weights,
                )
            if odometry_noise is not None and prior_information is not None:
                error = result.pose - predicted
                error[2] = wrap_angle(error[2])
                information = result.scan_hessian / residual_sigma(scan, config) ** 2
                odometry_noise.observe(error, prior_information, information)
            # 4. Degeneracy of the scan's own information.
            min_information[k], degeneracy[k] = translation_constraint(result.scan_hessian)
            pose = refine_and_remember(
                local_map, scan, scan_points, points, result.pose, config, raw_increment
            )
        elif k == 0 and len(points):
            # The first scan seeds the local map.
            pose = refine_and_remember(local_map, scan, scan_points, points, pose, config)
        poses[k] = pose
        if config.odometry_scale_calibration and raw_increment is not None and k > 0:
            step = relative(poses[k - 1], pose)
            odometry_scale.observe(raw_increment, step, points, config)

        # 5. Back end: keyframes, loop closures, and a rebuilt map after a large correction.
        if keyframes is not None:
            if keyframes.is_due(pose) and len(points):
                turn = turn_during_scan(poses[k - 1], pose, stamps[k] - stamps[k - 1], scan.time_offsets)
                node = keyframes.add(k, pose, points, turn)
                keyframe_beams.append((scan_points.beam_order, scan_points.sample_count))
                if keyframes.close_loops(node) and keyframes.local_map_disagrees():
                    pose = keyframes.restart_front_end()
                    poses[k] = pose
                    levels = rebuilt_map(config, keyframes, keyframe_beams, mount)
                    last_update_pose = pose.copy()
                    if local_map is not None:
                        local_map.clear()
            scan_keyframe[k] = len(keyframes.front_poses) - 1
            scan_offsets[k] = relative(keyframes.front_poses[-1], pose) if keyframes.front_poses else 0.0

        # 6. Map update (log-odds, free fan, occupied endpoints) after enough motion.
        if len(points) and map_update_due(last_update_pose, pose, config):
            update_map(levels, pose, points, scan_points.beam_order, scan_points.sample_count, mount)
            last_update_pose = pose.copy()
        if progress is not None:
            progress(k + 1, count)

    front_end_poses = poses
    keyframe_scans = np.zeros(0, dtype=np.intp)
    loops: list[LoopClosure] = []
    if keyframes is not None and keyframes.front_poses:
        keyframes.finish()
        poses = keyframes.scan_poses(scan_keyframe, scan_offsets, stamps)
        keyframe_scans = np.array(keyframes.scan_index, dtype=np.intp)
        loops = keyframes.loops
        if loops:  # only the finest level is handed on
            levels = rebuilt_map(config.model_copy(update={"levels": 1}), keyframes, keyframe_beams, mount)
    return SlamResult(
        stamps=stamps,
        poses=poses,
        degeneracy=degeneracy,
        min_information=min_information,
        grid=levels[0].to_occupancy_grid(),
        odometry_track=track,
        keyframe_scans=keyframe_scans,
        loop_closures=loops,
        front_end_poses=front_end_poses,
    )


def new_map_levels(config: SlamConfig, centre: tuple[float, float]) -> list[LogOddsGrid]:
    """Empty map levels, finest first, each twice as coarse as the one before."""
    return [
        LogOddsGrid(
            config.resolution_m * 2**k,
            centre,
            config.initial_map_size_m,
            config.log_odds_free,
            config.log_odds_occupied,
            config.log_odds_limit,
        )
        for k in range(config.levels)
    ]


def update_map(
    levels: list[LogOddsGrid],
    pose: FloatArray,
    points: FloatArray,
    beam_order: NDArray[np.intp],
    sample_count: int,
    mount: FloatArray,
) -> None:
    """Enter one scan (base_link returns) seen from ``pose`` into every map level."""
    sensor_xy = sensor_position(pose, mount)
    if kernels.AVAILABLE and len(points):
        # The returns moved and their box in one compiled pass (transform_points' arithmetic, the
        # pose's cosine and sine as numpy gives them), every level's polygon and cells in one call
        # (update_fans).
        yaw = np.asarray(pose, dtype=np.float64)[..., 2]
        endpoints, lower, upper = kernels.fan_endpoints(
            float(pose[0]),
            float(pose[1]),
            float(np.cos(yaw)),
            float(np.sin(yaw)),
            np.ascontiguousarray(points, dtype=np.float64),
            float(sensor_xy[0]),
            float(sensor_xy[1]),
        )
        LogOddsGrid.update_fans(levels, sensor_xy, endpoints, beam_order, sample_count, lower, upper)
        return
    endpoints = transform_points(pose, points)
    for grid in levels:
        outline = fan_outline(sensor_xy, endpoints, beam_order, sample_count, grid.resolution)
        grid.update(sensor_xy, endpoints, outline)


def rebuilt_map(
    config: SlamConfig,
    keyframes: KeyframeGraph,
    beams: list[tuple[NDArray[np.intp], int]],
    mount: FloatArray,
) -> list[LogOddsGrid]:
    """The map made again from the keyframes at their optimised poses (where the path passed a
    place several times, only the newest keyframe there: ``KeyframeGraph.map_keyframes``)."""
    poses = keyframes.graph.poses
    # Only the finest level is drawn; each coarser one is pooled from the one below it (the
    # largest log-odds of the four cells it covers): drawing them cost ~30 % of a rebuild.
    finest = new_map_levels(config.model_copy(update={"levels": 1}), (float(poses[0, 0]), float(poses[0, 1])))
    drawn = keyframes.map_keyframes()
    # Grown once to hold every drawn return (grown scan by scan, the grids were copied several
    # times per rebuild: ~40 % of a rebuild's time on the ACES log); the box from the corners of
    # each keyframe's own box of returns (KeyframeGraph.map_box), so no return is moved twice.
    lower, upper = keyframes.map_box(drawn)
    grid = finest[0]
    grid.ensure_contains(lower, upper, margin_m=4 * grid.resolution, empty=True)
    grid.defer_probability()  # computed once at the end
    if kernels.AVAILABLE and drawn:
        # The drawn keyframes' returns, windows, polygons and cells in one compiled call per
        # _REBUILD_BATCH of them, then the fill and the cell update fan by fan (draw_fans): the
        # same map as update_map's, the batch's arrays bounded (Freiburg 079 draws ~850 fans).
        for first in range(0, len(drawn), _REBUILD_BATCH):
            batch = drawn[first : first + _REBUILD_BATCH]
            kept = [keyframes.points[k] for k in batch]
            starts = np.zeros(len(batch) + 1, dtype=np.int64)
            starts[1:] = np.cumsum([len(p) for p in kept])
            LogOddsGrid.draw_fans(
                finest,
                poses[np.asarray(batch, dtype=np.intp)],
                np.array([sensor_position(poses[k], mount) for k in batch], dtype=np.float64).reshape(-1, 2),
                np.ascontiguousarray(np.concatenate(kept), dtype=np.float64),
                starts,
                np.concatenate([beams[k][0] for k in batch]).astype(np.intp),
                np.array([beams[k][1] for k in batch], dtype=np.int64),
            )
    else:
        for k in drawn:
            beam_order, sample_count = beams[k]
            update_map(finest, poses[k], keyframes.points[k], beam_order, sample_count, mount)
    grid.refresh_probability()
    levels = [grid]
    while len(levels) < config.levels:
        levels.append(LogOddsGrid.pooled_from(levels[-1]))
    return levels


def map_update_due(last: FloatArray | None, pose: FloatArray, config: SlamConfig) -> bool:
    """Whether a scan at ``pose`` is drawn into the map: moved or turned enough since the last."""
    return moved_beyond(last, pose, config.map_update_distance_m, config.map_update_angle_rad)
