"""The rovers' paths as space the rovers' bodies filled: never a wall.

Where a rover drove, its chassis (0.20 x 0.17 m) was; whatever another rover's lidar saw there
was that rover, not a surface of the building. Its returns make occupied cells along its path in
the 2D map (``segment.spaces``) and, measured from near, straight rows of precise
horizontal-lidar returns (``segment.planes``' row walls), most of all where two rovers meet
face to face.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

FloatArray = NDArray[np.float64]

# Half the diagonal of the rover's 0.20 x 0.17 m chassis is 0.13 m; another rover's lidar sees its
# scanner column (0.05 m round, on base_link), which the map holds up to 0.2 m off that rover's path
# as placed in the survey frame (the two rovers' poses and the map's 5 cm cells). The nearest
# wall cells lie 0.4 m off the paths (a door's jambs as a rover drives through it).
FOOTPRINT_RADIUS_M = 0.25
# Consecutive poses farther apart than this are not joined (a jump, not a drive).
MAX_PATH_STEP_M = 1.0


def densified(
    paths_xy: Sequence[FloatArray], spacing_m: float, max_step_m: float = MAX_PATH_STEP_M
) -> FloatArray:
    """Every path's positions (x, y), its poses joined by straight steps of at most ``max_step_m``
    sampled every ``spacing_m`` or closer; (0, 2) without any."""
    out = [np.zeros((0, 2))]
    for path in paths_xy:
        xy = np.asarray(path, dtype=np.float64)
        if xy.ndim != 2 or xy.shape[0] == 0:
            continue
        xy = xy[:, :2]
        xy = xy[np.all(np.isfinite(xy), axis=1)]
        if not len(xy):
            continue
        step = np.diff(xy, axis=0)
        length = np.hypot(step[:, 0], step[:, 1])
        pieces = np.where(length <= max_step_m, np.maximum(np.ceil(length / spacing_m), 1), 0).astype(
            np.int64
        )
        start = np.repeat(np.arange(len(step)), pieces)
        first = np.repeat(np.cumsum(pieces) - pieces, pieces)
        t = (np.arange(len(start)) - first) / np.maximum(pieces[start], 1)
        out += [xy, xy[start] + t[:, None] * step[start]]
    return np.vstack(out)


def near_paths(
    xy: FloatArray, paths_xy: Sequence[FloatArray], radius_m: float = FOOTPRINT_RADIUS_M
) -> NDArray[np.bool_]:
    """Which positions (N, 2+) lie within ``radius_m`` (horizontally) of any rover's path."""
    from scipy.spatial import cKDTree

    positions = np.asarray(xy, dtype=np.float64)
    near = np.zeros(len(positions), dtype=bool)
    path = densified(paths_xy, 0.25 * radius_m)
    if not len(path) or not len(positions):
        return near
    distance, _ = cKDTree(path).query(positions[:, :2], k=1, distance_upper_bound=radius_m)
    return np.asarray(distance <= radius_m)
