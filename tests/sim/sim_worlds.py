"""Small worlds and still rovers for the simulator's tests (imported by the tests and conftest)."""

from __future__ import annotations

from typing import Any

import numpy as np

from roverscan.sim.motion import Trajectory
from roverscan.sim.world import World


def room(
    width: float = 6.0,
    depth: float = 4.0,
    walls: list[dict[str, Any]] | None = None,
    pillars: list[dict[str, Any]] | None = None,
    routes: list[dict[str, Any]] | None = None,
    openings: list[dict[str, Any]] | None = None,
    reflectivity: float = 0.7,
    **extra: Any,
) -> World:
    """A closed rectangular room, interior x 0..width, y 0..depth, 3 m high, 0.2 m walls.

    The outline starts at the south-west corner (-0.1, -0.1) and runs east, so an opening's
    ``start_m`` on the south side is its x + 0.1.
    """
    t = 0.1
    outline = {
        "points": [(-t, -t), (width + t, -t), (width + t, depth + t), (-t, depth + t), (-t, -t)],
        "thickness_m": 0.2,
        "reflectivity": reflectivity,
        "openings": openings or [],
    }
    return World.model_validate(
        {
            "name": "test-room",
            "walls": [outline, *(walls or [])],
            "pillars": pillars or [],
            "teams": [{"rovers": routes or [{"start": (1.0, 1.0, 0.0), "waypoints": [(2.0, 1.0)]}]}],
            "dimensions": [{"name": "width", "value_m": width}],
            **extra,
        }
    )


def standing(x: float, y: float, yaw: float, duration: float = 30.0) -> Trajectory:
    """A rover that stands still at (x, y, yaw) for ``duration`` seconds."""
    t = np.array([0.0, duration])
    const = np.ones(2)
    zero = np.zeros(2)
    return Trajectory(t, x * const, y * const, yaw * const, zero, zero, zero.copy(), zero.copy())
