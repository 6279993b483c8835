"""Window jambs between vertical scan lines: midway between the last line on the wall and the
first line through the opening, so the width is unbiased whatever the lines' phase."""

from __future__ import annotations

import numpy as np

from roverscan.segment.walls import Opening, WallParams, _find_openings, _refine_with_reveals, scan_lines

SPACING = 0.045  # vertical scan lines along the wall at 0.25 m/s and 5.5 Hz


def wall_with_window(phase: float, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray]:
    """Points (u, z) of a 6 m × 3 m wall face swept by vertical lines, a window 2.0–3.5 m along,
    sill 0.9 m, head 2.1 m; the line positions jitter by 3 mm."""
    lines = np.arange(phase, 6.0, SPACING) + rng.normal(0.0, 0.003, len(np.arange(phase, 6.0, SPACING)))
    u, z = np.meshgrid(lines, np.arange(0.0, 3.0, 0.01))
    u, z = u.ravel(), z.ravel()
    in_window = (u > 2.0) & (u < 3.5) & (z > 0.9) & (z < 2.1)
    return u[~in_window], z[~in_window]


def test_window_width_error_is_centred_and_within_one_line_spacing() -> None:
    rng = np.random.default_rng(8)
    errors = []
    for phase in np.linspace(0.0, SPACING, 12, endpoint=False):
        u, z = wall_with_window(phase, rng)
        openings = _find_openings(u, z, float(u.min()), 0.0, 3.0, WallParams())
        assert len(openings) == 1 and openings[0].kind == "window"
        errors.append(openings[0].width_m - 1.5)
    errors_cm = 100 * np.array(errors)
    assert np.abs(errors_cm).max() <= 100 * SPACING  # each jamb within half a spacing (+ jitter)
    assert abs(errors_cm.mean()) < 0.6  # unbiased: the midpoint, not the last line on the wall
    assert np.sqrt(np.mean(errors_cm**2)) < 2.5  # a triangular error of ±4.5 cm: σ 1.8 cm


def wall_with_door(phase: float, rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Points (u, z) and the horizontal lidar's flag of a 6 m × 3 m wall face with a door 2.0–2.9 m
    along, head 2.1 m: vertical lines 4.5 cm apart and the horizontal lidar's row at 0.245 m,
    one return every 2 cm (jittered), reaching each jamb's corner in two revolutions."""
    lines = np.arange(phase, 6.0, SPACING) + rng.normal(0.0, 0.003, len(np.arange(phase, 6.0, SPACING)))
    u, z = np.meshgrid(lines, np.arange(0.0, 3.0, 0.01))
    u, z = u.ravel(), z.ravel()
    keep = ~((u > 2.0) & (u < 2.9) & (z < 2.1))
    shift = 0.011 * phase / SPACING  # the row's returns fall anywhere, but reach the corners
    row_u = np.concatenate(
        [np.arange(0.0, 2.0, 0.02) + shift, [2.0, 2.0, 2.9, 2.9], np.arange(2.92, 6.0, 0.02) - shift]
    )
    row_u = np.clip(row_u, 0.0, 6.0)
    u = np.concatenate([u[keep], row_u])
    z = np.concatenate([z[keep], np.full(len(row_u), 0.245)])
    row = np.concatenate([np.zeros(np.count_nonzero(keep), bool), np.ones(len(row_u), bool)])
    return u, z, row


def test_door_jambs_are_the_rows_innermost_returns_when_the_source_is_known() -> None:
    rng = np.random.default_rng(3)
    for phase in np.linspace(0.0, SPACING, 6, endpoint=False):
        u, z, row = wall_with_door(phase, rng)
        (door,) = _find_openings(u, z, float(u.min()), 0.0, 3.0, WallParams(), row)
        assert door.kind == "door"
        # The row reaches both corners: the jambs are exact, wherever the vertical lines fall.
        assert abs(door.u_start_m - 2.0) < 1e-9 and abs(door.u_end_m - 2.9) < 1e-9
        # Without the row, the jambs come from the vertical lines: within a line spacing.
        (by_lines,) = _find_openings(u[~row], z[~row], float(u.min()), 0.0, 3.0, WallParams(), row[~row])
        assert abs(by_lines.width_m - 0.9) <= 2 * SPACING


def test_a_row_jamb_is_the_mean_of_its_two_innermost_returns() -> None:
    # The row swept by five revolutions whose poses err along the wall by up to 3 cm: each
    # revolution's returns reach the corners, so the innermost return alone is the most inward
    # revolution's (3 cm into the opening); the mean of the two innermost (two revolutions') is
    # 1.75 cm in.
    rng = np.random.default_rng(4)
    u, z, row = wall_with_door(0.0, rng)
    wall = ~row
    errors = [0.03, -0.01, 0.005, -0.015, 0.0]
    steps = 0.04 * np.arange(12)  # one revolution's returns, 4 cm apart on the wall seen aslant
    rows = [2.0 - steps + e for e in errors] + [2.9 + steps - e for e in errors]
    row_u = np.concatenate(rows)
    u = np.concatenate([u[wall], row_u])
    z = np.concatenate([z[wall], np.full(len(row_u), 0.245)])
    row = np.concatenate([np.zeros(np.count_nonzero(wall), bool), np.ones(len(row_u), bool)])
    (door,) = _find_openings(u, z, float(u.min()), 0.0, 3.0, WallParams(), row)
    assert abs(door.u_start_m - 2.0175) < 1e-9 and abs(door.u_end_m - 2.8825) < 1e-9
    (innermost,) = _find_openings(u, z, float(u.min()), 0.0, 3.0, WallParams(row_jamb_returns=1), row)
    assert abs(innermost.u_start_m - 2.03) < 1e-9 and abs(innermost.u_end_m - 2.87) < 1e-9


def test_the_row_is_followed_into_the_box_while_it_carries_on_without_a_gap() -> None:
    # The vertical lines stop 8 cm short of the jamb (the rover turned into the doorway there):
    # the opening's box begins at the last line, and only the row's precise returns, 2 cm apart,
    # reach the corner at 2.0 m. Returns from behind the door that fall into the wall's band
    # (seen from 3 m, not precise) carry the row on into the opening and are not followed.
    rng = np.random.default_rng(5)
    u, z, row = wall_with_door(0.0, rng)
    gap = ~row & (u > 1.92) & (u < 2.0)
    u, z, row = u[~gap], z[~gap], row[~gap]
    behind = np.arange(2.01, 2.09, 0.02)
    u = np.concatenate([u, behind])
    z = np.concatenate([z, np.full(len(behind), 0.245)])
    precise = np.concatenate([np.ones(len(row), bool), np.zeros(len(behind), bool)])
    row = np.concatenate([row, np.ones(len(behind), bool)])
    (door,) = _find_openings(u, z, float(u.min()), 0.0, 3.0, WallParams(), row, precise)
    assert abs(door.u_start_m - 2.0) < 1e-9 and abs(door.u_end_m - 2.9) < 1e-9
    # Without the precise flags the returns from behind are taken as the row's end.
    (taken,) = _find_openings(u, z, float(u.min()), 0.0, 3.0, WallParams(), row)
    assert taken.u_start_m > 2.015
    # Followed for one cell only (as before), the row ends 5 cm short of the corner.
    (short,) = _find_openings(u, z, float(u.min()), 0.0, 3.0, WallParams(row_reach_m=0.05), row, precise)
    assert short.u_start_m < 1.96


def test_a_jamb_face_is_placed_by_its_precise_returns() -> None:
    # Inside the wall near the door's start jamb (u = 2.0): four precise returns of the jamb face
    # at 4–12 cm depth, and 14 returns of the room behind, seen through the door from 3 m (σ 3 cm),
    # which happen to pile up within 2 cm at u = 1.965.
    rng = np.random.default_rng(2)
    face_u, face_depth = np.full(4, 2.0), np.array([0.05, 0.07, 0.09, 0.12])
    noise_u = np.concatenate([1.96 + 0.01 * rng.random(10), 1.9 + 0.2 * rng.random(4)])
    noise_depth = 0.05 + 0.1 * rng.random(len(noise_u))
    u = np.concatenate([face_u, noise_u])
    depth = np.concatenate([face_depth, noise_depth])
    z = np.full(len(u), 0.245)
    precise = np.concatenate([np.ones(4, bool), np.zeros(len(noise_u), bool)])

    def start_jamb(precise_flags: np.ndarray | None) -> float:
        door = [Opening("door", 1.98, 2.9, 0.0, 2.1)]
        _refine_with_reveals(door, u, depth, z, WallParams(), precise_flags)
        return door[0].u_start_m

    assert abs(start_jamb(precise) - 2.0) < 1e-9
    assert abs(start_jamb(None) - 2.0) > 0.02  # the pile of far returns taken for the face


def test_three_precise_returns_do_not_place_a_jamb_face() -> None:
    # Three returns, each of its own scan whose pose errs along the wall by ±1.5 cm, sit 1.3 cm
    # inside the jamb found from the gap (u = 2.0): too few to move it; a fourth return moves it.
    u = np.array([2.0145, 2.0125, 2.014])
    depth = np.array([0.05, 0.09, 0.12])

    def start_jamb(u: np.ndarray, depth: np.ndarray) -> float:
        door = [Opening("door", 2.0, 2.9, 0.0, 2.1)]
        z = np.full(len(u), 0.245)
        _refine_with_reveals(door, u, depth, z, WallParams(), np.ones(len(u), bool))
        return door[0].u_start_m

    assert start_jamb(u, depth) == 2.0
    assert abs(start_jamb(np.append(u, 2.0), np.append(depth, 0.07)) - 2.01325) < 1e-9


def test_a_jamb_face_seen_on_two_passes_is_placed_between_them() -> None:
    # Two passes of the rover, their maps 2.5 cm apart along the wall at this door: each shows the
    # jamb face in three precise returns (too few alone); the face is the median of all six,
    # not one pass's.
    u = np.concatenate([np.full(3, 2.0), np.full(3, 2.025)])
    depth = np.tile([0.05, 0.09, 0.12], 2)
    z = np.full(len(u), 0.245)
    door = [Opening("door", 1.99, 2.9, 0.0, 2.1)]
    _refine_with_reveals(door, u, depth, z, WallParams(), np.ones(len(u), bool))
    assert abs(door[0].u_start_m - 2.0125) < 1e-9


def test_a_door_s_width_is_taken_from_its_jambs_returns_of_one_revolution() -> None:
    # A door 2.0-2.9 m along, its jambs swept by the horizontal lidar in seven revolutions whose
    # poses err along the wall by +-1.5 cm. The start jamb is seen in revolutions 0-3, the end
    # jamb in 3-6: each face alone lands on its revolutions' errors (the width 2.7 cm short),
    # while the two returns of revolution 3 share its error and give the width.
    err = np.array([0.015, 0.014, 0.013, -0.015, -0.014, -0.013, 0.012])
    start = [0, 1, 2, 3]
    end = [3, 4, 5, 6]
    u = np.concatenate([2.0 + err[start], 2.9 + err[end]])
    t = np.concatenate([0.18 * np.array(start), 0.18 * np.array(end) + 0.02])
    depth = np.array([0.05, 0.09, 0.12, 0.07, 0.06, 0.1, 0.13, 0.08])
    z = np.full(len(u), 0.245)
    precise = np.ones(len(u), bool)

    def width(stamps: np.ndarray | None) -> float:
        door = [Opening("door", 1.99, 2.89, 0.0, 2.1)]
        _refine_with_reveals(door, u, depth, z, WallParams(), precise, stamps)
        return door[0].width_m

    assert abs(width(None) - 0.9) > 0.02  # the faces alone, as for a merged cloud without times
    assert abs(width(t) - 0.9) < 1e-9
    # Revolutions further apart than the pair window are not paired: the faces alone again.
    apart = np.concatenate([0.18 * np.array(start), 0.18 * np.array(end) + 5.0])
    assert abs(width(apart) - width(None)) < 1e-12


def swept_wall(
    phase: float, speed: float = 0.25, window: tuple[float, float] = (2.0, 3.5), t0: float = 0.0
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Points (u, z) and times of a 6 m × 3 m wall face swept by the vertical lidar from a rover
    driving along it at ``speed`` (one line a revolution, 5.5 Hz; each line swept bottom to top in
    0.04 s, so slanted along the wall by the motion), a window over ``window`` with sill 0.9 m
    and head 2.1 m."""
    period = 1.0 / 5.5
    starts = np.arange(phase, 6.0, abs(speed) * period)
    z = np.arange(0.0, 3.0, 0.01)
    t = t0 + (starts[:, None] - phase) / abs(speed) + 0.04 * z[None, :] / 3.0
    u = (starts[:, None] + np.sign(speed) * abs(speed) * 0.04 * z[None, :] / 3.0).ravel()
    z = np.broadcast_to(z, (len(starts), len(z))).ravel()
    t = t.ravel()
    in_window = (u > window[0]) & (u < window[1]) & (z > 0.9) & (z < 2.1)
    return u[~in_window], z[~in_window], t[~in_window]


def window_by_lines(u: np.ndarray, z: np.ndarray, t: np.ndarray, rover: np.ndarray | None = None) -> Opening:
    p = WallParams()
    (window,) = _find_openings(u, z, float(u.min()), 0.0, 3.0, p, lines=scan_lines(t, p.line_gap_s, rover))
    assert window.kind == "window"
    return window


def test_scan_lines_split_runs_of_times_and_rovers() -> None:
    t = np.array([0.30, 0.0, 0.01, 0.02, 0.31, 0.70, 0.005, 0.015])
    rover = np.array([0, 0, 0, 0, 0, 0, 1, 1], np.uint8)
    lines = scan_lines(t, 0.05, rover)
    assert list(lines.of_point) == [1, 0, 0, 0, 1, 2, 3, 3]
    assert list(lines.start_s) == [0.0, 0.30, 0.70, 0.005]
    assert list(lines.rover) == [0, 0, 0, 1]
    # One rover: the second rover's points join the first's line at 0.0 s.
    assert list(scan_lines(t, 0.05).of_point) == [1, 0, 0, 0, 1, 2, 0, 0]
    # Only the points on lines (the vertical lidar's) get one.
    on = np.array([True, True, False, True, True, True, True, True])
    assert list(scan_lines(t, 0.05, rover, on).of_point) == [1, 0, -1, 0, 1, 2, 3, 3]
    assert scan_lines(np.zeros(0), 0.05).of_point.size == 0


def test_window_jambs_from_timed_lines_are_centred_and_within_half_a_spacing() -> None:
    spacing = 0.25 / 5.5
    errors = []
    for phase in np.linspace(0.0, spacing, 12, endpoint=False):
        window = window_by_lines(*swept_wall(phase))
        errors.append((window.u_start_m - 2.0, window.u_end_m - 3.5))
    err = 100 * np.array(errors)
    assert np.abs(err).max() <= 100 * spacing / 2 + 0.2
    assert abs(err.mean()) < 0.5


def test_a_line_that_crosses_the_jamb_places_it() -> None:
    # The line starting 5 mm before the start jamb at floor level is 2.0 m along at 1.5 m height
    # (1 cm along over 3 m): on the wall below that, in the opening above. Midway between it
    # and the next line, the jamb would be 2.3 cm off.
    u, z, t = swept_wall(2.0 - 0.005 - 44 * 0.25 / 5.5)
    window = window_by_lines(u, z, t)
    assert abs(window.u_start_m - 2.0) < 0.004
    (midpoint,) = _find_openings(u, z, float(u.min()), 0.0, 3.0, WallParams())
    assert abs(midpoint.u_start_m - 2.0) > 0.015


def test_two_passes_average_their_jambs() -> None:
    # Two passes of one rover, the second 60 s later in the other direction with other phases:
    # each pass's jamb within half its spacing, their mean nearer than the worse of the two.
    spacing = 0.25 / 5.5
    worst, mean = [], []
    for phase in np.linspace(0.0, spacing, 8, endpoint=False):
        first = swept_wall(phase)
        second = swept_wall(phase + 0.37 * spacing, speed=-0.25, t0=60.0)
        one = [window_by_lines(*first).u_start_m, window_by_lines(*second).u_start_m]
        both = window_by_lines(*(np.concatenate(pair) for pair in zip(first, second, strict=True)))
        assert abs(both.u_start_m - 0.5 * (one[0] + one[1])) < 1e-9
        worst.append(max(abs(v - 2.0) for v in one))
        mean.append(abs(both.u_start_m - 2.0))
    assert np.mean(mean) < 0.8 * np.mean(worst)


def test_two_rovers_passing_at_the_same_time_are_two_passes() -> None:
    # Two rovers sweep the wall over the same seconds with other line phases: told apart by the
    # rover, each is a pass and their jambs are averaged; taken as one rover, their lines
    # interleave into one pass and place the jamb elsewhere.
    spacing = 0.25 / 5.5
    first = swept_wall(0.1 * spacing)
    second = swept_wall(0.6 * spacing, t0=0.12)
    one = [window_by_lines(*first).u_start_m, window_by_lines(*second).u_start_m]
    u, z, t = (np.concatenate(pair) for pair in zip(first, second, strict=True))
    rover = np.repeat(np.array([0, 1], np.uint8), [len(first[0]), len(second[0])])
    assert abs(window_by_lines(u, z, t, rover).u_start_m - 0.5 * (one[0] + one[1])) < 1e-9
    assert abs(window_by_lines(u, z, t).u_start_m - 0.5 * (one[0] + one[1])) > 1e-3
