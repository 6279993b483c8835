"""A space's width where one bounding face is taken on its own points: measured at that face."""

from __future__ import annotations

import math

import numpy as np

from roverscan.measure.dimensions import wall_pair_distance
from roverscan.measure.spaces import _pair_distance
from roverscan.segment.planes import Plane, PlaneKind


def wall(tilt_deg: float, through: tuple[float, float], centroid_x: float) -> Plane:
    """A plumb wall plane along x, turned ``tilt_deg`` (normal about +y), through the point
    ``through``, its centroid on it at ``centroid_x``."""
    t = math.radians(tilt_deg)
    n = np.array([-math.sin(t), math.cos(t), 0.0])
    offset = float(n[:2] @ through)
    centroid = np.array([centroid_x, (offset - n[0] * centroid_x) / n[1], 1.5])
    return Plane(n, offset, PlaneKind.WALL, np.arange(10), centroid, np.eye(3)[:2], np.zeros(4), 0.02)


DIRECTION = np.array([0.0, 1.0, 0.0])


def test_a_face_on_its_own_points_is_measured_at_its_points_not_at_the_other_walls_centroid() -> None:
    # The room spans x 0-12 m; its south wall runs on to x = 32 m (centroid at x = 16), the north
    # face taken on its own points (x 0-12 m, centroid at x = 6) turned 0.3 deg by its noise.
    south = wall(0.0, (16.0, 0.0), 16.0)
    north = wall(0.3, (6.0, 8.25), 6.0)
    assert abs(_pair_distance(south, north, DIRECTION, [False, True]) - 8.25) < 1e-9
    assert abs(_pair_distance(north, south, -DIRECTION, [True, False]) - 8.25) < 1e-9
    # Plane to plane, the north face's tilt is carried 10 m to the south wall's centroid: +2.6 cm.
    assert wall_pair_distance(south, north, DIRECTION) - 8.25 > 0.02


def test_wall_planes_on_both_sides_or_a_face_tilted_beyond_the_tolerance_are_taken_as_before() -> None:
    south = wall(0.0, (16.0, 0.0), 16.0)
    north = wall(0.3, (6.0, 8.25), 6.0)
    for own in ([False, False], [True, True]):
        assert _pair_distance(south, north, DIRECTION, own) == wall_pair_distance(south, north, DIRECTION)
    steep = wall(2.0, (6.0, 8.25), 6.0)
    assert _pair_distance(south, steep, DIRECTION, [False, True]) == wall_pair_distance(
        south, steep, DIRECTION
    )
