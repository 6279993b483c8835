"""An RPLidar A1 on a pseudo-terminal: the Slamtec serial protocol answered from a sample source.

Any RPLidar client (the unmodified ``rplidar-roboticia`` library, Slamtec's ``ultra_simple``,
``rplidar_ros``) can open the link path as if it were the USB serial port of a real A1. The
emulator answers GET_INFO, GET_HEALTH, GET_SAMPLERATE, SCAN, FORCE_SCAN, EXPRESS_SCAN (legacy
capsules), STOP, RESET (with the boot banner) and SET_MOTOR_PWM with the descriptors and payloads
of the protocol, and streams 5-byte nodes (or 84-byte capsules) paced in real time at the sample
source's rate. Bytes that do not form a request are counted and skipped, as the device does.

Motor control: a real A1 stops its motor while DTR is asserted. A pseudo-terminal has no modem
lines (``TIOCMSET`` fails with ENOTTY), so here the motor follows SET_MOTOR_PWM (0 = stopped), which
every client also sends when it starts and stops the motor; ``set_dtr`` drives the same state for
a harness that forwards DTR. Scanning only yields samples while the motor turns.
"""

from __future__ import annotations

import contextlib
import errno
import os
import select
import struct
import threading
import time
import tty
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from roverscan.background import BackgroundLoop
from roverscan.devices import rplidar_protocol as p
from roverscan.devices.rplidar_samples import NativeScanSamples
from roverscan.errors import RoverscanError

SampleSource = Callable[[float, float], NativeScanSamples]  # (t0, t1) on time.monotonic → samples

PACE_S = 0.01  # how often the stream is topped up
A1_MODEL = 0x18
A1_FIRMWARE = (1, 29)
A1_HARDWARE = 7


@dataclass
class EmulatorCounters:
    """What the emulator has seen and sent (for tests and diagnostics)."""

    requests: int = 0
    garbage_bytes: int = 0
    nodes_sent: int = 0
    capsules_sent: int = 0
    bytes_dropped: int = 0  # the client did not read fast enough (a real UART overruns too)
    plugs: int = 0


class RplidarEmulator:
    """One emulated A1; ``start`` makes ``link`` appear, ``unplug``/``start`` simulate the USB cable."""

    def __init__(self, link: Path, source: SampleSource, serial_number: bytes = b"ROVERSCAN-EMU-01") -> None:
        self.link = Path(link)
        self.source = source
        self.serial_number = serial_number
        self.counters = EmulatorCounters()
        self.pwm = 660
        self.dtr_asserted = False
        self.scanning: str | None = None
        self._loop = BackgroundLoop(self._run)
        self._master = -1
        self._slave = -1
        self._inbox = bytearray()
        self._outbox = bytearray()
        self._lock = threading.Lock()
        self._sent_until = 0.0
        self._capsule_buffer: list[NativeScanSamples] = []

    # ------------------------------------------------------------------ life cycle

    def start(self) -> RplidarEmulator:
        """Creates the pty, points ``link`` at it and starts answering (the device is powered up)."""
        if self._loop.started:
            raise RoverscanError(f"the emulated lidar at {self.link} is already running")
        self._master, self._slave = os.openpty()
        tty.setraw(self._slave)
        os.set_blocking(self._master, False)
        slave_name = os.ttyname(self._slave)
        try:
            if self.link.is_symlink() or self.link.exists():
                self.link.unlink()
            self.link.symlink_to(slave_name)
        except OSError as exc:
            self._close_fds()
            raise RoverscanError(f"cannot create the lidar link {self.link}: {exc.strerror}") from None
        self.scanning = None
        self.pwm = 660
        self._inbox.clear()
        self._outbox.clear()
        self.counters.plugs += 1
        self._loop.start(f"rplidar-emulator {self.link.name}")
        return self

    def unplug(self) -> None:
        """Stops answering, closes the pty and removes ``link``: the client sees the device vanish."""
        self._loop.stop()
        self._close_fds()
        with contextlib.suppress(FileNotFoundError):
            self.link.unlink()

    close = unplug

    def __enter__(self) -> RplidarEmulator:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.unplug()

    def _close_fds(self) -> None:
        for fd in (self._master, self._slave):
            if fd >= 0:
                with contextlib.suppress(OSError):
                    os.close(fd)
        self._master = self._slave = -1

    def set_dtr(self, asserted: bool) -> None:
        """DTR as a real A1 sees it: asserted stops the motor."""
        self.dtr_asserted = asserted

    def inject(self, data: bytes) -> None:
        """Sends raw bytes to the client, between whatever else is being sent (line noise)."""
        with self._lock:
            self._outbox += data

    @property
    def motor_running(self) -> bool:
        """Whether the motor turns (PWM above 0 and DTR released)."""
        return self.pwm > 0 and not self.dtr_asserted

    # ------------------------------------------------------------------ the device

    def _run(self) -> None:
        while not self._loop.stopping.is_set():
            try:
                ready, _, _ = select.select([self._master], [], [], PACE_S)
                if ready:
                    self._inbox += os.read(self._master, 4096)
                    self._handle_requests()
            except OSError as exc:
                if exc.errno in (errno.EAGAIN, errno.EWOULDBLOCK):
                    continue
                if exc.errno == errno.EIO:  # no client has the port open
                    time.sleep(PACE_S)
                    continue
                raise
            self._stream()
            self._flush()

    def _flush(self) -> None:
        with self._lock:
            if not self._outbox:
                return
            try:
                written = os.write(self._master, bytes(self._outbox))
            except BlockingIOError:
                written = 0
            except OSError:
                written = 0
            del self._outbox[:written]
            if len(self._outbox) > 16384:  # the client is not reading: the UART overruns
                self.counters.bytes_dropped += len(self._outbox)
                self._outbox.clear()

    def _reply(self, data: bytes) -> None:
        with self._lock:
            self._outbox += data

    def _handle_requests(self) -> None:
        buffer = self._inbox
        while buffer:
            if buffer[0] != p.SYNC:
                skip = buffer.find(bytes([p.SYNC]))
                skip = len(buffer) if skip < 0 else skip
                self.counters.garbage_bytes += skip
                del buffer[:skip]
                continue
            if len(buffer) < 2:
                return
            command = buffer[1]
            payload = b""
            if command in p.COMMANDS_WITH_PAYLOAD:
                if len(buffer) < 3 or len(buffer) < 4 + buffer[2]:
                    return
                size = buffer[2]
                frame = bytes(buffer[: 3 + size])
                checksum = 0
                for byte in frame:
                    checksum ^= byte
                if checksum != buffer[3 + size]:
                    self.counters.garbage_bytes += 1
                    del buffer[:1]
                    continue
                payload = frame[3:]
                del buffer[: 4 + size]
            else:
                del buffer[:2]
            self.counters.requests += 1
            self._execute(command, payload)

    def _execute(self, command: int, payload: bytes) -> None:
        now = time.monotonic()
        if command == p.CMD_GET_INFO:
            info = p.info_payload(A1_MODEL, A1_FIRMWARE, A1_HARDWARE, self.serial_number)
            self._reply(p.descriptor(len(info), p.MODE_SINGLE, p.TYPE_INFO) + info)
        elif command == p.CMD_GET_HEALTH:
            health = p.health_payload(p.HEALTH_GOOD, 0)
            self._reply(p.descriptor(len(health), p.MODE_SINGLE, p.TYPE_HEALTH) + health)
        elif command == p.CMD_GET_SAMPLERATE:
            self._reply(p.descriptor(4, p.MODE_SINGLE, p.TYPE_SAMPLERATE) + struct.pack("<HH", 500, 250))
        elif command in (p.CMD_SCAN, p.CMD_FORCE_SCAN):
            self._reply(p.descriptor(p.NODE_BYTES, p.MODE_MULTIPLE, p.TYPE_SCAN))
            self.scanning, self._sent_until = "normal", now
        elif command == p.CMD_EXPRESS_SCAN:
            self._reply(p.descriptor(p.CAPSULE_BYTES, p.MODE_MULTIPLE, p.TYPE_EXPRESS))
            self.scanning, self._sent_until = "express", now
            self._capsule_buffer.clear()
        elif command == p.CMD_STOP:
            self.scanning = None
        elif command == p.CMD_RESET:
            self.scanning = None
            self.pwm = 660
            self._reply(p.BOOT_BANNER)
        elif command == p.CMD_SET_MOTOR_PWM and len(payload) == 2:
            self.pwm = struct.unpack("<H", payload)[0]

    def _stream(self) -> None:
        if self.scanning is None:
            return
        now = time.monotonic()
        if not self.motor_running:
            self._sent_until = now
            return
        if now - self._sent_until < PACE_S:
            return
        samples = self.source(self._sent_until, now)
        self._sent_until = now
        if len(samples) == 0:
            return
        if self.scanning == "normal":
            self._reply(
                p.encode_nodes(samples.angle_q6, samples.distance_q2, samples.quality, samples.start_flag)
            )
            self.counters.nodes_sent += len(samples)
            return
        self._capsule_buffer.append(samples)
        pending = _concatenate(self._capsule_buffer)
        whole = len(pending) // p.CAPSULE_SAMPLES * p.CAPSULE_SAMPLES
        out = bytearray()
        for k in range(0, whole, p.CAPSULE_SAMPLES):
            capsule = pending.select(slice(k, k + p.CAPSULE_SAMPLES))
            out += p.encode_capsule(
                int(capsule.angle_q6[0]),
                bool(capsule.start_flag.any()),
                (capsule.distance_q2 // 4).astype(np.uint16),
            )
            self.counters.capsules_sent += 1
        self._capsule_buffer = [pending.select(slice(whole, len(pending)))]
        self._reply(bytes(out))


def _concatenate(parts: list[NativeScanSamples]) -> NativeScanSamples:
    return NativeScanSamples(
        np.concatenate([s.time for s in parts]),
        np.concatenate([s.angle_q6 for s in parts]),
        np.concatenate([s.distance_q2 for s in parts]),
        np.concatenate([s.quality for s in parts]),
        np.concatenate([s.start_flag for s in parts]),
    )
