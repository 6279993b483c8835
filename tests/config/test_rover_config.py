"""Rover hardware as data: the seed rover's numbers, validation errors naming file and field."""

from pathlib import Path

import pytest

from roverscan.config.loader import load_rover_config, load_team_config
from roverscan.config.rover import RoverConfig
from roverscan.config.team import default_team
from roverscan.errors import RoverscanError

HARDWARE = Path(__file__).resolve().parents[2] / "hardware"


def test_seed_rover_geometry() -> None:
    rover = load_rover_config(HARDWARE / "rover.toml")
    assert rover.drive.track_m == pytest.approx(0.14)
    assert rover.drive.wheelbase_m == pytest.approx(0.135)
    assert rover.drive.wheel_diameter_m == pytest.approx(0.0625)
    assert rover.drive.encoder_wheels == "front"
    assert rover.tag.diameter_m == pytest.approx(0.085)
    assert rover.tag.height_m == pytest.approx(0.075)
    assert rover.body.platform_height_m == pytest.approx(0.125)
    assert rover.vertical_lidar.mount.theta_y_deg == pytest.approx(90.0)
    # metres per encoder tick follow from the wheel and the counts per revolution
    assert rover.drive.metres_per_tick == pytest.approx(3.14159265 * 0.0625 / 40)


def test_file_defaults_and_team_agree_with_the_code() -> None:
    assert load_rover_config(HARDWARE / "rover.toml") == RoverConfig()
    team = load_team_config(HARDWARE / "team.toml")
    assert team == default_team(len(team))


def test_team_members_differ_only_by_id_tag_and_uwb_address() -> None:
    team = load_team_config(HARDWARE / "team.toml")
    assert len({r.id for r in team}) == len(team)
    assert len({r.uwb.address for r in team}) == len(team)
    assert len({r.tag.colour for r in team}) == len(team)
    strip = {"id", "tag", "uwb"}
    first = team[0].model_dump(exclude=strip)
    assert all(r.model_dump(exclude=strip) == first for r in team)
    assert all(r.tag.diameter_m == team[0].tag.diameter_m for r in team)


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("[drive]\ntrack_m = -1\n", "drive.track_m"),
        ("[drive]\nwheel_diameter = 0.06\n", "drive.wheel_diameter"),
        ("[horizontal_lidar.spec]\nrange_min_m = 20\n", "horizontal_lidar.spec"),
        ("[uwb]\naddress = 70000\n", "uwb.address"),
        ('id = "Rover 1"\n', "id"),
    ],
)
def test_invalid_fields_are_named(tmp_path: Path, text: str, expected: str) -> None:
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(RoverscanError) as info:
        load_rover_config(path)
    message = str(info.value)
    assert str(path) in message
    assert expected in message
    assert "\n" not in message


def test_malformed_toml_and_missing_file(tmp_path: Path) -> None:
    path = tmp_path / "broken.toml"
    path.write_text("[drive\ntrack_m = 0.14\n")
    with pytest.raises(RoverscanError, match="not valid TOML"):
        load_rover_config(path)
    with pytest.raises(RoverscanError, match="file not found"):
        load_rover_config(tmp_path / "absent.toml")


def test_a_directory_or_a_binary_file_instead_of_toml(tmp_path: Path) -> None:
    with pytest.raises(RoverscanError) as info:
        load_rover_config(tmp_path)
    assert str(info.value) == f"{tmp_path}: is a directory, not a TOML file"
    binary = tmp_path / "r1.mcap"
    binary.write_bytes(b"\x89MCAP0\r\n\xff\xfe")
    with pytest.raises(RoverscanError) as info:
        load_rover_config(binary)
    assert str(info.value) == f"{binary}: not a text file (expected TOML)"


def test_a_check_of_ours_reads_without_pydantic_prefix(tmp_path: Path) -> None:
    from roverscan.sim.world import load_world

    text = (Path(__file__).resolve().parents[1] / "fixtures" / "short-corridor.toml").read_text()
    path = tmp_path / "my-floor.toml"
    path.write_text(text.replace("sill_m = 0.9, head_m = 2.1", "sill_m = 0.9, head_m = 0.5", 1))
    with pytest.raises(RoverscanError) as info:
        load_world(str(path))
    assert str(info.value) == f"{path}: walls.0.openings.0: head_m must be above sill_m"


def test_team_with_duplicate_addresses_is_refused(tmp_path: Path) -> None:
    (tmp_path / "rover.toml").write_text("")
    (tmp_path / "team.toml").write_text(
        '[[rovers]]\nid = "a"\ntag_colour = "red"\ntag_rgb = [1, 2, 3]\nuwb_address = 1\n'
        '[[rovers]]\nid = "b"\ntag_colour = "blue"\ntag_rgb = [1, 2, 3]\nuwb_address = 1\n'
    )
    with pytest.raises(RoverscanError, match="UWB addresses must be unique"):
        load_team_config(tmp_path / "team.toml")
