"""`roverscan firmware sim` ends its harness on SIGTERM, and a harness whose parent is gone quits."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

from roverscan.firmware.sim import SimulatedBoard


def _wait_gone(path: Path, timeout_s: float = 10.0) -> bool:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if not path.is_symlink():
            return True
        time.sleep(0.05)
    return False


def test_sigterm_stops_the_harness(built_firmware: None, tmp_path: Path) -> None:
    link = tmp_path / "uno"
    command = [sys.executable, "-m", "roverscan.cli", "firmware", "sim", "drive", "--link", str(link)]
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert process.stdout is not None
        assert "simulated drive board" in process.stdout.readline()
        assert link.is_symlink()
        process.send_signal(signal.SIGTERM)
        out, err = process.communicate(timeout=20)
    finally:
        process.kill()
    assert process.returncode == 0, err
    assert "sim_s" in out  # the harness's summary: it was stopped, not orphaned
    assert _wait_gone(link)


def test_harness_quits_when_its_parent_is_gone(built_firmware: None, tmp_path: Path) -> None:
    board = SimulatedBoard("drive", tmp_path / "uno", speed=1.0, build=False).start()
    try:
        assert board.process.stdin is not None
        board.process.stdin.close()  # what a killed parent leaves: stdin at its end
        board.process.wait(timeout=10)
    finally:
        if board.process.poll() is None:
            board.process.kill()
            board.process.wait(timeout=10)
    assert board.process.returncode == 0
    assert _wait_gone(tmp_path / "uno")
