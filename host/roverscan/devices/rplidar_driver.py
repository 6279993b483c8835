"""The agent's RPLidar A1 driver: ``rplidar-roboticia`` for the command protocol, our own node reader.

The library does the handshake (GET_INFO, GET_HEALTH, the motor, SCAN and its descriptor check).
Its node loop is not used: it busy-waits on ``inWaiting()`` with no time-out (a silent or unplugged
device hangs it for ever), ends at the first malformed node, and gives no arrival times. Instead
the driver reads the node stream itself:

* every byte is time-stamped on arrival (the read's wall-clock time, minus one byte time, 10 bits
  at the baud rate, per byte still behind it), and each node takes the time of its last byte;
* a malformed node (S = !S, check bit clear, angle ≥ 360°) is garbage: one byte is skipped and the
  reader resynchronises on the next well-formed node; skipped bytes are counted, never fatal;
* a revolution ends at the next start flag and becomes a LaserScan (``rplidar_samples``);
* no byte for ``silence_s``, or any serial error (the cable pulled), closes the port; the driver
  reopens it every ``retry_s`` and starts over, and the first scan after a break is flagged as
  following a gap.
"""

from __future__ import annotations

import contextlib
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import rplidar
import serial

from roverscan.background import BackgroundLoop
from roverscan.config.rover import LidarSpec
from roverscan.devices import rplidar_protocol as p
from roverscan.devices.rplidar_samples import NativeScanSamples, revolution_to_laser_scan
from roverscan.session.records import LaserScan

ScanHandler = Callable[[LaserScan, bool], None]  # (scan, follows_a_gap)
EventHandler = Callable[[int, str], None]  # (rcl_interfaces/Log level, text)


@dataclass
class LidarCounters:
    """What the driver has done since the agent started."""

    state: str = "connecting"
    scans: int = 0
    samples: int = 0
    garbage_bytes: int = 0
    resyncs: int = 0
    connects: int = 0
    gaps: int = 0
    last_scan_time: float = 0.0
    last_gap_s: float = 0.0
    info: dict[str, str] = field(default_factory=dict)


class NodeStream:
    """Turns received bytes into well-formed nodes with arrival times, resynchronising on garbage."""

    def __init__(self, baud: int) -> None:
        self.byte_time_s = 10.0 / baud
        self._bytes = np.empty(0, dtype=np.uint8)
        self._times = np.empty(0, dtype=np.float64)
        self._last_arrival = -np.inf
        self.garbage_bytes = 0
        self.resyncs = 0

    def feed(self, data: bytes, arrival: float) -> NativeScanSamples:
        """The complete nodes after adding ``data``, received at ``arrival`` (seconds)."""
        n = len(data)
        times = arrival - self.byte_time_s * np.arange(n - 1, -1, -1, dtype=np.float64)
        # Bytes that waited in the port (a late read) would be back-dated before the previous ones:
        # arrival times never go backwards.
        np.maximum(times, self._last_arrival, out=times)
        self._last_arrival = arrival
        buffer = np.concatenate([self._bytes, np.frombuffer(data, dtype=np.uint8)])
        stamps = np.concatenate([self._times, times])
        rows: list[np.ndarray] = []
        row_times: list[np.ndarray] = []
        start = 0
        in_garbage = False
        while len(buffer) - start >= p.NODE_BYTES:
            count = (len(buffer) - start) // p.NODE_BYTES
            block = buffer[start : start + count * p.NODE_BYTES].reshape(count, p.NODE_BYTES)
            node_angles = (block[:, 1].astype(np.uint16) >> 1) | (block[:, 2].astype(np.uint16) << 7)
            good = p.node_is_valid(block) & (node_angles < 360 * 64)
            bad = np.flatnonzero(~good)
            whole = count if bad.size == 0 else int(bad[0])
            if whole:
                rows.append(block[:whole])
                row_times.append(
                    stamps[start + p.NODE_BYTES - 1 : start + whole * p.NODE_BYTES : p.NODE_BYTES]
                )
                start += whole * p.NODE_BYTES
                in_garbage = False
            if bad.size:
                if not in_garbage:
                    self.resyncs += 1
                    in_garbage = True
                self.garbage_bytes += 1
                start += 1
        self._bytes = buffer[start:]
        self._times = stamps[start:]
        if not rows:
            return _empty()
        raw = np.concatenate(rows)
        angle_q6, distance_q2, quality, start_flag = p.decode_nodes(raw)
        return NativeScanSamples(np.concatenate(row_times), angle_q6, distance_q2, quality, start_flag)


def _empty() -> NativeScanSamples:
    return NativeScanSamples(
        np.empty(0), np.empty(0, np.uint16), np.empty(0, np.uint16), np.empty(0, np.uint8), np.empty(0, bool)
    )


class RplidarDriver:
    """One A1 on a serial port, read in its own thread; calls ``on_scan`` for every revolution."""

    def __init__(
        self,
        name: str,
        port: str,
        spec: LidarSpec,
        on_scan: ScanHandler,
        on_event: EventHandler,
        clock: Callable[[], float] = time.time,
        silence_s: float = 1.0,
        retry_s: float = 0.25,
        gap_s: float = 0.5,
    ) -> None:
        self.name = name
        self.port = port
        self.spec = spec
        self.on_scan = on_scan
        self.on_event = on_event
        self.clock = clock
        self.silence_s = silence_s
        self.retry_s = retry_s
        self.gap_s = gap_s
        self.counters = LidarCounters()
        self._loop = BackgroundLoop(self._run, join_timeout_s=3)
        self._lidar: rplidar.RPLidar | None = None

    def start(self) -> RplidarDriver:
        """Starts the reading thread (it connects, and reconnects, by itself)."""
        self._loop.start(f"lidar {self.name}")
        return self

    def stop(self) -> None:
        """Stops scanning and the motor, closes the port, ends the thread."""
        self._loop.stop()
        self.counters.state = "stopped"

    def _run(self) -> None:
        broken = False
        while not self._loop.stopping.is_set():
            try:
                self._connect()
                broken = self._read_scans(broken)
            except (rplidar.RPLidarException, serial.SerialException, OSError, ValueError, TypeError) as exc:
                if self.counters.state == "scanning":
                    self.on_event(30, f"{self.name}: link lost ({exc}); reconnecting")
                broken = broken or self.counters.state == "scanning"
                self.counters.state = "lost" if self.counters.connects else "connecting"
            finally:
                self._close()
            self._loop.stopping.wait(self.retry_s)

    def _connect(self) -> None:
        lidar = rplidar.RPLidar(self.port, baudrate=self.spec.baud, timeout=0.2)
        self._lidar = lidar
        lidar.clean_input()
        info = lidar.get_info()
        if not isinstance(info, dict):
            raise rplidar.RPLidarException(f"no device information: {info}")
        health = lidar.get_health()
        if not isinstance(health, tuple):
            raise rplidar.RPLidarException(f"no health report: {health}")
        self.counters.info = {
            "model": str(info["model"]),
            "firmware": "{}.{}".format(*info["firmware"]),
            "hardware": str(info["hardware"]),
            "serial": str(info["serialnumber"]),
            "health": f"{health[0]} ({health[1]})",
        }
        try:
            lidar.start_motor()
        except OSError:  # a pseudo-terminal has no DTR line; the PWM command still goes out
            lidar._serial._update_dtr_state = lambda: None
            lidar.start_motor()
        lidar.start("normal")
        self.counters.connects += 1
        self.counters.state = "scanning"
        self.on_event(
            20, f"{self.name}: scanning ({self.counters.info['model']}, fw {self.counters.info['firmware']})"
        )

    def _read_scans(self, broken: bool) -> bool:
        assert self._lidar is not None
        port = self._lidar._serial
        nodes = NodeStream(self.spec.baud)
        pending: list[NativeScanSamples] = []
        last_byte = self.clock()
        garbage_before, resyncs_before = self.counters.garbage_bytes, self.counters.resyncs
        while not self._loop.stopping.is_set():
            data = port.read(max(port.in_waiting, p.NODE_BYTES))
            now = self.clock()
            if not data:
                if now - last_byte > self.silence_s:
                    raise rplidar.RPLidarException(f"no data for {self.silence_s:.1f} s")
                continue
            last_byte = now
            samples = nodes.feed(data, now)
            self.counters.garbage_bytes = garbage_before + nodes.garbage_bytes
            self.counters.resyncs = resyncs_before + nodes.resyncs
            if len(samples) == 0:
                continue
            self.counters.samples += len(samples)
            starts = np.flatnonzero(samples.start_flag)
            if starts.size == 0:
                pending.append(samples)
                continue
            cut = 0
            for s in starts:
                pending.append(samples.select(slice(cut, int(s))))
                revolution = _concat(pending)
                pending = []
                cut = int(s)
                if len(revolution) and revolution.start_flag[0]:
                    broken = self._emit(revolution, broken)
            pending.append(samples.select(slice(cut, len(samples))))
        return broken

    def _emit(self, revolution: NativeScanSamples, broken: bool) -> bool:
        scan = revolution_to_laser_scan(revolution, self.spec.range_min_m, self.spec.range_max_m)
        previous = self.counters.last_scan_time
        gap = bool(previous) and (broken or scan.stamp - previous > self.gap_s)
        if gap:
            self.counters.gaps += 1
            self.counters.last_gap_s = scan.stamp - previous
            self.on_event(30, f"{self.name}: gap of {scan.stamp - previous:.2f} s in the scans")
        self.counters.scans += 1
        self.counters.last_scan_time = scan.stamp
        self.on_scan(scan, gap)
        return False

    def _close(self) -> None:
        lidar, self._lidar = self._lidar, None
        if lidar is None:
            return
        with contextlib.suppress(Exception):
            if self.counters.state == "scanning" and self._loop.stopping.is_set():
                lidar.stop()
                lidar.stop_motor()
        with contextlib.suppress(Exception):
            lidar.disconnect()


def _concat(parts: list[NativeScanSamples]) -> NativeScanSamples:
    parts = [s for s in parts if len(s)]
    if not parts:
        return _empty()
    return NativeScanSamples(
        np.concatenate([s.time for s in parts]),
        np.concatenate([s.angle_q6 for s in parts]),
        np.concatenate([s.distance_q2 for s in parts]),
        np.concatenate([s.quality for s in parts]),
        np.concatenate([s.start_flag for s in parts]),
    )
