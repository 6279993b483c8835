"""How well the back end's pose-graph edges agree with the truth on a simulated single-rover survey.

For one world and seed, runs the SLAM with the keyframe graph recorded and prints, against the
true path at the keyframes' scan stamps: the ATE of the graph and of the front end alone, the
error and squared Mahalanobis error χ² = eᵀΩe of every loop edge and of every front-end motion
edge (χ² of a consistent 3-dof edge averages 3), and the worst edges with the turn rate at their
keyframes — so an over-confident edge, or one made from a distorted scan, shows by name.

    .venv/bin/python bench/slam_edges.py new-building 2 [--worst 8] [--camera 320x240@4]

``--camera`` simulates the webcam's frames too and runs the SLAM on the floor odometry where they
allow it, as the processing does (``bench/slam_sim.py``).
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse
import math

import numpy as np

import roverscan.slam.pipeline as pipeline
from roverscan.config.team import default_team
from roverscan.scoring import absolute_trajectory_error, true_poses_at
from roverscan.sim.camera import CameraSettings
from roverscan.slam import SlamConfig, run_slam
from roverscan.slam.backend import KeyframeGraph
from roverscan.slam.floor_odometry import odometry_for_slam
from roverscan.slam.se2 import relative, wrap_angle
from slam_sim import simulated


class RecordedKeyframeGraph(KeyframeGraph):
    """The back end as run_slam builds it, kept for inspection after the run."""

    last: RecordedKeyframeGraph | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        RecordedKeyframeGraph.last = self


def edge_error(z: np.ndarray, truth_i: np.ndarray, truth_j: np.ndarray) -> np.ndarray:
    """Measurement minus the true relative pose (dx, dy, dψ), in the graph's edge convention."""
    error = z - relative(truth_i, truth_j)
    error[2] = wrap_angle(error[2])
    return error


def main() -> None:
    """Run one survey and print the edge statistics."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("world")
    parser.add_argument("seed", type=int)
    parser.add_argument("--worst", type=int, default=6)
    parser.add_argument("--camera", help="simulate the webcam's frames as WIDTHxHEIGHT@FPS (floor odometry)")
    args = parser.parse_args()
    camera = CameraSettings.parse(args.camera) if args.camera else None
    streams, path = simulated(args.world, args.seed, camera=camera)
    rover = default_team(1)[0]
    mount = rover.horizontal_lidar.mount
    scans = streams.horizontal_scans
    odometry, config, _ = odometry_for_slam(
        streams.odometry, streams.images, streams.camera_info, rover.camera.mount, SlamConfig()
    )
    pipeline.KeyframeGraph = RecordedKeyframeGraph  # type: ignore[misc]
    result = run_slam(scans, odometry, mount, config)
    graph = RecordedKeyframeGraph.last
    assert graph is not None
    front = run_slam(scans, odometry, mount, config.model_copy(update={"loop_closure": False}))
    key_scans = np.array(graph.scan_index)
    truth = true_poses_at(path, result.stamps[key_scans])
    front_poses = result.front_end_poses if result.front_end_poses is not None else result.poses
    turn_rate = np.zeros(len(result.stamps))
    turn_rate[1:] = np.abs(wrap_angle(np.diff(front_poses[:, 2]))) / np.diff(result.stamps)
    ate = absolute_trajectory_error(result.stamps, result.poses, path).ate_rmse_m
    ate_front = absolute_trajectory_error(front.stamps, front.poses, path).ate_rmse_m
    print(
        f"{args.world} seed {args.seed}: {len(key_scans)} keyframes, {len(graph.loops)} loops, "
        f"{graph.loop_searches} searches, {graph.optimizations} optimisations; "
        f"ATE {100 * ate:.1f} cm (front end alone {100 * ate_front:.1f} cm)"
    )
    _, _, _, information, robust = graph.graph._edge_arrays()
    rows = []  # kind, i, j, error, chi2
    motion_information = information[~robust]
    for k, z in enumerate(graph.motions):
        e = edge_error(z, truth[k], truth[k + 1])
        rows.append(("motion", k, k + 1, e, float(e @ motion_information[k] @ e)))
    for loop, omega in zip(graph.loops, information[robust], strict=True):
        e = edge_error(loop.z, truth[loop.candidate], truth[loop.query])
        rows.append(("loop", loop.candidate, loop.query, e, float(e @ omega @ e)))
    for kind in ("motion", "loop"):
        chi2 = np.array([r[4] for r in rows if r[0] == kind])
        errors = np.array([r[3] for r in rows if r[0] == kind])
        if len(chi2) == 0:
            print(f"  {kind} edges: none")
            continue
        distance = 100 * np.hypot(errors[:, 0], errors[:, 1]).mean()
        print(
            f"  {kind} edges: {len(chi2)}, error {distance:.1f} cm / "
            f"{math.degrees(np.abs(errors[:, 2]).mean()):.2f}° mean, χ² mean {chi2.mean():.1f}, "
            f"p95 {np.percentile(chi2, 95):.1f}, max {chi2.max():.1f}"
        )
    print("  worst edges (χ², error, turn rate at the two keyframes):")
    for kind, i, j, e, chi2 in sorted(rows, key=lambda r: -r[4])[: args.worst]:
        rates = [math.degrees(turn_rate[key_scans[n]]) for n in (i, j)]
        print(
            f"    {kind:<6} {i:>4} → {j:<4} χ² {chi2:7.1f}  {100 * math.hypot(e[0], e[1]):5.1f} cm "
            f"{math.degrees(e[2]):6.2f}°  {rates[0]:5.1f} / {rates[1]:5.1f} °/s"
        )


if __name__ == "__main__":
    main()
