"""A room's width from its two faces' layers of returns inside the room, not from their planes."""

from __future__ import annotations

import math

import numpy as np

from roverscan.measure.spaces import SpaceMeasureParams, measure_spaces
from roverscan.segment.planes import Plane, PlaneKind, Segmentation
from roverscan.segment.spaces import Space
from roverscan.segment.walls import WallSegment

UP = np.array([0.0, 0.0, 1.0])


def _layer(rng: np.random.Generator, x: tuple[float, float], y: float, n: int, sigma: float, side: float):
    """Far returns of a face at ``y`` seen from the side ``side`` (±1 in y): spread along their
    rays (here across the face) by ``sigma``; points, σ per point, view vectors."""
    pts = np.column_stack([rng.uniform(*x, n), y + rng.normal(0.0, sigma, n), rng.uniform(0.1, 2.9, n)])
    view = np.tile([0.0, side, 0.0], (n, 1))
    return pts, np.full(n, sigma), view


def _plane(normal: np.ndarray, offset: float, inliers: np.ndarray, pts: np.ndarray) -> Plane:
    return Plane(
        normal,
        offset,
        PlaneKind.WALL,
        inliers,
        pts[inliers].mean(axis=0),
        np.eye(3)[:2],
        np.array([0, 12, 0, 3]),
        0.05,
    )


def _face(index: int, normal: np.ndarray, offset: float) -> WallSegment:
    u_axis = np.cross(UP, normal)
    return WallSegment(index, normal, offset, u_axis, -50.0, 50.0, 0.0, 3.0, 1000, 0.05)


def _room(shift_north_m: float = 0.0):
    """A room x 0–12 m, y 0–8.25 m: its south face seen from 7 m (σ 7 cm), the north face from
    5 m (σ 5 cm); the north face's plane is turned 0.5° by its noise and runs on to x = 30 m
    (other rooms), where it is what it is; a jamb's precise returns lie 5 cm behind the north
    face; the east and west walls cross both faces."""
    rng = np.random.default_rng(3)
    south, s_sig, s_view = _layer(rng, (0.0, 12.0), 0.0, 6000, 0.07, +1.0)
    north, n_sig, n_view = _layer(rng, (0.0, 12.0), 8.25 + shift_north_m, 5000, 0.05, -1.0)
    beyond, b_sig, b_view = _layer(rng, (12.5, 30.0), 8.40, 5000, 0.05, -1.0)  # other rooms' part
    jamb = np.column_stack([rng.uniform(5.0, 5.1, 300), np.full(300, 8.30), rng.uniform(0.1, 2.0, 300)])
    ends = np.vstack(
        [
            np.column_stack([np.full(2000, x), rng.uniform(0.0, 8.25, 2000), rng.uniform(0.1, 2.9, 2000)])
            for x in (0.0, 12.0)
        ]
    )
    points = np.vstack([south, north, beyond, jamb, ends])
    sigma = np.concatenate([s_sig, n_sig, b_sig, np.full(300, 0.0005), np.full(4000, 0.0005)])
    view = np.vstack(
        [s_view, n_view, b_view, np.tile([1.0, 0.0, 0.0], (300, 1)), np.tile([1.0, 0.0, 0.0], (4000, 1))]
    )
    n_s, n_e = len(south), len(south) + len(north)
    labels = np.full(len(points), -1)
    labels[:n_s] = 0
    labels[n_s : n_e + len(beyond)] = 1
    labels[len(points) - 4000 :] = 2
    t = math.radians(0.5)
    tilted = np.array([-math.sin(t), math.cos(t), 0.0])
    planes = [
        _plane(np.array([0.0, 1.0, 0.0]), 0.0, np.flatnonzero(labels == 0), points),
        _plane(tilted, float(tilted[:2] @ [20.0, 8.35]), np.flatnonzero(labels == 1), points),
        _plane(np.array([1.0, 0.0, 0.0]), 0.0, np.flatnonzero(labels == 2), points),
    ]
    seg = Segmentation(planes, labels)
    faces = [_face(0, np.array([0.0, 1.0, 0.0]), 0.0), _face(1, -tilted, -planes[1].offset_m)]
    xs, ys = np.meshgrid(np.arange(0.025, 12.0, 0.05), np.arange(0.025, 8.25, 0.05))
    space = Space("room-1", np.column_stack([xs.ravel(), ys.ravel()]), 0.05, True, 0)
    return space, seg, faces, points, sigma, view


def _width(room, **kw) -> float | None:
    space, seg, faces, points, sigma, view = room
    dims = measure_spaces([space], seg, faces, SpaceMeasureParams(**kw), points, sigma, view)
    # One wall direction only (no end faces): the room runs further along x, so this is its width.
    return dims.value("room-1.width")


def test_a_face_is_placed_by_its_layer_inside_the_room_not_by_its_tilted_plane() -> None:
    room = _room()
    assert abs(_width(room) - 8.25) < 0.004
    # The planes alone: the north plane's tilt and its part beyond the room put centimetres on it.
    assert abs(_width(room, face_points=False) - 8.25) > 0.02


def test_a_millimetre_move_of_a_face_moves_the_width_by_a_millimetre() -> None:
    base = _width(_room())
    moved = _width(_room(shift_north_m=0.001))
    assert abs(moved - base - 0.001) < 0.0005


def test_without_the_points_the_planes_are_measured_as_before() -> None:
    space, seg, faces, points, sigma, view = _room()
    dims = measure_spaces([space], seg, faces)
    assert dims.value("room-1.width") == _width((space, seg, faces, points, sigma, view), face_points=False)
