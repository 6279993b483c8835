"""A far face cut into parallel slices by RANSAC is one plane again, at the face; and a plane that
is no surface does not take the walls' points out of their fits."""

from __future__ import annotations

import numpy as np

from roverscan.cloud.build import Cloud, PointSource
from roverscan.segment.planes import (
    PlaneKind,
    SegmentationParams,
    _Fragment,
    _merge_same_surface,
    segment_planes,
)


def far_face(rng: np.random.Generator, n: int, sigma: float, x0: float, towards: float) -> tuple:
    pts = np.column_stack(
        [x0 + rng.normal(0.0, sigma, n), rng.uniform(0.0, 6.0, n), rng.uniform(0.0, 3.0, n)]
    )
    return pts, np.tile([towards, 0.0, 0.0], (n, 1))


def cloud_of(parts: list[tuple], sigma: list[float]) -> Cloud:
    points = np.vstack([p for p, _ in parts])
    view = np.vstack([v for _, v in parts])
    sig = np.concatenate([np.full(len(p), s) for (p, _), s in zip(parts, sigma, strict=True)])
    return Cloud(
        points,
        np.full(len(points), PointSource.VERTICAL, np.uint8),
        np.ones(len(points), np.int64),
        0.02,
        len(points),
        view,
        sig,
    )


def test_slices_of_one_far_face_are_merged_and_lie_on_the_face() -> None:
    rng = np.random.default_rng(7)
    cloud = cloud_of([far_face(rng, 30_000, 0.07, 0.0, -1.0)], [0.07])
    merged = segment_planes(cloud).of_kind(PlaneKind.WALL)
    params = SegmentationParams(merge_same_surface=False, whole_layer_fit=False)
    sliced = segment_planes(cloud, params).of_kind(PlaneKind.WALL)
    assert len(sliced) >= 2  # 7 cm of noise against a 3 cm RANSAC threshold and an 8 cm band
    assert len(merged) == 1
    assert abs(float(merged[0].centroid[0])) < 0.01
    assert max(abs(float(w.centroid[0])) for w in sliced) > 0.03
    # Unmerged, each slice fitted to the whole layer (the others' points included) lies on the face.
    layered = segment_planes(cloud, SegmentationParams(merge_same_surface=False)).of_kind(PlaneKind.WALL)
    assert max(abs(float(w.centroid[0])) for w in layered) < 0.01


def test_the_two_faces_of_a_partition_seen_from_both_sides_stay_two_planes() -> None:
    rng = np.random.default_rng(8)
    parts = [far_face(rng, 20_000, 0.05, 0.0, -1.0), far_face(rng, 20_000, 0.05, 0.15, 1.0)]
    walls = segment_planes(cloud_of(parts, [0.05, 0.05])).of_kind(PlaneKind.WALL)
    big = sorted(float(w.centroid[0]) for w in walls if len(w.inliers) > 5_000)
    assert len(big) == 2
    assert abs(big[0]) < 0.02 and abs(big[1] - 0.15) < 0.02


def test_a_tilted_strip_of_the_far_face_18_cm_off_is_merged_by_heading() -> None:
    # A face seen from 7 m (σ 7 cm) and a slice of its tail 0.17 m off, most of it the horizontal
    # lidar's returns at one height: RANSAC leaves such a strip tilted at random (here 5°). Walls
    # are fitted plumb in the end, so the headings decide; the gap is within the 0.2 m cap.
    rng = np.random.default_rng(3)
    face, face_view = far_face(rng, 20_000, 0.07, 0.0, -1.0)
    n = 1_000
    strip = np.column_stack(
        [0.17 + rng.normal(0.0, 0.02, n), rng.uniform(0.0, 6.0, n), 0.245 + rng.normal(0.0, 0.002, n)]
    )
    points = np.vstack([face, strip])
    view = np.vstack([face_view, np.tile([-1.0, 0.0, 0.0], (n, 1))])
    tilted = np.array([np.cos(np.radians(5.0)), 0.0, np.sin(np.radians(5.0))])

    def fragments() -> list[_Fragment]:
        a, b = np.arange(len(face)), np.arange(len(face), len(points))
        return [
            _Fragment(np.array([1.0, 0.0, 0.0]), float(points[a, 0].mean()), a, a),
            _Fragment(tilted, float(points[b].mean(axis=0) @ tilted), b, b),
        ]

    def merged(params: SegmentationParams) -> int:
        frags, kinds = fragments(), [PlaneKind.WALL, PlaneKind.WALL]
        _merge_same_surface(points, view, frags, kinds, params)
        return len(frags)

    assert merged(SegmentationParams()) == 1
    assert merged(SegmentationParams(same_surface_max_m=0.15)) == 2  # the gap beyond the cap
    assert merged(SegmentationParams(plumb_walls=False)) == 2  # 5° apart as fitted


def test_a_far_face_is_fitted_to_its_whole_layer_not_to_the_band_it_was_found_in() -> None:
    # A face y = 4 seen only from 7 m (σ 7 cm across it). RANSAC left its plane 4 cm in front of
    # the face, and the band (at most 8 cm) holds the layer's front part there; the points behind
    # lie in no plane. Fitted to the band, the plane stays in front of the face; fitted to the
    # whole layer within three σ of each point (``whole_layer_fit``), it is on the face.
    from roverscan.segment.planes import PlaneKind, SegmentationParams, _Fragment, _refit_unambiguous

    rng = np.random.default_rng(7)
    n = 6000
    points = np.column_stack(
        [rng.uniform(0.0, 8.0, n), 4.0 + rng.normal(0.0, 0.07, n), rng.uniform(0.0, 3.0, n)]
    )
    sigma = np.full(n, 0.07)
    view = np.tile([0.0, -1.0, 0.0], (n, 1))  # seen from y < 4
    band = np.flatnonzero(np.abs(points[:, 1] - 3.96) < 0.08)

    def fitted(params: SegmentationParams) -> float:
        face = _Fragment(np.array([0.0, 1.0, 0.0]), 3.96, band, band)
        _refit_unambiguous(points, [face], [PlaneKind.WALL], params, sigma, None, view)
        return face.offset

    assert abs(fitted(SegmentationParams(whole_layer_fit=False)) - 4.0) > 0.01
    assert abs(fitted(SegmentationParams()) - 4.0) < 0.005


def test_the_whole_layer_includes_a_parallel_slice_of_it_but_not_the_floor_at_its_foot() -> None:
    # The same face, its layer's back tail (beyond 4.04 m) held by a parallel plane of its own (a
    # slice RANSAC took, or a plane through a door's jambs inside the wall), and a floor whose
    # points in front of the face lie within the face's extent: the slice's points are part of
    # the layer, the floor's are not.
    from roverscan.segment.planes import PlaneKind, SegmentationParams, _Fragment, _refit_unambiguous

    rng = np.random.default_rng(8)
    n, m = 6000, 4000
    face = np.column_stack(
        [rng.uniform(0.0, 8.0, n), 4.0 + rng.normal(0.0, 0.07, n), rng.uniform(0.0, 3.0, n)]
    )
    floor = np.column_stack([rng.uniform(0.0, 8.0, m), rng.uniform(3.0, 4.0, m), rng.normal(0.0, 0.005, m)])
    points = np.vstack([face, floor])
    sigma = np.concatenate([np.full(n, 0.07), np.full(m, 0.07)])
    view = np.tile([0.0, -1.0, 0.0], (n + m, 1))
    view[n:] = [0.0, -0.6, 0.8]
    band = np.flatnonzero(np.abs(points[:n, 1] - 3.96) < 0.08)
    tail = np.flatnonzero(points[:n, 1] >= 3.96 + 0.08)
    on_floor = np.arange(n, n + m)
    wall = _Fragment(np.array([0.0, 1.0, 0.0]), 3.96, band, band)
    slice_ = _Fragment(np.array([0.0, 1.0, 0.0]), 4.1, tail, tail)
    ground = _Fragment(np.array([0.0, 0.0, 1.0]), 0.0, on_floor, on_floor)
    kinds = [PlaneKind.WALL, PlaneKind.WALL, PlaneKind.FLOOR]
    _refit_unambiguous(points, [wall, slice_, ground], kinds, SegmentationParams(), sigma, None, view)
    assert abs(wall.offset - 4.0) < 0.005
    assert not np.isin(on_floor, wall.fit).any()
