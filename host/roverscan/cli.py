"""The roverscan command line: one typer app, each command a thin call into the modules."""

from __future__ import annotations

import sys
from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer
from rich.console import Console
from rich.markup import escape

from roverscan import __version__
from roverscan.config.rover import RoverConfig
from roverscan.errors import RoverscanError
from roverscan.progress import progress_bars

if TYPE_CHECKING:
    from roverscan.sim.camera import CameraSettings
    from roverscan.sim.world import World

app = typer.Typer(
    name="roverscan",
    help="Survey buildings with a team of low-cost rovers carrying two orthogonal 2D lidars.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)
console = Console(stderr=True)


@app.command()
def worlds() -> None:
    """List the built-in simulated worlds."""
    from roverscan.sim.world import builtin_world_names, load_world

    names = builtin_world_names()
    width = max(len(name) for name in names)
    for name in names:
        world = load_world(name)
        sizes = ", ".join(str(len(t.rovers)) for t in world.teams)
        typer.echo(f"{name:{width}s}  {world.description}  (routes for {sizes} rover(s))")


def _team(rovers: int, team_file: Path | None) -> list[RoverConfig]:
    from roverscan.config.loader import load_team_config
    from roverscan.config.team import default_team

    if team_file is None:
        return default_team(rovers)
    team = load_team_config(team_file)
    if rovers > len(team):
        raise RoverscanError(f"{team_file}: has {len(team)} rover(s), --rovers asks for {rovers}")
    return team[:rovers]


WorldOption = Annotated[str, typer.Option("--world", "-w", help="Built-in world name or a world .toml file.")]
RoversOption = Annotated[int, typer.Option("--rovers", "-n", help="Number of rovers in the team.")]
SeedOption = Annotated[
    int, typer.Option("--seed", help="Random seed: the same seed gives the same survey.", min=0)
]
TeamOption = Annotated[
    Path | None, typer.Option("--team", help="Team file (default: the built-in team, as hardware/team.toml).")
]
ForceOption = Annotated[bool, typer.Option("--force", help="Overwrite an existing output.")]
QuietOption = Annotated[bool, typer.Option("--quiet", "-q", help="No progress bars.")]
CameraOption = Annotated[
    str,
    typer.Option(
        "--camera",
        help="Simulated webcam frames as WIDTHxHEIGHT@FPS. 320x240@4 or finer lets the processing "
        "measure the wheels' slip on the floor (~25 ms per frame to render); 160x120@2 is cheaper "
        "and leaves the SLAM on the wheels.",
    ),
]
DEFAULT_CAMERA = "320x240@4"


def _world_and_team(world_name: str, rovers: int, team_file: Path | None) -> tuple[World, list[RoverConfig]]:
    """Load and check the world and the team before anything is written."""
    from roverscan.sim.world import load_world

    world = load_world(world_name)
    world.team(rovers)  # fails when the world has no routes for this team size
    return world, _team(rovers, team_file)


def run_simulation(
    world: World,
    team: list[RoverConfig],
    seed: int,
    out: Path,
    force: bool,
    quiet: bool,
    camera: CameraSettings | None = None,
) -> Path:
    """Simulate a survey and write it as a session directory (``camera``: the simulated webcam's
    frames, default :class:`~roverscan.sim.camera.CameraSettings`)."""
    from roverscan.session.truth import write_ground_truth
    from roverscan.session.writer import SessionWriter
    from roverscan.sim.scenario import simulate_survey

    if out.exists() and not out.is_dir():
        raise RoverscanError(f"{out}: exists and is not a directory; choose another --out")
    if out.exists() and any(out.iterdir()) and not force:
        raise RoverscanError(f"{out}: already exists and is not empty; choose another --out or pass --force")
    with progress_bars(not quiet) as progress:
        survey = simulate_survey(world, team, seed, progress=progress, camera=camera)
        progress("writing session", 0.0)
        with SessionWriter(
            out, force=force, start_time=survey.start_time, tool=f"roverscan {__version__}"
        ) as w:
            for i, config in enumerate(team):
                w.add_rover(config).write_streams(survey.streams[config.id])
                progress("writing session", (i + 1) / len(team))
        write_ground_truth(out, survey.truth)
    return out


@app.command()
def simulate(
    out: Annotated[Path, typer.Option("--out", "-o", help="Session directory to create.")],
    world: WorldOption = "corridor",
    rovers: RoversOption = 1,
    seed: SeedOption = 7,
    team: TeamOption = None,
    force: ForceOption = False,
    quiet: QuietOption = False,
    camera: CameraOption = DEFAULT_CAMERA,
) -> None:
    """Simulate a survey of a world and record it as a session (session.toml + one MCAP per rover)."""
    from roverscan.sim.camera import CameraSettings

    settings = CameraSettings.parse(camera)
    world_model, team_configs = _world_and_team(world, rovers, team)
    run_simulation(world_model, team_configs, seed, out, force, quiet, settings)
    typer.echo(f"session written to {out}")


def _print_summary(report: dict[str, object], out: Path) -> None:
    from rich.table import Table

    table = Table(title=f"survey products in {out}")
    for col in ("dimension", "measured (m)", "truth (m)", "error"):
        table.add_column(col)
    for d in report["dimensions"]:  # type: ignore[attr-defined]
        truth = d.get("truth_m")
        err = f"{d['error_m'] * 100:+.1f} cm ({d['error_pct']:+.2f} %)" if truth else ""
        table.add_row(d["name"], f"{d['measured_m']:.3f}", f"{truth:.3f}" if truth else "—", err)
    out_console = Console()
    out_console.print(table)
    for r in report["rovers"]:  # type: ignore[attr-defined]
        ate = r.get("ate_rmse_m")
        ate_text = f", ATE RMSE {ate * 100:.1f} cm" if ate is not None else ""
        out_console.print(f"rover {r['id']}: {r['scans']} scans, {r['distance_m']:.1f} m{ate_text}")
    out_console.print(f"total processing time {report['timings_s']['total']:.1f} s")  # type: ignore[index]
    warnings = [str(w) for w in report.get("warnings") or []]  # type: ignore[attr-defined]
    if warnings:
        first = escape(warnings[0])
        out_console.print(
            f"{len(warnings)} warning(s) in {out / 'report.json'}, the first: {first}", soft_wrap=True
        )


def _check_mapped(report: dict[str, object], session: Path) -> None:
    """A run that mapped no rover produced nothing but its report: an error, with the reasons."""
    if report["rovers"]:
        return
    why = "; ".join(str(w) for w in report.get("warnings") or []) or "no rover in the session"  # type: ignore[attr-defined]
    raise RoverscanError(f"{session}: nothing mapped ({why})")


@app.command()
def process(
    session: Annotated[Path, typer.Argument(help="Session directory (session.toml + MCAP files).")],
    out: Annotated[Path, typer.Option("--out", "-o", help="Directory for the products.")],
    force: ForceOption = False,
    salvage: Annotated[
        bool, typer.Option("--salvage", help="Read what a truncated recording holds instead of refusing it.")
    ] = False,
    voxel: Annotated[
        float, typer.Option("--voxel", help="Voxel size of the 3D cloud (m).", min=0.005)
    ] = 0.02,
    surface_filter: Annotated[
        bool,
        typer.Option(
            "--surface-filter/--no-surface-filter",
            help="Export the cloud with each surface's range noise averaged along it (default), "
            "or as built. Dimensions are measured as built either way.",
        ),
    ] = True,
    quiet: QuietOption = False,
) -> None:
    """Process a session: SLAM, 3D cloud, planes, dimensions; writes report.json, cloud.ply, map.png."""
    from roverscan.process import process_session

    with progress_bars(not quiet) as progress:
        report = process_session(
            session,
            out,
            force=force,
            allow_truncated=salvage,
            voxel_m=voxel,
            surface_filter=surface_filter,
            progress=progress,
        )
    _check_mapped(report, session)
    _print_summary(report, out)


def _only_a_demo_session(out: Path, session: Path) -> bool:
    """``out`` holds nothing but ``session``, and that holds nothing but a session's own files."""
    from roverscan.session.manifest import GROUND_TRUTH_FILE, SESSION_FILE

    if not out.is_dir() or [p.name for p in out.iterdir()] != [session.name] or not session.is_dir():
        return False
    names = [p.name for p in session.iterdir()]
    own = {SESSION_FILE, f"{SESSION_FILE}.partial", GROUND_TRUTH_FILE}
    return SESSION_FILE in names and all(
        (session / n).is_file() and (n in own or n.endswith(".mcap")) for n in names
    )


@app.command()
def demo(
    world: WorldOption = "corridor",
    rovers: RoversOption = 2,
    seed: SeedOption = 7,
    out: Annotated[Path, typer.Option("--out", "-o", help="Output directory.")] = Path("survey-out"),
    force: ForceOption = False,
    quiet: QuietOption = False,
    camera: CameraOption = DEFAULT_CAMERA,
) -> None:
    """Simulate a survey and process it in one go (session in OUT/session, products in OUT)."""
    from roverscan.process import process_session
    from roverscan.report.outdir import prepare_output_dir
    from roverscan.sim.camera import CameraSettings

    settings = CameraSettings.parse(camera)
    session = out / "session"
    world_model, team = _world_and_team(world, rovers, None)
    # Checks before anything is written: OUT is empty, or holds an earlier demo's products, or only
    # the session of a demo stopped before its products (then nothing but session files is replaced).
    prepare_output_dir(out, session, force=force or _only_a_demo_session(out, session))
    run_simulation(world_model, team, seed, session, True, quiet, settings)
    with progress_bars(not quiet) as progress:
        report = process_session(session, out, force=True, progress=progress)
    _print_summary(report, out)


# Command groups that live beside their modules are registered here.
from roverscan.firmware.cli import firmware_app, flash  # noqa: E402

app.add_typer(firmware_app, name="firmware")
app.command("flash")(flash)

from roverscan.agent.cli import agent, emulate_app, router, sim  # noqa: E402

app.command("agent")(agent)
app.command("router")(router)
app.command("sim")(sim)
app.add_typer(emulate_app, name="emulate")
try:
    from roverscan.slam.cli import bench_app, slam
except ModuleNotFoundError as missing:
    # A rover's install (the 'agent' extra) has no SLAM packages (numba, scipy): every other
    # command still runs there, and these two say what is missing.
    _missing = missing

    def _unavailable() -> None:
        raise _missing

    unavailable = {
        "add_help_option": False,
        "context_settings": {"ignore_unknown_options": True, "allow_extra_args": True},
    }
    help_text = f"(needs the laptop's packages: {missing.name} is not installed)"
    app.command("slam", help=help_text, **unavailable)(_unavailable)  # type: ignore[arg-type]
    app.command("bench", help=help_text, **unavailable)(_unavailable)  # type: ignore[arg-type]
else:
    app.command("slam")(slam)
    app.add_typer(bench_app, name="bench")

from roverscan.station.cli import keys_app, live, record, teleop  # noqa: E402

app.add_typer(keys_app, name="keys")
app.command("record")(record)
app.command("teleop")(teleop)
app.command("live")(live)

from roverscan.report.cli import report  # noqa: E402

app.command("report")(report)


def main() -> None:
    """Entry point: user errors become one line on stderr and exit code 2."""
    try:
        app()
    except RoverscanError as exc:
        # The message is plain text: a pattern such as [a-z] in it is not markup.
        console.print(f"[bold red]error:[/] {escape(str(exc))}", highlight=False, soft_wrap=True)
        sys.exit(2)
    except ModuleNotFoundError as exc:
        if exc.name is None or exc.name.split(".")[0] == "roverscan":
            raise
        # On a rover installed with the 'agent' extra only: processing needs the laptop's packages.
        message = (
            f"{exc.name} is not installed: this command needs the laptop's packages "
            "(pip install -e '.[host]')"
        )
        console.print(f"[bold red]error:[/] {escape(message)}", highlight=False, soft_wrap=True)
        sys.exit(2)


if __name__ == "__main__":
    main()
