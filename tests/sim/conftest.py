"""Fixtures giving the simulator's tests small worlds and still rovers (helpers in sim_worlds.py)."""

from __future__ import annotations

from collections.abc import Callable

import pytest
from sim_worlds import room, standing

from roverscan.sim.motion import Trajectory
from roverscan.sim.world import World


@pytest.fixture
def make_room() -> Callable[..., World]:
    return room


@pytest.fixture
def make_standing() -> Callable[..., Trajectory]:
    return standing
