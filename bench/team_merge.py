"""Team surveys in every built-in world: the meeting transform (ours and the seed's KF), the merged
map against the true walls, the dimensions, and what merging costs.

    .venv/bin/python bench/team_merge.py [--worlds W ...] [--seed 7]
                                         [--rovers 2[,3]]   (new-building also has 3-rover routes)
                                         [--cache DIR] [--products] [--seeds 7,1,8]
                                         [--camera 320x240@4]   (frames for the floor odometry)

The delivered merged products of every team session (all built-in worlds, 2 rovers, and the new
building with 3), seeds 7, 1 and 8, in one run:

    .venv/bin/python bench/team_merge.py --seeds 7,1,8 --rovers 2,3 --products [--cache DIR]

Per meeting it prints our final estimate's error and the seed's KF's (``merge.pairs`` of
report.json, against the trajectories aligned to the truth): the transform relating the two maps as
wholes through the jointly corrected trajectories, and the corrected trajectories' relation at the
meeting (also with each rover's own SLAM drift taken out: what the meeting itself measured).
The wall RMSE takes each placed rover's cloud into the world through the
reference rover's trajectory alignment — the least-squares fit of its SLAM positions onto its true
path, as the report's wall quality and the ATE take it (and, "alone", each rover's cloud through
its own alignment: the single-rover floor the merge starts from) and measures every point between
0.3 m and 2.5 m height that lies within 15 cm of a true wall face (pillars, other rovers and
furniture are left out).
In a corridor it also prints the merged length between the end walls (each end seen by its own
rover). Merging's cost is CPU time (``time.process_time``) against that of the per-rover mapping
(SLAM and clouds) of the same run; with ``--products`` also against the whole processing without
the merge (that mapping plus the products).

``--products`` also writes the merged survey's products as ``roverscan process`` does
(``process.add_products``: segmentation, dimensions, the surface-filtered delivered cloud) and
scores them (``process.score_report``): the delivered merged walls (``quality.wall_rmse_m``) and
every dimension against its truth and its target (lengths 0.2 %, widths and heights 1 cm,
openings 2 cm), with the delivered wall points split by the rover whose moved cloud each lies
nearest; a summary over every session follows. Several ``--seeds`` run in turn.

``--cache DIR`` keeps each simulated session (DIR/WORLD-rROVERS-sSEED/session) and each rover's SLAM
result, cloud and floor odometry account (map-ROVER.pkl, with the mapping's CPU and wall time in
mapping.json) and reuses them, so a change of the team code is measured on the same maps; the
merge share is then against the mapping's CPU of the run that made the cache. The cached maps are
those of the code that made them: after a change to slam/ or cloud/ delete the .pkl files so every
rover is mapped again.
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse
import json
import math
import pickle
import tempfile
import time
from pathlib import Path

import numpy as np

from roverscan.config.team import default_team
from roverscan.process import (
    RoverMap,
    StageTimer,
    SurveyMap,
    add_products,
    combine_rovers,
    map_rovers,
    rover_entry,
    score_report,
)
from roverscan.progress import silent
from roverscan.scoring import DIMENSION_TARGETS, dimension_kind, survey_to_world, wall_cloud_error
from roverscan.session.reader import SessionReader
from roverscan.sim.camera import CameraSettings
from roverscan.sim.world import World, load_world, wall_slabs
from roverscan.slam.se2 import compose
from roverscan.team.scoring import score_merge


def wall_face_distance(world: World, xy: np.ndarray) -> np.ndarray:
    """Distance (N,) of each planar point to the nearest face of any wall slab."""
    best = np.full(len(xy), np.inf)
    for slab in wall_slabs(world):
        a, b = np.asarray(slab.a, float), np.asarray(slab.b, float)
        d = b - a
        s = np.clip(((xy - a) @ d) / float(d @ d), 0.0, 1.0)
        centre = np.linalg.norm(xy - (a + s[:, None] * d), axis=1)
        best = np.minimum(best, np.abs(centre - slab.thickness / 2.0))
    return best


def survey_world_pose(reference: RoverMap, truth) -> np.ndarray:  # type: ignore[no-untyped-def]
    """The survey frame (the reference rover's map frame) in the world as the report's wall quality
    and the ATE take it: the least-squares fit of the reference's SLAM positions onto its true path
    (``roverscan.scoring.survey_to_world``), as (x, y, yaw)."""
    rotation, translation = survey_to_world(
        reference.slam.stamps, reference.slam.poses, truth.paths[reference.rover_id]
    )
    return np.array([translation[0], translation[1], math.atan2(rotation[1, 0], rotation[0, 0])])


def wall_rmse(
    world: World, maps: list[RoverMap], placements: dict[str, np.ndarray], truth, joint=None
) -> dict[str, float]:
    """Per placed rover: RMSE (m) of its wall points to the true wall faces, in the world frame
    (the cloud rebuilt from the joint graph's corrected trajectory when there is one)."""
    reference = maps[0]
    world_pose = survey_world_pose(reference, truth)
    out = {}
    for m in maps:
        if m.rover_id not in placements:
            continue
        rebuilt = joint.rebuilt_clouds.get(m.rover_id) if joint is not None else None
        pose = world_pose if rebuilt is not None else compose(world_pose, placements[m.rover_id])
        pts = rebuilt.points if rebuilt is not None else m.cloud.points
        pts = pts[(pts[:, 2] > 0.3) & (pts[:, 2] < 2.5)]
        c, s = math.cos(pose[2]), math.sin(pose[2])
        xy = pts[:, :2] @ np.array([[c, s], [-s, c]]) + pose[:2]
        d = wall_face_distance(world, xy)
        d = d[d < 0.15]
        out[m.rover_id] = float(np.sqrt(np.mean(d**2))) if d.size else math.nan
    return out


def end_wall_length_error(world: World, maps: list[RoverMap], survey, truth) -> float:
    """Error (m) of the corridor's length between its end walls (x = 0 and x = the length) as the
    merged map has it: the median x of the wall points within 15 cm of each end face (0.3–2.5 m
    high, away from the side walls), the west end from the reference rover, the east end from the
    rover that surveyed it (the last one)."""
    length = max(d.value_m for d in world.dimensions if d.name == "length")
    joint = survey.merge.joint if survey.merge is not None else None
    reference = maps[0]
    world_pose = survey_world_pose(reference, truth)

    def end_x(m: RoverMap, face_x: float) -> float:
        rebuilt = joint.rebuilt_clouds.get(m.rover_id) if joint is not None else None
        pose = world_pose if rebuilt is not None else compose(world_pose, survey.placements[m.rover_id])
        pts = rebuilt.points if rebuilt is not None else m.cloud.points
        pts = pts[(pts[:, 2] > 0.3) & (pts[:, 2] < 2.5)]
        c, s = math.cos(pose[2]), math.sin(pose[2])
        xy = pts[:, :2] @ np.array([[c, s], [-s, c]]) + pose[:2]
        near = (np.abs(xy[:, 0] - face_x) < 0.15) & (xy[:, 1] > 0.3) & (xy[:, 1] < 2.2)
        return float(np.median(xy[near, 0])) - face_x if near.any() else math.nan

    return end_x(maps[-1], length) - end_x(maps[0], 0.0)


TARGETS: dict[str, tuple[str, float]] = DIMENSION_TARGETS
WALL_TARGET_M = 0.02  # merged map's wall points, RMSE against the true faces


def placed_cloud_xy(survey: SurveyMap, m: RoverMap) -> np.ndarray:
    """Rover ``m``'s cloud in the survey frame as the merge moved it (x, y, z)."""
    joint = survey.merge.joint if survey.merge is not None else None
    rebuilt = joint.rebuilt_clouds.get(m.rover_id) if joint is not None else None
    if rebuilt is not None:
        return rebuilt.points
    pose = survey.placements[m.rover_id]
    c, s = math.cos(pose[2]), math.sin(pose[2])
    pts = m.cloud.points.copy()
    pts[:, :2] = m.cloud.points[:, :2] @ np.array([[c, s], [-s, c]]) + pose[:2]
    return pts


def delivered_products(survey: SurveyMap, truth, world_name: str) -> dict:  # type: ignore[no-untyped-def]
    """The merged survey's products written and scored as ``roverscan process`` does: the report's
    ``dimensions`` and ``quality``, plus the delivered wall points' RMSE split by the rover whose
    moved cloud is nearest to each (``by_rover``)."""
    from scipy.spatial import cKDTree

    report: dict = {"rovers": [rover_entry(m) for m in survey.rovers], "dimensions": [], "products": []}
    if survey.merge is not None:
        report["merge"] = survey.merge.report_section()
    with tempfile.TemporaryDirectory() as out:
        report["missing"] = add_products(
            report, survey, Path(out), StageTimer(), silent, f"2D map — {world_name}"
        )
    score_report(report, survey, truth)
    delivered = survey.cloud.points if survey.delivered_points is None else survey.delivered_points
    assert survey.point_kinds is not None
    walls = delivered[survey.point_kinds == "wall"]
    placed = [m for m in survey.rovers if m.rover_id in survey.placements]
    nearest = np.full(len(walls), np.inf)
    owner = np.zeros(len(walls), int)
    for i, m in enumerate(placed):
        d, _ = cKDTree(placed_cloud_xy(survey, m)).query(walls, k=1)
        closer = d < nearest
        owner[closer], nearest[closer] = i, d[closer]
    reference = next(m for m in survey.rovers if m.rover_id == survey.reference)
    path = truth.paths[survey.reference]
    world = load_world(world_name)
    by_rover = {}
    for i, m in enumerate(placed):
        mine = walls[owner == i]
        if len(mine):
            err = wall_cloud_error(mine, reference.slam.stamps, reference.slam.poses, path, world)
            by_rover[m.rover_id] = (err.rmse_m, len(mine))
    report["by_rover"] = by_rover
    return report


def print_products(report: dict) -> list[tuple[str, float, bool]]:  # type: ignore[type-arg]
    """Print the delivered walls and every scored dimension; returns (kind, error, within) per figure
    (the walls as kind "walls", the RMSE in cm)."""
    quality = report.get("quality", {})
    figures: list[tuple[str, float, bool]] = []
    if "wall_rmse_m" in quality:
        rmse = quality["wall_rmse_m"]
        split = ", ".join(f"{r} {v * 100:.2f} cm ({n})" for r, (v, n) in report["by_rover"].items())
        print(
            f"  delivered merged walls {rmse * 100:.2f} cm RMSE (as built "
            f"{quality.get('wall_rmse_as_built_m', math.nan) * 100:.2f} cm, beyond 10 cm "
            f"{quality.get('wall_beyond_10cm_share', math.nan) * 100:.2f} %); by rover: {split}"
        )
        figures.append(("walls", rmse * 100, rmse <= WALL_TARGET_M))
    else:
        print(f"  delivered merged walls not scored: {quality.get('not_scored')}")
    rows = []
    for row in report["dimensions"]:
        kind = dimension_kind(row["name"])
        if "truth_m" not in row or kind not in TARGETS:
            continue
        unit, target = TARGETS[kind]
        err = row["error_pct"] if unit == "%" else 100.0 * row["error_m"]
        ok = abs(err) <= target
        figures.append((kind, err, ok))
        rows.append(f"{row['name']} {err:+.2f}{unit}{'' if ok else ' MISSED'}")
    within = sum(ok for k, _, ok in figures if k != "walls")
    print(f"  dimensions within target {within} of {len(rows)}: " + "; ".join(rows))
    for warning in report.get("missing", []):
        print(f"  {warning}")
    return figures


def print_products_summary(figures: list[tuple[str, str, float, bool]]) -> None:
    """Per kind over every session: how many within target, mean and largest error, and the misses."""
    print("== delivered merged products, all sessions")
    for kind in ["walls", *TARGETS]:
        mine = [(s, e, ok) for s, k, e, ok in figures if k == kind]
        if not mine:
            continue
        errors = np.array([e for _, e, _ in mine])
        unit = "cm" if kind == "walls" else TARGETS[kind][0]
        misses = ", ".join(f"{s} {e:+.2f}" for s, e, ok in mine if not ok)
        print(
            f"  {kind:15} {sum(ok for _, _, ok in mine):3d} of {len(mine):3d} within target, mean "
            f"{errors.mean():+.2f} {unit}, largest |e| {np.abs(errors).max():.2f} {unit}"
            + (f"; missed: {misses}" if misses else "")
        )


def mapped_rovers(reader: SessionReader, run_dir: Path, cached: bool) -> tuple[list[RoverMap], float, float]:
    """Each rover's SLAM, cloud and floor odometry account (read from run_dir's map-ROVER.pkl when
    cached and there), and the mapping's wall and CPU time (SLAM + clouds) of the run that made them."""
    timing = run_dir / "mapping.json"
    paths = {r: run_dir / f"map-{r}.pkl" for r in reader.rover_ids}
    if cached and timing.exists() and all(p.exists() for p in paths.values()):
        loaded = {}
        for r in reader.rover_ids:
            with paths[r].open("rb") as fh:
                loaded[r] = pickle.load(fh)  # (slam, cloud, floor odometry account)
        # A cache written before the floor account was kept (slam, cloud) is mapped again.
        if all(len(entry) == 3 for entry in loaded.values()):
            maps = [
                RoverMap(r, reader.rover_config(r), reader.streams(r), *loaded[r]) for r in reader.rover_ids
            ]
            times = json.loads(timing.read_text())
            return maps, float(times["wall_s"]), float(times["cpu_s"])
    timer = StageTimer()
    c0 = time.process_time()
    recorded = [(r, reader.rover_config(r), reader.streams(r)) for r in reader.rover_ids]
    maps = map_rovers(recorded, timer, 0.02, silent)
    cpu_s = time.process_time() - c0
    wall_s = timer.timings["slam"] + timer.timings["cloud"]
    if cached:
        for m in maps:
            with paths[m.rover_id].open("wb") as fh:
                pickle.dump((m.slam, m.cloud, m.floor), fh)
        timing.write_text(json.dumps({"wall_s": wall_s, "cpu_s": cpu_s}))
    return maps, wall_s, cpu_s


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--worlds", nargs="+", default=["corridor", "academic-block", "new-building", "featureless-corridor"]
    )
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--seeds", default=None, help="comma-separated seeds, run in turn (overrides --seed)")
    parser.add_argument(
        "--products",
        action="store_true",
        help="also write and score the merged products (delivered walls, dimensions)",
    )
    parser.add_argument(
        "--rovers",
        default="2",
        help="team sizes, comma-separated (a world without routes for one is skipped)",
    )
    parser.add_argument("--cache", type=Path, default=None, help="keep and reuse sessions and maps here")
    parser.add_argument(
        "--camera",
        help="simulate the webcam's frames as WIDTHxHEIGHT@FPS (320x240@4: frames the floor odometry "
        "uses; give it its own --cache, the sessions are cached by world, team size and seed only)",
    )
    args = parser.parse_args()
    camera = CameraSettings.parse(args.camera) if args.camera else None
    import open3d  # noqa: F401  (imported once up front, as writing the products does anyway)

    from roverscan.cli import run_simulation

    seeds = [int(s) for s in args.seeds.split(",")] if args.seeds else [args.seed]
    product_figures: list[tuple[str, str, float, bool]] = []
    not_measured: list[str] = []
    wall0, cpu0 = time.perf_counter(), time.process_time()
    sizes = [int(r) for r in args.rovers.split(",")]
    for rovers, seed, name in ((r, seed, name) for r in sizes for seed in seeds for name in args.worlds):
        world = load_world(name)
        if rovers not in {len(t.rovers) for t in world.teams}:
            continue
        with tempfile.TemporaryDirectory() as tmp:
            run_dir = (args.cache or Path(tmp)) / f"{name}-r{rovers}-s{seed}"
            session = run_dir / "session"
            if not (session / "session.toml").exists():
                run_simulation(world, default_team(rovers), seed, session, True, True, camera)
            reader = SessionReader(session)
            truth = reader.ground_truth()
            maps, mapping_s, mapping_cpu_s = mapped_rovers(reader, run_dir, args.cache is not None)
            t0, c0 = time.perf_counter(), time.process_time()
            survey = combine_rovers(maps)
            merge_s, merge_cpu_s = time.perf_counter() - t0, time.process_time() - c0
        assert survey.merge is not None and truth is not None
        section = survey.merge.report_section()
        score_merge(section, {m.rover_id: m.slam for m in maps}, truth)
        print(f"== {name}, {rovers} rovers, seed {seed}")
        for p in section["pairs"]:
            kf = p.get("seed_kf", {})
            at = p.get("at_meeting", p)
            icp_use = "used" if p.get("icp", {}).get("accepted") else "not used"
            print(
                f"  {p['a']}-{p['b']} ({p['method']}): ours {p['translation_error_m'] * 100:.1f} cm "
                f"{p['rotation_error_deg']:.2f} deg (the maps as wholes); at the meeting "
                f"{at.get('translation_error_m', math.nan) * 100:.1f} cm "
                f"{at.get('rotation_error_deg', math.nan):.2f} deg (SLAM drift out: "
                f"{at.get('meeting_translation_error_m', math.nan) * 100:.1f} cm "
                f"{at.get('meeting_rotation_error_deg', math.nan):.2f} deg); seed KF "
                f"{kf.get('translation_error_m', math.nan) * 100:.1f} cm "
                f"{kf.get('rotation_error_deg', math.nan):.2f} deg"
                f"; sigma {p['sigma']['x_m'] * 100:.1f}/{p['sigma']['y_m'] * 100:.1f} cm "
                f"{p['sigma']['yaw_deg']:.2f} deg; ICP {icp_use}"
            )
            before = p.get("before_joint_graph", {})
            own = p.get("slam_error_at_meeting", {})
            print(
                f"    before the joint graph {before.get('translation_error_m', math.nan) * 100:.1f} cm "
                f"{before.get('rotation_error_deg', math.nan):.2f} deg; each rover's own SLAM error at the "
                "meeting (aligned): "
                + ", ".join(
                    f"{r} {e['translation_m'] * 100:.1f} cm {e['rotation_deg']:.2f} deg"
                    for r, e in own.items()
                )
            )
        if "corridor" in name:
            length_error = end_wall_length_error(world, maps, survey, truth)
            print(f"  merged length between the end walls: {100 * length_error:+.1f} cm")
        if section["unplaced"]:
            print(f"  unplaced: {section['unplaced']}")
        own = {m.rover_id: wall_rmse(world, [m], {m.rover_id: np.zeros(3)}, truth)[m.rover_id] for m in maps}
        print("  wall RMSE, each rover alone: " + ", ".join(f"{r} {v * 100:.2f} cm" for r, v in own.items()))
        rigid = wall_rmse(world, maps, survey.placements, truth)
        print("  wall RMSE, rigid placement: " + ", ".join(f"{r} {v * 100:.2f} cm" for r, v in rigid.items()))
        if survey.merge.joint is not None:
            joint = survey.merge.joint
            rmse = wall_rmse(world, maps, survey.placements, truth, joint)
            print("  wall RMSE, joint graph: " + ", ".join(f"{r} {v * 100:.2f} cm" for r, v in rmse.items()))
            print(f"  joint graph: {joint.report_section()}")
        print(
            f"  merge {merge_s:.2f} s wall, {merge_cpu_s:.2f} s CPU, vs SLAM + clouds "
            f"{mapping_s:.2f} s wall, "
            f"{mapping_cpu_s:.2f} s CPU ({100 * merge_cpu_s / mapping_cpu_s:.0f} % of the mapping's CPU)"
        )
        if args.products:
            p0 = time.process_time()
            report = delivered_products(survey, truth, name)
            tag = f"{name} r{rovers} s{seed}"
            product_figures += [(tag, k, e, ok) for k, e, ok in print_products(report)]
            not_measured += [
                f"{tag} {w.split(' not measured')[0].removeprefix('dimension ')}" for w in report["missing"]
            ]
            products_cpu_s = time.process_time() - p0
            whole = mapping_cpu_s + products_cpu_s
            print(
                f"  products {products_cpu_s:.1f} s CPU; the merge adds {100 * merge_cpu_s / whole:.0f} % to "
                f"the processing's CPU without it ({whole:.1f} s: mapping and products)"
            )
    if args.products:
        print_products_summary(product_figures)
        print(
            f"  not measured: {len(not_measured)}" + (f" ({', '.join(not_measured)})" if not_measured else "")
        )
    print(f"total {time.perf_counter() - wall0:.0f} s wall, {time.process_time() - cpu0:.0f} s CPU")


if __name__ == "__main__":
    main()
