"""Parameters of the 2D SLAM front end, as one validated model with documented defaults."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

Positive = Annotated[float, Field(gt=0)]
NonNegative = Annotated[float, Field(ge=0)]


class SlamConfig(BaseModel):
    """Every knob of :func:`roverscan.slam.run_slam`. Lengths in metres, angles in radians.

    The defaults suit the rover (RPLidar A1, 12 m range, 4–5 cm per revolution); the CARMEN
    benchmark uses a coarser map and a longer range for the SICK logs.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    # --- the multi-resolution map (Kohlbrecher et al. 2011, Sect. IV.C) ---
    resolution_m: Positive = Field(default=0.05, description="Cell size of the finest map level.")
    levels: Annotated[int, Field(ge=1, le=5)] = Field(
        default=3, description="Number of map levels; each is twice as coarse as the one below."
    )
    log_odds_free: float = Field(default=-0.4, description="Log-odds added to cells a beam passed through.")
    log_odds_occupied: float = Field(default=2.2, description="Log-odds added to the cell a beam ended in.")
    log_odds_limit: Positive = Field(
        default=6.0, description="Log-odds are clamped to ±this, so the map can still change its mind."
    )
    map_update_distance_m: NonNegative = Field(
        default=0.08,
        description="The map is updated only after the pose moved this far since the last update.",
    )
    map_update_angle_rad: NonNegative = Field(
        default=0.08, description="… or turned this much since the last update."
    )
    initial_map_size_m: Positive = Field(
        default=20.0, description="Side of the map allocated at start; it grows by itself when needed."
    )

    # --- the scan ---
    min_range_m: NonNegative = Field(default=0.15, description="Returns nearer than this are ignored.")
    max_range_m: Positive = Field(
        default=12.0, description="Returns farther than this (or than the scan's range_max) are ignored."
    )
    deskew: bool = Field(default=True, description="Move every sample to the scan's stamp using the motion.")
    deskew_source: Literal["odometry", "slam_velocity", "odometry_when_turning"] = Field(
        default="odometry_when_turning",
        description="Motion used to de-skew: the odometry interpolated at each sample's time, the "
        "constant velocity of the last two SLAM poses (always used when there is no odometry), or "
        "the odometry only while it turns faster than deskew_turn_rate_rad_s and the SLAM velocity "
        "otherwise. With 40-count encoders the odometry heading over one revolution is quantised by "
        "~1.25°, as large as a slow motion itself; in a fast turn in place the SLAM velocity lags "
        "the start of the turn by a scan, while the quantisation is small beside the ~11° turned "
        "per revolution (docs/slam.md).",
    )
    deskew_turn_rate_rad_s: Positive = Field(
        default=0.35,
        description="Turn rate of the odometry over a revolution (20°/s) above which "
        "odometry_when_turning de-skews with the odometry.",
    )

    deskew_refit_rad: Positive | None = Field(
        default=2e-3,
        description="After a scan is matched, its motion during the revolution is estimated again "
        "from the previous pose to the matched one (the SLAM velocity of the prediction is a scan "
        "older); where that changes the turn over the revolution by more than this (2 mrad moves a "
        "return 5 m away by 1 cm) or the travel by deskew_refit_m, the scan is de-skewed with it and "
        "matched again on the finest level. None: de-skew once. Simulated worlds, seeds 1–3: loop "
        "edges' error 1.44 cm / 0.26° → 1.09 cm / 0.11°, mean ATE 3.97 → 3.57 cm (docs/slam.md).",
    )
    deskew_refit_m: Positive = Field(
        default=0.01, description="… or changes the travel over the revolution by more than this."
    )
    # --- Gauss-Newton scan matching (Kohlbrecher et al. 2011, eq. 4–11) ---
    iterations_per_level: Annotated[int, Field(ge=1, le=50)] = Field(
        default=4, description="Gauss-Newton iterations on every level except the finest."
    )
    iterations_finest: Annotated[int, Field(ge=1, le=50)] = Field(
        default=6, description="Gauss-Newton iterations on the finest level."
    )
    convergence_m: Positive = Field(
        default=1e-4, description="Iteration on a level stops when a step moves less than this …"
    )
    convergence_rad: Positive = Field(default=1e-4, description="… and turns less than this.")
    scan_residual_sigma: Positive = Field(
        default=0.3,
        description="Noise of one map residual 1 − M(S_i(ξ)); sets how much the scan is trusted "
        "against the odometry prior (the scan information is H / σ²).",
    )
    scan_residual_beam_spacing_rad: Positive | None = Field(
        default=None,
        description="Beam spacing scan_residual_sigma is meant for. A scan whose beams are closer "
        "(a 0.5° SICK against 1°) has its residual σ scaled by √(this / spacing), so its information "
        "per degree of fan stays the same: neighbouring returns closer than a map cell read the same "
        "cells, so their residuals are not independent. None: σ as given for any spacing.",
    )
    range_weight_m: Positive | None = Field(
        default=2.0,
        description="Range at which a return's weight in the matching halves (weights 1/(1+(r/r½)²)); "
        "None weighs all returns equally as Hector does.",
    )
    max_step_m: Positive = Field(
        default=0.3, description="Largest translation one Gauss-Newton step may take (guards flat minima)."
    )
    max_step_rad: Positive = Field(
        default=0.3, description="Largest rotation one Gauss-Newton step may take."
    )

    # --- the point-to-line refinement after the grid match (matcher.refine_point_to_line) ---
    point_refinement: bool = Field(
        default=True,
        description="Refine every grid-matched pose by point-to-line ICP against the returns of the "
        "last keyframes (the grid aims at cell centres, the returns lie on the surfaces).",
    )
    refinement_max_scanner_range_m: Positive = Field(
        default=15.0,
        description="The refinement runs only for scanners whose range_max is at most this (the "
        "rover's RPLidar: sub-millimetre noise near, so the grid's cell-centre bias dominates). "
        "Long-range SICK-class scanners (1 cm noise at every range) are matched on the grid alone: "
        "on Freiburg 079 the refinement made the consecutive error 0.0135 → 0.0159 m.",
    )
    refinement_keyframes: Annotated[int, Field(ge=1)] = Field(
        default=10, description="Keyframes whose returns the refinement matches against."
    )
    refinement_keyframe_distance_m: Positive = Field(
        default=0.25, description="A refinement keyframe after the pose moved this far …"
    )
    refinement_keyframe_angle_rad: Positive = Field(default=0.15, description="… or turned this much.")
    refinement_sigma_m: Positive = Field(
        default=0.01,
        description="σ of one return's distance to its keyframe surface (with the Cauchy weights at "
        "c = 2σ it sets which pairs count as right).",
    )
    refinement_degenerate_ratio: Positive = Field(
        default=0.01,
        description="The refinement steps only along directions whose information is at least this "
        "share of the largest; along the others the grid-matched pose (with its odometry prior) is kept.",
    )
    refinement_max_range_m: Positive = Field(
        default=6.0,
        description="Only returns this near take part in the refinement (a far return's noise, 1 % "
        "of range on the RPLidar, makes its surface normal unreliable).",
    )
    refinement_max_distance_m: Positive = Field(
        default=0.1, description="Returns farther than this from every keyframe return are not paired."
    )
    refinement_max_correction_m: Positive = Field(
        default=0.05,
        description="A refinement that moves the grid-matched pose farther than this (a cell) …",
    )
    refinement_max_correction_rad: Positive = Field(
        default=0.02, description="… or turns it more than this is refused (wrong pairs)."
    )
    refinement_iterations: Annotated[int, Field(ge=1, le=20)] = Field(
        default=2, description="Gauss-Newton iterations of the refinement (pairs found once)."
    )

    # --- the wheel odometry prior: σ of an odometry increment ---
    use_odometry_prior: bool = Field(
        default=True, description="Add the odometry increment as a prior term to the normal equations."
    )
    prediction_search_m: NonNegative | None = Field(
        default=None,
        description="Half width (m) of a correlative search on the coarsest map level around the "
        "prediction before Gauss-Newton (None: off): the matching starts from its best pose.",
    )
    prediction_search_rad: NonNegative = Field(
        default=0.1, description="Half width (rad) of that search in heading."
    )
    prediction_search_step_rad: Positive = Field(default=0.0175, description="Its heading step (rad).")
    prediction_search_below: Positive | None = Field(
        default=None,
        description="Search only to recover a poor match: when the matched scan's weighted mean "
        "occupancy on the finest level is below this share of the median of the last 20 scans', "
        "the search runs and the matching is made again from its best pose, kept if it reads more "
        "(None: search before every match).",
    )
    prediction_search_turn_rad: NonNegative | None = Field(
        default=None,
        description="With prediction_search_below: a match is also checked by the search when "
        "the odometry turned more than this since the last scan (None: only poor readings).",
    )
    prediction_search_turn_min_noise: Positive = Field(
        default=1.5,
        description="With adaptive_odometry_noise: the turn check runs only while the odometry's "
        "estimated κ² is at least this (odometry that fits its model turns as the matches do).",
    )
    adaptive_odometry_noise: bool = Field(
        default=False,
        description="Scale the odometry prior's covariance by κ² estimated online from the "
        "normalised innovation of the recent matches (median over odometry_noise_window scans, "
        "κ² ≥ 1: never trusted more than configured).",
    )
    odometry_noise_min_scale: Positive = Field(
        default=2.5,
        description="An estimated κ² below this counts as 1: odometry that fits its model is left "
        "as trusted as it was.",
    )
    odometry_noise_window: Annotated[int, Field(ge=5)] = Field(
        default=50, description="Scans whose innovations estimate the odometry prior's κ²."
    )
    odometry_noise_max_scale: Positive = Field(
        default=400.0, description="Largest κ² (σ × 20) the odometry prior's covariance may take."
    )
    robust_odometry_prior: Positive | None = Field(
        default=None,
        description="Cauchy scale c (in σ) of the odometry prior: when the match ends χ² = e'Ωe "
        "from the prediction, it is made again with the prior's information × 1/(1 + χ²/c²) "
        "(None: the prior is trusted whatever the scan says).",
    )
    odometry_sigma_translation_per_m: NonNegative = Field(
        default=0.05, description="Translation σ per metre driven (along and across)."
    )
    odometry_sigma_rotation_per_rad: NonNegative = Field(
        default=0.05, description="Heading σ per radian turned."
    )
    odometry_sigma_rotation_per_m: NonNegative = Field(
        default=0.02, description="Heading σ per metre driven."
    )
    odometry_scale_calibration: bool = Field(
        default=True,
        description="Calibrate the odometry's length scale online from the stretches where the scans "
        "fix the position along the travel (pipeline.OdometryScale).",
    )
    scale_calibration_min_returns: Annotated[int, Field(ge=1)] = Field(
        default=25,
        description="Returns on surfaces facing the travel needed to use a scan for it (25 ≈ 25° of a "
        "360-sample revolution: an end wall within ~6 m, not a door jamb).",
    )
    scale_calibration_featureless_returns: Annotated[int, Field(ge=1)] = Field(
        default=10,
        description="The calibrated scale is used where the last scan had fewer returns than this on "
        "surfaces facing the travel (nothing fixes the position along it).",
    )
    scale_calibration_prior_m: Positive = Field(
        default=2.0, description="Weight of the prior scale 1, in metres of calibrated travel."
    )
    scale_calibration_prior_refined_m: Positive = Field(
        default=0.1,
        description="The same weight where the point-to-line refinement runs: its steps along an end "
        "wall are good to millimetres, so the few metres an end wall calibrates can be trusted (2 m "
        "pulled a 3.4 m calibration 37 % of the way back to 1; featureless corridor front-end ATE "
        "13.4/20.8/26.5 → 4.9/13.7/6.2 cm, seeds 1–3). On the grid alone a SICK log's 0.7 m steps "
        "are noisier: ACES's loops failed (3.8 m) with 0.1 m, so there the 2 m stays.",
    )
    odometry_sigma_translation_min_m: Positive = Field(
        default=0.005, description="Floor of the translation σ of any increment."
    )
    odometry_blind_sigma_translation_per_m: NonNegative | None = Field(
        default=None,
        description="Translation σ per metre of a step after a scan that left the position poorly "
        "held (its degeneracy below odometry_blind_degeneracy): odometry whose travel is measured "
        "(the floor views, slam/floor_odometry.py) is trusted more there than where the scans hold "
        "the position. None: odometry_sigma_translation_per_m everywhere. Used by run_slam; the "
        "station's online SLAM takes the prior above everywhere.",
    )
    odometry_blind_sigma_translation_min_m: Positive | None = Field(
        default=None,
        description="Floor of that σ (None: odometry_sigma_translation_min_m).",
    )
    odometry_blind_degeneracy: Annotated[float, Field(ge=0.0, le=1.0)] = Field(
        default=0.1,
        description="A scan whose degeneracy (smallest / largest eigenvalue of its information on "
        "the position) is below this leaves the next step to the blind prior above.",
    )
    odometry_sigma_rotation_min_rad: Positive = Field(
        default=0.005, description="Floor of the heading σ of any increment."
    )

    # --- the pose-graph back end (slam/backend.py, slam/loops.py, slam/posegraph.py) ---
    loop_closure: bool = Field(
        default=True,
        description="Keep keyframes in a pose graph, search them for loop closures and optimise; "
        "False gives the front end's poses alone.",
    )
    keyframe_distance_m: Positive = Field(
        default=0.3, description="A new keyframe after the front end moved this far since the last …"
    )
    keyframe_angle_rad: Positive = Field(default=0.25, description="… or turned this much.")
    keyframe_sigma_translation_per_m: NonNegative = Field(
        default=0.02, description="σ of the front end's motion between keyframes, per metre."
    )
    keyframe_sigma_translation_min_m: Positive = Field(default=0.005, description="Floor of that σ.")
    keyframe_sigma_rotation_per_m: NonNegative = Field(
        default=0.005, description="Heading σ between keyframes per metre driven."
    )
    keyframe_sigma_rotation_per_rad: NonNegative = Field(
        default=0.02, description="Heading σ between keyframes per radian turned."
    )
    keyframe_sigma_rotation_min_rad: Positive = Field(default=0.002, description="Floor of that heading σ.")
    loop_search_radius_m: Positive = Field(
        default=2.5, description="Older keyframes this close (in the current estimate) are loop candidates."
    )
    loop_min_keyframe_gap: Annotated[int, Field(ge=2)] = Field(
        default=20, description="Candidates must be at least this many keyframes older."
    )
    loop_candidates_per_keyframe: Annotated[int, Field(ge=1)] = Field(
        default=2, description="At most this many candidates are matched for each new keyframe."
    )
    loop_tracking_window_m: Positive = Field(
        default=0.3,
        description="Half-width in translation of the loop search for a keyframe right after one "
        "whose loop was accepted (the graph's estimate there is already good).",
    )
    loop_tracking_window_rad: Positive = Field(default=0.07, description="… and in heading.")
    loop_tracking_search_distance_m: NonNegative = Field(
        default=0.9,
        description="While the path re-traces a place whose loop was just closed, a loop search is "
        "made only after this much travel since the last accepted one (0: at every keyframe).",
    )
    loop_retry_distance_m: NonNegative = Field(
        default=1.0,
        description="After a loop search found nothing, the next one only after this much travel.",
    )
    loop_max_turn_during_scan_rad: NonNegative = Field(
        default=0.035,
        description="Keyframes whose scan was taken while the rover turned more than this (2°) are "
        "left out of loop closure (de-skew errors in a fast turn bend their returns).",
    )
    loop_batch_size: Annotated[int, Field(ge=1)] = Field(
        default=8,
        description="Loops that agree with the estimate (within map_rebuild_correction_m) are "
        "optimised together once this many are pending; a disagreeing loop is optimised at once.",
    )
    submap_half_keyframes: Annotated[int, Field(ge=0)] = Field(
        default=3, description="A candidate's submap holds it and this many keyframes either side."
    )
    loop_window_m: Positive = Field(
        default=1.0, description="Half-width of the correlative search window in translation."
    )
    loop_window_rad: Positive = Field(
        default=0.26, description="Half-width of the correlative search window in heading."
    )
    loop_range_weight_m: Positive | None = Field(
        default=2.0,
        description="The loop ICP weighs each return 1/(1+(r/r½)²) by its range r, as the front end's "
        "matching does (loops.LoopSearchSettings.range_weight_m): the rover's lidar noise grows with "
        "range (simulated academic-block and new-building, seeds 1–3: loop edges' error 1.63 → 1.44 cm "
        "mean). None weighs every return alike (SICK-class scanners, 1 cm noise at every range: with "
        "the weights ACES's loops failed, 0.049 → 0.23 m).",
    )
    map_keyframe_spacing_m: NonNegative = Field(
        default=0.5,
        description="A rebuilt map draws only the newest of the keyframes closer than this (and "
        "keyframe_angle_rad) to each other at the optimised poses; 0 draws every keyframe.",
    )
    map_rebuild_correction_m: Positive = Field(
        default=0.12,
        description="When an optimisation moves the keyframes near the newest one this far against it "
        "(or turns them by as much at half the lidar's range) from where the front end's map has them, "
        "the map is rebuilt from the corrected keyframes and the front end continues from there; a new "
        "loop disagreeing with the estimate by this much is optimised at once.",
    )

    @model_validator(mode="after")
    def _check(self) -> SlamConfig:
        if self.min_range_m >= self.max_range_m:
            raise ValueError("min_range_m must be below max_range_m")
        if self.log_odds_free >= 0 or self.log_odds_occupied <= 0:
            raise ValueError("log_odds_free must be negative and log_odds_occupied positive")
        return self
