"""Wall segments with their openings, spaces from a map, and their plane-to-plane dimensions."""

from __future__ import annotations

import numpy as np

from roverscan.measure.spaces import measure_spaces, opening_measurements, place_openings
from roverscan.segment.planes import segment_planes
from roverscan.segment.spaces import find_spaces, occupancy_from_cloud
from roverscan.segment.synthetic import box_room_surfaces
from roverscan.segment.walls import grid_free_test, wall_segments


def _room(length: float = 8.0, width: float = 5.0, height: float = 3.0) -> np.ndarray:
    rng = np.random.default_rng(4)
    rects = box_room_surfaces(length, width, height, window=True, pillar=False)
    total = sum(r.area for r in rects)
    return np.vstack([r.sample(int(60_000 * r.area / total) + 50, rng, 0.004) for r in rects])


def test_room_walls_window_and_dimensions() -> None:
    points = _room()
    seg = segment_planes(points)
    prob, origin = occupancy_from_cloud(points, seg, 0.05)
    walls = wall_segments(points, seg, is_free=grid_free_test(prob, 0.05, origin))
    faces = [w for w in walls if w.length_m > 2.0]  # the window's reveals may form small segments
    assert len(faces) == 4
    for w in faces:  # every face is seen from inside the room
        centre = w.point_at(0.5 * (w.u_min_m + w.u_max_m))
        assert float((np.array([4.0, 2.5]) - centre) @ w.normal[:2]) > 0
        assert abs(w.height_m - 3.0) < 0.02
    windows = [o for w in faces for o in w.openings]
    assert len(windows) == 1 and windows[0].kind == "window"
    assert abs(windows[0].width_m - 1.5) < 0.05  # 4 cm point spacing here: the jamb is found to about that
    assert abs(windows[0].sill_m - 0.9) < 0.03 and abs(windows[0].head_m - 2.1) < 0.03
    spaces = find_spaces(prob, 0.05, origin, np.array([[4.0, 2.5]]))
    assert [s.name for s in spaces] == ["room-1"]
    dims = measure_spaces(spaces, seg, walls)
    assert abs(dims.value("room-1.length") - 8.0) < 0.005
    assert abs(dims.value("room-1.width") - 5.0) < 0.005
    assert abs(dims.value("room-1.height") - 3.0) < 0.005
    box = dims.boxes["room-1"]
    assert np.allclose(box.centre_xy, [4.0, 2.5], atol=0.01)
    names = [m.name for m in opening_measurements(place_openings(walls))]
    assert names == ["window-1.width", "window-1.height"]


def test_two_spaces_joined_by_a_door_are_named_in_visit_order() -> None:
    # 0.05 m map: a corridor 12 x 2.5 m and a room 5 x 5 m south of it, a 0.9 m door between.
    res = 0.05
    prob = np.full((200, 300), 0.9, dtype=np.float32)

    def free(x0: float, x1: float, y0: float, y1: float) -> None:
        prob[int(y0 / res) : int(y1 / res), int(x0 / res) : int(x1 / res)] = 0.1

    free(1.0, 13.0, 6.0, 8.5)  # corridor
    free(4.0, 9.0, 0.85, 5.85)  # room
    free(6.0, 6.9, 5.85, 6.0)  # door through the 0.15 m wall
    path = np.array([[2.0, 7.2], [6.45, 7.2], [6.45, 3.0], [6.45, 7.2], [12.0, 7.2]])
    spaces = find_spaces(prob, res, (0.0, 0.0), path)
    assert [s.name for s in spaces] == ["corridor", "room-1"]
    assert abs(spaces[0].area_m2 - 30.0) < 1.5 and abs(spaces[1].area_m2 - 25.0) < 1.5
    assert find_spaces(np.full((10, 10), 0.5, np.float32), res, (0.0, 0.0)) == []


def test_a_long_space_ends_where_its_cells_do_not_at_its_percentiles() -> None:
    # A 55 m × 2.4 m corridor of 5 cm cells (centres 2.5 cm inside its faces) with a door's cells
    # reaching 15 cm into one side wall: the 1st/99th percentiles trim 0.55 m off each end, more
    # than the search for its end walls allows; its edges are its end cells.
    from roverscan.segment.spaces import Space

    xs, ys = np.meshgrid(np.arange(0.025, 55.0, 0.05), np.arange(0.025, 2.4, 0.05))
    door = np.stack(np.meshgrid(np.arange(20.025, 20.9, 0.05), np.arange(2.425, 2.55, 0.05)), -1)
    cells = np.vstack([np.column_stack([xs.ravel(), ys.ravel()]), door.reshape(-1, 2)])
    space = Space("corridor", cells, 0.05, True, 0)
    lo, hi = space.span_along(np.array([1.0, 0.0]))
    assert lo > 0.5 and hi < 54.5
    lo, hi = space.edges_along(np.array([1.0, 0.0]))
    assert abs(lo - 0.025) < 1e-9 and abs(hi - 54.975) < 1e-9
    lo, hi = space.edges_along(np.array([0.0, 1.0]))  # the door's cells are not the corridor's edge
    assert abs(lo - 0.025) < 1e-9 and abs(hi - 2.375) < 1e-9


def _corridor_seen_by_two_rovers() -> tuple[np.ndarray, float, list[np.ndarray]]:
    """A 20 x 2.5 m corridor (walls 0.15 m, pillars 0.25 m proud of its north wall every 6 m) on a
    0.05 m map, surveyed by two rovers driving at each other along it and stopping 1 m apart;
    each rover's lidar saw the other's scanner column (0.05 m round) along its path and where it
    stopped, which the map holds as occupied cells."""
    res = 0.05
    prob = np.full((int(3.1 / res), int(20.6 / res)), 0.5, dtype=np.float32)
    rows, cols = np.indices(prob.shape)
    x, y = (cols + 0.5) * res - 0.3, (rows + 0.5) * res - 0.3
    prob[(x > -0.15) & (x < 20.15) & (y > -0.15) & (y < 2.65)] = 0.95
    prob[(x > 0.0) & (x < 20.0) & (y > 0.0) & (y < 2.5)] = 0.05
    for px in np.arange(3.0, 20.0, 6.0):
        prob[(abs(x - px) < 0.2) & (y > 2.25) & (y < 2.5)] = 0.95
    r1 = np.column_stack([np.linspace(1.0, 9.4, 200), np.full(200, 1.2)])
    r2 = np.column_stack([np.linspace(19.0, 10.4, 200), np.full(200, 1.3)])
    for path in (r1, r2):
        for cx, cy in np.vstack([path[::6], path[-1:]]):
            prob[np.hypot(x - cx, y - cy) < 0.06] = 0.9
    return prob, res, [r1, r2]


def test_other_rovers_seen_on_their_paths_do_not_split_a_corridor() -> None:
    prob, res, paths = _corridor_seen_by_two_rovers()
    origin = (-0.3, -0.3)
    # Taken as walls, the rovers' bodies narrow the corridor beside the pillars to less than a
    # door's width, and the paths lie on them: no space the rovers entered, no corridor.
    assert [s.name for s in find_spaces(prob, res, origin, paths[0], paths_xy=[])] == ["unentered-1"]
    spaces = find_spaces(prob, res, origin, paths[0], paths_xy=paths)
    assert [s.name for s in spaces] == ["corridor"]
    cells = spaces[0].cells_xy
    # Its cells reach the true walls and no farther: the paths free only the rovers' footprints.
    assert cells[:, 0].min() > 0.0 and cells[:, 0].max() < 20.0
    assert cells[:, 1].min() > 0.0 and cells[:, 1].max() < 2.5
    assert abs(spaces[0].area_m2 - (50.0 - 4 * 0.4 * 0.25)) < 1.0
    lo, hi = spaces[0].edges_along(np.array([1.0, 0.0]))
    assert lo < 0.1 and hi > 19.9
