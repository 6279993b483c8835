"""Segmentation and measurement of a synthetic room of 1–5 M points: time and peak memory.

    .venv/bin/python bench/segment_scale.py                 # 1, 2 and 5 M points
    .venv/bin/python bench/segment_scale.py --points 1e6    # one size
    .venv/bin/python bench/segment_scale.py --voxel         # numpy voxel hash against open3d

The room is 36.8 m × 2.5 m × 3.0 m (the corridor's truth) with a window gap and a pillar, 1 cm
normal noise and 1 % outliers, turned by 23° so no wall is axis-aligned. Peak memory is the
process's maximum resident set size (it only grows, so sizes run from small to large).
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse
import resource
import time

import numpy as np

from roverscan.cloud.voxel import voxel_downsample
from roverscan.measure.dimensions import measure_space
from roverscan.segment.planes import segment_planes
from roverscan.segment.synthetic import box_room_cloud

TRUTH = {"length": 36.8, "width": 2.5, "height": 3.0}


def peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def run_segmentation(n_points: int) -> None:
    points = box_room_cloud(
        TRUTH["length"],
        TRUTH["width"],
        TRUTH["height"],
        n_points=n_points,
        noise_m=0.01,
        outlier_fraction=0.01,
        yaw_deg=23.0,
        seed=1,
    )
    started = time.perf_counter()
    segmentation = segment_planes(points)
    segmented = time.perf_counter()
    dims = measure_space(segmentation)
    done = time.perf_counter()
    errors = ", ".join(
        f"{m.name} {1000 * (m.value_m - TRUTH[m.name]):+.1f} mm" for m in dims if m.name in TRUTH
    )
    print(
        f"{n_points / 1e6:4.1f} M points: {len(segmentation.planes):2d} planes, segment "
        f"{segmented - started:6.2f} s, measure {done - segmented:5.3f} s, peak RSS "
        f"{peak_rss_mb():6.0f} MB; {errors}"
    )


def run_voxel_comparison(n_points: int, voxel_m: float = 0.02) -> None:
    import open3d as o3d

    rng = np.random.default_rng(0)
    # Lidar-like density: many samples per voxel on surfaces.
    points = box_room_cloud(n_points=n_points, noise_m=0.005, seed=2)
    labels = (rng.random(len(points)) < 0.5).astype(np.uint8)
    started = time.perf_counter()
    ours, _, _ = voxel_downsample(points, labels, voxel_m)
    numpy_s = time.perf_counter() - started
    started = time.perf_counter()
    count = 0
    for label in (0, 1):
        pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points[labels == label]))
        count += len(pcd.voxel_down_sample(voxel_m).points)
    open3d_s = time.perf_counter() - started
    print(
        f"voxel {voxel_m} m on {n_points / 1e6:.1f} M points: numpy hash {numpy_s:.3f} s "
        f"({len(ours)} points), "
        f"open3d per label {open3d_s:.3f} s ({count} points)"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--points", type=float, action="append", help="cloud size (repeatable)")
    parser.add_argument("--voxel", action="store_true", help="compare voxel downsampling instead")
    args = parser.parse_args()
    sizes = [int(p) for p in (args.points or [1e6, 2e6, 5e6])]
    for n in sizes:
        if args.voxel:
            run_voxel_comparison(n)
        else:
            run_segmentation(n)


if __name__ == "__main__":
    main()
