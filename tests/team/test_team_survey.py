"""A simulated two-rover survey end to end: both rovers meet face to face, the maps are merged,
the report lists the meeting with our estimate and the seed's; without any UWB the rovers are
reported as not merged and each rover's own products are still made."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from roverscan.config.team import default_team
from roverscan.process import process_session
from roverscan.session.truth import write_ground_truth
from roverscan.session.writer import SessionWriter
from roverscan.sim.scenario import SimulatedSurvey, simulate_survey
from roverscan.sim.world import load_world

FIXTURES = Path(__file__).resolve().parents[1] / "fixtures"


def write_session(survey: SimulatedSurvey, out: Path, drop_uwb: bool = False) -> Path:
    team = default_team(len(survey.streams))
    with SessionWriter(out, start_time=survey.start_time, tool="test") as w:
        for config in team:
            streams = survey.streams[config.id]
            if drop_uwb:
                streams = dataclasses.replace(streams, uwb_ranges=[])
            w.add_rover(config).write_streams(streams)
    write_ground_truth(out, survey.truth)
    return out


@pytest.fixture(scope="module")
def survey() -> SimulatedSurvey:
    return simulate_survey(load_world(FIXTURES / "short-corridor.toml"), default_team(2), seed=5)


@pytest.fixture(scope="module")
def report(survey: SimulatedSurvey, tmp_path_factory: pytest.TempPathFactory) -> dict[str, Any]:
    tmp = tmp_path_factory.mktemp("team")
    return process_session(write_session(survey, tmp / "session"), tmp / "out")


def test_the_meeting_is_found_and_the_maps_merged(report: dict[str, Any]) -> None:
    merge = report["merge"]
    assert merge["unplaced"] == {}
    assert set(merge["placements"]) == {"r1", "r2"}
    (pair,) = merge["pairs"]
    assert (pair["a"], pair["b"], pair["method"]) == ("r1", "r2", "meeting")
    assert pair["observations"]["a_sees_b_lidar"] > 10 and pair["observations"]["b_sees_a_lidar"] > 10
    # Our estimate at the meeting (the corrected trajectories' relation there): centimetres and
    # tenths of a degree; the seed's filter alone is degrees off, since the rovers do not end
    # exactly face to face (10 cm lateral offset).
    at_meeting = pair["at_meeting"]
    assert at_meeting["meeting_translation_error_m"] < 0.03
    assert at_meeting["meeting_rotation_error_deg"] < 0.5
    assert pair["seed_kf"]["rotation_error_deg"] > 2.0 * at_meeting["rotation_error_deg"]
    assert pair["sigma"]["yaw_deg"] < 1.0
    # Against the aligned trajectories the relation at the meeting also holds each rover's own
    # SLAM error there: it cannot exceed the meeting's own error plus both rovers' positions'
    # errors and A's heading error over the distance between the two (B is placed from A's pose).
    own = pair["slam_error_at_meeting"]
    assert set(own) == {"r1", "r2"}
    lever_m = pair["encounter"]["closest_uwb_m"] + 0.5
    bound = (
        at_meeting["meeting_translation_error_m"]
        + own["r1"]["translation_m"]
        + own["r2"]["translation_m"]
        + math.radians(own["r1"]["rotation_deg"]) * lever_m
    )
    assert at_meeting["translation_error_m"] <= bound + 1e-3
    # The transform relates the maps as wholes (each SLAM trajectory laid onto its corrected one):
    # against the aligned trajectories it is not held to the rovers' own errors at the meeting.
    assert pair["translation_error_m"] < 0.03
    assert pair["rotation_error_deg"] < 0.5


def test_merged_cloud_spans_the_whole_corridor(report: dict[str, Any]) -> None:
    dims = {d["name"]: d for d in report["dimensions"]}
    assert abs(dims["length"]["error_m"]) < 0.1
    assert abs(dims["width"]["error_m"]) < 0.02
    assert report["timings_s"]["merge"] > 0


def test_without_uwb_the_rovers_are_not_merged_but_mapped(survey: SimulatedSurvey, tmp_path: Path) -> None:
    out = process_session(write_session(survey, tmp_path / "session", drop_uwb=True), tmp_path / "out")
    merge = out["merge"]
    assert merge["pairs"] == [] or all(p["method"] == "map_registration" for p in merge["pairs"])
    assert "no UWB ranges" in merge["pair_failures"]["r1-r2"]
    if "r2" in merge["unplaced"]:
        assert "no UWB ranges" in merge["unplaced"]["r2"]
        assert any("r2: not merged" in w for w in out["warnings"])
    assert [r["id"] for r in out["rovers"]] == ["r1", "r2"]
    assert (tmp_path / "out" / "cloud.ply").is_file()


def test_three_rovers_are_chained_through_their_pairwise_meetings(tmp_path: Path) -> None:
    world = load_world(Path(__file__).with_name("three-rovers.toml"))
    survey = simulate_survey(world, default_team(3), seed=5)
    report = process_session(write_session(survey, tmp_path / "session"), tmp_path / "out")
    merge = report["merge"]
    assert merge["unplaced"] == {}
    assert set(merge["placements"]) == {"r1", "r2", "r3"}
    pairs = {(p["a"], p["b"]): p for p in merge["pairs"]}
    assert set(pairs) == {("r1", "r2"), ("r1", "r3")}
    assert "r2-r3" in merge["pair_failures"]
    for pair in pairs.values():
        assert pair["at_meeting"]["meeting_translation_error_m"] < 0.05
        assert pair["at_meeting"]["meeting_rotation_error_deg"] < 0.5
    # r1 passes the waiting r3 early in the survey: a meeting at any time, not only at the end.
    assert pairs[("r1", "r3")]["t"] < pairs[("r1", "r2")]["t"]


def test_joint_graph_ties_both_trajectories_and_merges_the_grids(
    report: dict[str, Any], tmp_path_factory: pytest.TempPathFactory
) -> None:
    joint = report["merge"]["joint_graph"]
    assert set(joint["nodes"]) == {"r1", "r2"}
    assert joint["edges"]["sighting"] > 20 and joint["edges"]["uwb"] > 3
    assert joint["edges"]["trajectory"] == joint["nodes"]["r1"] + joint["nodes"]["r2"] - 2
    assert joint["cost"]["final"] <= joint["cost"]["initial"]
    (pair,) = report["merge"]["pairs"]
    # The joint graph's relation at the meeting stays as good as the meeting estimate alone.
    assert pair["at_meeting"]["meeting_translation_error_m"] < 0.03
    assert pair["before_joint_graph"]["meeting_translation_error_m"] < 0.03


def test_merged_grid_holds_both_rovers_halves(survey: SimulatedSurvey, tmp_path: Path) -> None:
    from roverscan.process import RoverMap, StageTimer, combine_rovers, map_rovers
    from roverscan.progress import silent
    from roverscan.session.reader import SessionReader

    reader = SessionReader(write_session(survey, tmp_path / "session"))
    timer = StageTimer()
    recorded = [(r, reader.rover_config(r), reader.streams(r)) for r in reader.rover_ids]
    maps: list[RoverMap] = map_rovers(recorded, timer, 0.05, silent)
    merged = combine_rovers(maps)
    assert merged.grid is not None and merged.merge is not None and merged.merge.joint is not None
    grid = merged.grid
    occupied = grid.probabilities > 0.65
    free = grid.probabilities < 0.2
    own = maps[0].slam.grid
    # The merged map knows at least as much of the corridor as the reference rover's own.
    assert free.sum() * grid.resolution**2 >= 0.97 * (own.probabilities < 0.2).sum() * own.resolution**2
    # Walls stay thin: occupied cells are few beside the free ones (a misplaced half doubles them).
    assert occupied.sum() < 0.2 * free.sum()
    # Each rover's corrected trajectory runs through free cells of the merged map.
    for rover_id, poses in merged.trajectories.items():
        cells = np.floor((poses[:, :2] - np.array(grid.origin)) / grid.resolution).astype(int)
        assert free[cells[:, 1], cells[:, 0]].mean() > 0.95, rover_id
