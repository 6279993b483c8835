"""Open Zenoh sessions with a member's credentials, and fail loudly when no authenticated link comes up.

Credentials are a ``zenoh.json5`` from ``roverscan keys``: mutual TLS (``transport/link/tls``) or,
for a password team, user and password (``transport/auth/usrpwd``). A Zenoh peer whose
certificate or password the other side refuses gets no error from ``zenoh.open``: it is
silently isolated. :func:`open_member_session` therefore waits for a first link to a peer or a
router and otherwise raises one line that says which endpoint and which credentials to check.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

import zenoh

from roverscan.errors import RoverscanError
from roverscan.station.keys import CONFIG_FILE
from roverscan.transport.session import zenoh_error_text

_TLS_FILES = (
    "root_ca_certificate",
    "listen_private_key",
    "listen_certificate",
    "connect_private_key",
    "connect_certificate",
)


def load_member_config(
    path: Path, *, listen: list[str] | None = None, connect: list[str] | None = None
) -> dict[str, object]:
    """A member's Zenoh configuration (``zenoh.json5`` or its directory), file paths made absolute.

    ``listen`` / ``connect`` replace the endpoints written in the file when given.
    """
    path = Path(path)
    file = path / CONFIG_FILE if path.is_dir() else path
    try:
        config = json.loads(file.read_text())
    except OSError as exc:
        raise RoverscanError(
            f"{file}: cannot read the Zenoh credentials file: {exc.strerror or exc}"
        ) from None
    except ValueError as exc:
        raise RoverscanError(f"{file}: not a roverscan zenoh.json5: {exc}") from None
    transport = config.get("transport") if isinstance(config, dict) else None
    tls = transport.get("link", {}).get("tls") if isinstance(transport, dict) else None
    usrpwd = transport.get("auth", {}).get("usrpwd") if isinstance(transport, dict) else None
    if not isinstance(tls, dict) and not isinstance(usrpwd, dict):
        raise RoverscanError(
            f"{file}: has no transport/link/tls or transport/auth/usrpwd section; "
            "make it with 'roverscan keys'"
        )
    files = [(tls, key) for key in _TLS_FILES] if isinstance(tls, dict) else []
    if isinstance(usrpwd, dict):
        if not usrpwd.get("user") or not usrpwd.get("password"):
            raise RoverscanError(f"{file}: transport/auth/usrpwd needs a user and a password")
        if "dictionary_file" in usrpwd:
            files.append((usrpwd, "dictionary_file"))
    for section, key in files:
        target = (file.parent / str(section[key])).resolve()
        if not target.is_file():
            raise RoverscanError(f"{file}: {key} file {target} does not exist")
        section[key] = str(target)
    if listen is not None:
        config["listen"]["endpoints"] = listen
    if connect is not None:
        config["connect"]["endpoints"] = connect
    return config


def zenoh_config_of(config: dict[str, object]) -> zenoh.Config:
    """The ``zenoh.Config`` of a configuration dictionary."""
    try:
        return zenoh.Config.from_json5(json.dumps(config))
    except zenoh.ZError as exc:
        raise RoverscanError(f"zenoh refused the configuration: {zenoh_error_text(exc)}") from None


def open_member_session(config: dict[str, object], *, wait_s: float | None = 5.0) -> zenoh.Session:
    """Open a session; if it connects somewhere, wait up to ``wait_s`` for an authenticated link.

    A session that only listens (a rover waiting for its station), or any session when ``wait_s``
    is None (a rover's agent, which must come up and keep retrying), is returned at once.
    """
    connect = list(config.get("connect", {}).get("endpoints", []))  # type: ignore[attr-defined]
    try:
        session = zenoh.open(zenoh_config_of(config))
    except zenoh.ZError as exc:
        raise RoverscanError(f"cannot open the zenoh session: {zenoh_error_text(exc)}") from None
    if not connect or wait_s is None:
        return session
    deadline = time.monotonic() + wait_s
    while time.monotonic() < deadline:
        if list(session.info.peers_zid()) or list(session.info.routers_zid()):
            return session
        time.sleep(0.02)
    session.close()
    raise RoverscanError(
        f"no authenticated link to {', '.join(connect)} within {wait_s:g} s: the rover or router is not "
        "running there, or it refused this station's certificate or password (check that both were "
        "issued by the same 'roverscan keys init' and the rover has this station's latest zenoh.json5)"
    )
