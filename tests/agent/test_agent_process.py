"""An agent started by ``roverscan sim`` (``start_agent``) does not outlive the process that started it."""

from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import psutil
import pytest

HARDWARE = Path(__file__).resolve().parents[2] / "hardware"


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="parent-death signal is Linux's")
def test_agent_stops_when_its_parent_is_killed(tmp_path: Path) -> None:
    agent_file = tmp_path / "agent.toml"
    missing = tmp_path / "absent"
    agent_file.write_text(
        textwrap.dedent(
            f"""
            [devices]
            lidar_horizontal = "{missing}-h"
            lidar_vertical = "{missing}-v"
            uno = "{missing}-uno"
            nano = "{missing}-nano"
            camera = "{missing}-video"
            [zenoh]
            mode = "peer"
            """
        )
    )
    parent_code = textwrap.dedent(
        f"""
        import sys, time
        from pathlib import Path
        from roverscan.rover_sim.team import start_agent
        agent = start_agent(Path({str(HARDWARE / "rover.toml")!r}), Path({str(agent_file)!r}),
                            Path({str(tmp_path / "agent.log")!r}))
        print(agent.pid, flush=True)
        time.sleep(120)
        """
    )
    parent = subprocess.Popen([sys.executable, "-c", parent_code], stdout=subprocess.PIPE, text=True)
    assert parent.stdout is not None
    agent = psutil.Process(int(parent.stdout.readline()))
    try:
        time.sleep(1.0)
        assert agent.is_running() and agent.status() != psutil.STATUS_ZOMBIE
        parent.send_signal(signal.SIGKILL)
        parent.wait(timeout=10)
        gone, _ = psutil.wait_procs([agent], timeout=20)
        assert gone, (tmp_path / "agent.log").read_text()
    finally:
        if agent.is_running():
            agent.kill()
