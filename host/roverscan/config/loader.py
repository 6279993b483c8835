"""Load TOML files into validated models; every error names the file and the field."""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any, TypeVar

from pydantic import BaseModel, ValidationError

from roverscan.config.rover import RoverConfig, Strict
from roverscan.errors import RoverscanError

M = TypeVar("M", bound=BaseModel)


def validation_message(problem: Any) -> str:
    """A validation problem's message without pydantic's "Value error, " prefix for a check of ours."""
    return str(problem["msg"]).removeprefix("Value error, ")


def describe_validation_error(source: str, error: ValidationError) -> str:
    """One line: ``source: field.path: message`` for the first problem (and a count of the rest)."""
    problems = error.errors()
    first = problems[0]
    where = ".".join(str(p) for p in first["loc"]) or "(top level)"
    more = f" (and {len(problems) - 1} more problem(s))" if len(problems) > 1 else ""
    return f"{source}: {where}: {validation_message(first)}{more}"


def read_toml(path: Path) -> dict[str, Any]:
    """Parse a TOML file, turning every failure into a one-line RoverscanError."""
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise RoverscanError(f"{path}: file not found") from None
    except IsADirectoryError:
        raise RoverscanError(f"{path}: is a directory, not a TOML file") from None
    except UnicodeDecodeError:
        raise RoverscanError(f"{path}: not a text file (expected TOML)") from None
    except OSError as exc:
        raise RoverscanError(f"{path}: cannot read: {exc.strerror or exc}") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise RoverscanError(f"{path}: not valid TOML: {exc}") from None


def validate(model: type[M], data: dict[str, Any], source: str) -> M:
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        raise RoverscanError(describe_validation_error(source, exc)) from None


def load_toml_model(path: Path, model: type[M]) -> M:
    """Read ``path`` and validate it as ``model``."""
    return validate(model, read_toml(path), str(path))


def load_rover_config(path: Path) -> RoverConfig:
    """A single rover's hardware file (see ``hardware/rover.toml``)."""
    return load_toml_model(path, RoverConfig)


class TeamMember(Strict):
    """What distinguishes one rover of a team from the shared base hardware."""

    id: str
    tag_colour: str
    tag_rgb: tuple[int, int, int]
    uwb_address: int


class TeamFile(Strict):
    base: str = "rover.toml"
    rovers: list[TeamMember]


def apply_member(base: dict[str, Any], member: TeamMember) -> dict[str, Any]:
    """The base rover's table with one member's id, tag colour and UWB address."""
    data = {k: (dict(v) if isinstance(v, dict) else v) for k, v in base.items()}
    data["id"] = member.id
    data["tag"] = {**data.get("tag", {}), "colour": member.tag_colour, "rgb": list(member.tag_rgb)}
    data["uwb"] = {**data.get("uwb", {}), "address": member.uwb_address}
    return data


def load_team_config(path: Path) -> list[RoverConfig]:
    """A team file (see ``hardware/team.toml``): a base rover and the rovers that differ from it."""
    team = load_toml_model(path, TeamFile)
    base_path = (path.parent / team.base).resolve()
    base = read_toml(base_path)
    rovers = []
    for index, member in enumerate(team.rovers):
        rovers.append(validate(RoverConfig, apply_member(base, member), f"{path}: rovers[{index}]"))
    ids = [r.id for r in rovers]
    if len(set(ids)) != len(ids):
        raise RoverscanError(f"{path}: rovers: rover ids must be unique, got {ids}")
    addresses = [r.uwb.address for r in rovers]
    if len(set(addresses)) != len(addresses):
        raise RoverscanError(f"{path}: rovers: UWB addresses must be unique, got {addresses}")
    return rovers
