"""Whether two trees of roverscan give the same SLAM poses bit for bit on the shared logs.

Run once per tree (``PYTHONPATH=TREE/host``), each writing its results into its own directory,
then compare the two directories:

    PYTHONPATH=/tmp/wt/host .venv/bin/python bench/slam_same_poses.py write /tmp/poses_head
    .venv/bin/python bench/slam_same_poses.py write /tmp/poses_new
    .venv/bin/python bench/slam_same_poses.py compare /tmp/poses_head /tmp/poses_new

``write`` runs the SLAM as ``roverscan bench slam`` does (``config_for``; synthesised odometry
with the seeds given, and the log's own odometry) and writes for each run the TUM trajectory
(``roverscan slam``'s format) and the poses, front-end poses, loop closures (keyframes and
their measured poses) and the occupancy map as arrays (``.npz``). ``compare`` says for each run
whether the arrays and the TUM text are identical, and the largest difference where they are
not; it exits 1 if any run differs.
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse
import sys
from pathlib import Path

import numpy as np

from roverscan.slam.cli import _open_input, config_for, write_tum
from roverscan.slam.evaluation import OdometryDriftModel, drifting_odometry
from roverscan.slam.pipeline import run_slam

DATASETS = Path(__file__).resolve().parents[1].parent / "shared" / "datasets"
LOGS = ("aces-corrected.log.gz", "freiburg-079-corrected.log.gz")


def runs(seeds: list[int | None], own: bool) -> list[tuple[str, int | None, bool]]:
    """(log, seed, synthetic) for every run: each log with each seed, and its own odometry."""
    out = [(log, seed, True) for log in LOGS for seed in seeds]
    if own:
        out += [(log, None, False) for log in LOGS]
    return out


def name_of(log: str, seed: int | None, synthetic: bool) -> str:
    stem = log.split("-")[0]
    return f"{stem}_{'own' if not synthetic else 'seed' + str(seed if seed is not None else 'default')}"


def write(directory: Path, datasets: Path, seeds: list[int | None], own: bool) -> None:
    directory.mkdir(parents=True, exist_ok=True)
    for log, seed, synthetic in runs(seeds, own):
        data = _open_input(datasets / log)
        config = config_for(data)
        odometry = data.odometry
        if synthetic:
            assert data.reference is not None
            model = OdometryDriftModel() if seed is None else OdometryDriftModel(seed=seed)
            odometry = drifting_odometry(np.array([s.stamp for s in data.scans]), data.reference, model)
        result = run_slam(data.scans, odometry or None, data.lidar_mount, config)
        name = name_of(log, seed, synthetic)
        write_tum(directory / f"{name}.tum", data.stamp_texts, result.poses)
        np.savez(
            directory / f"{name}.npz",
            poses=result.poses,
            front_end_poses=result.front_end_poses,
            keyframe_scans=result.keyframe_scans,
            map=result.grid.probabilities,
            map_origin=np.array(result.grid.origin, dtype=np.float64),
            loops=np.array(
                [(c.candidate, c.query, *c.z) for c in result.loop_closures], dtype=np.float64
            ).reshape(-1, 5),
        )
        print(f"{name}: {len(result.poses)} poses, {len(result.loop_closures)} loops", flush=True)


def compare(first: Path, second: Path) -> int:
    differing = 0
    names = sorted(p.stem for p in first.glob("*.npz"))
    if not names:
        print(f"no results in {first}")
        return 1
    for name in names:
        other = second / f"{name}.npz"
        if not other.exists():
            print(f"{name}: missing in {second}")
            differing += 1
            continue
        a, b = np.load(first / f"{name}.npz"), np.load(other)
        same_text = (first / f"{name}.tum").read_bytes() == (second / f"{name}.tum").read_bytes()
        notes = []
        for key in a.files:
            if a[key].shape != b[key].shape:
                notes.append(f"{key} shape {a[key].shape} vs {b[key].shape}")
            elif not np.array_equal(a[key], b[key]):
                notes.append(f"{key} differs by up to {np.abs(a[key] - b[key].astype(np.float64)).max():.3g}")
        if notes or not same_text:
            differing += 1
            print(f"{name}: DIFFERENT ({'; '.join(notes) or 'TUM text only'})")
        else:
            print(f"{name}: the same bit for bit ({len(a['poses'])} poses, {len(a['loops'])} loops)")
    return 1 if differing else 0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    w = sub.add_parser("write", help="run the SLAM and write the results into DIR")
    w.add_argument("directory", type=Path)
    w.add_argument("--datasets", type=Path, default=DATASETS)
    w.add_argument(
        "--seeds", default="default,1,6", help="odometry seeds, comma-separated ('default' for the model's)"
    )
    w.add_argument("--no-own", action="store_true", help="leave out the runs on the logs' own odometry")
    c = sub.add_parser("compare", help="compare the results in two directories")
    c.add_argument("first", type=Path)
    c.add_argument("second", type=Path)
    args = parser.parse_args()
    if args.command == "write":
        seeds = [None if s == "default" else int(s) for s in args.seeds.split(",")]
        write(args.directory, args.datasets, seeds, not args.no_own)
    else:
        sys.exit(compare(args.first, args.second))


if __name__ == "__main__":
    main()
