"""A bounding face whose wall plane also holds a face seen from its other side: its own points."""

from __future__ import annotations

import numpy as np

from roverscan.measure.spaces import _face_plane
from roverscan.segment.planes import Plane, PlaneKind, Segmentation
from roverscan.segment.walls import WallSegment


def face(y: float, points: int) -> WallSegment:
    """A face along x (0–6 m) at ``y``, seen from below (normal −y, towards a room at y < ``y``)."""
    normal = np.array([0.0, -1.0, 0.0])
    u_axis = np.cross([0.0, 0.0, 1.0], normal)
    return WallSegment(0, normal, float(normal[:2] @ [0.0, y]), u_axis, 0.0, 6.0, 0.0, 3.0, points, 0.01)


def test_a_face_on_a_plane_that_also_holds_a_face_seen_from_its_other_side_is_taken_on_its_own_points() -> (
    None
):
    # One plane strung at a tilt through y = 4.0 (x 0–6, seen from below) and y = 4.25 (x 20–26,
    # seen from above): the first face's own points lie on y = 4.0.
    normal = np.array([-0.0125, 1.0, 0.0]) / np.hypot(0.0125, 1.0)
    plane = Plane(
        normal,
        4.1,
        PlaneKind.WALL,
        np.arange(10),
        np.array([13.0, 4.125, 1.5]),
        np.eye(3)[:2],
        np.zeros(4),
        0.05,
    )
    seg = Segmentation([plane], np.zeros(10, dtype=np.int64))
    room_face = face(4.0, 1000)
    room_face.own_normal, room_face.own_centroid = np.array([0.0, 1.0, 0.0]), np.array([3.0, 4.0, 1.5])
    other_side = face(4.25, 3000)
    other_side.normal = -other_side.normal
    taken = _face_plane(seg, [room_face, other_side], room_face)
    assert abs(taken.offset_m - 4.0) < 1e-9 and abs(float(taken.normal[0])) < 1e-12
    assert _face_plane(seg, [room_face], room_face) is plane  # one side only: the wall plane
