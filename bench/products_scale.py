"""Segmentation, walls, spaces, measurement and every export for a large synthetic cloud.

The cloud is the synthetic 36.8 × 2.5 × 3 m room of ``roverscan.segment.synthetic`` (a window gap,
a pillar, 1 cm noise, 1 % outliers, 23° yaw). Prints wall seconds per stage, the total wall and
CPU seconds (``time.process_time``, all threads) and the peak resident memory.
Usage: ``nice .venv/bin/python bench/products_scale.py --points 5e6``.
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse
import resource
import tempfile
import time
from pathlib import Path

import numpy as np

from roverscan.export.ifc import write_ifc
from roverscan.export.pointcloud import classification_codes, write_e57, write_las, write_ply
from roverscan.measure.dimensions import measure_space
from roverscan.measure.spaces import measure_spaces, place_openings
from roverscan.report.views import kind_colours, render_interior_view, render_top_view
from roverscan.segment.planes import segment_planes
from roverscan.segment.spaces import find_spaces, occupancy_from_cloud
from roverscan.segment.synthetic import box_room_cloud
from roverscan.segment.walls import grid_free_test, wall_segments


def main() -> None:
    """Run the benchmark once per requested size."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--points", type=float, action="append", default=None)
    args = parser.parse_args()
    for n in args.points or [5e6]:
        run(n)


def run(n: float) -> None:
    """One benchmark run on a cloud of ``n`` points."""
    points = box_room_cloud(36.8, 2.5, 3.0, int(n), 0.01, 0.01, yaw_deg=23.0, seed=1)
    stages: dict[str, float] = {}
    cpu_start = time.process_time()
    t = time.perf_counter()
    seg = segment_planes(points)
    stages["segment"] = time.perf_counter() - t
    t = time.perf_counter()
    dims = measure_space(seg)
    prob, origin = occupancy_from_cloud(points, seg, 0.05)
    walls = wall_segments(points, seg, is_free=grid_free_test(prob, 0.05, origin))
    centre = points[seg.floor.inliers, :2].mean(axis=0) if seg.floor is not None else np.zeros(2)
    spaces = find_spaces(prob, 0.05, origin, centre[None])
    space_dims = measure_spaces(spaces, seg, walls)
    openings = place_openings(walls)
    stages["measure"] = time.perf_counter() - t
    kinds = seg.point_kinds()
    rgb, classes = kind_colours(kinds, points[:, 2]), classification_codes(kinds)
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        for name, write in (
            ("ply", lambda: write_ply(out / "c.ply", points, rgb, classes)),
            ("las", lambda: write_las(out / "c.las", points, rgb, classes)),
            ("e57", lambda: write_e57(out / "c.e57", points, rgb)),
            (
                "ifc",
                lambda: write_ifc(out / "m.ifc", walls, list(space_dims.boxes.values()), 0.0, 3.0, None),
            ),
            (
                "views",
                lambda: (
                    render_interior_view(out / "i.png", points, rgb, 3.0),
                    render_top_view(out / "t.png", points, rgb, 3.0),
                ),
            ),
        ):
            t = time.perf_counter()
            write()
            stages[name] = time.perf_counter() - t
    cpu = time.process_time() - cpu_start
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    timing = ", ".join(f"{k} {v:.1f} s" for k, v in stages.items())
    print(
        f"{int(n):,} points: {timing}; total {sum(stages.values()):.1f} s wall, {cpu:.1f} s CPU; "
        f"peak RSS {peak_mb:.0f} MB"
    )
    print(
        f"  length {dims.value('length')}, width {dims.value('width')}, height {dims.value('height')}; "
        f"walls {len(walls)}, openings {[(o.name, round(o.opening.width_m, 3)) for o in openings]}, "
        f"spaces {[(s.name, round(s.area_m2, 1)) for s in spaces]}"
    )


if __name__ == "__main__":
    main()
