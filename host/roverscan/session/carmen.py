"""Reader for CARMEN laser logs (plain or gzipped): ``FLASER``, ``ROBOTLASER1`` and ``ODOM`` lines.

Line formats (CARMEN logger):
- ``FLASER n r_1 … r_n x y θ odom_x odom_y odom_θ ipc_timestamp ipc_hostname logger_timestamp``
  — the beams span 180° whatever n (180, 181, 360, 361): with an odd count the first and last beam
  lie at ±90°, with an even count the beams are centred in n equal sectors of the half circle.
  ``x y θ`` is the laser's pose (the corrected reference in the "-corrected" logs).
- ``ROBOTLASER1 type start_angle fov resolution max_range accuracy remission_mode n r_1 … r_n
  m rem_1 … rem_m laser_x laser_y laser_θ robot_x robot_y robot_θ tv rv forward_safety
  side_safety turn_axis ipc_timestamp ipc_hostname logger_timestamp``.
- ``ODOM x y θ tv rv accel ipc_timestamp ipc_hostname logger_timestamp``.

Other message types are ignored. A line that cannot be read is counted, skipped and reported
once with a warning. Without ``ODOM`` lines the odometry is the odometry pose of the laser lines
(``odom_x odom_y odom_θ`` / ``robot_x robot_y robot_θ``). Times are the ``ipc_timestamp``. The
logs store no per-beam times (a SICK sweep lasts ~13 ms), so ``time_offsets`` are zero.
"""

from __future__ import annotations

import gzip
import logging
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from roverscan.errors import RoverscanError
from roverscan.session.records import LaserScan, Odometry

log = logging.getLogger(__name__)

FloatArray = NDArray[np.float64]

# A reading at the log's largest value, if that value is this far or farther and repeats on at
# least this fraction of the beams, is the scanner's "no return" value rather than a range.
_NO_RETURN_MIN_M = 20.0
_NO_RETURN_MIN_FRACTION = 5e-4


@dataclass
class CarmenLog:
    """What a CARMEN log holds: laser scans, their reference poses, and the odometry stream."""

    scans: list[LaserScan]
    odometry: list[Odometry]
    reference: FloatArray  # (N, 3) pose stored with every scan (x, y, θ)
    bad_lines: int = 0
    stamp_texts: list[str] = field(default_factory=list)  # each scan's timestamp as written in the log
    repaired_ranges: int = 0  # NaN or negative readings, read as no return
    no_return_m: float | None = None
    kinds: dict[str, int] = field(default_factory=dict)
    first_bad: str = ""  # the first unreadable line: its number, kind and what was wrong


def _flaser_angles(n: int) -> FloatArray:
    if n % 2 == 1:
        return np.linspace(-math.pi / 2, math.pi / 2, n, dtype=np.float64)
    step = math.pi / n
    return -math.pi / 2 + step / 2 + step * np.arange(n, dtype=np.float64)


# stamp, beam angles, ranges, stored pose, stamp text, the robot's odometry pose on the same line
RawScan = tuple[float, FloatArray, FloatArray, tuple[float, float, float], str, tuple[float, float, float]]


def _parse_flaser(fields: list[str]) -> RawScan:
    n = int(fields[1])
    if n <= 0 or len(fields) < 2 + n + 9:
        raise ValueError("FLASER line too short")
    ranges = np.array(fields[2 : 2 + n], dtype=np.float64)
    tail = fields[2 + n :]
    pose = (float(tail[0]), float(tail[1]), float(tail[2]))
    odometry = (float(tail[3]), float(tail[4]), float(tail[5]))
    stamp = float(tail[6])
    return stamp, _flaser_angles(n), ranges, pose, tail[6], odometry


def _parse_robotlaser(fields: list[str]) -> RawScan:
    start_angle, fov, resolution = float(fields[2]), float(fields[3]), float(fields[4])
    n = int(fields[8])
    if n <= 0 or len(fields) < 9 + n + 1:
        raise ValueError("ROBOTLASER1 line too short")
    ranges = np.array(fields[9 : 9 + n], dtype=np.float64)
    m = int(fields[9 + n])
    tail = fields[10 + n + m :]
    if len(tail) < 14:
        raise ValueError("ROBOTLASER1 line too short")
    pose = (float(tail[0]), float(tail[1]), float(tail[2]))
    odometry = (float(tail[3]), float(tail[4]), float(tail[5]))
    stamp = float(tail[11])
    step = resolution if resolution > 0 else (fov / max(n - 1, 1))
    angles = start_angle + step * np.arange(n, dtype=np.float64)
    return stamp, angles, ranges, pose, tail[11], odometry


def _parse_odom(fields: list[str]) -> Odometry:
    if len(fields) < 10:
        raise ValueError("ODOM line too short")
    x, y, theta, tv, rv = (float(f) for f in fields[1:6])
    return Odometry(stamp=float(fields[7]), x=x, y=y, yaw=theta, v=tv, w=rv)


def _open_text(path: Path) -> list[str]:
    try:
        if path.suffix == ".gz":
            with gzip.open(path, "rt", encoding="ascii", errors="replace") as f:
                return f.readlines()
        return path.read_text(encoding="ascii", errors="replace").splitlines()
    except FileNotFoundError:
        raise RoverscanError(f"CARMEN log {path} does not exist") from None
    except (OSError, EOFError) as exc:
        raise RoverscanError(f"CARMEN log {path} cannot be read: {exc}") from None


def read_carmen(path: str | Path) -> CarmenLog:
    """Read a CARMEN log (``.log`` or ``.log.gz``) into scans, reference poses and odometry."""
    path = Path(path)
    lines = _open_text(path)
    raw_scans: list[RawScan] = []
    odometry: list[Odometry] = []
    kinds: dict[str, int] = {}
    bad = 0
    first_bad = ""
    for number, line in enumerate(lines, start=1):
        fields = line.split()
        if not fields or fields[0].startswith("#"):
            continue
        kind = fields[0]
        try:
            if kind == "FLASER":
                raw_scans.append(_parse_flaser(fields))
            elif kind == "ROBOTLASER1":
                raw_scans.append(_parse_robotlaser(fields))
            elif kind == "ODOM":
                odometry.append(_parse_odom(fields))
            else:
                continue
        except (ValueError, IndexError) as exc:
            bad += 1
            first_bad = first_bad or f"line {number} ({kind}): {exc}"
            continue
        kinds[kind] = kinds.get(kind, 0) + 1
    if bad:
        log.warning("%s: skipped %d unreadable line(s); first: %s", path, bad, first_bad)
    if not raw_scans:
        raise RoverscanError(f"CARMEN log {path} holds no readable FLASER or ROBOTLASER1 line")

    no_return = _detect_no_return([raw[2] for raw in raw_scans])
    scans = []
    repaired = 0
    for stamp, angles, ranges, *_ in raw_scans:
        ranges = ranges.copy()
        repaired += int(np.count_nonzero(np.isnan(ranges) | (ranges < 0)))
        range_max = float(ranges[np.isfinite(ranges)].max(initial=0.0))
        if no_return is not None:
            ranges[ranges >= no_return - 1e-6] = np.inf
            range_max = no_return - 1e-3
        ranges[~np.isfinite(ranges) | (ranges <= 0)] = np.inf
        scans.append(
            LaserScan(
                stamp=stamp,
                angles=angles,
                ranges=ranges,
                intensities=np.zeros(len(ranges)),
                time_offsets=np.zeros(len(ranges)),
                range_min=0.01,
                range_max=max(range_max, 0.02),
            )
        )
    if not odometry:
        # No ODOM stream: the odometry pose every FLASER / ROBOTLASER1 line carries.
        odometry = [Odometry(stamp=raw[0], x=raw[5][0], y=raw[5][1], yaw=raw[5][2]) for raw in raw_scans]
    reference = np.array([raw[3] for raw in raw_scans], dtype=np.float64)
    texts = [raw[4] for raw in raw_scans]
    return CarmenLog(
        scans,
        odometry,
        reference,
        bad_lines=bad,
        stamp_texts=texts,
        repaired_ranges=repaired,
        no_return_m=no_return,
        kinds=kinds,
        first_bad=first_bad,
    )


def _detect_no_return(all_ranges: list[FloatArray]) -> float | None:
    values = np.concatenate(all_ranges)
    values = values[np.isfinite(values)]
    if len(values) == 0:
        return None
    largest = float(values.max())
    if largest < _NO_RETURN_MIN_M:
        return None
    share = float(np.count_nonzero(values >= largest - 1e-6)) / len(values)
    return largest if share >= _NO_RETURN_MIN_FRACTION else None
