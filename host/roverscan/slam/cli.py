"""``roverscan slam INPUT --out TRAJ.tum [--map MAP.yaml]`` and ``roverscan bench slam LOG``.

The input's kind is found from its content (session.inputs). The trajectory has one line per
input scan, ``timestamp x y z qx qy qz qw`` (TUM), stamped with that scan's timestamp exactly as
the input gave it; scans the reader had to drop (not later than the scan before) are counted in a
warning. The benchmark scores against a reference (the CARMEN log's stored poses, or a TUM file)
by the relative pose error of Kümmerle et al. 2009 over consecutive and loop pairs.
"""

from __future__ import annotations

import logging
import math
import time
import tracemalloc
from pathlib import Path
from typing import Annotated

import numpy as np
import typer
from numpy.typing import NDArray

from roverscan.errors import RoverscanError
from roverscan.session.inputs import SlamInput, open_slam_input
from roverscan.slam.config import SlamConfig
from roverscan.slam.evaluation import (
    SICK_LOG_CONFIG,
    OdometryDriftModel,
    RelationMatch,
    Relations,
    consecutive_pairs,
    drifting_odometry,
    loop_pairs,
    match_relations,
    read_relations,
    relation_errors,
    relative_pose_errors,
)
from roverscan.slam.floor_odometry import odometry_for_slam
from roverscan.slam.pipeline import SlamResult, run_slam

bench_app = typer.Typer(help="Benchmarks of the processing against references.", no_args_is_help=True)


def config_for(data: SlamInput) -> SlamConfig:
    """SLAM settings for an input: the rover's defaults for short-range lidars (≤ 15 m), and a
    longer reach, a larger initial map and a wider loop search for long-range scanners (SICK logs
    and bags)."""
    reach = float(np.median([s.range_max for s in data.scans]))
    if reach <= 15.0:
        return SlamConfig()
    return SICK_LOG_CONFIG.model_copy(update={"max_range_m": min(reach, SICK_LOG_CONFIG.max_range_m)})


def write_tum(path: Path, stamp_texts: list[str], poses: NDArray[np.float64]) -> None:
    """A TUM trajectory: ``timestamp x y z qx qy qz qw`` per line, z = 0, yaw as a quaternion."""
    try:
        with open(path, "w", encoding="ascii") as f:
            for text, (x, y, yaw) in zip(stamp_texts, poses, strict=True):
                qz, qw = math.sin(yaw / 2), math.cos(yaw / 2)
                f.write(f"{text} {x:.6f} {y:.6f} 0.000000 0.000000 0.000000 {qz:.9f} {qw:.9f}\n")
    except OSError as exc:
        raise RoverscanError(f"cannot write trajectory {path}: {exc.strerror}") from None


def read_tum(path: Path) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Stamps (N,) and planar poses (N, 3) of a TUM trajectory (yaw from the quaternion)."""
    try:
        rows = [
            line.split()
            for line in path.read_text().splitlines()
            if line.strip() and not line.startswith("#")
        ]
        table = np.array(rows, dtype=np.float64)
    except (OSError, ValueError) as exc:
        raise RoverscanError(f"reference {path} is not a readable TUM trajectory ({exc})") from None
    if table.ndim != 2 or table.shape[1] != 8:
        raise RoverscanError(f"reference {path} needs 8 columns per line (timestamp x y z qx qy qz qw)")
    qx, qy, qz, qw = table[:, 4], table[:, 5], table[:, 6], table[:, 7]
    yaw = np.arctan2(2 * (qw * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz))
    return table[:, 0], np.stack([table[:, 1], table[:, 2], yaw], axis=-1)


def slam(
    input: Annotated[Path, typer.Argument(help="Session directory, MCAP, ROS 1/2 bag or CARMEN log.")],
    out: Annotated[Path, typer.Option("--out", help="Trajectory to write (TUM format).")],
    map: Annotated[
        Path | None, typer.Option("--map", help="Occupancy map to write (map_server YAML + PGM).")
    ] = None,
    rover: Annotated[str | None, typer.Option(help="Rover of a session (default: the first).")] = None,
    scan_topic: Annotated[str | None, typer.Option(help="LaserScan topic of a bag.")] = None,
    odometry: Annotated[bool, typer.Option(help="Use the input's odometry as a prior.")] = True,
    loop_closure: Annotated[bool, typer.Option(help="Pose-graph back end with loop closure.")] = True,
    floor: Annotated[
        bool,
        typer.Option(
            help="Rescale a session's wheel odometry by the slip its webcam frames show on the floor "
            "(frames of 320×240 or finer, 4 fps or more), as `roverscan process` does."
        ),
    ] = True,
) -> None:
    """Run the 2D SLAM on a recording and write its trajectory (and map)."""
    data = _open_input(input, rover, scan_topic)
    config = config_for(data).model_copy(update={"loop_closure": loop_closure})
    prior = data.odometry if odometry else None
    if floor and data.camera_mount is not None:
        prior, config, rescaled = odometry_for_slam(
            prior, data.images, data.camera_info, data.camera_mount, config
        )
        if rescaled is not None and rescaled.reason is None:
            typer.echo(
                f"floor odometry: {rescaled.pairs_used} of {rescaled.pairs} pairs of frames, wheels' travel "
                f"{rescaled.travel_wheels_m:.2f} m -> {rescaled.travel_corrected_m:.2f} m",
                err=True,
            )
        elif rescaled is not None:
            typer.echo(f"floor odometry not used: {rescaled.reason}", err=True)
    started = time.perf_counter()
    result = run_slam(data.scans, prior, data.lidar_mount, config)
    elapsed = time.perf_counter() - started
    write_tum(out, data.stamp_texts, result.poses)
    if map is not None:
        result.grid.to_pgm_yaml(map)
    typer.echo(
        f"{data.kind}: {len(data.scans)} scans in {elapsed:.1f} s "
        f"({len(data.scans) / max(elapsed, 1e-9):.0f}/s), "
        f"{len(result.keyframe_scans)} keyframes, {len(result.loop_closures)} loop closures -> {out}"
    )


def _open_input(path: Path, rover: str | None = None, scan_topic: str | None = None) -> SlamInput:
    """The input read and cleaned, its warnings printed one ``warning:`` line each on stderr. The
    readers also log them (for callers of the library); with no handler configured the logging
    module would print each a second time, so their loggers get one that drops them here."""
    for name in ("roverscan.session.inputs", "roverscan.session.carmen"):
        logger = logging.getLogger(name)
        if not any(isinstance(h, logging.NullHandler) for h in logger.handlers):
            logger.addHandler(logging.NullHandler())
    data = open_slam_input(path, rover, scan_topic)
    for line in data.warnings():
        typer.echo(f"warning: {line}", err=True)
    return data


def _errors_line(
    label: str, poses: NDArray[np.float64], reference: NDArray[np.float64], pairs: NDArray[np.intp]
) -> str:
    t, r = relative_pose_errors(poses, reference, pairs)
    return _stats_line(label, t, r)


def _stats_line(label: str, t: NDArray[np.float64], r: NDArray[np.float64], squared: bool = False) -> str:
    """Mean ± std of the translation (m) and rotation (°) errors; with ``squared`` also those of
    their squares (m², °²), the two figures Kümmerle et al. 2009 publish."""
    if len(t) == 0:
        return f"  {label:<24} no pairs"
    line = (
        f"  {label:<24} {len(t):>7} pairs  {t.mean():.4f} ± {t.std():.4f} m   "
        f"{math.degrees(r.mean()):.3f} ± {math.degrees(r.std()):.3f}°"
    )
    if squared:
        t2, r2 = t**2, np.degrees(r) ** 2
        line += f"   squared {t2.mean():.6f} ± {t2.std():.6f} m², {r2.mean():.4f} ± {r2.std():.4f} °²"
    return line


def relations_report(
    relations_path: Path, relations: Relations, match: RelationMatch, log_stamps: NDArray[np.float64]
) -> list[str]:
    """How the relations were matched to the scans, and what was left out (one line each)."""
    lines = [
        f"  relations {relations_path}: {relations.lines} lines, {match.exact + match.nearest} matched "
        f"({match.exact} at scans' own stamps, {match.nearest} within {match.tolerance_s:g} s of a scan, "
        f"pose interpolated; largest offset {match.max_offset_s:.3f} s)"
    ]
    if match.unmatched:
        lines.append(
            f"  warning: {match.unmatched} relation(s) with a stamp farther than {match.tolerance_s:g} s "
            f"from every scan (the log spans {log_stamps[0]:.6f}–{log_stamps[-1]:.6f} s), left out"
        )
    if match.same_scan:
        lines.append(f"  warning: {match.same_scan} relation(s) with both stamps at the same scan, left out")
    if relations.bad_lines:
        lines.append(
            f"  warning: {relations.bad_lines} malformed relation line(s) skipped; "
            f"first: {relations.first_bad}"
        )
    return lines


def run_bench(
    data: SlamInput,
    reference: NDArray[np.float64] | None,
    synthetic_odometry: bool,
    measure_memory: bool,
    config: SlamConfig,
    model: OdometryDriftModel | None = None,
    relations: RelationMatch | None = None,
) -> tuple[SlamResult, list[str]]:
    """Run the SLAM on ``data`` and return the result with the report's lines; ``model`` is the
    drift of the synthesised odometry (default :class:`OdometryDriftModel`). Scored against the
    reference poses (one per scan) over consecutive and loop pairs, and against ``relations``
    (matched to the scans' stamps); at least one of the two must be given."""
    stamps = np.array([s.stamp for s in data.scans])
    model = model or OdometryDriftModel()
    if reference is None and relations is None:
        raise RoverscanError(
            f"{data.path} carries no reference poses: give --relations FILE (relations of the Freiburg SLAM "
            "evaluation set) or --reference TRAJ.tum"
        )
    if synthetic_odometry and reference is None:
        raise RoverscanError(
            f"{data.path} carries no reference poses to synthesise odometry from: run with "
            "--no-synthetic-odometry to use the log's own odometry, scored by --relations"
        )
    if synthetic_odometry:
        assert reference is not None
        odometry = drifting_odometry(stamps, reference, model)
    else:
        odometry = data.odometry
    # The process's first run also loads the compiled kernels from numba's cache (~0.7 s of CPU,
    # once per process, whatever the log's length: a third of ACES's run); the throughput is that
    # of the second run, the first one's CPU time reported beside it.
    cpu_started = time.process_time()
    first = run_slam(data.scans, odometry or None, data.lidar_mount, config)
    first_cpu = time.process_time() - cpu_started
    started = time.perf_counter()
    cpu_started = time.process_time()
    result = run_slam(data.scans, odometry or None, data.lidar_mount, config)
    elapsed = time.perf_counter() - started
    cpu = time.process_time() - cpu_started
    if not np.array_equal(first.poses, result.poses):
        raise RoverscanError("the SLAM gave different poses in two runs on the same input")
    lines = [
        f"{data.path}: {len(data.scans)} scans, {len(result.keyframe_scans)} keyframes, "
        f"{len(result.loop_closures)} loop closures"
    ]
    if synthetic_odometry:
        lines.append(f"  odometry synthesised from the reference: {model}")
    elif odometry:
        lines.append(f"  the input's own odometry: {len(odometry)} readings")
    else:
        lines.append("  warning: the input carries no odometry: the SLAM matched the scans alone")
    odo = np.array([(o.x, o.y, o.yaw) for o in odometry]).reshape(-1, 3)
    odo_stamps = np.array([o.stamp for o in odometry])
    if reference is not None:
        loops = loop_pairs(reference)
        lines.append(
            _errors_line("SLAM consecutive", result.poses, reference, consecutive_pairs(len(stamps)))
        )
        lines.append(_errors_line("SLAM loops (<1.5 m, >60)", result.poses, reference, loops))
        if len(odo) == len(stamps):
            lines.append(_errors_line("odometry consecutive", odo, reference, consecutive_pairs(len(stamps))))
            lines.append(_errors_line("odometry loops", odo, reference, loops))
    if relations is not None:
        t, r = relation_errors(stamps, result.poses, relations)
        lines.append(_stats_line("SLAM relations", t, r, squared=True))
        # The odometry at the relations' times (interpolated between its readings, the first
        # of each stamp kept, out-of-order ones left out as the SLAM does).
        increasing = odo_stamps > np.concatenate([[-np.inf], np.maximum.accumulate(odo_stamps)[:-1]])
        if increasing.sum() > 1:
            odo_match = match_relations(
                odo_stamps[increasing], _relations_of(relations), relations.tolerance_s
            )
            t, r = relation_errors(odo_stamps[increasing], odo[increasing], odo_match)
            lines.append(_stats_line("odometry relations", t, r, squared=True))
    lines.append(
        f"  throughput {len(stamps) / cpu:.0f} scans/s of CPU time ({cpu:.2f} s), "
        f"{len(stamps) / elapsed:.0f} scans/s of wall time ({elapsed:.1f} s); the process's first run "
        f"{len(stamps) / first_cpu:.0f} scans/s of CPU time ({first_cpu:.2f} s, with loading the compiled "
        "kernels)"
    )
    if measure_memory:
        tracemalloc.start()
        run_slam(data.scans, odometry or None, data.lidar_mount, config)
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        lines.append(f"  peak memory of the SLAM {peak / 1e6:.1f} MB (tracemalloc)")
    return result, lines


def _relations_of(match: RelationMatch) -> Relations:
    """The matched relations as relations again (to match them to another time series)."""
    return Relations(match.first, match.second, match.deltas, lines=len(match.deltas), bad_lines=0)


def bench_slam(
    log: Annotated[
        Path, typer.Argument(help="CARMEN log (its stored poses are the reference) or any input.")
    ],
    reference: Annotated[
        Path | None, typer.Option(help="TUM reference, one line per scan (non-CARMEN).")
    ] = None,
    relations: Annotated[
        Path | None,
        typer.Option(
            help="Relations file of the Freiburg SLAM evaluation set ('[FIXED] t1 t2 x y z roll pitch "
            "yaw' per line: the pose at t2 in the frame of the pose at t1), scored as well."
        ),
    ] = None,
    relations_tolerance: Annotated[
        float,
        typer.Option(help="Largest distance (s) of a relation's stamp to a scan's for it to be scored."),
    ] = 0.1,
    synthetic_odometry: Annotated[
        bool, typer.Option(help="Replace the odometry by drifting odometry made from the reference.")
    ] = True,
    memory: Annotated[bool, typer.Option(help="Also measure peak memory (runs the SLAM twice).")] = True,
    loop_closure: Annotated[bool, typer.Option(help="Pose-graph back end with loop closure.")] = True,
    odometry_seed: Annotated[
        int, typer.Option(help="Seed of the synthesised odometry's noise.")
    ] = OdometryDriftModel().seed,
) -> None:
    """Relative pose error (Kümmerle et al. 2009), throughput and peak memory of the SLAM.

    The reference is a TUM file (--reference), else a CARMEN log's stored poses — except with
    --relations and --no-synthetic-odometry, where the relations alone are the reference (a raw
    log such as intel.clf stores uncorrected poses)."""
    data = _open_input(log)
    stamps = np.array([s.stamp for s in data.scans])
    ref: NDArray[np.float64] | None = None
    if reference is not None:
        ref_stamps, ref_poses = read_tum(reference)
        if len(ref_stamps) != len(stamps) or np.abs(ref_stamps - stamps).max() > 1e-3:
            raise RoverscanError(
                f"reference {reference} must have one line per scan of {log}, at the scans' stamps"
            )
        ref = ref_poses
    elif data.reference is not None and (synthetic_odometry or relations is None):
        ref = data.reference
    match = None
    if relations is not None:
        if not relations_tolerance >= 0:
            raise RoverscanError("--relations-tolerance must be ≥ 0 s")
        read = read_relations(relations)
        match = match_relations(stamps, read, relations_tolerance)
        report = relations_report(relations, read, match, stamps)
        if match.exact + match.nearest == 0:
            raise RoverscanError(
                f"none of the {read.lines} relations in {relations} has both stamps within "
                f"{relations_tolerance:g} s of a scan of {log} (its scans span {stamps[0]:.6f}–"
                f"{stamps[-1]:.6f} s, the relations {read.first.min():.6f}–{read.second.max():.6f} s)"
            )
        for line in report[1:]:
            typer.echo(line, err=True)
    config = config_for(data).model_copy(update={"loop_closure": loop_closure})
    model = OdometryDriftModel(seed=odometry_seed)
    _, lines = run_bench(data, ref, synthetic_odometry, memory, config, model, match)
    if match is not None:
        lines.insert(2, report[0])  # after the header and the odometry's line
        if ref is None:
            lines.insert(1, "  reference: the relations alone (the log's stored poses are not used)")
    for line in lines:
        typer.echo(line)


bench_app.command("slam")(bench_slam)
