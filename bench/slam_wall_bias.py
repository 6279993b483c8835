"""The grid match's heading bias on a leg driven close along a wall, with the map at the true poses.

The three-rover new-building survey's r3 drives south 1.2 m from the room's east wall, turns, and
drives its 5.6 m leg west 0.5 m from the south wall, the east wall behind it (docs/slam.md, "Known
weaknesses"). Here the rover's own scans are drawn into the map at the TRUE poses (de-skewed with
the true poses' velocity, the odometry in fast turns, as the front end does), and every scan of
the leg, and the 40 before it, is matched from its true pose, with the odometry prior at the true
pose (its information from the odometry increment) or without it (``--no-prior``). Prints the
match's mean heading change per scan on the leg and before it, and its mean position change in
the world frame; with ``--cells`` the map levels' probabilities across the east wall at the
leg's start; with ``--slam`` the real run's worst heading error on the leg (SLAM and truth both
anchored at the first scan).

Variants of the map the matcher reads (measurement only; the run's own map is not changed):
``--behind-unknown`` the cells behind the east wall's face read as unknown (0.5) on the two finest
levels; ``--evidence`` every cell read as max(0, 2p − 1) (unknown and free alike 0);
``--lattice-shift DX,DY`` the map's cells moved by (DX, DY) m against the world;
``--first-scan-frame`` the map drawn in the frame of the first scan's true pose, as the SLAM's own
map is (positions then in that frame).

    .venv/bin/roverscan simulate --world new-building --rovers 3 --seed 7 --out /tmp/nb3_s7
    .venv/bin/python bench/slam_wall_bias.py /tmp/nb3_s7 [/tmp/nb3_s1 ...] [--cells] [--slam]
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse
from collections.abc import Callable
from pathlib import Path

import numpy as np

from roverscan.scoring import true_poses_at
from roverscan.session.reader import SessionReader
from roverscan.sim.world import load_world, wall_slabs
from roverscan.slam import SlamConfig, run_slam
from roverscan.slam.deskew import mount_pose_array
from roverscan.slam.grid import LogOddsGrid
from roverscan.slam.pipeline import (
    deskewed_returns,
    map_update_due,
    match_with_prior,
    new_map_levels,
    odometry_information,
    odometry_track,
    scan_weights,
    update_map,
)
from roverscan.slam.se2 import log_pose, relative, wrap_angle

ROVER = "r3"
BEFORE = 40  # scans matched before the leg (the end of the way south and the turn)


def leg_of(truth: np.ndarray) -> tuple[int, int]:
    """The first run of scans heading west (within 2°) within 0.7 m of the south wall (y = 0)."""
    west = (np.abs(wrap_angle(truth[:, 2] - np.pi)) < np.radians(2.0)) & (truth[:, 1] < 0.7)
    first = int(np.flatnonzero(west)[0])
    end = first
    while end + 1 < len(truth) and west[end + 1]:
        end += 1
    return first, end + 1


def east_wall_face(world_name: str, x: float, y: float) -> tuple[float, float, float]:
    """The west face x of the nearest north-south wall east of (x, y), and its extent in y."""
    best = None
    for slab in wall_slabs(load_world(world_name)):
        if abs(slab.a[0] - slab.b[0]) > 1e-9 or slab.a[0] <= x:
            continue
        y0, y1 = sorted((float(slab.a[1]), float(slab.b[1])))
        if y0 - 0.5 <= y <= y1 and (best is None or slab.a[0] < best[0]):
            best = (float(slab.a[0]) - slab.thickness / 2, y0, y1)
    if best is None:
        raise SystemExit("no wall east of the leg's start")
    return best


def behind_face(face_x: float, y0: float, y1: float) -> Callable[[LogOddsGrid], np.ndarray]:
    def read(grid: LogOddsGrid) -> np.ndarray:
        p = grid.probability.copy()
        if grid.resolution < 0.15:  # the two finest levels; the coarsest holds the face in one cell
            res = grid.resolution
            xs = grid.origin[0] + (np.arange(p.shape[1]) + 0.5) * res
            ys = grid.origin[1] + (np.arange(p.shape[0]) + 0.5) * res
            columns = np.flatnonzero((xs - res / 2 >= face_x - 1e-9) & (xs < face_x + 0.3))
            rows = np.flatnonzero((ys > y0) & (ys < y1))
            p[np.ix_(rows, columns)] = 0.5
        return p

    return read


def evidence(grid: LogOddsGrid) -> np.ndarray:
    return np.clip(2.0 * grid.probability - 1.0, 0.0, 1.0)


def measure(session: Path, args: argparse.Namespace) -> None:
    reader = SessionReader(session)
    truth_file = reader.ground_truth()
    if truth_file is None:
        raise SystemExit(f"{session}: no ground truth (a simulated session is needed)")
    streams = reader.streams(ROVER)
    mount_config = reader.rover_config(ROVER).horizontal_lidar.mount
    mount = mount_pose_array(mount_config.x_m, mount_config.y_m, mount_config.yaw)
    scans = streams.horizontal_scans
    stamps = np.array([s.stamp for s in scans])
    truth = true_poses_at(truth_file.paths[ROVER], stamps)
    first, end = leg_of(truth)
    face_x, wall_y0, wall_y1 = east_wall_face(truth_file.world, truth[first, 0], truth[first, 1])
    if args.first_scan_frame:
        # The map in the frame of the first scan's true pose, as the run's own map (its cells lie
        # otherwise against the walls); the positions are then in that frame.
        if args.cells or args.behind_unknown:
            raise SystemExit("--cells and --behind-unknown read the map in the world frame")
        truth = np.array([relative(truth[0], pose) for pose in truth])
    config = SlamConfig()
    track = odometry_track(streams.odometry)
    assert track is not None
    odometry = track.at(stamps)
    shift = np.array([float(v) for v in args.lattice_shift.split(",")])
    levels = new_map_levels(config, (float(shift[0]), float(shift[1])))
    read: Callable[[LogOddsGrid], np.ndarray] | None = None
    if args.behind_unknown:
        read = behind_face(face_x, wall_y0, wall_y1)
    elif args.evidence:
        read = evidence
    last_update = None
    heading: dict[str, list[float]] = {"leg": [], "before": []}
    moved: list[tuple[float, float]] = []
    for k in range(end):
        twist = np.zeros(3)
        if k >= 2:  # the true poses' velocity, as the front end takes that of its last two poses
            twist = log_pose(relative(truth[k - 2], truth[k - 1])) / (stamps[k - 1] - stamps[k - 2])
        scan_points, points = deskewed_returns(scans[k], mount, config, track, twist, k >= 2)
        if k >= max(1, first - BEFORE):
            increment = relative(odometry[k - 1], odometry[k])
            information = None if args.no_prior else odometry_information(increment, config)
            kept = [grid.probability for grid in levels]
            if read is not None:
                for grid in levels:
                    grid.probability = np.ascontiguousarray(read(grid), dtype=np.float32)
            result = match_with_prior(
                levels,
                scans[k],
                scan_points,
                points,
                truth[k],
                information,
                config,
                search=False,
                robust=False,
                weights=scan_weights(scans[k], scan_points, config),
            )
            for grid, probability in zip(levels, kept, strict=True):
                grid.probability = probability
            turned = float(np.degrees(wrap_angle(result.pose[2] - truth[k, 2])))
            heading["leg" if k >= first else "before"].append(turned)
            if k >= first:
                moved.append((result.pose[0] - truth[k, 0], result.pose[1] - truth[k, 1]))
        if k == first and args.cells:
            print_cells(levels, face_x, wall_y0, wall_y1)
        if len(points) and map_update_due(last_update, truth[k], config):
            update_map(levels, truth[k], points, scan_points.beam_order, scan_points.sample_count, mount)
            last_update = truth[k].copy()
    leg = np.array(heading["leg"])
    shift_mm = 1000 * np.mean(moved, axis=0)
    print(
        f"{session.name}: leg scans {first}–{end - 1} ({end - first}), east wall face x = {face_x:.3f} m; "
        f"grid heading {leg.mean():+.3f} ± {leg.std():.3f}°/scan on the leg, "
        f"{np.mean(heading['before']):+.3f}° over the {BEFORE} scans before; "
        f"position on the leg {shift_mm[0]:+.1f} / {shift_mm[1]:+.1f} mm (x / y)"
    )
    if args.slam:
        slam = run_slam(scans, streams.odometry, mount_config, config)
        error = np.degrees(wrap_angle((slam.poses[:, 2] - slam.poses[0, 2]) - (truth[:, 2] - truth[0, 2])))
        print(
            f"  SLAM heading error on the leg: worst {error[first:end].min():+.2f}°, at its end "
            f"{error[end - 1]:+.2f}°; run rms {np.sqrt(np.mean(error**2)):.2f}°"
        )


def print_cells(levels: list[LogOddsGrid], face_x: float, y0: float, y1: float) -> None:
    """Each level's probabilities across the wall face (columns: cell centres' x) at a few y."""
    for index, grid in enumerate(levels):
        res = grid.resolution
        xs = grid.origin[0] + (np.arange(grid.probability.shape[1]) + 0.5) * res
        ys = grid.origin[1] + (np.arange(grid.probability.shape[0]) + 0.5) * res
        columns = np.flatnonzero((xs > face_x - 3.5 * res) & (xs < face_x + 2.5 * res))
        print(f"  level {index} ({res:.2f} m), cell centres x: " + " ".join(f"{x:6.3f}" for x in xs[columns]))
        for y in np.arange(np.ceil(y0) + 0.3, y1, 1.0):
            row = int(np.argmin(np.abs(ys - y)))
            print(f"    y {ys[row]:5.2f}: " + " ".join(f"{grid.probability[row, c]:6.3f}" for c in columns))


def main() -> None:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("sessions", nargs="+", type=Path)
    parser.add_argument("--no-prior", action="store_true")
    parser.add_argument("--behind-unknown", action="store_true")
    parser.add_argument("--evidence", action="store_true")
    parser.add_argument("--lattice-shift", default="0,0")
    parser.add_argument("--first-scan-frame", action="store_true")
    parser.add_argument("--cells", action="store_true")
    parser.add_argument("--slam", action="store_true")
    args = parser.parse_args()
    for session in args.sessions:
        measure(session, args)


if __name__ == "__main__":
    main()
