"""Benchmark of the 2D SLAM on the two real SICK logs with synthesised drifting wheel odometry.

Prints, per log and for the SLAM and the odometry it started from, the relative pose error in the
manner of Kümmerle et al. 2009 (mean ± std of translation and rotation error) over consecutive
scan pairs and over "loop" pairs (closer than 1.5 m in the reference but more than 60 scans apart),
the ATE after rigid alignment, throughput (scans/s of CPU time) and peak memory (tracemalloc) of the
SLAM.
The reference is the log's corrected pose, itself an estimate (not surveyed ground truth).

    .venv/bin/python bench/slam_carmen.py [--logs DIR] [--scans N]
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse
import math
import time
import tracemalloc
from pathlib import Path

import numpy as np

from roverscan.config.rover import Mount
from roverscan.session.carmen import read_carmen
from roverscan.slam import run_slam
from roverscan.slam.evaluation import (
    SICK_LOG_CONFIG,
    OdometryDriftModel,
    absolute_trajectory_error,
    consecutive_pairs,
    drifting_odometry,
    loop_pairs,
    relative_pose_errors,
)

LOGS = ("aces-corrected.log.gz", "freiburg-079-corrected.log.gz")


def describe(label: str, poses: np.ndarray, reference: np.ndarray, loops: np.ndarray) -> str:
    """One line of errors for a trajectory against the reference."""
    t, r = relative_pose_errors(poses, reference, consecutive_pairs(len(poses)))
    lt, lr = relative_pose_errors(poses, reference, loops)
    ate = absolute_trajectory_error(poses, reference)
    loop_text = (
        f"{lt.mean():.3f} ± {lt.std():.3f} m, {math.degrees(lr.mean()):.2f} ± {math.degrees(lr.std()):.2f}°"
        if len(loops)
        else "none"
    )
    return (
        f"  {label:<9} consecutive {t.mean():.4f} ± {t.std():.4f} m, "
        f"{math.degrees(r.mean()):.3f} ± {math.degrees(r.std()):.3f}° | loops {loop_text} | "
        f"ATE rms {math.sqrt(float((ate**2).mean())):.3f} m"
    )


def main() -> None:
    """Run both logs and print the table."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--logs", type=Path, default=Path("/work/shared/datasets"))
    parser.add_argument("--scans", type=int, default=0, help="use only the first N scans of each log")
    args = parser.parse_args()
    model = OdometryDriftModel()
    print(f"odometry drift model: {model}")
    for name in LOGS:
        log = read_carmen(args.logs / name)
        scans = log.scans[: args.scans] if args.scans else log.scans
        reference = log.reference[: len(scans)]
        stamps = np.array([s.stamp for s in scans])
        odometry = drifting_odometry(stamps, reference, model)
        odometry_poses = np.array([(o.x, o.y, o.yaw) for o in odometry])
        loops = loop_pairs(reference)
        tracemalloc.start()
        started = time.perf_counter()
        result = run_slam(scans, odometry, Mount(), SICK_LOG_CONFIG)
        elapsed = time.perf_counter() - started
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        # Throughput without the tracer's overhead, in CPU time (the machine is shared).
        started = time.process_time()
        run_slam(scans, odometry, Mount(), SICK_LOG_CONFIG)
        untraced = time.process_time() - started
        print(f"{name}: {len(scans)} scans, {len(loops)} loop pairs")
        print(describe("SLAM", result.poses, reference, loops))
        print(describe("odometry", odometry_poses, reference, loops))
        print(
            f"  {len(scans) / untraced:.0f} scans/s of CPU time ({len(scans) / elapsed:.0f} traced, wall), "
            f"peak memory {peak / 1e6:.1f} MB, map {result.grid.probabilities.shape} at "
            f"{result.grid.resolution} m, degeneracy median {np.median(result.degeneracy[1:]):.2f}"
        )


if __name__ == "__main__":
    main()
