"""The live recorder: byte-exact sessions from Zenoh streams, refusals, and SIGKILL safety."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path

import pytest
import zenoh
from mcap.reader import make_reader
from station_samples import free_port, wait_for_subscriber, write_sample_session

from roverscan.config.team import default_team
from roverscan.errors import RoverscanError
from roverscan.session.reader import SessionReader
from roverscan.station.recorder import LiveRecorder, header_stamp_ns
from roverscan.station.replay import replay_session
from roverscan.transport import codecs
from roverscan.transport.session import open_session, peer_settings


def _wait_until(condition: Callable[[], bool], timeout_s: float = 20.0) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition() and time.monotonic() < deadline:
        time.sleep(0.02)


def _raw(path: Path) -> list[tuple[str, int, bytes]]:
    with path.open("rb") as file:
        return sorted(
            (channel.topic, message.log_time, bytes(message.data))
            for _s, channel, message in make_reader(file).iter_messages()
        )


@pytest.fixture(scope="module")
def source_session(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_sample_session(tmp_path_factory.mktemp("src") / "session", ["r1", "r2"], seconds=3.0)


def test_records_every_message_byte_for_byte(source_session: Path, tmp_path: Path) -> None:
    port = free_port()
    station = open_session(peer_settings(listen=[f"tcp/127.0.0.1:{port}"]))
    rovers = open_session(peer_settings(connect=[f"tcp/127.0.0.1:{port}"]))
    try:
        out = tmp_path / "recorded"
        recorder = LiveRecorder(station, out, default_team(2), rover_ids=["r1", "r2"], flush_interval_s=0.2)
        wait_for_subscriber(rovers, "roverscan/r1/odom")
        runner = threading.Thread(target=recorder.run)
        runner.start()
        sent = replay_session(rovers, source_session, speed=6.0)
        _wait_until(lambda: recorder.status.messages >= sent)
        recorder.stop()
        runner.join(10)
    finally:
        rovers.close()
        station.close()
    status = recorder.status
    assert status.messages == sent
    assert status.flushes >= 2
    reader = SessionReader(out)
    assert reader.rover_ids == ["r1", "r2"]
    for rover_id in ("r1", "r2"):
        assert _raw(out / f"{rover_id}.mcap") == _raw(source_session / f"{rover_id}.mcap")
        streams = reader.streams(rover_id)
        assert len(streams.horizontal_scans) == len(
            SessionReader(source_session).streams(rover_id).horizontal_scans
        )
    assert reader.end_time is not None


def test_refuses_existing_session_and_unknown_rovers(source_session: Path, tmp_path: Path) -> None:
    session = zenoh.open(zenoh.Config())
    try:
        with pytest.raises(RoverscanError, match="not empty"):
            LiveRecorder(session, source_session, default_team(2))
        with pytest.raises(RoverscanError, match="r7 not in the team"):
            LiveRecorder(session, tmp_path / "new", default_team(2), rover_ids=["r7"])
    finally:
        session.close()


def test_header_stamp_of_payloads() -> None:
    from roverscan.session import messages as m
    from roverscan.session.records import Odometry
    from roverscan.transport.codecs import encode_odometry

    payload = encode_odometry(Odometry(1_700_000_000.25, x=1.0, y=2.0, yaw=0.5, v=0.0, w=0.0), "r1")
    assert header_stamp_ns(payload) == m.stamp_to_ns(1_700_000_000.25)
    with pytest.raises(RoverscanError, match="too short"):
        header_stamp_ns(b"\x00\x01\x00\x00")


def test_sigkill_loses_at_most_the_last_second(source_session: Path, tmp_path: Path) -> None:
    port = free_port()
    out = tmp_path / "killed"
    env = {**os.environ, "COLUMNS": "120"}
    recorder = subprocess.Popen(
        [sys.executable, "-m", "roverscan.cli", "record", "--out", str(out),
         "--listen", f"tcp/127.0.0.1:{port}", "--quiet", "--flush", "0.5"],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
    )  # fmt: skip
    rovers = open_session(peer_settings(connect=[f"tcp/127.0.0.1:{port}"]))
    published: list[tuple[float, int]] = []  # wall clock of the put, log time
    stop = threading.Event()
    try:
        deadline = time.monotonic() + 20
        while not list(rovers.info.peers_zid()) and time.monotonic() < deadline:
            time.sleep(0.05)
        wait_for_subscriber(rovers, "roverscan/r1/odom")  # the recorder's subscription reaches us
        player = threading.Thread(
            target=replay_session,
            args=(rovers, source_session),
            kwargs={"stop": stop, "on_published": lambda _k, t: published.append((time.monotonic(), t))},
        )
        player.start()
        time.sleep(2.2)
        killed_at = time.monotonic()
        recorder.send_signal(signal.SIGKILL)
        recorder.wait(10)
        stop.set()
        player.join(10)
    finally:
        rovers.close()
        if recorder.poll() is None:
            recorder.kill()
    assert recorder.returncode == -signal.SIGKILL
    sent_before_kill = [t for wall, t in published if wall < killed_at]
    reader = SessionReader(out, allow_truncated=True)
    assert reader.warnings  # no end time, unfinished MCAPs
    last_recorded = 0
    for rover_id in reader.rover_ids:
        streams = reader.streams(rover_id)
        times = [s.stamp for s in streams.horizontal_scans + streams.odometry + streams.wheel_ticks]
        last_recorded = max(last_recorded, int(max(times) * 1e9))
    lost_s = (max(sent_before_kill) - last_recorded) / 1e9
    assert lost_s <= 1.0, f"{lost_s:.2f} s lost"


def test_a_sample_delivered_twice_is_written_once(tmp_path: Path) -> None:
    port = free_port()
    station = open_session(peer_settings(listen=[f"tcp/127.0.0.1:{port}"]))
    rover = open_session(peer_settings(connect=[f"tcp/127.0.0.1:{port}"]))
    session_dir = write_sample_session(tmp_path / "src", ["r1"], seconds=1.0)
    odometry = SessionReader(session_dir).streams("r1").odometry
    try:
        out = tmp_path / "recorded"
        recorder = LiveRecorder(station, out, default_team(1), flush_interval_s=0.2)
        wait_for_subscriber(rover, "roverscan/r1/odom")
        runner = threading.Thread(target=recorder.run)
        runner.start()
        for reading in [*odometry[:5], odometry[4], odometry[2], *odometry[5:10]]:  # a repeat, a late one
            rover.put("roverscan/r1/odom", codecs.encode_odometry(reading, "r1"))
        _wait_until(lambda: recorder.status.messages + sum(recorder.status.skipped.values()) >= 12)
        recorder.stop()
        runner.join(10)
    finally:
        rover.close()
        station.close()
    stamps = [o.stamp for o in SessionReader(out).streams("r1").odometry]
    assert stamps == [o.stamp for o in odometry[:10]]
    assert recorder.status.skipped == {"repeated or out-of-order stamp on r1/odom": 2}
