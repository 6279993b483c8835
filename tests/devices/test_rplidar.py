"""The RPLidar emulator against the unmodified rplidar-roboticia library, and our driver's faults."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest
import rplidar

from roverscan.config.rover import RoverConfig
from roverscan.devices import rplidar_protocol as p
from roverscan.devices.rplidar_driver import NodeStream, RplidarDriver
from roverscan.devices.rplidar_emulator import RplidarEmulator
from roverscan.frames import horizontal_lidar_transform
from roverscan.rover_sim.lidar_feed import LiveLidar
from roverscan.session.records import LaserScan
from roverscan.sim.geometry import WorldGeometry
from roverscan.sim.world import load_world

ROVER = RoverConfig()
POSE = np.array([10.0, 1.2, 0.0])  # in the corridor, 1.2 m from the right-hand wall


@pytest.fixture(scope="module")
def geometry() -> WorldGeometry:
    return WorldGeometry.from_world(load_world("corridor"))


@pytest.fixture
def emulator(tmp_path: Path, geometry: WorldGeometry) -> RplidarEmulator:
    feed = LiveLidar(
        geometry,
        ROVER.horizontal_lidar.spec,
        horizontal_lidar_transform(ROVER),
        lambda t: np.tile(POSE, (len(t), 1)),
        np.random.default_rng(3),
        own_body=ROVER.body,
    )
    with RplidarEmulator(tmp_path / "lidar", feed.samples) as emulator:
        yield emulator


def test_unmodified_library_reads_info_health_and_scans(emulator: RplidarEmulator) -> None:
    lidar = rplidar.RPLidar(str(emulator.link))
    lidar._serial._update_dtr_state = lambda: None  # a pty has no DTR line
    try:
        info = lidar.get_info()
        assert info["model"] == 0x18 and info["firmware"] == (1, 29)
        assert lidar.get_health() == ("Good", 0)
        scans = []
        for scan in lidar.iter_scans():
            scans.append(scan)
            if len(scans) == 4:
                break
        lidar.stop()
        lidar.stop_motor()
    finally:
        lidar.disconnect()
    # 2000 samples/s at 5.5 Hz: ~360 samples a revolution, some without return.
    full = scans[1:]
    assert all(250 < len(s) < 400 for s in full)
    # The wall on the right (device angles are clockwise: 90° is to the right) is 1.2 m away,
    # less the lidar's forward offset; compare to the range measured straight to the right.
    right = [d for s in full for (_q, a, d) in s if 88 < a < 92]
    assert right and abs(np.median(right) / 1000.0 - 1.2) < 0.1
    # stop_motor sent PWM 0: the motor stops once the emulator's thread has read the command,
    # which may be after disconnect() returned.
    _wait(lambda: emulator.pwm == 0, 5.0)


def test_express_scan_capsules_parse(emulator: RplidarEmulator) -> None:
    lidar = rplidar.RPLidar(str(emulator.link))
    lidar._serial._update_dtr_state = lambda: None
    try:
        measures = []
        for measure in lidar.iter_measures(scan_type="express"):
            measures.append(measure)
            if len(measures) >= 400:
                break
        lidar.stop()
    finally:
        lidar.disconnect()
    angles = np.array([a for _n, _q, a, _d in measures])
    assert np.all((angles >= 0) & (angles < 360))
    assert emulator.counters.capsules_sent > 10


def test_descriptor_and_request_bytes_match_the_datasheet() -> None:
    assert p.descriptor(5, p.MODE_MULTIPLE, p.TYPE_SCAN) == bytes.fromhex("a55a05000040 81".replace(" ", ""))
    assert p.descriptor(20, p.MODE_SINGLE, p.TYPE_INFO) == bytes.fromhex("a55a1400000004")
    assert p.request(p.CMD_SET_MOTOR_PWM, (660).to_bytes(2, "little")) == bytes.fromhex(
        "a5f00294 02c1".replace(" ", "")
    )


def test_node_stream_resynchronises_and_counts_garbage() -> None:
    nodes = p.encode_nodes(
        np.array([64 * 10, 64 * 11, 64 * 12], np.uint16),
        np.array([4000, 4004, 4008], np.uint16),
        np.array([40, 40, 40], np.uint8),
        np.array([True, False, False]),
    )
    stream = NodeStream(115200)
    garbage = bytes([0x00, 0x00, 0x03])  # S = !S and no check bit: never a node
    samples = stream.feed(nodes[:5] + garbage + nodes[5:], arrival=100.0)
    assert list(samples.angle_q6) == [640, 704, 768]
    assert stream.garbage_bytes == len(garbage) and stream.resyncs == 1
    assert samples.time[-1] == pytest.approx(100.0) and samples.time[0] < samples.time[-1]


def test_random_garbage_never_crashes_the_node_stream() -> None:
    stream = NodeStream(115200)
    rng = np.random.default_rng(0)
    for _ in range(50):
        stream.feed(rng.integers(0, 256, 997, dtype=np.uint8).tobytes(), arrival=1.0)
    assert stream.garbage_bytes > 0


def test_driver_survives_unplug_and_garbage(emulator: RplidarEmulator) -> None:
    scans: list[tuple[LaserScan, bool]] = []
    events: list[str] = []
    driver = RplidarDriver(
        "lidar_horizontal",
        str(emulator.link),
        ROVER.horizontal_lidar.spec,
        lambda scan, gap: scans.append((scan, gap)),
        lambda _level, text: events.append(text),
    ).start()
    try:
        _wait(lambda: len(scans) >= 3, 15.0)
        emulator.inject(b"\x00\x00\x03\x00\x00")  # line noise in the middle of the node stream
        _wait(lambda: driver.counters.garbage_bytes > 0, 10.0)
        before = len(scans)
        emulator.unplug()
        time.sleep(0.6)
        emulator.start()
        replugged = time.monotonic()
        _wait(lambda: len(scans) > before, 10.0)
        # Scans resume within a few of the driver's 0.25 s retries and a revolution; 4 s leaves room
        # for a machine shared with other work (this file failed now and then at a load of ~10).
        assert time.monotonic() - replugged < 4.0
        assert scans[before][1] is True  # the first scan after the break is flagged as following a gap
        assert driver.counters.gaps == 1 and driver.counters.connects == 2
        assert any("gap" in e for e in events)
    finally:
        driver.stop()


def _wait(condition, timeout_s: float) -> None:  # type: ignore[no-untyped-def]
    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > deadline:
            raise AssertionError("condition not reached in time")
        time.sleep(0.02)
