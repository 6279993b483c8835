"""Bad input on the command line: one line naming the file and the problem, exit code 2, and
nothing existing overwritten."""

import os
import subprocess
import sys
from pathlib import Path

import pytest

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures"
HARDWARE = Path(__file__).resolve().parents[2] / "hardware"


def roverscan(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-m", "roverscan.cli", *args], capture_output=True, text=True, timeout=120
    )


def assert_one_line_error(result: subprocess.CompletedProcess[str], *fragments: str) -> None:
    assert result.returncode == 2, result.stderr
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("error:")
    for fragment in fragments:
        assert fragment in lines[0]


def test_unknown_world(tmp_path: Path) -> None:
    result = roverscan("simulate", "--world", "atlantis", "--out", str(tmp_path / "s"))
    assert_one_line_error(result, "atlantis", "corridor")
    assert not (tmp_path / "s").exists()


@pytest.mark.parametrize("camera", ["big", "320x240", "320x240@0"])
def test_bad_camera_frames(tmp_path: Path, camera: str) -> None:
    result = roverscan("simulate", "--out", str(tmp_path / "s"), "--camera", camera)
    assert_one_line_error(result, f"camera '{camera}'", "WIDTHxHEIGHT@FPS" if "@" not in camera else "fps")
    assert not (tmp_path / "s").exists()


def test_malformed_world_file(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "bad"\n[[walls]]\npoints = [[0, 0]]\n')
    result = roverscan("simulate", "--world", str(bad), "--out", str(tmp_path / "s"))
    assert_one_line_error(result, str(bad), "walls")


def test_truncated_world_file(tmp_path: Path) -> None:
    text = (FIXTURES / "short-corridor.toml").read_text()
    bad = tmp_path / "cut.toml"
    bad.write_text(text[: len(text) // 3])
    result = roverscan("demo", "--world", str(bad), "--out", str(tmp_path / "o"))
    assert_one_line_error(result, str(bad))


def test_team_size_without_routes(tmp_path: Path) -> None:
    result = roverscan("simulate", "--world", "corridor", "--rovers", "3", "--out", str(tmp_path / "s"))
    assert_one_line_error(result, "corridor", "3")


def test_missing_session(tmp_path: Path) -> None:
    result = roverscan("process", str(tmp_path / "nowhere"), "--out", str(tmp_path / "o"))
    assert_one_line_error(result, "nowhere")


def test_not_a_session(tmp_path: Path) -> None:
    (tmp_path / "junk").mkdir()
    (tmp_path / "junk" / "session.toml").write_text("this is not toml = = =")
    result = roverscan("process", str(tmp_path / "junk"), "--out", str(tmp_path / "o"))
    assert_one_line_error(result, "session.toml")


def test_output_holding_other_files_is_not_overwritten(tmp_path: Path) -> None:
    out = tmp_path / "o"
    out.mkdir()
    precious = out / "my-notes.txt"
    precious.write_text("keep me")
    result = roverscan("demo", "--world", str(FIXTURES / "short-corridor.toml"), "--out", str(out))
    assert_one_line_error(result, str(out), "--force")
    assert precious.read_text() == "keep me"
    assert sorted(p.name for p in out.iterdir()) == ["my-notes.txt"]


def test_existing_session_is_not_overwritten(tmp_path: Path) -> None:
    session = tmp_path / "s"
    session.mkdir()
    (session / "data.bin").write_bytes(b"\x00" * 10)
    result = roverscan("simulate", "--world", "corridor", "--out", str(session))
    assert_one_line_error(result, str(session))
    assert (session / "data.bin").read_bytes() == b"\x00" * 10


def test_simulate_onto_a_file(tmp_path: Path) -> None:
    target = tmp_path / "notes.txt"
    target.write_text("keep me")
    result = roverscan("simulate", "--out", str(target))
    assert_one_line_error(result, str(target), "not a directory")
    assert target.read_text() == "keep me"


def test_error_before_any_progress_is_alone_on_stderr(tmp_path: Path) -> None:
    result = roverscan("process", str(tmp_path / "nowhere"), "--out", str(tmp_path / "o"))
    assert result.returncode == 2
    assert result.stderr.startswith("error:"), repr(result.stderr)
    assert result.stderr.count("\n") == 1


def test_brackets_in_a_message_are_printed(tmp_path: Path) -> None:
    result = roverscan("teleop", "--rover", "R1!")
    assert_one_line_error(result, "'R1!'", "^[a-z][a-z0-9_]{0,31}$")


@pytest.mark.parametrize(
    ("command", "option", "value"),
    [
        (["record", "--duration", "1"], "--connect", "rover-1"),
        (["record", "--duration", "1"], "--mode", "server"),
        (["teleop", "--rover", "r1"], "--connect", "192.168.1.31:7447"),
        (["live"], "--listen", "localhost"),
        (["router"], "--listen", "bogus"),
        (["sim", "--duration", "1"], "--listen", "bogus"),
    ],
)
def test_bad_zenoh_option(tmp_path: Path, command: list[str], option: str, value: str) -> None:
    out = tmp_path / "s"
    extra = ["--out", str(out)] if command[0] == "record" else []
    result = roverscan(*command, *extra, option, value)
    assert_one_line_error(result, option, repr(value))
    assert not out.exists()


def test_flash_onto_a_missing_port(tmp_path: Path) -> None:
    port = tmp_path / "ttyUSB9"
    result = roverscan("flash", "drive", "--port", str(port))
    assert_one_line_error(result, str(port), "no such serial port")


HELP_COMMANDS = [
    [],
    *[[c] for c in ("worlds", "simulate", "process", "demo", "report", "slam", "flash", "agent")],
    *[[c] for c in ("router", "sim", "record", "teleop", "live", "firmware", "emulate", "keys", "bench")],
    *[["firmware", c] for c in ("build", "generate", "sim", "info")],
    ["emulate", "rplidar"],
    *[["keys", c] for c in ("init", "add-rover", "add-station")],
    ["bench", "slam"],
]


@pytest.mark.parametrize("command", HELP_COMMANDS)
def test_help_everywhere(command: list[str]) -> None:
    result = roverscan(*command, "--help")
    assert result.returncode == 0
    assert "Usage" in result.stdout


def _session(path: Path, rovers: list[str]) -> Path:
    from roverscan.config.rover import RoverConfig
    from roverscan.session.writer import SessionWriter

    with SessionWriter(path, start_time=1.7e9, tool="test") as writer:
        for rover_id in rovers:
            writer.add_rover(RoverConfig(id=rover_id))
    return path


@pytest.mark.parametrize("rovers", [[], ["r1"]], ids=["no rover", "a rover without scans"])
def test_session_with_nothing_to_map(tmp_path: Path, rovers: list[str]) -> None:
    session = _session(tmp_path / "s", rovers)
    result = roverscan("process", str(session), "--out", str(tmp_path / "o"))
    assert_one_line_error(
        result, str(session), "nothing mapped", *(f"{r}: no horizontal scans" for r in rovers)
    )


def test_output_directory_that_cannot_be_made(tmp_path: Path) -> None:
    session = _session(tmp_path / "s", ["r1"])
    (tmp_path / "notes.txt").write_text("keep me")
    out = tmp_path / "notes.txt" / "products"
    result = roverscan("process", str(session), "--out", str(out))
    assert_one_line_error(result, str(out), "cannot create the output directory")
    assert (tmp_path / "notes.txt").read_text() == "keep me"


UNWRITABLE = Path("/sys/kernel")  # refused even to root


@pytest.mark.skipif(not UNWRITABLE.is_dir(), reason="needs Linux sysfs")
def test_output_directory_that_cannot_be_written(tmp_path: Path) -> None:
    session = _session(tmp_path / "s", ["r1"])
    for command in (["process", str(session)], ["demo", "--world", str(FIXTURES / "short-corridor.toml")]):
        result = roverscan(*command, "--out", str(UNWRITABLE))
        assert_one_line_error(result, str(UNWRITABLE), "cannot write into the output directory")


BLOCK_LAPTOP_PACKAGES = """
import sys
LAPTOP = {"scipy", "numba", "open3d", "matplotlib", "laspy", "pye57", "ifcopenshell", "foxglove"}
class Block:
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in LAPTOP:
            raise ModuleNotFoundError(f"No module named {name!r}", name=name)
sys.meta_path.insert(0, Block())
"""


def test_rover_install_without_the_laptop_packages(tmp_path: Path) -> None:
    """On a Pi installed with the 'agent' extra the rover's commands run; processing says what is missing."""
    (tmp_path / "sitecustomize.py").write_text(BLOCK_LAPTOP_PACKAGES)
    env = {**os.environ, "PYTHONPATH": str(tmp_path)}

    def run(*args: str) -> subprocess.CompletedProcess[str]:
        command = [sys.executable, "-m", "roverscan.cli", *args]
        return subprocess.run(command, capture_output=True, text=True, timeout=120, env=env)

    check = run("agent", "--config", str(HARDWARE / "rover.toml"), "--check")
    assert check.returncode == 1, check.stderr  # no device here: each one reported MISSING
    assert "MISSING" in check.stdout
    dry_run = run("flash", "drive", "--port", "/dev/ttyUSB0", "--dry-run")
    assert dry_run.returncode == 0, dry_run.stderr
    assert run("--help").returncode == 0
    # The simulator (the lidar emulator, `roverscan sim`) imports without the SLAM's packages,
    # casting and shading with numpy.
    simulator = subprocess.run(
        [
            sys.executable,
            "-c",
            "import roverscan.sim.camera, roverscan.sim.lidar, roverscan.rover_sim.virtual_camera",
        ],
        capture_output=True,
        text=True,
        timeout=120,
        env=env,
    )
    assert simulator.returncode == 0, simulator.stderr
    assert_one_line_error(
        run("slam", "log.gz", "--out", str(tmp_path / "t.tum")), "is not installed", "[host]"
    )


@pytest.mark.parametrize(
    "command", [["simulate", "--out", "s"], ["sim"], ["emulate", "rplidar", "--link", "l"]]
)
def test_negative_seed_is_a_usage_error(tmp_path: Path, command: list[str]) -> None:
    result = roverscan(*command, "--seed", "-1")
    assert result.returncode == 2, result.stderr
    assert "Invalid value for '--seed'" in result.stderr
    assert "Traceback" not in result.stderr


def test_demo_stopped_before_its_products_runs_again(tmp_path: Path) -> None:
    """A demo interrupted after simulating leaves OUT/session alone: running it again is allowed."""
    out = tmp_path / "o"
    _session(out / "session", ["r1"])
    (out / "session" / "session.toml.partial").write_text("")
    result = roverscan(
        "demo", "--world", str(FIXTURES / "short-corridor.toml"), "--rovers", "1", "-q", "--out", str(out)
    )
    assert result.returncode == 0, result.stderr
    assert (out / "report.json").is_file()


def test_demo_keeps_a_file_of_the_users_inside_out_session(tmp_path: Path) -> None:
    out = tmp_path / "o"
    _session(out / "session", ["r1"])
    (out / "session" / "notes.txt").write_text("keep me")
    result = roverscan("demo", "--world", str(FIXTURES / "short-corridor.toml"), "--out", str(out))
    assert_one_line_error(result, str(out), "--force")
    assert (out / "session" / "notes.txt").read_text() == "keep me"
    assert sorted(p.name for p in (out / "session").iterdir()) == ["notes.txt", "r1.mcap", "session.toml"]


@pytest.mark.parametrize(
    ("option", "value"), [("--max-speed", "-1"), ("--max-speed", "50"), ("--accel", "0")]
)
def test_teleop_limits_out_of_range(option: str, value: str) -> None:
    result = roverscan("teleop", "--rover", "r1", "--gamepad", "none", option, value)
    assert_one_line_error(result, option, f"{float(value)}")


def test_firmware_sim_negative_speed(tmp_path: Path) -> None:
    result = roverscan("firmware", "sim", "drive", "--link", str(tmp_path / "uno"), "--speed", "-1")
    assert result.returncode == 2, result.stderr
    assert "Invalid value for '--speed'" in result.stderr
    assert not (tmp_path / "uno").exists()


def test_slam_warns_once_per_problem_naming_the_first_bad_line(tmp_path: Path) -> None:
    # 40 readable FLASER lines of a square room, then two that cannot be read.
    lines = []
    for k in range(40):
        ranges = " ".join(["2.0"] * 180)
        x = 0.02 * k
        lines.append(f"FLASER 180 {ranges} {x} 0 0 {x} 0 0 {k * 0.1:.1f} host {k * 0.1:.1f}")
    lines += ["FLASER 180 1.0 2.0", "ODOM x"]
    log = tmp_path / "cut.log"
    log.write_text("\n".join(lines) + "\n")
    result = roverscan("slam", str(log), "--out", str(tmp_path / "t.tum"))
    assert result.returncode == 0, result.stderr
    stderr = result.stderr.splitlines()
    warned = [line for line in stderr if "could not be read" in line or "unreadable" in line]
    assert len(warned) == 1, result.stderr  # the logging module's copy of it is not printed as well
    assert warned[0].startswith("warning:") and "2 message(s) or line(s)" in warned[0]
    assert "first: line 41 (FLASER)" in warned[0]
