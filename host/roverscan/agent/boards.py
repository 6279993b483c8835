"""The agent's serial links to the Arduinos (roverlink): handshake, health, reset detection, reconnect.

A link is *up* once a ROVER_HEARTBEAT of the expected board kind and protocol version has arrived,
and *lost* after ``timeout_s`` without one (3 missed heartbeats, ``protocol/README.md``) or on a
serial error (the cable pulled); the port is then reopened every ``retry_s``. A board reset shows as
its uptime going backwards; the link counts it and tells the agent, which resynchronises (the
wheel-tick baseline, the commands). Bytes that are not a valid frame are counted, never fatal.
"""

from __future__ import annotations

import contextlib
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import serial

from roverscan.background import BackgroundLoop
from roverscan.errors import RoverscanError
from roverscan.firmware.link import RoverlinkPort, describe_heartbeat
from roverscan.protocol import PROTOCOL_VERSION, roverlink

MessageHandler = Callable[[Any, float], None]  # (message, arrival time)
READ_WAIT_S = 0.05  # longest a read blocks, so stop() and the heartbeat time-out are seen promptly
WRITE_WAIT_S = 0.1
FRAME_WAIT_S = 0.003  # a 40-byte roverlink frame at 115200 baud; arrival stamps are this late at most
EventHandler = Callable[[int, str], None]


@dataclass
class BoardCounters:
    """The state of one board link."""

    state: str = "connecting"
    connects: int = 0
    resets: int = 0
    frames: int = 0
    bad_data: int = 0
    serial_errors: int = 0
    version_mismatch: bool = False
    last_heartbeat: float = 0.0
    uptime_ms: int = 0
    firmware: str = ""
    protocol: str = ""
    faults: str = ""


class BoardLink:
    """One Arduino on a serial port, polled in its own thread."""

    def __init__(
        self,
        name: str,
        port: str,
        board_kind: int,
        on_message: MessageHandler,
        on_event: EventHandler,
        on_reset: Callable[[], None] | None = None,
        timeout_s: float = 3.0,
        retry_s: float = 0.25,
    ) -> None:
        self.name = name
        self.port = port
        self.board_kind = board_kind
        self.on_message = on_message
        self.on_event = on_event
        self.on_reset = on_reset or (lambda: None)
        self.timeout_s = timeout_s
        self.retry_s = retry_s
        self.counters = BoardCounters()
        self._link: RoverlinkPort | None = None
        self._write_lock = threading.Lock()
        self._loop = BackgroundLoop(self._run)

    @property
    def up(self) -> bool:
        """Whether the board answers with the right protocol version."""
        return self.counters.state == "up"

    def start(self) -> BoardLink:
        """Starts the polling thread (it connects, and reconnects, by itself)."""
        self._loop.start(f"board {self.name}")
        return self

    def stop(self) -> None:
        """Ends the thread and closes the port."""
        self._loop.stop()
        self._close()
        self.counters.state = "stopped"

    def send(self, action: Callable[[RoverlinkPort], None]) -> bool:
        """Runs ``action`` on the open port (a command send); False when the link is not open."""
        with self._write_lock:
            link = self._link
            if link is None:
                return False
            try:
                action(link)
                return True
            except (serial.SerialException, OSError):
                self.counters.serial_errors += 1
                return False

    def _run(self) -> None:
        while not self._loop.stopping.is_set():
            try:
                self._open()
                self._poll_until_lost()
            except (RoverscanError, serial.SerialException, OSError) as exc:
                if self.counters.state == "up":
                    self.on_event(40, f"{self.name}: link lost ({exc}); reconnecting")
                self.counters.serial_errors += 1
            self.counters.state = "lost" if self.counters.connects else "connecting"
            self._close()
            self._loop.stopping.wait(self.retry_s)

    def _open(self) -> None:
        link = RoverlinkPort(self.port)
        # A board that stops reading must not block the sender (commands are sent from the Zenoh
        # callback): a write that cannot finish in WRITE_WAIT_S fails and is counted.
        link.serial.write_timeout = WRITE_WAIT_S
        with self._write_lock:
            self._link = link
        self.counters.connects += 1

    def _close(self) -> None:
        with self._write_lock:
            link, self._link = self._link, None
        if link is not None:
            with contextlib.suppress(Exception):
                link.close()

    def _poll_until_lost(self) -> None:
        assert self._link is not None
        link = self._link
        self._heartbeat_mono = time.monotonic()  # the time-out counts from the opening
        # Block in select() until a byte comes (at most READ_WAIT_S), let the rest of the frame land
        # (FRAME_WAIT_S), then take what is waiting: the thread wakes once per frame burst, not on a
        # polling period nor per byte.
        link.serial.timeout = READ_WAIT_S
        while not self._loop.stopping.is_set():
            data = link.serial.read(1)
            if data:
                time.sleep(FRAME_WAIT_S)
                data += link.serial.read(link.serial.in_waiting)
            now = time.time()
            if data:
                for message in link.mav.parse_buffer(data) or []:
                    self._handle(message, now)
            if time.monotonic() - self._heartbeat_mono > self.timeout_s:
                if self.counters.state == "up":
                    self.on_event(40, f"{self.name}: no heartbeat for {self.timeout_s:.1f} s")
                self.counters.state = "silent"
                raise RoverscanError(f"{self.port}: no heartbeat for {self.timeout_s:.1f} s")

    def _handle(self, message: Any, now: float) -> None:
        kind = message.get_type()
        if kind == "BAD_DATA":
            self.counters.bad_data += len(getattr(message, "data", b"")) or 1
            return
        self.counters.frames += 1
        if kind == "ROVER_HEARTBEAT":
            self._heartbeat(message, now)
        if self.up:
            self.on_message(message, now)

    def _heartbeat(self, heartbeat: Any, now: float) -> None:
        c = self.counters
        described = describe_heartbeat(heartbeat)
        c.firmware, c.protocol, c.faults = described["firmware"], described["protocol"], described["faults"]
        if heartbeat.board_kind != self.board_kind:
            c.state = "wrong board"
            return
        c.version_mismatch = heartbeat.protocol_version != PROTOCOL_VERSION
        if c.version_mismatch:
            if c.state != "version mismatch":
                self.on_event(
                    40,
                    f"{self.name}: board speaks protocol {heartbeat.protocol_version}, "
                    f"host {PROTOCOL_VERSION}; not driving it",
                )
            c.state = "version mismatch"
            return
        reset = c.state == "up" and heartbeat.uptime_ms < c.uptime_ms
        c.uptime_ms = int(heartbeat.uptime_ms)
        c.last_heartbeat = now
        self._heartbeat_mono = time.monotonic()
        if reset:
            c.resets += 1
            self.on_event(
                30, f"{self.name}: board restarted (uptime {heartbeat.uptime_ms} ms); resynchronising"
            )
            self.on_reset()
        elif c.state != "up":
            self.on_event(
                20, f"{self.name}: up (firmware {c.firmware}, protocol {heartbeat.protocol_version})"
            )
            self.on_reset()
        c.state = "up"


class BoardClock:
    """Maps a board's time since boot onto the host clock, for stamps that keep the board's spacing.

    Arrival times carry the serial link's jitter, and frames read together share one arrival time.
    The offset host − board is tracked as the lower envelope of ``arrival − board_time`` (the
    frames that came fastest), allowed to rise by at most ``drift`` seconds per second (the UNO's
    ceramic resonator is within 0.5 %); a stamp is ``board_time + offset``, never after the arrival.
    The board's microsecond counter wraps every 2³² µs (71.6 min) and is unwrapped; when board and
    host time between two frames disagree by more than ``RESTART_S`` (a restart), or on ``reset()``,
    the envelope starts again from the arrival.
    """

    WRAP_US = 2**32
    RESTART_S = 0.5  # board and host time disagreeing by more than this between frames: a restart

    def __init__(self, drift: float = 0.006) -> None:
        self.drift = drift
        self._board_us: int | None = None  # the last frame's counter
        self._board_s = 0.0  # unwrapped board time of the last frame
        self._arrival = 0.0
        self._offset = 0.0

    def reset(self) -> None:
        """Forgets the board (it restarted): the next frame starts the envelope again."""
        self._board_us = None

    def stamp(self, board_us: int, arrival: float) -> float:
        """The host time of a frame with board time ``board_us`` that arrived at ``arrival``."""
        step_s: float | None = None
        if self._board_us is not None:
            step_s = ((board_us - self._board_us) % self.WRAP_US) * 1e-6  # across a wrap too
            if abs(step_s - (arrival - self._arrival)) > self.RESTART_S:
                step_s = None  # the board restarted (or went silent across a restart)
        if step_s is None:
            self._board_s = board_us * 1e-6
            self._offset = arrival - self._board_s
        else:
            self._board_s += step_s
            self._offset = min(arrival - self._board_s, self._offset + self.drift * step_s)
        self._board_us, self._arrival = board_us, arrival
        return self._board_s + self._offset


UNO = roverlink.ROVERLINK_BOARD_DRIVE_UNO
NANO = roverlink.ROVERLINK_BOARD_UWB_NANO
