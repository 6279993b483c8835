"""One reader for every SLAM input: kinds told by content, ROS 1 and ROS 2 bags round trip with
exact stamps, CARMEN bad input counted, wrong files refused; the slam and bench slam commands."""

from __future__ import annotations

import gzip
import math
from pathlib import Path

import numpy as np
import pytest
from rosbags.rosbag1 import Writer as Ros1Writer
from rosbags.rosbag2 import Writer as Ros2Writer
from rosbags.typesys import Stores, get_typestore
from slam_synthetic import room_segments, static_pose, synthetic_scan
from typer.testing import CliRunner

from roverscan.cli import app
from roverscan.errors import RoverscanError
from roverscan.session.inputs import detect_kind, ns_text, open_slam_input

FIRST_NS = 1_700_000_000_123_456_789
PERIOD_NS = 100_000_000


def laser_message(typestore, ns: int, ranges: np.ndarray, ros1: bool):  # type: ignore[no-untyped-def]
    """A sensor_msgs/LaserScan with evenly spaced beams over a full turn."""
    time_cls = typestore.types["builtin_interfaces/msg/Time"]
    header_cls = typestore.types["std_msgs/msg/Header"]
    stamp = time_cls(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)
    header = (
        header_cls(seq=0, stamp=stamp, frame_id="laser")
        if ros1
        else header_cls(stamp=stamp, frame_id="laser")
    )
    return typestore.types["sensor_msgs/msg/LaserScan"](
        header=header,
        angle_min=-math.pi,
        angle_max=math.pi - 2 * math.pi / len(ranges),
        angle_increment=2 * math.pi / len(ranges),
        time_increment=0.1 / len(ranges),
        scan_time=0.1,
        range_min=0.1,
        range_max=12.0,
        ranges=ranges.astype(np.float32),
        intensities=np.zeros(len(ranges), dtype=np.float32),
    )


def room_ranges(count: int) -> list[np.ndarray]:
    return [
        synthetic_scan(room_segments(), static_pose(np.zeros(3)), float(k), samples=360).ranges
        for k in range(count)
    ]


def test_ros1_bag_scans_keep_their_exact_stamps_and_even_beams(tmp_path: Path) -> None:
    typestore = get_typestore(Stores.ROS1_NOETIC)
    path = tmp_path / "run.bag"
    with Ros1Writer(path) as writer:
        connection = writer.add_connection("/scan", "sensor_msgs/msg/LaserScan", typestore=typestore)
        for k, ranges in enumerate(room_ranges(5)):
            ns = FIRST_NS + k * PERIOD_NS
            data = typestore.serialize_ros1(
                laser_message(typestore, ns, ranges, ros1=True), "sensor_msgs/msg/LaserScan"
            )
            writer.write(connection, ns, data)
    assert detect_kind(path) == "ros1-bag"
    data = open_slam_input(path)
    assert len(data.scans) == 5
    assert data.stamp_texts[0] == "1700000000.123456789"
    np.testing.assert_allclose(np.diff(data.scans[0].angles), 2 * math.pi / 360, atol=1e-6)
    np.testing.assert_allclose(data.scans[0].time_offsets[-1], 0.1 * 359 / 360, atol=1e-6)


def test_ros2_bag_directory_is_read(tmp_path: Path) -> None:
    typestore = get_typestore(Stores.ROS2_HUMBLE)
    path = tmp_path / "run_ros2"
    with Ros2Writer(path, version=8) as writer:
        connection = writer.add_connection("/scan", "sensor_msgs/msg/LaserScan", typestore=typestore)
        for k, ranges in enumerate(room_ranges(4)):
            ns = FIRST_NS + k * PERIOD_NS
            data = typestore.serialize_cdr(
                laser_message(typestore, ns, ranges, ros1=False), "sensor_msgs/msg/LaserScan"
            )
            writer.write(connection, ns, data)
    assert detect_kind(path) == "ros2-bag"
    data = open_slam_input(path)
    assert [s for s in data.stamp_texts] == [ns_text(FIRST_NS + k * PERIOD_NS) for k in range(4)]


def carmen_line(stamp: str, ranges: list[str]) -> str:
    return f"FLASER {len(ranges)} {' '.join(ranges)} 0 0 0 0 0 0 {stamp} host {stamp}"


def write_carmen(path: Path, gz: bool = False) -> Path:
    """A CARMEN log with a NaN and a negative range, a scan out of order and a truncated line."""
    good = [
        f"{r:.3f}" for r in synthetic_scan(room_segments(), static_pose(np.zeros(3)), 0.0, samples=181).ranges
    ]
    good = [g if g != "inf" else "50.0" for g in good]
    bad_values = ["nan", "-1.0", *good[2:]]
    lines = [
        carmen_line("100.50", good),
        carmen_line("100.70", bad_values),
        carmen_line("100.60", good),  # out of order
        "FLASER 181 1.0 2.0",  # truncated
        carmen_line("100.90", good),
    ]
    text = "# a comment\n" + "\n".join(lines) + "\n"
    if gz:
        with gzip.open(path, "wt") as f:
            f.write(text)
    else:
        path.write_text(text)
    return path


@pytest.mark.parametrize("gz", [False, True])
def test_carmen_bad_input_is_counted_not_fatal(tmp_path: Path, gz: bool) -> None:
    path = write_carmen(tmp_path / ("a.log.gz" if gz else "a.log"), gz)
    assert detect_kind(path) == "carmen"
    data = open_slam_input(path)
    assert data.stamp_texts == ["100.50", "100.70", "100.90"]
    assert data.skipped_out_of_order == 1
    assert data.repaired_ranges == 2
    assert data.undecodable == 1
    assert np.isinf(data.scans[1].ranges[:2]).all()
    assert len(data.warnings()) == 3


def test_files_of_the_wrong_kind_are_refused_in_one_line(tmp_path: Path) -> None:
    junk = tmp_path / "notes.txt"
    junk.write_text("hello world\nthis is not a log\n")
    with pytest.raises(RoverscanError, match="not a roverscan session, MCAP file"):
        detect_kind(junk)
    with pytest.raises(RoverscanError, match="does not exist"):
        detect_kind(tmp_path / "missing.log")
    with pytest.raises(RoverscanError, match="neither a session"):
        detect_kind(tmp_path)
    empty = tmp_path / "empty.log"
    empty.write_text("FLASER 3 1 2\n")
    with pytest.raises(RoverscanError, match="no readable FLASER"):
        open_slam_input(empty)


def test_slam_command_writes_one_tum_line_per_scan_and_the_map(tmp_path: Path) -> None:
    log = write_carmen(tmp_path / "a.log")
    out = tmp_path / "traj.tum"
    result = CliRunner().invoke(
        app, ["slam", str(log), "--out", str(out), "--map", str(tmp_path / "map.yaml")]
    )
    assert result.exit_code == 0, result.output
    rows = [line.split() for line in out.read_text().splitlines()]
    assert [r[0] for r in rows] == ["100.50", "100.70", "100.90"]
    assert all(len(r) == 8 for r in rows)
    quaternion = np.array([[float(v) for v in r[4:]] for r in rows])
    np.testing.assert_allclose(np.linalg.norm(quaternion, axis=1), 1.0, atol=1e-8)
    assert (tmp_path / "map.pgm").exists() and "resolution" in (tmp_path / "map.yaml").read_text()
    assert "skipped 1 scan" in result.output


def test_slam_command_on_a_wrong_file_fails_with_one_line(tmp_path: Path) -> None:
    junk = tmp_path / "x.bin"
    junk.write_bytes(b"\x00\x01garbage")
    result = CliRunner().invoke(app, ["slam", str(junk), "--out", str(tmp_path / "t.tum")])
    assert result.exit_code != 0
    assert "Traceback" not in result.output


def test_bench_slam_reports_relative_pose_errors(tmp_path: Path) -> None:
    log = write_carmen(tmp_path / "a.log")
    result = CliRunner().invoke(app, ["bench", "slam", str(log), "--no-memory"])
    assert result.exit_code == 0, result.output
    assert "SLAM consecutive" in result.output and "scans/s" in result.output
    # The throughput is a second run's, the process's first one (loading the kernels) beside it.
    assert "the process's first run" in result.output
