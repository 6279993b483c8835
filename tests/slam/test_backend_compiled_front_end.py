"""Compiled per-scan steps of the front end against their numpy formulations: the de-skew by a
constant body velocity (kernels.deskew_by_velocity against deskew.deskew of
deskew.motion_from_velocity), bit for bit, and the count of returns facing the travel
(kernels.facing_returns against pipeline.facing_returns without numba)."""

from __future__ import annotations

import numpy as np
import pytest

from roverscan.slam import kernels, pipeline
from roverscan.slam.deskew import deskew, motion_from_velocity

pytestmark = pytest.mark.skipif(not kernels.AVAILABLE, reason="numba is not installed")


@pytest.mark.parametrize("turn_rate", [0.0, 1e-12, 0.8, -3.0])
def test_compiled_deskew_by_velocity_equals_the_numpy_formulation(turn_rate: float) -> None:
    rng = np.random.default_rng(7)
    points = rng.normal(size=(360, 2)) * 4.0
    twist = np.array([0.3, -0.02, turn_rate])
    offsets = np.linspace(0.0, 0.18, 360)  # one RPLidar revolution
    compiled = kernels.deskew_by_velocity(points, twist, offsets)
    reference = deskew(points, motion_from_velocity(twist, offsets))
    np.testing.assert_array_equal(compiled, reference)
    if turn_rate == 0.0:  # driving straight, the last sample moves by the revolution's travel
        np.testing.assert_allclose(compiled[-1] - points[-1], twist[:2] * 0.18, atol=1e-12)


def test_compiled_facing_returns_count_the_same_returns(monkeypatch: pytest.MonkeyPatch) -> None:
    # An end wall across the travel (x = 3 m) and two side walls along it, sampled in beam order.
    end_wall = np.stack([np.full(40, 3.0), np.linspace(-1.0, 1.0, 40)], axis=-1)
    left = np.stack([np.linspace(3.0, 0.5, 50), np.full(50, 1.0)], axis=-1)
    right = np.stack([np.linspace(0.5, 3.0, 50), np.full(50, -1.0)], axis=-1)
    points = np.concatenate([right, end_wall, left]) + np.random.default_rng(3).normal(0.0, 0.002, (140, 2))
    counts = []
    for compiled in (True, False):
        monkeypatch.setattr(kernels, "AVAILABLE", compiled)
        counts.append([pipeline.facing_returns(points, np.array(d)) for d in ((1.0, 0.0), (0.0, 1.0))])
    assert counts[0] == counts[1]
    along_x, along_y = counts[0]
    assert 35 <= along_x <= 40  # the end wall's returns face the travel along x
    assert 90 <= along_y <= 100  # the side walls face a travel along y
