"""Write and read throughput of the session format on a corridor-sized recording.

The recording matches the seed's corridor drive with our devices' rates: two RPLidar A1 at
5.5 Hz with ~364 samples per revolution (2000 samples/s), wheel ticks and odometry at 50 Hz,
UWB ranges at 10 Hz and 640x480 JPEG-sized frames at 10 Hz, for 165 s (≈ 900 + 900 scans).

    .venv/bin/python bench/session_io.py [--seconds 165] [--rovers 1] [--image-kb 30]
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from roverscan.config.rover import RoverConfig
from roverscan.session import SessionReader, SessionWriter
from roverscan.session.records import (
    CameraInfo,
    CompressedImage,
    LaserScan,
    Odometry,
    RoverStreams,
    UwbRange,
    WheelTicks,
)

START_TIME = 1_765_000_000.0
SCAN_RATE_HZ = 5.5
SAMPLE_RATE_HZ = 2000.0


def rplidar_scan(rng: np.random.Generator, stamp: float) -> LaserScan:
    """One revolution with RPLidar-like uneven sampling and ~10 % of samples without a return."""
    samples = int(SAMPLE_RATE_HZ / SCAN_RATE_HZ)
    spacing = 2 * np.pi / samples
    angles = np.arange(samples) * spacing + rng.uniform(-0.3, 0.3, samples) * spacing
    ranges = rng.uniform(0.2, 11.0, samples)
    ranges[rng.uniform(size=samples) < 0.1] = np.inf
    time_offsets = np.arange(samples) / SAMPLE_RATE_HZ
    return LaserScan(stamp, angles, ranges, rng.integers(0, 48, samples).astype(np.float64), time_offsets)


def corridor_streams(rover_id: str, seconds: float, image_kb: int, seed: int) -> RoverStreams:
    """Synthetic streams with the rates and sizes of a corridor survey."""
    rng = np.random.default_rng(seed)
    scan_times = START_TIME + np.arange(0.0, seconds, 1 / SCAN_RATE_HZ)
    odometry_times = START_TIME + np.arange(0.0, seconds, 0.02)
    ten_hz = START_TIME + np.arange(0.0, seconds, 0.1)
    return RoverStreams(
        rover_id=rover_id,
        horizontal_scans=[rplidar_scan(rng, float(t)) for t in scan_times],
        vertical_scans=[rplidar_scan(rng, float(t) + 0.05) for t in scan_times],
        wheel_ticks=[WheelTicks(float(t), i, i + 3, i * 20) for i, t in enumerate(odometry_times)],
        odometry=[
            Odometry(float(t), 0.005 * i, 0.0, 0.001 * i, 0.25, 0.0) for i, t in enumerate(odometry_times)
        ],
        uwb_ranges=[UwbRange(float(t), "r2", 0x0102, 5.0) for t in ten_hz],
        # JPEG data hardly compresses: random bytes, different in every frame, model it.
        images=[CompressedImage(float(t), rng.bytes(image_kb * 1024)) for t in ten_hz],
        camera_info=CameraInfo(START_TIME, 640, 480, (520.0, 0.0, 320.0, 0.0, 520.0, 240.0, 0.0, 0.0, 1.0)),
    )


def message_count(streams: RoverStreams) -> int:
    """MCAP messages the streams become (a scan is a LaserScan plus its ScanTiming)."""
    return (
        2 * (len(streams.horizontal_scans) + len(streams.vertical_scans))
        + len(streams.wheel_ticks)
        + len(streams.odometry)
        + len(streams.uwb_ranges)
        + len(streams.images)
        + (streams.camera_info is not None)
    )


def main() -> None:
    """Write a session, read it back, print throughput."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=165.0, help="length of the recording")
    parser.add_argument("--rovers", type=int, default=1)
    parser.add_argument("--image-kb", type=int, default=30, help="size of one camera frame")
    args = parser.parse_args()

    rovers = {
        f"r{i + 1}": corridor_streams(f"r{i + 1}", args.seconds, args.image_kb, i) for i in range(args.rovers)
    }
    messages = sum(message_count(s) for s in rovers.values())
    scans = sum(len(s.horizontal_scans) + len(s.vertical_scans) for s in rovers.values())
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "session"
        start = time.perf_counter()
        with SessionWriter(path, start_time=START_TIME, tool="bench/session_io.py") as writer:
            for rover_id, streams in rovers.items():
                writer.add_rover(RoverConfig(id=rover_id)).write_streams(streams)
        write_s = time.perf_counter() - start
        size_mb = sum(f.stat().st_size for f in path.iterdir()) / 1e6

        start = time.perf_counter()
        reader = SessionReader(path)
        read_back = {rover_id: reader.streams(rover_id) for rover_id in reader.rover_ids}
        read_s = time.perf_counter() - start
    assert sum(message_count(s) for s in read_back.values()) == messages

    print(
        f"session: {args.rovers} rover(s), {args.seconds:.0f} s, {scans} scans, {messages} messages, "
        f"{size_mb:.1f} MB"
    )
    print(f"write: {write_s:6.2f} s  {messages / write_s:9.0f} msg/s  {scans / write_s:7.0f} scans/s")
    print(f"read:  {read_s:6.2f} s  {messages / read_s:9.0f} msg/s  {scans / read_s:7.0f} scans/s")


if __name__ == "__main__":
    main()
