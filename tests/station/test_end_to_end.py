"""End to end in simulation: ``roverscan sim`` runs two rovers; the station drives, watches and records
them exactly as it would real ones, and the recording is processed into a report.

Teleop is driven programmatically through ``Teleop.handle_key``; the live view is checked with a
Foxglove WebSocket client; ``roverscan record`` and ``roverscan process`` run as the commands.
"""

from __future__ import annotations

import json
import math
import shutil
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
from foxglove_probe import SUBPROTOCOL, advertised_topics
from station_samples import free_port

from roverscan.config.team import default_team
from roverscan.firmware.build import BUILD_DIR
from roverscan.session.reader import SessionReader
from roverscan.station.live import LiveView
from roverscan.station.teleop import Teleop
from roverscan.transport.session import client_settings, open_session

pytestmark = pytest.mark.skipif(
    not (BUILD_DIR / "roversim").exists() and shutil.which("avr-gcc") is None,
    reason="needs the simavr harness (make -C firmware sim)",
)

DRIVE_S = 7.0  # seconds each rover drives forward


def _roverscan(*args: str, **kwargs: object) -> subprocess.Popen[bytes]:
    return subprocess.Popen([sys.executable, "-m", "roverscan.cli", *args], **kwargs)  # type: ignore[call-overload]


def _wait_for(condition, timeout_s: float) -> None:  # type: ignore[no-untyped-def]
    deadline = time.monotonic() + timeout_s
    while not condition():
        assert time.monotonic() < deadline, "condition not reached in time"
        time.sleep(0.1)


def _drive_forward(teleop: Teleop, steps: int, seconds: float) -> tuple[float, float]:
    """Step the selected rover's target up, drive, stop; the mean odometry speed over the last half
    and the wall time from the first key to the stop (longer than ``seconds`` when this process is
    starved on a loaded machine, and the rover drives for all of it)."""
    started = time.monotonic()
    for _ in range(steps):
        assert teleop.handle_key("w") == "faster"
    time.sleep(seconds / 2)
    speeds = []
    for _ in range(10):
        time.sleep(seconds / 20)
        wheel_speeds = teleop.stats[teleop.selected].wheel_speeds
        assert wheel_speeds is not None
        speeds.append(wheel_speeds[0])
    assert teleop.handle_key(" ") == "stop"
    return sum(speeds) / len(speeds), time.monotonic() - started


def test_station_drives_watches_and_records_a_simulated_team(tmp_path: Path) -> None:
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    sim_log = (tmp_path / "sim.log").open("wb")
    sim = _roverscan(
        "sim",
        "--world",
        "corridor",
        "--rovers",
        "2",
        "--listen",
        endpoint,
        stdout=sim_log,
        stderr=subprocess.STDOUT,
    )
    station = None
    recorder = None
    view = None
    teleop = None
    try:
        time.sleep(0.5)
        station = open_session(client_settings(endpoint))
        teleop = Teleop(station, ["r1", "r2"])
        sender = threading.Thread(target=teleop.run_sender, daemon=True)
        sender.start()
        view = LiveView(station, default_team(2), port=0, map_period_s=1.0)
        started = time.monotonic()
        _wait_for(
            lambda: all(
                teleop.stats[r].alive
                and teleop.stats[r].counts.get("scan/horizontal", 0) >= 3
                and teleop.stats[r].health is not None
                for r in ("r1", "r2")
            ),
            60,
        )
        session_dir = tmp_path / "session"
        recorder = _roverscan(
            "record", "--out", str(session_dir), "--rovers", "r1,r2", "--mode", "client",
            "--connect", endpoint, "--quiet",
        )  # fmt: skip
        # The recorder starts a rover's MCAP at its first sample: both files there means it hears both
        # (a fixed wait was too short on a loaded machine, and r1's drive went unrecorded).
        _wait_for(lambda: all((session_dir / f"{r}.mcap").exists() for r in ("r1", "r2")), 60)
        time.sleep(2.0)  # both rovers standing and recorded: the SLAM has a start

        speed_r1, drove_r1 = _drive_forward(teleop, 4, DRIVE_S)  # r1 at 0.2 m/s
        assert teleop.handle_key("tab") == "next" and teleop.selected == "r2"
        speed_r2, drove_r2 = _drive_forward(teleop, 4, DRIVE_S)  # r2 at 0.2 m/s, r1 stands
        time.sleep(1.5)

        recorder.send_signal(signal.SIGINT)
        assert recorder.wait(30) == 0

        # Teleop saw the rovers: link, rates, odometry speeds, UWB between the two, health, watchdog.
        for rover_id in ("r1", "r2"):
            stats = teleop.stats[rover_id]
            assert stats.alive
            assert stats.counts["odom"] > 100 and stats.counts["scan/vertical"] > 20
            assert stats.health is not None and stats.health.part("station").level == 0
        assert "r2" in teleop.stats["r1"].uwb and 0.3 < teleop.stats["r1"].uwb["r2"] < 40
        # The view gets the odometry speeds (coarse: 40-count encoders; the distances below check them).
        assert speed_r1 > 0.05 and speed_r2 > 0.05

        # The live view served Foxglove every stream of both rovers and their live maps.
        assert view.maps_published >= 4

        # The online SLAM kept up: (almost) every horizontal scan the station heard went into a map.
        # (Scans wait in a queue for the next map period: on a loaded machine a backlog drains late.)
        def heard() -> int:
            return sum(teleop.stats[r].counts["scan/horizontal"] for r in ("r1", "r2"))

        _wait_for(lambda: view.scans_matched >= 0.9 * heard(), 20)
        assert view.map_seconds < 0.5 * (time.monotonic() - started)  # mapping CPU: a fraction of a core
        protocol, topics = advertised_topics(view.port)
        assert protocol == SUBPROTOCOL
        for rover_id in ("r1", "r2"):
            for name in ("scan/horizontal", "scan/vertical", "odom", "camera/image/compressed", "map"):
                assert f"/{rover_id}/{name}" in topics
            assert f"/{rover_id}/virtual_scan/minimum" in topics

        # The session holds both rovers; each drove, one after the other. (The distance is about
        # 0.2 m/s × the drive's wall time, which a starved test process stretches past DRIVE_S; on a
        # loaded machine the simulated firmware runs behind real time, so the rover covers less, or
        # more when its lag grew during the drive and the stop reached it late — r1 once drove
        # 1.72 m in a 7.0 s drive — so the lower bound only says that it drove and the upper one
        # allows half as much again.)
        reader = SessionReader(session_dir)
        assert sorted(reader.rover_ids) == ["r1", "r2"]  # in the order their first samples arrived
        for rover_id, drove_s in (("r1", drove_r1), ("r2", drove_r2)):
            odometry = reader.streams(rover_id).odometry
            moved = math.hypot(odometry[-1].x - odometry[0].x, odometry[-1].y - odometry[0].y)
            assert 0.1 < moved < 1.5 * 0.2 * drove_s, (rover_id, moved, drove_s)
        # r1 moved during its own drive only and then stood while r2 drove. Judged on r1's own stamps:
        # the simulated firmware runs behind real time (seconds behind on a loaded machine), so its
        # stamps cannot be compared with the test's clock. Its paced clock also runs fast while it
        # catches up a lag, so its drive can last longer on its own clock than on the test's (once
        # 8.6 s for a 7.05 s drive). Had r1 not stopped, it would have moved through r2's drive too:
        # the bound lies halfway into that, and r1's standing is checked on the samples after.
        r1_odometry = reader.streams("r1").odometry
        moving = [o.stamp for o in r1_odometry if abs(o.v) > 0]
        bound_s = drove_r1 + 0.5 * drove_r2
        assert moving and moving[-1] - moving[0] < bound_s, (moving[0], moving[-1], drove_r1, drove_r2)
        r1_after = [o for o in r1_odometry if o.stamp > moving[-1]]
        assert len(r1_after) > 10 and r1_after[-1].stamp - r1_after[0].stamp > 0.5 * DRIVE_S
        assert math.hypot(r1_after[-1].x - r1_after[0].x, r1_after[-1].y - r1_after[0].y) < 0.02

        out = tmp_path / "products"
        processed = subprocess.run(
            [
                sys.executable,
                "-m",
                "roverscan.cli",
                "process",
                str(session_dir),
                "--out",
                str(out),
                "--quiet",
            ],
            capture_output=True,
            text=True,
            timeout=300,  # ~13 s alone; over 120 s beside the running simulated team on a loaded machine
        )
        assert processed.returncode == 0, processed.stderr
        report = json.loads((out / "report.json").read_text())
        assert sorted(r["id"] for r in report["rovers"]) == ["r1", "r2"]
        for entry in report["rovers"]:
            assert entry["scans"] > 4 * (2 * DRIVE_S)  # 5.5 Hz for the whole recording
            assert 0.1 < entry["distance_m"] < 1.5 * 0.2 * max(drove_r1, drove_r2)
        dimensions = {d["name"]: d["measured_m"] for d in report["dimensions"]}
        assert abs(dimensions["width"] - 2.5) < 0.1  # the corridor is 2.5 m wide
        assert abs(dimensions["height"] - 3.0) < 0.1  # and 3.0 m high
    finally:
        if recorder is not None and recorder.poll() is None:
            recorder.kill()
        if teleop is not None:
            teleop.quit.set()
            teleop.close()
        if view is not None:
            view.close()
        if station is not None:
            station.close()
        sim.send_signal(signal.SIGTERM)
        try:
            sim.wait(20)
        except subprocess.TimeoutExpired:
            sim.kill()
        sim_log.close()
