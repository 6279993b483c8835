"""The real agent on credentials from ``roverscan keys``: only the station drives it, strangers see nothing.

A simulated rover (drive firmware in simavr, emulated lidars and Nano) runs ``roverscan agent`` with
``zenoh_config`` in its agent.toml pointing at ``keys/rovers/r1``; it listens on TLS on loopback.
The station connects with its own credentials and drives through ``Teleop``; a peer without a
client certificate and another rover of the team try to drive it too.
"""

from __future__ import annotations

import json
import shutil
import subprocess
import threading
import time
import tomllib
from pathlib import Path

import pytest
import tomli_w
import zenoh
from station_samples import KeysSeen, free_port

from roverscan.config.team import default_team
from roverscan.errors import RoverscanError
from roverscan.firmware.build import BUILD_DIR
from roverscan.rover_sim.team import SimulatedTeam, start_agent, write_agent_files
from roverscan.sim.world import load_world
from roverscan.station import keys, secure
from roverscan.station.teleop import Teleop
from roverscan.transport import codecs
from roverscan.transport import keys as topics
from roverscan.transport.session import ZenohSettings

pytestmark = pytest.mark.skipif(
    not (BUILD_DIR / "roversim").exists() and shutil.which("avr-gcc") is None,
    reason="needs the simavr harness (make -C firmware sim)",
)


def _pwm_lines(trace: Path, since: float, clock) -> list[tuple[int, int]]:  # type: ignore[no-untyped-def]
    lines = []
    for text in trace.read_text().splitlines():
        if '"left_pwm"' not in text:
            continue
        try:
            line = json.loads(text)
        except json.JSONDecodeError:
            continue
        if clock(line["t"]) >= since:
            lines.append((int(line["left_pwm"]), int(line["right_pwm"])))
    return lines


def _drive_attempts(session: zenoh.Session, seconds: float) -> None:
    """Someone who is not a station puts 0.3 m/s drive commands at 20 Hz."""
    end, sequence = time.monotonic() + seconds, 0
    while time.monotonic() < end:
        sequence += 1
        command = codecs.DriveCommand(time.time(), 0.3, 0.0, sequence)
        session.put(topics.drive_key("r1"), codecs.encode_drive(command, "r1"))
        time.sleep(0.05)


def test_agent_on_credentials_obeys_only_the_station(tmp_path: Path) -> None:
    key_dir = tmp_path / "keys"
    endpoint = f"tls/127.0.0.1:{free_port()}"
    keys.init_keys(key_dir)
    keys.add_member(key_dir, "rover", "r1", [], [endpoint], [])
    keys.add_member(key_dir, "rover", "r2", [], [], [])
    keys.add_member(key_dir, "station", "laptop", [], [], [])

    team = SimulatedTeam(
        load_world("corridor"), default_team(1), "tcp/127.0.0.1:1", directory=tmp_path / "sim",
        camera=False, agents=False,
    ).start()  # fmt: skip
    sessions: list[zenoh.Session] = []
    teleop = None
    agent = None
    try:
        rover = team.rovers[0]
        rover_file, agent_file = write_agent_files(rover, ZenohSettings())
        settings = tomllib.loads(agent_file.read_text())
        settings["zenoh_config"] = str(Path("..") / ".." / "keys" / "rovers" / "r1")  # relative to agent.toml
        agent_file.write_text(tomli_w.dumps(settings))
        agent = start_agent(rover_file, agent_file, rover.directory / "agent.log")

        station = secure.open_member_session(
            secure.load_member_config(key_dir / "stations/laptop", connect=[endpoint]), wait_s=20
        )
        sessions.append(station)
        teleop = Teleop(station, ["r1"])
        threading.Thread(target=teleop.run_sender, daemon=True).start()
        station_seen = KeysSeen()
        station.declare_subscriber("roverscan/r1/**", station_seen)

        # Strangers: no client certificate; the session opens but no link comes up, and saying so is
        # the station's job (one line), not silence.
        stranger_config = {
            "mode": "peer",
            "connect": {"endpoints": [endpoint]},
            "scouting": {"multicast": {"enabled": False}, "gossip": {"enabled": False}},
            "transport": {"link": {"tls": {"root_ca_certificate": str(key_dir / "ca/ca.pem")}}},
        }
        with pytest.raises(RoverscanError, match="no authenticated link"):
            secure.open_member_session(stranger_config, wait_s=1.0)
        stranger = zenoh.open(secure.zenoh_config_of(stranger_config))
        sessions.append(stranger)
        stranger_seen = KeysSeen()
        stranger.declare_subscriber("roverscan/**", stranger_seen)
        other_rover = secure.open_member_session(
            secure.load_member_config(key_dir / "rovers/r2", connect=[endpoint])
        )
        sessions.append(other_rover)
        other_seen = KeysSeen()
        # Members may subscribe to the streams by name (the rover's access list names them), not to r1/**.
        other_rover.declare_subscriber("roverscan/r1/odom", other_seen)

        deadline = time.monotonic() + 30
        while station_seen.count("roverscan/r1/scan/horizontal") < 3:
            assert time.monotonic() < deadline, "the agent's scans never reached the station"
            assert agent.poll() is None, (rover.directory / "agent.log").read_text()
            time.sleep(0.1)

        # The station stands still (zero commands at 20 Hz); a stranger and another rover ask for 0.3 m/s.
        attempts_from = time.monotonic()
        attackers = [threading.Thread(target=_drive_attempts, args=(s, 1.5)) for s in (stranger, other_rover)]
        for thread in attackers:
            thread.start()
        for thread in attackers:
            thread.join()
        time.sleep(0.3)
        during_attempts = _pwm_lines(rover.uno.trace, attempts_from, rover.uno_clock)  # type: ignore[arg-type]
        assert len(during_attempts) > 50 and set(during_attempts) == {(0, 0)}  # the wheels never moved

        # The station drives: w steps the target to 0.2 m/s.
        drive_from = time.monotonic()
        for _ in range(4):
            teleop.handle_key("w")
        time.sleep(1.5)
        teleop.handle_key(" ")
        time.sleep(0.3)
        driving = _pwm_lines(rover.uno.trace, drive_from, rover.uno_clock)  # type: ignore[arg-type]
        assert sum(1 for left, right in driving if left > 0 and right > 0) > 50

        # Streams: the station and the team's other rover read them, the stranger got nothing at all.
        assert station_seen.count("roverscan/r1/odom") > 50
        assert other_seen.count("roverscan/r1/odom") > 50
        assert not [k for k in stranger_seen.keys if not k.endswith("/cmd/drive")]
        assert list(stranger.info.peers_zid()) == []
    finally:
        if teleop is not None:
            teleop.quit.set()
            teleop.close()
        for session in sessions:
            session.close()
        if agent is not None and agent.poll() is None:
            agent.terminate()
            try:
                agent.wait(10)
            except subprocess.TimeoutExpired:
                agent.kill()
        team.stop()


def test_agent_file_names_missing_credentials(tmp_path: Path) -> None:
    from roverscan.agent.config import load_agent_config

    rover_file = tmp_path / "rover.toml"
    rover_file.write_text(tomli_w.dumps(default_team(1)[0].model_dump(mode="json")))
    agent_file = tmp_path / "agent.toml"
    agent_file.write_text('zenoh_config = "keys/rovers/r1"\n')
    with pytest.raises(RoverscanError, match="cannot read the Zenoh credentials file"):
        load_agent_config(rover_file, agent_file)
