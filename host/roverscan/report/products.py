"""The survey's products from its map cloud: segmentation, walls and openings, spaces and their
dimensions, colour, virtual scans, views, and the exports (PLY, LAS 1.4, E57, PGM + YAML, IFC4).

Whatever cannot be produced (no floor, no camera stream, a library failing on a degenerate
model) is named in ``not_produced`` with the reason, and everything else is still written.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from roverscan.errors import RoverscanError
from roverscan.progress import ProgressCallback

if TYPE_CHECKING:
    from roverscan.cloud.build import Cloud
    from roverscan.cloud.denoise import AlignResult, DenoiseResult
    from roverscan.process import StageTimer, SurveyMap
    from roverscan.segment.planes import PlaneKind, Segmentation

VIRTUAL_SCAN_POSITIONS = 6


def _jsonable_ranges(ranges: np.ndarray) -> list[float | None]:
    return [round(float(r), 3) if math.isfinite(r) else None for r in ranges]


def _attempt(not_produced: dict[str, str], name: str, action: Callable[[], Any]) -> Any:
    """Run one product's writer; a failure is recorded with its reason and the others go on."""
    try:
        return action()
    except (RoverscanError, RuntimeError, ValueError, OSError) as exc:
        not_produced[name] = f"{type(exc).__name__}: {exc}"
        return None


def wall_range_noise(cloud: Cloud, segmentation: Segmentation) -> dict[str, float]:
    """What the lidars' range noise alone puts on the wall points: the rms over wall points of
    their samples' datasheet σ (``Cloud.range_sigma_m``) across their plane, σ · |cos incidence|
    from the direction towards the lidar (``Cloud.view``). Empty when the cloud lacks either."""
    wall = np.flatnonzero(segmentation.point_kinds() == "wall")
    if cloud.range_sigma_m is None or cloud.view is None or len(wall) == 0:
        return {}
    normals = np.array([p.normal for p in segmentation.planes])[segmentation.labels[wall]]
    across = cloud.range_sigma_m[wall] * np.abs(np.einsum("ij,ij->i", cloud.view[wall], normals))
    return {"wall_range_noise_rms_m": round(float(np.sqrt(np.mean(across**2))), 5)}


def _align_each_rover(
    cloud: Cloud,
    labels: np.ndarray,
    normals: np.ndarray,
    offsets: np.ndarray,
    walls: np.ndarray,
) -> AlignResult:
    """``align_to_planes`` of the cloud, each rover's points by themselves (one call for one
    rover's cloud); the figures of the result are over every rover's points and segments."""
    from roverscan.cloud.denoise import AlignResult, align_to_planes

    assert cloud.stamps is not None and cloud.range_sigma_m is not None
    if cloud.rover is None:
        return align_to_planes(
            cloud.points, labels, normals, offsets, cloud.range_sigma_m, cloud.stamps, walls
        )
    out = cloud.points.copy()
    segments, shift_sq, heading_sq = 0, 0.0, 0.0
    for r in np.unique(cloud.rover):
        idx = np.flatnonzero(cloud.rover == r)
        part = align_to_planes(
            cloud.points[idx],
            labels[idx],
            normals,
            offsets,
            cloud.range_sigma_m[idx],
            cloud.stamps[idx],
            walls,
        )
        out[idx] = part.points
        segments += part.segments
        shift_sq += part.shift_rms_m**2 * len(idx)
        heading_sq += part.heading_rms_deg**2 * part.segments
    return AlignResult(
        out,
        segments,
        math.sqrt(shift_sq / max(len(out), 1)),
        math.sqrt(heading_sq / segments) if segments else 0.0,
    )


def _planes_of(
    segmentation: Segmentation, kinds: tuple[PlaneKind, ...]
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The indices of the segmentation's planes of ``kinds``, and every plane's normal and offset
    (indexed by the points' labels), as the surface steps of ``roverscan.cloud.denoise`` take them."""
    chosen = np.array([i for i, p in enumerate(segmentation.planes) if p.kind in kinds], dtype=np.int64)
    normals = np.array([p.normal for p in segmentation.planes])
    offsets = np.array([p.offset_m for p in segmentation.planes])
    return chosen, normals, offsets


def align_cloud(cloud: Cloud, segmentation: Segmentation) -> AlignResult | None:
    """Each stretch of each rover's track corrected against the wall planes
    (``roverscan.cloud.denoise.align_to_planes``); None for a cloud without per-point times or
    range σ, or without planes."""
    from roverscan.segment.planes import PlaneKind

    if cloud.stamps is None or cloud.range_sigma_m is None or not segmentation.planes:
        return None
    walls, normals, offsets = _planes_of(segmentation, (PlaneKind.WALL,))
    return _align_each_rover(cloud, segmentation.labels, normals, offsets, walls)


def denoise_cloud(cloud: Cloud, segmentation: Segmentation, aligned: AlignResult | None) -> DenoiseResult:
    """The cloud's points with the range noise of every wall, floor and ceiling averaged out
    along the surface (``roverscan.cloud.denoise``); needs the cloud's range σ. ``aligned``: the
    per-stretch corrections of ``align_cloud``, applied first (None: the points as built)."""
    from roverscan.cloud.denoise import denoise_surfaces
    from roverscan.segment.planes import PlaneKind

    if cloud.range_sigma_m is None:
        raise ValueError("the cloud carries no range sigma")
    chosen, normals, offsets = _planes_of(segmentation, (PlaneKind.WALL, PlaneKind.FLOOR, PlaneKind.CEILING))
    result = denoise_surfaces(
        cloud.points if aligned is None else aligned.points,
        segmentation.labels,
        normals,
        offsets,
        cloud.range_sigma_m,
        planes=chosen,
    )
    result.aligned = aligned
    return result


def write_survey_products(
    survey: SurveyMap,
    out_dir: Path,
    timer: StageTimer,
    progress: ProgressCallback,
    title: str,
    denoise: bool = True,
) -> dict[str, Any]:
    """Every product of the survey map into ``out_dir``; returns the report's sections.

    With ``denoise`` (and a cloud that carries each point's range σ) the exported cloud, views,
    colours and virtual scans are of the surface-filtered points (``denoise_cloud``), which the
    sections return (``points``) for scoring; segmentation, wall segments, openings and the
    overall dimensions are of the points as built (``survey.cloud.points``), each room's faces of
    the points after the per-stretch corrections (``align_cloud``; as built without point times).
    """
    from roverscan.cloud.colour import colour_points
    from roverscan.cloud.virtual_scans import virtual_scans
    from roverscan.export.ifc import write_ifc
    from roverscan.export.pointcloud import classification_codes, write_e57, write_las, write_ply
    from roverscan.measure.dimensions import Measurements, measure_space
    from roverscan.measure.spaces import measure_spaces, opening_measurements, place_openings
    from roverscan.report.figures import plot_map_with_trajectories
    from roverscan.report.views import kind_colours, plot_virtual_scans, render_interior_view, render_top_view
    from roverscan.segment.planes import segment_planes
    from roverscan.segment.spaces import find_spaces
    from roverscan.segment.walls import grid_free_test, wall_segments

    not_produced: dict[str, str] = {}
    warnings: list[str] = []
    cloud = survey.cloud
    points = cloud.points
    reference = next(m for m in survey.rovers if m.rover_id == survey.reference)
    grid = survey.grid if survey.grid is not None else reference.slam.grid
    trajectory = reference.slam.poses

    # Every placed rover's path in the survey frame: the walls that bound the survey enclose it,
    # and no wall stands on it.
    paths = [t[:, :2] for t in survey.trajectories.values()] or [trajectory[:, :2]]
    with timer.run("segment"):
        segmentation = segment_planes(cloud, paths_xy=paths)
        progress("segmentation", 1.0)
    with timer.run("measure"):
        # Each stretch of each rover's track corrected against the wall planes (the delivered
        # cloud's first step, ``align_cloud``): the room faces' layers of returns are taken from
        # the corrected points; the planes, wall segments and openings are those as built.
        aligned = align_cloud(cloud, segmentation)
        corrected = points if aligned is None else aligned.points
        overall = measure_space(segmentation, path_xy=np.vstack(paths), point_sigma=cloud.range_sigma_m)
        is_free = grid_free_test(grid.probabilities, grid.resolution, grid.origin)
        walls = (
            wall_segments(
                points,
                segmentation,
                is_free=is_free,
                source=cloud.source,
                range_sigma=cloud.range_sigma_m,
                stamps=cloud.stamps,
                rover=cloud.rover,
            )
            if len(points)
            else []
        )
        # A space any rover entered is measured; named in the order the reference rover entered
        # its spaces, then the others' in theirs.
        others = [t[:, :2] for rover, t in survey.trajectories.items() if rover != survey.reference]
        entering = np.vstack([trajectory[:, :2], *others])
        spaces = find_spaces(grid.probabilities, grid.resolution, grid.origin, entering, paths_xy=paths)
        space_dims = measure_spaces(
            spaces, segmentation, walls, points=corrected, point_sigma=cloud.range_sigma_m, view=cloud.view
        )
        openings = place_openings(walls)
        opening_dims = opening_measurements(openings)
    measurements = Measurements(
        list(overall) + list(space_dims) + list(opening_dims), {**overall.missing, **space_dims.missing}
    )
    denoised = None
    if denoise and cloud.range_sigma_m is not None and segmentation.planes:
        # The delivered cloud: the corrected points with each surface's range noise averaged out
        # along it (the dimensions above are measured before it); ``cloud.denoised`` in the report.
        with timer.run("denoise"):
            denoised = denoise_cloud(cloud, segmentation, aligned)
        points = denoised.points
    if not spaces:
        not_produced["spaces"] = "no free region of the 2D map is large enough to be a room or corridor"
    dimensions = [
        {"name": m.name, "measured_m": round(m.value_m, 4), "method": m.method, "rover": survey.reference}
        for m in measurements
    ]
    kinds = segmentation.point_kinds()
    floor_z = float(points[segmentation.floor.inliers, 2].mean()) if segmentation.floor is not None else None
    ceiling_z = (
        float(points[segmentation.ceiling.inliers, 2].mean()) if segmentation.ceiling is not None else None
    )

    with timer.run("colour"):
        streams = reference.streams
        colouring = None
        if not streams.images or streams.camera_info is None:
            not_produced["colour"] = f"{reference.rover_id}: no camera stream; points coloured by plane kind"
        else:
            colouring = _attempt(
                not_produced,
                "colour",
                lambda: colour_points(
                    points,
                    streams.images,
                    streams.camera_info,
                    reference.config.camera.mount,
                    reference.slam.pose_at,
                ),
            )
        rgb = kind_colours(kinds, points[:, 2])
        if colouring is not None:
            rgb[colouring.coloured] = colouring.rgb[colouring.coloured]
        progress("colour", 1.0)

    products: list[str] = []
    with timer.run("write"):
        classes = classification_codes(kinds)

        def attempt(name: str, action: Callable[[], Any]) -> None:
            if _attempt(not_produced, name, action) is not None:
                products.append(name)

        attempt("cloud.ply", lambda: write_ply(out_dir / "cloud.ply", points, rgb, classes))
        attempt("cloud.las", lambda: write_las(out_dir / "cloud.las", points, rgb, classes))
        attempt("cloud.e57", lambda: write_e57(out_dir / "cloud.e57", points, rgb, title))
        trajectories = survey.trajectories or {
            m.rover_id: m.slam.poses for m in survey.rovers if m.rover_id in survey.placements
        }
        plot_map_with_trajectories(
            out_dir / "map.png", grid.probabilities, grid.resolution, grid.origin, trajectories, title=title
        )
        grid.to_pgm_yaml(out_dir / "map.yaml")
        products += ["map.png", "map.pgm", "map.yaml"]
        outline = None
        if segmentation.floor is not None:
            fp = points[segmentation.floor.inliers, :2]
            lo, hi = fp.min(axis=0), fp.max(axis=0)
            outline = np.array([[lo[0], lo[1]], [hi[0], lo[1]], [hi[0], hi[1]], [lo[0], hi[1]]])
        if not walls:
            not_produced["model.ifc"] = "no wall segment found: " + (segmentation.reason or "no wall plane")
        else:
            attempt(
                "model.ifc",
                lambda: write_ifc(
                    out_dir / "model.ifc",
                    walls,
                    list(space_dims.boxes.values()),
                    floor_z if floor_z is not None else 0.0,
                    ceiling_z,
                    outline,
                    title,
                ),
            )
        if len(points):
            attempt(
                "view-interior.png",
                lambda: render_interior_view(out_dir / "view-interior.png", points, rgb, ceiling_z),
            )
            attempt("view-top.png", lambda: render_top_view(out_dir / "view-top.png", points, rgb, ceiling_z))
        else:
            not_produced["view-interior.png"] = not_produced["view-top.png"] = "the cloud is empty"
        # Virtual scans at evenly spaced positions along the reference rover's path.
        travelled = np.concatenate(
            [[0.0], np.cumsum(np.linalg.norm(np.diff(trajectory[:, :2], axis=0), axis=1))]
        )
        picks = np.searchsorted(travelled, np.linspace(0.0, travelled[-1], VIRTUAL_SCAN_POSITIONS + 2)[1:-1])
        picks = np.unique(np.minimum(picks, len(trajectory) - 1))
        scans = [virtual_scans(points, trajectory[i], floor_z if floor_z is not None else 0.0) for i in picks]
        virtual = []
        for (maximum, minimum), i in zip(scans, picks, strict=True):
            closest = int(np.argmin(minimum.ranges)) if np.isfinite(minimum.ranges).any() else None
            virtual.append(
                {
                    "pose": [round(float(c), 3) for c in trajectory[i]],
                    "angles_rad": [round(float(a), 5) for a in maximum.angles],
                    "maximum_m": _jsonable_ranges(maximum.ranges),
                    "minimum_m": _jsonable_ranges(minimum.ranges),
                    "closest_obstacle_m": round(float(minimum.ranges[closest]), 3)
                    if closest is not None
                    else None,
                    "closest_obstacle_bearing_deg": (
                        round(math.degrees(float(minimum.angles[closest])), 1)
                        if closest is not None
                        else None
                    ),
                }
            )
        if scans:
            attempt(
                "virtual-scans.png",
                lambda: plot_virtual_scans(out_dir / "virtual-scans.png", points[:, :2], scans),
            )
    sections: dict[str, Any] = {
        "dimensions": dimensions,
        "missing_dimensions": dict(measurements.missing),
        "planes": [p.summary() for p in segmentation.planes],
        "walls": [w.summary() for w in walls],
        "openings": [
            {
                "name": po.name,
                "kind": po.opening.kind,
                "width_m": round(po.opening.width_m, 4),
                "height_m": round(po.opening.height_m, 4),
                "sill_m": round(po.opening.sill_m, 4),
                "head_m": round(po.opening.head_m, 4),
                "centre_xy_m": [round(float(c), 3) for c in po.centre_xy],
                "wall": po.segment,
            }
            for po in openings
        ],
        "spaces": [s.summary() for s in spaces],
        "virtual_scans": virtual,
        "colour": {
            "frames_used": colouring.frames_used if colouring is not None else 0,
            "coloured_points": int(colouring.coloured.sum()) if colouring is not None else 0,
        },
        "cloud": {
            "points": len(points),
            "file": "cloud.ply",
            "frame": f"{survey.reference}/map",
            **wall_range_noise(cloud, segmentation),
            **({"denoised": denoised.summary()} if denoised is not None else {}),
        },
        "not_produced": not_produced,
        "products": [*products, "report.html"],
        "point_kinds": kinds,  # not for report.json: the plane kind per point, for scoring
        "points": points,  # not for report.json: the delivered points, for scoring
    }
    if segmentation.reason:
        warnings.append(f"segmentation: {segmentation.reason}")
    sections["product_warnings"] = warnings
    return sections
