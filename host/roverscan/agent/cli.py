"""Commands of the agent side: ``agent``, ``router``, ``emulate rplidar``, ``sim``."""

from __future__ import annotations

import signal
import threading
import time
from pathlib import Path
from typing import Annotated

import typer

from roverscan.errors import RoverscanError

emulate_app = typer.Typer(help="Device emulators any client can be pointed at.", no_args_is_help=True)


def agent(
    config: Annotated[Path, typer.Option("--config", "-c", help="The rover's hardware file (rover.toml).")],
    agent_file: Annotated[
        Path | None,
        typer.Option("--agent", help="Devices and network (agent.toml); default: udev names, peer."),
    ] = None,
    check: Annotated[bool, typer.Option("--check", help="Report which devices answer, then exit.")] = False,
) -> None:
    """Run the rover's agent: devices to Zenoh, drive commands to the UNO."""
    from roverscan.agent.agent import Agent
    from roverscan.agent.config import load_agent_config

    agent_config = load_agent_config(config, agent_file)
    if check:
        from roverscan.agent.check import check_devices

        lines, ok = check_devices(agent_config)
        for line in lines:
            typer.echo(line)
        raise typer.Exit(0 if ok else 1)
    rover_agent = Agent(agent_config)
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    rover_agent.start()
    typer.echo(
        f"agent of rover {agent_config.rover.id} running ({agent_config.settings.zenoh.mode})", err=True
    )
    stop.wait()
    rover_agent.stop()


def router(
    listen: Annotated[list[str], typer.Option("--listen", "-l", help="Endpoint to listen on.")] = [  # noqa: B006
        "tcp/0.0.0.0:7447"
    ],
    connect: Annotated[list[str], typer.Option("--connect", help="Another router to mesh with.")] = [],  # noqa: B006
) -> None:
    """Run a Zenoh router for a team (rovers and station connect to it as clients)."""
    from roverscan.transport.session import open_session, option_settings

    session = open_session(option_settings("router", listen, connect))
    typer.echo(f"router listening on {', '.join(listen)}", err=True)
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    stop.wait()
    session.close()


@emulate_app.command("rplidar")
def emulate_rplidar(
    link: Annotated[
        Path, typer.Option("--link", help="Path of the emulated serial port (a symlink to a pty).")
    ],
    world: Annotated[str, typer.Option("--world", "-w", help="World the lidar scans.")] = "corridor",
    kind: Annotated[str, typer.Option("--kind", help="horizontal or vertical mounting.")] = "horizontal",
    seed: Annotated[int, typer.Option("--seed", help="Random seed of the route and the noise.", min=0)] = 7,
) -> None:
    """An RPLidar A1 on a pty, scanning a world from a rover driving its route (looped)."""
    import numpy as np

    from roverscan.config.rover import RoverConfig
    from roverscan.devices.rplidar_emulator import RplidarEmulator
    from roverscan.frames import horizontal_lidar_transform, vertical_lidar_transform
    from roverscan.rover_sim.lidar_feed import LiveLidar
    from roverscan.sim.geometry import WorldGeometry
    from roverscan.sim.motion import drive_route
    from roverscan.sim.world import load_world

    if kind not in ("horizontal", "vertical"):
        raise RoverscanError(f"--kind must be horizontal or vertical, got {kind!r}")
    world_model = load_world(world)
    rover = RoverConfig()
    trajectory = drive_route(world_model.team(1).rovers[0], rover.drive, np.random.default_rng(seed))
    t0 = time.monotonic()

    def poses(times: np.ndarray) -> np.ndarray:
        return trajectory.pose_at(np.mod(np.asarray(times) - t0, trajectory.end_time))

    transform = horizontal_lidar_transform(rover) if kind == "horizontal" else vertical_lidar_transform(rover)
    spec = rover.horizontal_lidar.spec
    feed = LiveLidar(
        WorldGeometry.from_world(world_model), spec, transform, poses, np.random.default_rng(seed)
    )
    emulator = RplidarEmulator(link, feed.samples).start()
    typer.echo(f"RPLidar A1 emulator on {link} ({world_model.name}, {kind}); Ctrl-C to stop", err=True)
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    stop.wait()
    emulator.unplug()


def sim(
    world: Annotated[
        str, typer.Option("--world", "-w", help="Built-in world name or a world .toml file.")
    ] = "corridor",
    rovers: Annotated[int, typer.Option("--rovers", "-n", help="Number of rovers.")] = 1,
    listen: Annotated[str, typer.Option("--listen", help="The router's endpoint.")] = "tcp/127.0.0.1:7447",
    seed: Annotated[int, typer.Option("--seed", help="Random seed of the rovers' devices.", min=0)] = 7,
    duration: Annotated[
        float, typer.Option("--duration", help="Stop after this many seconds (0: Ctrl-C).", min=0.0)
    ] = 0.0,
) -> None:
    """Whole rovers without hardware: firmware in simavr, emulated lidars and camera, real agents.

    UWB: two rovers range with the real Nano firmware (one simavr pair); otherwise emulated Nanos.
    """
    from roverscan.config.team import default_team
    from roverscan.rover_sim.team import SimulatedTeam
    from roverscan.sim.world import load_world
    from roverscan.transport.session import open_session, option_settings

    world_model = load_world(world)
    team = default_team(rovers)
    router_session = open_session(option_settings("router", [listen]))
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    signal.signal(signal.SIGINT, lambda *_: stop.set())
    with SimulatedTeam(world_model, team, listen, seed) as simulated:
        nanos = "uwb_nano firmware pair" if simulated.nano_pair is not None else "emulated Nanos"
        typer.echo(
            f"{rovers} rover(s) in {world_model.name}; router on {listen}; UWB: {nanos}; "
            f"files in {simulated.directory}"
        )
        stop.wait(duration if duration > 0 else None)
    router_session.close()
