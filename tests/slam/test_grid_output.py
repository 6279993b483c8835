"""The occupancy grid handed on (LogOddsGrid.to_occupancy_grid): after a rebuild's probability
refresh the kept probabilities are used as they are, after incremental updates they are computed
from the log-odds again; both equal 1 / (1 + e^−l) of the log-odds."""

from __future__ import annotations

import numpy as np

from roverscan.slam.grid import LogOddsGrid


def _draw(grid: LogOddsGrid, rng: np.random.Generator, scans: int) -> None:
    for _ in range(scans):
        sensor = rng.uniform(-1.0, 1.0, size=2)
        angles = np.linspace(-np.pi / 2, np.pi / 2, 90) + rng.uniform(-np.pi, np.pi)
        ranges = rng.uniform(1.5, 3.0, size=len(angles))
        endpoints = sensor + np.stack([np.cos(angles), np.sin(angles)], axis=-1) * ranges[:, None]
        outline = np.concatenate([sensor[None, :], sensor + (endpoints - sensor) * 0.97, sensor[None, :]])
        grid.update(sensor, endpoints, outline)


def _expected(grid: LogOddsGrid) -> np.ndarray:
    observed = grid.log_odds != 0
    rows = np.flatnonzero(observed.any(axis=1))
    cols = np.flatnonzero(observed.any(axis=0))
    crop = grid.log_odds[rows[0] : rows[-1] + 1, cols[0] : cols[-1] + 1].astype(np.float64)
    return (1.0 / (1.0 + np.exp(-crop))).astype(np.float32)


def test_the_grid_handed_on_is_the_log_odds_probability_whether_refreshed_or_not() -> None:
    rng = np.random.default_rng(3)
    rebuilt = LogOddsGrid(0.05, (0.0, 0.0), 4.0, -0.4, 2.2, 6.0)
    rebuilt.defer_probability()
    _draw(rebuilt, rng, 12)
    rebuilt.refresh_probability()
    out = rebuilt.to_occupancy_grid()
    np.testing.assert_array_equal(out.probabilities, _expected(rebuilt))
    assert out.probabilities.min() < 0.2 and out.probabilities.max() > 0.8
    # Updated scan by scan afterwards, the kept probabilities follow a recurrence instead: the
    # grid handed on is computed from the log-odds again.
    _draw(rebuilt, rng, 5)
    np.testing.assert_array_equal(rebuilt.to_occupancy_grid().probabilities, _expected(rebuilt))
    incremental = LogOddsGrid(0.05, (0.0, 0.0), 4.0, -0.4, 2.2, 6.0)
    _draw(incremental, np.random.default_rng(3), 12)
    np.testing.assert_array_equal(incremental.to_occupancy_grid().probabilities, _expected(incremental))
