"""Short synthetic sessions for the station tests: every stream at the devices' rates."""

from __future__ import annotations

import socket
import threading
import time
from pathlib import Path

import numpy as np
import zenoh

from roverscan.config.team import default_team
from roverscan.session.records import (
    CameraInfo,
    CompressedImage,
    LaserScan,
    Odometry,
    RoverStreams,
    UwbRange,
    WheelTicks,
)
from roverscan.session.writer import SessionWriter


def free_port() -> int:
    """A TCP port nobody listens on now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


class KeysSeen:
    """A subscriber callback keeping the key of every sample it receives (thread-safe)."""

    def __init__(self) -> None:
        self.keys: list[str] = []
        self.lock = threading.Lock()

    def __call__(self, sample: zenoh.Sample) -> None:
        with self.lock:
            self.keys.append(str(sample.key_expr))

    def count(self, key: str) -> int:
        """How many samples on ``key`` arrived so far."""
        with self.lock:
            return self.keys.count(key)


def wait_for_subscriber(session: zenoh.Session, key: str, timeout_s: float = 20.0) -> None:
    """Waits until a subscriber somewhere matches ``key`` as seen from ``session`` (the route is up)."""
    publisher = session.declare_publisher(key)
    try:
        deadline = time.monotonic() + timeout_s
        while not publisher.matching_status.matching:
            if time.monotonic() > deadline:
                raise AssertionError(f"no subscriber for {key} after {timeout_s:.0f} s")
            time.sleep(0.02)
    finally:
        publisher.undeclare()


def _scan(rng: np.random.Generator, stamp: float, samples: int = 360) -> LaserScan:
    angles = np.sort(rng.uniform(-np.pi, np.pi, samples))
    return LaserScan(
        stamp=stamp,
        angles=angles,
        ranges=rng.uniform(0.3, 8.0, samples),
        intensities=rng.integers(0, 48, samples).astype(np.float64),
        time_offsets=np.linspace(0.0, 0.18, samples),
    )


def rover_streams(rover_id: str, start: float, seconds: float, seed: int) -> RoverStreams:
    """``seconds`` of every stream a rover publishes, from ``start`` (UNIX seconds)."""
    rng = np.random.default_rng(seed)
    streams = RoverStreams(rover_id=rover_id)
    for t in start + np.arange(0.0, seconds, 1 / 5.5):
        streams.horizontal_scans.append(_scan(rng, float(t)))
        streams.vertical_scans.append(_scan(rng, float(t) + 0.07))
    for i, t in enumerate(start + np.arange(0.0, seconds, 0.04)):
        streams.wheel_ticks.append(WheelTicks(float(t), left=3 * i, right=3 * i, board_time_ms=40 * i))
        streams.odometry.append(Odometry(float(t), x=0.01 * i, y=0.0, yaw=0.0, v=0.25, w=0.0))
    streams.uwb_ranges = [
        UwbRange(float(t), peer_id="r9", peer_address=0x0009, range_m=3.0, rx_power_dbm=-80.0, quality=0.9)
        for t in start + np.arange(0.05, seconds, 0.1)
    ]
    streams.images = [
        CompressedImage(float(t), data=b"\xff\xd8" + rng.bytes(20_000) + b"\xff\xd9")
        for t in start + np.arange(0.03, seconds, 0.1)
    ]
    streams.camera_info = CameraInfo(
        start, width=640, height=480, k=(500.0, 0.0, 320.0, 0.0, 500.0, 240.0, 0.0, 0.0, 1.0), d=(0.0,) * 5
    )
    return streams


def write_sample_session(path: Path, rover_ids: list[str], seconds: float) -> Path:
    """A closed session of the default team's rovers, stamped from now."""
    start = time.time()
    configs = {c.id: c for c in default_team(len(rover_ids))}
    with SessionWriter(path, start_time=start, tool="station tests") as writer:
        for seed, rover_id in enumerate(rover_ids):
            writer.add_rover(configs[rover_id]).write_streams(rover_streams(rover_id, start, seconds, seed))
    return path
