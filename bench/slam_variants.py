"""Generalisation stress of the 2D SLAM on variants of the two shared SICK logs, made in memory.

Real logs differ from the two shared ones in scanner, rate and odometry. Each variant changes one
thing of a log and runs the SLAM with the settings `roverscan bench slam` would pick for it
(`slam.cli.config_for`, which looks only at the scans' reach):

- `base`: the log as it is (synthetic odometry, docs/slam.md "Synthetic odometry model");
- `beams/2`, `beams/4`: every 2nd / 4th beam (Freiburg 361 → 181 → 91, ACES 180 → 90 → 45);
- `range8`, `range5.6`: readings beyond 8 m / 5.6 m become no-return, the scanner's reach that
  (Hokuyo UTM-class / URG-04LX-class scanners);
- `every2`, `every4`: every 2nd / 4th scan only (bigger steps between scans);
- `noise2.5`: the synthetic odometry 2.5× noisier (5 %/m, 5 %/rad, 0.025 rad/m, 2.5 % scale and
  turn-scale error, 0.01 rad/m heading bias);
- `turns`: turns err 25 %/rad (σ) and 10 % (scale) instead of 2 % and 1 %, as the shared logs'
  own wheel odometry errs in turns on the spot (ACES: 10–24° in 35–46° turns);
- `bias0.02`: a heading bias of 0.02 rad/m instead of 0.004 (1.1°/m);
- `skip200`: the first 200 scans dropped (the map starts elsewhere, mid-run);
- `raw-odom`: the log's own `ODOM` stream as the odometry (no synthesis).

Prints per variant: scans, keyframes, loops closed, consecutive and loop-pair errors (Kümmerle et
al. 2009, mean of |t| and |ψ|; loop pairs < 1.5 m apart in the reference, > 60 scans apart), CPU
time, and which targets (≤ 0.02 m and ≤ 0.3° consecutive, ≤ 0.05 m loops) are missed. A failure
(exception) is printed as such and the run goes on.

    .venv/bin/python bench/slam_variants.py [--logs DIR] [--only aces,freiburg]
        [--variants base,beams/2,...] [--odometry-seed S]
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse
import dataclasses
import math
import time
import traceback
from collections.abc import Callable
from pathlib import Path

import numpy as np

from roverscan.session.inputs import SlamInput, open_slam_input
from roverscan.session.records import LaserScan, Odometry
from roverscan.slam import run_slam
from roverscan.slam.cli import config_for
from roverscan.slam.evaluation import (
    OdometryDriftModel,
    consecutive_pairs,
    drifting_odometry,
    loop_pairs,
    relative_pose_errors,
)

LOGS = {"aces": "aces-corrected.log.gz", "freiburg": "freiburg-079-corrected.log.gz"}


@dataclasses.dataclass
class Variant:
    """A log changed in one way: its scans, reference and odometry."""

    data: SlamInput
    reference: np.ndarray
    odometry: list[Odometry]


def decimate_beams(scan: LaserScan, step: int) -> LaserScan:
    keep = slice(None, None, step)
    return dataclasses.replace(
        scan,
        angles=scan.angles[keep],
        ranges=scan.ranges[keep],
        intensities=scan.intensities[keep],
        time_offsets=scan.time_offsets[keep],
    )


def cap_range(scan: LaserScan, reach: float) -> LaserScan:
    ranges = np.where(scan.ranges > reach, np.inf, scan.ranges)
    return dataclasses.replace(scan, ranges=ranges, range_max=min(scan.range_max, reach))


def make_variant(data: SlamInput, name: str, model: OdometryDriftModel) -> Variant:
    """The variant ``name`` of a log read by open_slam_input (its stored poses the reference)."""
    assert data.reference is not None
    scans, reference = list(data.scans), data.reference
    drift = model
    if name.startswith("beams/"):
        scans = [decimate_beams(s, int(name.split("/")[1])) for s in scans]
    elif name.startswith("range"):
        scans = [cap_range(s, float(name[len("range") :])) for s in scans]
    elif name.startswith("every"):
        step = int(name[len("every") :])
        scans, reference = scans[::step], reference[::step]
    elif name.startswith("skip"):
        first = int(name[len("skip") :])
        scans, reference = scans[first:], reference[first:]
    elif name == "noise2.5":
        drift = dataclasses.replace(
            model,
            sigma_translation_per_m=0.05,
            sigma_rotation_per_rad=0.05,
            sigma_rotation_per_m=0.025,
            scale_error=0.025,
            turn_scale_error=0.025,
            heading_bias_rad_per_m=0.01,
        )
    elif name == "turns":
        drift = dataclasses.replace(model, sigma_rotation_per_rad=0.25, turn_scale_error=0.1)
    elif name == "bias0.02":
        drift = dataclasses.replace(model, heading_bias_rad_per_m=0.02)
    elif name not in ("base", "raw-odom"):
        raise SystemExit(f"unknown variant {name}")
    stamps = np.array([s.stamp for s in scans])
    odometry = data.odometry if name == "raw-odom" else drifting_odometry(stamps, reference, drift)
    changed = dataclasses.replace(data, scans=scans, reference=reference, stamp_texts=[])
    return Variant(changed, reference, odometry)


def score(variant: Variant, run: Callable[[Variant], object]) -> str:
    """Run the SLAM on a variant and describe its errors in one row."""
    started = time.process_time()
    try:
        result = run(variant)
    except Exception as exc:  # a failure is a result here
        return f"FAILED after {time.process_time() - started:.1f} s: {exc!r}\n{traceback.format_exc()}"
    cpu = time.process_time() - started
    poses = result.poses  # type: ignore[attr-defined]
    reference = variant.reference
    t, r = relative_pose_errors(poses, reference, consecutive_pairs(len(poses)))
    loops = loop_pairs(reference)
    lt, _ = relative_pose_errors(poses, reference, loops)
    missed = []
    if t.mean() > 0.02:
        missed.append("t")
    if math.degrees(r.mean()) > 0.3:
        missed.append("deg")
    if len(loops) and lt.mean() > 0.05:
        missed.append("loops")
    loop_text = f"{lt.mean():7.4f} m ({len(loops):>6})" if len(loops) else "   none          "
    return (
        f"{len(poses):>5} {len(result.keyframe_scans):>5} {len(result.loop_closures):>4}  "  # type: ignore[attr-defined]
        f"{t.mean():.4f} m {math.degrees(r.mean()):.3f}°  {loop_text}  {cpu:6.2f} s  "
        f"{'missed: ' + ', '.join(missed) if missed else 'met'}"
    )


VARIANTS = (
    "base",
    "beams/2",
    "beams/4",
    "range8",
    "range5.6",
    "every2",
    "every4",
    "noise2.5",
    "turns",
    "bias0.02",
    "skip200",
    "raw-odom",
)


def main() -> None:
    """Print the table of every log and variant."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--logs", type=Path, default=Path(__file__).resolve().parents[2] / "shared" / "datasets"
    )
    parser.add_argument("--only", default="aces,freiburg")
    parser.add_argument("--variants", default=",".join(VARIANTS))
    parser.add_argument("--odometry-seed", type=int, default=OdometryDriftModel().seed)
    args = parser.parse_args()
    model = OdometryDriftModel(seed=args.odometry_seed)
    print(f"odometry seed {model.seed}; columns: scans keyframes loops-closed consecutive loop-pairs CPU")
    for key in args.only.split(","):
        data = open_slam_input(args.logs / LOGS[key])
        for name in args.variants.split(","):
            variant = make_variant(data, name, model)
            config = config_for(variant.data)

            def run(v: Variant, config=config):  # type: ignore[no-untyped-def]
                return run_slam(v.data.scans, v.odometry, v.data.lidar_mount, config)

            print(f"{key:<9} {name:<9} {score(variant, run)}", flush=True)


if __name__ == "__main__":
    main()
