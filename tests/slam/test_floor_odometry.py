"""The wheels' slip measured on the simulated webcam's floor views (``slam.floor_odometry``)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from roverscan.config.rover import Mount
from roverscan.config.team import default_team
from roverscan.errors import RoverscanError
from roverscan.kinematics import integrate_wheel_ticks
from roverscan.session.records import CameraInfo, CompressedImage, Odometry
from roverscan.sim.camera import CameraSettings, PinholeModel, simulate_camera
from roverscan.sim.encoders import simulate_wheel_ticks
from roverscan.sim.geometry import WorldGeometry
from roverscan.sim.motion import drive_route
from roverscan.sim.world import load_world
from roverscan.slam.floor_odometry import (
    FloorOdometryParams,
    FloorView,
    _path_length,
    _thinned,
    floor_scaled_odometry,
)
from roverscan.slam.se2 import PoseTrack

ROVER = default_team(1)[0]
T0, T1 = 20.0, 42.0  # a straight stretch of the featureless corridor's route (~5.5 m)


@pytest.fixture(scope="module")
def corridor_stretch() -> tuple[list[CompressedImage], CameraInfo, list[Odometry], np.ndarray, np.ndarray]:
    """Frames at 320×240 and 4 fps, the wheel odometry and the true path over the stretch."""
    world = load_world("featureless-corridor")
    trajectory = drive_route(world.team(1).rovers[0], ROVER.drive, np.random.default_rng(2))
    geometry = WorldGeometry.from_world(world)
    settings = CameraSettings(width_px=320, height_px=240, fps=4.0)
    images, info = simulate_camera(
        geometry, ROVER, trajectory, T0, T1, np.random.default_rng(3), settings=settings
    )
    ticks = simulate_wheel_ticks(trajectory, ROVER.drive, 0.0, trajectory.end_time, np.random.default_rng(4))
    odometry = [o for o in integrate_wheel_ticks(ticks, ROVER.drive) if T0 - 1.0 <= o.stamp <= T1 + 1.0]
    stamps = np.array([o.stamp for o in odometry])
    return images, info, odometry, stamps, trajectory.pose_at(stamps)


def _travel(odometry: list[Odometry], stamps: np.ndarray, t0: float, t1: float) -> float:
    poses = np.array([(o.x, o.y, o.yaw) for o in odometry])
    length = _path_length(poses)
    return float(np.interp(t1, stamps, length) - np.interp(t0, stamps, length))


def test_warp_and_motion_are_inverse() -> None:
    info = PinholeModel.scaled(ROVER, CameraSettings(320, 240)).camera_info(0.0)
    view = FloorView(info, ROVER.camera.mount, FloorOdometryParams())
    for motion in ([0.06, 0.0, 0.0], [0.05, -0.01, 0.03], [-0.02, 0.004, -0.1]):
        np.testing.assert_allclose(
            view.motion_of_warp(view.warp_of_motion(np.array(motion))), motion, atol=1e-6
        )
    assert view.visible > 0.5


def test_floor_views_measure_the_slip(corridor_stretch) -> None:
    images, info, odometry, stamps, truth = corridor_stretch
    floor = floor_scaled_odometry(odometry, images, info, ROVER.camera.mount)
    assert floor.reason is None
    assert floor.pairs_used >= 0.9 * floor.pairs
    # Along the stretch the frames cover: the wheels' travel against the true one, and the floor's.
    t0, t1 = images[0].stamp, images[-1].stamp
    true = _travel([Odometry(float(t), *p) for t, p in zip(stamps, truth, strict=True)], stamps, t0, t1)
    wheels = _travel(odometry, stamps, t0, t1)
    corrected = _travel(floor.odometry, stamps, t0, t1)
    assert true > 5.0
    assert abs(wheels / true - 1.0) > 0.02  # the simulated skid-steer slip
    assert abs(corrected / true - 1.0) < 0.25 * abs(wheels / true - 1.0)
    assert abs(corrected / true - 1.0) < 0.005
    # The heading is the wheels'.
    np.testing.assert_allclose([o.yaw for o in floor.odometry], [o.yaw for o in odometry])


def test_a_wrong_floor_is_refused_by_the_gate(corridor_stretch) -> None:
    """Frames whose floor moves against the wheels (played backwards) are not used."""
    images, info, odometry, _, _ = corridor_stretch
    backwards = [
        dataclasses.replace(im, data=other.data) for im, other in zip(images, images[::-1], strict=True)
    ]
    floor = floor_scaled_odometry(odometry, backwards, info, ROVER.camera.mount)
    assert floor.reason is not None and "registered on the floor" in floor.reason
    assert floor.odometry == odometry


def test_coarse_frames_keep_the_wheels(corridor_stretch) -> None:
    _, _, odometry, _, _ = corridor_stretch
    coarse = PinholeModel.scaled(ROVER, CameraSettings(160, 120)).camera_info(0.0)
    floor = floor_scaled_odometry(odometry, [], coarse, ROVER.camera.mount)
    assert floor.reason is not None and "too coarse" in floor.reason
    assert floor.odometry == odometry
    assert floor_scaled_odometry(odometry, [], None, ROVER.camera.mount).reason == "no camera info"


def test_a_camera_that_does_not_see_the_floor(corridor_stretch) -> None:
    images, info, odometry, _, _ = corridor_stretch
    skyward = Mount(x_m=0.09, z_m=0.15, pitch_deg=-60.0)
    floor = floor_scaled_odometry(odometry, images, info, skyward)
    assert floor.reason is not None and "of the floor" in floor.reason
    assert floor.odometry == odometry


def test_camera_settings_text() -> None:
    from roverscan.cli import DEFAULT_CAMERA

    assert CameraSettings.parse(DEFAULT_CAMERA) == CameraSettings()
    assert CameraSettings.parse("320x240@4") == CameraSettings(width_px=320, height_px=240, fps=4.0)
    for bad in ("320x240", "320@4", "axb@c", "0x240@4", "320x240@0"):
        with pytest.raises(RoverscanError, match="camera"):
            CameraSettings.parse(bad)


def test_the_view_follows_the_lens_distortion() -> None:
    import cv2

    info = PinholeModel.scaled(ROVER, CameraSettings(320, 240)).camera_info(0.0)
    lens = dataclasses.replace(info, d=(-0.2, 0.05, 0.0, 0.0, 0.0))
    plain = FloorView(info, ROVER.camera.mount, FloorOdometryParams())
    bent = FloorView(lens, ROVER.camera.mount, FloorOdometryParams())
    both = (plain.map_u > 0) & (bent.map_u > 0)
    assert np.abs(bent.map_u - plain.map_u)[both].max() > 1.0  # pixels moved by the lens
    k = np.array(info.k).reshape(3, 3)
    distorted = np.stack([bent.map_u[both], bent.map_v[both]], axis=-1).reshape(-1, 1, 2).astype(np.float64)
    undone = cv2.undistortPoints(distorted, k, np.array(lens.d), P=k).reshape(-1, 2)
    np.testing.assert_allclose(undone, np.stack([plain.map_u[both], plain.map_v[both]], axis=-1), atol=0.05)


def test_frames_are_thinned_to_pairs_about_five_centimetres_apart() -> None:
    # 10 fps at 0.25 m/s, standing still for 2 s, then at 4 fps: 0.25 m/s, 0.12 m/s, 0.17 m/s and
    # turning in place at 1 rad/s. Every second frame at 10 fps (5 cm apart), one at least 0.6 s
    # after the last while standing, every frame at 4 fps and 0.25 m/s (6.25 cm), every second
    # at 0.12 m/s (6 cm: pairs 3 cm apart come out biased), every frame at 0.17 m/s (4.25 cm:
    # skipping one would pair them 8.5 cm apart) and in the turn.
    times = np.arange(0.0, 26.0, 0.001)
    segments = [times < 4.0, times < 6.0, times < 12.0, times < 18.0, times < 22.0]
    v = np.select(segments, [0.25, 0.0, 0.25, 0.12, 0.17], 0.0)
    w = np.where(times >= 22.0, 1.0, 0.0)
    yaw = np.concatenate([[0.0], np.cumsum(w[:-1] * 0.001)])
    x = np.concatenate([[0.0], np.cumsum(v[:-1] * 0.001)])
    wheels = PoseTrack(times, np.stack([x, np.zeros_like(x), yaw], axis=-1))
    stamps = np.concatenate([np.arange(0.0, 6.0, 0.1), np.arange(6.0, 25.9, 0.25)])
    kept = stamps[_thinned(stamps, wheels.at(stamps), FloorOdometryParams())]

    def within(a: float, b: float, of: np.ndarray) -> np.ndarray:
        return of[(of > a) & (of < b)]

    assert np.allclose(np.diff(kept[kept < 4.0]), 0.2)
    standing = np.diff(within(3.95, 6.0, kept))  # from the last frame driving
    assert standing.size >= 2 and np.all((standing > 0.59) & (standing < 0.71))
    np.testing.assert_array_equal(within(6.1, 12.0, kept), within(6.1, 12.0, stamps))
    assert np.allclose(np.diff(within(12.1, 18.0, kept)), 0.5)
    np.testing.assert_array_equal(within(18.1, 22.0, kept), within(18.1, 22.0, stamps))
    np.testing.assert_array_equal(kept[kept > 22.1], stamps[stamps > 22.1])
