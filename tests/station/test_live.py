"""The live view: streams forwarded to Foxglove, live map and minimum virtual scan from a replay."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest
from station_samples import KeysSeen, free_port, wait_for_subscriber, write_sample_session

from roverscan.config.team import default_team
from roverscan.errors import RoverscanError
from roverscan.session import messages as m
from roverscan.slam import OccupancyGrid
from roverscan.station.live import MAP_TYPE, LiveView, occupancy_grid_payload
from roverscan.station.replay import replay_session
from roverscan.transport import keys
from roverscan.transport.session import open_session, peer_settings


def test_occupancy_grid_payload_marks_unknown_cells() -> None:
    probabilities = np.full((3, 4), 0.5, dtype=np.float32)
    probabilities[0, 0] = 0.9
    probabilities[2, 3] = 0.1
    grid = OccupancyGrid(resolution=0.05, origin=(-1.0, 2.0), probabilities=probabilities)
    message = m.deserialize(occupancy_grid_payload(grid, 10.5, "r1/map"), MAP_TYPE)
    assert (message.info.width, message.info.height) == (4, 3)
    assert message.info.origin.position.x == -1.0
    assert list(message.data[:2]) == [90, -1]
    assert message.data[-1] == 10
    assert message.header.frame_id == "r1/map"


def test_forwards_streams_and_publishes_maps(tmp_path: Path) -> None:
    session_dir = write_sample_session(tmp_path / "s", ["r1"], seconds=6.0)  # 33 horizontal scans
    port = free_port()
    station = open_session(peer_settings(listen=[f"tcp/127.0.0.1:{port}"]))
    rover = open_session(peer_settings(connect=[f"tcp/127.0.0.1:{port}"]))
    view = LiveView(station, default_team(1), port=0, map_window_scans=20, map_period_s=60.0)
    arrived = KeysSeen()  # what reached the station, beside the view
    also = station.declare_subscriber(keys.all_rovers_streams(), arrived)
    published: list[str] = []
    try:
        assert view.port > 0
        wait_for_subscriber(rover, "roverscan/r1/scan/horizontal")
        sent = replay_session(rover, session_dir, speed=10.0, on_published=lambda k, _t: published.append(k))
        assert sent == len(published)
        deadline = time.monotonic() + 10.0  # the last samples may still be in flight on a loaded machine
        while len(arrived.keys) < sent and time.monotonic() < deadline:
            time.sleep(0.05)
        time.sleep(0.2)
        # Camera frames go with congestion control DROP (protocol/topics.md): on a loaded machine
        # one may be dropped on the way; every other sample arrives, and all that arrive are forwarded.
        with arrived.lock:
            got = list(arrived.keys)
        assert sorted(k for k in got if "camera" not in k) == sorted(
            k for k in published if "camera" not in k
        )
        assert len(got) >= sent - 2
        assert view.forwarded == len(got)
        assert {"/r1/scan/horizontal", "/r1/odom", "/r1/camera/image/compressed"} <= set(view._channels)
        assert view.update_maps() == 1
        assert {"/r1/map", "/r1/virtual_scan/minimum"} <= set(view._channels)
        # Every scan went into the one online map, not only the obstacle scan's window of 20.
        assert view.scans_matched == 33 and view._windows["r1"].slam.scans == 33
        assert view.update_maps() == 0  # nothing new since
    finally:
        also.undeclare()
        view.close()
        rover.close()
        station.close()


def test_refuses_a_tiny_window() -> None:
    with pytest.raises(RoverscanError, match="at least 10 scans"):
        LiveView(None, default_team(1), map_window_scans=3)  # type: ignore[arg-type]
