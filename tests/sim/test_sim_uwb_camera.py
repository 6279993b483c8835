"""DW1000 ranging statistics and the camera's view of another rover's tag."""

from __future__ import annotations

import math

import cv2
import numpy as np
import pytest
from sim_worlds import room, standing

from roverscan.config.rover import RoverConfig, TagConfig
from roverscan.frames import mount_transform, transform_points
from roverscan.sim.camera import CameraSettings, PinholeModel, simulate_camera
from roverscan.sim.geometry import WorldGeometry
from roverscan.sim.scenario import RoverBodies
from roverscan.sim.uwb import UwbChannel, simulate_uwb


def residuals(ranges, peer: str, true_distance: float) -> np.ndarray:
    return np.array([r.range_m for r in ranges if r.peer_id == peer]) - true_distance


@pytest.fixture(scope="module")
def ranging():
    rovers = [RoverConfig(id=name) for name in ("a", "b", "c", "d")]
    positions = {"a": (1.0, 1.0), "b": (11.0, 1.0), "c": (61.0, 1.0), "d": (4.0, 1.0)}
    trajectories = [standing(*positions[r.id], 0.0, 200.0) for r in rovers]
    geometry = WorldGeometry.from_world(room(width=70.0, depth=4.0))
    duration = 150.0
    ranges = simulate_uwb(geometry, rovers, trajectories, 0.0, duration, np.random.default_rng(5))
    return ranges, duration


def test_uwb_bias_noise_and_outliers(ranging) -> None:
    ranges, _ = ranging
    res = residuals(ranges["a"], "b", 10.0)  # antennas at the same height and offset: 10 m apart
    channel = UwbChannel()
    bias = float(np.median(res))
    assert 0.1 <= bias <= 0.3
    robust_sigma = 1.4826 * float(np.median(np.abs(res - bias)))
    assert robust_sigma == pytest.approx(channel.noise_sigma_m, rel=0.15)
    outliers = np.mean(res - bias > 0.4)
    assert 0.002 < outliers < 0.03
    # The bias belongs to the pair: both directions read the same.
    assert float(np.median(residuals(ranges["b"], "a", 10.0))) == pytest.approx(bias, abs=0.02)


def test_uwb_rate_dropouts_and_power(ranging) -> None:
    ranges, duration = ranging
    to_b = [r for r in ranges["a"] if r.peer_id == "b"]
    assert len(to_b) / duration == pytest.approx(10.0 * (1 - UwbChannel().random_loss), rel=0.05)
    assert not [r for r in ranges["a"] if r.peer_id == "c"]  # 60 m: beyond max_range_m
    power_near = np.mean([r.rx_power_dbm for r in ranges["a"] if r.peer_id == "d"])
    power_far = np.mean([r.rx_power_dbm for r in to_b])
    assert power_near - power_far == pytest.approx(20 * math.log10(10 / 3), abs=0.5)
    assert to_b[0].peer_address == RoverConfig().uwb.address
    stamps = [r.stamp for r in ranges["a"]]
    assert stamps == sorted(stamps)


def test_uwb_through_a_wall_reads_long_and_weak() -> None:
    rovers = [RoverConfig(id="a"), RoverConfig(id="b")]
    wall = {"points": [(3.0, -0.1), (3.0, 4.1)], "thickness_m": 0.2}
    clear = WorldGeometry.from_world(room(width=6.0, depth=4.0))
    blocked = WorldGeometry.from_world(room(width=6.0, depth=4.0, walls=[wall]))
    trajectories = [standing(1.0, 2.0, 0.0, 60.0), standing(5.0, 2.0, 0.0, 60.0)]
    seen = {}
    for name, geometry in (("clear", clear), ("blocked", blocked)):
        ranges = simulate_uwb(geometry, rovers, trajectories, 0.0, 60.0, np.random.default_rng(2))["a"]
        seen[name] = (np.median([r.range_m for r in ranges]), np.mean([r.quality for r in ranges]))
    assert seen["blocked"][0] > seen["clear"][0] + 0.3
    assert seen["blocked"][1] < seen["clear"][1] - 0.2


def decoded_frames(images):
    return [
        cv2.cvtColor(cv2.imdecode(np.frombuffer(i.data, np.uint8), cv2.IMREAD_COLOR), cv2.COLOR_BGR2RGB)
        for i in images
    ]


@pytest.mark.parametrize("observer_yaw", [0.0, 0.4])
def test_camera_sees_tags_in_the_right_column_and_colour(observer_yaw: float) -> None:
    observer = RoverConfig(id="a")
    red = RoverConfig(id="b")
    blue = RoverConfig(id="c", tag=TagConfig(colour="blue", rgb=(30, 60, 220)))
    geometry = WorldGeometry.from_world(room(width=6.0, depth=4.0))
    bodies = RoverBodies.of([red, blue], [standing(3.0, 2.5, 1.0), standing(3.5, 1.2, 2.0)])
    settings = CameraSettings(fps=1.0)
    images, info = simulate_camera(
        geometry,
        observer,
        standing(1.0, 2.0, observer_yaw),
        0.0,
        3.0,
        np.random.default_rng(0),
        bodies,
        settings=settings,
    )
    assert len(images) == 3 and (info.width, info.height) == (settings.width_px, settings.height_px) == (
        320,
        240,
    )
    model = PinholeModel.scaled(observer, settings)
    assert info.k[0] == pytest.approx(model.fx) and info.k[2] == pytest.approx(model.cx)
    mount = transform_points(mount_transform(observer.camera.mount), np.zeros((1, 3)))[0]
    c, s = math.cos(observer_yaw), math.sin(observer_yaw)
    camera = np.array([1.0 + c * mount[0] - s * mount[1], 2.0 + s * mount[0] + c * mount[1], mount[2]])
    frame = decoded_frames(images)[0].astype(int)
    r, g, b = frame[:, :, 0], frame[:, :, 1], frame[:, :, 2]
    tag_mid_z = red.tag.base_z_m + red.tag.height_m / 2
    for (tx, ty), mask in (
        ((3.0, 2.5), (r > 90) & (r > 2.5 * g) & (r > 2.5 * b)),
        ((3.5, 1.2), (b > 90) & (b > 2.0 * r) & (b > 1.5 * g)),
    ):
        # The tag's centre in the camera's frame (x forward, y left).
        forward = c * (tx - camera[0]) + s * (ty - camera[1])
        left = -s * (tx - camera[0]) + c * (ty - camera[1])
        expected_u = model.cx - model.fx * left / forward
        expected_v = model.cy - model.fy * (tag_mid_z - camera[2]) / forward
        rows, cols = np.nonzero(mask)
        if not -5 < expected_u < model.width + 5:
            assert rows.size == 0  # out of view
            continue
        assert rows.size >= 6
        assert np.mean(cols) == pytest.approx(expected_u, abs=1.5)
        assert np.mean(rows) == pytest.approx(expected_v, abs=1.5)


def test_camera_frames_have_texture() -> None:
    rover = RoverConfig()
    geometry = WorldGeometry.from_world(room(width=6.0, depth=4.0))
    images, _ = simulate_camera(geometry, rover, standing(1.0, 1.0, 0.5), 0.0, 1.0, np.random.default_rng(0))
    grey = cv2.cvtColor(decoded_frames(images)[0], cv2.COLOR_RGB2GRAY)
    corners = cv2.goodFeaturesToTrack(grey, maxCorners=200, qualityLevel=0.01, minDistance=3)
    assert corners is not None and len(corners) > 30
