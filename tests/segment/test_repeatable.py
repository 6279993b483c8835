"""The same cloud gives the same planes: in one process, and in another process."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np

from roverscan.segment.planes import segment_planes
from roverscan.segment.synthetic import box_room_cloud

_FINGERPRINT = """
import hashlib, json
import numpy as np
from roverscan.segment.planes import segment_planes
from roverscan.segment.synthetic import box_room_cloud


def fingerprint(seg):
    h = hashlib.sha256()
    for p in seg.planes:
        h.update(p.kind.encode())
        h.update(np.asarray(p.normal, dtype=np.float64).tobytes())
        h.update(np.float64(p.offset_m).tobytes())
        h.update(np.asarray(p.inliers, dtype=np.int64).tobytes())
        h.update(np.asarray(p.extent, dtype=np.float64).tobytes())
    h.update(np.asarray(seg.labels, dtype=np.int64).tobytes())
    return [len(seg.planes), h.hexdigest()]
"""


def fingerprints(runs: int) -> list[list[object]]:
    scope: dict[str, object] = {}
    exec(_FINGERPRINT, scope)  # the same fingerprint as the other process's
    fingerprint = scope["fingerprint"]
    cloud = box_room_cloud(seed=3)
    return [fingerprint(segment_planes(cloud)) for _ in range(runs)]  # type: ignore[operator]


def test_segmenting_one_cloud_again_gives_the_same_planes_in_this_process() -> None:
    runs = fingerprints(4)
    assert runs[0][0] >= 6  # floor, ceiling, four walls at least
    assert all(r == runs[0] for r in runs[1:])


def test_segmenting_one_cloud_in_another_process_gives_the_same_planes() -> None:
    here = fingerprints(1)[0]
    code = _FINGERPRINT + "print(json.dumps(fingerprint(segment_planes(box_room_cloud(seed=3)))))"
    out = subprocess.run([sys.executable, "-c", code], check=True, capture_output=True, text=True)
    assert json.loads(out.stdout.strip().splitlines()[-1]) == here


def test_ransac_with_the_same_generator_gives_the_same_plane_bit_for_bit() -> None:
    from roverscan.segment.planes import SegmentationParams, _ransac_plane

    rng = np.random.default_rng(0)
    points = np.column_stack([rng.uniform(0, 4, 3000), rng.uniform(0, 4, 3000), rng.normal(0, 0.01, 3000)])
    a = _ransac_plane(points, SegmentationParams(), np.random.default_rng(1))
    b = _ransac_plane(points, SegmentationParams(), np.random.default_rng(1))
    assert a[0].tobytes() == b[0].tobytes() and a[1] == b[1]
    assert abs(a[0][2]) > 0.999 and abs(a[1]) < 0.005  # it finds the plane z = 0
