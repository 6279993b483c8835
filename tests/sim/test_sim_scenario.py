"""A whole simulated survey: streams, ground truth, session clock and determinism."""

from __future__ import annotations

import numpy as np
import pytest
from sim_worlds import room

from roverscan.config.rover import RoverConfig
from roverscan.errors import RoverscanError
from roverscan.sim.camera import CameraSettings
from roverscan.sim.scenario import SimulatedSurvey, simulate_survey
from roverscan.sim.world import World

START = 1.7e9


def two_rover_room() -> World:
    world = room(width=8.0, depth=4.0)
    routes = [
        {"start": (1.0, 1.0, 0.0), "waypoints": [(3.0, 1.0)], "speed_mps": 0.25},
        {"start": (7.0, 3.0, 180.0), "waypoints": [(5.0, 3.0)], "speed_mps": 0.25, "start_delay_s": 1.0},
    ]
    one = {"rovers": [routes[0]]}
    return World.model_validate({**world.model_dump(), "teams": [one, {"rovers": routes}]})


ROVERS = [RoverConfig(id="r1"), RoverConfig(id="r2")]
CAMERA = CameraSettings(width_px=80, height_px=60, fps=1.0)


@pytest.fixture(scope="module")
def survey() -> SimulatedSurvey:
    return simulate_survey(two_rover_room(), ROVERS, seed=11, camera=CAMERA)


def test_streams_of_every_device(survey: SimulatedSurvey) -> None:
    assert set(survey.streams) == {"r1", "r2"}
    end = START + survey.duration_s
    for stream in survey.streams.values():
        for scans in (stream.horizontal_scans, stream.vertical_scans):
            assert len(scans) == pytest.approx(survey.duration_s * 5.5, abs=3)
            assert all(START <= s.stamp < end for s in scans)
            assert all(np.all(np.diff(s.time_offsets) > 0) for s in scans)
        # A closed room: nearly every horizontal sample returns; the vertical lidar's downward
        # quarter sees the rover's own chassis, closer than range_min.
        assert np.mean([s.valid.mean() for s in stream.horizontal_scans]) > 0.9
        assert 0.65 < np.mean([s.valid.mean() for s in stream.vertical_scans]) < 0.85
        assert len(stream.wheel_ticks) == pytest.approx(survey.duration_s * 20, abs=2)
        assert len(stream.odometry) == len(stream.wheel_ticks)
        assert len(stream.images) == pytest.approx(survey.duration_s * CAMERA.fps, abs=1)
        assert stream.camera_info is not None and stream.camera_info.width == 80
        assert len(stream.uwb_ranges) > 5 * survey.duration_s
        assert {r.peer_id for r in stream.uwb_ranges} == ({"r1", "r2"} - {stream.rover_id})


def test_vertical_lidar_sees_floor_and_ceiling(survey: SimulatedSurvey) -> None:
    scan = survey.streams["r1"].vertical_scans[3]
    finite = np.isfinite(scan.ranges)
    # Its plane is upright across the direction of travel: straight up is the ceiling, 3 m less
    # the lidar's height; straight down the chassis blocks the view (below range_min).
    up = finite & (np.abs(np.abs(scan.angles) - np.pi) < 0.02)
    assert up.sum() >= 2
    assert np.all(np.abs(scan.ranges[up] - (3.0 - 0.2)) < 0.1)
    down = np.abs(scan.angles) < 0.5
    assert not np.any(finite[down])


def test_ground_truth(survey: SimulatedSurvey) -> None:
    path = survey.truth.paths["r1"]
    assert np.all(np.diff(path.t) <= 1.0 / 50 + 1e-9)
    assert (
        path.t[0] == START and path.x[0] == pytest.approx(1.0) and path.x[-1] == pytest.approx(3.0, abs=0.05)
    )
    assert survey.truth.dimensions == {"width": 8.0}
    # The survey ends two seconds after the last rover stopped.
    last_stop = max(t.end_time for t in survey.trajectories.values())
    assert survey.duration_s == pytest.approx(last_stop + 2.0)


def test_same_seed_gives_identical_streams(survey: SimulatedSurvey) -> None:
    again = simulate_survey(two_rover_room(), ROVERS, seed=11, camera=CAMERA)
    for rid, stream in survey.streams.items():
        other = again.streams[rid]
        for a, b in zip(
            stream.horizontal_scans + stream.vertical_scans,
            other.horizontal_scans + other.vertical_scans,
            strict=True,
        ):
            np.testing.assert_array_equal(a.ranges, b.ranges)
            np.testing.assert_array_equal(a.angles, b.angles)
            assert a.stamp == b.stamp
        assert stream.wheel_ticks == other.wheel_ticks
        assert stream.uwb_ranges == other.uwb_ranges
        assert [i.data for i in stream.images] == [i.data for i in other.images]


def test_another_seed_gives_other_streams(survey: SimulatedSurvey) -> None:
    other = simulate_survey(two_rover_room(), ROVERS[:1], seed=12, camera=CAMERA)
    a, b = survey.streams["r1"].horizontal_scans[5], other.streams["r1"].horizontal_scans[5]
    assert a.ranges.size != b.ranges.size or not np.array_equal(a.ranges, b.ranges)
    assert other.streams["r1"].uwb_ranges == []  # one rover: nobody to range to


def test_bad_input_is_a_one_line_error() -> None:
    with pytest.raises(RoverscanError, match="unique"):
        simulate_survey(two_rover_room(), [RoverConfig(id="r1"), RoverConfig(id="r1")], seed=1)
    with pytest.raises(RoverscanError, match="routes for"):
        simulate_survey(two_rover_room(), [RoverConfig(id=f"r{i}") for i in range(3)], seed=1)


def test_progress_is_reported_per_stage_up_to_completion() -> None:
    seen: dict[str, list[float]] = {}
    simulate_survey(
        two_rover_room(),
        ROVERS,
        seed=3,
        progress=lambda s, f: seen.setdefault(s, []).append(f),
        camera=CAMERA,
    )
    assert set(seen) == {"world geometry", "driving routes", "sensors of r1", "sensors of r2", "uwb ranging"}
    for fractions in seen.values():
        assert fractions == sorted(fractions) and fractions[0] == 0.0 and fractions[-1] == 1.0
