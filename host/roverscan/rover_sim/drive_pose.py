"""Where a simulated rover is: its pose integrated from the wheel speeds of the UNO in simavr.

The harness's trace (``roversim --trace``) reports both sides' wheel surface speeds every 10 ms
of simulated time and on every change; the rover moves as a skid-steer differential drive with the
calibrated effective track (``roverscan.kinematics``), from its route's start pose. Times are
``time.monotonic()`` at which the lines were read, which tracks simulated time as the harness runs
paced at real time.
"""

from __future__ import annotations

import json
import math
import threading
import time
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from roverscan.background import BackgroundLoop
from roverscan.config.rover import DriveConfig
from roverscan.kinematics import body_velocity

FloatArray = NDArray[np.float64]
HISTORY_S = 5.0


class DrivenPose:
    """The pose history of one rover, fed by a trace file, read in its own thread."""

    def __init__(self, trace: Path, drive: DriveConfig, start: tuple[float, float, float]) -> None:
        self.trace = trace
        self.drive = drive
        self._lock = threading.Lock()
        now = time.monotonic()
        self._t = [now - HISTORY_S, now]
        self._poses = [start, start]
        self._speeds = (0.0, 0.0)
        self._sim_t: float | None = None
        self._loop = BackgroundLoop(self._run)

    def start(self) -> DrivenPose:
        """Starts following the trace file (it may not exist yet)."""
        self._loop.start(f"pose {self.trace.name}")
        return self

    def stop(self) -> None:
        """Stops following the trace."""
        self._loop.stop()

    def restart(self, trace: Path) -> None:
        """Follows a new trace (the board was restarted), keeping the pose."""
        self.stop()
        self.trace, self._sim_t = trace, None
        self.start()

    def _run(self) -> None:
        while not self.trace.exists():
            if self._loop.stopping.wait(0.02):
                return
        with self.trace.open("r", encoding="utf-8") as f:
            while not self._loop.stopping.is_set():
                line = f.readline()
                if not line:
                    self._advance(None)
                    self._loop.stopping.wait(0.01)
                    continue
                if '"left_mps"' not in line:
                    continue
                try:
                    record = json.loads(line)
                except json.JSONDecodeError:
                    continue
                self._advance(record)

    def _advance(self, record: dict[str, float] | None) -> None:
        now = time.monotonic()
        with self._lock:
            x, y, yaw = self._poses[-1]
            dt = now - self._t[-1]
            v, w = body_velocity(*self._speeds, self.drive.effective_track_m)
            if dt > 0:
                heading = yaw + w * dt / 2.0
                x, y, yaw = x + v * dt * math.cos(heading), y + v * dt * math.sin(heading), yaw + w * dt
                self._t.append(now)
                self._poses.append((x, y, yaw))
            if record is not None:
                self._speeds = (float(record["left_mps"]), float(record["right_mps"]))
            while len(self._t) > 2 and self._t[1] < now - HISTORY_S:
                del self._t[0], self._poses[0]

    def pose_at(self, times: FloatArray) -> FloatArray:
        """Poses (N, 3) at monotonic ``times`` (held after the latest one known)."""
        with self._lock:
            t = np.array(self._t)
            poses = np.array(self._poses)
        times = np.asarray(times, dtype=float)
        return np.stack([np.interp(times, t, poses[:, k]) for k in range(3)], axis=-1)

    def now(self) -> tuple[float, float, float]:
        """The latest pose."""
        with self._lock:
            x, y, yaw = self._poses[-1]
        return x, y, yaw
