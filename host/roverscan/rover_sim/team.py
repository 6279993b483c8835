"""``roverscan sim``: whole rovers with no hardware, connected over Zenoh on loopback.

Per rover: the drive UNO's real firmware in the simavr harness (its wheel speeds move the rover
through the world), two RPLidar A1 emulators and a virtual camera fed by one world simulation in
real time, a UWB Nano, and the real agent (``roverscan agent``, its own process) against them, as a
Zenoh client of one router, exactly as a team of real rovers is configured.

The UWB Nanos: for a team of two, the real ``uwb_nano`` firmware, both boards in one simavr harness
(one simulated air), whose distance follows the two antennas in the world ``DISTANCE_RATE_HZ``
times a second; the agents configure them (UWB_CONFIG) as on real rovers. The harness runs boards
in pairs only, so one rover or more than two get the emulated Nano (``rover_sim/nano_link.py``:
the same frames, from the simulator's DW1000 channel model).
"""

from __future__ import annotations

import ctypes
import math
import signal
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import tomli_w

from roverscan.config.rover import RoverConfig
from roverscan.devices.rplidar_emulator import RplidarEmulator
from roverscan.firmware.build import BUILD_DIR
from roverscan.firmware.sim import SimulatedBoard
from roverscan.frames import (
    horizontal_lidar_transform,
    mount_transform,
    planar_poses_to_world,
    vertical_lidar_transform,
)
from roverscan.rover_sim.drive_pose import DrivenPose
from roverscan.rover_sim.lidar_feed import LiveLidar
from roverscan.rover_sim.nano_link import EmulatedNano
from roverscan.rover_sim.virtual_camera import VirtualCamera
from roverscan.sim.geometry import WorldGeometry
from roverscan.sim.world import World
from roverscan.transport.session import ZenohSettings

DISTANCE_RATE_HZ = 5.0  # how often the Nano pair's distance follows the world


@dataclass
class SimulatedRover:
    """Everything that stands in for one rover's hardware, and its agent process."""

    config: RoverConfig
    directory: Path
    pose: DrivenPose
    uno: SimulatedBoard
    lidars: dict[str, RplidarEmulator]
    camera: VirtualCamera | None
    nano: EmulatedNano | None = None
    nano_link: Path | None = None  # the Nano's serial device: the emulator's, or one of the firmware pair's
    agent: subprocess.Popen[bytes] | None = None
    agent_files: tuple[Path, Path] = field(default=(Path(), Path()))
    # time.monotonic() when the UNO harness started: its trace time ``t`` (simulated, paced at real
    # time) happened at about ``uno_started + t`` on this clock while the harness keeps real time.
    # Every motor line of the trace also carries the host clock itself (``wall``), exact even when
    # the harness falls behind.
    uno_started: float = 0.0
    devices_stopped: bool = False

    def uno_clock(self, trace_t: float) -> float:
        """The ``time.monotonic()`` of a UNO trace time (for command-to-PWM latencies)."""
        return self.uno_started + trace_t

    def antenna(self) -> np.ndarray:
        """The UWB antenna's world position now."""
        pose = np.array([self.pose.now()])
        return planar_poses_to_world(pose, mount_transform(self.config.uwb.antenna), np.zeros((1, 3)))[0]

    def stop_devices(self) -> None:
        """Stops the simulated hardware (the agent, if any, keeps running); a second call does nothing."""
        if self.devices_stopped:
            return
        self.devices_stopped = True
        for emulator in self.lidars.values():
            emulator.unplug()
        if self.camera is not None:
            self.camera.stop()
        if self.nano is not None:
            self.nano.stop()
        self.uno.stop()
        self.pose.stop()

    def restart_uno(self) -> None:
        """A board reset: the harness is stopped and started again on the same link."""
        self.uno.stop()
        trace = self.directory / f"uno-{time.monotonic_ns()}.jsonl"
        self.uno = SimulatedBoard("drive", self.uno.link, trace=trace, build=False).start()
        self.uno_started = time.monotonic()
        self.pose.restart(trace)


def _uno(link: Path, trace: Path) -> SimulatedBoard:
    build = not (BUILD_DIR / "drive_uno.elf").exists() or not (BUILD_DIR / "roversim").exists()
    return SimulatedBoard("drive", link, trace=trace, build=build).start()


def build_rover(
    world: World,
    geometry: WorldGeometry,
    config: RoverConfig,
    index: int,
    directory: Path,
    seed: int,
    camera: bool = True,
) -> SimulatedRover:
    """Starts the simulated hardware of rover ``index`` of the world's team."""
    route = world.team(max(1, index + 1)).rovers[index] if index < len(world.teams[0].rovers) else None
    start = route.start if route is not None else (1.0, 1.0, 0.0)
    directory.mkdir(parents=True, exist_ok=True)
    trace = directory / "uno.jsonl"
    pose = DrivenPose(trace, config.drive, (start[0], start[1], math.radians(start[2]))).start()
    uno = _uno(directory / "uno", trace)
    uno_started = time.monotonic()
    lidars = {}
    for k, (kind, transform, spec) in enumerate(
        (
            ("horizontal", horizontal_lidar_transform(config), config.horizontal_lidar.spec),
            ("vertical", vertical_lidar_transform(config), config.vertical_lidar.spec),
        )
    ):
        rng = np.random.default_rng(np.random.SeedSequence([seed, index, k]))
        feed = LiveLidar(geometry, spec, transform, pose.pose_at, rng, own_body=config.body)
        serial = f"RSEMU-{config.id}-{kind[0]}".encode()
        lidars[kind] = RplidarEmulator(directory / f"lidar-{kind}", feed.samples, serial).start()
    cam = VirtualCamera(geometry, config, pose.now).start() if camera else None
    return SimulatedRover(config, directory, pose, uno, lidars, cam, uno_started=uno_started)


def write_agent_files(
    rover: SimulatedRover, zenoh: ZenohSettings, uwb_peers: dict[str, str] | None = None
) -> tuple[Path, Path]:
    """The rover and agent files that point the agent at the emulators (``uwb_peers``: the team's
    UWB addresses → rover ids; default the agent's, the default team)."""
    rover_file = rover.directory / "rover.toml"
    agent_file = rover.directory / "agent.toml"
    rover_file.write_text(tomli_w.dumps(rover.config.model_dump(mode="json")), encoding="utf-8")
    devices = {
        "uno": str(rover.uno.link),
        "nano": str(rover.nano_link) if rover.nano_link is not None else "",
        "lidar_horizontal": str(rover.lidars["horizontal"].link),
        "lidar_vertical": str(rover.lidars["vertical"].link),
        "camera": rover.camera.url if rover.camera is not None else "",
    }
    agent: dict[str, object] = {"devices": devices, "zenoh": zenoh.model_dump(mode="json")}
    if uwb_peers is not None:
        agent["uwb_peers"] = uwb_peers
    agent_file.write_text(tomli_w.dumps(agent), encoding="utf-8")
    return rover_file, agent_file


def _terminate_with_parent() -> Callable[[], None] | None:
    """A child's pre-exec step asking Linux to send it SIGTERM when its parent dies (None elsewhere)."""
    if not sys.platform.startswith("linux"):
        return None
    prctl = ctypes.CDLL(None, use_errno=True).prctl  # looked up before the fork
    pr_set_pdeathsig = 1

    def arm() -> None:
        prctl(pr_set_pdeathsig, int(signal.SIGTERM), 0, 0, 0)

    return arm


def start_agent(rover_file: Path, agent_file: Path, log: Path) -> subprocess.Popen[bytes]:
    """``roverscan agent`` as its own process (``python -m roverscan.agent``, as the systemd unit runs it).

    The agent stops when the process that started it dies, even by SIGKILL: it would otherwise
    run on, retrying devices that went with it.
    """
    command = [
        sys.executable,
        "-m",
        "roverscan.agent",
        "--config",
        str(rover_file),
        "--agent",
        str(agent_file),
    ]
    return subprocess.Popen(
        command, stdout=log.open("wb"), stderr=subprocess.STDOUT, preexec_fn=_terminate_with_parent()
    )


class SimulatedTeam:
    """N simulated rovers, their agents, and the router they connect to."""

    def __init__(
        self,
        world: World,
        team: list[RoverConfig],
        router_endpoint: str,
        seed: int = 7,
        directory: Path | None = None,
        camera: bool = True,
        agents: bool = True,
        uwb_firmware: bool = True,
    ) -> None:
        self.world = world
        self.team = team
        self.router_endpoint = router_endpoint
        self.seed = seed
        self._tmp = tempfile.TemporaryDirectory(prefix="roverscan-sim-") if directory is None else None
        self.directory = Path(self._tmp.name) if self._tmp is not None else Path(directory)  # type: ignore[arg-type]
        self.camera = camera
        self.with_agents = agents
        self.uwb_firmware = uwb_firmware  # the real Nano firmware for a pair (else always emulated)
        self.rovers: list[SimulatedRover] = []
        self.nano_pair: SimulatedBoard | None = None
        self._follow_stop = threading.Event()
        self._follow: threading.Thread | None = None

    def start(self) -> SimulatedTeam:
        """Starts every rover's hardware, then every agent."""
        geometry = WorldGeometry.from_world(self.world)
        for i, config in enumerate(self.team):
            self.rovers.append(
                build_rover(
                    self.world, geometry, config, i, self.directory / config.id, self.seed, self.camera
                )
            )
        if self.uwb_firmware and len(self.rovers) == 2:
            self._start_nano_pair()
        else:
            for i, rover in enumerate(self.rovers):
                peers = {o.config.uwb.address: o.antenna for o in self.rovers if o is not rover}
                rng = np.random.default_rng(np.random.SeedSequence([self.seed, i, 99]))
                rover.nano = EmulatedNano(
                    rover.directory / "nano", rover.config.uwb.address, rover.antenna, peers, rng
                ).start()
                rover.nano_link = rover.nano.link
        if self.with_agents:
            client = ZenohSettings(mode="client", connect=[self.router_endpoint])
            uwb_peers = {str(r.config.uwb.address): r.config.id for r in self.rovers}
            for rover in self.rovers:
                rover.agent_files = write_agent_files(rover, client, uwb_peers)
                rover.agent = start_agent(*rover.agent_files, rover.directory / "agent.log")
        return self

    def antenna_distance_m(self) -> float:
        """The distance between the first two rovers' UWB antennas now."""
        first, second = self.rovers[0], self.rovers[1]
        return float(np.linalg.norm(first.antenna() - second.antenna()))

    def _start_nano_pair(self) -> None:
        first, second = self.rovers
        build = not (BUILD_DIR / "uwb_nano.elf").exists() or not (BUILD_DIR / "roversim").exists()
        self.nano_pair = SimulatedBoard(
            "uwb",
            first.directory / "nano",
            peer_link=second.directory / "nano",
            distance_m=self.antenna_distance_m(),
            build=build,
        ).start()
        first.nano_link, second.nano_link = self.nano_pair.link, self.nano_pair.peer_link
        self._follow = threading.Thread(target=self._follow_distance, name="uwb distance", daemon=True)
        self._follow.start()

    def _follow_distance(self) -> None:
        """Keeps the pair's simulated air at the antennas' distance in the world."""
        while not self._follow_stop.wait(1.0 / DISTANCE_RATE_HZ):
            pair = self.nano_pair
            if pair is None or pair.process.poll() is not None:
                return
            try:
                pair.control(f"distance {self.antenna_distance_m():.4f}")
            except (BrokenPipeError, ValueError):
                return

    def stop(self) -> None:
        """Stops the agents, then the hardware."""
        for rover in self.rovers:
            if rover.agent is not None and rover.agent.poll() is None:
                rover.agent.terminate()
                try:
                    rover.agent.wait(timeout=5)
                except subprocess.TimeoutExpired:
                    rover.agent.kill()
        self._follow_stop.set()
        if self._follow is not None:
            self._follow.join(timeout=2)
        if self.nano_pair is not None:
            self.nano_pair.stop()
        for rover in self.rovers:
            rover.stop_devices()
        if self._tmp is not None:
            self._tmp.cleanup()

    def __enter__(self) -> SimulatedTeam:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()
