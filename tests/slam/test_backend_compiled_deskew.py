"""The compiled de-skew by a constant body velocity (kernels.deskew_by_velocity) against the numpy
formulation (deskew.deskew of deskew.motion_from_velocity): the same points, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

from roverscan.slam import kernels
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
