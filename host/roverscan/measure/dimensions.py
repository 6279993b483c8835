"""The space's length, width and height, measured plane to plane (never from extreme points).

- ``height``: the distance between the ceiling plane and the floor plane.
- The two dominant wall directions come from the wall planes' horizontal normals: the angles
  are folded modulo 90° (multiplied by four on the unit circle) and averaged, weighted by each
  wall's support, giving two orthogonal families.
- Along each family's direction the outermost pair of opposing, parallel walls with enough
  support is taken (small planes such as pillar faces, window reveals and door jambs are ignored
  by a minimum inlier count and extent); their distance is measured between the planes.
- With the rover's path: a pair the path runs beyond does not bound the survey. Its end walls may
  be walls the vertical lidar never swept (the rover drove at them head on and stopped), seen as
  one row of horizontal-lidar returns: the plumb planes fitted to such rows
  (``Plane.horizontal_row``) then join the family, and a pair that bounds the path is measured.
- The longer of the two distances is ``length``, the shorter ``width``. When only one family has
  a pair, it is ``width`` if the walls of that family run further than the distance (a
  corridor's side walls), else ``length``.

The distance between two opposing walls is the mean of each centroid's distance to the other
plane (exact for parallel planes, symmetric otherwise) while both planes' own normals lie within
``max_own_tilt_deg`` of their family's direction. A wall fitted further off than that (a room
face seen only from 4–8 m over a few metres: 2.8° over 3.8 m, 4.7 cm on the room's length) is
taken instead with the family's normal: each wall is then the least-squares plane through its
points with that normal, through its centroid, and the distance is the centroids' along the
family's direction (the family's direction comes from all the walls, weighted by support).
Long, precise walls keep their own normals: in a map bent by a fraction of a degree, the
family's mean direction would put the tilt times the centroids' offset along the wall on a
corridor's width (−0.1 → −2.6 cm measured).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from roverscan.segment.planes import Plane, PlaneKind, Segmentation


@dataclass(frozen=True)
class Measurement:
    """One measured dimension of the space; ``method`` says how it was measured."""

    name: str
    value_m: float
    method: str


class Measurements(list[Measurement]):
    """The measured dimensions, and for each one that could not be measured, why not."""

    def __init__(self, items: list[Measurement] | None = None, missing: dict[str, str] | None = None) -> None:
        super().__init__(items or [])
        self.missing: dict[str, str] = dict(missing or {})

    def value(self, name: str) -> float | None:
        """The value of the named dimension, or None when it was not measured."""
        return next((m.value_m for m in self if m.name == name), None)


@dataclass(frozen=True)
class MeasureParams:
    """What counts as a wall that bounds the space."""

    min_wall_points: int = 300
    min_wall_length_m: float = 1.0  # extent along the wall
    min_wall_height_m: float = 1.0  # extent up the wall
    min_wall_support_fraction: float = 0.005  # of the best-supported wall's inliers
    family_tolerance_deg: float = 5.0  # a wall belongs to a family within this angle
    min_separation_m: float = 0.3  # opposing walls closer than this are the same wall
    # Parallel planes this close behind/in front of the outermost wall, overlapping it, are the
    # same surface split by range noise (a wall seen from 10 m: σ 10 cm against an 8 cm band).
    same_surface_m: float = 0.2
    path_margin_m: float = 0.1  # the rover's path may reach this far beyond the bounding walls
    # A bounding wall is no rougher than this many times the best-supported wall, plus an allowance:
    # a "plane" gathered from perpendicular faces (a window's sill and reveals) is as thick as
    # its band, a wall is as thick as the range noise.
    max_wall_rms_factor: float = 2.0
    wall_rms_allowance_m: float = 0.005
    # With the cloud's range σ per point, a wall is also rough enough to bound the space when its
    # rms is within this many times the rms of its own points' datasheet σ (plus the allowance):
    # an outer wall seen only from 6–8 m through doors is as rough as 1 % of that range, while a
    # plane gathered from a sill and reveals is rough although its points were measured precisely.
    # A far face fitted to its whole layer (trimmed at 3 of its points' σ) has an rms near that
    # σ, plus the passes' disagreement in a merged survey (1.08 times it on the three-rover new
    # building's south wall), hence 1.1.
    max_wall_rms_noise_factor: float = 1.1
    # A wall whose points' range σ is this large (rms) was seen only from far: its own normal is
    # tilted by the noise and the parts of it seen through different doors (0.1–0.2° on the new
    # building's 45 m outer walls, whose centroids lie 8 m apart along them: 2.7 cm on the
    # width), so a pair with such a wall is measured along the family's direction.
    far_face_noise_m: float = 0.01


@dataclass
class _Family:
    direction: np.ndarray  # unit (3,), horizontal, the normal direction of the family's walls
    walls: list[Plane] = field(default_factory=list)


def plane_distance(a: Plane, b: Plane) -> float:
    """Distance between two nearly parallel planes: the mean of each centroid's distance to the other."""
    return 0.5 * (
        abs(float(a.signed_distance(b.centroid[None])[0]))
        + abs(float(b.signed_distance(a.centroid[None])[0]))
    )


def distance_along(a: Plane, b: Plane, direction: np.ndarray) -> float:
    """Distance between two opposing walls, each taken with the normal ``direction`` (unit,
    horizontal): the least-squares plane with that normal through a wall's points passes through
    its centroid, so the distance is that of the centroids along ``direction``."""
    return abs(float((b.centroid - a.centroid) @ direction))


@dataclass(frozen=True)
class LayerParams:
    """How a wall face's layer of returns is gathered and averaged (``layer_position``)."""

    search_m: float = 0.4  # the layer is looked for this far either side of the starting position
    margin_m: float = 0.2  # returns this close to the span's ends along the face do not count
    margin_z_m: float = 0.1  # nor this close to the floor or the ceiling
    parallel_deg: float = 10.0  # wall planes this parallel may hold parts of the face's layer
    trim_k: float = 3.0  # trimmed at this many of each return's σ across the face ...
    band_floor_m: float = 0.01  # ... at least this much
    sigma_floor_m: float = 0.015  # each return weighs 1 / (σ_across² + this²)
    min_points: int = 50


def layer_position(
    segmentation: Segmentation,
    points: np.ndarray,
    sigma: np.ndarray | None,
    view: np.ndarray | None,
    direction: np.ndarray,
    seen_from: np.ndarray,
    start: float,
    along_axis: np.ndarray,
    span: tuple[float, float],
    z_range: tuple[float, float] | None,
    params: LayerParams | None = None,
) -> float | None:
    """Where a wall face lies along ``direction`` (unit, horizontal): the weighted mean position of
    its layer of returns, or None when too few.

    The layer is every return within ``span`` along the face (positions along ``along_axis``,
    horizontal, ``margin_m`` in from its ends), inside ``z_range`` (less the
    margins), seen from the side ``seen_from`` (horizontal unit vector, ``Cloud.view``), and on
    no plane but walls within ``parallel_deg`` of the face (its own and the slices of the same
    layer) and planes of kind other (the scanner-height plane): a far face's wall plane holds a
    band cut out of its layer (σ 6–8 cm from 6–8 m against a band of at most 8 cm), and its
    tilt and extent carry other parts of the survey into this one. Starting at ``start``, the
    returns within ``trim_k`` of their own σ across the face (σ · |cos incidence|, at least
    ``band_floor_m``) of the current position are averaged, each weighted 1 / (σ_across² +
    ``sigma_floor_m``²), until the position settles: symmetric in the noise, and a smooth function
    of the points (a millimetre's move of a rover's cloud moves it by a millimetre)."""
    p = params or LayerParams()
    d = np.asarray(direction, dtype=np.float64)[:2]
    o = np.asarray(along_axis, dtype=np.float64)[:2]
    s = points[:, :2] @ d
    along = points[:, :2] @ o
    lo, hi = sorted(span)
    near = np.abs(s - start) <= p.search_m
    near &= (along >= lo + p.margin_m) & (along <= hi - p.margin_m)
    if z_range is not None:
        z = points[:, 2]
        near &= (z >= z_range[0] + p.margin_z_m) & (z <= z_range[1] - p.margin_z_m)
    cos_parallel = math.cos(math.radians(p.parallel_deg))
    allowed = np.array(
        [
            pl.kind == PlaneKind.OTHER
            or (pl.kind == PlaneKind.WALL and abs(float(pl.normal[:2] @ d)) >= cos_parallel)
            for pl in segmentation.planes
        ]
        + [True]  # label −1: on no plane
    )
    idx = np.flatnonzero(near)
    idx = idx[allowed[segmentation.labels[idx]]]
    across = np.full(len(idx), p.band_floor_m) if sigma is None else np.asarray(sigma)[idx]
    if view is not None:
        facing = view[idx, :2] @ np.asarray(seen_from, dtype=np.float64)[:2]
        seen = facing > 0.0
        idx, across = idx[seen], across[seen] * facing[seen]
    limit = p.trim_k * np.maximum(across, p.band_floor_m)
    weight = 1.0 / (across**2 + p.sigma_floor_m**2)
    si = s[idx]
    centre = float(start)
    for _ in range(10):
        keep = np.abs(si - centre) <= limit
        if np.count_nonzero(keep) < p.min_points:
            return None
        moved = float(np.sum(weight[keep] * si[keep]) / np.sum(weight[keep]))
        settled = abs(moved - centre) < 1e-6
        centre = moved
        if settled:
            break
    return centre


def wall_pair_distance(
    a: Plane, b: Plane, direction: np.ndarray, max_own_tilt_deg: float = 1.0, far: bool = False
) -> float:
    """Distance between two opposing walls of the family with normal ``direction``: plane to plane
    with their own normals (``plane_distance``) when both lie within ``max_own_tilt_deg`` of it
    and neither is ``far`` (seen only from far: its points' range noise is centimetres), else
    with the family's normal (``distance_along``); see the module text."""
    cos_limit = math.cos(math.radians(max_own_tilt_deg))
    if not far and min(abs(float(a.normal @ direction)), abs(float(b.normal @ direction))) >= cos_limit:
        return plane_distance(a, b)
    return distance_along(a, b, direction)


def is_far_face(wall: Plane, point_sigma: np.ndarray | None, params: MeasureParams | None = None) -> bool:
    """Whether a wall was seen only from far: the rms of its points' datasheet range σ is at
    least ``MeasureParams.far_face_noise_m`` (False without the cloud's σ)."""
    return _range_noise(wall, point_sigma) >= (params or MeasureParams()).far_face_noise_m


def _range_noise(wall: Plane, point_sigma: np.ndarray | None) -> float:
    """The rms of the datasheet range σ of a wall's points (0 without the cloud's σ)."""
    if point_sigma is None or not len(wall.inliers):
        return 0.0
    return float(np.sqrt(np.mean(np.square(point_sigma[wall.inliers]))))


def _max_rms(wall: Plane, best: Plane, params: MeasureParams, point_sigma: np.ndarray | None) -> float:
    """How rough a wall may be and still bound the space (``MeasureParams``)."""
    relative = params.max_wall_rms_factor * best.rms_m
    noise = params.max_wall_rms_noise_factor * _range_noise(wall, point_sigma)
    return max(relative, noise) + params.wall_rms_allowance_m


def _supported_walls(
    walls: list[Plane], params: MeasureParams, point_sigma: np.ndarray | None = None
) -> list[Plane]:
    if not walls:
        return []
    best = max(walls, key=lambda w: len(w.inliers))
    limit = max(params.min_wall_points, params.min_wall_support_fraction * len(best.inliers))
    return [
        w
        for w in walls
        if len(w.inliers) >= limit
        and w.rms_m <= _max_rms(w, best, params, point_sigma)
        and w.size_m[0] >= params.min_wall_length_m
        and w.size_m[1] >= params.min_wall_height_m
    ]


def _row_walls(
    walls: list[Plane], best: list[Plane], params: MeasureParams, point_sigma: np.ndarray | None = None
) -> list[Plane]:
    """Plumb planes through horizontal-lidar rows (near, or a far face's strip) that may bound the
    survey: long enough, and no rougher than a bounding wall may be (``_supported_walls``' rms rule)."""
    if not best:
        return []
    reference = max(best, key=lambda w: len(w.inliers))
    return [
        w
        for w in walls
        if (w.horizontal_row or w.far_strip)
        and w.size_m[0] >= params.min_wall_length_m
        and w.rms_m <= _max_rms(w, reference, params, point_sigma)
    ]


def _in_family(wall: Plane, family: _Family, params: MeasureParams) -> bool:
    angle = math.atan2(wall.normal[1], wall.normal[0])
    fam_angle = math.atan2(family.direction[1], family.direction[0])
    off = (angle - fam_angle + math.pi / 2) % math.pi - math.pi / 2  # fold modulo 180°
    return abs(off) <= math.radians(params.family_tolerance_deg)


def wall_families(walls: list[Plane], params: MeasureParams | None = None) -> tuple[_Family, _Family]:
    """The two orthogonal wall directions, from the support-weighted mean of the normals' angles mod 90°."""
    params = params or MeasureParams()
    angles = np.array([math.atan2(w.normal[1], w.normal[0]) for w in walls])
    weights = np.array([len(w.inliers) for w in walls], dtype=float)
    phi = float(np.angle(np.sum(weights * np.exp(4j * angles)))) / 4.0
    families = (
        _Family(np.array([math.cos(phi), math.sin(phi), 0.0])),
        _Family(np.array([-math.sin(phi), math.cos(phi), 0.0])),
    )
    for wall in walls:
        for fam in families:
            if _in_family(wall, fam, params):
                fam.walls.append(wall)
    return families


def _outer_group(family: _Family, outermost: Plane, outward: float, params: MeasureParams) -> list[Plane]:
    """The outermost wall with the parallel planes of the same surface beside it.

    A wall seen only from far (range noise of several centimetres) is extracted as two or three
    parallel planes a few band widths apart, one of them often behind the surface: the planes
    within ``same_surface_m`` of the outermost one, overlapping it along the wall, are one surface.
    """
    along = np.cross(np.array([0.0, 0.0, 1.0]), family.direction)
    base = float(outermost.centroid @ family.direction)

    def span(w: Plane) -> tuple[float, float]:
        c = float(w.centroid @ along)
        return c - 0.5 * w.size_m[0], c + 0.5 * w.size_m[0]

    lo0, hi0 = span(outermost)
    group = []
    for w in family.walls:
        inward = (base - float(w.centroid @ family.direction)) * outward
        lo, hi = span(w)
        overlap = min(hi, hi0) - max(lo, lo0)
        if 0.0 <= inward <= params.same_surface_m and overlap >= 0.3 * min(hi - lo, hi0 - lo0):
            group.append(w)
    return group


def _group_position(group: list[Plane], direction: np.ndarray) -> tuple[Plane, float]:
    """The best-supported plane of a group and the support-weighted mean offset of the group's
    planes from it along ``direction`` (metres)."""
    best = max(group, key=lambda w: len(w.inliers))
    sign = 1.0 if float(best.normal @ direction) >= 0 else -1.0
    weights = np.array([len(w.inliers) for w in group], dtype=float)
    shifts = np.array([sign * float(best.signed_distance(w.centroid[None])[0]) for w in group])
    return best, float(weights @ shifts / weights.sum())


def _outermost_pair(
    family: _Family, params: MeasureParams, point_sigma: np.ndarray | None = None
) -> tuple[Plane, Plane, float] | None:
    """The outermost walls of a family and the distance between their surfaces.

    Each end is the outermost wall together with the parallel planes of its surface
    (``_outer_group``), placed at their support-weighted mean; the distance is that of the two
    ends' best-supported planes (``wall_pair_distance``), corrected by the groups' mean offsets.
    """
    if len(family.walls) < 2:
        return None
    positions = [float(w.centroid @ family.direction) for w in family.walls]
    if max(positions) - min(positions) < params.min_separation_m:
        return None
    lo_group = _outer_group(family, family.walls[int(np.argmin(positions))], -1.0, params)
    hi_group = _outer_group(family, family.walls[int(np.argmax(positions))], +1.0, params)
    lo, lo_shift = _group_position(lo_group, family.direction)
    hi, hi_shift = _group_position(hi_group, family.direction)
    far = is_far_face(lo, point_sigma, params) or is_far_face(hi, point_sigma, params)
    return lo, hi, wall_pair_distance(lo, hi, family.direction, far=far) + hi_shift - lo_shift


def _path_beyond(
    pair: tuple[Plane, Plane, float] | None, family: _Family, path_xy: np.ndarray | None
) -> float:
    """How far (m) the rover's path runs beyond a pair of walls along the family's direction
    (negative: it stays between them; 0 without a pair or a path)."""
    if pair is None or path_xy is None or not len(path_xy):
        return 0.0
    lo, hi, _ = pair
    along = np.asarray(path_xy, dtype=np.float64) @ family.direction[:2]
    ends = sorted((float(lo.centroid @ family.direction), float(hi.centroid @ family.direction)))
    return max(ends[0] - float(along.min()), float(along.max()) - ends[1])


def _pair_method(lo: Plane, hi: Plane, direction: np.ndarray) -> str:
    bearing = round(math.degrees(math.atan2(direction[1], direction[0])), 1) % 180.0
    rows = sum(w.horizontal_row for w in (lo, hi))
    seen = f"; {rows} of them a plumb plane through the horizontal lidar's row" if rows else ""
    return (
        f"plane-to-plane distance between the outermost parallel walls along {bearing:.1f}° "
        f"({len(lo.inliers)} and {len(hi.inliers)} inliers, "
        f"rms {lo.rms_m * 1000:.1f} / {hi.rms_m * 1000:.1f} mm{seen})"
    )


def measure_space(
    segmentation: Segmentation,
    params: MeasureParams | None = None,
    path_xy: np.ndarray | None = None,
    point_sigma: np.ndarray | None = None,
) -> Measurements:
    """Length, width and height of the segmented space; ``missing`` says why any is absent.

    With the rover's path (``path_xy`` (N, 2), map frame), a pair of outermost walls that the path
    runs beyond does not bound the survey (its end walls were seen by the horizontal lidar alone,
    one row of points, never a plane) and is not reported as the space's extent. ``point_sigma``
    (the cloud's datasheet range σ per point, ``Cloud.range_sigma_m``) lets a wall as rough as
    its own points' range noise bound the space (``MeasureParams.max_wall_rms_noise_factor``).
    """
    params = params or MeasureParams()
    found: list[Measurement] = []
    missing: dict[str, str] = {}

    floor, ceiling = segmentation.floor, segmentation.ceiling
    if floor is not None and ceiling is not None:
        found.append(
            Measurement(
                "height",
                plane_distance(floor, ceiling),
                f"plane-to-plane distance floor to ceiling "
                f"({len(floor.inliers)} and {len(ceiling.inliers)} inliers)",
            )
        )
    else:
        missing["height"] = segmentation.reason or "floor or ceiling plane not found"

    all_walls = segmentation.of_kind(PlaneKind.WALL)
    sigma = None if point_sigma is None else np.asarray(point_sigma, dtype=np.float64)
    walls = _supported_walls(all_walls, params, sigma)
    rows = _row_walls(all_walls, walls, params, sigma)
    if len(walls) < 2:
        reason = f"{len(walls)} wall plane(s) with enough support, two opposing ones are needed"
        missing.update(length=reason, width=reason)
        return Measurements(found, missing)

    spans: list[tuple[float, str, float]] = []  # (distance, method, how far the family's walls run)
    unbounded: list[str] = []
    for family in wall_families(walls, params):
        pair = _outermost_pair(family, params, sigma)
        beyond = _path_beyond(pair, family, path_xy)
        family_rows = [w for w in rows if _in_family(w, family, params)]
        if (pair is None or beyond > params.path_margin_m) and family_rows and path_xy is not None:
            # The walls the path runs up to may be rows of the horizontal lidar alone.
            with_rows = _Family(family.direction, family.walls + family_rows)
            row_pair = _outermost_pair(with_rows, params, sigma)
            if row_pair is not None and _path_beyond(row_pair, with_rows, path_xy) <= params.path_margin_m:
                family, pair, beyond = with_rows, row_pair, 0.0
        if pair is None:
            continue
        lo, hi, distance = pair
        if beyond > params.path_margin_m:
            bearing = math.degrees(math.atan2(family.direction[1], family.direction[0])) % 180.0
            unbounded.append(
                f"the rover's path runs {beyond:.2f} m beyond the outermost wall planes along "
                f"{bearing:.1f}° (end walls seen by the horizontal lidar only, not as planes)"
            )
            continue
        run = max(w.size_m[0] for w in family.walls)
        spans.append((distance, _pair_method(lo, hi, family.direction), run))
    if len(spans) == 2:
        spans.sort(key=lambda s: -s[0])
        found.append(Measurement("length", spans[0][0], spans[0][1]))
        found.append(Measurement("width", spans[1][0], spans[1][1]))
    elif len(spans) == 1:
        distance, method, run = spans[0]
        name, other = ("width", "length") if run > distance else ("length", "width")
        found.append(Measurement(name, distance, method))
        missing[other] = (
            "; ".join(unbounded) or "no pair of opposing walls with enough support in the other direction"
        )
    else:
        reason = "; ".join(unbounded) or "no pair of opposing parallel walls with enough support"
        missing.update(length=reason, width=reason)
    return Measurements(found, missing)
