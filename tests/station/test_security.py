"""Credentials and access control on loopback: stations drive, members read, strangers get nothing."""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest
import zenoh
from station_samples import KeysSeen, free_port

from roverscan.errors import RoverscanError
from roverscan.station import keys, secure


@pytest.fixture(scope="module")
def team(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, int]:
    directory = tmp_path_factory.mktemp("keys") / "team"
    port = free_port()
    keys.init_keys(directory)
    keys.add_member(directory, "rover", "r1", ["rover1.local"], [f"tls/127.0.0.1:{port}"], [])
    keys.add_member(directory, "rover", "r2", [], [], [])
    keys.add_member(directory, "station", "laptop", ["192.168.1.20"], [], [])
    return directory, port


def _wait_for(predicate, timeout: float = 3.0) -> bool:  # type: ignore[no-untyped-def]
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.02)
    return predicate()


def test_key_directory_layout_and_refusals(team: tuple[Path, int]) -> None:
    directory, _port = team
    for member in ("rovers/r1", "rovers/r2", "stations/laptop"):
        for name in ("cert.pem", "key.pem", "ca.pem", "zenoh.json5"):
            assert (directory / member / name).is_file()
        assert (directory / member / "key.pem").stat().st_mode & 0o077 == 0
    rover_config = json.loads((directory / "rovers/r1/zenoh.json5").read_text())
    acl = rover_config["access_control"]
    assert acl["default_permission"] == "deny"
    stations = next(s for s in acl["subjects"] if s["id"] == "stations")
    assert stations["cert_common_names"] == ["station-laptop"]
    assert "access_control" not in json.loads((directory / "stations/laptop/zenoh.json5").read_text())
    with pytest.raises(RoverscanError, match="already holds a key directory"):
        keys.init_keys(directory)
    with pytest.raises(RoverscanError, match="already has credentials"):
        keys.add_member(directory, "rover", "r1", [], [], [])
    with pytest.raises(RoverscanError, match="must look like"):
        keys.add_member(directory, "rover", "r3", [], ["tcp/0.0.0.0:7447"], [])
    with pytest.raises(RoverscanError, match="rover id"):
        keys.add_member(directory, "rover", "R 9", [], [], [])
    with pytest.raises(RoverscanError, match="no key directory"):
        keys.add_member(directory / "nowhere", "station", "x", [], [], [])


def _rover_listening_with_station_and_peer(
    rover: zenoh.Session, directory: Path, endpoint: list[str], sessions: list[zenoh.Session]
) -> tuple[KeysSeen, zenoh.Publisher, zenoh.Session, zenoh.Session]:
    """r1 subscribed to its commands and publishing odometry; the station and r2 connected to it."""
    commands = KeysSeen()
    rover.declare_subscriber("roverscan/r1/cmd/**", commands)
    odom = rover.declare_publisher("roverscan/r1/odom")
    station, other_rover = (
        secure.open_member_session(secure.load_member_config(directory / member, connect=endpoint))
        for member in ("stations/laptop", "rovers/r2")
    )
    sessions += [station, other_rover]
    return commands, odom, station, other_rover


def test_only_stations_drive_and_strangers_are_shut_out(team: tuple[Path, int], tmp_path: Path) -> None:
    directory, port = team
    endpoint = [f"tls/127.0.0.1:{port}"]
    rover = secure.open_member_session(secure.load_member_config(directory / "rovers/r1"))
    sessions = [rover]
    try:
        commands, odom, station, other_rover = _rover_listening_with_station_and_peer(
            rover, directory, endpoint, sessions
        )
        # A stranger: TLS with the right CA file but no client certificate of its own.
        stranger_config = {
            "mode": "peer",
            "connect": {"endpoints": endpoint},
            "scouting": {"multicast": {"enabled": False}, "gossip": {"enabled": False}},
            "transport": {"link": {"tls": {"root_ca_certificate": str(directory / "ca/ca.pem")}}},
        }
        with pytest.raises(RoverscanError, match="no authenticated link"):
            secure.open_member_session(stranger_config, wait_s=1.0)
        stranger = zenoh.open(secure.zenoh_config_of(stranger_config))
        sessions.append(stranger)
        # Another team's credentials are refused too.
        foreign = tmp_path / "foreign"
        keys.init_keys(foreign)
        keys.add_member(foreign, "station", "laptop", [], [], [])
        with pytest.raises(RoverscanError, match="refused this station's certificate"):
            secure.open_member_session(
                secure.load_member_config(foreign / "stations/laptop", connect=endpoint), wait_s=1.0
            )

        station_seen, rover_seen, stranger_seen = KeysSeen(), KeysSeen(), KeysSeen()
        station.declare_subscriber("roverscan/r1/**", station_seen)
        other_rover.declare_subscriber("roverscan/r1/odom", rover_seen)
        stranger.declare_subscriber("roverscan/**", stranger_seen)
        time.sleep(0.3)  # declarations travel to the rover
        station.put("roverscan/r1/cmd/drive", b"from the station")
        other_rover.put("roverscan/r1/cmd/drive", b"from another rover")
        stranger.put("roverscan/r1/cmd/drive", b"from a stranger")
        for _ in range(5):
            odom.put(b"pose")
        assert _wait_for(lambda: len(commands.keys) >= 1 and len(rover_seen.keys) >= 5)
        time.sleep(0.3)
        assert commands.keys == ["roverscan/r1/cmd/drive"]  # only the station's command arrived
        assert rover_seen.keys.count("roverscan/r1/odom") == 5  # members read the streams
        assert station_seen.keys.count("roverscan/r1/odom") == 5
        assert "roverscan/r1/odom" not in stranger_seen.keys  # only its own put came back to it
        assert list(stranger.info.peers_zid()) == []
    finally:
        for session in sessions:
            session.close()


def test_bad_credentials_file_is_one_line(tmp_path: Path) -> None:
    with pytest.raises(RoverscanError, match="cannot read"):
        secure.load_member_config(tmp_path / "missing.json5")
    bad = tmp_path / "zenoh.json5"
    bad.write_text('{"mode": "peer"}')
    with pytest.raises(RoverscanError, match="no transport/link/tls"):
        secure.load_member_config(bad)


def test_password_team_only_stations_drive_and_strangers_are_shut_out(tmp_path: Path) -> None:
    directory = tmp_path / "team"
    port = free_port()
    endpoint = [f"tcp/127.0.0.1:{port}"]
    keys.init_keys(directory, auth="password")
    assert keys.team_auth(directory) == "password" and keys.default_rover_listen(directory) == [
        "tcp/0.0.0.0:7447"
    ]
    keys.add_member(directory, "rover", "r1", [], endpoint, [])
    keys.add_member(directory, "rover", "r2", [], [], [])
    keys.add_member(directory, "station", "laptop", [], [], [])
    with pytest.raises(RoverscanError, match="must look like 'tcp/"):
        keys.add_member(directory, "rover", "r3", [], ["tls/0.0.0.0:7447"], [])
    assert not (directory / "ca").exists()
    for name in ("zenoh.json5", "users.txt"):
        assert (directory / "rovers/r1" / name).stat().st_mode & 0o077 == 0
    users = (directory / "rovers/r1/users.txt").read_text().splitlines()
    assert sorted(u.split(":")[0] for u in users) == ["rover-r2", "station-laptop"]
    acl = json.loads((directory / "rovers/r1/zenoh.json5").read_text())["access_control"]
    assert next(s for s in acl["subjects"] if s["id"] == "stations")["usernames"] == ["station-laptop"]

    rover = secure.open_member_session(secure.load_member_config(directory / "rovers/r1"))
    sessions = [rover]
    try:
        commands, odom, station, other_rover = _rover_listening_with_station_and_peer(
            rover, directory, endpoint, sessions
        )
        strangers = []
        for usrpwd in ({}, {"user": "station-laptop", "password": "a guess"}):
            config: dict[str, object] = {
                "mode": "peer",
                "connect": {"endpoints": endpoint},
                "scouting": {"multicast": {"enabled": False}, "gossip": {"enabled": False}},
            }
            if usrpwd:
                config["transport"] = {"auth": {"usrpwd": usrpwd}}
            with pytest.raises(RoverscanError, match="certificate or password"):
                secure.open_member_session(config, wait_s=1.0)
            strangers.append(zenoh.open(secure.zenoh_config_of(config)))
        sessions += strangers

        station_seen, rover_seen = KeysSeen(), KeysSeen()
        stranger_seen = [KeysSeen() for _ in strangers]
        station.declare_subscriber("roverscan/r1/odom", station_seen)
        other_rover.declare_subscriber("roverscan/r1/odom", rover_seen)
        for stranger, seen in zip(strangers, stranger_seen, strict=True):
            stranger.declare_subscriber("roverscan/r1/odom", seen)
        time.sleep(0.3)
        station.put("roverscan/r1/cmd/drive", b"from the station")
        other_rover.put("roverscan/r1/cmd/drive", b"from another rover")
        for stranger in strangers:
            stranger.put("roverscan/r1/cmd/drive", b"from a stranger")
        for _ in range(5):
            odom.put(b"pose")
        assert _wait_for(lambda: len(commands.keys) >= 1 and len(station_seen.keys) >= 5)
        time.sleep(0.3)
        assert commands.keys == ["roverscan/r1/cmd/drive"]  # the station's only, not the other rover's
        assert len(station_seen.keys) == 5
        # The check is one-way (r1 knows r2, r2 cannot know r1): r2's own access list refuses r1's
        # streams. With certificates both sides know each other and rovers share streams.
        assert rover_seen.keys == []
        assert all(seen.keys == [] for seen in stranger_seen)
    finally:
        for session in sessions:
            session.close()
