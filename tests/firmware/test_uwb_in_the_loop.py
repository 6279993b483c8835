"""Two real uwb_nano ELFs in one simavr harness, each with a DW1000 model, ranging over simulated air."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from roverscan.firmware.link import RoverlinkPort
from roverscan.firmware.sim import SimulatedBoard, read_trace
from roverscan.protocol import PROTOCOL_VERSION, roverlink

ANTENNA_DELAY = 16436  # the model's modules are calibrated to this


@pytest.fixture
def nano_pair(
    built_firmware: None, tmp_path: Path
) -> Iterator[tuple[SimulatedBoard, RoverlinkPort, RoverlinkPort]]:
    """Two simulated Nanos 4.2 m apart, with a roverlink port on each."""
    board = SimulatedBoard(
        "uwb", tmp_path / "nano", trace=tmp_path / "air.jsonl", distance_m=4.2, build=False
    )
    board.start()
    assert board.peer_link is not None
    first, second = RoverlinkPort(str(board.link)), RoverlinkPort(str(board.peer_link))
    try:
        yield board, first, second
    finally:
        first.close()
        second.close()
        board.stop()


def _configure(port: RoverlinkPort, own: int, peers: list[int], antenna_delay: int = ANTENNA_DELAY) -> int:
    port.wait_for("ROVER_HEARTBEAT", 3.0)
    port.mav.uwb_config_send(own, antenna_delay, peers + [0] * (6 - len(peers)), 5, 10, PROTOCOL_VERSION)
    return int(port.wait_for("ROVERLINK_ACK", 2.0).result)


def _ranges(port: RoverlinkPort, since_ms: int = 0) -> list[int]:
    return [m.range_mm for m in port.messages if m.get_type() == "UWB_RANGE" and m.time_boot_ms >= since_ms]


def _run(first: RoverlinkPort, second: RoverlinkPort, seconds: float) -> None:
    first.run_for(seconds / 2, second.poll)
    second.run_for(seconds / 2, first.poll)


def _run_until(
    first: RoverlinkPort, second: RoverlinkPort, done: Callable[[], bool], seconds: float, cap_s: float = 20.0
) -> None:
    """Run for ``seconds``, then on until ``done`` (at most ``cap_s``): on a loaded machine the
    simulated boards run behind real time, and a wall-clock span holds fewer exchanges."""
    _run(first, second, seconds)
    deadline = time.monotonic() + cap_s
    while not done() and time.monotonic() < deadline:
        _run(first, second, 0.5)


def test_two_nanos_range_within_10cm_of_the_simulated_distance(
    nano_pair: tuple[SimulatedBoard, RoverlinkPort, RoverlinkPort],
) -> None:
    board, first, second = nano_pair
    assert _configure(first, 1, [2, 7, 9]) == roverlink.ROVERLINK_RESULT_ACCEPTED  # a team of four
    assert _configure(second, 2, [1, 7, 9]) == roverlink.ROVERLINK_RESULT_ACCEPTED
    _run_until(first, second, lambda: min(len(_ranges(first)), len(_ranges(second))) >= 10, 2.0)
    for port, peer in ((first, 2), (second, 1)):
        reports = [m for m in port.messages if m.get_type() == "UWB_RANGE"]
        assert len(reports) >= 10
        assert all(m.peer_address == peer for m in reports)
        assert all(abs(m.range_mm - 4200) <= 100 for m in reports)
        assert all(m.quality == 100 and -12000 < m.rx_power_cdbm < -6000 for m in reports)
    # about 10 Hz per peer, exchanges numbered; the two absent team members make the pair lose a few
    # exchanges (a poll to a silent peer keeps its sender deaf for the reply timeout), never most
    sequences = [m.sequence for m in first.messages if m.get_type() == "UWB_RANGE"]
    attempted = sequences[-1] - sequences[0] + 1
    span_s = (first.latest["UWB_RANGE"].time_boot_ms - _first_time(first)) / 1000
    assert 8.0 <= (attempted - 1) / span_s <= 12.0
    assert len(sequences) >= 0.75 * attempted

    board.control("distance 1.35")
    moved_ms = first.latest["UWB_RANGE"].time_boot_ms + 300
    _run_until(first, second, lambda: len(_ranges(first, moved_ms) + _ranges(second, moved_ms)) >= 10, 1.5)
    after = _ranges(first, moved_ms) + _ranges(second, moved_ms)
    assert len(after) >= 10 and all(abs(r - 1350) <= 100 for r in after)
    heartbeat = first.latest["ROVER_HEARTBEAT"]
    assert heartbeat.board_kind == roverlink.ROVERLINK_BOARD_UWB_NANO
    assert heartbeat.status_flags & roverlink.ROVERLINK_STATUS_RANGING_ACTIVE
    assert heartbeat.fault_flags & roverlink.ROVERLINK_FAULT_UWB_DEVICE_ID == 0
    board.stop()
    assert board.trace is not None
    air = read_trace(board.trace)
    assert not any(r["late"] for r in air if r["event"] == "tx")  # every delayed reply made its slot
    assert {r["type"] for r in air} == {0, 1, 2, 3}  # poll, response, final, report


def _first_time(port: RoverlinkPort) -> int:
    return int(next(m.time_boot_ms for m in port.messages if m.get_type() == "UWB_RANGE"))


def test_antenna_delay_from_the_configuration_is_applied(
    nano_pair: tuple[SimulatedBoard, RoverlinkPort, RoverlinkPort],
) -> None:
    _, first, second = nano_pair
    # 100 ticks too little on both ends: every stamp interval keeps 2 x 100 ticks of cable delay
    _configure(first, 1, [2], ANTENNA_DELAY - 100)
    _configure(second, 2, [1], ANTENNA_DELAY - 100)
    _run_until(first, second, lambda: len(_ranges(first) + _ranges(second)) >= 6, 1.2)
    ranges = _ranges(first) + _ranges(second)
    assert len(ranges) >= 6
    bias_mm = statistics.mean(ranges) - 4200
    assert abs(bias_mm - 2 * 100 * 4.6918) < 20  # ~0.94 m long, as an uncalibrated module reads


def test_bad_configurations_are_refused(
    nano_pair: tuple[SimulatedBoard, RoverlinkPort, RoverlinkPort],
) -> None:
    _, first, _ = nano_pair
    assert _configure(first, 1, [1]) == roverlink.ROVERLINK_RESULT_REJECTED_VALUE  # itself as a peer
    assert _configure(first, 1, []) == roverlink.ROVERLINK_RESULT_REJECTED_VALUE  # no team
    first.mav.uwb_config_send(1, ANTENNA_DELAY, [2, 0, 0, 0, 0, 0], 5, 10, PROTOCOL_VERSION + 1)
    assert first.wait_for("ROVERLINK_ACK", 2.0).result == roverlink.ROVERLINK_RESULT_REJECTED_VERSION
    heartbeat = first.wait_for("ROVER_HEARTBEAT", 3.0)  # the first one sent after the refusal
    assert heartbeat.fault_flags & roverlink.ROVERLINK_FAULT_PROTOCOL_MISMATCH
    assert not heartbeat.status_flags & roverlink.ROVERLINK_STATUS_CONFIGURED
