"""Scoring the merge against ground truth (simulated sessions only).

Each rover's map frame is tied to the world by aligning its SLAM trajectory to its true path
(headings for the rotation, then positions for the translation); the true relation of two maps is
then ⊖W_A ⊕ W_B. A transform is judged where it matters — at the meeting: B's SLAM pose at the
meeting, placed by the estimated and by the true relation, differ by ``translation_error_m`` and
``rotation_error_deg``. (At B's map origin, tens of metres away, the same heading error would be
counted again through the lever arm; SLAM distortion along the way would be blamed on the meeting.)

``meeting_error_*`` instead compares B's placed pose with where the truth says B stood relative to
A's own SLAM pose at that instant: the error of the meeting estimate alone, with both rovers'
SLAM drift taken out. ``slam_error_at_meeting`` gives, per rover, its own SLAM pose's error at
the meeting after that alignment: the part of the first figure that is each rover's own.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from roverscan.scoring import true_poses_at
from roverscan.session.records import GroundTruth, TruePath
from roverscan.slam import SlamResult
from roverscan.slam.se2 import compose, inverse, relative
from roverscan.team.joint_graph import trajectory_fit
from roverscan.team.observations import FloatArray


def world_from_map(slam: SlamResult, path: TruePath) -> FloatArray:
    """The pose of a rover's map frame in the world, by aligning its trajectory to the truth.

    The rotation is the circular mean of the heading differences (well defined even for a rover
    that hardly moves, where a position-only alignment would turn freely); the translation then
    best lays the positions onto the true ones.
    """
    return trajectory_fit(slam.poses, true_poses_at(path, slam.stamps))


def transform_errors(
    estimate: FloatArray,
    slam_a: SlamResult,
    slam_b: SlamResult,
    path_a: TruePath,
    path_b: TruePath,
    stamp: float,
) -> dict[str, float]:
    """Errors of an estimated relation (B's map in A's) at the meeting time ``stamp`` (docstring)."""
    t = np.array([stamp])
    b_pose = slam_b.pose_at(t)[0]
    placed = compose(estimate, b_pose)
    true_relation = compose(inverse(world_from_map(slam_a, path_a)), world_from_map(slam_b, path_b))
    d = relative(compose(true_relation, b_pose), placed)
    true_b_from_a = relative(true_poses_at(path_a, t)[0], true_poses_at(path_b, t)[0])
    expected = compose(slam_a.pose_at(t)[0], true_b_from_a)
    m = relative(expected, placed)
    return {
        "translation_error_m": round(math.hypot(d[0], d[1]), 4),
        "rotation_error_deg": round(abs(math.degrees(math.remainder(d[2], 2 * math.pi))), 4),
        "meeting_translation_error_m": round(math.hypot(m[0], m[1]), 4),
        "meeting_rotation_error_deg": round(abs(math.degrees(math.remainder(m[2], 2 * math.pi))), 4),
    }


def score_merge(section: dict[str, Any], slams: dict[str, SlamResult], truth: GroundTruth) -> None:
    """Add the ground-truth errors to every ``merge.pairs`` entry (and to its ``seed_kf``,
    ``meeting_estimate``, ``before_joint_graph`` and ``at_meeting``)."""
    for pair in section.get("pairs", []):
        a, b = pair["a"], pair["b"]
        if a not in truth.paths or b not in truth.paths or a not in slams or b not in slams:
            continue
        stamp = pair["t"] if pair.get("t") is not None else float(slams[b].stamps[-1])
        args = (slams[a], slams[b], truth.paths[a], truth.paths[b], stamp)
        pair.update(transform_errors(_pose(pair["transform"]), *args))
        if "seed_kf" in pair:
            pair["seed_kf"].update(transform_errors(_pose(pair["seed_kf"]["transform"]), *args))
        for stage in ("meeting_estimate", "before_joint_graph", "at_meeting"):
            if stage in pair:
                pair[stage].update(transform_errors(_pose(pair[stage]), *args))
        pair["slam_error_at_meeting"] = {r: slam_error_at(slams[r], truth.paths[r], stamp) for r in (a, b)}


def slam_error_at(slam: SlamResult, path: TruePath, stamp: float) -> dict[str, float]:
    """How far the rover's own SLAM pose at ``stamp`` lies from the truth once its whole trajectory
    is aligned to its true path (``world_from_map``): what the "aligned" error of a meeting holds
    besides the meeting itself, and no relative transform can remove."""
    t = np.array([stamp])
    placed = compose(world_from_map(slam, path), slam.pose_at(t)[0])
    d = relative(true_poses_at(path, t)[0], placed)
    return {
        "translation_m": round(math.hypot(d[0], d[1]), 4),
        "rotation_deg": round(abs(math.degrees(math.remainder(d[2], 2 * math.pi))), 4),
    }


def _pose(entry: dict[str, float]) -> FloatArray:
    return np.array([entry["x_m"], entry["y_m"], math.radians(entry["yaw_deg"])])
