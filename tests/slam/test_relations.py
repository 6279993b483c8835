"""Relations files of the Freiburg SLAM evaluation set (``[FIXED] t1 t2 x y z roll pitch yaw``):
read, matched to the scans by stamp, scored like the built-in pairs; bad lines and stamps outside
the log counted; `roverscan bench slam --relations` with and without a reference."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from rosbags.rosbag1 import Writer as Ros1Writer
from rosbags.typesys import Stores, get_typestore
from shared_logs import shared_log
from slam_synthetic import room_segments, static_pose, synthetic_scan
from test_slam_inputs import FIRST_NS, PERIOD_NS, laser_message, room_ranges
from typer.testing import CliRunner, Result

from roverscan.cli import app
from roverscan.errors import RoverscanError
from roverscan.session.carmen import read_carmen
from roverscan.slam.evaluation import (
    consecutive_pairs,
    drifting_odometry,
    loop_pairs,
    match_relations,
    read_relations,
    relation_errors,
    relative_pose_errors,
    write_relations,
)

ACES = shared_log("aces-corrected.log.gz")


def moving_log(path: Path, count: int = 12) -> tuple[Path, np.ndarray, np.ndarray]:
    """A CARMEN log of a robot driving and turning slowly in the test room, its stored poses the
    truth; returns the path, the stamps and the poses."""
    stamps = 1000.25 + np.arange(count)
    poses = np.stack([0.1 * np.arange(count), 0.02 * np.arange(count), 0.03 * np.arange(count)], axis=-1)
    lines = []
    for stamp, pose in zip(stamps, poses, strict=True):
        ranges = synthetic_scan(room_segments(), static_pose(pose), 0.0, samples=181).ranges
        text = " ".join(f"{r:.3f}" if np.isfinite(r) else "50.0" for r in ranges)
        x, y, yaw = pose
        lines.append(f"FLASER 181 {text} {x} {y} {yaw} {x} {y} {yaw} {stamp:.6f} host {stamp:.6f}")
    path.write_text("\n".join(lines) + "\n")
    return path, stamps, poses


@pytest.mark.skipif(not ACES.exists(), reason="the shared ACES log is not on this machine")
@pytest.mark.parametrize("keyword", [True, False])
def test_aces_relations_from_its_reference_agree_with_the_built_in_pairs(
    tmp_path: Path, keyword: bool
) -> None:
    log = read_carmen(ACES)
    stamps = np.array([s.stamp for s in log.scans])
    odometry = drifting_odometry(stamps, log.reference)
    trajectory = np.array([(o.x, o.y, o.yaw) for o in odometry])
    pairs = np.concatenate([consecutive_pairs(len(stamps)), loop_pairs(log.reference)])
    path = tmp_path / "aces.relations"
    write_relations(path, stamps, log.reference, pairs)
    if not keyword:  # Cartographer's reading of the same files: no leading FIXED
        path.write_text("".join(line[len("FIXED ") :] + "\n" for line in path.read_text().splitlines()))
    relations = read_relations(path)
    assert relations.lines == len(pairs) == 439 + 615 and relations.bad_lines == 0
    match = match_relations(stamps, relations)
    assert (match.exact, match.nearest, match.unmatched, match.same_scan) == (len(pairs), 0, 0, 0)
    t, r = relation_errors(stamps, trajectory, match)
    t_ref, r_ref = relative_pose_errors(trajectory, log.reference, pairs)
    # Written to 1e-9 m and rad: the same errors pair by pair.
    np.testing.assert_allclose(t, t_ref, atol=1e-7)
    np.testing.assert_allclose(r, r_ref, atol=1e-7)
    assert 0.01 < t[:439].mean() < 0.03 and t[439:].mean() > 1.0  # drifting odometry: loops far off


def test_malformed_lines_are_counted_and_an_unreadable_file_is_one_error(tmp_path: Path) -> None:
    path = tmp_path / "r.relations"
    path.write_text(
        "# t1 t2 x y z roll pitch yaw\n\n"
        "FIXED 1.0 2.0 0.5 0.1 0 0 0 0.2\n"
        "FIXED 1.0 2.0 0.5\n"  # truncated
        "FIXED a b c d e f g h\n"
        "2.0 3.0 nan 0 0 0 0 0\n"
        "2.0 3.0 0.4 0 0 0 0 7.0\n"  # yaw wrapped to (-π, π]
    )
    relations = read_relations(path)
    assert relations.lines == 5 and relations.bad_lines == 3
    assert relations.first_bad.startswith("line 4:")
    np.testing.assert_allclose(relations.deltas, [[0.5, 0.1, 0.2], [0.4, 0.0, 7.0 - 2 * math.pi]])
    path.write_text("FIXED 1 2 3\nnot a relation\n")
    with pytest.raises(RoverscanError, match="no readable relation"):
        read_relations(path)
    with pytest.raises(RoverscanError, match="does not exist"):
        read_relations(tmp_path / "missing.relations")


def test_stamps_near_a_scan_are_interpolated_and_far_ones_left_out() -> None:
    stamps = np.array([0.0, 1.0, 2.0, 3.0])
    poses = np.stack([stamps * 0.5, np.zeros(4), np.zeros(4)], axis=-1)  # 0.5 m/s straight on
    from roverscan.slam.evaluation import Relations

    relations = Relations(
        first=np.array([0.0, 0.95, 1.0, -0.5, 5.0, 1.0]),
        second=np.array([2.0, 2.05, 1.02, 1.0, 6.0, 3.0]),
        deltas=np.array([[1.0, 0, 0], [0.55, 0, 0], [0.0, 0, 0], [0.75, 0, 0], [0.5, 0, 0], [1.0, 0, 0]]),
        lines=6,
        bad_lines=0,
    )
    match = match_relations(stamps, relations, tolerance_s=0.1)
    # Kept: the exact one, 0.95 → 2.05 (interpolated), 1.0 → 3.0; left out: both at scan 1,
    # one stamp 0.5 s before the log, both after it.
    assert (match.exact, match.nearest, match.same_scan, match.unmatched) == (2, 1, 1, 2)
    assert match.max_offset_s == pytest.approx(0.05)
    t, r = relation_errors(stamps, poses, match)
    np.testing.assert_allclose(t, 0.0, atol=1e-12)
    np.testing.assert_allclose(r, 0.0, atol=1e-12)
    assert match_relations(stamps, relations, tolerance_s=0.01).nearest == 0


def test_bench_slam_scores_relations_as_the_built_in_pairs(tmp_path: Path) -> None:
    log, stamps, poses = moving_log(tmp_path / "m.log")
    relations = tmp_path / "m.relations"
    write_relations(relations, stamps, poses, consecutive_pairs(len(stamps)))
    with open(relations, "a") as f:
        f.write("FIXED 1.0 2.0\n")  # malformed
        f.write(f"FIXED {stamps[0]:.6f} {stamps[-1] + 60:.6f} 1 0 0 0 0 0\n")  # past the log's end
    result = CliRunner().invoke(
        app, ["bench", "slam", str(log), "--no-memory", "--relations", str(relations)]
    )
    assert result.exit_code == 0, result.output
    rows = {line.split("  ")[1].strip(): line for line in result.output.splitlines() if "pairs" in line}
    consecutive, scored = rows["SLAM consecutive"], rows["SLAM relations"]
    assert "11 pairs" in scored and scored.split("pairs")[1].startswith(consecutive.split("pairs")[1])
    assert "squared" in scored
    assert "1 relation(s) with a stamp farther than 0.1 s" in result.output
    assert "1 malformed relation line(s)" in result.output
    # The log's own odometry, the relations alone as the reference.
    result = CliRunner().invoke(
        app,
        ["bench", "slam", str(log), "--no-memory", "--no-synthetic-odometry", "--relations", str(relations)],
    )
    assert result.exit_code == 0, result.output
    assert "the relations alone" in result.output and "SLAM relations" in result.output
    assert "SLAM consecutive" not in result.output


def said(result: Result) -> str:
    """What a command printed, and the one-line error the entry point prints for it."""
    error = result.exception
    assert error is None or isinstance(error, (RoverscanError, SystemExit)), error
    return result.output + (str(error) if error else "")


def test_bench_slam_without_a_reference_says_what_to_give(tmp_path: Path) -> None:
    typestore = get_typestore(Stores.ROS1_NOETIC)
    bag = tmp_path / "run.bag"
    with Ros1Writer(bag) as writer:
        connection = writer.add_connection("/scan", "sensor_msgs/msg/LaserScan", typestore=typestore)
        for k, ranges in enumerate(room_ranges(5)):
            ns = FIRST_NS + k * PERIOD_NS
            message = laser_message(typestore, ns, ranges, ros1=True)
            writer.write(connection, ns, typestore.serialize_ros1(message, "sensor_msgs/msg/LaserScan"))
    runner = CliRunner()
    result = runner.invoke(app, ["bench", "slam", str(bag), "--no-memory"])
    assert result.exit_code != 0 and "Traceback" not in result.output
    assert "--relations" in said(result)
    relations = tmp_path / "r.relations"
    t0 = FIRST_NS / 1e9
    relations.write_text(f"FIXED {t0:.6f} {t0 + 0.4:.6f} 0 0 0 0 0 0\n")
    result = runner.invoke(app, ["bench", "slam", str(bag), "--no-memory", "--relations", str(relations)])
    assert result.exit_code != 0 and "--no-synthetic-odometry" in said(result)
    result = runner.invoke(
        app,
        ["bench", "slam", str(bag), "--no-memory", "--no-synthetic-odometry", "--relations", str(relations)],
    )
    assert result.exit_code == 0, result.output
    assert "no odometry" in result.output and "1 pairs" in result.output
    # Every relation outside the log: one line, no traceback.
    relations.write_text(f"FIXED {t0 + 100:.6f} {t0 + 101:.6f} 0 0 0 0 0 0\n")
    result = runner.invoke(
        app,
        ["bench", "slam", str(bag), "--no-memory", "--no-synthetic-odometry", "--relations", str(relations)],
    )
    assert result.exit_code != 0 and "Traceback" not in result.output
    assert "none of the 1 relations" in said(result)


def test_a_log_without_odom_lines_takes_the_laser_lines_odometry(tmp_path: Path) -> None:
    log, stamps, poses = moving_log(tmp_path / "m.log")
    carmen = read_carmen(log)
    assert len(carmen.odometry) == len(stamps)
    np.testing.assert_allclose([o.stamp for o in carmen.odometry], stamps)
    np.testing.assert_allclose([(o.x, o.y, o.yaw) for o in carmen.odometry], poses)
    # With an ODOM stream that stream is the odometry.
    text = log.read_text() + "ODOM 5.0 6.0 0.1 0 0 0 1000.500000 host 1000.500000\n"
    log.write_text(text)
    odometry = read_carmen(log).odometry
    assert len(odometry) == 1 and odometry[0].x == 5.0
