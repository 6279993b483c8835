"""Build the sketches with ``make -C firmware`` and flash them with avrdude."""

from __future__ import annotations

import shutil
import subprocess
from dataclasses import dataclass
from pathlib import Path

from roverscan.errors import RoverscanError

FIRMWARE_DIR = Path(__file__).resolve().parents[3] / "firmware"
BUILD_DIR = FIRMWARE_DIR / "build"
SIMULATOR = BUILD_DIR / "roversim"

SKETCH_FOR_TARGET = {"drive": "drive_uno", "uwb": "uwb_nano"}
"""Command-line target name -> sketch directory."""

BOARD_KIND_FOR_TARGET = {"drive": 1, "uwb": 2}
"""Target -> ROVERLINK_BOARD value the sketch reports in its heartbeat."""


@dataclass(frozen=True)
class Bootloader:
    """How avrdude talks to a board's bootloader."""

    programmer: str
    baud: int


BOOTLOADERS = {
    "uno": Bootloader("arduino", 115200),  # Optiboot
    "nano": Bootloader("arduino", 115200),  # Nano with the Optiboot bootloader (since 2018)
    "nano-old-bootloader": Bootloader("arduino", 57600),  # ATmegaBOOT of older Nanos and clones
}
DEFAULT_BOARD_FOR_TARGET = {"drive": "uno", "uwb": "nano"}


def sketch_for(target: str) -> str:
    """The sketch directory name for a target ("drive" or "uwb"), or a one-line error."""
    if target not in SKETCH_FOR_TARGET:
        known = ", ".join(SKETCH_FOR_TARGET)
        raise RoverscanError(f"unknown firmware target {target!r}: expected one of {known}")
    return SKETCH_FOR_TARGET[target]


def _make(*targets: str) -> str:
    if shutil.which("make") is None or shutil.which("avr-gcc") is None:
        raise RoverscanError(
            "the AVR toolchain is missing: run `make system` (gcc-avr, avr-libc, arduino-core-avr)"
        )
    result = subprocess.run(
        ["make", "-s", "-C", str(FIRMWARE_DIR), *targets], capture_output=True, text=True, check=False
    )
    if result.returncode != 0:
        lines = (result.stderr or result.stdout).strip().splitlines()
        errors = [line for line in lines if "error" in line.lower()] or lines[-1:] or ["no output"]
        raise RoverscanError(f"building {' '.join(targets)} in {FIRMWARE_DIR} failed: {errors[0]}")
    return result.stdout


def build_sketch(target: str) -> Path:
    """Builds one sketch and returns its ELF path (``firmware/build/<sketch>.elf``)."""
    sketch = sketch_for(target)
    if not (FIRMWARE_DIR / sketch).is_dir():
        raise RoverscanError(f"sketch {sketch} is not in {FIRMWARE_DIR}")
    _make(f"build/{sketch}.hex")
    return BUILD_DIR / f"{sketch}.elf"


def build_all() -> str:
    """Builds every sketch; returns make's size report."""
    return _make("all")


def build_simulator() -> Path:
    """Builds the simavr harness ``firmware/build/roversim``."""
    _make("sim")
    return SIMULATOR


def avrdude_command(target: str, port: str, board: str | None = None) -> list[str]:
    """The avrdude command that uploads the target's hex file through the board's bootloader."""
    sketch_for(target)
    board_name = board or DEFAULT_BOARD_FOR_TARGET[target]
    if board_name not in BOOTLOADERS:
        raise RoverscanError(f"unknown board {board_name!r}: expected one of {', '.join(BOOTLOADERS)}")
    loader = BOOTLOADERS[board_name]
    hex_path = BUILD_DIR / f"{sketch_for(target)}.hex"
    return [
        "avrdude",
        "-p",
        "atmega328p",
        "-c",
        loader.programmer,
        "-P",
        port,
        "-b",
        str(loader.baud),
        "-D",
        "-U",
        f"flash:w:{hex_path}:i",
    ]


def run_avrdude(command: list[str]) -> None:
    """Runs avrdude; a failure becomes a one-line error with avrdude's last message."""
    if shutil.which(command[0]) is None:
        raise RoverscanError("avrdude is not installed: run `make system`")
    result = subprocess.run(command, capture_output=True, text=True, check=False)
    if result.returncode != 0:
        lines = [line.strip() for line in (result.stderr or result.stdout).splitlines() if line.strip()]
        # avrdude ends with "avrdude done.  Thank you." even on failure: name its first error.
        errors = [line for line in lines if "error" in line.lower()]
        reason = (errors or lines or ["no output"])[0]
        raise RoverscanError(f"avrdude failed on {command[command.index('-P') + 1]}: {reason}")
