"""Window jambs between vertical scan lines: midway between the last line on the wall and the
first line through the opening, so the width is unbiased whatever the lines' phase."""

from __future__ import annotations

import numpy as np

from roverscan.segment.walls import WallParams, _find_openings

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
    one return every 2 cm (jittered), reaching each jamb's corner."""
    lines = np.arange(phase, 6.0, SPACING) + rng.normal(0.0, 0.003, len(np.arange(phase, 6.0, SPACING)))
    u, z = np.meshgrid(lines, np.arange(0.0, 3.0, 0.01))
    u, z = u.ravel(), z.ravel()
    keep = ~((u > 2.0) & (u < 2.9) & (z < 2.1))
    shift = 0.011 * phase / SPACING  # the row's returns fall anywhere, but reach the corners
    row_u = np.concatenate(
        [np.arange(0.0, 2.0, 0.02) + shift, [2.0, 2.9], np.arange(2.92, 6.0, 0.02) - shift]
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
