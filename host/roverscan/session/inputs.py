"""One reader for every input the SLAM accepts, chosen by the file's content, not its name:

- a roverscan session directory (``session.toml``) — one rover's horizontal scans and odometry;
- a bare MCAP file (ours or another robot's ROS 2 recording);
- a ROS 1 bag (``#ROSBAG V2.0``) or a ROS 2 bag directory (``metadata.yaml``);
- a CARMEN log, plain or gzipped (``FLASER`` / ``ROBOTLASER1`` / ``ODOM`` lines).

Whatever the source, the result is a :class:`SlamInput`: scans in time order with the text of
each kept scan's own timestamp (so a trajectory can be stamped exactly as the input was), the
odometry, the lidar's mount on base_link, and counts of what was cleaned: non-finite or negative
ranges become "no return", scans whose stamp is not later than the one before are dropped.
"""

from __future__ import annotations

import gzip
import logging
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from roverscan.config.rover import Mount
from roverscan.errors import RoverscanError
from roverscan.session.bags import read_bare_mcap, read_ros_bag
from roverscan.session.carmen import read_carmen
from roverscan.session.manifest import SESSION_FILE
from roverscan.session.reader import MCAP_MAGIC, SessionReader
from roverscan.session.records import CameraInfo, CompressedImage, LaserScan, Odometry

log = logging.getLogger(__name__)

ROSBAG1_MAGIC = b"#ROSBAG V2.0"
GZIP_MAGIC = b"\x1f\x8b"
CARMEN_KINDS = {"FLASER", "ROBOTLASER1", "ODOM", "PARAM", "RAWLASER1", "TRUEPOS", "SYNC", "NMEAGGA"}


@dataclass
class SlamInput:
    """What the SLAM reads from one input, cleaned, with what was cleaned counted."""

    kind: str  # "session", "mcap", "ros1-bag", "ros2-bag", "carmen"
    path: Path
    scans: list[LaserScan]
    stamp_texts: list[str]  # each kept scan's timestamp as the input gave it
    odometry: list[Odometry]
    lidar_mount: Mount = field(default_factory=Mount)
    reference: NDArray[np.float64] | None = None  # CARMEN's stored poses, one per kept scan
    skipped_out_of_order: int = 0
    repaired_ranges: int = 0
    empty_scans: int = 0
    undecodable: int = 0
    read_warnings: list[str] = field(default_factory=list)  # the reader's (a truncated recording)
    undecodable_first: str = ""  # the first line that could not be read, when the reader names it
    # A session's webcam, for the odometry rescaled on the floor (``slam.floor_odometry``).
    images: list[CompressedImage] = field(default_factory=list)
    camera_info: CameraInfo | None = None
    camera_mount: Mount | None = None

    def warnings(self) -> list[str]:
        """One line per kind of problem cleaned away."""
        lines = list(self.read_warnings)
        if self.skipped_out_of_order:
            lines.append(
                f"{self.path}: skipped {self.skipped_out_of_order} scan(s) not later than the one before"
            )
        if self.repaired_ranges:
            lines.append(
                f"{self.path}: {self.repaired_ranges} NaN, infinite or negative range(s) read as no return"
            )
        if self.empty_scans:
            lines.append(f"{self.path}: {self.empty_scans} scan(s) without a usable return (pose predicted)")
        if self.undecodable:
            first = f"; first: {self.undecodable_first}" if self.undecodable_first else ""
            lines.append(f"{self.path}: {self.undecodable} message(s) or line(s) could not be read{first}")
        return lines


def ns_text(ns: int) -> str:
    """Integer nanoseconds as exact decimal seconds, e.g. 1700000000.123456789."""
    sign = "-" if ns < 0 else ""
    seconds, nanoseconds = divmod(abs(int(ns)), 1_000_000_000)
    return f"{sign}{seconds}.{nanoseconds:09d}"


def detect_kind(path: Path) -> str:
    """The input's kind from its content; a one-line error when it is none of the known kinds."""
    if not path.exists():
        raise RoverscanError(f"input {path} does not exist")
    if path.is_dir():
        if (path / SESSION_FILE).is_file():
            return "session"
        if (path / "metadata.yaml").is_file():
            return "ros2-bag"
        raise RoverscanError(f"{path} is a directory but neither a session ({SESSION_FILE}) nor a ROS 2 bag")
    with open(path, "rb") as f:
        head = f.read(4096)
    if head.startswith(MCAP_MAGIC):
        return "mcap"
    if head.startswith(ROSBAG1_MAGIC):
        return "ros1-bag"
    text = head
    if head.startswith(GZIP_MAGIC):
        try:
            with gzip.open(path, "rb") as g:
                text = g.read(4096)
        except (OSError, EOFError) as exc:
            raise RoverscanError(f"{path}: gzip file cannot be read ({exc})") from None
    lines = text.decode("ascii", errors="replace").splitlines()
    kinds = {line.split()[0] for line in lines if line.strip() and not line.startswith("#")}
    if kinds & CARMEN_KINDS:
        return "carmen"
    raise RoverscanError(
        f"{path} is not a roverscan session, MCAP file, ROS 1/2 bag or CARMEN log (unrecognised content)"
    )


def open_slam_input(path: str | Path, rover: str | None = None, scan_topic: str | None = None) -> SlamInput:
    """Read and clean any supported input (see the module docstring)."""
    path = Path(path)
    kind = detect_kind(path)
    reference = None
    mount = Mount()
    undecodable = repaired = 0
    first_bad = ""
    if kind == "session":
        reader = SessionReader(path, allow_truncated=True)
        ids = reader.rover_ids
        chosen = rover or ids[0]
        if chosen not in ids:
            raise RoverscanError(f"{path}: no rover {chosen!r} in the session (rovers: {', '.join(ids)})")
        streams = reader.streams(chosen)
        mount = reader.rover_config(chosen).horizontal_lidar.mount
        scans, odometry = streams.horizontal_scans, streams.odometry
        texts = [ns_text(round(s.stamp * 1e9)) for s in scans]
    elif kind in ("mcap", "ros1-bag", "ros2-bag"):
        bag = read_bare_mcap(path, scan_topic) if kind == "mcap" else read_ros_bag(path, scan_topic)
        scans, odometry, undecodable = bag.scans, bag.odometry, bag.undecodable
        texts = [ns_text(ns) for ns in bag.scan_stamps_ns]
    else:
        carmen = read_carmen(path)
        scans, odometry, undecodable = carmen.scans, carmen.odometry, carmen.bad_lines
        texts = carmen.stamp_texts
        reference = carmen.reference
        repaired = carmen.repaired_ranges
        first_bad = carmen.first_bad
    result = _cleaned(kind, path, scans, texts, odometry, mount, reference, undecodable)
    result.repaired_ranges += repaired
    result.undecodable_first = first_bad
    if kind == "session":
        result.read_warnings = list(reader.warnings)
        result.images, result.camera_info = streams.images, streams.camera_info
        result.camera_mount = reader.rover_config(chosen).camera.mount
    for line in result.warnings():
        log.warning("%s", line)
    return result


def _cleaned(
    kind: str,
    path: Path,
    scans: list[LaserScan],
    texts: list[str],
    odometry: list[Odometry],
    mount: Mount,
    reference: NDArray[np.float64] | None,
    undecodable: int,
) -> SlamInput:
    kept: list[int] = []
    repaired = empty = out_of_order = 0
    last = -math.inf
    for index, scan in enumerate(scans):
        if not math.isfinite(scan.stamp) or scan.stamp <= last:
            out_of_order += 1
            continue
        bad = ~np.isfinite(scan.ranges) & ~np.isposinf(scan.ranges) | (scan.ranges < 0)
        if bad.any():
            repaired += int(bad.sum())
            scan.ranges = np.where(bad, np.inf, scan.ranges)
        if not scan.valid.any():
            empty += 1
        last = scan.stamp
        kept.append(index)
    if not kept:
        raise RoverscanError(f"{path}: holds no laser scan the SLAM can use")
    odometry = [o for o in odometry if all(math.isfinite(v) for v in (o.stamp, o.x, o.y, o.yaw))]
    return SlamInput(
        kind=kind,
        path=path,
        scans=[scans[i] for i in kept],
        stamp_texts=[texts[i] for i in kept],
        odometry=odometry,
        lidar_mount=mount,
        reference=reference[kept] if reference is not None else None,
        skipped_out_of_order=out_of_order,
        repaired_ranges=repaired,
        empty_scans=empty,
        undecodable=undecodable,
    )
