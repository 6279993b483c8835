"""The featureless 60 m corridor: how far the rover drove, by the SLAM with and without odometry.

Along two straight parallel walls the scans cannot tell how far the rover moved (the scan
Hessian is singular along the axis, reported as ``degeneracy`` ≈ 0); the SLAM then leans on the
wheel odometry, its length scale calibrated online where the end walls are in reach (shown
with and without that calibration; the wheels alone, no floor views: ``bench/slam_sim.py`` gives
the SLAM on the floor odometry of the simulator's default frames). The corridor length is
measured as the largest distance of any pose from the first one (the rover starts 1 m from the
west end wall and stops 1 m from the east one), against the same on the true path; the ATE is
after rigid alignment.

The slip bound (from the truth) is what the best use of the odometry could reach: the position
along the travel exact wherever an end wall is within the lidar's reach (the scans do fix it
there, at best), and between those stretches the odometry's path length times one constant scale,
the position across the travel exact. With the scale the blind stretch's own slip had, the bound
is the error of the odometry's wander alone; with the slip over both in-reach stretches, the best
any estimate from the scans of the run can do; with the slip over the first in-reach stretch,
what an online estimate knows when it enters the blind stretch. The simulator's slip wanders by
1 % with a 3 s correlation time (sim/motion.py), so the blind stretch's slip differs from the
others' by a few tenths of a per cent, different on every seed.

    .venv/bin/python bench/slam_featureless.py [--seeds 1,2,3]
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse

import numpy as np

from roverscan.config.team import default_team
from roverscan.scoring import absolute_trajectory_error, true_poses_at
from roverscan.session.records import RoverStreams, TruePath
from roverscan.sim.world import load_world
from roverscan.slam import SlamConfig, run_slam
from roverscan.slam.pipeline import odometry_track
from slam_sim import simulated

WORLD = "featureless-corridor"


def extent(positions: np.ndarray) -> float:
    """Largest distance of any position (N, 2) from the first."""
    return float(np.max(np.hypot(*(positions - positions[0]).T)))


def end_wall_faces() -> tuple[float, float]:
    """x of the corridor's west and east interior faces (its outer wall's extent less half its
    thickness)."""
    wall = load_world(WORLD).walls[0]
    xs = [p[0] for p in wall.points]
    return min(xs) + wall.thickness_m / 2, max(xs) - wall.thickness_m / 2


def path_length(positions: np.ndarray) -> np.ndarray:
    """Cumulative path length (N,) along positions (N, 2), 0 at the first."""
    return np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(positions, axis=0).T))])


def slip_bound(
    streams: RoverStreams, path: TruePath, reach_m: float
) -> dict[str, tuple[float, float, float]]:
    """Per choice of the blind stretch's scale ("blind stretch", "both in reach", "first in
    reach"): the scale (true / odometry length), the bound's ATE (m) and its length error (share)
    — see the module's docstring."""
    stamps = np.array([s.stamp for s in streams.horizontal_scans])
    stamps = stamps[(stamps >= path.t[0]) & (stamps <= path.t[-1])]
    truth = true_poses_at(path, stamps)
    track = odometry_track(streams.odometry)
    if track is None:
        raise SystemExit("the simulated survey recorded no odometry")
    travelled = path_length(track.at(stamps)[:, :2])
    true_travelled = path_length(truth[:, :2])
    west, east = end_wall_faces()
    x = truth[:, 0]
    enter = int(np.argmax(x > west + reach_m))  # the west wall leaves the lidar's reach
    leave = int(np.argmax(x > east - reach_m))  # the east wall comes into reach
    last = len(x) - 1

    def ratio(a: int, b: int) -> float:
        return float((true_travelled[b] - true_travelled[a]) / (travelled[b] - travelled[a]))

    scales = {
        "blind stretch": ratio(enter, leave),
        "both in reach": float(
            (true_travelled[enter] + true_travelled[last] - true_travelled[leave])
            / (travelled[enter] + travelled[last] - travelled[leave])
        ),
        "first in reach": ratio(0, enter),
    }
    true_length = extent(truth[:, :2])
    bounds = {}
    for name, scale in scales.items():
        along = true_travelled.copy()
        blind = slice(enter, leave + 1)
        along[blind] = true_travelled[enter] + scale * (travelled[blind] - travelled[enter])
        along[leave + 1 :] += along[leave] - true_travelled[leave]
        shift = along - true_travelled
        estimate = truth.copy()
        estimate[:, 0] += shift * np.cos(truth[:, 2])
        estimate[:, 1] += shift * np.sin(truth[:, 2])
        ate = absolute_trajectory_error(stamps, estimate, path).ate_rmse_m
        bounds[name] = (scale, ate, (extent(estimate[:, :2]) - true_length) / true_length)
    return bounds


def main() -> None:
    """Print, per seed, the length error and ATE with odometry and with scan matching alone."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", default="1,2,3")
    args = parser.parse_args()
    rover = default_team(1)[0]
    mount = rover.horizontal_lidar.mount
    print(
        f"{'seed':>4} {'true m':>8} | {'with odometry':^24} | {'odometry, no scale calibration':^30} | "
        f"{'scan matching only':^24} | degenerate"
    )
    for seed in (int(s) for s in args.seeds.split(",")):
        streams, path = simulated("featureless-corridor", seed)
        scans = streams.horizontal_scans
        with_odometry = run_slam(scans, streams.odometry, mount, SlamConfig())
        uncalibrated = run_slam(scans, streams.odometry, mount, SlamConfig(odometry_scale_calibration=False))
        scan_only = run_slam(scans, None, mount, SlamConfig())
        truth = true_poses_at(path, with_odometry.stamps)
        true_length = extent(truth[:, :2])
        cells = []
        for result in (with_odometry, uncalibrated, scan_only):
            length = extent(result.poses[:, :2])
            ate = absolute_trajectory_error(result.stamps, result.poses, path).ate_rmse_m
            cells.append(f"{100 * (length - true_length) / true_length:+7.2f} %  ATE {100 * ate:6.1f} cm")
        degenerate = float(np.mean(with_odometry.degeneracy[1:] < 0.05))
        print(
            f"{seed:>4} {true_length:8.2f} | {cells[0]:^24} | {cells[1]:^30} | {cells[2]:^24} | "
            f"{100 * degenerate:.0f} % of scans"
        )
        reach = rover.horizontal_lidar.spec.range_max_m
        bounds = slip_bound(streams, path, reach)
        print(
            f"     slip bound (end walls within {reach:.0f} m exact, constant scale between): "
            + "; ".join(
                f"{name} {scale:.4f}: ATE {100 * ate:.1f} cm, {100 * length:+.2f} %"
                for name, (scale, ate, length) in bounds.items()
            )
        )


if __name__ == "__main__":
    main()
