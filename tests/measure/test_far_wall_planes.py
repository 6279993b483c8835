"""A wall seen only from far, split into parallel planes by its range noise, is measured as one."""

from __future__ import annotations

import numpy as np

from roverscan.measure.dimensions import measure_space, plane_distance
from roverscan.segment.planes import Plane, PlaneKind, Segmentation


def wall(x: float | None, y: float | None, inliers: int, rms: float, along: float = 6.0) -> Plane:
    """A plumb wall plane x = const (normal along x) or y = const, centred on the room's middle."""
    if x is not None:
        normal, centroid, axes = np.array([1.0, 0.0, 0.0]), np.array([x, 2.0, 1.5]), np.eye(3)[[1, 2]]
        offset = x
    else:
        assert y is not None
        normal, centroid, axes = np.array([0.0, 1.0, 0.0]), np.array([4.0, y, 1.5]), np.eye(3)[[0, 2]]
        offset = y
    half = 0.5 * along
    return Plane(
        normal,
        offset,
        PlaneKind.WALL,
        np.arange(inliers),
        centroid,
        axes,
        np.array([-half, half, -1.5, 1.5]),
        rms,
    )


def test_the_far_wall_split_in_two_parallel_planes_is_placed_at_their_weighted_mean() -> None:
    # Walls seen from 1.5–2 m (σ 1.5–2 cm): a bounding wall may be up to 2 × 1.5 cm + 5 mm rough.
    near_a, near_b = wall(0.0, None, 20_000, 0.015, 4.0), wall(None, 0.0, 20_000, 0.015, 8.0)
    opposite = wall(None, 4.0, 20_000, 0.015, 8.0)
    # The far end wall is truly at x = 8.0: its noise left one plane 4 cm in front of it with 3000
    # points and a ghost 8 cm behind it with 1500 (3000 · −0.04 + 1500 · 0.08 = 0).
    far_front, far_ghost = wall(7.96, None, 3000, 0.03, 4.0), wall(8.08, None, 1500, 0.03, 4.0)
    planes = [near_a, near_b, opposite, far_front, far_ghost]
    segmentation = Segmentation(planes, np.zeros(0, dtype=np.int64))
    dims = measure_space(segmentation)
    length = dims.value("length")
    assert length is not None and abs(length - 8.0) < 1e-6
    assert dims.value("width") == 4.0
    # Without the ghost, the front plane alone is the end wall.
    dims = measure_space(Segmentation([near_a, near_b, opposite, far_front], np.zeros(0, dtype=np.int64)))
    assert abs((dims.value("length") or 0.0) - 7.96) < 1e-6


def test_a_separate_wall_further_in_is_not_merged_with_the_outermost() -> None:
    # A pillar face 0.4 m in front of the end wall, and a partition 3 m in, stay separate.
    planes = [
        wall(0.0, None, 20_000, 0.001, 4.0),
        wall(None, 0.0, 20_000, 0.001, 8.0),
        wall(None, 4.0, 20_000, 0.001, 8.0),
        wall(8.0, None, 3000, 0.002, 4.0),
        wall(7.6, None, 9000, 0.002, 4.0),
        wall(5.0, None, 9000, 0.002, 4.0),
    ]
    dims = measure_space(Segmentation(planes, np.zeros(0, dtype=np.int64)))
    assert abs((dims.value("length") or 0.0) - 8.0) < 1e-6


def test_walls_the_rover_drove_beyond_do_not_give_the_length() -> None:
    # Two cross walls 4 m apart seen as planes, but the rover drove from x = -3 to x = 12: the
    # building's end walls were never planes, so the length is missing, the width is measured.
    planes = [
        wall(None, 0.0, 20_000, 0.001, 16.0),
        wall(None, 4.0, 20_000, 0.001, 16.0),
        wall(2.0, None, 5000, 0.001, 4.0),
        wall(6.0, None, 5000, 0.001, 4.0),
    ]
    path = np.column_stack([np.linspace(-3.0, 12.0, 50), np.full(50, 2.0)])
    dims = measure_space(Segmentation(planes, np.zeros(0, dtype=np.int64)), path_xy=path)
    assert dims.value("width") == 4.0
    assert dims.value("length") is None and "beyond the outermost wall planes" in dims.missing["length"]
    inside = np.column_stack([np.linspace(2.5, 5.5, 50), np.full(50, 2.0)])
    dims = measure_space(Segmentation(planes, np.zeros(0, dtype=np.int64)), path_xy=inside)
    assert dims.value("width") == 4.0 and dims.value("length") == 4.0


def test_a_far_wall_tilted_by_its_noise_is_measured_along_the_family_direction() -> None:
    # The end wall's own fit is tilted 3° (seen from far over a short stretch); its centroid lies
    # 8 m from the opposite wall and 1 m off the room's middle line, where that tilt matters.
    tilt = np.radians(3.0)
    far = wall(8.0, None, 3000, 0.005, 4.0)
    far.normal = np.array([np.cos(tilt), np.sin(tilt), 0.0])
    far.centroid = np.array([8.0, 1.0, 1.5])
    far.offset_m = float(far.normal @ far.centroid)
    planes = [wall(0.0, None, 20_000, 0.001, 4.0), wall(None, 0.0, 20_000, 0.001, 8.0)]
    planes += [wall(None, 4.0, 20_000, 0.001, 8.0), far]
    dims = measure_space(Segmentation(planes, np.zeros(0, dtype=np.int64)))
    length = dims.value("length")
    # Along the family's direction (0.14° off x: the supports' mean) the error is 2.5 mm ...
    assert length is not None and abs(length - 8.0) < 0.005
    # ... where each centroid's distance to the other plane, tilted, is 2.6 cm short.
    assert abs(plane_distance(planes[0], far) - 8.0) > 0.02


def test_an_outer_wall_as_rough_as_its_own_range_noise_bounds_the_survey() -> None:
    # A building 19.2 m across with a 2.4 m corridor in its middle (y = 8.4 … 10.8): the corridor
    # walls were measured from 1.2 m (rms 6 mm), the outer walls only from 6–8 m through doors
    # (rms 4 cm, their points' datasheet σ 7 cm). The rover's path enters the rooms on both sides.
    def with_points(plane: Plane, first: int) -> Plane:
        plane.inliers = np.arange(first, first + len(plane.inliers))
        return plane

    corridor_a = with_points(wall(None, 8.4, 90_000, 0.006, 50.0), 0)
    corridor_b = with_points(wall(None, 10.8, 90_000, 0.006, 50.0), 90_000)
    outer_a = with_points(wall(None, 0.0, 8000, 0.04, 45.0), 180_000)
    outer_b = with_points(wall(None, 19.2, 7000, 0.04, 45.0), 188_000)
    # A "wall" strung through a sill and reveals measured from near: rough, its points precise.
    reveals = with_points(wall(None, -0.3, 3000, 0.03, 2.0), 195_000)
    ends = [
        with_points(wall(x, None, 3000, 0.004, 19.2), 198_000 + 3000 * k) for k, x in enumerate((0.0, 55.0))
    ]
    sigma = np.full(204_000, 0.0005)
    sigma[180_000:195_000] = 0.07
    planes = [corridor_a, corridor_b, outer_a, outer_b, reveals, *ends]
    for plane in planes:
        plane.centroid = plane.centroid.copy()
        plane.centroid[0] = 27.5 if abs(plane.normal[1]) > 0.5 else plane.centroid[0]
    path = np.column_stack([np.linspace(1.0, 54.0, 200), 9.6 + 7.0 * np.sin(np.linspace(0, 20, 200))])
    segmentation = Segmentation(planes, np.zeros(0, dtype=np.int64))
    dims = measure_space(segmentation, path_xy=path, point_sigma=sigma)
    width = dims.value("width")
    assert width is not None and abs(width - 19.2) < 1e-6
    # Judged only against the corridor walls' rms (2 × 6 mm + 5 mm), the outer walls are dropped
    # and the corridor walls do not bound the path.
    without = measure_space(segmentation, path_xy=path)
    assert without.value("width") is None and "beyond the outermost wall planes" in without.missing["width"]


def test_a_pair_with_a_far_face_is_measured_along_the_family_direction() -> None:
    # The same building: its 45 m outer walls, seen only from far, are fitted 0.18° and 0.10° off
    # (in the same sense), their centroids 8.5 m apart along them. Each centroid's distance to the
    # other, tilted plane is then 2.7 cm off; along the family's direction it is exact.
    def with_points(plane: Plane, first: int) -> Plane:
        plane.inliers = np.arange(first, first + len(plane.inliers))
        return plane

    def tilted(plane: Plane, degrees: float, x: float) -> Plane:
        t = np.radians(degrees)
        plane.normal = np.array([np.sin(t), np.cos(t), 0.0])
        plane.centroid = np.array([x, plane.centroid[1], 1.5])
        plane.offset_m = float(plane.normal @ plane.centroid)
        return plane

    corridor_a = with_points(wall(None, 8.4, 90_000, 0.006, 50.0), 0)
    corridor_b = with_points(wall(None, 10.8, 90_000, 0.006, 50.0), 90_000)
    outer_a = tilted(with_points(wall(None, 0.0, 8000, 0.04, 45.0), 180_000), 0.18, 23.2)
    outer_b = tilted(with_points(wall(None, 19.2, 7000, 0.04, 45.0), 188_000), 0.10, 31.7)
    ends = [
        with_points(wall(x, None, 3000, 0.004, 19.2), 195_000 + 3000 * k) for k, x in enumerate((0.0, 55.0))
    ]
    for plane in (corridor_a, corridor_b):
        plane.centroid = np.array([27.5, plane.centroid[1], 1.5])
    sigma = np.full(201_000, 0.0005)
    sigma[180_000:195_000] = 0.07
    segmentation = Segmentation(
        [corridor_a, corridor_b, outer_a, outer_b, *ends], np.zeros(0, dtype=np.int64)
    )
    path = np.column_stack([np.linspace(1.0, 54.0, 200), 9.6 + 7.0 * np.sin(np.linspace(0, 20, 200))])
    width = measure_space(segmentation, path_xy=path, point_sigma=sigma).value("width")
    assert width is not None and abs(width - 19.2) < 0.002
    assert abs(plane_distance(outer_a, outer_b) - 19.2) > 0.02


def test_an_outer_wall_fitted_to_its_whole_layer_in_a_merged_survey_bounds_the_survey() -> None:
    # A far face fitted to its whole layer has an rms near its points' σ, and more where the
    # passes of several rovers disagree: the three-rover new building's south wall, rms 71.0 mm
    # against its points' σ of 65.5 mm (1.0 times that plus 5 mm: 70.5 mm, refused).
    def with_points(plane: Plane, first: int) -> Plane:
        plane.inliers = np.arange(first, first + len(plane.inliers))
        plane.centroid = plane.centroid.copy()
        plane.centroid[0] = 27.5 if abs(plane.normal[1]) > 0.5 else plane.centroid[0]
        return plane

    planes = [
        with_points(wall(None, 8.4, 90_000, 0.002, 50.0), 0),
        with_points(wall(None, 10.8, 90_000, 0.002, 50.0), 90_000),
        with_points(wall(None, 0.0, 20_000, 0.071, 50.0), 180_000),
        with_points(wall(None, 19.2, 10_000, 0.070, 45.0), 200_000),
        *(
            with_points(wall(x, None, 3000, 0.004, 19.2), 210_000 + 3000 * k)
            for k, x in enumerate((0.0, 55.0))
        ),
    ]
    sigma = np.full(216_000, 0.0005)
    sigma[180_000:210_000] = 0.0655
    path = np.column_stack([np.linspace(1.0, 54.0, 200), 9.6 + 7.0 * np.sin(np.linspace(0, 20, 200))])
    segmentation = Segmentation(planes, np.zeros(0, dtype=np.int64))
    width = measure_space(segmentation, path_xy=path, point_sigma=sigma).value("width")
    assert width is not None and abs(width - 19.2) < 1e-6
