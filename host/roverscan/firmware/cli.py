"""``roverscan firmware ...`` and ``roverscan flash``: build, simulate, inspect and upload the firmware."""

from __future__ import annotations

import signal
import threading
from pathlib import Path

import typer

from roverscan.errors import RoverscanError

firmware_app = typer.Typer(help="Build, simulate and inspect the Arduino firmware.", no_args_is_help=True)


@firmware_app.command("build")
def build() -> None:
    """Build both sketches with make -C firmware and print their flash and RAM use."""
    from roverscan.firmware.build import build_all

    typer.echo(build_all().strip())


@firmware_app.command("generate")
def generate() -> None:
    """Regenerate the roverlink C headers and Python module from protocol/roverlink.xml."""
    from roverscan.firmware.codegen import generate as regenerate

    regenerate()


@firmware_app.command("sim")
def sim(
    target: str = typer.Argument(..., help="drive (UNO) or uwb (Nano)"),
    link: Path = typer.Option(..., "--link", help="path that becomes the simulated board's serial device"),
    trace: Path | None = typer.Option(
        None, "--trace", help="write motor PWM, direction pins and ticks as JSON lines"
    ),
    speed: float = typer.Option(
        1.0, "--speed", help="simulated time per real time (0: as fast as possible)", min=0.0
    ),
    peer_link: Path | None = typer.Option(
        None, "--peer-link", help="uwb: serial device of the second simulated Nano (default: LINK-peer)"
    ),
    distance_m: float = typer.Option(
        3.0, "--distance-m", help="uwb: simulated distance between the two Nanos"
    ),
) -> None:
    """Run the real firmware in simavr with its UART on a serial device at --link, until Ctrl-C.

    ``uwb`` runs two Nanos, each with a DW1000 model on its SPI bus, ``--distance-m`` apart."""
    from roverscan.firmware.build import sketch_for
    from roverscan.firmware.sim import SimulatedBoard

    sketch_for(target)
    if distance_m < 0.0:
        raise RoverscanError(f"--distance-m must be >= 0, got {distance_m}")
    # SIGTERM stops the harness as Ctrl-C does (left running, it would hold the pty and a core).
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    board = SimulatedBoard(target, link, trace, speed, peer_link=peer_link, distance_m=distance_m).start()
    where = f"{link} and {board.peer_link}" if target == "uwb" else str(link)
    typer.echo(f"simulated {target} board(s) on {where} (Ctrl-C to stop)")
    try:
        while board.process.poll() is None and not stop.wait(0.2):
            pass
    except KeyboardInterrupt:
        pass
    typer.echo(str(board.stop()))


def _read_heartbeat(port: str, timeout_s: float = 3.0) -> object:
    from roverscan.firmware.link import RoverlinkPort

    with RoverlinkPort(port) as link:
        return link.wait_for("ROVER_HEARTBEAT", timeout_s)


@firmware_app.command("info")
def info(port: str = typer.Option(..., "--port", help="serial port of the board")) -> None:
    """Read a board's heartbeat and print its kind, versions and fault flags."""
    from roverscan.firmware.link import describe_heartbeat

    for key, value in describe_heartbeat(_read_heartbeat(port)).items():
        typer.echo(f"{key:9s} {value}")


def flash(
    target: str = typer.Argument(..., help="drive (UNO sketch) or uwb (Nano sketch)"),
    port: str = typer.Option(..., "--port", help="serial port of the board, e.g. /dev/ttyUSB0"),
    board: str | None = typer.Option(None, "--board", help="uno, nano or nano-old-bootloader"),
    dry_run: bool = typer.Option(False, "--dry-run", help="print the avrdude command and do nothing"),
    force: bool = typer.Option(False, "--force", help="flash even if the board reports the other kind"),
) -> None:
    """Build a sketch and upload it with avrdude, refusing a board that runs the other sketch."""
    import shlex

    from roverscan.firmware.build import BOARD_KIND_FOR_TARGET, avrdude_command, build_sketch, run_avrdude

    command = avrdude_command(target, port, board)
    if dry_run:
        typer.echo(shlex.join(command))
        return
    if not Path(port).exists():
        raise RoverscanError(f"{port}: no such serial port (is the board plugged in?)")
    if not force:
        try:
            heartbeat = _read_heartbeat(port, timeout_s=2.5)
        except RoverscanError:
            heartbeat = None  # blank board or other firmware: nothing to protect
        kind = getattr(heartbeat, "board_kind", None)
        if kind is not None and kind != BOARD_KIND_FOR_TARGET[target]:
            other = "uwb" if target == "drive" else "drive"
            raise RoverscanError(
                f"{port} runs the {other} firmware; refusing to flash {target} onto it "
                "(use --force to override)"
            )
    build_sketch(target)
    run_avrdude(command)
    typer.echo(f"flashed {target} onto {port}")
