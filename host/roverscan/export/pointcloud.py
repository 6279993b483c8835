"""The survey cloud as binary PLY, LAS 1.4 (laspy) and E57 (pye57), with RGB and classes.

Classification follows ASPRS LAS 1.4 (R15): floor points are class 2 (ground), wall points class 6
(building), ceiling points class 64 (the first user-definable class, as LAS has no ceiling class),
every other point class 1 (unclassified). The same codes are written as a PLY property.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from roverscan.errors import RoverscanError

FloatArray = NDArray[np.float64]

ASPRS_CLASS = {"floor": 2, "wall": 6, "ceiling": 64, "other": 1, "": 1}


def classification_codes(kinds: NDArray[np.str_]) -> NDArray[np.uint8]:
    """ASPRS class of every point from its plane kind ('' for points on no plane)."""
    out = np.ones(len(kinds), dtype=np.uint8)
    for kind, code in ASPRS_CLASS.items():
        out[kinds == kind] = code
    return out


def _check(points: FloatArray, rgb: NDArray[np.uint8], classes: NDArray[np.uint8], path: Path) -> None:
    if not path.parent.is_dir():
        raise RoverscanError(f"cannot write {path}: directory {path.parent} does not exist")
    if points.ndim != 2 or points.shape[1] != 3:
        raise RoverscanError(f"cannot write {path.name}: points have shape {points.shape}, not (N, 3)")
    if rgb.shape != points.shape or len(classes) != len(points):
        raise RoverscanError(
            f"cannot write {path.name}: colours or classes do not match the {len(points)} points"
        )


def write_ply(path: Path, points: FloatArray, rgb: NDArray[np.uint8], classes: NDArray[np.uint8]) -> Path:
    """Binary little-endian PLY: float64 x, y, z; uchar red, green, blue; uchar classification."""
    _check(points, rgb, classes, path)
    record = np.dtype(
        [("x", "<f8"), ("y", "<f8"), ("z", "<f8"), ("r", "u1"), ("g", "u1"), ("b", "u1"), ("c", "u1")]
    )
    data = np.empty(len(points), dtype=record)
    data["x"], data["y"], data["z"] = points[:, 0], points[:, 1], points[:, 2]
    data["r"], data["g"], data["b"] = rgb[:, 0], rgb[:, 1], rgb[:, 2]
    data["c"] = classes
    header = (
        "ply\nformat binary_little_endian 1.0\ncomment roverscan survey cloud, map frame, metres\n"
        f"element vertex {len(points)}\n"
        "property double x\nproperty double y\nproperty double z\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\n"
        "property uchar classification\nend_header\n"
    )
    with path.open("wb") as f:
        f.write(header.encode("ascii"))
        f.write(data.tobytes())
    return path


def write_las(path: Path, points: FloatArray, rgb: NDArray[np.uint8], classes: NDArray[np.uint8]) -> Path:
    """LAS 1.4, point format 7 (x, y, z, RGB, classification), millimetre scale."""
    import laspy

    _check(points, rgb, classes, path)
    header = laspy.LasHeader(point_format=7, version="1.4")
    header.scales = np.array([0.001, 0.001, 0.001])
    header.offsets = np.floor(points.min(axis=0)) if len(points) else np.zeros(3)
    las = laspy.LasData(header)
    las.x, las.y, las.z = points[:, 0], points[:, 1], points[:, 2]
    # LAS colours are 16-bit: 8-bit values scaled to the full range.
    las.red, las.green, las.blue = (rgb[:, i].astype(np.uint16) * 257 for i in range(3))
    las.classification = classes
    las.write(str(path))
    return path


def write_e57(path: Path, points: FloatArray, rgb: NDArray[np.uint8], name: str = "roverscan survey") -> Path:
    """E57 with one scan of cartesian x, y, z and 8-bit colour (ReCap, CloudCompare read it)."""
    import pye57

    _check(points, rgb, np.zeros(len(points), np.uint8), path)
    if path.exists():
        path.unlink()  # pye57 will not overwrite
    try:
        e57 = pye57.E57(str(path), mode="w")
        try:
            e57.write_scan_raw(
                {
                    "cartesianX": np.ascontiguousarray(points[:, 0]),
                    "cartesianY": np.ascontiguousarray(points[:, 1]),
                    "cartesianZ": np.ascontiguousarray(points[:, 2]),
                    "colorRed": np.ascontiguousarray(rgb[:, 0]),
                    "colorGreen": np.ascontiguousarray(rgb[:, 1]),
                    "colorBlue": np.ascontiguousarray(rgb[:, 2]),
                },
                name=name,
            )
        finally:
            e57.close()
    except pye57.libe57.E57Exception as exc:
        # libE57's own exception derives from Exception only: named here with the file it concerns.
        raise RoverscanError(f"{path}: the E57 writer failed ({_e57_reason(str(exc))})") from None
    return path


def _e57_reason(message: str) -> str:
    """libE57's message without its debug dump: the failure and, when it names one, the OS error
    (``open() failed (ErrorOpenFailed) **** Got an e57 exception: ... error='No such file or
    directory' ... CheckedFile.cpp(265) ...`` → ``open() failed (ErrorOpenFailed): No such file or
    directory``)."""
    import re

    reason = " ".join(re.split(r"\s*\*{4}", message)[0].split()) or " ".join(message.split())
    os_error = re.search(r"error='([^']*)'", message)
    return f"{reason}: {os_error.group(1)}" if os_error else reason
