"""The surface filter averages each plane's range noise along the surface, weighted by σ."""

from __future__ import annotations

import numpy as np

from roverscan.cloud.denoise import DenoiseParams, denoise_surfaces


def wall(rng: np.random.Generator, n: int, sigma: float, bump: float = 0.0) -> np.ndarray:
    """Points of the wall x = 0 (4 × 3 m) with noise ``sigma`` along x; a step of ``bump`` at y > 2."""
    y, z = rng.uniform(0.0, 4.0, n), rng.uniform(0.0, 3.0, n)
    return np.column_stack([rng.normal(0.0, sigma, n) + bump * (y > 2.0), y, z])


def test_a_far_face_s_noise_is_averaged_and_a_step_wider_than_the_window_stays() -> None:
    rng = np.random.default_rng(3)
    points = wall(rng, 40_000, 0.05, bump=0.10)
    labels = np.zeros(len(points), dtype=np.int64)
    result = denoise_surfaces(
        points,
        labels,
        np.array([[1.0, 0.0, 0.0]]),
        np.array([0.05]),
        np.full(len(points), 0.05),
        DenoiseParams(window_m=0.25),
    )
    y, x = points[:, 1], result.points[:, 0]
    low, high = y < 1.8, y > 2.2  # outside the window around the step
    assert abs(float(np.median(x[low]))) < 0.005
    assert abs(float(np.median(x[high])) - 0.10) < 0.005  # the 10 cm step is kept ...
    spread = 1.4826 * float(np.median(np.abs(x[low] - np.median(x[low]))))
    assert spread < 0.01  # ... and the 5 cm noise is not
    assert 1.4826 * float(np.median(np.abs(points[low, 0]))) > 0.045
    np.testing.assert_array_equal(result.points[:, 1:], points[:, 1:])  # moved across the plane only


def test_precise_points_outweigh_far_ones_and_points_off_their_plane_do_not_move() -> None:
    rng = np.random.default_rng(4)
    far = wall(rng, 20_000, 0.05)
    near = wall(rng, 2_000, 0.0005)
    off = wall(rng, 300, 0.0005) + np.array([0.08, 0.0, 0.0])  # precise, 8 cm behind: another face
    points = np.vstack([far, near, off])
    sigma = np.concatenate([np.full(len(far), 0.05), np.full(len(near) + len(off), 0.0005)])
    labels = np.zeros(len(points), dtype=np.int64)
    result = denoise_surfaces(points, labels, np.array([[1.0, 0.0, 0.0]]), np.array([0.0]), sigma)
    moved = result.points[:, 0]
    assert np.abs(moved[len(far) : len(far) + len(near)]).max() < 0.002  # the near points stay
    assert np.mean(np.abs(moved[: len(far)]) < 0.005) > 0.99  # the far ones join them
    np.testing.assert_array_equal(result.points[-len(off) :], off)  # inconsistent: left alone


def test_points_on_no_plane_and_planes_not_chosen_are_left_as_they_are() -> None:
    rng = np.random.default_rng(5)
    points = wall(rng, 5_000, 0.05)
    labels = np.where(np.arange(len(points)) % 2 == 0, 0, -1).astype(np.int64)
    result = denoise_surfaces(
        points, labels, np.array([[1.0, 0.0, 0.0]]), np.array([0.0]), np.full(len(points), 0.05)
    )
    np.testing.assert_array_equal(result.points[labels == -1], points[labels == -1])
    assert 0.99 * np.count_nonzero(labels == 0) < result.moved <= np.count_nonzero(labels == 0)
    none = denoise_surfaces(
        points,
        labels,
        np.array([[1.0, 0.0, 0.0]]),
        np.array([0.0]),
        np.full(len(points), 0.05),
        planes=np.zeros(0, dtype=np.int64),
    )
    np.testing.assert_array_equal(none.points, points)
    assert none.moved == 0


def test_the_window_grows_on_a_sparse_far_face_only() -> None:
    rng = np.random.default_rng(6)
    # Seen from 6 m: σ 6 cm, about a dozen points in a 0.25 m window, whose mean is ±2 cm off.
    far = wall(rng, 2_500, 0.06)
    # Seen from near: σ 0.5 mm, a 3 cm bump 0.4 m wide, which no window may flatten.
    y, z = rng.uniform(0.0, 4.0, 20_000), rng.uniform(0.0, 3.0, 20_000)
    bump = (y > 1.8) & (y < 2.2)
    near = np.column_stack([10.0 + rng.normal(0.0, 0.0005, len(y)) + 0.03 * bump, y, z])
    points = np.vstack([far, near])
    labels = np.repeat(np.array([0, 1], dtype=np.int64), [len(far), len(near)])
    sigma = np.concatenate([np.full(len(far), 0.06), np.full(len(near), 0.0005)])
    normals, offsets = np.array([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0]]), np.array([0.0, 10.0])

    def spread_of_far(params: DenoiseParams) -> float:
        # Robust: the 0.3 % of the far points beyond 3 σ are not moved (consistency rule).
        x = denoise_surfaces(points, labels, normals, offsets, sigma, params).points[: len(far), 0]
        return 1.4826 * float(np.median(np.abs(x)))

    fixed, grown = spread_of_far(DenoiseParams(max_window_m=0.25)), spread_of_far(DenoiseParams())
    assert fixed > 0.012
    assert grown < 0.5 * fixed
    x = denoise_surfaces(points, labels, normals, offsets, sigma).points[len(far) :, 0] - 10.0
    inner = (y > 1.9) & (y < 2.1)
    assert abs(float(np.median(x[inner])) - 0.03) < 0.001  # the bump stays where it is
    assert abs(float(np.median(x[(y < 1.6) | (y > 2.4)]))) < 0.001


def room_passes(
    rng: np.random.Generator, seconds: int = 60, per_second: int = 400
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Points of the four walls of an 8 × 6 m room seen by a rover driving round it, one pose a
    second: points, plane labels, range σ (1 % of the range, along the wall's normal), times, and
    the planes' normals and offsets (x = 0, x = 8, y = 0, y = 6)."""
    normals = np.array([[1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]])
    offsets = np.array([0.0, 8.0, 0.0, 6.0])
    parts, labels, sigmas, times = [], [], [], []
    for second in range(seconds):
        angle = 2 * np.pi * second / seconds
        rover = np.array([4.0 + 2.5 * np.cos(angle), 3.0 + 1.5 * np.sin(angle)])
        plane = rng.integers(0, 4, per_second)
        along = rng.uniform(0.2, 1.0, per_second)
        xy = np.where(
            (plane < 2)[:, None],
            np.column_stack([offsets[plane], 6.0 * along]),
            np.column_stack([8.0 * along, offsets[plane]]),
        )
        sigma = 0.01 * np.linalg.norm(xy - rover, axis=1)
        xy += normals[plane, :2] * rng.normal(0.0, sigma)[:, None]
        parts.append(np.column_stack([xy, rng.uniform(0.1, 2.5, per_second)]))
        labels.append(plane)
        sigmas.append(sigma)
        times.append(second + rng.uniform(0.0, 1.0, per_second))
    return (
        np.vstack(parts),
        np.concatenate(labels).astype(np.int64),
        np.concatenate(sigmas),
        np.concatenate(times),
        normals,
        offsets,
    )


def turned(points: np.ndarray, about: np.ndarray, degrees: float, shift: np.ndarray) -> np.ndarray:
    """``points`` turned by ``degrees`` about ``about`` (x–y) and shifted: a pose's error."""
    c, s = np.cos(np.radians(degrees)), np.sin(np.radians(degrees))
    rel = points[:, :2] - about
    out = points.copy()
    out[:, :2] = (
        np.column_stack([c * rel[:, 0] - s * rel[:, 1], s * rel[:, 0] + c * rel[:, 1]]) + about + shift
    )
    return out


def wall_errors(
    points: np.ndarray, labels: np.ndarray, normals: np.ndarray, offsets: np.ndarray
) -> np.ndarray:
    return np.einsum("ij,ij->i", points, normals[labels]) - offsets[labels]


def test_a_stretch_placed_with_a_wrong_heading_is_brought_back_onto_the_walls_the_others_agree_on() -> None:
    from roverscan.cloud.denoise import align_to_planes

    rng = np.random.default_rng(6)
    points, labels, sigma, times, normals, offsets = room_passes(rng)
    wrong = (times >= 20.0) & (times < 30.0)
    bad = points.copy()
    bad[wrong] = turned(points[wrong], np.array([4.0, 3.0]), 0.4, np.array([0.01, -0.01]))
    before = wall_errors(bad, labels, normals, offsets) - wall_errors(points, labels, normals, offsets)
    walls = np.arange(4, dtype=np.int64)
    result = align_to_planes(bad, labels, normals, offsets, sigma, times, walls)
    after = wall_errors(result.points, labels, normals, offsets) - wall_errors(
        points, labels, normals, offsets
    )
    inner = wrong & (times >= 22.5) & (times < 27.5)  # away from the interpolation to its neighbours
    rms = lambda e: float(np.sqrt(np.mean(e**2)))  # noqa: E731
    assert rms(before[inner]) > 0.01
    assert rms(after[inner]) < 0.15 * rms(before[inner])
    far_off = (times < 12.0) | (times >= 38.0)  # the passes that were right stay where they were
    assert rms(after[far_off]) < 0.003
    np.testing.assert_array_equal(result.points[:, 2], bad[:, 2])  # a correction in the plane only
    assert result.segments == 12


def test_the_alignment_leaves_a_cloud_without_times_or_walls_as_it_is() -> None:
    from roverscan.cloud.denoise import align_to_planes

    rng = np.random.default_rng(7)
    points, labels, sigma, times, normals, offsets = room_passes(rng, seconds=10)
    no_times = align_to_planes(
        points, labels, normals, offsets, sigma, np.full(len(times), np.nan), np.arange(4)
    )
    np.testing.assert_array_equal(no_times.points, points)
    assert no_times.segments == 0
    no_walls = align_to_planes(points, labels, normals, offsets, sigma, times, np.zeros(0, dtype=np.int64))
    np.testing.assert_array_equal(no_walls.points, points)


def test_a_far_return_beyond_three_sigma_moves_to_its_face_without_counting_and_a_precise_one_stays() -> None:
    rng = np.random.default_rng(8)
    face = wall(rng, 20_000, 0.02)
    stray = wall(rng, 200, 0.0) + np.array([0.09, 0.0, 0.0])  # σ 2 cm, 9 cm off: beyond 3 σ
    jamb = wall(rng, 200, 0.0) + np.array([0.05, 0.0, 0.0])  # precise, 5 cm off: another surface
    points = np.vstack([face, stray, jamb])
    sigma = np.concatenate([np.full(len(face) + len(stray), 0.02), np.full(len(jamb), 0.0005)])
    labels = np.zeros(len(points), dtype=np.int64)
    normals, offsets = np.array([[1.0, 0.0, 0.0]]), np.array([0.0])
    result = denoise_surfaces(points, labels, normals, offsets, sigma)
    moved = result.points[:, 0]
    assert np.abs(moved[len(face) : len(face) + len(stray)]).max() < 0.005  # onto the face's mean
    np.testing.assert_array_equal(result.points[-len(jamb) :], jamb)
    kept = denoise_surfaces(
        points, labels, normals, offsets, sigma, DenoiseParams(move_inconsistent_above_m=None)
    )
    np.testing.assert_array_equal(kept.points[len(face) :], points[len(face) :])  # left as built
    # The strays do not count: the face's points land where they would without them.
    alone = denoise_surfaces(face, labels[: len(face)], normals, offsets, sigma[: len(face)])
    np.testing.assert_allclose(result.points[: len(face)], alone.points, atol=1e-12)
