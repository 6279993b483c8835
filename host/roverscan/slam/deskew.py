"""Scan points in base_link, corrected for the rover's motion during the revolution.

An RPLidar revolution lasts about 0.18 s, in which the rover drives 4–5 cm and turns up to ~5°.
Sample i is measured at ``stamp + time_offsets[i]``; we move it into base_link at ``stamp`` with
the motion between the two times: p_i' = (⊖T(stamp) ⊕ T(stamp + Δt_i)) ⊕ mount ⊕ p_i.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from roverscan.session.records import LaserScan
from roverscan.slam import kernels
from roverscan.slam.se2 import PoseTrack, compose, exp_twist, relative, transform_points

FloatArray = NDArray[np.float64]


@dataclass
class ScanPoints:
    """The usable returns of one scan, in base_link at the scan's stamp."""

    points: FloatArray  # (N, 2) returns, de-skewed when a motion was given
    beam_order: NDArray[np.intp]  # (N,) index of each return in the original scan
    sample_count: int  # all samples of the scan, with or without a return


class _BeamDirectionMemo:
    """cos and sin of the last scan's beam angles, kept with the angles' bytes (a scanner's scans
    nearly always share their angles). Held as one tuple, read and replaced whole, so threads
    sharing it never see one scan's key with another's values."""

    def __init__(self) -> None:
        self._entry: tuple[bytes, FloatArray, FloatArray] = (b"", np.zeros(0), np.zeros(0))

    def of(self, angles: FloatArray) -> tuple[FloatArray, FloatArray]:
        angles = np.ascontiguousarray(angles, dtype=np.float64)
        key = angles.tobytes()
        entry = self._entry
        if entry[0] != key:
            entry = (key, np.cos(angles), np.sin(angles))
            self._entry = entry
        return entry[1], entry[2]


_BEAM_DIRECTIONS = _BeamDirectionMemo()


def scan_to_base(
    scan: LaserScan, mount_pose: FloatArray, min_range_m: float, max_range_m: float
) -> ScanPoints:
    """The scan's returns inside [min, max] range as points in base_link (not de-skewed)."""
    ranges = scan.ranges
    if kernels.AVAILABLE and ranges.dtype == np.float64:
        # One compiled pass, the beams' cosines and sines kept while the scans' angles repeat.
        cosines, sines = _BEAM_DIRECTIONS.of(scan.angles)
        points, index = kernels.scan_to_base(
            ranges,
            cosines,
            sines,
            float(scan.range_min),
            float(scan.range_max),
            float(min_range_m),
            float(max_range_m),
            float(mount_pose[0]),
            float(mount_pose[1]),
            float(np.cos(mount_pose[2])),
            float(np.sin(mount_pose[2])),
        )
        return ScanPoints(points, index, len(ranges))
    usable = scan.valid & (ranges >= min_range_m) & (ranges <= max_range_m)
    index = np.flatnonzero(usable)
    r = ranges[index]
    a = scan.angles[index]
    in_lidar = np.stack([r * np.cos(a), r * np.sin(a)], axis=-1)
    return ScanPoints(transform_points(mount_pose, in_lidar), index, len(ranges))


def motion_from_odometry(track: PoseTrack, stamp: float, time_offsets: FloatArray) -> FloatArray:
    """Base_link at each sample time (M, 3) seen from base_link at ``stamp``, from the odometry."""
    at_stamp = track.at(np.array([stamp]))[0]
    return relative(at_stamp, track.at(stamp + time_offsets))


def motion_from_velocity(body_twist: FloatArray, time_offsets: FloatArray) -> FloatArray:
    """The same under constant body velocity (vx, vy, ω), when there is no odometry."""
    return exp_twist(np.outer(time_offsets, body_twist))


def deskew(points: FloatArray, sample_motion: FloatArray) -> FloatArray:
    """Move every return (N, 2, base_link at its own time) into base_link at the scan's stamp.

    ``sample_motion`` (N, 3) is base_link at each return's time seen from base_link at the stamp,
    from :func:`motion_from_odometry` or :func:`motion_from_velocity`.
    """
    return transform_points(sample_motion, points)


def mount_pose_array(x_m: float, y_m: float, yaw: float) -> FloatArray:
    """A mount as an SE(2) pose array."""
    return np.array([x_m, y_m, yaw], dtype=np.float64)


def sensor_position(pose: FloatArray, mount_pose: FloatArray) -> FloatArray:
    """Where the lidar is in the map for a base_link pose."""
    return compose(pose, mount_pose)[:2]
