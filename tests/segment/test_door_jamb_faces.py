"""A door's jamb faces from returns measured 1.5-2 m away (range σ 1.5-2 cm), not only the precise."""

from __future__ import annotations

import numpy as np

from roverscan.cloud.build import PointSource
from roverscan.segment.planes import segment_planes
from roverscan.segment.synthetic import Rectangle
from roverscan.segment.walls import WallParams, wall_segments

L, W, H, T = 8.0, 5.0, 3.0, 0.2  # the room, its y = 0 wall's thickness
D0, D1, HEAD = 3.0, 3.9, 2.1  # the door in the y = 0 wall
ROW_Z = 0.245  # the horizontal lidar's height


def _room_with_a_door() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Points, their source and range σ: a room whose y = 0 wall has a 0.9 m door. The horizontal
    lidar's row runs along the wall; beside each jamb its innermost returns stray 1.5-3 cm into the
    door (each placed with its own revolution's pose), and each jamb face holds 12 returns measured
    from 1.5-2 m (σ 1.8 cm, spread across the face by it), none of them precise."""
    rng = np.random.default_rng(3)
    rects = [
        Rectangle((0, 0, 0), (L, 0, 0), (0, W, 0)),  # floor
        Rectangle((0, 0, H), (L, 0, 0), (0, W, 0)),  # ceiling
        Rectangle((0, 0, 0), (0, W, 0), (0, 0, H)),  # wall x = 0
        Rectangle((L, 0, 0), (0, W, 0), (0, 0, H)),  # wall x = L
        Rectangle((0, W, 0), (L, 0, 0), (0, 0, H)),  # wall y = W
        Rectangle((0, 0, 0), (D0, 0, 0), (0, 0, H)),  # wall y = 0, beside and above the door
        Rectangle((D1, 0, 0), (L - D1, 0, 0), (0, 0, H)),
        Rectangle((D0, 0, HEAD), (D1 - D0, 0, 0), (0, 0, H - HEAD)),
        Rectangle((D0, -T, HEAD), (D1 - D0, 0, 0), (0, T, 0)),  # the lintel's underside
    ]
    total = sum(r.area for r in rects)
    surfaces = np.vstack([r.sample(int(80_000 * r.area / total) + 50, rng, 0.003) for r in rects])
    # The row on the wall's face, 1 cm apart, and two strays inside the door beside each jamb.
    row_x = np.concatenate([np.arange(0.5, D0, 0.01), [D0 + 0.015, D0 + 0.03], [D1 - 0.015, D1 - 0.03]])
    row_x = np.concatenate([row_x, np.arange(D1 + 0.01, L - 0.5, 0.01)])
    row = np.column_stack([row_x, rng.normal(0.0, 0.0005, row_x.size), np.full(row_x.size, ROW_Z)])
    faces = []
    for x in (D0, D1):
        depth = rng.uniform(-T + 0.02, -0.02, 12)
        faces.append(np.column_stack([x + rng.normal(0.0, 0.018, 12), depth, np.full(12, ROW_Z)]))
    face_points = np.vstack(faces)
    points = np.vstack([surfaces, row, face_points])
    source = np.concatenate(
        [
            np.full(len(surfaces), PointSource.VERTICAL),
            np.full(len(row) + len(face_points), PointSource.HORIZONTAL),
        ]
    ).astype(np.uint8)
    sigma = np.concatenate([np.full(len(surfaces) + len(row), 0.0005), np.full(len(face_points), 0.018)])
    return points, source, sigma


def _door_width(params: WallParams) -> float:
    points, source, sigma = _room_with_a_door()
    seg = segment_planes(points)
    walls = wall_segments(points, seg, params, source=source, range_sigma=sigma)
    doors = [o for w in walls for o in w.openings if o.kind == "door"]
    assert len(doors) == 1
    return doors[0].width_m


def test_jamb_faces_seen_from_two_metres_place_the_door() -> None:
    # The faces' 12 returns place each jamb to about 1.8 / sqrt(12) = 0.5 cm.
    assert abs(_door_width(WallParams()) - (D1 - D0)) < 0.015
    # Kept to the precise returns (σ ≤ 5 mm) the faces are not seen, and the row's innermost
    # returns, 1.5-3 cm inside the door, narrow it.
    assert _door_width(WallParams(jamb_face_max_sigma_m=0.005)) < (D1 - D0) - 0.03
