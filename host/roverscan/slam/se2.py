"""Planar rigid motions (SE(2)) on arrays of poses ``(..., 3)`` = x, y, yaw.

``compose(a, b)`` is a ⊕ b: the pose b expressed in a's frame, moved into a's parent frame.
Every function broadcasts over leading dimensions so a whole trajectory moves in one call.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


def wrap_angle(angle: ArrayLike) -> FloatArray:
    """Angles wrapped into [-π, π)."""
    a = np.asarray(angle, dtype=np.float64)
    return (a + np.pi) % (2.0 * np.pi) - np.pi


def _wrap_scalar(angle: float) -> float:
    """One angle wrapped into [-π, π) (as :func:`wrap_angle`)."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def moved_beyond(last: ArrayLike | None, pose: ArrayLike, distance_m: float, angle_rad: float) -> bool:
    """Whether ``pose`` is at least ``distance_m`` or ``angle_rad`` away from ``last`` (True when
    there is no ``last``): the keyframe and map-update rules."""
    if last is None:
        return True
    a = np.asarray(last, dtype=np.float64)
    b = np.asarray(pose, dtype=np.float64)
    moved = float(np.hypot(b[0] - a[0], b[1] - a[1]))
    turned = abs(float(wrap_angle(b[2] - a[2])))
    return moved >= distance_m or turned >= angle_rad


def compose(a: ArrayLike, b: ArrayLike) -> FloatArray:
    """a ⊕ b for poses (..., 3)."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    if a.shape == (3,) and b.shape == (3,):
        # One pose each (the front end's per-scan increments): scalar arithmetic, ~10× faster
        # than the broadcasting expressions.
        ax, ay, ayaw = a.tolist()
        bx, by, byaw = b.tolist()
        cos, sin = math.cos(ayaw), math.sin(ayaw)
        return np.array([ax + cos * bx - sin * by, ay + sin * bx + cos * by, _wrap_scalar(ayaw + byaw)])
    c, s = np.cos(a[..., 2]), np.sin(a[..., 2])
    x = a[..., 0] + c * b[..., 0] - s * b[..., 1]
    y = a[..., 1] + s * b[..., 0] + c * b[..., 1]
    return np.stack([x, y, wrap_angle(a[..., 2] + b[..., 2])], axis=-1)


def inverse(a: ArrayLike) -> FloatArray:
    """⊖a, so that a ⊕ ⊖a is the identity."""
    a = np.asarray(a, dtype=np.float64)
    if a.shape == (3,):
        x, y, yaw = a.tolist()
        cos, sin = math.cos(yaw), math.sin(yaw)
        return np.array([-cos * x - sin * y, sin * x - cos * y, _wrap_scalar(-yaw)])
    c, s = np.cos(a[..., 2]), np.sin(a[..., 2])
    x = -c * a[..., 0] - s * a[..., 1]
    y = s * a[..., 0] - c * a[..., 1]
    return np.stack([x, y, wrap_angle(-a[..., 2])], axis=-1)


def relative(a: ArrayLike, b: ArrayLike) -> FloatArray:
    """⊖a ⊕ b: pose b seen from pose a (the motion from a to b in a's frame)."""
    a = np.asarray(a, dtype=np.float64)
    b = np.asarray(b, dtype=np.float64)
    if a.shape == (3,) and b.shape == (3,):
        # One pose each (~4 per scan in the front end): the same arithmetic as inverse then
        # compose, without the intermediate array.
        ax, ay, ayaw = a.tolist()
        bx, by, byaw = b.tolist()
        cos, sin = math.cos(ayaw), math.sin(ayaw)
        ix, iy, iyaw = -cos * ax - sin * ay, sin * ax - cos * ay, _wrap_scalar(-ayaw)
        cos, sin = math.cos(iyaw), math.sin(iyaw)
        return np.array([ix + cos * bx - sin * by, iy + sin * bx + cos * by, _wrap_scalar(iyaw + byaw)])
    return compose(inverse(a), b)


def transform_points(pose: ArrayLike, points: ArrayLike) -> FloatArray:
    """Points (N, 2) in the pose's frame moved into its parent frame (one pose for all points,
    or one pose per point when ``pose`` is (N, 3))."""
    pose = np.asarray(pose, dtype=np.float64)
    points = np.asarray(points, dtype=np.float64)
    c, s = np.cos(pose[..., 2]), np.sin(pose[..., 2])
    x = pose[..., 0] + c * points[:, 0] - s * points[:, 1]
    y = pose[..., 1] + s * points[:, 0] + c * points[:, 1]
    return np.stack([x, y], axis=-1)


def exp_twist(twist: ArrayLike) -> FloatArray:
    """The pose reached by moving with constant body twist (vx·t, vy·t, ω·t) from the identity."""
    twist = np.asarray(twist, dtype=np.float64)
    vx, vy, w = twist[..., 0], twist[..., 1], twist[..., 2]
    small = np.abs(w) < 1e-9
    w_safe = np.where(small, 1.0, w)
    sin_term = np.where(small, 1.0 - w * w / 6.0, np.sin(w) / w_safe)
    cos_term = np.where(small, w / 2.0, (1.0 - np.cos(w)) / w_safe)
    x = sin_term * vx - cos_term * vy
    y = cos_term * vx + sin_term * vy
    return np.stack([x, y, wrap_angle(w)], axis=-1)


def log_pose(pose: ArrayLike) -> FloatArray:
    """Inverse of :func:`exp_twist`: the twist that reaches ``pose`` in unit time."""
    pose = np.asarray(pose, dtype=np.float64)
    if pose.shape == (3,):
        # One pose (the front end's velocity, once per scan): scalar arithmetic.
        x, y, yaw = pose.tolist()
        turn = _wrap_scalar(yaw)
        if abs(turn) < 1e-9:
            sine, cosine = 1.0 - turn * turn / 6.0, turn / 2.0
        else:
            sine, cosine = math.sin(turn) / turn, (1.0 - math.cos(turn)) / turn
        norm = sine * sine + cosine * cosine
        return np.array([(sine * x + cosine * y) / norm, (-cosine * x + sine * y) / norm, turn])
    w = wrap_angle(pose[..., 2])
    small = np.abs(w) < 1e-9
    w_safe = np.where(small, 1.0, w)
    sin_term = np.where(small, 1.0 - w * w / 6.0, np.sin(w) / w_safe)
    cos_term = np.where(small, w / 2.0, (1.0 - np.cos(w)) / w_safe)
    det = sin_term * sin_term + cos_term * cos_term
    vx = (sin_term * pose[..., 0] + cos_term * pose[..., 1]) / det
    vy = (-cos_term * pose[..., 0] + sin_term * pose[..., 1]) / det
    return np.stack([vx, vy, w], axis=-1)


def interpolate_se2(stamps: FloatArray, poses: FloatArray, times: FloatArray) -> FloatArray:
    """Poses (K, 3) given at increasing ``stamps`` (K,) interpolated at ``times`` (M,) → (M, 3) on
    SE(2): from the pose before each time, the share of the constant-twist motion to the pose
    after it that the time has reached (times outside the stamps take the end poses)."""
    t = np.atleast_1d(np.asarray(times, dtype=np.float64))
    poses = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
    if len(poses) == 1:
        return np.repeat(poses, len(t), axis=0)
    before = np.clip(np.searchsorted(stamps, t, side="right") - 1, 0, len(stamps) - 2)
    span = stamps[before + 1] - stamps[before]
    share = np.clip((t - stamps[before]) / np.where(span > 0, span, 1.0), 0.0, 1.0)
    twists = log_pose(relative(poses[:-1], poses[1:]))
    return compose(poses[before], exp_twist(twists[before] * share[:, None]))


class PoseTrack:
    """A time series of poses, interpolated linearly in x, y and in the unwrapped yaw.

    Times outside the track take the first or last pose (no extrapolation).
    """

    def __init__(self, times: ArrayLike, poses: ArrayLike) -> None:
        self.times = np.asarray(times, dtype=np.float64)
        poses = np.asarray(poses, dtype=np.float64).reshape(-1, 3)
        self.x = poses[:, 0].copy()
        self.y = poses[:, 1].copy()
        self.yaw_unwrapped = np.unwrap(poses[:, 2])

    def __len__(self) -> int:
        return len(self.times)

    def at(self, times: ArrayLike) -> FloatArray:
        """Poses (M, 3) at the given times (M,)."""
        t = np.asarray(times, dtype=np.float64)
        return np.stack(
            [
                np.interp(t, self.times, self.x),
                np.interp(t, self.times, self.y),
                wrap_angle(np.interp(t, self.times, self.yaw_unwrapped)),
            ],
            axis=-1,
        )
