"""``python -m roverscan.agent --config rover.toml [--agent agent.toml] [--check]``: the agent alone.

The same command as ``roverscan agent``, without importing the rest of the command line (SLAM,
numba, processing): the agent process then holds about 124 MB at full rates instead of 285 MB
(docs/agent.md).
The systemd unit and ``roverscan sim`` start the agent this way.
"""

from __future__ import annotations

import sys

import typer

from roverscan.agent.cli import agent
from roverscan.errors import RoverscanError


def main() -> None:
    """Runs the agent command; a user error is one line on stderr and exit code 2."""
    try:
        typer.run(agent)
    except RoverscanError as exc:
        typer.echo(f"error: {exc}", err=True)
        sys.exit(2)


if __name__ == "__main__":
    main()
