"""Scoring against ground truth: the only place processing looks at what a simulation knew.

ATE follows Sturm et al. 2012 (TUM RGB-D benchmark): the estimated positions are aligned to the
true ones by the rigid motion minimising the squared error (Umeyama 1991, without scale, here in
SE(2)), then the root mean square of the remaining position errors is reported.

The cloud's wall points are scored by their distance to the true wall faces of the simulated
world after the same alignment (``wall_cloud_error``).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from roverscan.session.records import FloatArray, TruePath

if TYPE_CHECKING:
    from roverscan.sim.world import World


# The 3D products' targets by kind of dimension -> (unit, target): errors of lengths in per cent,
# of everything else in centimetres.
DIMENSION_TARGETS: dict[str, tuple[str, float]] = {
    "length": ("%", 0.2),
    "width": ("cm", 1.0),
    "height": ("cm", 1.0),
    "opening width": ("cm", 2.0),
    "opening height": ("cm", 2.0),
}


def dimension_kind(name: str) -> str:
    """The kind of target a dimension row is held to, from its name (``door-1.width`` is an opening
    width, ``room-1.length`` a length)."""
    space, _, measure = name.rpartition(".")
    return f"opening {measure}" if space.startswith(("door-", "window-")) else measure


def true_poses_at(path: TruePath, times: FloatArray) -> FloatArray:
    """The true (x, y, yaw) at ``times``, interpolated; yaw through its unwrapped angle."""
    yaw = np.unwrap(path.yaw)
    return np.column_stack(
        [np.interp(times, path.t, path.x), np.interp(times, path.t, path.y), np.interp(times, path.t, yaw)]
    )


def align_se2(estimated_xy: FloatArray, true_xy: FloatArray) -> tuple[FloatArray, FloatArray]:
    """Rotation (2×2) and translation (2,) taking estimated positions onto true ones (Umeyama)."""
    mu_e, mu_t = estimated_xy.mean(axis=0), true_xy.mean(axis=0)
    cov = (true_xy - mu_t).T @ (estimated_xy - mu_e) / len(estimated_xy)
    u, _, vt = np.linalg.svd(cov)
    s = np.diag([1.0, np.sign(np.linalg.det(u @ vt))])
    rotation = u @ s @ vt
    return rotation, mu_t - rotation @ mu_e


@dataclass
class TrajectoryError:
    ate_rmse_m: float
    ate_max_m: float
    heading_rmse_deg: float
    poses: int


def absolute_trajectory_error(stamps: FloatArray, poses: FloatArray, path: TruePath) -> TrajectoryError:
    """ATE of estimated base_link poses (N, 3) at ``stamps`` against the true path."""
    inside = (stamps >= path.t[0]) & (stamps <= path.t[-1])
    stamps, poses = stamps[inside], poses[inside]
    truth = true_poses_at(path, stamps)
    rotation, translation = align_se2(poses[:, :2], truth[:, :2])
    aligned = poses[:, :2] @ rotation.T + translation
    errors = np.linalg.norm(aligned - truth[:, :2], axis=1)
    dyaw = poses[:, 2] + np.arctan2(rotation[1, 0], rotation[0, 0]) - truth[:, 2]
    dyaw = (dyaw + np.pi) % (2 * np.pi) - np.pi
    return TrajectoryError(
        ate_rmse_m=float(np.sqrt(np.mean(errors**2))),
        ate_max_m=float(errors.max()),
        heading_rmse_deg=float(np.degrees(np.sqrt(np.mean(dyaw**2)))),
        poses=len(stamps),
    )


@dataclass
class WallCloudError:
    """How far the wall-labelled points of the cloud lie from the true wall faces.

    ``rmse_m`` is over every wall point; ``within_10cm_rmse_m`` and ``beyond_10cm`` separate the
    noise on the faces from points the segmentation gave to a wall that lie on none.
    """

    rmse_m: float
    median_m: float
    p95_m: float
    within_10cm_rmse_m: float
    beyond_10cm: float  # share of the points
    points: int
    # Per band of distance from the rover's path ("0-1.5 m", …): RMSE and share of the points. The
    # RPLidar's σ is 0.5 mm below 1.5 m and 1 % of the range beyond, so a face the rover never
    # came near is as noisy as the range it was seen from.
    by_path_distance: dict[str, tuple[float, float]] = field(default_factory=dict)

    def summary(self) -> dict[str, Any]:
        """Plain numbers for report.json."""
        return {
            "wall_rmse_m": round(self.rmse_m, 5),
            "wall_median_m": round(self.median_m, 5),
            "wall_p95_m": round(self.p95_m, 5),
            "wall_within_10cm_rmse_m": round(self.within_10cm_rmse_m, 5),
            "wall_beyond_10cm_share": round(self.beyond_10cm, 5),
            "wall_points": self.points,
            "wall_rmse_by_path_distance": {
                band: {"rmse_m": round(rmse, 5), "share": round(share, 4)}
                for band, (rmse, share) in self.by_path_distance.items()
            },
        }


# Bands of a wall point's horizontal distance from the rover's path, metres.
PATH_DISTANCE_BANDS = ((0.0, 1.5), (1.5, 3.0), (3.0, 6.0), (6.0, float("inf")))


def rmse_by_path_distance(
    distance: FloatArray, points_xy: FloatArray, path_xy: FloatArray
) -> dict[str, tuple[float, float]]:
    """RMSE of ``distance`` and the share of the points in each band of distance from the path."""
    from scipy.spatial import cKDTree

    away, _ = cKDTree(path_xy).query(points_xy)
    bands: dict[str, tuple[float, float]] = {}
    for lo, hi in PATH_DISTANCE_BANDS:
        inside = (away >= lo) & (away < hi)
        if inside.any():
            label = f"{lo:g}-{hi:g} m" if np.isfinite(hi) else f"{lo:g}+ m"
            bands[label] = (float(np.sqrt(np.mean(distance[inside] ** 2))), float(np.mean(inside)))
    return bands


def true_vertical_edges(world: World, z_above_floor: float) -> FloatArray:
    """The world's vertical faces cut at one height, as 2D segments (K, 2, 2) in the world frame.

    Every straight wall piece is a solid rectangle (its centre line ± half its thickness) broken by
    the openings that span this height; every pillar is a box from floor to ceiling. The edges of
    these rectangles are the wall faces, the reveals and jambs of the openings, and the pillars'
    sides. Edges shared inside a wall junction lie within solid material: no surface point is
    nearer to them than to the faces, so they do not change the distance of a point in the open.
    """
    from roverscan.sim.world import pillar_corners, wall_slabs

    rectangles: list[FloatArray] = []
    for slab in wall_slabs(world):
        if z_above_floor > slab.height:
            continue
        cuts = sorted((s0, s1) for s0, s1, sill, head in slab.openings if sill < z_above_floor < head)
        start = 0.0
        pieces = []
        for s0, s1 in cuts:
            if s0 > start:
                pieces.append((start, s0))
            start = max(start, s1)
        if start < slab.length:
            pieces.append((start, slab.length))
        half = 0.5 * slab.thickness * slab.normal
        for s0, s1 in pieces:
            p0, p1 = slab.a + s0 * slab.direction, slab.a + s1 * slab.direction
            rectangles.append(np.array([p0 - half, p1 - half, p1 + half, p0 + half]))
    rectangles += [pillar_corners(pillar) for pillar in world.pillars]
    if not rectangles:
        return np.zeros((0, 2, 2))
    corners = np.stack(rectangles)  # (R, 4, 2)
    return np.stack([corners, np.roll(corners, -1, axis=1)], axis=2).reshape(-1, 2, 2)


def distance_to_segments(points_xy: FloatArray, segments: FloatArray, chunk: int = 20_000) -> FloatArray:
    """Distance (N,) of each 2D point to the nearest of the segments (K, 2, 2)."""
    out = np.full(len(points_xy), np.inf)
    if len(segments) == 0:
        return out
    a, d = segments[:, 0], segments[:, 1] - segments[:, 0]
    dd = np.maximum(np.einsum("kj,kj->k", d, d), 1e-18)
    for lo in range(0, len(points_xy), chunk):
        p = points_xy[lo : lo + chunk, None, :] - a[None]  # (n, K, 2)
        s = np.clip(np.einsum("nkj,kj->nk", p, d) / dd, 0.0, 1.0)
        r = p - s[..., None] * d[None]
        out[lo : lo + chunk] = np.sqrt(np.einsum("nkj,nkj->nk", r, r).min(axis=1))
    return out


def distance_to_opening_surfaces(points: FloatArray, world: World) -> FloatArray:
    """Distance (N,) of 3D world-frame points (z above the floor) to the nearest sill top or head
    (lintel underside) of any opening: the wall's horizontal surfaces within its thickness."""
    from roverscan.sim.world import wall_slabs

    out = np.full(len(points), np.inf)
    for slab in wall_slabs(world):
        rel = points[:, :2] - slab.a
        u, v = rel @ slab.direction, np.abs(rel @ slab.normal)
        dv = np.maximum(v - 0.5 * slab.thickness, 0.0)
        for s0, s1, sill, head in slab.openings:
            dxy = np.hypot(np.maximum.reduce([s0 - u, u - s1, np.zeros_like(u)]), dv)
            for surface in (sill, head) if sill > 0 else (head,):
                out = np.minimum(out, np.hypot(dxy, points[:, 2] - surface))
    return out


def wall_cloud_error(
    wall_points: FloatArray, stamps: FloatArray, poses: FloatArray, path: TruePath, world: World
) -> WallCloudError:
    """Distances of wall-labelled survey-frame points to the nearest true vertical face.

    The survey frame is taken into the world frame by the rigid motion that aligns the reference
    rover's estimated base_link poses (``stamps``, ``poses``) with its true path, the alignment of
    the ATE (Umeyama, SE(2)), so the figure holds the map's own distortion, not a fit to the
    truth. Points are cut into height bands at every sill, head and wall top; in each band the
    distance is the horizontal one to that band's faces (``true_vertical_edges``), or the one to a
    sill top or head when that is nearer (``distance_to_opening_surfaces``).
    """
    inside = (stamps >= path.t[0]) & (stamps <= path.t[-1])
    truth = true_poses_at(path, stamps[inside])
    rotation, translation = align_se2(poses[inside, :2], truth[:, :2])
    xy = wall_points[:, :2] @ rotation.T + translation
    z = wall_points[:, 2]  # the map frame's z = 0 is the floor base_link stands on
    breaks = {0.0, world.height_m}
    for slab_wall in world.walls:
        breaks.add(world.wall_height(slab_wall))
        for o in slab_wall.openings:
            breaks.update((o.sill_m, o.head_m))
    edges = np.array(sorted(breaks))
    band = np.clip(np.searchsorted(edges, z) - 1, 0, len(edges) - 2)
    distance = np.full(len(xy), np.inf)
    for b in np.unique(band):
        members = band == b
        middle = 0.5 * (edges[b] + edges[b + 1])
        distance[members] = distance_to_segments(xy[members], true_vertical_edges(world, middle))
    distance = np.minimum(distance, distance_to_opening_surfaces(np.column_stack([xy, z]), world))
    if not len(distance) or not np.isfinite(distance).all():
        raise ValueError("no wall points, or a world without walls at the points' heights")
    near = distance <= 0.1
    return WallCloudError(
        rmse_m=float(np.sqrt(np.mean(distance**2))),
        median_m=float(np.median(distance)),
        p95_m=float(np.percentile(distance, 95)),
        within_10cm_rmse_m=float(np.sqrt(np.mean(distance[near] ** 2))) if near.any() else float("nan"),
        beyond_10cm=float(np.mean(~near)),
        points=len(distance),
        by_path_distance=rmse_by_path_distance(distance, wall_points[:, :2], poses[:, :2]),
    )


def survey_to_world(stamps: FloatArray, poses: FloatArray, path: TruePath) -> tuple[FloatArray, FloatArray]:
    """Rotation (2×2) and translation (2,) taking survey-frame x–y into the world frame: the ATE's
    alignment of the reference rover's estimated poses with its true path."""
    inside = (stamps >= path.t[0]) & (stamps <= path.t[-1])
    truth = true_poses_at(path, stamps[inside])
    return align_se2(poses[inside, :2], truth[:, :2])


def true_space_dimensions(
    centroids_xy: dict[str, FloatArray], rotation: FloatArray, translation: FloatArray, world: World
) -> dict[str, tuple[str, dict[str, float]]]:
    """Match measured spaces to the world's ``[[spaces]]`` by geometry: the true space whose
    rectangle holds the measured space's centroid (survey frame, aligned into the world).

    Returns, per measured space name, the true space's name and its ``length`` (longer side),
    ``width`` (shorter side) and ``height`` (floor to ceiling). A true space is given to one
    measured space at most: the first whose centroid lies in it.
    """
    matches: dict[str, tuple[str, dict[str, float]]] = {}
    taken: set[str] = set()
    for name, centroid in centroids_xy.items():
        x, y = rotation @ np.asarray(centroid, dtype=np.float64) + translation
        for space in world.spaces:
            if space.name in taken or not space.contains(float(x), float(y)):
                continue
            sides = sorted((space.x_max_m - space.x_min_m, space.y_max_m - space.y_min_m))
            matches[name] = (space.name, {"length": sides[1], "width": sides[0], "height": world.height_m})
            taken.add(space.name)
            break
    return matches


@dataclass(frozen=True)
class TrueOpening:
    """A door or window of the simulated world: its centre in the wall (world x–y), its size."""

    kind: str
    centre_xy: FloatArray
    width_m: float
    height_m: float


def true_openings(world: World) -> list[TrueOpening]:
    """Every opening of the world, one per straight wall piece it cuts (``wall_slabs``)."""
    from roverscan.sim.world import wall_slabs

    found: list[TrueOpening] = []
    for slab in wall_slabs(world):
        for s0, s1, sill, head in slab.openings:
            centre = slab.a + 0.5 * (s0 + s1) * slab.direction
            found.append(TrueOpening("door" if sill <= 0.0 else "window", centre, s1 - s0, head - sill))
    return found


def match_true_openings(
    centres_xy: dict[str, FloatArray],
    kinds: dict[str, str],
    rotation: FloatArray,
    translation: FloatArray,
    world: World,
    max_distance_m: float = 0.5,
) -> dict[str, TrueOpening]:
    """Measured openings (survey-frame centres, aligned into the world) matched to the world's
    openings of the same kind by the nearest centre within ``max_distance_m``; a true opening is
    given to one measured opening at most, the nearest."""
    candidates: list[tuple[float, str, int]] = []
    truth = true_openings(world)
    for name, centre in centres_xy.items():
        xy = rotation @ np.asarray(centre, dtype=np.float64) + translation
        for k, opening in enumerate(truth):
            d = float(np.linalg.norm(xy - opening.centre_xy))
            if opening.kind == kinds[name] and d <= max_distance_m:
                candidates.append((d, name, k))
    matches: dict[str, TrueOpening] = {}
    taken: set[int] = set()
    for _d, name, k in sorted(candidates):
        if name not in matches and k not in taken:
            matches[name] = truth[k]
            taken.add(k)
    return matches
