"""ATE of the 2D SLAM when the built-in single-rover routes are driven at other speeds.

The built-in routes all run at 0.25 m/s, so every other bench measures the SLAM at one speed. This
one drives each world's one-rover route at each speed given (the rover's limit is 0.3 m/s), with
the same seeds, and prints per run the SLAM's ATE (rms after rigid alignment against the true path
at the scan stamps), the front end's alone (``loop_closure=False``) and the SLAM's error split along
and across the true heading (as ``bench/slam_sim.py``); then per speed the mean ATE and the runs
within 3 cm. A slower rover takes more scans per metre (5.5 revolutions a second whatever its
speed), so what depends on the number of scans rather than on the distance shows here.

    .venv/bin/python bench/slam_speeds.py [--speeds 0.12,0.18,0.25] [--worlds corridor,new-building]
        [--camera WxH@FPS | --wheels]
        [--seeds 1,2,3]

The webcam's frames are the simulator's default (``--camera WxH@FPS`` for others) and the SLAM runs
as the processing does, on the odometry rescaled on the floor views where they allow it
(``bench/slam_sim.py``); ``--wheels`` renders almost no frames and runs it on the wheels' odometry
alone (``bench/slam_sim.py --wheels``). Simulated sessions are cached as
``bench/slam_sim.py``'s (roverscan-slam-sim in the temporary directory), keyed by world, speed and
seed.
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse

import numpy as np

from roverscan.config.team import default_team
from roverscan.slam import SlamConfig
from roverscan.slam.floor_odometry import odometry_for_slam
from slam_sim import WORLDS, add_frames_arguments, frames_of, scored_run, simulated


def main() -> None:
    """Run every world, speed and seed; print one line each and a summary per speed."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--speeds", default="0.12,0.18,0.25", help="comma-separated, m/s (at most 0.3)")
    parser.add_argument("--worlds", default=",".join(WORLDS))
    parser.add_argument("--seeds", default="1,2,3")
    add_frames_arguments(parser)
    args = parser.parse_args()
    camera = frames_of(args)
    speeds = [float(s) for s in args.speeds.split(",")]
    if any(not 0 < s <= 0.3 for s in speeds):
        raise SystemExit(f"--speeds: every speed must be in (0, 0.3] m/s, got {args.speeds}")
    rover = default_team(1)[0]
    mount = rover.horizontal_lidar.mount
    print(
        f"{'speed':>6} {'world':<22}{'seed':>5}{'scans':>7}{'SLAM':>9}{'front end':>11}"
        f"{'along':>8}{'cross':>8}"
    )
    summary: dict[float, list[float]] = {s: [] for s in speeds}
    for speed in speeds:
        for world_name in args.worlds.split(","):
            for seed in (int(s) for s in args.seeds.split(",")):
                streams, path = simulated(world_name, seed, speed, camera)
                scans = streams.horizontal_scans
                odometry, config, _ = odometry_for_slam(
                    streams.odometry, streams.images, streams.camera_info, rover.camera.mount, SlamConfig()
                )
                run = scored_run(scans, odometry, mount, config, path)
                summary[speed].append(run.ate_m)
                print(
                    f"{speed:>6.2f} {world_name:<22}{seed:>5}{len(scans):>7}{100 * run.ate_m:>7.2f}cm"
                    f"{100 * run.front_ate_m:>9.2f}cm{100 * run.along_m:>6.2f}cm{100 * run.cross_m:>6.2f}cm",
                    flush=True,
                )
    print()
    for speed, ates in summary.items():
        values = np.array(ates)
        print(
            f"{speed:.2f} m/s: mean ATE {100 * values.mean():.2f} cm over {values.size} runs, "
            f"{int(np.count_nonzero(values <= 0.03))} within 3 cm, largest {100 * values.max():.2f} cm"
        )


if __name__ == "__main__":
    main()
