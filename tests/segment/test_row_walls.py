"""End walls seen by the horizontal lidar alone: plumb planes through its row, and the length they bound."""

from __future__ import annotations

import numpy as np

from roverscan.cloud.build import Cloud, PointSource
from roverscan.measure.dimensions import measure_space
from roverscan.segment.planes import (
    PlaneKind,
    Segmentation,
    SegmentationParams,
    _Fragment,
    _local_sigma,
    _refit_unambiguous,
    _robust_sigma,
    segment_planes,
)

LENGTH, WIDTH, HEIGHT, SCANNER_Z = 12.0, 2.4, 3.0, 0.245


def corridor_cloud(end_sigma_m: float, seed: int = 0, far_end_face_sigma_m: float | None = None) -> Cloud:
    """A corridor x ∈ [0, 12], y ∈ [0, 2.4]: floor, ceiling and side walls swept by the vertical
    lidar (σ 1 cm), the horizontal lidar's row on the side walls, and on the end walls the row
    alone (points 2 cm apart, noise ``end_sigma_m`` across the wall). With
    ``far_end_face_sigma_m`` the end wall at x = 12 is also seen by the vertical lidar from far
    (that noise across it), as when the rover turned several metres away."""
    rng = np.random.default_rng(seed)
    parts, sources, sigmas = [], [], []

    def add(points: np.ndarray, source: PointSource, sigma: float) -> None:
        parts.append(points)
        sources.append(np.full(len(points), source, np.uint8))
        sigmas.append(np.full(len(points), sigma))

    n = 20_000
    x, y = rng.uniform(0.0, LENGTH, n), rng.uniform(0.0, WIDTH, n)
    add(np.column_stack([x, y, rng.normal(0.0, 0.005, n)]), PointSource.VERTICAL, 0.005)
    add(np.column_stack([x, y, HEIGHT + rng.normal(0.0, 0.01, n)]), PointSource.VERTICAL, 0.01)
    for side in (0.0, WIDTH):
        x, z = rng.uniform(0.5, LENGTH - 0.5, n), rng.uniform(0.0, HEIGHT, n)
        add(np.column_stack([x, side + rng.normal(0.0, 0.005, n), z]), PointSource.VERTICAL, 0.005)
        row_x = np.arange(0.5, LENGTH - 0.5, 0.02)
        add(
            np.column_stack([row_x, np.full_like(row_x, side), np.full_like(row_x, SCANNER_Z)]),
            PointSource.HORIZONTAL,
            0.0005,
        )
    for end in (0.0, LENGTH):
        row_y = np.arange(0.05, WIDTH - 0.05, 0.02)
        across = end + rng.normal(0.0, end_sigma_m, len(row_y))
        add(
            np.column_stack([across, row_y, np.full_like(row_y, SCANNER_Z)]),
            PointSource.HORIZONTAL,
            end_sigma_m,
        )
    if far_end_face_sigma_m is not None:
        m = 4000
        y, z = rng.uniform(0.0, WIDTH, m), rng.uniform(0.0, HEIGHT, m)
        across = LENGTH + rng.normal(0.0, far_end_face_sigma_m, m)
        add(np.column_stack([across, y, z]), PointSource.VERTICAL, far_end_face_sigma_m)
    points = np.concatenate(parts)
    return Cloud(
        points,
        np.concatenate(sources),
        np.ones(len(points), np.int64),
        0.02,
        len(points),
        None,
        np.concatenate(sigmas),
    )


PATH = np.column_stack([np.linspace(1.0, LENGTH - 1.0, 50), np.full(50, 1.2)])


def test_end_walls_measured_from_near_become_row_walls_that_bound_the_length() -> None:
    cloud = corridor_cloud(end_sigma_m=0.0005)
    segmentation = segment_planes(cloud)
    rows = [p for p in segmentation.planes if p.horizontal_row]
    assert sorted(round(float(p.offset_m), 3) for p in rows) == [0.0, 12.0]
    assert all(abs(p.normal[0]) > 0.999 and p.normal[2] == 0.0 for p in rows)
    assert all(p.summary()["seen_by"] == "horizontal lidar row" for p in rows)
    dims = measure_space(segmentation, path_xy=PATH)
    length = dims.value("length")
    assert length is not None and abs(length - LENGTH) < 0.002
    assert "horizontal lidar's row" in next(m.method for m in dims if m.name == "length")
    width = dims.value("width")
    assert width is not None and abs(width - WIDTH) < 0.002


def test_a_row_inside_a_far_face_of_the_same_wall_is_a_row_wall_of_its_own() -> None:
    # The end wall at x = 12 seen by the vertical lidar from far (σ 6 cm): RANSAC's plane of it
    # takes the row measured from near into its band. The row still becomes a row wall, and the
    # length is measured on it; the far face stays a wall plane without the row's points.
    cloud = corridor_cloud(end_sigma_m=0.0005, far_end_face_sigma_m=0.06)
    segmentation = segment_planes(cloud)
    rows = [p for p in segmentation.planes if p.horizontal_row]
    assert sorted(round(float(p.offset_m), 3) for p in rows) == [0.0, 12.0]
    far = [
        p for p in segmentation.of_kind(PlaneKind.WALL) if not p.horizontal_row and abs(p.normal[0]) > 0.99
    ]
    assert far and all(p.rms_m > 0.03 for p in far)
    horizontal = cloud.source == PointSource.HORIZONTAL
    assert not any(horizontal[p.inliers].any() for p in far)
    dims = measure_space(segmentation, path_xy=PATH)
    length = dims.value("length")
    assert length is not None and abs(length - LENGTH) < 0.002
    # Rows searched only among the returns no plane took: the far face holds the row, and the
    # length is not measured.
    only_untaken = segment_planes(cloud, SegmentationParams(row_in_far_face_sigma_m=np.inf))
    assert [round(float(p.offset_m), 3) for p in only_untaken.planes if p.horizontal_row] == [0.0]
    assert measure_space(only_untaken, path_xy=PATH).value("length") is None


def test_rows_seen_only_from_far_are_no_walls_and_the_length_stays_unmeasured() -> None:
    # σ 5 cm: the end walls were seen from 5 m only; a scatter, not a wall the rover drove up to.
    segmentation = segment_planes(corridor_cloud(end_sigma_m=0.05))
    assert not any(p.horizontal_row for p in segmentation.planes)
    dims = measure_space(segmentation, path_xy=PATH)
    assert dims.value("length") is None
    assert "no pair of opposing walls" in dims.missing["length"]


def test_without_range_sigmas_no_row_walls_are_fitted() -> None:
    cloud = corridor_cloud(end_sigma_m=0.0005)
    cloud.range_sigma_m = None
    segmentation = segment_planes(cloud)
    assert not any(p.horizontal_row for p in segmentation.planes)


def test_rows_taken_by_a_plane_at_the_scanner_s_height_are_row_walls() -> None:
    # A low shelf at the scanner's height, swept by the vertical lidar, seeds a horizontal plane
    # that every horizontal-lidar return at that height lies in: it takes the end walls' rows
    # (here two passes of each) and is made mostly of them. Rows are searched among its returns.
    base = corridor_cloud(end_sigma_m=0.0005)
    rng = np.random.default_rng(1)
    n = 250
    shelf = np.column_stack([rng.uniform(4.0, 6.0, n), rng.uniform(0.3, 0.9, n), np.full(n, SCANNER_Z)])
    row_y = np.arange(0.06, WIDTH - 0.05, 0.02)
    second = np.vstack(
        [
            np.column_stack([np.full_like(row_y, end), row_y, np.full_like(row_y, SCANNER_Z)])
            for end in (0.0, LENGTH)
        ]
    )
    points = np.vstack([base.points, shelf, second])
    source = np.concatenate(
        [
            base.source,
            np.full(n, PointSource.VERTICAL, np.uint8),
            np.full(len(second), PointSource.HORIZONTAL, np.uint8),
        ]
    )
    assert base.range_sigma_m is not None
    sigma = np.concatenate([base.range_sigma_m, np.full(n, 0.002), np.full(len(second), 0.0005)])
    cloud = Cloud(points, source, np.ones(len(points), np.int64), 0.02, len(points), None, sigma)
    segmentation = segment_planes(cloud)
    scan_height = [
        p
        for p in segmentation.of_kind(PlaneKind.OTHER)
        if abs(p.normal[2]) > 0.99 and abs(p.offset_m - SCANNER_Z) < 0.01
    ]
    assert len(scan_height) == 1 and len(scan_height[0].inliers) == n  # the shelf's points alone are left
    rows = [p for p in segmentation.planes if p.horizontal_row]
    assert sorted(round(float(p.offset_m), 3) for p in rows) == [0.0, 12.0]
    length = measure_space(segmentation, path_xy=PATH).value("length")
    assert length is not None and abs(length - LENGTH) < 0.002


def test_a_room_face_beside_a_door_measured_from_near_is_a_row_wall_along_the_whole_face() -> None:
    # The room behind the side wall y = 0 (its room face at y = -0.15) has a door at x 5.0-5.9:
    # from the doorway the horizontal lidar measures the face beside the door from near (a 1.2 m
    # run each side, σ 0.5 mm) and, farther along the room, the rest of that face from far
    # (σ 3 cm). Each near run is a piece of that longer face, not a wall of its own: the row is
    # the whole face on that side of the door, the piece with the farther returns along it
    # (``extend_row_pieces``); the end walls, whose lines carry on only past the corners, stay
    # rows of their own.
    base = corridor_cloud(end_sigma_m=0.0005)
    rng = np.random.default_rng(2)
    face_y = -0.15
    near_x = np.concatenate([np.arange(3.8, 5.0, 0.02), np.arange(5.9, 7.1, 0.02)])
    far_x = np.concatenate([np.arange(1.0, 3.8, 0.02), np.arange(7.1, 10.0, 0.02)])
    near = np.column_stack([near_x, np.full_like(near_x, face_y), np.full_like(near_x, SCANNER_Z)])
    far = np.column_stack([far_x, face_y + rng.normal(0.0, 0.03, len(far_x)), np.full_like(far_x, SCANNER_Z)])
    assert base.range_sigma_m is not None
    points = np.vstack([base.points, near, far])
    source = np.concatenate([base.source, np.full(len(near) + len(far), PointSource.HORIZONTAL, np.uint8)])
    sigma = np.concatenate([base.range_sigma_m, np.full(len(near), 0.0005), np.full(len(far), 0.03)])
    cloud = Cloud(points, source, np.ones(len(points), np.int64), 0.02, len(points), None, sigma)
    segmentation = segment_planes(cloud)
    rows = [p for p in segmentation.planes if p.horizontal_row]
    ends = sorted(round(float(p.offset_m), 3) for p in rows if abs(p.normal[0]) > 0.99)
    assert ends == [0.0, 12.0]
    faces = [p for p in rows if abs(p.normal[1]) > 0.99]
    assert len(faces) == 2  # one each side of the door
    for face in faces:
        # Bounded by the whole face, labelled with its precise piece alone.
        assert face.size_m[0] > 2.5
        assert face.reach is not None and len(face.reach) > 0
        index = next(i for i, plane in enumerate(segmentation.planes) if plane is face)
        assert not np.any(segmentation.labels[face.reach] == index)
        assert np.all(sigma[face.inliers] <= 0.001)
        along = cloud.points[face.inliers, 0]
        assert along.max() - along.min() < 1.25  # the 1.2 m precise piece
        assert abs(abs(face.offset_m) - 0.15) < 0.015
    length = measure_space(segmentation, path_xy=PATH).value("length")
    assert length is not None and abs(length - LENGTH) < 0.002
    # Refused as before when the pieces are not followed along the face.
    refused = segment_planes(cloud, SegmentationParams(extend_row_pieces=False))
    assert sorted(round(float(p.offset_m), 3) for p in refused.planes if p.horizontal_row) == [0.0, 12.0]
    # Without the continuation rule both pieces of the room face become row walls.
    pieces = segment_planes(cloud, SegmentationParams(max_row_continuation_m=np.inf))
    beside_door = [p for p in pieces.planes if p.horizontal_row and abs(p.normal[1]) > 0.99]
    assert len(beside_door) == 2


def test_a_plane_at_the_scanner_s_height_leaves_a_far_face_its_horizontal_returns() -> None:
    # A face at y = 5 seen from far (σ 4 cm), most of its returns from the horizontal lidar,
    # holding the precise returns of a door reveal behind it (x = 6, up to 8 cm behind); a plane at
    # the scanner's height made of horizontal-lidar returns has every one of the face's
    # horizontal returns in its band. The face's final fit keeps them and is not pulled onto
    # the reveal; with the scanner-height plane counted as a surface it is.
    rng = np.random.default_rng(3)
    face_y, n_h, n_v, n_r, n_s = 5.0, 3000, 150, 450, 3000
    x_h, x_v = rng.uniform(2.0, 10.0, n_h), rng.uniform(2.0, 10.0, n_v)
    far_h = np.column_stack([x_h, face_y + rng.normal(0.0, 0.04, n_h), np.full(n_h, SCANNER_Z)])
    far_v = np.column_stack([x_v, face_y + rng.normal(0.0, 0.04, n_v), rng.uniform(0.0, HEIGHT, n_v)])
    reveal = np.column_stack(
        [np.full(n_r, 6.0), rng.uniform(face_y, face_y + 0.08, n_r), rng.uniform(0.0, 2.1, n_r)]
    )
    floor_level = np.column_stack(
        [rng.uniform(0.0, 12.0, n_s), rng.uniform(0.0, 4.8, n_s), np.full(n_s, SCANNER_Z)]
    )
    points = np.vstack([far_h, far_v, reveal, floor_level])
    h, v = int(PointSource.HORIZONTAL), int(PointSource.VERTICAL)
    source = np.array([h] * n_h + [v] * (n_v + n_r) + [h] * n_s, np.uint8)
    sigma = np.concatenate([np.full(n_h + n_v, 0.04), np.full(n_r, 0.0005), np.full(n_s, 0.01)])
    face_members = np.arange(n_h + n_v + n_r)
    height_members = np.concatenate([np.arange(n_h), np.arange(n_h + n_v + n_r, len(points))])
    params = SegmentationParams()

    def refit(with_source: bool) -> _Fragment:
        face = _Fragment(np.array([0.0, 1.0, 0.0]), face_y, face_members, face_members)
        height = _Fragment(np.array([0.0, 0.0, 1.0]), SCANNER_Z, height_members, height_members)
        kinds = [PlaneKind.WALL, PlaneKind.OTHER]
        _refit_unambiguous(points, [face, height], kinds, params, sigma, source if with_source else None)
        return face

    face = refit(with_source=True)
    assert abs(face.offset - face_y) < 0.005
    assert len(face.fit) > n_h // 2
    pulled = refit(with_source=False)
    assert len(pulled.fit) < n_h // 2
    assert abs(pulled.offset - face_y) > 0.01


def test_a_precise_piece_of_a_face_seen_by_the_horizontal_lidar_alone_becomes_the_whole_face() -> None:
    # A room face at y = 2 seen by the horizontal lidar only (the vertical lidar's scan plane ran
    # parallel to it): precise returns (σ 0.5 mm) within 1.5 m of the doorway the rover came
    # through, x 3–4 m, and farther returns (σ 3 cm across it) along the rest, x 0–3 and 4–7 m,
    # which no plane took (the scanner-height plane's).
    from roverscan.segment.planes import _row_walls

    rng = np.random.default_rng(4)
    near_x = np.arange(3.0, 4.0, 0.02)
    far_x = np.concatenate([np.arange(0.0, 3.0, 0.02), np.arange(4.0, 7.0, 0.02)])
    xy = np.vstack(
        [
            np.column_stack([near_x, np.full(len(near_x), 2.0)]),
            np.column_stack([far_x, 2.0 + np.clip(rng.normal(0.0, 0.03, len(far_x)), -0.09, 0.09)]),
        ]
    )
    points = np.column_stack([xy, np.full(len(xy), SCANNER_Z)])
    precise = np.arange(len(near_x))
    every = np.arange(len(points))
    extendable = np.ones(len(points), dtype=bool)
    rng_rows = np.random.default_rng(1)
    refused = _row_walls(
        points, precise, SegmentationParams(extend_row_pieces=False), rng_rows, every, [], extendable
    )
    assert refused == []  # a 1 m piece of a longer face, as before
    (row,) = _row_walls(
        points, precise, SegmentationParams(), np.random.default_rng(1), every, [], extendable
    )
    assert row.reach is not None
    along = points[np.union1d(row.members, row.reach), 0]
    assert along.min() < 0.05 and along.max() > 6.95
    # Only the precise piece is labelled with the row and places it.
    assert np.array_equal(np.sort(row.members), precise) and np.array_equal(np.sort(row.fit), precise)
    assert abs(abs(row.offset) - 2.0) < 0.005 and abs(abs(row.normal[1]) - 1.0) < 1e-4 and row.horizontal_row
    # The farther returns bound the face but do not place it: shifted 3 cm off the face, they
    # leave the row on the precise piece.
    shifted = points.copy()
    shifted[len(near_x) :, 1] += 0.03
    (placed,) = _row_walls(
        shifted, precise, SegmentationParams(), np.random.default_rng(1), every, [], extendable
    )
    assert np.max(np.abs(shifted[precise] @ placed.normal - placed.offset)) < 0.002
    # Without returns to follow (all taken by wall planes) the piece stays refused.
    assert (
        _row_walls(points, precise, SegmentationParams(), np.random.default_rng(1), every, [], ~extendable)
        == []
    )


def test_a_few_precise_returns_in_line_with_farther_ones_are_not_followed() -> None:
    # Four precise returns over 0.5 m in line with farther ones (what the merged corridor demo's
    # other rover left at the meeting, 2ede730) are no piece of a wall face: not followed along
    # them. A room face beside a door is 45-70 precise returns over 0.9-1 m; an outer wall's
    # piece seen from the room's far end 15-18 over 0.26-0.35 m. The other precise returns (a
    # scatter far away) make no row either.
    from roverscan.segment.planes import _row_walls

    rng = np.random.default_rng(4)
    near_x = np.array([3.0, 3.17, 3.33, 3.5])
    far_x = np.concatenate([np.arange(0.0, 3.0, 0.02), np.arange(3.5, 7.0, 0.02)])
    scatter = np.column_stack([rng.uniform(20.0, 40.0, 60), rng.uniform(10.0, 30.0, 60)])
    xy = np.vstack(
        [
            np.column_stack([near_x, np.full(len(near_x), 2.0)]),
            scatter,
            np.column_stack([far_x, 2.0 + np.clip(rng.normal(0.0, 0.03, len(far_x)), -0.09, 0.09)]),
        ]
    )
    points = np.column_stack([xy, np.full(len(xy), SCANNER_Z)])
    precise, every = np.arange(len(near_x) + len(scatter)), np.arange(len(points))
    extendable = np.ones(len(points), dtype=bool)
    params = SegmentationParams(row_iterations=4000)  # the line of four is drawn
    assert _row_walls(points, precise, params, np.random.default_rng(1), every, [], extendable) == []
    fewer = SegmentationParams(row_iterations=4000, min_row_piece_points=3)
    (row,) = _row_walls(points, precise, fewer, np.random.default_rng(1), every, [], extendable)
    assert row.reach is not None and np.max(np.abs(points[: len(near_x)] @ row.normal - row.offset)) < 0.002


def _rover_ahead(cloud: Cloud) -> tuple[Cloud, list[np.ndarray]]:
    """``cloud`` with another rover driving 1.2 m ahead of the one that measured it down the
    corridor's middle: the back of its scanner column (0.05 m round) seen from near along its path,
    five returns a scan every 2.5 cm."""
    assert cloud.range_sigma_m is not None
    ahead = np.arange(2.2, 10.0, 0.025)
    arc = np.radians([-40.0, -20.0, 0.0, 20.0, 40.0])
    x = (ahead[:, None] - 0.05 * np.cos(arc)[None, :]).ravel()
    y = (1.2 + 0.05 * np.sin(arc)[None, :] + 0.0 * ahead[:, None]).ravel()
    column = np.column_stack([x, y, np.full(len(x), SCANNER_Z)])
    points = np.vstack([cloud.points, column])
    source = np.concatenate([cloud.source, np.full(len(column), PointSource.HORIZONTAL, np.uint8)])
    sigma = np.concatenate([cloud.range_sigma_m, np.full(len(column), 0.0005)])
    paths = [np.column_stack([np.linspace(1.0, 8.8, 100), np.full(100, 1.2)])]
    paths.append(np.column_stack([ahead, np.full(len(ahead), 1.2)]))
    return Cloud(points, source, np.ones(len(points), np.int64), 0.02, len(points), None, sigma), paths


def test_another_rover_seen_along_its_path_is_no_row_wall() -> None:
    # The returns of a rover driving ahead are a straight row of precise horizontal-lidar returns
    # along its path, where no wall can stand: with the rovers' paths they make no row wall.
    cloud, paths = _rover_ahead(corridor_cloud(end_sigma_m=0.0005))

    def rows_along(segmentation: Segmentation) -> list[float]:
        rows = [p for p in segmentation.planes if p.horizontal_row and abs(p.normal[1]) > 0.99]
        return [abs(float(p.offset_m)) for p in rows]

    unaware = segment_planes(cloud)
    assert any(abs(offset - 1.2) < 0.05 for offset in rows_along(unaware))
    segmentation = segment_planes(cloud, paths_xy=paths)
    assert rows_along(segmentation) == []
    ends = sorted(round(float(p.offset_m), 3) for p in segmentation.planes if p.horizontal_row)
    assert ends == [0.0, 12.0]
    length = measure_space(segmentation, path_xy=np.vstack(paths)).value("length")
    assert length is not None and abs(length - LENGTH) < 0.002


def test_a_far_face_seen_by_the_horizontal_lidar_alone_is_a_wall_plane_on_its_whole_layer() -> None:
    # A room face at y = -0.15 (behind the corridor wall y = 0, 15 cm thick) seen by the
    # horizontal lidar alone from 6 m: a layer of returns at the scanner's height, σ 6 cm across
    # it. A low shelf swept by the vertical lidar seeds the scanner-height plane, which takes all
    # those returns. Its far returns in a straight run seen from one side are a wall plane of
    # their own (``far_strips``), fitted to the whole layer: on the face, not the layer's middle.
    base = corridor_cloud(end_sigma_m=0.0005)
    rng = np.random.default_rng(4)
    n, m = 250, 3000
    shelf = np.column_stack([rng.uniform(4.0, 6.0, n), rng.uniform(0.3, 0.9, n), np.full(n, SCANNER_Z)])
    face = np.column_stack(
        [rng.uniform(1.0, 11.0, m), -0.15 + rng.normal(0.0, 0.06, m), np.full(m, SCANNER_Z)]
    )
    points = np.vstack([base.points, shelf, face])
    source = np.concatenate(
        [
            base.source,
            np.full(n, PointSource.VERTICAL, np.uint8),
            np.full(m, PointSource.HORIZONTAL, np.uint8),
        ]
    )
    assert base.range_sigma_m is not None
    sigma = np.concatenate([base.range_sigma_m, np.full(n, 0.002), np.full(m, 0.06)])
    view = np.zeros((len(points), 3))
    view[:, 2] = 1.0
    view[-m:] = [0.0, -1.0, 0.0]  # seen from the room, y < -0.15
    cloud = Cloud(points, source, np.ones(len(points), np.int64), 0.02, len(points), view, sigma)

    def room_faces(params: SegmentationParams) -> list:
        seg = segment_planes(cloud, params)
        return [
            p
            for p in seg.of_kind(PlaneKind.WALL)
            if abs(p.normal[1]) > 0.99 and abs(abs(p.offset_m) - 0.15) < 0.05
        ]

    faces = room_faces(SegmentationParams())
    assert len(faces) == 1 and faces[0].far_strip
    assert abs(abs(faces[0].offset_m) - 0.15) < 0.005
    assert len(faces[0].inliers) > 0.9 * m
    assert room_faces(SegmentationParams(far_strips=False)) == []


def test_a_bowed_near_wall_is_not_a_far_face_but_a_far_face_is() -> None:
    """Rows are searched in far faces, judged by the spread across the plane: a near wall whose
    poses bowed it by ±2 cm over 20 m spreads by more than 1 cm over its length, but not over a
    metre of it; a face seen from far spreads by its range noise everywhere."""
    rng = np.random.default_rng(4)
    n = 40_000
    x, z = rng.uniform(0.0, 20.0, n), rng.uniform(0.0, 3.0, n)
    bow = 0.02 * np.cos(np.pi * x / 10.0)

    def fragment(y: np.ndarray) -> tuple[np.ndarray, _Fragment]:
        points = np.column_stack([x, y, z])
        return points, _Fragment(np.array([0.0, 1.0, 0.0]), 0.0, np.arange(n), np.arange(n))

    near, near_plane = fragment(bow + rng.normal(0.0, 0.003, n))
    far, far_plane = fragment(rng.normal(0.0, 0.05, n))
    limit = SegmentationParams().row_in_far_face_sigma_m
    stretch = SegmentationParams().far_face_stretch_m
    assert _robust_sigma(near, near_plane) > limit  # the whole wall's spread calls it far
    assert _local_sigma(near, near_plane, stretch) < 0.5 * limit
    assert _local_sigma(far, far_plane, stretch) > 3.0 * limit
