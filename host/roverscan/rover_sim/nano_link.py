"""An emulated UWB Nano on a pty, speaking roverlink: heartbeats and UWB_RANGE from the simulated world.

Used by ``roverscan sim`` in place of the Nano firmware in simavr: the harness runs Nanos in pairs
with one fixed distance, while a team needs every rover ranging to every other one as they move.
The ranges follow the simulator's DW1000 model (``roverscan.sim.uwb.UwbChannel``: noise, bias,
outliers, losses, power by distance), and the frames are the ones the firmware sends.
"""

from __future__ import annotations

import contextlib
import os
import time
import tty
from collections.abc import Callable
from pathlib import Path

import numpy as np

from roverscan.background import BackgroundLoop
from roverscan.protocol import PROTOCOL_VERSION, roverlink
from roverscan.sim.uwb import UwbChannel

AntennaSource = Callable[[], np.ndarray]  # the antenna's world position (3,) now


class EmulatedNano:
    """One rover's Nano: ranges to every peer at ``rate_hz``, a heartbeat every second."""

    def __init__(
        self,
        link: Path,
        own_address: int,
        own_antenna: AntennaSource,
        peers: dict[int, AntennaSource],
        rng: np.random.Generator,
        rate_hz: float = 10.0,
        channel: UwbChannel | None = None,
    ) -> None:
        self.link = Path(link)
        self.own_address = own_address
        self.own_antenna = own_antenna
        self.peers = peers
        self.rng = rng
        self.rate_hz = rate_hz
        self.channel = channel or UwbChannel()
        self.ranges_sent = 0
        self._loop = BackgroundLoop(self._run)

    def start(self) -> EmulatedNano:
        """Creates the pty at ``link`` and starts sending."""
        self._master, self._slave = os.openpty()
        tty.setraw(self._slave)
        os.set_blocking(self._master, False)
        with contextlib.suppress(FileNotFoundError):
            self.link.unlink()
        self.link.symlink_to(os.ttyname(self._slave))
        self.mav = roverlink.MAVLink(None, srcSystem=2, srcComponent=1)
        self._loop.start(f"nano {self.link.name}")
        return self

    def stop(self) -> None:
        """Stops sending and removes the link."""
        self._loop.stop()
        for fd in (self._master, self._slave):
            with contextlib.suppress(OSError):
                os.close(fd)
        with contextlib.suppress(FileNotFoundError):
            self.link.unlink()

    def _send(self, message: object) -> None:
        with contextlib.suppress(OSError):
            os.write(self._master, message.pack(self.mav))  # type: ignore[attr-defined]
        with contextlib.suppress(OSError):  # drain what the agent sends (configuration)
            os.read(self._master, 4096)

    def _run(self) -> None:
        started = time.monotonic()
        sequence = dict.fromkeys(self.peers, 0)
        next_heartbeat = started
        ch = self.channel
        while not self._loop.stopping.wait(1.0 / self.rate_hz):
            now = time.monotonic()
            uptime_ms = int((now - started) * 1000)
            if now >= next_heartbeat:
                next_heartbeat = now + 1.0
                flags = roverlink.ROVERLINK_STATUS_CONFIGURED
                if self.peers:
                    flags |= roverlink.ROVERLINK_STATUS_RANGING_ACTIVE
                self._send(
                    roverlink.MAVLink_rover_heartbeat_message(
                        uptime_ms, 0x0100, flags, 0, roverlink.ROVERLINK_BOARD_UWB_NANO, PROTOCOL_VERSION
                    )
                )
            a = self.own_antenna()
            for address, antenna in self.peers.items():
                sequence[address] = (sequence[address] + 1) & 0xFF
                if self.rng.random() < ch.random_loss:
                    continue
                distance = float(np.linalg.norm(antenna() - a))
                measured = distance + 0.2 + ch.noise_sigma_m * float(self.rng.standard_normal())
                if self.rng.random() < ch.outlier_probability:
                    measured += float(self.rng.uniform(*ch.outlier_extra_m))
                power = ch.power_at_1m_dbm - 20.0 * np.log10(max(distance, 0.1))
                self._send(
                    roverlink.MAVLink_uwb_range_message(
                        uptime_ms,
                        int(max(0.0, measured) * 1000),
                        int(power * 100),
                        address,
                        self.own_address,
                        int(self.rng.uniform(80, 100)),
                        sequence[address],
                    )
                )
                self.ranges_sent += 1
