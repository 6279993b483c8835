"""Processing a survey session into its products — the seed's section IV-A, step by step:

1. read the session (one MCAP per rover);
2. per rover, 2D SLAM on the horizontal scans with the wheel odometry as a prior (eq. 1), then
   every vertical and horizontal sample moved into the map with the pose at its own time
   (eq. 2–4), accumulated and voxel-downsampled (``map_rover``);
3. the rovers' maps placed in one survey frame from their meetings, and merged (``combine_rovers``);
4. the products of the survey map: planes, walls and openings, spaces, dimensions measured plane
   to plane, colour, virtual 2D scans, views and exports (``write_products``);
5. report.json, with scores against ground truth when a simulated session has it (the only place
   where ground truth is read), then report.html rendered from it.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from roverscan import __version__
from roverscan.config.rover import RoverConfig
from roverscan.progress import ProgressCallback, silent
from roverscan.report.outdir import REPORT_NAME, prepare_output_dir
from roverscan.session.records import GroundTruth, RoverStreams

if TYPE_CHECKING:
    from roverscan.cloud.build import Cloud
    from roverscan.slam import SlamResult
    from roverscan.slam.floor_odometry import FloorOdometry
    from roverscan.slam.grid import OccupancyGrid
    from roverscan.team.merge import TeamMerge

# A scan whose position information is this much weaker in its worst direction than in its best
# counts as degenerate in the report (the SLAM leaned on odometry there).
DEGENERACY_RATIO = 0.05


@dataclass
class StageTimer:
    """Wall-clock seconds per processing stage, in the order they ran."""

    timings: dict[str, float] = field(default_factory=dict)

    def run(self, name: str) -> _Stage:
        return _Stage(self, name)


class _Stage:
    def __init__(self, timer: StageTimer, name: str) -> None:
        self.timer, self.name = timer, name

    def __enter__(self) -> None:
        self.start = time.perf_counter()

    def __exit__(self, *_exc: object) -> None:
        elapsed = time.perf_counter() - self.start
        self.timer.timings[self.name] = self.timer.timings.get(self.name, 0.0) + elapsed


@dataclass
class RoverMap:
    """One rover's own results, in its own map frame (base_link at its first scan)."""

    rover_id: str
    config: RoverConfig
    streams: RoverStreams
    slam: SlamResult
    cloud: Cloud
    # The wheel odometry rescaled on the webcam's floor views, or why it could not be (None: the
    # session has no camera frames).
    floor: FloorOdometry | None = None


@dataclass
class SurveyMap:
    """The survey in one frame: the reference rover's map frame.

    ``placements`` holds, per rover, the pose (x, y, yaw) of its map frame in the survey frame;
    rovers that could not be placed are listed in ``unplaced`` with the reason.
    """

    reference: str
    rovers: list[RoverMap]
    placements: dict[str, np.ndarray]
    cloud: Cloud
    unplaced: dict[str, str] = field(default_factory=dict)
    # The team merge behind the placements (meetings, relations); None for a single rover.
    merge: TeamMerge | None = None
    # The plane kind of every cloud point ('wall', 'floor', …, '' for none), set by write_products.
    point_kinds: np.ndarray | None = None
    # The delivered (exported) points when they differ from ``cloud.points`` (the surface filter
    # of ``roverscan.cloud.denoise``), set by write_products.
    delivered_points: np.ndarray | None = None
    # The team's merged 2D map in the survey frame (None: the reference rover's own grid is it).
    grid: OccupancyGrid | None = None
    # Each placed rover's scan poses in the survey frame (after the joint graph), for the map figure.
    trajectories: dict[str, np.ndarray] = field(default_factory=dict)


def map_rover(
    rover_id: str,
    config: RoverConfig,
    streams: RoverStreams,
    timer: StageTimer,
    voxel_m: float,
    progress: ProgressCallback,
    team: bool = False,
) -> RoverMap:
    """SLAM on the horizontal scans, then the rover's 3D cloud from both lidars (eq. 2–4).

    Where the webcam's frames show the floor well enough, the wheel odometry the SLAM is given is
    first rescaled by the slip they show (``roverscan.slam.floor_odometry``), unless the rover is
    one of a ``team`` whose maps are merged: the merge is built on the wheels' odometry."""
    from roverscan.cloud.build import build_cloud
    from roverscan.slam import SlamConfig, run_slam
    from roverscan.slam.floor_odometry import odometry_for_slam

    with timer.run("floor odometry"):

        def floor_progress(done: int, total: int) -> None:
            progress(f"floor odometry {rover_id}", done / max(total, 1))

        odometry, slam_config, floor = odometry_for_slam(
            streams.odometry,
            streams.images,
            streams.camera_info,
            config.camera.mount,
            SlamConfig(),
            progress=floor_progress,
            team=team,
        )
    with timer.run("slam"):

        def slam_progress(done: int, total: int) -> None:
            progress(f"SLAM {rover_id}", done / max(total, 1))

        slam = run_slam(
            streams.horizontal_scans,
            odometry,
            config.horizontal_lidar.mount,
            slam_config,
            progress=slam_progress,
        )
        progress(f"SLAM {rover_id}", 1.0)
    with timer.run("cloud"):
        cloud = build_cloud(streams, config, slam.pose_at, voxel_m=voxel_m)
        progress(f"3D cloud {rover_id}", 1.0)
    return RoverMap(rover_id, config, streams, slam, cloud, floor)


def map_rovers(
    recorded: list[tuple[str, RoverConfig, RoverStreams]],
    timer: StageTimer,
    voxel_m: float,
    progress: ProgressCallback,
) -> list[RoverMap]:
    """Every rover that recorded horizontal scans mapped (``map_rover``): the rovers of a session of
    more than one are a team whose maps are merged, so they keep their wheels' odometry."""
    team = len(recorded) > 1
    return [map_rover(*rover, timer, voxel_m, progress, team) for rover in recorded]


def combine_rovers(rover_maps: list[RoverMap]) -> SurveyMap:
    """Place the rovers' maps in one frame: the first rover's map frame is the survey frame.

    Meetings (UWB, camera, lidar) relate the other rovers' maps to it, refined on the clouds;
    rovers that never met but whose maps overlap are registered grid to grid; the rest are left
    unplaced with the reason (``roverscan.team.merge``).
    """
    from roverscan.team.merge import combine_team

    return combine_team(rover_maps)


def write_products(
    survey: SurveyMap,
    out_dir: Path,
    timer: StageTimer,
    progress: ProgressCallback,
    title: str,
    surface_filter: bool = True,
) -> dict[str, Any]:
    """Segmentation, walls, openings, spaces, dimensions, colour, virtual scans, views and the
    exports (PLY, LAS, E57, PGM + YAML, IFC) of the survey map; returns the report's sections
    (``roverscan.report.products``). report.html follows once the report is scored. Without
    ``surface_filter`` the exported cloud is the cloud as built (``roverscan.cloud.denoise``)."""
    from roverscan.report.products import write_survey_products

    sections = write_survey_products(survey, out_dir, timer, progress, title, denoise=surface_filter)
    survey.point_kinds = sections.pop("point_kinds")
    delivered = sections.pop("points")
    survey.delivered_points = None if delivered is survey.cloud.points else delivered
    return sections


def rover_entry(rover: RoverMap) -> dict[str, Any]:
    """The report's summary of one rover's own processing."""
    slam, streams = rover.slam, rover.streams
    return {
        "id": rover.rover_id,
        "scans": len(streams.horizontal_scans),
        "vertical_scans": len(streams.vertical_scans),
        "distance_m": float(np.sum(np.linalg.norm(np.diff(slam.poses[:, :2], axis=0), axis=1))),
        "duration_s": float(streams.horizontal_scans[-1].stamp - streams.horizontal_scans[0].stamp),
        "degenerate_scans": int(np.sum(slam.degeneracy < DEGENERACY_RATIO)),
        "cloud_points": len(rover.cloud.points),
        "floor_odometry": rover.floor.summary() if rover.floor is not None else None,
    }


def score_against_truth(report: dict[str, Any], survey: SurveyMap, truth: GroundTruth) -> None:
    """Add the errors against ground truth to the report's rover and dimension entries."""
    from roverscan.scoring import absolute_trajectory_error

    by_id = {m.rover_id: m for m in survey.rovers}
    for entry in report["rovers"]:
        path = truth.paths.get(entry["id"])
        if path is None:
            continue
        slam = by_id[entry["id"]].slam
        err = absolute_trajectory_error(slam.stamps, slam.poses, path)
        entry.update(
            ate_rmse_m=err.ate_rmse_m, ate_max_m=err.ate_max_m, heading_rmse_deg=err.heading_rmse_deg
        )
    report["quality"] = wall_quality(survey, truth)
    space_truth = match_true_spaces(report, survey, truth)
    opening_truth = match_true_opening_sizes(report, survey, truth)
    for row in report["dimensions"]:
        space, _, measure = row["name"].rpartition(".")
        t = truth.dimensions.get(row["name"])
        if space in opening_truth:
            # Openings by where they lie, not by the order they were named in.
            row["true_opening"], t = opening_truth[space]["at_xy"], opening_truth[space][measure]
        elif t is None and space in space_truth:
            row["true_space"], t = space_truth[space][0], space_truth[space][1].get(measure)
        if t is not None:
            row.update(
                truth_m=t,
                error_m=round(row["measured_m"] - t, 4),
                error_pct=round(100.0 * (row["measured_m"] - t) / t, 3),
            )


def _world_and_alignment(survey: SurveyMap, truth: GroundTruth) -> tuple[Any, Any, Any] | None:
    """The simulated world and the rotation and translation from the survey frame to it (the ATE
    alignment of the reference rover), or None where the session has no such truth."""
    from roverscan.errors import RoverscanError
    from roverscan.scoring import survey_to_world
    from roverscan.sim.world import load_world

    path = truth.paths.get(survey.reference)
    if path is None:
        return None
    try:
        world = load_world(truth.world)
    except RoverscanError:
        return None
    reference = next(m for m in survey.rovers if m.rover_id == survey.reference)
    rotation, translation = survey_to_world(reference.slam.stamps, reference.slam.poses, path)
    return world, rotation, translation


def match_true_spaces(
    report: dict[str, Any], survey: SurveyMap, truth: GroundTruth
) -> dict[str, tuple[str, dict[str, float]]]:
    """Measured spaces matched to the world's true spaces by where they lie (``spaces[].true_space``)."""
    from roverscan.scoring import true_space_dimensions

    aligned = _world_and_alignment(survey, truth) if report.get("spaces") else None
    if aligned is None:
        return {}
    world, rotation, translation = aligned
    centroids = {s["name"]: np.array(s["centroid_xy_m"]) for s in report["spaces"]}
    matches = true_space_dimensions(centroids, rotation, translation, world)
    for entry in report["spaces"]:
        if entry["name"] in matches:
            entry["true_space"] = matches[entry["name"]][0]
    return matches


def match_true_opening_sizes(report: dict[str, Any], survey: SurveyMap, truth: GroundTruth) -> dict[str, Any]:
    """Measured openings matched to the world's doors and windows by where they lie (nearest
    centre of the same kind within 0.5 m, after the ATE alignment): per opening name its true
    ``width``, ``height`` and the true centre ``at_xy`` (world frame)."""
    from roverscan.scoring import match_true_openings

    aligned = _world_and_alignment(survey, truth) if report.get("openings") else None
    if aligned is None:
        return {}
    world, rotation, translation = aligned
    centres = {o["name"]: np.array(o["centre_xy_m"]) for o in report["openings"]}
    kinds = {o["name"]: o["kind"] for o in report["openings"]}
    matches = match_true_openings(centres, kinds, rotation, translation, world)
    return {
        name: {"width": t.width_m, "height": t.height_m, "at_xy": [round(float(c), 3) for c in t.centre_xy]}
        for name, t in matches.items()
    }


def wall_quality(survey: SurveyMap, truth: GroundTruth) -> dict[str, Any]:
    """The cloud's wall points against the true wall faces of the simulated world (report key
    ``quality``); says why when it cannot be scored."""
    from roverscan.errors import RoverscanError
    from roverscan.scoring import wall_cloud_error
    from roverscan.sim.world import load_world

    reference = next(m for m in survey.rovers if m.rover_id == survey.reference)
    path = truth.paths.get(survey.reference)
    if survey.point_kinds is None or path is None:
        return {"not_scored": "no labelled cloud or no true path of the reference rover"}
    try:
        world = load_world(truth.world)
    except RoverscanError as exc:
        return {"not_scored": f"world {truth.world!r} cannot be loaded: {exc}"}
    is_wall = survey.point_kinds == "wall"
    if not is_wall.any():
        return {"not_scored": "no point was labelled wall"}
    delivered = survey.cloud.points if survey.delivered_points is None else survey.delivered_points
    try:
        err = wall_cloud_error(delivered[is_wall], reference.slam.stamps, reference.slam.poses, path, world)
        raw: dict[str, float] = {}
        if survey.delivered_points is not None:
            as_built = wall_cloud_error(
                survey.cloud.points[is_wall], reference.slam.stamps, reference.slam.poses, path, world
            )
            raw = {
                "wall_rmse_as_built_m": round(as_built.rmse_m, 5),
                "wall_median_as_built_m": round(as_built.median_m, 5),
            }
    except ValueError as exc:
        return {"not_scored": str(exc)}
    return {
        **err.summary(),
        **raw,
        "frame": "survey frame aligned to the world as for the reference rover's ATE",
    }


def add_products(
    report: dict[str, Any],
    survey: SurveyMap,
    out_dir: Path,
    timer: StageTimer,
    progress: ProgressCallback,
    title: str,
    surface_filter: bool = True,
) -> list[str]:
    """The survey's products written into ``out_dir`` and their sections added to ``report``
    (``write_products``); returns the warnings for the dimensions that could not be measured."""
    sections = write_products(survey, out_dir, timer, progress, title=title, surface_filter=surface_filter)
    report["products"] += sections.pop("products")
    missing = [
        f"dimension {name} not measured: {why}" for name, why in sections.pop("missing_dimensions").items()
    ]
    report.update(sections)
    return missing


def score_report(report: dict[str, Any], survey: SurveyMap, truth: GroundTruth) -> None:
    """Every score against the ground truth: the rovers, the dimensions, the wall quality
    (``score_against_truth``) and the merge's meetings (``team.scoring.score_merge``)."""
    score_against_truth(report, survey, truth)
    if "merge" in report:
        from roverscan.team.scoring import score_merge

        score_merge(report["merge"], {m.rover_id: m.slam for m in survey.rovers}, truth)


def plain_json(value: object) -> object:
    """numpy values in report sections become plain JSON numbers and lists."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"report value of type {type(value).__name__} is not JSON serialisable")


def process_session(
    session_dir: Path,
    out_dir: Path,
    *,
    force: bool = False,
    allow_truncated: bool = False,
    voxel_m: float = 0.02,
    surface_filter: bool = True,
    progress: ProgressCallback = silent,
) -> dict[str, Any]:
    """Turn a session into products in ``out_dir``; returns the report that was written
    (``surface_filter``: see ``write_products``)."""
    from roverscan.session.reader import SessionReader

    started = time.perf_counter()
    timer = StageTimer()
    with timer.run("read"):
        # The session is checked before the output directory is touched.
        reader = SessionReader(session_dir, allow_truncated=allow_truncated)
    prepare_output_dir(out_dir, session_dir, force=force)
    warnings: list[str] = list(reader.warnings)

    recorded: list[tuple[str, RoverConfig, RoverStreams]] = []
    for rover_id in reader.rover_ids:
        with timer.run("read"):
            config = reader.rover_config(rover_id)
            streams = reader.streams(rover_id)
        if not streams.horizontal_scans:
            warnings.append(f"{rover_id}: no horizontal scans; rover skipped")
            continue
        recorded.append((rover_id, config, streams))
    rover_maps = map_rovers(recorded, timer, voxel_m, progress)

    report: dict[str, Any] = {
        "roverscan_version": __version__,
        "session": {"path": str(session_dir.resolve()), "start_time": reader.start_time, "world": None},
        "rovers": [rover_entry(m) for m in rover_maps],
        "dimensions": [],
        "planes": [],
        "cloud": {"points": 0, "voxel_m": voxel_m, "file": None},
        "products": [REPORT_NAME],
    }
    if rover_maps:
        with timer.run("merge"):
            survey = combine_rovers(rover_maps)
            progress("merging rover maps", 1.0)
        if survey.merge is not None:
            report["merge"] = survey.merge.report_section()
        warnings += [f"{rid}: not merged: {why}" for rid, why in survey.unplaced.items()]
        warnings += add_products(
            report, survey, out_dir, timer, progress, f"2D map — {session_dir.name}", surface_filter
        )
        report["cloud"]["voxel_m"] = voxel_m
        truth = reader.ground_truth()
        if truth is not None:
            report["session"]["world"] = truth.world
            score_report(report, survey, truth)
    else:
        warnings.append("no rover had horizontal scans: nothing to map")

    timer.timings["total"] = time.perf_counter() - started
    report["timings_s"] = {k: round(v, 3) for k, v in timer.timings.items()}
    report["warnings"] = warnings
    (out_dir / REPORT_NAME).write_text(
        json.dumps(report, indent=2, default=plain_json) + "\n", encoding="utf-8"
    )
    if rover_maps:
        from roverscan.report.html import write_report_html

        # The page is rendered from the finished report, scores against truth included.
        write_report_html(out_dir, report, title=f"roverscan survey — {session_dir.name}")
    return report
