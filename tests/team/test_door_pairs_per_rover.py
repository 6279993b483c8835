"""A door's width from one revolution's jamb pairs, in a team's cloud: one rover's pairs only."""

from __future__ import annotations

import numpy as np
import pytest

from roverscan.segment.walls import WallParams, _paired_width


def test_door_width_pairs_only_one_rovers_returns() -> None:
    p = WallParams()
    # Rover 0 saw both jambs of a 0.90 m door in one revolution; rover 1, placed 5 cm off along
    # the wall, saw only the far jamb, within 0.1 s of rover 0's near-jamb return.
    u = np.array([0.000, 0.900, 0.950])
    t = np.array([10.00, 10.05, 10.02])
    rover = np.array([0, 0, 1], np.uint8)
    assert _paired_width(u, t, (0.0, 0.9), p, rover) == pytest.approx(0.90)
    # Without the rovers the other rover's return pairs too (median of 0.90 and 0.95).
    assert _paired_width(u, t, (0.0, 0.9), p) == pytest.approx(0.925)
    # Only pairs across rovers: no width from pairs.
    assert _paired_width(u[[0, 2]], t[[0, 2]], (0.0, 0.9), p, rover[[0, 2]]) is None
