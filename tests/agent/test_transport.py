"""Key expressions, codecs and Zenoh sessions of the transport."""

from __future__ import annotations

import socket
import time

import numpy as np
import pytest

from roverscan.errors import RoverscanError
from roverscan.session import messages as m
from roverscan.session.records import LaserScan, UwbRange, WheelTicks
from roverscan.transport import codecs, keys
from roverscan.transport.qos import CAMERA, COMMAND, SENSOR, qos_of
from roverscan.transport.session import ZenohSettings, open_session, peer_settings, zenoh_config


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def test_stream_keys_mirror_session_topics() -> None:
    for stream in m.STREAM_TOPICS:
        key = keys.stream_key("r2", stream)
        info = keys.parse_key(key)
        assert info.session_topic == m.topic_name("r2", stream)
        assert info.msgtype == m.STREAM_TOPICS[stream].msgtype
        assert info.stream == stream
    assert keys.parse_key(keys.drive_key("r1")).msgtype == keys.ROS_TWIST_STAMPED
    assert keys.parse_key(keys.drive_key("r1")).session_topic is None


FOREIGN_KEYS = ["roverscan/R1/odom", "other/r1/odom", "roverscan/r1/nothing", "roverscan/r1"]


@pytest.mark.parametrize("key", FOREIGN_KEYS)
def test_foreign_keys_are_refused(key: str) -> None:
    with pytest.raises(RoverscanError, match="key"):
        keys.parse_key(key)


def test_rover_ids_with_wildcards_are_refused() -> None:
    with pytest.raises(RoverscanError, match="rover id"):
        keys.stream_key("*", "odom")


def test_wire_payload_is_the_session_encoding() -> None:
    scan = LaserScan(
        stamp=1.7e9 + 0.25,
        angles=np.array([0.0, 0.1, 0.2]),
        ranges=np.array([1.0, np.inf, 2.5]),
        intensities=np.array([47.0, 0.0, 40.0]),
        time_offsets=np.array([0.0, 0.0005, 0.001]),
    )
    ns = m.stamp_to_ns(scan.stamp)
    assert codecs.encode_scan(scan, "r1", "vertical") == m.encode_laser_scan(
        scan, ns, m.lidar_frame("r1", "vertical")
    )
    back = codecs.decode_scan(*codecs.encode_scan(scan, "r1", "vertical"))
    np.testing.assert_allclose(back.time_offsets, scan.time_offsets, atol=1e-7)
    ticks = WheelTicks(1.7e9, 12, -3, 5000)
    assert codecs.decode_stream("wheel_ticks", codecs.encode_ticks(ticks, "r1")) == ticks
    uwb = UwbRange(1.7e9, "r2", 0x0102, 3.5, -81.0, 0.5)
    assert codecs.decode_stream("uwb_range", codecs.encode_uwb(uwb, "r1")) == uwb


def test_garbage_payload_is_a_one_line_error() -> None:
    with pytest.raises(RoverscanError, match="not a valid"):
        codecs.decode_drive(b"\x00\x01garbage")


def test_drive_health_and_log_round_trip() -> None:
    command = codecs.DriveCommand(1.7e9 + 1.5, 0.2, -0.4, sequence=17)
    assert codecs.decode_drive(codecs.encode_drive(command, "r1")) == command
    report = codecs.HealthReport(
        1.7e9, "r1", [codecs.PartStatus("uno", codecs.WARN, "resynchronised", {"resyncs": "1"})]
    )
    assert codecs.decode_health(codecs.encode_health(report)) == report
    event = codecs.LogEvent(1.7e9, codecs.LOG_WARN, "lidar_horizontal", "gap of 1.2 s")
    assert codecs.decode_log(codecs.encode_log(event, "r1")) == ("r1", event)


def test_qos_by_key() -> None:
    assert qos_of("roverscan/r1/scan/vertical/timing") is SENSOR
    assert qos_of("roverscan/r1/camera/image/compressed") is CAMERA
    assert qos_of("roverscan/r1/cmd/drive") is COMMAND


def test_bad_endpoint_is_refused() -> None:
    with pytest.raises(ValueError, match="not a Zenoh endpoint"):
        ZenohSettings(listen=["192.168.1.2:7447"])


def test_config_has_no_multicast() -> None:
    config = zenoh_config(peer_settings(listen=["tcp/127.0.0.1:7447"]))
    assert config.get_json("scouting/multicast/enabled") == "false"
    assert config.get_json("scouting/gossip/enabled") == "false"
    assert "tcp/127.0.0.1:7447" in config.get_json("listen/endpoints")


def test_two_peers_on_explicit_endpoints_exchange_samples() -> None:
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    rover = open_session(peer_settings(listen=[endpoint]))
    station = open_session(peer_settings(connect=[endpoint]))
    try:
        received: list[bytes] = []
        station.declare_subscriber(keys.all_rovers_streams(), lambda s: received.append(s.payload.to_bytes()))
        key = keys.stream_key("r1", "wheel_ticks")
        publisher = SENSOR.publisher(rover, key)
        deadline = time.monotonic() + 5
        while not received and time.monotonic() < deadline:
            publisher.put(codecs.encode_ticks(WheelTicks(1.7e9, 1, 2, 3), "r1"))
            time.sleep(0.05)
        assert received and codecs.decode_stream("wheel_ticks", received[0]).right == 2
    finally:
        station.close()
        rover.close()


def test_listening_twice_on_one_port_is_a_one_line_error() -> None:
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    first = open_session(peer_settings(listen=[endpoint]))
    try:
        with pytest.raises(RoverscanError, match="cannot open a zenoh peer session") as caught:
            open_session(peer_settings(listen=[endpoint]))
    finally:
        first.close()
    message = str(caught.value)
    assert "Address already in use" in message
    assert ".rs:" not in message  # zenoh's Rust source locations are left out
