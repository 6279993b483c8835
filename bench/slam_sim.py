"""ATE of the 2D SLAM on simulated single-rover surveys of every built-in world and a few seeds.

Prints, per world and seed, the SLAM's ATE (rms after rigid alignment against the true path at the
scan stamps) with the pose-graph back end, without it (front end only), and of the wheel odometry,
plus the loop closures found and the throughput (scans per second of CPU time; the first run is
preceded by an untimed one, so no row counts the process's start-up — numba loading the compiled
kernels, ~0.3–0.7 s once, as ``roverscan bench slam`` times a second run). The SLAM's ATE is
also split into its along-track and cross-track parts (rms of the aligned position error along and
across the true heading): along-track error is position lost along a corridor's axis (wheel slip
where nothing faces the travel), cross-track error is mostly heading error carried forward.

``--slip-bound`` also prints, per run, what the wheel slip alone costs where the scans see nothing
that faces the travel (from the truth; no SLAM involved): every scan whose returns include none on
a surface facing the odometry's direction (``pipeline.facing_returns``) is "blind", and there the
position along the travel is taken as the odometry's step times one constant scale; everywhere
else it is exact, and across the travel it is exact throughout. With the scale of the steps the
online calibration can use (≥ ``scale_calibration_min_returns`` facing returns on the scan and the
one before, true / odometry length over them), the bound is what a calibrated dead reckoning
through the blind scans costs at best; with the blind scans' own true / odometry length, only the
slip's wander within and between the blind stretches is left (the simulator's slip wanders by 1 %
with a 3 s correlation time, sim/motion.py). Positions once lost along the travel are not found
again: what lies ahead is new map, and no loop closes along the corridors.

The webcam's frames are simulated as the simulator's default (320 × 240 at 4 fps, ~25 ms each to
render: a survey's 600–1450 frames in 15–35 s; ``--camera WxH@FPS`` for others) and the SLAM runs
as the processing does, on the wheel odometry rescaled by the slip the floor views show
(``slam.floor_odometry``) wherever the frames allow it; one more line per run says how many pairs
of frames were used. ``--wheels`` renders almost no frames and runs the SLAM on the wheels'
odometry alone (as on frames too coarse for the floor views, e.g. ``--camera 160x120@2``). The
odometry column stays the wheels'. The last line gives the mean ATE and the runs within 3 cm.

    .venv/bin/python bench/slam_sim.py [--worlds corridor,academic-block] [--seeds 1,2,3] [--slip-bound]
        [--camera 640x480@10 | --wheels]
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse
import pickle
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from roverscan.config.rover import Mount
from roverscan.config.team import default_team
from roverscan.scoring import absolute_trajectory_error, align_se2, true_poses_at
from roverscan.session.records import LaserScan, Odometry, RoverStreams, TruePath
from roverscan.sim.camera import CameraSettings
from roverscan.sim.scenario import simulate_survey
from roverscan.sim.world import World, load_world
from roverscan.slam import SlamConfig, SlamResult, run_slam
from roverscan.slam.deskew import mount_pose_array
from roverscan.slam.floor_odometry import odometry_for_slam
from roverscan.slam.pipeline import facing_returns, odometry_track, scan_to_base
from roverscan.slam.se2 import relative

WORLDS = ("corridor", "featureless-corridor", "academic-block", "new-building")
CACHE = Path(tempfile.gettempdir()) / "roverscan-slam-sim"


def at_speed(world: World, speed_mps: float) -> World:
    """The world with every route driven at ``speed_mps``."""
    teams = []
    for team in world.teams:
        routes = [route.model_copy(update={"speed_mps": speed_mps}) for route in team.rovers]
        teams.append(team.model_copy(update={"rovers": routes}))
    return world.model_copy(update={"teams": teams})


def simulated(
    world_name: str, seed: int, speed_mps: float | None = None, camera: CameraSettings | None = None
) -> tuple[RoverStreams, TruePath]:
    """The first rover's streams and true path (cached between runs, keyed by world, seed, the
    speed every route is driven at when ``speed_mps`` is given — the world's own speeds without —
    and the webcam's frames when ``camera`` is given; without, almost none are rendered)."""
    CACHE.mkdir(exist_ok=True)
    speed = "" if speed_mps is None else f"-{speed_mps:.3f}mps"
    frames = "" if camera is None else f"-camera{camera.text}"
    cached = CACHE / f"{world_name}{speed}{frames}-{seed}.pickle"
    if cached.exists():
        streams, path = pickle.loads(cached.read_bytes())
        return streams, path
    rover = default_team(1)[0]
    world = load_world(world_name) if speed_mps is None else at_speed(load_world(world_name), speed_mps)
    survey = simulate_survey(world, [rover], seed, camera=camera or CameraSettings(fps=0.01))
    streams = survey.streams[rover.id]
    path = survey.truth.paths[rover.id]
    cached.write_bytes(pickle.dumps((streams, path)))
    return streams, path


def along_cross_track_rms(stamps: np.ndarray, poses: np.ndarray, path: TruePath) -> tuple[float, float]:
    """rms (m) of the position error after the ATE's rigid alignment, split along and across the
    true heading at each stamp (the two add up in quadrature to the ATE)."""
    inside = (stamps >= path.t[0]) & (stamps <= path.t[-1])
    truth = true_poses_at(path, stamps[inside])
    estimated = poses[inside, :2]
    rotation, translation = align_se2(estimated, truth[:, :2])
    error = estimated @ rotation.T + translation - truth[:, :2]
    heading = np.stack([np.cos(truth[:, 2]), np.sin(truth[:, 2])], axis=-1)
    along = np.einsum("ij,ij->i", error, heading)
    cross = heading[:, 0] * error[:, 1] - heading[:, 1] * error[:, 0]
    return float(np.sqrt(np.mean(along**2))), float(np.sqrt(np.mean(cross**2)))


@dataclass(frozen=True)
class ScoredRun:
    """One SLAM run on a simulated survey, scored against its true path."""

    result: SlamResult
    ate_m: float  # with the back end
    front_ate_m: float  # the front end alone (loop_closure=False)
    along_m: float  # the ATE's parts along and across the true heading (the back end's run)
    cross_m: float
    cpu_s: float  # CPU time of the run with the back end


def scored_run(
    scans: list[LaserScan], odometry: list[Odometry] | None, mount: Mount, config: SlamConfig, path: TruePath
) -> ScoredRun:
    """The SLAM with ``config`` and its front end alone on the same input, both scored."""
    started = time.process_time()
    result = run_slam(scans, odometry, mount, config)
    cpu_s = time.process_time() - started
    front = run_slam(scans, odometry, mount, config.model_copy(update={"loop_closure": False}))
    along, cross = along_cross_track_rms(result.stamps, result.poses, path)
    return ScoredRun(
        result,
        absolute_trajectory_error(result.stamps, result.poses, path).ate_rmse_m,
        absolute_trajectory_error(front.stamps, front.poses, path).ate_rmse_m,
        along,
        cross,
        cpu_s,
    )


def slip_bound(streams: RoverStreams, path: TruePath, config: SlamConfig) -> tuple[float, float, float]:
    """(share of blind scans, bound ATE (m) with the calibrating steps' scale, bound ATE (m) with
    the blind scans' own scale): see the module's docstring."""
    mount = default_team(1)[0].horizontal_lidar.mount
    mount_pose = mount_pose_array(mount.x_m, mount.y_m, mount.yaw)
    all_stamps = np.array([s.stamp for s in streams.horizontal_scans])
    inside = np.flatnonzero((all_stamps >= path.t[0]) & (all_stamps <= path.t[-1]))
    stamps = all_stamps[inside]
    truth = true_poses_at(path, stamps)
    track = odometry_track(streams.odometry)
    if track is None:
        raise SystemExit("the simulated survey recorded no odometry")
    odometry = track.at(stamps)
    count = len(stamps)
    facing = np.zeros(count, dtype=np.intp)
    odometry_length = np.zeros(count)  # of the step into each scan
    true_length = np.zeros(count)  # the true step's part along the odometry's direction
    for j in range(1, count):
        step = relative(odometry[j - 1], odometry[j])
        length = float(np.hypot(step[0], step[1]))
        if length < 1e-3:
            continue
        direction = step[:2] / length
        true_step = relative(truth[j - 1], truth[j])
        odometry_length[j] = length
        true_length[j] = float(true_step[0] * direction[0] + true_step[1] * direction[1])
        scan = streams.horizontal_scans[inside[j]]
        points = scan_to_base(scan, mount_pose, config.min_range_m, min(config.max_range_m, scan.range_max))
        facing[j] = facing_returns(points.points, direction)
    blind = (facing == 0) & (odometry_length > 0)
    seen = facing >= config.scale_calibration_min_returns
    calibrating = seen & np.concatenate([[False], seen[:-1]])

    def bound(scale: float) -> float:
        shift = np.cumsum(np.where(blind, scale * odometry_length - true_length, 0.0))
        estimate = truth.copy()
        estimate[:, 0] += shift * np.cos(truth[:, 2])
        estimate[:, 1] += shift * np.sin(truth[:, 2])
        return absolute_trajectory_error(stamps, estimate, path).ate_rmse_m

    def ratio(steps: np.ndarray) -> float:
        return float(true_length[steps].sum() / odometry_length[steps].sum()) if np.any(steps) else 1.0

    return float(np.mean(blind)), bound(ratio(calibrating)), bound(ratio(blind))


def add_frames_arguments(parser: argparse.ArgumentParser) -> None:
    """``--camera WxH@FPS`` (default: the simulator's frames) or ``--wheels`` (almost none)."""
    frames = parser.add_mutually_exclusive_group()
    frames.add_argument(
        "--camera",
        default=CameraSettings().text,
        help="the webcam's frames as WIDTHxHEIGHT@FPS (default: the simulator's, %(default)s); the SLAM "
        "runs on the odometry rescaled on the floor views where they allow it, as the processing does",
    )
    frames.add_argument(
        "--wheels", action="store_true", help="render almost no frames: the SLAM on the wheels alone"
    )


def frames_of(args: argparse.Namespace) -> CameraSettings | None:
    """The frames ``simulated`` renders for the parsed ``add_frames_arguments``."""
    return None if args.wheels else CameraSettings.parse(args.camera)


def main() -> None:
    """Run every world and seed and print one line each."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--worlds", default=",".join(WORLDS))
    parser.add_argument("--seeds", default="1,2,3")
    parser.add_argument(
        "--slip-bound", action="store_true", help="also print the slip's cost in blind scans (truth)"
    )
    add_frames_arguments(parser)
    args = parser.parse_args()
    camera = frames_of(args)
    rover = default_team(1)[0]
    print(
        f"{'world':<22}{'seed':>5}{'scans':>7}{'SLAM':>9}{'front end':>11}"
        f"{'odometry':>10}{'loops':>7}{'scans/s':>9}{'along':>8}{'cross':>8}"
    )
    warmed = False
    ates: list[float] = []
    for world_name in args.worlds.split(","):
        for seed in (int(s) for s in args.seeds.split(",")):
            streams, path = simulated(world_name, seed, camera=camera)
            scans, wheels = streams.horizontal_scans, streams.odometry
            odometry, config, floor = odometry_for_slam(
                wheels, streams.images, streams.camera_info, rover.camera.mount, SlamConfig()
            )
            if not warmed:  # the process's first run also loads the compiled kernels: not timed
                run_slam(scans, odometry, rover.horizontal_lidar.mount, config)
                warmed = True
            run = scored_run(scans, odometry, rover.horizontal_lidar.mount, config, path)
            ates.append(run.ate_m)
            odo = np.array([(o.x, o.y, o.yaw) for o in wheels])
            odo_stamps = np.array([o.stamp for o in wheels])
            ate_odo = absolute_trajectory_error(odo_stamps, odo, path).ate_rmse_m
            print(
                f"{world_name:<22}{seed:>5}{len(scans):>7}{100 * run.ate_m:>7.1f}cm"
                f"{100 * run.front_ate_m:>9.1f}cm{100 * ate_odo:>8.1f}cm{len(run.result.loop_closures):>7}"
                f"{len(scans) / run.cpu_s:>9.0f}{100 * run.along_m:>6.1f}cm{100 * run.cross_m:>6.1f}cm"
            )
            if floor is not None and camera is not None:
                used = (
                    f"{floor.pairs_used} of {floor.pairs} pairs of frames, slip scale {floor.scale_min:.3f}–"
                    f"{floor.scale_max:.3f}"
                    if floor.reason is None
                    else f"not used: {floor.reason}"
                )
                print(f"{'':<27}floor odometry: {used}")
            if args.slip_bound:
                blind, calibrated, own = slip_bound(streams, path, SlamConfig())
                print(
                    f"{'':<27}slip bound: {100 * blind:.0f} % of scans blind; ATE {100 * calibrated:.1f} cm "
                    f"with the calibrating steps' scale, {100 * own:.1f} cm with their own"
                )
    within = sum(ate <= 0.03 for ate in ates)
    print(f"mean SLAM ATE {100 * np.mean(ates):.2f} cm; {within} of {len(ates)} runs within 3 cm")


if __name__ == "__main__":
    main()
