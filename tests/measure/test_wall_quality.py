"""Scoring of the cloud's wall points against the true wall faces of a world."""

from __future__ import annotations

import numpy as np
import pytest

from roverscan.scoring import wall_cloud_error
from roverscan.session.records import TruePath
from roverscan.sim.world import load_world


def _survey_frame(world_xy: np.ndarray, yaw: float, origin: np.ndarray) -> np.ndarray:
    """World positions expressed in a map frame whose origin is at ``origin`` turned by ``yaw``."""
    c, s = np.cos(yaw), np.sin(yaw)
    return (world_xy - origin) @ np.array([[c, -s], [s, c]])


def test_points_on_the_true_faces_score_their_noise_in_any_map_frame() -> None:
    world = load_world("corridor")  # interior faces y = 0 and y = 2.5, windows in y = 0 from x = 4.25
    rng = np.random.default_rng(1)
    n = 20000
    x = rng.uniform(0.5, 3.5, n)  # between the west end and the first window, before the first pillar
    y = np.where(rng.uniform(size=n) < 0.5, 0.0, 2.5) + rng.normal(0.0, 0.004, n)
    z = rng.uniform(0.1, 2.9, n)
    # A window's sill top, seen by the vertical lidar: on the sill surface, not on a face.
    sill = np.column_stack([rng.uniform(4.6, 5.4, 500), rng.uniform(-0.19, -0.01, 500), np.full(500, 0.9)])
    world_points = np.vstack([np.column_stack([x, y, z]), sill])
    # The map frame is base_link at the start pose (1, 1.2, 180°): the alignment must undo it.
    t = np.linspace(0.0, 10.0, 50)
    true_path = TruePath(t, 1.0 + 0.3 * t, np.full_like(t, 1.2), np.full_like(t, np.pi))
    origin, yaw = np.array([1.0, 1.2]), np.pi
    map_points = np.column_stack([_survey_frame(world_points[:, :2], yaw, origin), world_points[:, 2]])
    poses = np.column_stack([_survey_frame(np.column_stack([true_path.x, true_path.y]), yaw, origin), t * 0])
    err = wall_cloud_error(map_points, t, poses, true_path, world)
    assert err.points == n + 500
    assert 0.0035 < err.rmse_m < 0.0045  # the 4 mm noise, the sill points on their surface
    assert err.beyond_10cm == 0.0
    # The same points 3 cm off their faces score 3 cm.
    shifted = map_points.copy()
    shifted[:n, 1] += np.where(world_points[:n, 1] > 1.0, 0.03, -0.03) * -1.0  # map y is world −y
    assert abs(wall_cloud_error(shifted[:n], t, poses, true_path, world).median_m - 0.03) < 0.003


def test_measured_spaces_are_matched_to_true_rooms_by_where_they_lie() -> None:
    from roverscan.scoring import true_space_dimensions

    world = load_world("academic-block")
    # Map frame turned by 90° and shifted: survey (x, y) = world (y − 10.75, −(x − 1.0)).
    rotation = np.array([[0.0, -1.0], [1.0, 0.0]])  # survey → world
    translation = np.array([1.0, 10.75])
    centroids = {
        "corridor": np.array([0.0, -10.0]),  # world (11, 10.75): the corridor
        "room-1": np.array([-6.0, -2.0]),  # world (3, 4.75): the first south room
        "room-2": np.array([6.0, -18.0]),  # world (19, 16.75): the third north room
        "outside": np.array([0.0, 30.0]),  # world (−29, 10.75): no room
    }
    matches = true_space_dimensions(centroids, rotation, translation, world)
    assert set(matches) == {"corridor", "room-1", "room-2"}
    assert matches["corridor"] == ("corridor", {"length": 22.5, "width": 2.5, "height": 3.2})
    assert matches["room-1"][0] == "south-room-1"
    assert matches["room-2"][0] == "north-room-3"
    length, width = matches["room-2"][1]["length"], matches["room-2"][1]["width"]
    assert abs(length - 9.35) < 1e-9 and abs(width - 7.425) < 1e-9


def test_wall_errors_are_split_by_distance_from_the_rovers_path() -> None:
    from roverscan.scoring import rmse_by_path_distance

    path = np.column_stack([np.linspace(0.0, 10.0, 101), np.zeros(101)])
    near = np.column_stack([np.linspace(0.0, 10.0, 300), np.full(300, 1.0)])  # 1 m from the path
    far = np.column_stack([np.linspace(0.0, 10.0, 100), np.full(100, 4.0)])  # 4 m from it
    distance = np.concatenate([np.full(300, 0.001), np.full(100, 0.04)])
    bands = rmse_by_path_distance(distance, np.vstack([near, far]), path)
    assert set(bands) == {"0-1.5 m", "3-6 m"}
    assert bands["0-1.5 m"][0] == pytest.approx(0.001) and bands["0-1.5 m"][1] == pytest.approx(0.75)
    assert bands["3-6 m"][0] == pytest.approx(0.04) and bands["3-6 m"][1] == pytest.approx(0.25)
