"""Zenoh sessions from a few lines of configuration, with no reliance on multicast discovery.

Two layouts, chosen by one line (``mode``):

* ``peer`` — one laptop and one rover on a Wi-Fi network: the rover listens
  (``listen = ["tcp/0.0.0.0:7447"]``) and the laptop connects to it
  (``connect = ["tcp/<rover-ip>:7447"]``), or the other way round;
* ``client`` — a team: every rover and the station connect to one ``roverscan router``
  (``connect = ["tcp/<router-ip>:7447"]``), which runs a Zenoh session in router mode.

Multicast scouting and gossip are off, so only the endpoints written in the configuration are
used; connect endpoints are retried for ever, so a session survives its link being dropped and
restored without being reopened.
"""

from __future__ import annotations

import json
import re
from typing import Annotated, Literal

import zenoh
from pydantic import Field, ValidationError, field_validator

from roverscan.config.loader import validation_message
from roverscan.config.rover import Strict
from roverscan.errors import RoverscanError

DEFAULT_PORT = 7447
ENDPOINT_PATTERN = re.compile(r"^(tcp|udp|tls|quic|ws|unixsock-stream)/.+$")


class ZenohSettings(Strict):
    """How a process joins the Zenoh network: its mode and explicit endpoints."""

    mode: Literal["peer", "client", "router"] = "peer"
    listen: list[str] = Field(default_factory=list)
    connect: list[str] = Field(default_factory=list)
    # Retry period of connect endpoints after a link is lost (ms): first try, and the cap.
    retry_initial_ms: Annotated[int, Field(ge=10, le=60_000)] = 250
    retry_max_ms: Annotated[int, Field(ge=10, le=60_000)] = 1000

    @field_validator("listen", "connect")
    @classmethod
    def _endpoints(cls, endpoints: list[str]) -> list[str]:
        for endpoint in endpoints:
            if not ENDPOINT_PATTERN.match(endpoint):
                raise ValueError(f"{endpoint!r} is not a Zenoh endpoint such as 'tcp/192.168.1.20:7447'")
        return endpoints


def peer_settings(listen: list[str] | None = None, connect: list[str] | None = None) -> ZenohSettings:
    """A peer that listens and/or connects on the given endpoints."""
    return ZenohSettings(mode="peer", listen=listen or [], connect=connect or [])


def client_settings(router: str) -> ZenohSettings:
    """A client of the router at ``router`` (an endpoint)."""
    return ZenohSettings(mode="client", connect=[router])


def router_settings(listen: list[str] | None = None, connect: list[str] | None = None) -> ZenohSettings:
    """A router listening on ``listen`` (default: every interface, port 7447), maybe meshed with others."""
    default_listen = [f"tcp/0.0.0.0:{DEFAULT_PORT}"]
    return ZenohSettings(mode="router", listen=listen or default_listen, connect=connect or [])


def option_settings(
    mode: str, listen: list[str] | None = None, connect: list[str] | None = None
) -> ZenohSettings:
    """Settings from command-line options; a bad value is one line naming the option and the value."""
    try:
        return ZenohSettings.model_validate({"mode": mode, "listen": listen or [], "connect": connect or []})
    except ValidationError as exc:
        error = exc.errors()[0]
        option = f"--{error['loc'][0]}" if error["loc"] else "zenoh"
        message = validation_message(error)
        if error["type"] == "literal_error":
            message = f"{error['input']!r}: {message}"
        raise RoverscanError(f"{option}: {message}") from None


def zenoh_config(settings: ZenohSettings) -> zenoh.Config:
    """The ``zenoh.Config`` of ``settings``: mode, endpoints, no multicast, no gossip, endless retries."""
    config = zenoh.Config()
    retry = {"period_init_ms": settings.retry_initial_ms, "period_max_ms": settings.retry_max_ms}
    entries: dict[str, object] = {
        "mode": settings.mode,
        "listen/endpoints": settings.listen,
        "connect/endpoints": settings.connect,
        "connect/timeout_ms": -1,
        "connect/exit_on_failure": False,
        "connect/retry": {**retry, "period_increase_factor": 2.0},
        "listen/exit_on_failure": True,
        "scouting/multicast/enabled": False,
        "scouting/gossip/enabled": False,
    }
    for key, value in entries.items():
        try:
            config.insert_json5(key, json.dumps(value))
        except zenoh.ZError as exc:  # pragma: no cover - only a zenoh version change can do this
            raise RoverscanError(f"zenoh configuration {key}={value!r} refused: {exc}") from None
    return config


_RUST_SOURCE = re.compile(r"\s+at \S+\.rs:\d+\.?")


def zenoh_error_text(exc: Exception) -> str:
    """Zenoh's error message without the Rust source locations it carries (``at …/tcp.rs:61.``)."""
    return _RUST_SOURCE.sub("", str(exc)).strip()


def open_session(settings: ZenohSettings) -> zenoh.Session:
    """An open Zenoh session; an endpoint that cannot be listened on is a one-line error."""
    try:
        return zenoh.open(zenoh_config(settings))
    except zenoh.ZError as exc:
        where = ", ".join(settings.listen) or "(no listen endpoints)"
        raise RoverscanError(
            f"cannot open a zenoh {settings.mode} session listening on {where}: {zenoh_error_text(exc)}"
        ) from None
