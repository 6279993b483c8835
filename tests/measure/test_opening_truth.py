"""Measured openings matched to the simulated world's doors and windows by where they lie."""

from __future__ import annotations

import numpy as np

from roverscan.scoring import match_true_openings, true_openings
from roverscan.sim.world import load_world


def test_the_corridor_has_its_five_windows_and_two_doors_with_their_sizes() -> None:
    openings = true_openings(load_world("corridor"))
    kinds = sorted(o.kind for o in openings)
    assert kinds == ["door"] * 2 + ["window"] * 5
    window = next(o for o in openings if o.kind == "window")
    assert window.width_m == 1.5 and abs(window.height_m - 1.2) < 1e-9
    # The first window starts 4.35 m along the south wall's centre line from (-0.1, -0.1).
    assert np.allclose(window.centre_xy, [-0.1 + 4.35 + 0.75, -0.1])


def test_openings_are_matched_by_position_and_kind_in_a_turned_map_frame() -> None:
    world = load_world("corridor")
    yaw = np.pi / 2
    rotation = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
    translation = np.array([1.0, 1.2])
    to_map = rotation.T
    # Measured on the wall face, 0.1 m from the centre line, in a frame turned by 90°.
    centres = {
        "window-1": to_map @ (np.array([5.1, 0.0]) - translation),
        # door-1 spans x 25.9 to 24.9 in the north wall (centre line y = 2.6, face y = 2.5).
        "door-1": to_map @ (np.array([25.43, 2.5]) - translation),
        "window-2": to_map @ (np.array([20.0, 0.0]) - translation),  # no window there
        "door-2": to_map @ (np.array([5.1, 0.0]) - translation),  # a window's place, not a door's
    }
    kinds = {"window-1": "window", "door-1": "door", "window-2": "window", "door-2": "door"}
    matches = match_true_openings(centres, kinds, rotation, translation, world)
    assert set(matches) == {"window-1", "door-1"}
    assert matches["window-1"].width_m == 1.5
    assert matches["door-1"].kind == "door" and abs(matches["door-1"].height_m - 2.1) < 1e-9
