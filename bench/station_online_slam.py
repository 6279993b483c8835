"""Online SLAM throughput: both rovers of a simulated survey fed scan by scan to `OnlineSlam`.

Simulates a two-rover survey (`simulate_survey`), then feeds every horizontal scan of both rovers
in arrival order to one `OnlineSlam` per rover, each with the odometry readings that arrived
before it, and prints the scans per second of CPU time (both rovers together) against the
2 × 5.5 Hz the lidars deliver, the live map's extent, and each rover's ATE against the true path.

    .venv/bin/python bench/station_online_slam.py --world corridor --seed 1
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse
import time

import numpy as np

from roverscan.config.team import default_team
from roverscan.scoring import absolute_trajectory_error
from roverscan.sim.scenario import simulate_survey
from roverscan.sim.world import load_world
from roverscan.slam.online import OnlineSlam

ARRIVING_HZ = 2 * 5.5


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--world", default="corridor")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--rovers", type=int, default=2)
    args = parser.parse_args()
    team = default_team(args.rovers)
    survey = simulate_survey(load_world(args.world), team, args.seed)
    streams = survey.streams
    slams = {c.id: OnlineSlam(c.horizontal_lidar.mount) for c in team}
    arrivals = sorted(
        (
            (scan.stamp, rover_id, k)
            for rover_id, s in streams.items()
            for k, scan in enumerate(s.horizontal_scans)
        ),
    )
    next_odometry = dict.fromkeys(streams, 0)
    cpu = 0.0
    for stamp, rover_id, k in arrivals:
        odometry = streams[rover_id].odometry
        start = next_odometry[rover_id]
        end = start
        while end < len(odometry) and odometry[end].stamp <= stamp + 0.18:  # what arrived by the scan's end
            end += 1
        next_odometry[rover_id] = end
        started = time.process_time()
        slams[rover_id].add_scan(streams[rover_id].horizontal_scans[k], odometry[start:end])
        cpu += time.process_time() - started
    rate = len(arrivals) / cpu
    print(
        f"{args.world}, seed {args.seed}, {args.rovers} rovers: {len(arrivals)} scans in {cpu:.1f} s CPU = "
        f"{rate:.0f} scans/s ({rate / ARRIVING_HZ:.0f}x the {ARRIVING_HZ:.0f} scans/s arriving; "
        f"{100 * ARRIVING_HZ / rate:.1f} % of one core)"
    )
    for rover_id, slam in slams.items():
        grid = slam.grid
        rows, cols = np.asarray(grid.probabilities).shape
        known = int(np.sum(np.abs(np.asarray(grid.probabilities) - 0.5) > 1e-6))
        ate = absolute_trajectory_error(slam.stamps, slam.poses, survey.truth.paths[rover_id])
        print(
            f"  {rover_id}: {slam.scans} scans, "
            f"map {cols * grid.resolution:.1f} x {rows * grid.resolution:.1f} m "
            f"({known} cells observed, {slam.map_updates} updates), ATE rms {ate.ate_rmse_m * 100:.1f} cm"
        )


if __name__ == "__main__":
    main()
