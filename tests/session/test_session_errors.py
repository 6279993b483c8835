"""Bad sessions and misuse give one-line RoverscanErrors naming the file and what is wrong;
truncated files are refused unless allowed, and then their complete part is read."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest
import tomli_w
from mcap.reader import make_reader
from mcap.writer import Writer
from session_samples import START_TIME, sample_streams, uneven_scan, write_session

from roverscan.config.rover import RoverConfig
from roverscan.errors import RoverscanError
from roverscan.session import SessionReader, SessionWriter, read_rover_mcap
from roverscan.session.messages import schema_text, session_typestore
from roverscan.session.records import RoverStreams, WheelTicks

REPO = Path(__file__).resolve().parents[2]


def error_of(call: object, *args: object, **kwargs: object) -> str:
    """The message of the RoverscanError a call raises, checked to be one line."""
    assert callable(call)
    with pytest.raises(RoverscanError) as info:
        call(*args, **kwargs)
    message = str(info.value)
    assert "\n" not in message
    return message


@pytest.fixture(scope="module")
def long_session(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, RoverStreams]:
    """A session whose MCAP spans several 1 MB chunks, so a cut leaves a readable prefix."""
    streams = sample_streams("r1", seconds=24.0, seed=11)
    path = write_session(tmp_path_factory.mktemp("long") / "survey", {"r1": streams})
    with (path / "r1.mcap").open("rb") as file:
        summary = make_reader(file).get_summary()
    assert summary is not None and len(summary.chunk_indexes) >= 4
    return path, streams


def copy_session(source: Path, target: Path, cut_mcap_to: float | None = None) -> Path:
    """A copy of a session, optionally with r1.mcap cut to a fraction of its length."""
    target.mkdir()
    for child in source.iterdir():
        data = child.read_bytes()
        if child.name == "r1.mcap" and cut_mcap_to is not None:
            data = data[: int(len(data) * cut_mcap_to)]
        (target / child.name).write_bytes(data)
    return target


# ----------------------------------------------------------------------------- writer


def test_refuses_to_overwrite_a_non_empty_directory(tmp_path: Path) -> None:
    path = write_session(tmp_path / "s", {"r9": sample_streams("r9", seconds=0.5)})
    message = error_of(SessionWriter, path, start_time=START_TIME, tool="tests")
    assert str(path) in message and "refusing to overwrite" in message
    assert SessionReader(path).rover_ids == ["r9"]  # untouched

    (tmp_path / "notes.txt").write_text("keep me")
    assert "not a directory" in error_of(SessionWriter, tmp_path / "notes.txt", start_time=0.0, tool="t")

    with SessionWriter(path, force=True, start_time=START_TIME, tool="tests") as writer:
        writer.add_rover(RoverConfig(id="r1"))
    assert not (path / "r9.mcap").exists()
    assert SessionReader(path).rover_ids == ["r1"]

    blocked = tmp_path / "notes.txt" / "session"
    assert "cannot create the session directory" in error_of(SessionWriter, blocked, start_time=0.0, tool="t")

    (tmp_path / "empty").mkdir()
    SessionWriter(tmp_path / "empty", start_time=START_TIME, tool="tests").close()
    assert SessionReader(tmp_path / "empty").rover_ids == []


def test_writer_misuse_is_refused(tmp_path: Path) -> None:
    writer = SessionWriter(tmp_path / "s", start_time=START_TIME, tool="tests")
    recorder = writer.add_rover(RoverConfig(id="r1"))
    assert "already in the session" in error_of(writer.add_rover, RoverConfig(id="r1"))
    scan = uneven_scan(np.random.default_rng(0), START_TIME)
    assert "scan kind" in error_of(recorder.write_scan, "diagonal", scan)
    assert "outside" in error_of(recorder.write_ticks, WheelTicks(START_TIME, left=2**31, right=0))
    assert "non-negative" in error_of(recorder.write_ticks, WheelTicks(-1.0, left=0, right=0))
    wrong = RoverStreams(rover_id="r2")
    assert "r2" in error_of(recorder.write_streams, wrong)
    assert "before start_time" in error_of(writer.close, end_time=START_TIME - 1)
    writer.close()
    assert "closed" in error_of(recorder.write_scan, "horizontal", scan)
    assert "closed" in error_of(writer.add_rover, RoverConfig(id="r3"))


def test_session_toml_is_written_at_start(tmp_path: Path) -> None:
    """A recording still running (or killed) is identifiable: session.toml lists its rovers."""
    writer = SessionWriter(tmp_path / "s", start_time=START_TIME, tool="tests")
    writer.add_rover(RoverConfig(id="r1"))
    text = (tmp_path / "s" / "session.toml").read_text()
    assert 'mcap = "r1.mcap"' in text and "end_time" not in text
    writer.close()
    assert "end_time" in (tmp_path / "s" / "session.toml").read_text()


# ----------------------------------------------------------------------------- session.toml


def rewrite_manifest(path: Path, change: dict[str, object]) -> None:
    import tomllib

    manifest = path / "session.toml"
    data = tomllib.loads(manifest.read_text())
    for dotted, value in change.items():
        *parents, last = dotted.split(".")
        node: object = data
        for key in parents:
            node = node[int(key)] if isinstance(node, list) else node[key]  # type: ignore[index]
        if value is None:
            del node[last]  # type: ignore[attr-defined]
        else:
            node[last] = value  # type: ignore[index]
    manifest.write_text(tomli_w.dumps(data))


@pytest.mark.parametrize(
    ("change", "expected"),
    [
        (
            {"rovers.0.config.drive.track_m": -0.1},
            "rovers.0.config.drive.track_m: Input should be greater than 0",
        ),
        ({"start_time": None}, "start_time: Field required"),
        ({"rovers.0.config.lidar_count": 3}, "rovers.0.config.lidar_count: Extra inputs are not permitted"),
        ({"rovers.0.mcap": "../r1.mcap"}, "rovers.0.mcap: must be a file name ending in .mcap"),
        ({"rovers.0.id": "r7"}, "rovers.0: id 'r7' differs from config.id 'r1'"),
        ({"format_version": 99}, "format_version: 99 is newer than this roverscan reads (1)"),
        ({"format": "something-else"}, "format: expected 'roverscan-session'"),
    ],
)
def test_session_toml_errors_name_the_field(
    recorded_session: tuple[Path, dict[str, RoverStreams]],
    tmp_path: Path,
    change: dict[str, object],
    expected: str,
) -> None:
    path = copy_session(recorded_session[0], tmp_path / "s")
    rewrite_manifest(path, change)
    message = error_of(SessionReader, path)
    assert message.startswith(f"{path / 'session.toml'}: ")
    assert expected in message


def test_not_a_session(tmp_path: Path) -> None:
    assert "no such session directory" in error_of(SessionReader, tmp_path / "nowhere")
    (tmp_path / "file.mcap").write_bytes(b"x")
    assert "not a session directory" in error_of(SessionReader, tmp_path / "file.mcap")
    (tmp_path / "plain").mkdir()
    assert "not a roverscan session (no session.toml)" in error_of(SessionReader, tmp_path / "plain")
    (tmp_path / "plain" / "session.toml").write_text("format = [unclosed")
    assert "session.toml: not valid TOML" in error_of(SessionReader, tmp_path / "plain")


# ----------------------------------------------------------------------------- MCAP files


def test_missing_mcap_is_named(
    recorded_session: tuple[Path, dict[str, RoverStreams]], tmp_path: Path
) -> None:
    path = copy_session(recorded_session[0], tmp_path / "s")
    (path / "r2.mcap").unlink()
    message = error_of(SessionReader, path)
    assert message.startswith(f"{path / 'r2.mcap'}: MCAP file of rover 'r2' is missing")
    assert "rovers[1].mcap" in message


@pytest.mark.parametrize(
    ("content", "expected"),
    [
        (b"", "not an MCAP file"),
        (b"PK\x03\x04 this is a zip file, not a recording" * 10, "not an MCAP file"),
        (b"\x89MCAP0\r\n" + bytes(range(256)) * 40, "truncated MCAP (no complete message"),
    ],
)
def test_garbage_mcap(
    recorded_session: tuple[Path, dict[str, RoverStreams]], tmp_path: Path, content: bytes, expected: str
) -> None:
    path = copy_session(recorded_session[0], tmp_path / "s")
    (path / "r1.mcap").write_bytes(content)
    message = error_of(SessionReader, path)
    assert message.startswith(f"{path / 'r1.mcap'}: ")
    assert expected in message


def test_cut_mcap_is_refused_then_read_up_to_the_cut(
    long_session: tuple[Path, RoverStreams], tmp_path: Path
) -> None:
    source, sent = long_session
    path = copy_session(source, tmp_path / "s", cut_mcap_to=0.6)
    message = error_of(SessionReader, path)
    match = re.search(r"r1\.mcap: truncated MCAP \(readable up to t=([0-9.]+) s", message)
    assert match, message
    assert "allow truncated" in message

    reader = SessionReader(path, allow_truncated=True)
    got = reader.streams("r1")
    assert any("truncated MCAP" in w for w in reader.warnings)
    # The complete chunks come back whole, each stream a prefix of what was written.
    assert 0 < len(got.horizontal_scans) < len(sent.horizontal_scans)
    assert 0 < len(got.wheel_ticks) < len(sent.wheel_ticks)
    assert got.wheel_ticks == sent.wheel_ticks[: len(got.wheel_ticks)]
    assert got.images == sent.images[: len(got.images)]
    for got_scan, sent_scan in zip(got.horizontal_scans, sent.horizontal_scans, strict=False):
        assert got_scan.stamp == sent_scan.stamp
        np.testing.assert_array_equal(got_scan.angles, sent_scan.angles.astype(np.float32))
    last = max(
        got.horizontal_scans[-1].stamp,
        got.vertical_scans[-1].stamp,
        got.wheel_ticks[-1].stamp,
        got.images[-1].stamp,
    )
    assert float(match.group(1)) == pytest.approx(last - START_TIME, abs=1e-3)


def test_slam_input_of_a_cut_session_says_it_is_cut(
    long_session: tuple[Path, RoverStreams], tmp_path: Path
) -> None:
    """``roverscan slam`` reads a cut recording as far as it goes, and warns that it was cut."""
    from roverscan.session.inputs import open_slam_input

    source, _ = long_session
    data = open_slam_input(copy_session(source, tmp_path / "s", cut_mcap_to=0.6))
    assert data.scans
    assert any("r1.mcap: truncated MCAP (readable up to t=" in w for w in data.warnings())


def test_damaged_chunk_in_the_middle(long_session: tuple[Path, RoverStreams], tmp_path: Path) -> None:
    path = copy_session(long_session[0], tmp_path / "s")
    data = bytearray((path / "r1.mcap").read_bytes())
    middle = len(data) // 2
    data[middle : middle + 64] = bytes(64)
    (path / "r1.mcap").write_bytes(bytes(data))
    reader = SessionReader(path)  # both ends are intact: found when the streams are decoded
    message = error_of(reader.streams, "r1")
    assert message.startswith(f"{path / 'r1.mcap'}: damaged MCAP (readable up to t=")
    assert len(SessionReader(path, allow_truncated=True).streams("r1").horizontal_scans) > 0


KILLED_WRITER = textwrap.dedent(
    """
    import sys
    from pathlib import Path
    import numpy as np
    sys.path.insert(0, sys.argv[2])
    from session_samples import START_TIME, uneven_scan
    from roverscan.config.rover import RoverConfig
    from roverscan.session import SessionWriter

    rng = np.random.default_rng(0)
    writer = SessionWriter(Path(sys.argv[1]), start_time=START_TIME, tool="killed")
    recorder = writer.add_rover(RoverConfig(id="r1"))
    i = 0
    while True:
        recorder.write_scan("horizontal", uneven_scan(rng, START_TIME + i / 5.5))
        i += 1
        if i == 600:
            print("written", flush=True)
    """
)


def test_killed_writer_leaves_a_readable_prefix(tmp_path: Path) -> None:
    path = tmp_path / "s"
    process = subprocess.Popen(
        [sys.executable, "-c", KILLED_WRITER, str(path), str(Path(__file__).parent)],
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert process.stdout is not None
        assert process.stdout.readline().strip() == "written"
    finally:
        os.kill(process.pid, signal.SIGKILL)
        process.wait(timeout=30)
    message = error_of(SessionReader, path)
    assert "r1.mcap: truncated MCAP (readable up to t=" in message
    reader = SessionReader(path, allow_truncated=True)
    assert reader.rover_ids == ["r1"] and reader.manifest.tool == "killed"
    assert any("did not finish" in w for w in reader.warnings)
    scans = reader.streams("r1").horizontal_scans
    assert len(scans) >= 300  # 600 scans of ~12 kB were written; only the open chunk is lost
    assert [s.stamp for s in scans] == [START_TIME + i / 5.5 for i in range(len(scans))]


# ----------------------------------------------------------------------------- other robots' files


def foreign_mcap(path: Path, *, with_laser_scan_type: str = "sensor_msgs/msg/LaserScan") -> None:
    """An MCAP as another ROS 2 robot records it: LaserScans only, no ScanTiming companion."""
    typestore = session_typestore()
    types = typestore.types
    scan = types["sensor_msgs/msg/LaserScan"](
        header=types["std_msgs/msg/Header"](
            stamp=types["builtin_interfaces/msg/Time"](sec=100, nanosec=500_000_000), frame_id="laser"
        ),
        angle_min=-1.5,
        angle_max=1.5,
        angle_increment=0.75,
        time_increment=0.001,
        scan_time=0.1,
        range_min=0.1,
        range_max=30.0,
        ranges=np.array([1.0, 2.0, np.inf, 4.0, 5.0], dtype=np.float32),
        intensities=np.array([], dtype=np.float32),
    )
    with path.open("wb") as file:
        writer = Writer(file)
        writer.start(profile="ros2", library="another robot")
        schema = writer.register_schema(
            with_laser_scan_type, "ros2msg", schema_text("sensor_msgs/msg/LaserScan").encode()
        )
        channel = writer.register_channel("/r1/scan/horizontal", "cdr", schema)
        other = writer.register_channel("/tf_static", "cdr", schema)
        data = bytes(typestore.serialize_cdr(scan, "sensor_msgs/msg/LaserScan"))
        writer.add_message(channel, 100_500_000_000, data, 100_500_000_000)
        writer.add_message(other, 100_500_000_000, data, 100_500_000_000)
        writer.finish()


def test_laser_scan_without_timing_is_evenly_spaced(tmp_path: Path) -> None:
    foreign_mcap(tmp_path / "other.mcap")
    streams, warnings = read_rover_mcap(tmp_path / "other.mcap", "r1")
    assert warnings == []
    (scan,) = streams.horizontal_scans
    assert scan.stamp == 100.5
    np.testing.assert_allclose(scan.angles, [-1.5, -0.75, 0.0, 0.75, 1.5])
    np.testing.assert_allclose(scan.time_offsets, [0.0, 0.001, 0.002, 0.003, 0.004], rtol=1e-6)
    np.testing.assert_array_equal(scan.intensities, np.zeros(5))
    assert (scan.range_min, scan.range_max) == (0.1, 30.0)
    assert list(scan.valid) == [True, True, False, True, True]


def test_undecodable_message_is_named(tmp_path: Path) -> None:
    with (tmp_path / "bad.mcap").open("wb") as file:
        writer = Writer(file)
        writer.start(profile="ros2", library="tests")
        schema = writer.register_schema("roverscan_msgs/msg/WheelTicks", "ros2msg", b"")
        channel = writer.register_channel("/r1/wheel_ticks", "cdr", schema)
        writer.add_message(channel, 2_500_000_000, b"\x00\x01\x00\x00\x05", 2_500_000_000)
        writer.finish()
    message = error_of(read_rover_mcap, tmp_path / "bad.mcap", "r1")
    assert message == (
        f"{tmp_path / 'bad.mcap'}: /r1/wheel_ticks: message at t=2.500 s is not a valid "
        "roverscan_msgs/msg/WheelTicks (SerdeError)"
    )


def test_topic_with_the_wrong_type_is_named(tmp_path: Path) -> None:
    foreign_mcap(tmp_path / "other.mcap", with_laser_scan_type="sensor_msgs/msg/PointCloud2")
    message = error_of(read_rover_mcap, tmp_path / "other.mcap", "r1")
    assert (
        "/r1/scan/horizontal: type is 'sensor_msgs/msg/PointCloud2', expected 'sensor_msgs/msg/LaserScan'"
        in (message)
    )


# ----------------------------------------------------------------------------- message definitions


def test_shipped_message_definitions_match_the_protocol_sources() -> None:
    sources = sorted((REPO / "protocol" / "msg").glob("*.msg"))
    shipped = sorted((REPO / "host" / "roverscan" / "session" / "msg").glob("*.msg"))
    assert (
        [p.name for p in sources]
        == [p.name for p in shipped]
        == [
            "ScanTiming.msg",
            "UwbRange.msg",
            "WheelTicks.msg",
        ]
    )
    for source, copy in zip(sources, shipped, strict=True):
        assert source.read_bytes() == copy.read_bytes(), f"{copy} differs from {source}"
