"""The ray caster against walls, openings, pillars, floor, ceiling and moving cylinders."""

from __future__ import annotations

import math

import numpy as np
import pytest
from sim_worlds import room

from roverscan.sim.geometry import (
    CEILING_SURFACE,
    FACE_JAMB,
    FACE_PILLAR,
    FACE_WALL,
    FLOOR_SURFACE,
    NO_SURFACE,
    OBSTACLE_SURFACE_BASE,
    Cylinders,
    WorldGeometry,
    is_ledge,
)


def cast_one(geometry: WorldGeometry, origin, direction, circles=None):
    d = np.asarray(direction, dtype=float)
    d = d / np.linalg.norm(d)
    return geometry.cast(np.array([origin], dtype=float), d[None, :], circles)


@pytest.fixture
def holed_room() -> WorldGeometry:
    # South side (polyline from x = -0.1): a window over x 2.0..3.0; east side (polyline
    # distance 6.2 at its start, y = -0.1): a door over y 1.5..2.5.
    world = room(
        width=6.0,
        depth=4.0,
        pillars=[{"x_m": 3.0, "y_m": 3.0, "size_x_m": 0.4, "size_y_m": 0.6}],
        openings=[
            {"kind": "window", "start_m": 2.1, "width_m": 1.0, "sill_m": 0.9, "head_m": 2.1},
            {"kind": "door", "start_m": 6.2 + 1.6, "width_m": 1.0, "sill_m": 0.0, "head_m": 2.1},
        ],
    )
    return WorldGeometry.from_world(world)


def test_wall_at_known_distance_is_hit_there(holed_room: WorldGeometry) -> None:
    hits = holed_room.cast(
        np.array([[1.0, 1.0, 0.245]] * 3),
        np.array([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [-1.0, 0.0, 0.0]]),
    )
    np.testing.assert_allclose(hits.range, [5.0, 1.0, 1.0], atol=1e-9)
    assert all(holed_room.kind[s] == FACE_WALL for s in hits.surface)
    np.testing.assert_allclose(hits.cos_incidence, 1.0)
    np.testing.assert_allclose(hits.point[0], [6.0, 1.0, 0.245], atol=1e-9)


def test_oblique_hit_reports_incidence(holed_room: WorldGeometry) -> None:
    hits = cast_one(
        holed_room, (1.0, 1.0, 0.5), (math.cos(math.radians(60)), -math.sin(math.radians(60)), 0.0)
    )
    assert hits.range[0] == pytest.approx(1.0 / math.sin(math.radians(60)))
    assert hits.cos_incidence[0] == pytest.approx(math.sin(math.radians(60)))


def test_ray_through_window_passes_but_below_sill_hits(holed_room: WorldGeometry) -> None:
    through = cast_one(holed_room, (2.5, 1.0, 1.5), (0.0, -1.0, 0.0))
    assert np.isinf(through.range[0]) and through.surface[0] == NO_SURFACE
    below_sill = cast_one(holed_room, (2.5, 1.0, 0.5), (0.0, -1.0, 0.0))
    assert below_sill.range[0] == pytest.approx(1.0)
    above_head = cast_one(holed_room, (2.5, 1.0, 2.5), (0.0, -1.0, 0.0))
    assert above_head.range[0] == pytest.approx(1.0)
    # Through the window and down: the floor beyond the wall.
    down = cast_one(holed_room, (2.5, 1.0, 1.9), (0.0, -1.0, -0.5))
    assert down.surface[0] == FLOOR_SURFACE
    assert down.point[0, 1] == pytest.approx(1.0 - 1.9 / 0.5)


def test_ray_through_door_passes_and_jamb_blocks_oblique_rays(holed_room: WorldGeometry) -> None:
    through = cast_one(holed_room, (5.0, 2.0, 0.245), (1.0, 0.0, 0.0))
    assert np.isinf(through.range[0])
    beside = cast_one(holed_room, (5.0, 1.0, 0.245), (1.0, 0.0, 0.0))
    assert beside.range[0] == pytest.approx(1.0)
    # Crosses the door's edge y = 1.5 at x ≈ 6.13, inside the wall's thickness: the jamb.
    jamb = cast_one(holed_room, (5.95, 2.0, 0.5), (0.2, -0.55, 0.0))
    assert holed_room.kind[jamb.surface[0]] == FACE_JAMB
    assert jamb.point[0, 1] == pytest.approx(1.5)
    assert jamb.range[0] == pytest.approx(math.hypot(0.5 * 0.2 / 0.55, 0.5))


def test_pillar_faces(holed_room: WorldGeometry) -> None:
    west = cast_one(holed_room, (1.0, 3.0, 0.245), (1.0, 0.0, 0.0))
    south = cast_one(holed_room, (3.0, 1.5, 0.245), (0.0, 1.0, 0.0))
    assert west.range[0] == pytest.approx(1.8)
    assert south.range[0] == pytest.approx(1.2)
    assert holed_room.kind[west.surface[0]] == FACE_PILLAR


def test_outer_corner_is_solid(holed_room: WorldGeometry) -> None:
    hits = cast_one(holed_room, (7.0, 5.0, 1.0), (-1.0, -1.0, 0.0))
    assert hits.range[0] == pytest.approx(math.hypot(0.8, 0.8), abs=1e-6)


def test_floor_and_ceiling(holed_room: WorldGeometry) -> None:
    down = cast_one(holed_room, (1.0, 1.0, 0.245), (0.0, 1.0, -1.0))
    up = cast_one(holed_room, (1.0, 1.0, 0.245), (0.0, 0.0, 1.0))
    assert down.surface[0] == FLOOR_SURFACE and down.range[0] == pytest.approx(0.245 * math.sqrt(2))
    assert up.surface[0] == CEILING_SURFACE and up.range[0] == pytest.approx(3.0 - 0.245)


def test_cylinders_move_per_ray(holed_room: WorldGeometry) -> None:
    origins = np.array([[1.0, 1.0, 0.245], [1.0, 1.0, 0.245], [1.0, 1.0, 0.5]])
    directions = np.array([[1.0, 0.0, 0.0]] * 3)
    # Ray 0 sees the cylinder at x = 2, ray 1 at x = 4 (it moved), ray 2 passes above it.
    centres = np.array([[[2.0, 1.0]], [[4.0, 1.0]], [[2.0, 1.0]]])
    circles = Cylinders(centres, np.array([0.1]), np.array([0.0]), np.array([0.3]), np.array([0.4]))
    hits = holed_room.cast(origins, directions, circles)
    np.testing.assert_allclose(hits.range, [0.9, 2.9, 5.0])
    assert list(hits.surface[:2]) == [OBSTACLE_SURFACE_BASE, OBSTACLE_SURFACE_BASE]
    assert hits.reflectivity[0] == pytest.approx(0.4)
    assert hits.cos_incidence[0] == pytest.approx(1.0)


def test_chunked_cast_matches_single_rays(holed_room: WorldGeometry) -> None:
    rng = np.random.default_rng(3)
    n = 5000
    origins = np.column_stack([rng.uniform(0.5, 5.5, n), rng.uniform(0.5, 3.5, n), rng.uniform(0.1, 2.9, n)])
    directions = rng.normal(size=(n, 3))
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    together = holed_room.cast(origins, directions)
    for i in rng.choice(n, 40, replace=False):
        alone = holed_room.cast(origins[i : i + 1], directions[i : i + 1])
        assert alone.range[0] == together.range[i]
        assert alone.surface[0] == together.surface[i]


def test_ledges_inside_openings(holed_room: WorldGeometry) -> None:
    # Rising through the door just below its head (2.1 m): the head's underside inside the wall.
    head = cast_one(holed_room, (5.5, 2.0, 1.86), (1.0, 0.0, 0.4))
    assert is_ledge(head.surface)[0]
    assert head.point[0, 2] == pytest.approx(2.1) and head.point[0, 0] == pytest.approx(6.1)
    # Falling through the window just above its sill (0.9 m): the sill's top.
    sill = cast_one(holed_room, (2.5, 0.5, 1.2), (0.0, -1.0, -0.5))
    assert is_ledge(sill.surface)[0]
    assert sill.point[0, 2] == pytest.approx(0.9) and sill.point[0, 1] == pytest.approx(-0.1)
    assert sill.cos_incidence[0] == pytest.approx(0.5 / math.hypot(1.0, 0.5))
    # A door has no sill: falling through it reaches the floor beyond.
    floor = cast_one(holed_room, (5.5, 2.0, 0.3), (1.0, 0.0, -0.1))
    assert floor.surface[0] == FLOOR_SURFACE
