"""The CARMEN reader (beam counts, gzip, bad lines) and whole runs: the ACES regression, the result's
interpolation and map writer, and bad input."""

from __future__ import annotations

import gzip
import logging
import math
from pathlib import Path

import numpy as np
import pytest
from shared_logs import shared_log

from roverscan.config.rover import Mount
from roverscan.errors import RoverscanError
from roverscan.session.carmen import read_carmen
from roverscan.session.records import LaserScan, Odometry
from roverscan.slam import SlamConfig, run_slam
from roverscan.slam.evaluation import (
    SICK_LOG_CONFIG,
    consecutive_pairs,
    drifting_odometry,
    relative_pose_errors,
)
from roverscan.slam.pipeline import residual_sigma

ACES = shared_log("aces-corrected.log.gz")


def flaser(
    n: int, stamp: float, value: float = 2.0, pose: tuple[float, float, float] = (1.0, 2.0, 0.5)
) -> str:
    ranges = " ".join([f"{value:.2f}"] * n)
    x, y, t = pose
    return f"FLASER {n} {ranges} {x} {y} {t} {x} {y} {t} {stamp} host {stamp}"


def write_log(path: Path, lines: list[str]) -> Path:
    text = "\n".join(lines) + "\n"
    if path.suffix == ".gz":
        with gzip.open(path, "wt") as f:
            f.write(text)
    else:
        path.write_text(text)
    return path


@pytest.mark.parametrize("beams", [180, 181, 360, 361])
def test_flaser_beams_span_half_a_circle_whatever_their_count(tmp_path: Path, beams: int) -> None:
    log = read_carmen(write_log(tmp_path / "a.log", [flaser(beams, 1.0), flaser(beams, 2.0)]))
    angles = log.scans[0].angles
    assert len(angles) == beams
    step = math.pi / (beams - 1) if beams % 2 else math.pi / beams
    assert np.allclose(np.diff(angles), step)
    assert np.isclose(angles[0], -angles[-1])  # symmetric about the laser's x axis
    assert angles[-1] - angles[0] + (0 if beams % 2 else step) == pytest.approx(math.pi)
    assert np.allclose(log.reference, [[1.0, 2.0, 0.5]] * 2)


def test_gzip_odometry_robotlaser_and_bad_lines(tmp_path: Path, caplog: pytest.LogCaptureFixture) -> None:
    robot = (
        "ROBOTLASER1 0 -1.5708 3.1416 0.0174533 81.9 0.01 0 181 "
        + " ".join(["3.0"] * 181)
        + " 0 0.5 0.25 0.1 0.5 0.25 0.1 0 0 0.5 0.5 0 3.0 host 3.0"
    )
    lines = [
        "# comment",
        "PARAM robot_use_laser on nohost 0",
        "ODOM 0.1 0.2 0.3 0.4 0.5 0 1.5 host 1.5",
        flaser(180, 1.0),
        "FLASER 180 1.0 2.0",  # truncated
        "ODOM 0.1 nonsense",  # unreadable
        flaser(361, 2.0),
        robot,
    ]
    with caplog.at_level(logging.WARNING):
        log = read_carmen(write_log(tmp_path / "b.log.gz", lines))
    assert [len(s.ranges) for s in log.scans] == [180, 361, 181]
    assert log.bad_lines == 2
    assert "skipped 2" in caplog.text
    assert len(log.odometry) == 1 and log.odometry[0].yaw == pytest.approx(0.3)
    assert log.scans[2].stamp == 3.0
    assert np.allclose(log.reference[2], [0.5, 0.25, 0.1])


def test_a_repeated_maximum_reading_is_no_return(tmp_path: Path) -> None:
    scans = [flaser(180, float(k), value=2.0 + 0.01 * k) for k in range(5)]
    scans.append(flaser(180, 9.0, value=81.91))
    log = read_carmen(write_log(tmp_path / "c.log", scans))
    assert log.no_return_m == pytest.approx(81.91)
    assert np.all(np.isinf(log.scans[-1].ranges)) and np.all(np.isfinite(log.scans[0].ranges))


def test_missing_or_empty_logs_are_one_line_errors(tmp_path: Path) -> None:
    with pytest.raises(RoverscanError, match="does not exist"):
        read_carmen(tmp_path / "missing.log")
    with pytest.raises(RoverscanError, match="no readable FLASER"):
        read_carmen(write_log(tmp_path / "empty.log", ["ODOM 0 0 0 0 0 0 1 host 1"]))


@pytest.mark.skipif(not ACES.exists(), reason="the shared ACES log is not on this machine")
def test_aces_first_300_scans_with_drifting_odometry_stay_within_measured_bounds() -> None:
    log = read_carmen(ACES)
    scans, reference = log.scans[:300], log.reference[:300]
    stamps = np.array([s.stamp for s in scans])
    odometry = drifting_odometry(stamps, reference)
    result = run_slam(scans, odometry, Mount(), SICK_LOG_CONFIG)
    translation, rotation = relative_pose_errors(result.poses, reference, consecutive_pairs(len(scans)))
    # Measured: 0.015 ± 0.012 m and 0.28 ± 0.25° (ACES here moves 0.73 m and 15° between scans);
    # with the rover's range weights (r½ = 2 m, residual σ 0.4) 0.016 m and 0.39 ± 0.36°.
    assert translation.mean() < 0.02
    assert math.degrees(rotation.mean()) < 0.33
    assert result.degeneracy.shape == (300,) and np.all(result.degeneracy[1:] > 0)


def straight_scans(count: int) -> tuple[list[LaserScan], list[Odometry]]:
    """A rover driving along x in a 4 m × 3 m box, with exact odometry at 20 Hz."""
    angles = np.linspace(-math.pi, math.pi, 360, endpoint=False)
    scans = []
    for k in range(count):
        x = 0.05 * k
        c, s = np.cos(angles), np.sin(angles)
        with np.errstate(divide="ignore"):
            tx = np.where(c > 0, (3.0 - x) / c, np.where(c < 0, (-1.0 - x) / c, np.inf))
            ty = np.where(s > 0, 1.5 / s, np.where(s < 0, -1.5 / s, np.inf))
        ranges = np.minimum(tx, ty)
        scans.append(LaserScan(float(k) * 0.2, angles, ranges, np.zeros(360), np.zeros(360)))
    odometry = [Odometry(t, 0.25 * t, 0.0, 0.0) for t in np.arange(0.0, count * 0.2, 0.05)]
    return scans, odometry


def test_pose_at_follows_odometry_between_scans_and_the_map_is_written(tmp_path: Path) -> None:
    scans, odometry = straight_scans(12)
    result = run_slam(scans, odometry, Mount(), SlamConfig())
    assert np.allclose(result.pose_at(result.stamps), result.poses, atol=1e-9)
    halfway = result.pose_at([0.1, 0.3])
    assert np.allclose(halfway[:, 0], 0.5 * (result.poses[[0, 1], 0] + result.poses[[1, 2], 0]), atol=0.01)
    assert abs(result.poses[-1, 0] - 0.55) < 0.03
    pgm = result.grid.to_pgm_yaml(tmp_path / "map.yaml")
    header = pgm.read_bytes()[:2]
    assert header == b"P5" and "resolution: 0.05" in (tmp_path / "map.yaml").read_text()
    without_odometry = run_slam(scans, None, Mount(), SlamConfig())
    assert np.allclose(without_odometry.pose_at(without_odometry.stamps), without_odometry.poses)


def test_bad_input_is_a_one_line_error() -> None:
    with pytest.raises(RoverscanError, match="at least one"):
        run_slam([], None, Mount())
    scans, _ = straight_scans(3)
    scans[2].stamp = scans[1].stamp
    with pytest.raises(RoverscanError, match="scan 2"):
        run_slam(scans, None, Mount())


@pytest.mark.parametrize(
    ("beams", "factor"), [(180, 1.0), (181, 1.0), (360, math.sqrt(2.0)), (361, math.sqrt(2.0))]
)
def test_the_sick_residual_sigma_keeps_the_information_per_degree_of_fan(
    tmp_path: Path, beams: int, factor: float
) -> None:
    log = read_carmen(write_log(tmp_path / "c.log", [flaser(beams, 1.0)]))
    scan = log.scans[0]
    # 180 / 181 beams over 180° are 1° apart (the σ's reference), 360 / 361 half a degree.
    sigma = residual_sigma(scan, SICK_LOG_CONFIG)
    assert sigma == pytest.approx(SICK_LOG_CONFIG.scan_residual_sigma * factor, rel=0.01)
    # The rover's settings take σ as given whatever the spacing.
    assert residual_sigma(scan, SlamConfig()) == SlamConfig().scan_residual_sigma
