"""avrdude's failures as one line: its error, not its closing "Thank you"."""

from __future__ import annotations

import os
import stat
from pathlib import Path

import pytest

from roverscan.errors import RoverscanError
from roverscan.firmware.build import run_avrdude

FAILED_OPEN = """avrdude OS error: cannot open port /dev/ttyUSB7: No such file or directory
avrdude error: unable to open programmer arduino on port /dev/ttyUSB7

avrdude done.  Thank you.

"""


def test_avrdude_failure_names_its_error(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    fake = tmp_path / "avrdude"
    (tmp_path / "stderr.txt").write_text(FAILED_OPEN)
    fake.write_text(f"#!/bin/sh\ncat {tmp_path / 'stderr.txt'} >&2\nexit 1\n")
    fake.chmod(fake.stat().st_mode | stat.S_IXUSR)
    monkeypatch.setenv("PATH", f"{tmp_path}{os.pathsep}{os.environ['PATH']}")
    with pytest.raises(RoverscanError) as caught:
        run_avrdude(["avrdude", "-p", "atmega328p", "-P", "/dev/ttyUSB7"])
    message = str(caught.value)
    assert message == (
        "avrdude failed on /dev/ttyUSB7: "
        "avrdude OS error: cannot open port /dev/ttyUSB7: No such file or directory"
    )
