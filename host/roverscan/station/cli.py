"""Station commands: ``roverscan keys …``, ``roverscan teleop``, ``roverscan record``, ``roverscan live``."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

if TYPE_CHECKING:
    import zenoh

keys_app = typer.Typer(
    help="Credentials of the team: a CA, a certificate and a Zenoh configuration per rover and station.",
    no_args_is_help=True,
)

KeyDirOption = Annotated[
    Path, typer.Option("--dir", "-d", help="Key directory (keep it on the laptop; it holds the CA key).")
]
HostOption = Annotated[
    list[str] | None, typer.Option("--host", help="DNS name or IP the others reach it by (repeatable).")
]
ListenOption = Annotated[
    list[str] | None,
    typer.Option(
        "--listen", help="Endpoint it listens on, e.g. tls/0.0.0.0:7447 (tcp/… for a password team)."
    ),
]
ConnectOption = Annotated[
    list[str] | None,
    typer.Option(
        "--connect", help="Endpoint it connects to, e.g. tls/10.0.0.5:7447 (tcp/… for a password team)."
    ),
]


@keys_app.command("init")
def keys_init(
    directory: KeyDirOption = Path("keys"),
    auth: Annotated[
        str,
        typer.Option(
            "--auth",
            help="tls: certificates and mutual TLS (default); password: Zenoh user/password over TCP, "
            "authenticated but not encrypted, where certificates do not fit.",
        ),
    ] = "tls",
) -> None:
    """Create the team's key directory: a certificate authority, or a password team."""
    from roverscan.station.keys import init_keys

    init_keys(directory, auth)  # type: ignore[arg-type]  # init_keys checks the value
    if auth == "password":
        typer.echo(f"password team created in {directory} (keep team.json private: it holds every password)")
    else:
        typer.echo(f"certificate authority created in {directory}/ca (keep ca.key private)")


@keys_app.command("add-rover")
def keys_add_rover(
    rover_id: Annotated[str, typer.Argument(help="Rover id, e.g. r1.")],
    directory: KeyDirOption = Path("keys"),
    host: HostOption = None,
    listen: ListenOption = None,
    connect: ConnectOption = None,
) -> None:
    """Issue a rover's certificate and write its zenoh.json5 (copy the directory onto its Pi)."""
    from roverscan.station.keys import add_member, default_rover_listen

    listen_endpoints = listen if listen is not None else default_rover_listen(directory)
    target = add_member(directory, "rover", rover_id, host or [], listen_endpoints, connect or [])
    typer.echo(f"rover {rover_id}: copy {target}/ to the Pi (e.g. /etc/roverscan/zenoh/)")


@keys_app.command("add-station")
def keys_add_station(
    name: Annotated[str, typer.Argument(help="Station name, e.g. laptop.")],
    directory: KeyDirOption = Path("keys"),
    host: HostOption = None,
    listen: ListenOption = None,
    connect: ConnectOption = None,
) -> None:
    """Issue a station's certificate; every rover's configuration is rewritten to accept it."""
    from roverscan.station.keys import add_member

    target = add_member(directory, "station", name, host or [], listen or [], connect or [])
    typer.echo(f"station {name}: credentials in {target}/; copy every rovers/<id>/ directory to its Pi again")


CredentialsOption = Annotated[
    Path | None,
    typer.Option(
        "--credentials",
        help="This station's key directory (keys/stations/<name>); without it the link is plain TCP "
        "with no authentication (simulation on one machine only).",
    ),
]
StationConnectOption = Annotated[
    list[str] | None,
    typer.Option("--connect", help="Endpoint of a rover or the router, e.g. tls/192.168.1.31:7447."),
]
StationListenOption = Annotated[
    list[str] | None, typer.Option("--listen", help="Endpoint this station listens on.")
]
StationModeOption = Annotated[str, typer.Option("--mode", help="Zenoh mode: peer or client (with a router).")]


def open_station_session(
    credentials: Path | None, connect: list[str] | None, listen: list[str] | None, mode: str = "peer"
) -> zenoh.Session:
    """The station's Zenoh session: with credentials (mTLS) when given, else plain TCP."""
    from roverscan.station.secure import load_member_config, open_member_session
    from roverscan.transport.session import open_session, option_settings

    settings = option_settings(mode, listen, connect)  # checks the options with credentials too
    if credentials is not None:
        config = load_member_config(credentials, connect=connect, listen=listen)
        config["mode"] = mode
        return open_member_session(config)
    return open_session(settings)


def record(
    out: Annotated[Path, typer.Option("--out", "-o", help="Session directory to create (must not exist).")],
    rovers: Annotated[
        str | None, typer.Option("--rovers", help="Comma-separated rover ids to record (default: all).")
    ] = None,
    team: Annotated[
        Path | None, typer.Option("--team", help="Team file with the rovers' configurations.")
    ] = None,
    credentials: CredentialsOption = None,
    connect: StationConnectOption = None,
    listen: StationListenOption = None,
    mode: StationModeOption = "peer",
    duration: Annotated[
        float | None,
        typer.Option("--duration", help="Stop after this many seconds (default: Ctrl-C).", min=0.0),
    ] = None,
    flush: Annotated[
        float, typer.Option("--flush", help="Seconds between flushes to disk (data at risk on a crash).")
    ] = 0.5,
    quiet: Annotated[bool, typer.Option("--quiet", "-q", help="No live status.")] = False,
) -> None:
    """Record the rovers' streams into a session directory (session.toml + one MCAP per rover)."""
    from roverscan.config.loader import load_team_config
    from roverscan.config.team import DEFAULT_MEMBERS, default_team
    from roverscan.errors import RoverscanError
    from roverscan.station.recorder import LiveRecorder
    from roverscan.station.status import RecordView, run_with_signals

    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise RoverscanError(f"{out}: already exists; a recording never overwrites a session")
    team_configs = load_team_config(team) if team is not None else default_team(len(DEFAULT_MEMBERS))
    rover_ids = [r.strip() for r in rovers.split(",") if r.strip()] if rovers else None
    session = open_station_session(credentials, connect, listen, mode)
    view = None if quiet else RecordView(out)
    try:
        recorder = LiveRecorder(session, out, team_configs, rover_ids, flush_interval_s=flush)
        status = run_with_signals(recorder, duration, view)
    finally:
        if view is not None:
            view.close()
        session.close()
    typer.echo(f"session written to {out}: {status.messages} messages, {status.disk_bytes / 1e6:.1f} MB")
    for reason, count in sorted(status.skipped.items()):
        typer.echo(f"  not recorded: {count} × {reason}")


def teleop(
    rover: Annotated[
        list[str], typer.Option("--rover", "-r", help="Rover id to drive (repeat for several).")
    ],
    credentials: CredentialsOption = None,
    connect: StationConnectOption = None,
    listen: StationListenOption = None,
    mode: StationModeOption = "peer",
    max_speed: Annotated[float, typer.Option("--max-speed", help="Forward speed limit (m/s).")] = 0.4,
    max_turn: Annotated[float, typer.Option("--max-turn", help="Turn rate limit (rad/s).")] = 1.5,
    accel: Annotated[float, typer.Option("--accel", help="Ramp of the forward speed (m/s²).")] = 0.6,
    gamepad: Annotated[
        str,
        typer.Option(
            "--gamepad", help="Joystick device (/dev/input/jsN), 'auto' (the first present) or 'none'."
        ),
    ] = "auto",
) -> None:
    """Drive rovers from the keyboard: w/s a/d or arrows step the speeds, Space stops, Tab switches."""
    from pydantic import ValidationError

    from roverscan.config.loader import validation_message
    from roverscan.errors import RoverscanError
    from roverscan.station.gamepad import find_gamepad
    from roverscan.station.teleop import Teleop, TeleopLimits
    from roverscan.station.teleop_ui import run_teleop_terminal

    try:
        limits = TeleopLimits(max_linear_mps=max_speed, max_angular_radps=max_turn, linear_accel_mps2=accel)
    except ValidationError as exc:
        error = exc.errors()[0]
        options = {
            "max_linear_mps": "--max-speed",
            "max_angular_radps": "--max-turn",
            "linear_accel_mps2": "--accel",
        }
        option = options.get(str(error["loc"][0]) if error["loc"] else "", "teleop limits")
        raise RoverscanError(f"{option} {error['input']}: {validation_message(error)}") from None
    pad = find_gamepad() if gamepad == "auto" else None if gamepad == "none" else Path(gamepad)
    session = open_station_session(credentials, connect, listen, mode)
    try:
        run_teleop_terminal(Teleop(session, rover, limits), pad)
    finally:
        session.close()


def live(
    credentials: CredentialsOption = None,
    connect: StationConnectOption = None,
    listen: StationListenOption = None,
    mode: StationModeOption = "peer",
    team: Annotated[
        Path | None, typer.Option("--team", help="Team file with the rovers' configurations.")
    ] = None,
    host: Annotated[str, typer.Option("--host", help="Address the Foxglove server binds.")] = "127.0.0.1",
    port: Annotated[int, typer.Option("--port", help="Foxglove WebSocket port.")] = 8765,
    window: Annotated[
        int, typer.Option("--window", help="Latest scans per rover in the obstacle scan's cloud.")
    ] = 200,
) -> None:
    """Serve the rovers' streams, live maps and obstacle scans to Foxglove (ws://HOST:PORT)."""
    import time

    from roverscan.config.loader import load_team_config
    from roverscan.config.team import DEFAULT_MEMBERS, default_team
    from roverscan.station.live import LiveView
    from roverscan.station.status import stop_on_signals

    team_configs = load_team_config(team) if team is not None else default_team(len(DEFAULT_MEMBERS))
    session = open_station_session(credentials, connect, listen, mode)
    stopped = []
    try:
        view = LiveView(session, team_configs, host=host, port=port, map_window_scans=window)
        typer.echo(
            f"Foxglove: open ws://{host}:{view.port} (layout hardware/foxglove/layout.json); Ctrl-C stops"
        )
        with stop_on_signals(lambda: stopped.append(True)):
            while not stopped:
                time.sleep(0.2)
        view.close()
    finally:
        session.close()
