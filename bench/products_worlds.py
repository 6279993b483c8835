"""Every measured dimension of every built-in world against its truth, one rover per survey.

    nice .venv/bin/python bench/products_worlds.py [--worlds corridor,academic-block]
        [--seeds 7,1] [--cache DIR] [--keep DIR] [--true-poses] [--camera 320x240@4]

Each world is simulated with one rover (its first team's first route) for each seed and processed
by ``process_session``. One table lists every dimension the report scored against the world
(lengths in %, widths, heights and openings in cm; openings matched to the world's doors and
windows by position) and the wall points' RMSE against the true faces, each marked against its
target: length ≤ 0.2 %, width and height ≤ 1 cm, opening width and height ≤ 2 cm, wall RMSE
≤ 1 cm (of the delivered cloud; each run's header line also gives it before the surface filter
of ``roverscan.cloud.denoise`` and what the range noise alone puts on the wall points). A
summary per kind of figure over all runs follows (count within target, mean, standard deviation
and largest error).

``--cache DIR`` keeps the simulated sessions (DIR/WORLD-SEED/session) and each rover's SLAM result
(DIR/WORLD-SEED/slam-ROVER.pkl) and reuses both, so a change of the processing is measured on the
same recordings and the same maps (the 3D cloud is built again from the cached trajectory; delete
the .pkl files to map again with the current SLAM); ``--keep DIR`` keeps each run's products
(DIR/WORLD-SEED/report.json and the rest).

``--camera 320x240@4`` simulates the webcam's frames finely enough for the floor odometry
(docs/slam.md, "Floor odometry"), which ``process_session`` then uses; rendering them adds 15–35 s
a session. Give it a --cache of its own.

``--true-poses`` builds every rover's cloud from its true path (expressed in the SLAM's map frame
by the inverse of the ATE alignment, so the SLAM's 2D map still lines up) instead of the SLAM
trajectory: what is then missed is the products' own error, not the SLAM's (the true path is
read at the recorded sample times: the SLAM's heading fits it best with no time shift).
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse
import pickle
import shutil
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager, nullcontext
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from roverscan import process
from roverscan.config.team import default_team
from roverscan.process import process_session
from roverscan.scoring import DIMENSION_TARGETS, dimension_kind, survey_to_world, true_poses_at
from roverscan.session.reader import SessionReader
from roverscan.sim.camera import CameraSettings
from roverscan.sim.world import load_world

WORLDS = ("corridor", "academic-block", "new-building", "featureless-corridor")

# kind of figure -> (unit, target): the dimensions' targets and the wall points' (one rover).
TARGETS: dict[str, tuple[str, float]] = {**DIMENSION_TARGETS, "wall RMSE": ("cm", 1.0)}


@dataclass
class Figure:
    """One measured figure of one run against its truth."""

    world: str
    seed: int
    name: str
    kind: str  # a key of TARGETS
    measured: float  # metres
    truth: float | None  # metres; None for the wall RMSE
    error: float  # in the kind's unit (signed; the RMSE itself for walls)

    @property
    def within(self) -> bool:
        """Whether the error is within the kind's target."""
        return abs(self.error) <= TARGETS[self.kind][1]


def report_figures(world: str, seed: int, report: dict[str, Any]) -> list[Figure]:
    """The scored figures of one report."""
    figures = []
    for row in report["dimensions"]:
        if "truth_m" not in row:
            continue
        kind = dimension_kind(row["name"])
        if kind not in TARGETS:
            continue
        unit = TARGETS[kind][0]
        err = row["error_pct"] if unit == "%" else 100.0 * row["error_m"]
        figures.append(Figure(world, seed, row["name"], kind, row["measured_m"], row["truth_m"], err))
    quality = report.get("quality", {})
    if "wall_rmse_m" in quality:
        rmse = quality["wall_rmse_m"]
        figures.append(Figure(world, seed, "walls", "wall RMSE", rmse, None, 100.0 * rmse))
    return figures


@contextmanager
def mapping_on_true_poses(session: Path) -> Iterator[None]:
    """While active, ``process_session`` maps every rover of ``session`` with its true path.

    The SLAM still runs (its 2D map bounds the spaces); the true path is then taken into the SLAM's
    map frame by the inverse of the ATE alignment, becomes the rover's trajectory, and the 3D cloud
    is built again with it.
    """
    from roverscan.cloud.build import build_cloud
    from roverscan.slam.se2 import PoseTrack

    truth = SessionReader(session).ground_truth()
    if truth is None:
        raise SystemExit(f"{session}: no ground truth for --true-poses")
    slam_mapping = process.map_rover

    def map_rover_on_true_poses(rover_id: str, config: Any, streams: Any, *args: Any) -> process.RoverMap:
        mapped = slam_mapping(rover_id, config, streams, *args)
        path = truth.paths[rover_id]
        rotation, translation = survey_to_world(mapped.slam.stamps, mapped.slam.poses, path)
        times = np.asarray(path.t, dtype=np.float64)
        world_poses = true_poses_at(path, times)
        xy = (world_poses[:, :2] - translation) @ rotation  # rotation.T applied to each row
        yaw = world_poses[:, 2] - np.arctan2(rotation[1, 0], rotation[0, 0])
        track = PoseTrack(times, np.column_stack([xy, yaw]))
        slam = replace(mapped.slam, poses=track.at(mapped.slam.stamps), odometry_track=None)
        cloud = build_cloud(streams, config, track.at, voxel_m=mapped.cloud.voxel_m)
        return process.RoverMap(rover_id, config, streams, slam, cloud)

    process.map_rover = map_rover_on_true_poses
    try:
        yield
    finally:
        process.map_rover = slam_mapping


@contextmanager
def slam_cached(directory: Path | None) -> Iterator[None]:
    """While active, each rover's SLAM result is read from ``directory``/slam-ROVER.pkl when there
    (else computed and written there), so the products are compared on the same maps."""
    if directory is None:
        yield
        return
    import roverscan.slam as slam_module

    mapping = process.map_rover
    run_slam = slam_module.run_slam

    def map_rover_cached(rover_id: str, *args: Any) -> process.RoverMap:
        path = directory / f"slam-{rover_id}.pkl"

        def cached_slam(*slam_args: Any, **slam_kwargs: Any) -> Any:
            if path.exists():
                with path.open("rb") as fh:
                    return pickle.load(fh)
            result = run_slam(*slam_args, **slam_kwargs)
            with path.open("wb") as fh:
                pickle.dump(result, fh)
            return result

        slam_module.run_slam = cached_slam  # map_rover imports it from roverscan.slam when called
        try:
            return mapping(rover_id, *args)
        finally:
            slam_module.run_slam = run_slam

    process.map_rover = map_rover_cached
    try:
        yield
    finally:
        process.map_rover = mapping


def run_world(
    world: str,
    seed: int,
    cache: Path | None,
    keep: Path | None,
    true_poses: bool = False,
    camera: CameraSettings | None = None,
) -> tuple[dict[str, Any], float]:
    """Simulate (or reuse a cached session) and process one world; the report and processing CPU s
    (``camera``: the simulated webcam's frames, default ``CameraSettings()``)."""
    from roverscan.cli import run_simulation

    with tempfile.TemporaryDirectory() as tmp:
        run_dir = (keep or Path(tmp)) / f"{world}-{seed}"
        session = (cache or Path(tmp) / "sessions") / f"{world}-{seed}" / "session"
        if not (session / "session.toml").exists() and not any(session.glob("*.mcap")):
            if session.exists():
                shutil.rmtree(session)
            run_simulation(load_world(world), default_team(1), seed, session, True, True, camera)
        if run_dir.exists():
            shutil.rmtree(run_dir)
        cpu = time.process_time()
        with slam_cached(session.parent if cache else None):
            with mapping_on_true_poses(session) if true_poses else nullcontext():
                report = process_session(session, run_dir, force=True)
        return report, time.process_time() - cpu


def print_table(figures: list[Figure]) -> None:
    """One line per figure: measured, truth, error and the verdict against its target."""
    print(f"{'world':22} {'seed':>4}  {'figure':22} {'measured':>10} {'truth':>9} {'error':>10}  target")
    for f in figures:
        unit, target = TARGETS[f.kind]
        truth = f"{f.truth:9.3f}" if f.truth is not None else " " * 9
        verdict = "ok" if f.within else "MISSED"
        print(
            f"{f.world:22} {f.seed:4d}  {f.name:22} {f.measured:10.4f} {truth} "
            f"{f.error:+8.2f}{unit:>2}  ≤ {target:g} {unit} {verdict}"
        )


def print_summary(figures: list[Figure]) -> None:
    """Per kind of figure over every run: how many within target, mean, sd and largest error."""
    print()
    print(f"{'kind':16} {'n':>4} {'within':>7} {'mean':>8} {'sd':>7} {'max |e|':>8}  target")
    for kind, (unit, target) in TARGETS.items():
        errors = np.array([f.error for f in figures if f.kind == kind])
        if errors.size == 0:
            continue
        within = int(np.count_nonzero(np.abs(errors) <= target))
        print(
            f"{kind:16} {errors.size:4d} {within:7d} {errors.mean():+8.2f} {errors.std():7.2f} "
            f"{np.abs(errors).max():8.2f}  ≤ {target:g} {unit}"
        )


def main() -> None:
    """Run every requested world and seed, then print the table and the summary."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--worlds", default=",".join(WORLDS))
    parser.add_argument("--seeds", default="7")
    parser.add_argument(
        "--cache", type=Path, default=None, help="keep and reuse simulated sessions and SLAM results here"
    )
    parser.add_argument("--keep", type=Path, default=None, help="keep each run's products here")
    parser.add_argument(
        "--true-poses", action="store_true", help="build the clouds from the true paths, not the SLAM's"
    )
    parser.add_argument(
        "--camera",
        help="simulate the webcam's frames as WIDTHxHEIGHT@FPS (320x240@4: frames the floor odometry "
        "uses; give it its own --cache, the sessions are cached by world and seed only)",
    )
    args = parser.parse_args()
    camera = CameraSettings.parse(args.camera) if args.camera else None
    figures: list[Figure] = []
    for world in args.worlds.split(","):
        for seed in (int(s) for s in args.seeds.split(",")):
            report, cpu = run_world(world, seed, args.cache, args.keep, args.true_poses, camera)
            ate = report["rovers"][0].get("ate_rmse_m", float("nan"))
            t = report["timings_s"]
            noise = report["cloud"].get("wall_range_noise_rms_m", float("nan"))
            as_built = report.get("quality", {}).get("wall_rmse_as_built_m", float("nan"))
            print(
                f"# {world} seed {seed}: ATE {100 * ate:.1f} cm, processing CPU {cpu:.1f} s "
                f"(segment {t.get('segment', 0):.1f} s, measure {t.get('measure', 0):.1f} s wall), "
                f"wall points' range noise alone {100 * noise:.2f} cm rms, "
                f"wall RMSE before the surface filter {100 * as_built:.2f} cm",
                flush=True,
            )
            figures += report_figures(world, seed, report)
    print_table(figures)
    print_summary(figures)


if __name__ == "__main__":
    main()
