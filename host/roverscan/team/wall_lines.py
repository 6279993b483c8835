"""Straight walls as landmarks of the joint graph: one line per long wall, every keyframe that sees
it tied to it.

A rover's own SLAM bends its map a little along a long corridor (new building, 26 m: its poses
drift 2–4 cm across the corridor and 0.1–0.2° in heading, slowly, where each scan sees the side
walls within 1.5 m at sub-millimetre noise); the meeting then ties the two maps where each is
off its own route by that much, and the walls of the placed rover 20–30 m away carry it. A long
wall seen by a rover along its route (and by the other rover along its own) is one straight line:

1. **Lines** (``find_wall_lines``): the keyframes' returns within ``LINE_MAX_RANGE_M`` of the
   rover, placed in the survey frame, in 5 cm cells of all placed rovers together; a Hough vote
   over the cells (0.5°, 5 cm), the strongest peak refined by a least-squares fit of the cells
   within ``LINE_BAND_M``, its cells split where ``LINE_MAX_GAP_M`` of the line is empty (doors
   are narrower), and every run at least ``LINE_MIN_LENGTH_M`` long kept; its cells leave the vote
   and the next peak is taken.
2. **Sightings of a line** (``line_sightings``, every ``SIGHTING_STRIDE``-th keyframe): its
   returns within ``SEGMENT_BAND_M`` of a line (and along its run) are fitted with a line in
   base_link, each return weighted by the datasheet range σ; the fit gives where the wall lies
   across it and which way it runs as seen from the keyframe, with their covariance (floors
   ``SEGMENT_SIGMA_FLOOR_M`` and ``SEGMENT_ANGLE_FLOOR_RAD``: walls are not perfectly flat and
   neighbouring keyframes share a de-skew and a mount).
3. In the graph a line is a node (its pose: a point on the line, heading along it); a sighting is
   an edge from the line's node to the keyframe's node that says how far from the line the
   keyframe is and at what angle to it — nothing along it (a tiny information keeps the line's
   own position along itself defined). All such edges are robust.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from roverscan.slam.se2 import relative, transform_points
from roverscan.team.observations import FloatArray

# Returns farther than this (m) from the rover are left out (1 % range noise beyond 1.5 m).
LINE_MAX_RANGE_M = 4.0
# Cells (m) the returns are voted in.
LINE_CELL_M = 0.05
# Hough resolution: angle (rad) and offset (m).
HOUGH_ANGLE_RAD = math.radians(0.5)
HOUGH_RHO_M = 0.05
# Cells this close (m) to a refined line belong to it.
LINE_BAND_M = 0.08
# A line's cells are cut where this much (m) of it is empty; a run shorter than the minimum is dropped.
LINE_MAX_GAP_M = 2.0
LINE_MIN_LENGTH_M = 8.0
# Fewest cells per metre of a kept run (a wall seen along its length fills about 20 per metre).
LINE_MIN_CELLS_PER_M = 5.0
# At most this many lines.
MAX_LINES = 40
# A keyframe's returns this close (m) to a line are its sighting of the line.
SEGMENT_BAND_M = 0.06
SEGMENT_MIN_POINTS = 10
# Every this many keyframes of a rover is tried (neighbours 0.3 m apart see nearly the same wall),
# each sighting with this many times its fit's information: it stands for the ones skipped. Cached
# maps, seeds 7/1/8 × four scenarios: every keyframe at ×1 1.52 cm aligned meeting error, walls
# 3.41 cm; every other at ×2 1.53 / 3.40 cm; every other at ×1 1.57 / 3.42 cm (a 3 cm pair lost);
# every third at ×3 1.63 / 3.50 cm. Every other halves the sightings' and the graph's share of
# the merge's CPU.
SIGHTING_STRIDE = 2
SIGHTING_WEIGHT = 2.0
SEGMENT_MIN_SPAN_M = 0.5
# Floors of a sighting's σ across the wall (m) and of its angle (rad).
SEGMENT_SIGMA_FLOOR_M = 0.005
SEGMENT_ANGLE_FLOOR_RAD = math.radians(0.25)
# Information (1/m²) along the line, which the walls do not measure: it only fixes the gauge.
ALONG_INFORMATION = 1e-4
# A face is seen from one side: a keyframe on the other side of a line than the one from which
# most of its returns were seen does not sight it. The room-side face of a corridor wall, 15 cm
# behind the corridor face, otherwise takes the corridor face's far noise tail (and its doors'
# jambs) as sightings from the corridor, 10 cm off (academic block seed 1).
ONE_SIDED_FACES = True


@dataclass(frozen=True)
class WallLine:
    """A straight wall in the survey frame: ``pose`` (x, y, yaw) is a point on it with the yaw
    along it; ``start_m``/``end_m`` bound its run along that direction from the point."""

    pose: FloatArray
    start_m: float
    end_m: float


@dataclass(frozen=True)
class LineSighting:
    """Keyframe node ``node`` sees line ``line`` (an index into the lines): the keyframe's pose in
    the line's frame as far as the wall says (``z``; along the line: the current estimate) and its
    information (``wall_sighting``)."""

    line: int
    node: int
    z: FloatArray
    information: FloatArray


def find_wall_lines(points: FloatArray) -> list[WallLine]:
    """Long straight walls among ``points`` (N, 2, survey frame) (module docstring, step 1)."""
    if len(points) < 50:
        return []
    index = np.floor(points / LINE_CELL_M).astype(np.int64)
    low = index.min(axis=0)
    index -= low
    width = int(index[:, 1].max()) + 1
    keys = np.unique(index[:, 0] * width + index[:, 1])
    xy = (np.column_stack([keys // width, keys % width]) + low + 0.5) * LINE_CELL_M
    centre = xy.mean(axis=0)
    xy = xy - centre
    angles = np.arange(0.0, math.pi, HOUGH_ANGLE_RAD)
    rho = xy @ np.stack([np.cos(angles), np.sin(angles)])  # (M, A)
    rho_min = float(rho.min())
    bins = ((rho - rho_min) / HOUGH_RHO_M).astype(np.int32)  # non-negative: truncation is floor
    n_rho = int(bins.max()) + 1
    flat = bins + (np.arange(len(angles), dtype=np.int32) * n_rho)[None, :]
    votes = np.bincount(flat.ravel(), minlength=n_rho * len(angles))
    alive = np.ones(len(xy), dtype=bool)
    min_votes = LINE_MIN_LENGTH_M * LINE_MIN_CELLS_PER_M
    lines: list[WallLine] = []
    for _ in range(4 * MAX_LINES):
        best = int(np.argmax(votes))
        if votes[best] < min_votes or len(lines) >= MAX_LINES:
            break
        k = best // n_rho
        offset = rho_min + (best % n_rho + 0.5) * HOUGH_RHO_M
        normal = np.array([math.cos(angles[k]), math.sin(angles[k])])
        band = alive & (np.abs(xy @ normal - offset) < max(LINE_BAND_M, HOUGH_RHO_M))
        members = np.flatnonzero(band)
        if len(members) >= 2:
            # Least-squares refinement of the peak: the band's principal direction.
            mean = xy[members].mean(axis=0)
            _, vectors = np.linalg.eigh(np.cov((xy[members] - mean).T))
            normal = vectors[:, 0]
            offset = float(mean @ normal)
            members = np.flatnonzero(alive & (np.abs(xy @ normal - offset) < LINE_BAND_M))
        if len(members) == 0:
            votes[best] = 0
            continue
        direction = np.array([-normal[1], normal[0]])
        along = xy[members] @ direction
        order = np.argsort(along)
        runs = np.split(order, np.flatnonzero(np.diff(along[order]) > LINE_MAX_GAP_M) + 1)
        for run in runs:
            s0, s1 = float(along[run].min()), float(along[run].max())
            if s1 - s0 >= LINE_MIN_LENGTH_M and len(run) >= LINE_MIN_CELLS_PER_M * (s1 - s0):
                point = centre + offset * normal + 0.5 * (s0 + s1) * direction
                yaw = math.atan2(direction[1], direction[0])
                half = 0.5 * (s1 - s0)
                lines.append(WallLine(np.array([point[0], point[1], yaw]), -half, half))
        # The band's cells leave the vote (also those of runs too short to keep).
        alive[members] = False
        votes -= np.bincount(flat[members].ravel(), minlength=len(votes))
        votes[best] = 0
    return lines


def near_points(points: FloatArray, mount_xy: FloatArray) -> FloatArray:
    """A keyframe's returns (base_link) within ``LINE_MAX_RANGE_M`` of the lidar."""
    return points[np.hypot(points[:, 0] - mount_xy[0], points[:, 1] - mount_xy[1]) <= LINE_MAX_RANGE_M]


@dataclass(frozen=True)
class KeyframeView:
    """One keyframe's near returns: its graph node, the returns in base_link and placed in the
    survey frame at the node's current pose, and the lidar's position in base_link."""

    node: int
    points: FloatArray
    survey: FloatArray
    mount_xy: FloatArray


@dataclass(frozen=True)
class Candidate:
    """A keyframe view's returns on a line (``on``: a mask of its points), before the fit, with the
    side of the line its lidar stood on (+1 along the line's normal, −1 against it)."""

    view: KeyframeView
    line: int
    on: NDArray[np.bool_]
    side: float


def line_candidates(
    lines: Sequence[WallLine], views: Sequence[KeyframeView], poses: FloatArray
) -> list[Candidate]:
    """Every ``SIGHTING_STRIDE``-th keyframe's returns on every line they fall on (module
    docstring, step 2): at least ``SEGMENT_MIN_POINTS`` within ``SEGMENT_BAND_M`` of it, along its
    run, spread over ``SEGMENT_MIN_SPAN_M``. ``poses`` are the graph's current node poses."""
    out: list[Candidate] = []
    if not lines:
        return out
    origins = np.array([line.pose[:2] for line in lines])
    yaw = np.array([line.pose[2] for line in lines])
    directions = np.column_stack([np.cos(yaw), np.sin(yaw)])
    normals = np.column_stack([-directions[:, 1], directions[:, 0]])
    start = np.array([line.start_m for line in lines]) - 0.5
    end = np.array([line.end_m for line in lines]) + 0.5
    for view in views[::SIGHTING_STRIDE]:
        if len(view.points) < SEGMENT_MIN_POINTS:
            continue
        offsets = view.survey[:, None, :] - origins[None, :, :]  # (P, L, 2)
        along = np.einsum("plk,lk->pl", offsets, directions)
        across = np.einsum("plk,lk->pl", offsets, normals)
        on = (np.abs(across) < SEGMENT_BAND_M) & (along > start) & (along < end)
        lidar = transform_points(poses[view.node][None, :], view.mount_xy[None, :])[0]
        side = np.einsum("lk,lk->l", lidar - origins, normals)
        for index in (int(k) for k in np.flatnonzero(on.sum(axis=0) >= SEGMENT_MIN_POINTS)):
            mine = on[:, index]
            if np.ptp(along[mine, index]) >= SEGMENT_MIN_SPAN_M:
                out.append(Candidate(view, index, mine, 1.0 if side[index] >= 0.0 else -1.0))
    return out


def line_facing(line_count: int, candidates: Sequence[Candidate]) -> FloatArray:
    """Per line, the side (+1 / −1) from which most of its candidates' returns were seen: a face
    is seen from one side of it (``ONE_SIDED_FACES``)."""
    from_side = np.zeros((line_count, 2))
    for c in candidates:
        from_side[c.line, int(c.side > 0)] += int(c.on.sum())
    return np.where(from_side[:, 1] >= from_side[:, 0], 1.0, -1.0)


def candidate_sightings(
    lines: Sequence[WallLine],
    candidates: Sequence[Candidate],
    poses: FloatArray,
    range_sigma: Callable[[FloatArray], FloatArray],
    facing: FloatArray | None = None,
) -> list[LineSighting]:
    """The sightings of ``candidates`` (``wall_sighting``), those from the other side of a line
    than ``facing`` (per line, ``line_facing``) left out. ``range_sigma`` is the lidar's datasheet
    σ per range (``LidarSpec.range_sigma``)."""
    out: list[LineSighting] = []
    for c in candidates:
        if facing is not None and c.side != facing[c.line]:
            continue
        sighting = wall_sighting(
            lines[c.line].pose, poses[c.view.node], c.view.points[c.on], c.view.mount_xy, range_sigma
        )
        if sighting is not None:
            z, information = sighting
            # A sighting stands for the keyframes skipped next to it (their returns are the
            # same wall seen from a few decimetres away).
            out.append(LineSighting(c.line, c.view.node, z, information * SIGHTING_WEIGHT))
    return out


def line_sightings(
    lines: Sequence[WallLine],
    views: Sequence[KeyframeView],
    poses: FloatArray,
    range_sigma: Callable[[FloatArray], FloatArray],
) -> list[LineSighting]:
    """Every ``SIGHTING_STRIDE``-th keyframe's sighting of every line (module docstring, step 2):
    ``LineSighting.line`` indexes ``lines``. ``poses`` are the graph's current node poses,
    ``range_sigma`` the lidar's datasheet σ per range (``LidarSpec.range_sigma``). Each line is
    taken as facing the side these views saw most of it from (``line_facing``); the joint graph
    judges that over every rover's views."""
    candidates = line_candidates(lines, views, poses)
    facing = line_facing(len(lines), candidates) if ONE_SIDED_FACES else None
    return candidate_sightings(lines, candidates, poses, range_sigma, facing)


def wall_sighting(
    line_pose: FloatArray,
    pose: FloatArray,
    points: FloatArray,
    mount_xy: FloatArray,
    range_sigma: Callable[[FloatArray], FloatArray],
) -> tuple[FloatArray, FloatArray] | None:
    """A keyframe at ``pose`` (survey frame) fits a line through its returns ``points`` (base_link)
    of the wall ``line_pose``: the edge from the line's node to the keyframe's, ``(z, information)``
    — the keyframe's pose in the line's frame (along the line: where it is now) and how well the
    wall fixes it (across the wall and in heading only). None when the returns do not spread."""
    ranges = np.hypot(points[:, 0] - mount_xy[0], points[:, 1] - mount_xy[1])
    sigma = np.maximum(np.asarray(range_sigma(ranges), dtype=np.float64), 1e-4)
    w = 1.0 / sigma**2
    w_sum = float(w.sum())
    # The line's direction as the keyframe should see it (from the current estimate): fit about it.
    phi0 = float(line_pose[2] - pose[2])
    d0 = np.array([math.cos(phi0), math.sin(phi0)])
    n0 = np.array([-d0[1], d0[0]])
    c = (w @ points) / w_sum
    s = (points - c) @ d0
    t = (points - c) @ n0
    ws = w * s
    sw = float(ws @ s)
    if sw <= 0.0:
        return None
    slope = float(ws @ t) / sw
    residual = t - slope * s  # the weighted centroid lies on the fitted line
    chi2 = float(w @ residual**2) / max(len(points) - 2, 1)
    inflate = max(chi2, 1.0)
    var_n = max(inflate / w_sum, SEGMENT_SIGMA_FLOOR_M**2)
    var_phi = max(inflate / sw, SEGMENT_ANGLE_FLOOR_RAD**2)
    phi = phi0 + math.atan(slope)
    # The keyframe in the line's frame: heading −φ, and the wall's point at the centroid on y = 0.
    psi = -phi
    cp, sp = math.cos(psi), math.sin(psi)
    y = -(sp * c[0] + cp * c[1])
    # (y, ψ) move with the fit's offset across the wall (δn) and its angle (δφ) by
    # J = [[−1, a], [0, −1]] (a: the centroid's distance along the wall); information (J Σ Jᵀ)⁻¹.
    a = cp * c[0] - sp * c[1]
    info_yy = 1.0 / var_n
    info_yp = a / var_n
    info_pp = 1.0 / var_phi + a * a / var_n
    current = relative(line_pose, pose)
    z = np.array([current[0], y, psi])
    # The pose graph writes the position error in the frame rotated by z's heading: across the
    # wall is (sin ψ, cos ψ) there, along it (cos ψ, −sin ψ).
    across = np.array([sp, cp])
    along = np.array([cp, -sp])
    information = np.zeros((3, 3))
    information[:2, :2] = info_yy * np.outer(across, across) + ALONG_INFORMATION * np.outer(along, along)
    information[:2, 2] = information[2, :2] = info_yp * across
    information[2, 2] = info_pp
    return z, information
