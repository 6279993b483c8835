"""Gamepad driving through the Linux joystick interface (``/dev/input/js*``), no extra library.

Each event of the kernel's joystick API (``linux/joystick.h``) is 8 bytes: time (u32, ms), value
(s16), type (u8: 1 button, 2 axis, | 0x80 for the initial state) and number (u8). Mapping, as
most pads (Xbox-style layout) report it:

* left stick up/down (axis 1, up negative) → forward speed target, proportional up to the limit;
* right stick left/right (axis 3), or the left stick's (axis 0) when the right one is centred →
  turn rate target;
* button 0 (A / cross) → stop at once (as Space); button 1 (B / circle) → targets to zero (``x``);
  button 5 (right shoulder) → next rover (Tab); button 7 (start) → stop all and quit (``q``).

A stick within 10 % of centre counts as centred. The targets still ramp (``DriveRamp``).
"""

from __future__ import annotations

import glob
import os
import select
import struct
from pathlib import Path

from roverscan.background import BackgroundLoop
from roverscan.errors import RoverscanError
from roverscan.station.teleop import Teleop

JS_EVENT = struct.Struct("<IhBB")
JS_BUTTON, JS_AXIS, JS_INIT = 0x01, 0x02, 0x80
AXIS_FULL = 32767.0
DEADZONE = 0.10
FORWARD_AXIS, TURN_AXIS, TURN_AXIS_LEFT = 1, 3, 0
BUTTON_KEYS = {0: " ", 1: "x", 5: "tab", 7: "q"}


def find_gamepad() -> Path | None:
    """The first joystick device present, or None."""
    devices = sorted(glob.glob("/dev/input/js*"))
    return Path(devices[0]) if devices else None


def _fraction(value: int) -> float:
    fraction = max(-1.0, min(1.0, value / AXIS_FULL))
    return 0.0 if abs(fraction) < DEADZONE else fraction


class GamepadReader:
    """Reads a joystick device in its own thread and drives ``teleop`` with it until ``stop()``."""

    def __init__(self, teleop: Teleop, device: Path) -> None:
        self.teleop = teleop
        self.device = Path(device)
        try:
            self._fd = os.open(self.device, os.O_RDONLY | os.O_NONBLOCK)
        except OSError as exc:
            raise RoverscanError(f"{self.device}: cannot open the gamepad: {exc.strerror or exc}") from None
        self._axes: dict[int, float] = {}
        self._buffer = b""
        self.events = 0
        self._loop = BackgroundLoop(self._run, join_timeout_s=1)

    def start(self) -> GamepadReader:
        """Start reading."""
        self._loop.start("gamepad")
        return self

    def handle_event(self, value: int, kind: int, number: int) -> None:
        """Apply one joystick event (initial-state events set the axes but press no button)."""
        self.events += 1
        if kind & JS_AXIS:
            self._axes[number] = _fraction(value)
            if number in (FORWARD_AXIS, TURN_AXIS, TURN_AXIS_LEFT):
                turn = self._axes.get(TURN_AXIS, 0.0) or self._axes.get(TURN_AXIS_LEFT, 0.0)
                self.teleop.set_targets(-self._axes.get(FORWARD_AXIS, 0.0), -turn)
        elif kind & JS_BUTTON and not kind & JS_INIT and value == 1 and number in BUTTON_KEYS:
            self.teleop.handle_key(BUTTON_KEYS[number])

    def _run(self) -> None:
        while not self._loop.stopping.is_set() and not self.teleop.quit.is_set():
            ready, _, _ = select.select([self._fd], [], [], 0.1)
            if not ready:
                continue
            try:
                chunk = os.read(self._fd, JS_EVENT.size * 32)
            except BlockingIOError:
                continue
            except OSError:
                self.teleop.handle_key(" ")  # unplugged: stop the rover rather than keep its last speed
                return
            if not chunk:  # nothing there (a FIFO with no writer yet reads as empty)
                self._loop.stopping.wait(0.05)
                continue
            self._buffer += chunk
            while len(self._buffer) >= JS_EVENT.size:
                _time, value, kind, number = JS_EVENT.unpack_from(self._buffer)
                self._buffer = self._buffer[JS_EVENT.size :]
                self.handle_event(value, kind, number)

    def stop(self) -> None:
        """Stop reading and close the device."""
        self._loop.stop()
        os.close(self._fd)
