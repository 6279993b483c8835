"""The wheels' slip measured on the webcam's view of the floor (ground-plane visual odometry).

Where no surface faces the travel (a long corridor's blind stretches) the scans cannot tell how
far the rover went, and the SLAM follows the wheel odometry, whose skid-steer slip wanders by
about a percent. The webcam sees the floor in the lower part of its frames. Each frame is resampled
onto a bird's-eye grid of the floor ahead (inverse perspective through the camera's intrinsics and
mount, the floor taken as the plane z = 0 of ``base_link``), and each frame's view is registered
to the one before (``cv2.findTransformECC``, a Euclidean warp, started from the wheel odometry's
motion): that is the rover's motion on the floor between the two frames.

One frame's registration error enters the pair before it and the pair after it with opposite
signs, so along a chain of registered pairs it does not accumulate; a single pair is several
times noisier than the wheels over the same step. The two are therefore combined by a least-squares
smoother over the frames: the travel along the path is the wheels' travel times a slip scale that
wanders slowly (a random walk), and every chain of registered pairs holds the travel up to one
unknown offset. The wheel odometry's steps are then rescaled by the scale found there; the
heading is left as the wheels give it.

A pair is not used when the registration fails, scores below ``min_correlation``, or disagrees
with the wheels by more than ``gate_m`` plus ``gate_fraction`` of the step (a view that locked
onto the floor pattern one tile off, a turn too fast for the views to overlap); where no pair is
used, the scale is carried by its random walk from the pairs around.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from roverscan.config.rover import Mount
from roverscan.errors import RoverscanError
from roverscan.frames import mount_transform
from roverscan.session.records import CameraInfo, CompressedImage, Odometry
from roverscan.slam.config import SlamConfig
from roverscan.slam.se2 import PoseTrack, compose, relative

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class FloorOdometryParams:
    """The bird's-eye grid, the registration's acceptance and the smoother's noise model."""

    near_m: float = 0.45  # the grid's nearest and farthest floor ahead of base_link
    far_m: float = 1.2
    half_width_m: float = 0.5
    min_cell_m: float = 0.004  # grid cell: one image pixel's width at 1 m depth, at least this
    min_focal_px: float = 250.0  # coarser frames do not resolve the floor well enough
    min_visible: float = 0.3  # refuse a camera that sees less of the grid than this share
    max_step_m: float = 0.09  # pairs farther apart (by the wheels) are not registered
    max_gap_s: float = 1.0
    # A frame is registered to the last one taken once the wheels moved this far since it, turned
    # this much, or this long passed: a pair's error is ~2–4 mm whatever its length, and short
    # pairs also came out biased (2.5 cm apart, 640 × 480 at 10 fps and 0.25 m/s: +0.12 mm a pair,
    # +0.5 % of the travel; 3 cm apart, 320 × 240 at 4 fps and 0.12 m/s: −0.20 mm, −0.7 %), so
    # frames are thinned to pairs of 4.5–7.5 cm however fast they come or slowly the rover drives
    # (a frame is taken early when skipping it would make the pair longer than
    # ``max_thinned_step_m``); at 4 fps and 0.25 m/s every frame is taken, and in a turn every
    # frame 8.6° or more apart (at the rover's 60°/s every frame at 4 fps, every second at 10).
    min_pair_step_m: float = 0.045
    max_thinned_step_m: float = 0.075
    min_pair_turn_rad: float = 0.15
    min_pair_gap_s: float = 0.6
    min_moving_step_m: float = 0.005  # a pair counts as moving when the wheels went this far
    min_used_share: float = 0.5  # of the moving pairs, else the wheels are kept
    min_correlation: float = 0.6
    ecc_iterations: int = 30  # the registration's iteration limit and convergence threshold
    ecc_epsilon: float = 1e-4
    gate_m: float = 0.006
    gate_fraction: float = 0.1
    frame_sigma_m: float = 0.003  # one frame's registration error along the travel
    wheel_sigma_m: float = 0.002  # the wheels' travel between two frames (encoder steps)
    scale_walk_per_sqrt_s: float = 0.004  # the slip scale's random walk
    scale_prior_sigma: float = 0.1


# How the SLAM takes odometry rescaled on the floor: the travel is measured, so the SLAM's own
# calibration of the wheels' scale is off, and after a scan that left the position poorly held
# (degeneracy below 0.1: a corridor's blind stretch) the translation prior is tighter (σ 1 % of
# the step, at least 1 mm, instead of 5 % and 5 mm). Where the scans hold the position the
# wheels' prior stays: the floor views' own random walk (~2 mm a pair) would otherwise outweigh
# the scans there and end a route farther off than the wheels do. The heading's prior is the
# wheels', unchanged.
FLOOR_ODOMETRY_SLAM_SETTINGS: dict[str, float | bool] = {
    "odometry_scale_calibration": False,
    "odometry_blind_sigma_translation_per_m": 0.01,
    "odometry_blind_sigma_translation_min_m": 0.001,
}


@dataclass(frozen=True)
class FloorOdometry:
    """The rescaled odometry and what the floor views gave."""

    odometry: list[Odometry]
    frames: int  # the frames registered (fewer than recorded where they come < 4.5 cm apart, _thinned)
    pairs: int
    pairs_used: int
    scale_min: float
    scale_max: float
    travel_wheels_m: float
    travel_corrected_m: float
    reason: str | None = None  # why the floor could not be used (odometry returned unchanged)

    def summary(self) -> dict[str, float | int | str | None]:
        """The report's figures."""
        return {
            "frames": self.frames,
            "pairs": self.pairs,
            "pairs_used": self.pairs_used,
            "scale_min": round(self.scale_min, 5),
            "scale_max": round(self.scale_max, 5),
            "travel_wheels_m": round(self.travel_wheels_m, 4),
            "travel_corrected_m": round(self.travel_corrected_m, 4),
            "reason": self.reason,
        }


class FloorView:
    """The bird's-eye grid of the floor ahead and where each of its cells lies in a frame.

    Grid row r holds the floor at x = far − r·cell, column c at y = half_width − c·cell
    (``base_link``, x forward, y left). Each cell is projected into the frame through the
    camera's intrinsics and lens distortion (``CameraInfo`` k and d, OpenCV's plumb-bob model).
    """

    def __init__(self, info: CameraInfo, mount: Mount, params: FloorOdometryParams) -> None:
        fx, fy = info.k[0], info.k[4]
        if not (fx > 0 and fy > 0 and info.width > 0 and info.height > 0):
            raise RoverscanError(f"camera info at {info.stamp:.3f} s has no usable intrinsics (k = {info.k})")
        self.cell = max(params.min_cell_m, 1.0 / fx)
        self.far = params.far_m
        self.half = params.half_width_m
        xs = np.arange(params.far_m, params.near_m, -self.cell)
        ys = np.arange(params.half_width_m, -params.half_width_m, -self.cell)
        gx, gy = np.meshgrid(xs, ys, indexing="ij")
        transform = mount_transform(mount)
        rotation, origin = transform[:3, :3], transform[:3, 3]
        ground = np.stack([gx, gy, np.zeros_like(gx)], axis=-1) - origin
        in_camera = ground @ rotation  # camera frame: x along the optical axis, y left, z up
        depth = in_camera[..., 0]
        import cv2

        # OpenCV's optical frame: x right, y down, z along the axis.
        optical = np.stack([-in_camera[..., 1], -in_camera[..., 2], depth], axis=-1).reshape(-1, 1, 3)
        in_front = depth.reshape(-1) > 0.05
        pixels = np.full((optical.shape[0], 2), -10.0)
        if np.any(in_front):
            k = np.array(info.k, dtype=np.float64).reshape(3, 3)
            projected, _ = cv2.projectPoints(
                optical[in_front], np.zeros(3), np.zeros(3), k, np.array(info.d, dtype=np.float64)
            )
            pixels[in_front] = projected.reshape(-1, 2)
        u, v = pixels[:, 0].reshape(depth.shape), pixels[:, 1].reshape(depth.shape)
        inside = (depth > 0.05) & (u >= 1) & (u <= info.width - 2) & (v >= 1) & (v <= info.height - 2)
        self.visible = float(np.mean(inside))
        self.map_u = np.where(inside, u, -10.0).astype(np.float32)
        self.map_v = np.where(inside, v, -10.0).astype(np.float32)
        # Cells whose neighbourhood is all in view: a registration moves the grid by a few cells.
        border = max(3, round(0.03 / self.cell))
        self.mask = cv2.erode(inside.astype(np.uint8), np.ones((2 * border + 1, 2 * border + 1), np.uint8))
        self.size = (info.width, info.height)

    def view(self, gray: NDArray[np.uint8]) -> NDArray[np.float32]:
        """The frame's floor on the grid (grey levels, lightly smoothed)."""
        import cv2

        top = cv2.remap(gray.astype(np.float32), self.map_u, self.map_v, cv2.INTER_LINEAR)
        return np.asarray(cv2.GaussianBlur(top, (0, 0), 1.0), dtype=np.float32)

    def _axes(self) -> tuple[FloatArray, FloatArray]:
        a = np.array([[0.0, -self.cell], [-self.cell, 0.0]])
        return a, np.array([self.far, self.half])

    def warp_of_motion(self, motion: FloatArray) -> NDArray[np.float32]:
        """The ECC warp taking grid pixels of the later view to the earlier one's for the base
        motion (dx, dy, dψ) from the earlier frame to the later one."""
        c, s = math.cos(motion[2]), math.sin(motion[2])
        rotation = np.array([[c, -s], [s, c]])
        a, b = self._axes()
        a_inv = np.linalg.inv(a)
        linear = a_inv @ rotation @ a
        shift = a_inv @ (rotation @ b + motion[:2] - b)
        return np.hstack([linear, shift[:, None]]).astype(np.float32)

    def motion_of_warp(self, warp: NDArray[np.float32]) -> FloatArray:
        """Inverse of :meth:`warp_of_motion`."""
        a, b = self._axes()
        linear = warp[:, :2].astype(np.float64)
        rotation = a @ linear @ np.linalg.inv(a)
        shift = a @ warp[:, 2].astype(np.float64) - rotation @ b + b
        return np.array([shift[0], shift[1], math.atan2(rotation[1, 0], rotation[0, 0])])


def _decode(image: CompressedImage) -> NDArray[np.uint8] | None:
    import cv2

    gray = cv2.imdecode(np.frombuffer(image.data, np.uint8), cv2.IMREAD_GRAYSCALE)
    return None if gray is None else np.asarray(gray, dtype=np.uint8)


def _path_length(poses: FloatArray) -> FloatArray:
    """Signed travel along the odometry's own heading, cumulative at each report."""
    steps = np.diff(poses[:, :2], axis=0)
    heading = poses[:-1, 2] + 0.5 * np.diff(np.unwrap(poses[:, 2]))
    along = steps[:, 0] * np.cos(heading) + steps[:, 1] * np.sin(heading)
    return np.concatenate([[0.0], np.cumsum(along)])


def _thinned(stamps: FloatArray, wheels: FloatArray, params: FloorOdometryParams) -> NDArray[np.intp]:
    """Which of the frames (their stamps in time order and the wheels' poses there) to register:
    each one once the wheels moved ``min_pair_step_m`` since the last one taken, turned
    ``min_pair_turn_rad`` or ``min_pair_gap_s`` passed, and each one the next frame would already
    be more than ``max_thinned_step_m`` away from (frames ~4.4 cm apart are not paired 8.8 cm
    apart)."""
    if len(stamps) < 3:
        return np.arange(len(stamps))

    def distance(step: FloatArray) -> float:
        return math.hypot(float(step[0]), float(step[1]))

    kept = [0]
    for k in range(1, len(stamps)):
        last = kept[-1]
        step = relative(wheels[last], wheels[k])
        if (
            distance(step) >= params.min_pair_step_m
            or abs(float(step[2])) >= params.min_pair_turn_rad
            or stamps[k] - stamps[last] >= params.min_pair_gap_s
            or (
                k + 1 < len(stamps)
                and distance(relative(wheels[last], wheels[k + 1])) > params.max_thinned_step_m
            )
        ):
            kept.append(k)
    return np.array(kept, dtype=np.intp)


def register_pairs(
    images: Sequence[CompressedImage],
    info: CameraInfo,
    mount: Mount,
    odometry_stamps: FloatArray,
    odometry_poses: FloatArray,
    params: FloorOdometryParams,
    progress: Callable[[int, int], None] | None = None,
) -> tuple[FloatArray, FloatArray, NDArray[np.bool_], NDArray[np.bool_]]:
    """(frame stamps, measured travel of each pair of consecutive frames along the wheels' step,
    which pairs are used, which pairs the wheels moved in)."""
    import cv2

    view = FloorView(info, mount, params)
    if view.visible < params.min_visible:
        raise RoverscanError(
            f"the camera sees {100 * view.visible:.0f} % of the floor from {params.near_m} to "
            f"{params.far_m} m ahead (needs {100 * params.min_visible:.0f} %): its mount or intrinsics "
            "do not show the floor"
        )
    inside = [im for im in images if odometry_stamps[0] <= im.stamp <= odometry_stamps[-1]]
    inside.sort(key=lambda im: im.stamp)
    stamps = np.array([im.stamp for im in inside], dtype=np.float64)
    wheel = PoseTrack(odometry_stamps, odometry_poses).at(stamps)
    kept = _thinned(stamps, wheel, params)
    inside = [inside[k] for k in kept]
    stamps, wheel = stamps[kept], wheel[kept]
    pairs = max(len(inside) - 1, 0)
    guesses = [relative(wheel[k], wheel[k + 1]) for k in range(pairs)]
    steps = np.array([float(np.hypot(g[0], g[1])) for g in guesses])
    moving = steps >= params.min_moving_step_m
    eligible = (steps <= params.max_step_m) & (np.diff(stamps) <= params.max_gap_s)
    travel = np.full(pairs, np.nan)
    used = np.zeros(pairs, dtype=bool)
    criteria = (cv2.TERM_CRITERIA_EPS | cv2.TERM_CRITERIA_COUNT, params.ecc_iterations, params.ecc_epsilon)
    previous: NDArray[np.float32] | None = None
    for k, image in enumerate(inside):
        if progress is not None and k % 200 == 0:
            progress(k, len(inside))
        needed = (k > 0 and eligible[k - 1]) or (k < pairs and eligible[k])
        gray = _decode(image) if needed else None
        if gray is None or (gray.shape[1], gray.shape[0]) != view.size:
            previous = None
            continue
        current = view.view(gray)
        if previous is not None and eligible[k - 1]:
            guess, step = guesses[k - 1], steps[k - 1]
            try:
                score, warp = cv2.findTransformECC(
                    current,
                    previous,
                    view.warp_of_motion(guess),
                    cv2.MOTION_EUCLIDEAN,
                    criteria,
                    view.mask,
                    5,
                )
            except cv2.error:  # the iteration diverged (views that do not overlap)
                score, warp = 0.0, None
            if warp is not None and score >= params.min_correlation:
                motion = view.motion_of_warp(np.asarray(warp, dtype=np.float32))
                direction = guess[:2] / step if step > 1e-6 else np.array([1.0, 0.0])
                travel[k - 1] = float(motion[0] * direction[0] + motion[1] * direction[1])
                disagreement = float(np.hypot(*(motion[:2] - guess[:2])))
                used[k - 1] = disagreement <= params.gate_m + params.gate_fraction * step
        previous = current
    if progress is not None:
        progress(len(inside), len(inside))
    return stamps, travel, used, moving


def smooth_scale(
    frame_stamps: FloatArray,
    wheel_travel: FloatArray,
    floor_travel: FloatArray,
    used: NDArray[np.bool_],
    params: FloorOdometryParams,
) -> FloatArray:
    """The slip scale at each frame: least squares over the travel p_k and scale s_k at the frames.

    Residuals: p_{k+1} − p_k − s_k·w_k (the wheels' step w_k, σ ``wheel_sigma_m``); for each chain
    of used pairs, p_k − b − C_k at its frames (C the chain's summed floor travel, b its unknown
    offset, σ ``frame_sigma_m``); s_{k+1} − s_k (σ ``scale_walk_per_sqrt_s``·√Δt); s_0 − 1 (σ
    ``scale_prior_sigma``); p_0 = 0.
    """
    from scipy.sparse import coo_matrix
    from scipy.sparse.linalg import spsolve

    n = len(frame_stamps)
    chains: list[tuple[int, int]] = []  # first and last frame of each chain of used pairs
    k = 0
    while k < n - 1:
        if used[k]:
            start = k
            while k < n - 1 and used[k]:
                k += 1
            chains.append((start, k))
        else:
            k += 1
    unknowns = 2 * n + len(chains)  # p_0..p_{n-1}, s_0..s_{n-1}, one offset per chain
    rows: list[int] = []
    cols: list[int] = []
    vals: list[float] = []
    rhs: list[float] = []

    def residual(entries: list[tuple[int, float]], value: float, sigma: float) -> None:
        row = len(rhs)
        for col, coefficient in entries:
            rows.append(row)
            cols.append(col)
            vals.append(coefficient / sigma)
        rhs.append(value / sigma)

    residual([(0, 1.0)], 0.0, 1e-3)
    residual([(n, 1.0)], 1.0, params.scale_prior_sigma)
    for k in range(n - 1):
        residual([(k + 1, 1.0), (k, -1.0), (n + k, -float(wheel_travel[k]))], 0.0, params.wheel_sigma_m)
        dt = max(float(frame_stamps[k + 1] - frame_stamps[k]), 1e-3)
        residual([(n + k + 1, 1.0), (n + k, -1.0)], 0.0, params.scale_walk_per_sqrt_s * math.sqrt(dt))
    for g, (first, last) in enumerate(chains):
        summed = np.concatenate([[0.0], np.cumsum(floor_travel[first:last])])
        for j, frame in enumerate(range(first, last + 1)):
            residual([(frame, 1.0), (2 * n + g, -1.0)], float(summed[j]), params.frame_sigma_m)
    a = coo_matrix((vals, (rows, cols)), shape=(len(rhs), unknowns)).tocsr()
    b = np.array(rhs)
    solution = spsolve((a.T @ a).tocsc(), a.T @ b)
    return np.asarray(solution[n : 2 * n], dtype=np.float64)


def _reports(odometry: Sequence[Odometry]) -> tuple[list[Odometry], FloatArray, FloatArray, FloatArray]:
    """The odometry in time order: the reports, their stamps, poses and cumulative travel."""
    reports = sorted(odometry, key=lambda o: o.stamp)
    stamps = np.array([o.stamp for o in reports], dtype=np.float64)
    poses = np.array([(o.x, o.y, o.yaw) for o in reports], dtype=np.float64)
    length = _path_length(poses) if len(reports) > 1 else np.zeros(len(reports))
    return reports, stamps, poses, length


def _travel_m(length: FloatArray) -> float:
    """The distance driven along a cumulative travel (reversing counts as driving)."""
    return float(np.abs(np.diff(length)).sum())


def _unchanged(
    odometry: Sequence[Odometry], travel_m: float, reason: str, frames: int = 0, pairs: int = 0
) -> FloorOdometry:
    """The account of odometry left as the wheels gave it (``travel_m``: the distance it drove), and why."""
    return FloorOdometry(list(odometry), frames, pairs, 0, 1.0, 1.0, travel_m, travel_m, reason)


def floor_scaled_odometry(
    odometry: Sequence[Odometry],
    images: Sequence[CompressedImage],
    info: CameraInfo | None,
    mount: Mount,
    params: FloorOdometryParams | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> FloorOdometry:
    """The wheel odometry with its steps rescaled by the slip the floor views show (see module).

    Returns the odometry unchanged, with ``reason`` set, when there is no camera info, the frames
    are too coarse, fewer than two frames fall within the odometry, or fewer than
    ``min_used_share`` of the pairs the rover moved in could be used (frames too far apart, a
    floor without texture, a camera that does not see the floor).
    """
    p = params or FloorOdometryParams()
    reports, stamps, poses, length = _reports(odometry)
    total = _travel_m(length)

    def unchanged(reason: str, frames: int = 0, pairs: int = 0) -> FloorOdometry:
        return _unchanged(odometry, total, reason, frames, pairs)

    if len(reports) < 2:
        return unchanged("fewer than two odometry reports")
    if info is None:
        return unchanged("no camera info")
    if info.k[0] < p.min_focal_px:
        return unchanged(
            f"frames too coarse for the floor ({info.width}×{info.height}, focal length {info.k[0]:.0f} px; "
            f"needs ≥ {p.min_focal_px:.0f} px)"
        )
    try:
        frame_stamps, floor_travel, used, moving = register_pairs(
            images, info, mount, stamps, poses, p, progress
        )
    except RoverscanError as exc:
        return unchanged(str(exc))
    if len(frame_stamps) < 2:
        return unchanged("fewer than two camera frames while the odometry runs", len(frame_stamps))
    pairs = len(frame_stamps) - 1
    share = float(np.sum(used & moving)) / max(int(np.sum(moving)), 1)
    if not used.any() or share < p.min_used_share:
        return unchanged(
            f"{int(np.sum(used & moving))} of the {int(np.sum(moving))} pairs of frames the rover moved in "
            f"registered on the floor (needs {100 * p.min_used_share:.0f} %)",
            len(frame_stamps),
            pairs,
        )
    wheel_at_frames = np.interp(frame_stamps, stamps, length)
    scale_at_frames = smooth_scale(frame_stamps, np.diff(wheel_at_frames), floor_travel, used, p)
    midpoints = 0.5 * (stamps[1:] + stamps[:-1])
    scale = np.interp(midpoints, frame_stamps, scale_at_frames)
    out = [Odometry(reports[0].stamp, reports[0].x, reports[0].y, reports[0].yaw, reports[0].v, reports[0].w)]
    pose = poses[0].copy()
    corrected = 0.0
    for i in range(1, len(reports)):
        step = relative(poses[i - 1], poses[i])
        step[:2] *= scale[i - 1]
        corrected += float(np.hypot(step[0], step[1]))
        pose = compose(pose, step)
        o = reports[i]
        out.append(Odometry(o.stamp, float(pose[0]), float(pose[1]), float(pose[2]), o.v * scale[i - 1], o.w))
    return FloorOdometry(
        out,
        len(frame_stamps),
        pairs,
        int(used.sum()),
        float(scale_at_frames.min()),
        float(scale_at_frames.max()),
        total,
        corrected,
    )


# Why a rover of a team is mapped on its wheels (``odometry_for_slam(..., team=True)``).
TEAM_REASON = (
    "not used in a team survey: the merge relates and corrects the rovers on the wheels' odometry "
    "(on floor-scaled odometry the meetings and merged walls measured worse, docs/team.md)"
)


def odometry_for_slam(
    odometry: Sequence[Odometry] | None,
    images: Sequence[CompressedImage],
    info: CameraInfo | None,
    camera_mount: Mount,
    config: SlamConfig,
    progress: Callable[[int, int], None] | None = None,
    team: bool = False,
) -> tuple[list[Odometry] | None, SlamConfig, FloorOdometry | None]:
    """The odometry and settings a rover's SLAM runs with: the wheels' as recorded, or rescaled on
    the floor views with :data:`FLOOR_ODOMETRY_SLAM_SETTINGS` where the frames allow it; and the
    floor's account (None without odometry or frames). ``team``: the rover is one of a team whose
    maps are merged, and keeps its wheels' odometry (:data:`TEAM_REASON`; the frames are not
    registered)."""
    wheels = list(odometry or []) or None
    if wheels is None or not images:
        return wheels, config, None
    if team:
        return wheels, config, _unchanged(wheels, _travel_m(_reports(wheels)[3]), TEAM_REASON)
    floor = floor_scaled_odometry(wheels, images, info, camera_mount, progress=progress)
    if floor.reason is not None:
        return wheels, config, floor
    return floor.odometry, config.model_copy(update=FLOOR_ODOMETRY_SLAM_SETTINGS), floor
