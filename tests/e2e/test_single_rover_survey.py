"""A simulated single-rover survey, end to end through the command line: simulate → session →
process → report. This is the SLAM regression on a simulated drive and the check that the
space's dimensions come out of the planes."""

import json
from pathlib import Path

import numpy as np
import pytest

from roverscan.cli import app

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures"


@pytest.fixture(scope="module")
def survey(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    from typer.testing import CliRunner

    out = tmp_path_factory.mktemp("survey")
    world = str(FIXTURES / "short-corridor.toml")
    runner = CliRunner()
    result = runner.invoke(
        app, ["demo", "--world", world, "--rovers", "1", "--seed", "3", "--out", str(out), "--quiet"]
    )
    assert result.exit_code == 0, result.output
    return out, json.loads((out / "report.json").read_text())


def test_products_are_written(survey: tuple[Path, dict]) -> None:
    out, report = survey
    for name in ("report.json", "cloud.ply", "map.png", "map.pgm", "map.yaml"):
        assert (out / name).is_file(), name
    assert set(report["products"]) >= {"report.json", "cloud.ply", "map.png"}
    assert (out / "session" / "session.toml").is_file()
    assert (out / "session" / "r1.mcap").is_file()
    assert set(report["timings_s"]) >= {"slam", "cloud", "segment", "total"}


def test_trajectory_regression(survey: tuple[Path, dict]) -> None:
    _, report = survey
    (rover,) = report["rovers"]
    assert rover["id"] == "r1"
    assert rover["scans"] > 200
    assert rover["ate_rmse_m"] < 0.05
    assert 9.0 < rover["distance_m"] < 12.0


def test_dimensions_from_planes(survey: tuple[Path, dict]) -> None:
    _, report = survey
    dims = {d["name"]: d for d in report["dimensions"]}
    assert abs(dims["length"]["error_pct"]) < 0.5
    assert abs(dims["width"]["error_m"]) < 0.02
    assert abs(dims["height"]["error_m"]) < 0.02
    assert all("plane" in d["method"] for d in dims.values())


def test_rerun_on_the_same_survey_is_allowed_but_another_is_refused(survey: tuple[Path, dict]) -> None:
    from typer.testing import CliRunner

    out, _ = survey
    runner = CliRunner()
    # Processing the demo's own session into its directory again replaces its own products.
    again = runner.invoke(app, ["process", str(out / "session"), "--out", str(out), "--quiet"])
    assert again.exit_code == 0, again.output
    # Another session into the same directory is refused.
    other = out.parent / "other-session"
    other.mkdir()
    refused = runner.invoke(app, ["process", str(other), "--out", str(out), "--quiet"])
    assert refused.exit_code != 0


def test_cloud_as_built_without_the_surface_filter(survey: tuple[Path, dict]) -> None:
    import open3d as o3d
    from typer.testing import CliRunner

    out, report = survey
    assert report["cloud"]["denoised"]["points_moved"] > 0  # the default export is surface-filtered
    as_built = out.parent / "as-built"
    result = CliRunner().invoke(
        app, ["process", str(out / "session"), "--out", str(as_built), "--no-surface-filter", "--quiet"]
    )
    assert result.exit_code == 0, result.output
    plain = json.loads((as_built / "report.json").read_text())
    assert "denoised" not in plain["cloud"]
    # Dimensions are measured on the points as built either way (to within the RANSAC's run-to-run
    # spread: open3d's plane search is not bit-repeatable on a loaded machine).
    filtered_dims = {d["name"]: d["measured_m"] for d in report["dimensions"]}
    plain_dims = {d["name"]: d["measured_m"] for d in plain["dimensions"]}
    for name in ("length", "width", "height"):
        assert abs(plain_dims[name] - filtered_dims[name]) < 0.005, name
    filtered = np.asarray(o3d.io.read_point_cloud(str(out / "cloud.ply")).points)
    built = np.asarray(o3d.io.read_point_cloud(str(as_built / "cloud.ply")).points)
    assert filtered.shape == built.shape
    moved = np.linalg.norm(filtered - built, axis=1)
    assert np.count_nonzero(moved > 1e-6) > 0
    # Across its plane to the local mean, and with its stretch of the track by that stretch's pose
    # correction (``cloud.denoise.align_to_planes``): by centimetres, not more.
    assert report["cloud"]["denoised"]["aligned_segments"] > 0
    assert float(np.percentile(moved, 99)) < 0.15
