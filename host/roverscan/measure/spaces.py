"""Per-space dimensions and per-opening sizes, plane to plane.

For each space the rover entered, along each of the two wall directions (``wall_families``):
the space's extent in the map (its cells' 1st to 99th percentile) marks where its bounding walls
are; the bounding wall on each side is the best-supported wall face parallel to that direction,
within ``wall_search_m`` of that edge, facing into the space and running along it for at least
``min_overlap_fraction`` of the space's other extent. With the cloud's points, the dimension is
the distance along the family's normal between the two faces, each placed at its own layer of
returns inside the space (``_face_offset``: a trimmed, σ-weighted mean, smooth in the points);
without them, or where a face has too few returns there, the plane-to-plane distance of the two
faces' planes (``wall_pair_distance``: with the wall family's
normal where a far face's own fit is tilted by its range noise; a face whose wall plane also holds
a face seen from its other side is taken on its own points, and the distance at them: its tilt
holds only there); the longer one is ``<space>.length``, the shorter ``<space>.width``;
``<space>.height`` is floor to ceiling above the space's centre.

Openings are named ``door-1``, ``window-1``, … in the order of the wall faces that hold them, and
along each face; an opening found on both faces of one wall counts once (the face with more
points keeps it). Their ``width`` is jamb
to jamb, ``height`` sill (or floor) to head.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from roverscan.measure.dimensions import (
    LayerParams,
    Measurement,
    Measurements,
    MeasureParams,
    layer_position,
    wall_families,
    wall_pair_distance,
)
from roverscan.segment.planes import Plane, PlaneKind, Segmentation
from roverscan.segment.spaces import Space
from roverscan.segment.walls import Opening, WallSegment, plane_height_at


@dataclass(frozen=True)
class SpaceMeasureParams:
    """Which wall faces bound a space."""

    wall_search_m: float = 0.45
    min_overlap_fraction: float = 0.3
    parallel_tolerance_deg: float = 5.0
    duplicate_opening_m: float = 0.6  # openings on two faces this close are one
    # With the cloud's points (``measure_spaces(..., points=…)``): each bounding face is placed
    # by its own layer of returns inside the space (``_face_offset``), not by its wall plane.
    face_points: bool = True
    face_layer: LayerParams = field(default_factory=LayerParams)


@dataclass
class SpaceBox:
    """A measured space as a rectangle: centre, the direction of its length, length, width, height."""

    name: str
    centre_xy: np.ndarray
    length_direction: np.ndarray  # unit (2,)
    length_m: float
    width_m: float
    floor_z_m: float
    height_m: float


class SpaceMeasurements(Measurements):
    """The spaces' dimensions, and the rectangle of every space measured both ways."""

    def __init__(
        self, items: list[Measurement], missing: dict[str, str], boxes: dict[str, SpaceBox] | None = None
    ) -> None:
        super().__init__(items, missing)
        self.boxes: dict[str, SpaceBox] = dict(boxes or {})


@dataclass
class PlacedOpening:
    """An opening with the wall face it was found on and its centre in the map."""

    name: str
    opening: Opening
    segment: int
    centre_xy: np.ndarray


def _bounding_face(
    space: Space,
    segments: list[WallSegment],
    direction: np.ndarray,
    edge: float,
    facing: float,
    other: np.ndarray,
    p: SpaceMeasureParams,
    rows: frozenset[int] = frozenset(),
) -> WallSegment | None:
    """The best-supported face bounding ``space`` at ``edge`` along ``direction``; a face of a plane
    through a horizontal-lidar row (plane indices ``rows``) only where no other face does."""
    lo, hi = space.span_along(other)
    cos_tol = math.cos(math.radians(p.parallel_tolerance_deg))
    best: WallSegment | None = None
    for seg in segments:
        if float(seg.normal[:2] @ direction[:2]) * facing < cos_tol:
            continue  # not parallel, or facing away from the space
        position = float(seg.point_at(0.5 * (seg.u_min_m + seg.u_max_m)) @ direction[:2])
        if abs(position - edge) > p.wall_search_m:
            continue
        ends = sorted(float(seg.point_at(u) @ other[:2]) for u in (seg.u_min_m, seg.u_max_m))
        overlap = min(hi, ends[1]) - max(lo, ends[0])
        if overlap < p.min_overlap_fraction * (hi - lo):
            continue
        if best is None or (best.plane_index in rows, -best.points) > (seg.plane_index in rows, -seg.points):
            best = seg
    return best


def _face_plane(segmentation: Segmentation, segments: list[WallSegment], face: WallSegment) -> Plane:
    """The plane a bounding face is measured on: its wall plane, or, when that plane also holds a
    face seen from its other side (two faces strung together at a slight tilt: the room face of a
    corridor wall and, further along, a misregistered pass of its corridor face), the plumb plane
    through this face's own points."""
    plane = segmentation.planes[face.plane_index]
    mixed = any(s.plane_index == face.plane_index and float(s.normal @ face.normal) < 0.0 for s in segments)
    if not mixed or face.own_normal is None or face.own_centroid is None:
        return plane
    return replace(
        plane,
        normal=face.own_normal,
        offset_m=float(face.own_centroid @ face.own_normal),
        centroid=face.own_centroid,
    )


def _pair_distance(
    a: Plane, b: Plane, direction: np.ndarray, own: list[bool], max_own_tilt_deg: float = 1.0
) -> float:
    """Distance between a space's two bounding faces' planes (``wall_pair_distance``); where one
    face alone is taken on its own points (``_face_plane``) and both lie within
    ``max_own_tilt_deg`` of the family, at that face: the other plane's
    distance from its points' centroid. A plane through one face's points holds only there: its
    tilt, a few tenths of a degree from a far face's range noise, would otherwise be carried to the
    other plane's centroid, which for a wall running on through other spaces lies outside this
    one."""
    cos_limit = math.cos(math.radians(max_own_tilt_deg))
    tilted = min(abs(float(a.normal @ direction)), abs(float(b.normal @ direction))) < cos_limit
    if own[0] == own[1] or tilted:
        return wall_pair_distance(a, b, direction, max_own_tilt_deg)
    face, plane = (a, b) if own[0] else (b, a)
    return abs(float(plane.signed_distance(face.centroid[None])[0]))


def _face_offset(
    face: WallSegment,
    segmentation: Segmentation,
    direction: np.ndarray,
    span: tuple[float, float],
    other: np.ndarray,
    points: np.ndarray,
    sigma: np.ndarray | None,
    view: np.ndarray | None,
    p: SpaceMeasureParams,
) -> float | None:
    """Where a bounding face lies along ``direction`` (unit, horizontal, its family's normal)
    inside the space: its layer of returns within the space's span along the face (``span`` along
    ``other``), seen from its side, clear of floor and ceiling (``layer_position``), from its
    plane's position in the middle of the span; None when too few returns."""
    plane = segmentation.planes[face.plane_index]
    n2 = plane.normal[:2]
    start = float(
        (plane.offset_m - 0.5 * (span[0] + span[1]) * float(n2 @ other[:2])) / float(n2 @ direction[:2])
    )
    return layer_position(
        segmentation,
        points,
        sigma,
        view,
        direction,
        face.normal,
        start,
        other,
        span,
        (face.floor_z_m, face.top_z_m),
        p.face_layer,
    )


def measure_spaces(
    spaces: list[Space],
    segmentation: Segmentation,
    segments: list[WallSegment],
    params: SpaceMeasureParams | None = None,
    points: np.ndarray | None = None,
    point_sigma: np.ndarray | None = None,
    view: np.ndarray | None = None,
) -> SpaceMeasurements:
    """``<space>.length``, ``.width`` and ``.height`` of every entered space; ``missing`` says why not."""
    p = params or SpaceMeasureParams()
    found: list[Measurement] = []
    missing: dict[str, str] = {}
    walls = segmentation.of_kind(PlaneKind.WALL)
    rows = frozenset(i for i, plane in enumerate(segmentation.planes) if plane.horizontal_row)
    floor, ceiling = segmentation.floor, segmentation.ceiling
    boxes: dict[str, SpaceBox] = {}
    for space in spaces:
        if not space.entered:
            continue
        name = space.name
        if floor is not None and ceiling is not None:
            centre = space.centroid_xy
            found.append(
                Measurement(
                    f"{name}.height",
                    plane_height_at(ceiling, centre) - plane_height_at(floor, centre),
                    "floor plane to ceiling plane above the space's centre",
                )
            )
        else:
            missing[f"{name}.height"] = segmentation.reason or "floor or ceiling plane not found"
        if len(walls) < 2:
            reason = "fewer than two wall planes"
            missing.update({f"{name}.length": reason, f"{name}.width": reason})
            continue
        spans: list[tuple[float, str]] = []
        centres: list[tuple[np.ndarray, float]] = []  # per span: its direction, the middle along it
        across: list[np.ndarray] = []  # per span, the other wall direction
        failures: list[str] = []
        families = wall_families(walls, MeasureParams())
        for fam, other_fam in ((families[0], families[1]), (families[1], families[0])):
            d, other = fam.direction, other_fam.direction
            lo_edge, hi_edge = space.edges_along(d)
            lo = _bounding_face(space, segments, d, lo_edge, +1.0, other, p, rows)
            hi = _bounding_face(space, segments, d, hi_edge, -1.0, other, p, rows)
            bearing = round(math.degrees(math.atan2(d[1], d[0])), 1) % 180.0
            if lo is None or hi is None:
                sides = "both sides" if lo is hi else "one side"
                failures.append(f"no bounding wall face on {sides} along {bearing:.1f}°")
                continue
            a, b = (_face_plane(segmentation, segments, face) for face in (lo, hi))
            own = [plane is not segmentation.planes[face.plane_index] for plane, face in ((a, lo), (b, hi))]
            across.append(other)
            middle = 0.5 * sum(float(f.point_at(0.5 * (f.u_min_m + f.u_max_m)) @ d[:2]) for f in (lo, hi))
            centres.append((d[:2], middle))
            distance = _pair_distance(a, b, d, own)
            fitted = ""
            if p.face_points and points is not None:
                span = space.span_along(other)
                ends = [
                    _face_offset(face, segmentation, d, span, other, points, point_sigma, view, p)
                    for face in (lo, hi)
                ]
                if ends[0] is not None and ends[1] is not None:
                    distance = abs(ends[1] - ends[0])
                    fitted = "; each face's plane fitted with the family's normal to its returns in the space"
            spans.append(
                (
                    distance,
                    f"plane-to-plane distance between the space's bounding wall faces along {bearing:.1f}° "
                    f"({lo.points} and {hi.points} points{fitted})",
                )
            )
        if len(spans) == 2:
            order = sorted(range(2), key=lambda i: -spans[i][0])
            found.append(Measurement(f"{name}.length", *spans[order[0]]))
            found.append(Measurement(f"{name}.width", *spans[order[1]]))
            (d0, m0), (d1, m1) = centres
            centre = np.linalg.solve(np.vstack([d0, d1]), np.array([m0, m1]))
            z0 = plane_height_at(floor, centre) if floor is not None else 0.0
            height = plane_height_at(ceiling, centre) - z0 if ceiling is not None else 0.0
            boxes[name] = SpaceBox(
                name, centre, centres[order[0]][0], spans[order[0]][0], spans[order[1]][0], z0, height
            )
            continue
        reason = "; ".join(failures)
        if not spans:
            missing.update({f"{name}.length": reason, f"{name}.width": reason})
            continue
        # One direction only: it is the width when the space runs further the other way.
        distance, method = spans[0]
        span_lo, span_hi = space.span_along(across[0])
        name_found, name_missing = (
            ("width", "length") if span_hi - span_lo > distance else ("length", "width")
        )
        found.append(Measurement(f"{name}.{name_found}", distance, method))
        missing[f"{name}.{name_missing}"] = reason
    return SpaceMeasurements(found, missing, boxes)


def place_openings(
    segments: list[WallSegment], params: SpaceMeasureParams | None = None
) -> list[PlacedOpening]:
    """Every distinct opening once, named ``door-k`` / ``window-k`` in the order the faces list them."""
    p = params or SpaceMeasureParams()
    candidates: list[tuple[int, int, Opening, np.ndarray]] = []
    for i, seg in enumerate(segments):
        for o in seg.openings:
            candidates.append((seg.points, i, o, seg.point_at(0.5 * (o.u_start_m + o.u_end_m))))
    kept: list[tuple[int, int, Opening, np.ndarray]] = []
    for cand in sorted(candidates, key=lambda c: -c[0]):
        if all(
            not (c[2].kind == cand[2].kind and np.linalg.norm(c[3] - cand[3]) < p.duplicate_opening_m)
            for c in kept
        ):
            kept.append(cand)
    kept.sort(key=lambda c: (c[1], c[2].u_start_m))
    counts = {"door": 0, "window": 0}
    placed = []
    for _, i, o, centre in kept:
        counts[o.kind] += 1
        placed.append(PlacedOpening(f"{o.kind}-{counts[o.kind]}", o, i, centre))
    return placed


def opening_measurements(openings: list[PlacedOpening]) -> Measurements:
    """Width and height of every opening."""
    found: list[Measurement] = []
    for po in openings:
        o = po.opening
        found.append(
            Measurement(f"{po.name}.width", o.width_m, "in the wall plane, jamb to jamb along the face")
        )
        below = "floor" if o.kind == "door" else "sill"
        found.append(Measurement(f"{po.name}.height", o.height_m, f"in the wall plane, {below} to head"))
    return Measurements(found)
