"""De-skew refit: after the match, a scan is de-skewed again with the motion from the previous
pose to the matched one when that differs from the prediction's (a scan older) velocity, and
matched again — in a turn whose rate keeps changing, the headings come out closer to the truth."""

from __future__ import annotations

import math

import numpy as np
from slam_synthetic import room_segments, synthetic_scan

from roverscan.config.rover import Mount
from roverscan.session.records import Odometry
from roverscan.slam import SlamConfig, run_slam
from roverscan.slam.pipeline import refit_motion
from roverscan.slam.se2 import PoseTrack, wrap_angle

REVOLUTION_S = 0.18


def swaying_path() -> PoseTrack:
    """0.15 m/s with a turn rate swinging ±15°/s every 2.4 s (below the 20°/s at which the odometry
    de-skews), integrated finely: the rate over one revolution is never the rate of the one before."""
    times = np.arange(0.0, 12.0, 0.002)
    rate = math.radians(15.0) * np.sin(2 * math.pi * times / 2.4)
    yaw = np.concatenate([[0.0], np.cumsum(rate[:-1] * 0.002)])
    x = np.concatenate([[-0.6], -0.6 + np.cumsum(0.15 * np.cos(yaw[:-1]) * 0.002)])
    y = np.concatenate([[-0.3], -0.3 + np.cumsum(0.15 * np.sin(yaw[:-1]) * 0.002)])
    return PoseTrack(times, np.stack([x, y, yaw], axis=-1))


def heading_errors(config: SlamConfig) -> np.ndarray:
    """|heading error| (rad) of every scan's SLAM pose along the swaying path in the room."""
    path = swaying_path()
    stamps = np.arange(0.0, 11.5, REVOLUTION_S)
    rng = np.random.default_rng(3)
    scans = [
        synthetic_scan(room_segments(), path.at, t, duration=REVOLUTION_S, noise=0.002, rng=rng)
        for t in stamps
    ]
    odometry = [Odometry(float(t), *(float(v) for v in path.at(np.array([t]))[0])) for t in stamps]
    result = run_slam(scans, odometry, Mount(), config)
    truth = path.at(stamps)
    start = truth[0]
    # The SLAM's frame starts at the first pose: compare headings turned by the start heading.
    return np.abs(wrap_angle(result.poses[:, 2] + start[2] - truth[:, 2]))


def test_refitting_the_deskew_in_a_swaying_turn_brings_the_headings_closer() -> None:
    refit = heading_errors(SlamConfig(loop_closure=False))
    once = heading_errors(SlamConfig(loop_closure=False, deskew_refit_rad=None))
    assert refit.mean() < 0.8 * once.mean()


def test_a_refit_is_due_only_when_the_newer_motion_changes_the_scan() -> None:
    config = SlamConfig()
    offsets = np.linspace(0.0, REVOLUTION_S, 360, endpoint=False)
    previous = np.zeros(3)
    matched = np.array([0.027, 0.0, math.radians(2.0)])  # 0.15 m/s and ~11°/s over 0.18 s
    same = refit_motion(previous, matched, REVOLUTION_S, matched / REVOLUTION_S, offsets, config)
    assert same is None
    slower = np.array([0.15, 0.0, math.radians(5.0)])  # the prediction's velocity: 5°/s
    twist = refit_motion(previous, matched, REVOLUTION_S, slower, offsets, config)
    assert twist is not None and abs(twist[2] - math.radians(2.0) / REVOLUTION_S) < 1e-3
    # Scanners without per-sample times are not de-skewed at all, so never refitted.
    assert refit_motion(previous, matched, REVOLUTION_S, slower, np.zeros(360), config) is None
    assert (
        refit_motion(
            previous,
            matched,
            REVOLUTION_S,
            slower,
            offsets,
            config.model_copy(update={"deskew_refit_rad": None}),
        )
        is None
    )
