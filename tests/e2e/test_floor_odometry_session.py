"""A session simulated with frames fine enough for the floor odometry, processed end to end."""

from __future__ import annotations

from pathlib import Path

import pytest
from typer.testing import CliRunner

from roverscan.cli import app
from roverscan.process import process_session
from roverscan.slam.floor_odometry import TEAM_REASON

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures"


def _simulate(out: Path, *camera: str, rovers: int = 1) -> Path:
    world = str(FIXTURES / "short-corridor.toml")
    args = ["simulate", "--world", world, "--rovers", str(rovers), "--seed", "3", "--out", str(out)]
    args.append("--quiet")
    result = CliRunner().invoke(app, [*args, *camera])
    assert result.exit_code == 0, result.output
    return out


@pytest.fixture(scope="module")
def fine_session(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The simulator's default frames (320 × 240 at 4 fps) are fine enough."""
    return _simulate(tmp_path_factory.mktemp("floor") / "s")


def test_process_uses_the_floor_views(fine_session: Path, tmp_path: Path) -> None:
    report = process_session(fine_session, tmp_path / "out")
    (rover,) = report["rovers"]
    floor = rover["floor_odometry"]
    assert floor["reason"] is None, floor
    assert floor["pairs_used"] >= 0.5 * floor["pairs"] > 0
    # The simulated wheels slip a few per cent long; the floor shortens their travel.
    assert floor["travel_corrected_m"] < floor["travel_wheels_m"]
    assert rover["ate_rmse_m"] < 0.03
    assert report["timings_s"]["floor odometry"] > 0


def test_slam_command_says_whether_it_used_the_floor(fine_session: Path, tmp_path: Path) -> None:
    runner = CliRunner()
    used = runner.invoke(app, ["slam", str(fine_session), "--out", str(tmp_path / "a.tum")])
    assert used.exit_code == 0, used.output
    assert "floor odometry:" in used.output and "pairs of frames" in used.output
    kept = runner.invoke(app, ["slam", str(fine_session), "--out", str(tmp_path / "b.tum"), "--no-floor"])
    assert kept.exit_code == 0, kept.output
    assert "floor odometry" not in kept.output
    assert (tmp_path / "a.tum").read_text() != (tmp_path / "b.tum").read_text()


def test_coarse_frames_keep_the_wheels(tmp_path: Path) -> None:
    session = _simulate(tmp_path / "s", "--camera", "160x120@2")
    result = CliRunner().invoke(app, ["slam", str(session), "--out", str(tmp_path / "t.tum")])
    assert result.exit_code == 0, result.output
    assert "floor odometry not used: frames too coarse" in result.output


def test_a_team_keeps_the_wheels(tmp_path: Path) -> None:
    # The merge relates and corrects the rovers on their wheels' odometry: with frames fine enough
    # for the floor, a team's rovers are still mapped on the wheels, and the report says why.
    session = _simulate(tmp_path / "s", rovers=2)
    report = process_session(session, tmp_path / "out")
    assert sorted(r["id"] for r in report["rovers"]) == ["r1", "r2"]
    for rover in report["rovers"]:
        floor = rover["floor_odometry"]
        assert floor["reason"] == TEAM_REASON, floor
        assert floor["frames"] == 0 and floor["pairs_used"] == 0  # the frames were not registered
        assert floor["travel_corrected_m"] == floor["travel_wheels_m"] > 3.0
