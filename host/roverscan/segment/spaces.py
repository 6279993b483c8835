"""Spaces (rooms, corridors) from the 2D occupancy map.

0. Every cell a rover's body covered while driving (within ``driven_radius_m`` of any rover's
   path) is free floor, whatever the map says: the occupied cells there are the other rovers'
   bodies, which each rover's lidar saw moving along their paths and, at a meeting, standing
   face to face, and which would otherwise close the corridor between them like a door.
1. Free cells (probability of occupancy below ``free_below``) away from every occupied cell by
   more than ``door_close_m`` are the spaces' cores: a door or any gap up to twice that wide is
   closed, so each room's core is separate from the corridor's.
2. Cores are 4-connected components; those of at least ``min_area_m2`` are spaces. Each space
   then takes back the free cells within ``door_close_m`` of its core (nearest core wins), so
   its cells reach its walls again.
3. The rover's trajectory tells which spaces it entered and in which order. Spaces are named by
   that order: the first entered space whose cells are at least ``corridor_aspect`` times longer
   than wide is ``corridor``, the others ``room-1``, ``room-2``, … in the order they were
   entered; spaces seen only through an opening are ``unentered-1``, … by area.

A cloud without a SLAM map gets one from its own points (``occupancy_from_cloud``): floor points
mark free cells, wall points occupied ones.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from roverscan.segment.paths import FOOTPRINT_RADIUS_M, MAX_PATH_STEP_M, densified
from roverscan.segment.planes import PlaneKind, Segmentation

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class SpaceParams:
    """Tuning of space detection on the occupancy map."""

    free_below: float = 0.35
    occupied_above: float = 0.65
    door_close_m: float = 0.55
    min_area_m2: float = 2.0
    corridor_aspect: float = 3.0
    driven_radius_m: float = FOOTPRINT_RADIUS_M  # a rover's body about its path (segment.paths)
    max_path_step_m: float = MAX_PATH_STEP_M


@dataclass
class Space:
    """A room or corridor: its map cells (centres, x–y) and whether the rover entered it."""

    name: str
    cells_xy: FloatArray  # (K, 2) centres of the space's free cells
    resolution_m: float
    entered: bool
    first_visit: int | None  # index of the first trajectory pose inside, when entered

    @property
    def area_m2(self) -> float:
        """Free area of the space as the map saw it."""
        return float(len(self.cells_xy) * self.resolution_m**2)

    @property
    def centroid_xy(self) -> FloatArray:
        """Centre of the space's cells."""
        return np.asarray(self.cells_xy.mean(axis=0), dtype=np.float64)

    def span_along(self, direction: FloatArray) -> tuple[float, float]:
        """Lowest and highest position of the space's cells along a horizontal direction (1st/99th pct)."""
        s = self.cells_xy @ np.asarray(direction)[:2]
        return float(np.percentile(s, 1.0)), float(np.percentile(s, 99.0))

    def edges_along(self, direction: FloatArray, min_share: float = 0.5) -> tuple[float, float]:
        """Where the space ends along a horizontal direction: from its cells' 1st/99th percentile
        outwards while the cells across it (in slices one map cell wide) still number
        ``min_share`` of the median slice's. The percentiles alone trim 1 % of the extent at each
        end (0.55 m of a 55 m corridor, more than the search for its end walls allows); a door's
        few cells reaching into the wall stay out."""
        lo, hi = self.span_along(direction)
        s = self.cells_xy @ np.asarray(direction)[:2]
        start = float(s.min())
        bin_m = self.resolution_m
        bins = np.round((s - start) / bin_m).astype(np.int64)  # on axis, a slice is a row of cells
        counts = np.bincount(bins)
        first, last = round((lo - start) / bin_m), min(round((hi - start) / bin_m), len(counts) - 1)
        if last <= first:
            return lo, hi
        enough = min_share * float(np.median(counts[first : last + 1]))
        while first > 0 and counts[first - 1] >= enough:
            first -= 1
        while last < len(counts) - 1 and counts[last + 1] >= enough:
            last += 1
        inside = (bins >= first) & (bins <= last)
        return min(lo, float(s[inside].min())), max(hi, float(s[inside].max()))

    def summary(self) -> dict[str, Any]:
        """The space as plain numbers, for reports."""
        return {
            "name": self.name,
            "entered": self.entered,
            "area_m2": round(self.area_m2, 2),
            "centroid_xy_m": [round(float(c), 3) for c in self.centroid_xy],
        }


def occupancy_from_cloud(
    points: FloatArray, segmentation: Segmentation, resolution_m: float = 0.05
) -> tuple[NDArray[np.float32], tuple[float, float]]:
    """An occupancy map (probabilities, origin) from a segmented cloud: floor free, walls occupied."""
    pts = np.asarray(points, dtype=np.float64)
    lo = pts[:, :2].min(axis=0) - 0.5
    shape = np.ceil((pts[:, :2].max(axis=0) + 0.5 - lo) / resolution_m).astype(np.int64)
    prob = np.full((int(shape[1]), int(shape[0])), 0.5, dtype=np.float32)
    for kind, value in ((PlaneKind.FLOOR, 0.1), (PlaneKind.WALL, 0.9)):
        for plane in segmentation.of_kind(kind):
            ij = np.floor((pts[plane.inliers, :2] - lo) / resolution_m).astype(np.int64)
            prob[ij[:, 1], ij[:, 0]] = value
    return prob, (float(lo[0]), float(lo[1]))


def find_spaces(
    probabilities: NDArray[np.floating[Any]],
    resolution_m: float,
    origin_xy: tuple[float, float],
    trajectory_xy: FloatArray | None = None,
    params: SpaceParams | None = None,
    paths_xy: Sequence[FloatArray] | None = None,
) -> list[Space]:
    """The spaces of an occupancy map (rows along y, columns along x), named; see the module text.

    ``trajectory_xy`` names the spaces (the order they were entered in); ``paths_xy`` are every
    rover's paths in the map's frame, whose cells are free (step 0), by default the trajectory.
    """
    from scipy import ndimage

    p = params or SpaceParams()
    prob = np.asarray(probabilities, dtype=np.float32)
    if prob.ndim != 2 or prob.size == 0:
        return []
    free = prob < p.free_below
    occupied = prob > p.occupied_above
    if paths_xy is None:
        paths_xy = [] if trajectory_xy is None else [trajectory_xy]
    driven = driven_cells(prob.shape, resolution_m, origin_xy, paths_xy, p)
    free |= driven
    occupied &= ~driven
    clearance = ndimage.distance_transform_edt(~occupied) * resolution_m
    cores, count = ndimage.label(free & (clearance > p.door_close_m))
    if count == 0:
        return []
    areas = np.bincount(cores.ravel(), minlength=count + 1) * resolution_m**2
    areas[0] = 0.0
    keep = np.flatnonzero(areas >= p.min_area_m2)
    if keep.size == 0:
        return []
    relabel = np.zeros(count + 1, dtype=np.int64)
    relabel[keep] = np.arange(1, keep.size + 1)
    cores = relabel[cores]
    # Every free cell near a core joins its nearest core.
    distance, (ri, ci) = ndimage.distance_transform_edt(cores == 0, return_indices=True)
    labels = np.where(free & (distance * resolution_m <= p.door_close_m + resolution_m), cores[ri, ci], 0)

    rows, cols = np.nonzero(labels)
    lab = labels[rows, cols]
    centres = np.column_stack(
        [origin_xy[0] + (cols + 0.5) * resolution_m, origin_xy[1] + (rows + 0.5) * resolution_m]
    )
    first_visit: dict[int, int] = {}
    if trajectory_xy is not None and len(trajectory_xy):
        tr, tc, inside = map_cells(np.asarray(trajectory_xy), resolution_m, origin_xy, prob.shape)
        visits = np.zeros(len(tc), dtype=np.int64)
        visits[inside] = cores[tr[inside], tc[inside]]
        for i, k in enumerate(visits.tolist()):
            if k and int(k) not in first_visit:
                first_visit[int(k)] = i

    spaces: list[tuple[int, FloatArray]] = [(k, centres[lab == k]) for k in range(1, keep.size + 1)]
    entered = sorted((first_visit[k], k) for k in first_visit)
    named: list[Space] = []
    corridor_named = False
    room = 0
    for visit, k in entered:
        cells = next(c for kk, c in spaces if kk == k)
        if not corridor_named and _aspect(cells) >= p.corridor_aspect:
            name, corridor_named = "corridor", True
        else:
            room += 1
            name = f"room-{room}"
        named.append(Space(name, cells, resolution_m, True, visit))
    unentered = sorted(((len(c), k, c) for k, c in spaces if k not in first_visit), key=lambda t: -t[0])
    for n, (_, _, cells) in enumerate(unentered, start=1):
        named.append(Space(f"unentered-{n}", cells, resolution_m, False, None))
    return named


def map_cells(
    xy: FloatArray, resolution_m: float, origin_xy: tuple[float, float], shape: tuple[int, ...]
) -> tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.bool_]]:
    """The map cell (row along y, column along x) of each position (N, 2+) and whether it lies
    inside a map of ``shape``."""
    col = np.floor((xy[:, 0] - origin_xy[0]) / resolution_m).astype(np.int64)
    row = np.floor((xy[:, 1] - origin_xy[1]) / resolution_m).astype(np.int64)
    inside = (row >= 0) & (row < shape[0]) & (col >= 0) & (col < shape[1])
    return row, col, inside


def driven_cells(
    shape: tuple[int, ...],
    resolution_m: float,
    origin_xy: tuple[float, float],
    paths_xy: Sequence[FloatArray],
    params: SpaceParams | None = None,
) -> NDArray[np.bool_]:
    """The cells (rows along y, columns along x) within ``driven_radius_m`` of any rover's path
    (``segment.paths``), the distance taken between cell centres."""
    from scipy import ndimage

    p = params or SpaceParams()
    path = densified(paths_xy, 0.5 * resolution_m, p.max_path_step_m)
    on_path = np.zeros(shape[:2], dtype=bool)
    row, col, inside = map_cells(path, resolution_m, origin_xy, on_path.shape)
    on_path[row[inside], col[inside]] = True
    if not on_path.any():
        return on_path
    return np.asarray(ndimage.distance_transform_edt(~on_path) * resolution_m <= p.driven_radius_m)


def _aspect(cells: FloatArray) -> float:
    """Length over width of a set of cells, along their principal axes."""
    if len(cells) < 3:
        return 1.0
    centred = cells - cells.mean(axis=0)
    _, vectors = np.linalg.eigh(centred.T @ centred)
    s = centred @ vectors
    spans = np.percentile(s, 99.0, axis=0) - np.percentile(s, 1.0, axis=0)
    return float(spans.max() / max(spans.min(), 1e-6))
