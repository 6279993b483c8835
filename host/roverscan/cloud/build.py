"""One rover's 3D point cloud from its two lidars and its SLAM trajectory (seed eq. 2–4).

Every valid sample of every horizontal and vertical scan is placed in the map with base_link's
pose at *that sample's own time* (``LaserScan.sample_times``), so a revolution taken while
driving or turning is not smeared. The steps, as in ``roverscan.cloud.transforms``:

1. horizontal samples → S_1, vertical samples → S_2T (eq. 2), both in the horizontal-lidar frame;
2. S_C = S_1 ∪ S_2T (eq. 3) → base_link through the horizontal lidar's mount;
3. base_link → map with the pose at each sample's time (eq. 4);
4. while the rover stands still, each lidar's repeated sweeps combined per beam direction
   (``roverscan.cloud.standstill``);
5. voxel downsampling, averaging the points of each voxel per source lidar.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from enum import IntEnum
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from roverscan.cloud.standstill import StandstillParams, combine_runs, standstill_runs
from roverscan.cloud.transforms import (
    base_to_map,
    horizontal_points,
    lidar_to_base,
    vertical_points_in_horizontal_frame,
)
from roverscan.cloud.voxel import (
    best_measurements,
    voxel_downsample,
    voxel_downsample_with_values,
)
from roverscan.config.rover import LidarSpec, RoverConfig
from roverscan.errors import RoverscanError
from roverscan.progress import ProgressCallback
from roverscan.session.records import LaserScan, RoverStreams

FloatArray = NDArray[np.float64]
PoseAt = Callable[[FloatArray], FloatArray]


class PointSource(IntEnum):
    """Which lidar a point came from."""

    HORIZONTAL = 0
    VERTICAL = 1


# Far samples are dropped where their ray meets better samples in cells of this size
# (``best_measurements``): at 5 cm a door's jamb face shared cells with the wall's far samples
# beside the corner and cut 2–3 cm off each side of the wall (corridor doors +5.5 cm); 2.5 cm
# filters the walls as well (corridor wall RMSE 1.18 cm either way, seed 7, earlier SLAM).
BEST_OF_CELL_M = 0.025
# Samples within this factor of the lidar's near-range σ count as precise (0.5 mm → 2 mm).
PRECISE_SIGMA_FACTOR = 4.0
# A cell's better samples cut a far sample only when its ray is within this angle of theirs: the
# precise face behind a 0.15 m partition, measured from the corridor, is not the room face a far
# sample from the room saw (cut by it, that face's far returns lay +6 cm towards the rover).
BEST_RAY_ANGLE_DEG: float | None = 90.0

# Repeated sweeps while the rover stands still are combined per beam direction (None: not).
STANDSTILL: StandstillParams | None = StandstillParams()

# Colours written to PLY files per source lidar (RGB, 0–1).
SOURCE_COLOURS = np.array([[0.85, 0.25, 0.20], [0.20, 0.45, 0.85]])


@dataclass
class Cloud:
    """A point cloud in the map frame with the source lidar of every point.

    ``sample_counts[i]`` is how many lidar samples were averaged into point i (a standstill's
    repeated sweeps of one beam direction count as all their samples); ``raw_samples`` is
    the number of valid samples before downsampling; ``voxel_m`` is 0 when not downsampled.
    """

    points: FloatArray
    source: NDArray[np.uint8]
    sample_counts: NDArray[np.int64]
    voxel_m: float = 0.0
    raw_samples: int = 0
    # (N, 3) mean unit vector from each point towards the lidar that measured it (the side a
    # surface was seen from), or None when not known.
    view: FloatArray | None = None
    # (N,) the mean datasheet range σ (LidarSpec) of the samples behind each point, or None when
    # not known: 0.5 mm for a surface the lidar measured from near, 1 % of the range beyond; a
    # standstill's sweeps combined per beam direction count at σ / √n (``cloud.standstill``).
    range_sigma_m: FloatArray | None = None
    # (N,) the mean time (s) of the samples behind each point, or None when not known: a
    # trajectory corrected after the cloud was built moves each point by its correction then.
    stamps: FloatArray | None = None
    # (N,) which rover measured each point, an index into the clouds a team's cloud was merged
    # from (``merge_clouds``), or None for one rover's cloud: a point's time is that rover's.
    rover: NDArray[np.uint8] | None = None

    def __post_init__(self) -> None:
        if self.points.ndim != 2 or self.points.shape[1] != 3:
            raise ValueError(f"cloud points must have shape (N, 3), not {self.points.shape}")
        if not (len(self.source) == len(self.sample_counts) == len(self.points)):
            raise ValueError("cloud points, source and sample_counts must have equal lengths")
        if self.view is not None and self.view.shape != self.points.shape:
            # The points were replaced (``dataclasses.replace``) without their view vectors.
            self.view = None
        if self.range_sigma_m is not None and self.range_sigma_m.shape != (len(self.points),):
            self.range_sigma_m = None
        if self.stamps is not None and self.stamps.shape != (len(self.points),):
            self.stamps = None
        if self.rover is not None and self.rover.shape != (len(self.points),):
            self.rover = None

    def __len__(self) -> int:
        return len(self.points)

    @classmethod
    def from_points(cls, points: FloatArray, source: NDArray[np.uint8] | None = None) -> Cloud:
        """A cloud of given points, every one a single sample (vertical lidar unless told)."""
        p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        if source is None:
            src = np.full(len(p), PointSource.VERTICAL, np.uint8)
        else:
            src = np.asarray(source, np.uint8)
        return cls(p, src, np.ones(len(p), np.int64), 0.0, len(p))

    def select(self, mask: NDArray[np.bool_]) -> Cloud:
        """The sub-cloud of the points where ``mask`` is true."""
        return Cloud(
            self.points[mask],
            self.source[mask],
            self.sample_counts[mask],
            self.voxel_m,
            int(self.sample_counts[mask].sum()),
            None if self.view is None else self.view[mask],
            None if self.range_sigma_m is None else self.range_sigma_m[mask],
            None if self.stamps is None else self.stamps[mask],
            None if self.rover is None else self.rover[mask],
        )

    @property
    def bounds(self) -> tuple[FloatArray, FloatArray]:
        """Lowest and highest corner of the axis-aligned box around the points."""
        if len(self.points) == 0:
            return np.zeros(3), np.zeros(3)
        return self.points.min(axis=0), self.points.max(axis=0)

    def size_info(self) -> dict[str, float | int]:
        """Point counts per source and the extent of the cloud, for reports and logs."""
        lo, hi = self.bounds
        return {
            "points": len(self.points),
            "horizontal_points": int(np.count_nonzero(self.source == PointSource.HORIZONTAL)),
            "vertical_points": int(np.count_nonzero(self.source == PointSource.VERTICAL)),
            "raw_samples": self.raw_samples,
            "voxel_m": self.voxel_m,
            "extent_x_m": float(hi[0] - lo[0]),
            "extent_y_m": float(hi[1] - lo[1]),
            "extent_z_m": float(hi[2] - lo[2]),
        }

    def write_ply(self, path: str | Path) -> Path:
        """Write the cloud as a binary PLY (open3d), coloured by source lidar; returns the path."""
        import open3d as o3d

        out = Path(path)
        if not out.parent.is_dir():
            raise RoverscanError(f"cannot write {out}: directory {out.parent} does not exist")
        pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(self.points))
        pcd.colors = o3d.utility.Vector3dVector(SOURCE_COLOURS[np.minimum(self.source, 1)])
        if not o3d.io.write_point_cloud(out, pcd, write_ascii=False, compressed=False):
            raise RoverscanError(f"cannot write point cloud to {out}")
        return out


def _scan_samples(
    scans: Sequence[LaserScan],
    to_lidar_frame: Callable[[FloatArray, FloatArray], FloatArray],
    spec: LidarSpec,
) -> tuple[list[FloatArray], ...]:
    """Each scan's valid samples and the lidar's origin (both in the horizontal lidar's frame),
    their times, their range noise (1 σ), their ranges and their angles."""
    points, origins, times, sigmas, ranges, angles = [], [], [], [], [], []
    for scan in scans:
        ok = scan.valid
        if not ok.any():
            continue
        points.append(to_lidar_frame(scan.ranges[ok], scan.angles[ok]))
        origins.append(to_lidar_frame(np.zeros(int(ok.sum())), scan.angles[ok]))
        times.append(scan.sample_times[ok])
        sigmas.append(spec.range_sigma(scan.ranges[ok]))
        ranges.append(np.asarray(scan.ranges[ok], dtype=np.float64))
        angles.append(np.asarray(scan.angles[ok], dtype=np.float64))
    return points, origins, times, sigmas, ranges, angles


def _scan_index(parts: Sequence[FloatArray]) -> NDArray[np.int64]:
    return np.repeat(np.arange(len(parts), dtype=np.int64), [len(p) for p in parts])


def build_cloud(
    streams: RoverStreams,
    rover: RoverConfig,
    pose_at: PoseAt,
    voxel_m: float = 0.02,
    progress: ProgressCallback | None = None,
    best_of_cell_m: float = BEST_OF_CELL_M,
    standstill: StandstillParams | None = STANDSTILL,
    best_ray_angle_deg: float | None = BEST_RAY_ANGLE_DEG,
) -> Cloud:
    """Build one rover's map-frame cloud from both lidars, each sample placed with its own pose.

    ``pose_at(times (M,)) -> (M, 3)`` gives base_link's map pose (x, y, yaw) at any time, e.g.
    interpolated from the SLAM trajectory; samples whose pose is not finite are dropped.
    Where a surface was seen from near and from far, only its best measurements are kept
    (``best_measurements`` on cells of ``best_of_cell_m``; ≤ 0 keeps every sample), by better
    samples whose rays lie within ``best_ray_angle_deg`` of the sample's (None: any).
    While the rover stands still, each lidar's repeated sweeps are combined per beam direction
    (``roverscan.cloud.standstill``; ``standstill=None`` keeps every sample): one sample per
    direction with its reduced range σ, standing for the samples behind it.
    ``voxel_m`` ≤ 0 keeps every sample. ``progress(label, fraction)`` is told how far the build is.
    """
    label = f"cloud {streams.rover_id}"
    vmount = rover.vertical_lidar.mount

    def vertical(r: FloatArray, a: FloatArray) -> FloatArray:
        return vertical_points_in_horizontal_frame(r, a, vmount)

    h_points, h_origins, h_times, h_sigmas, h_ranges, h_angles = _scan_samples(
        streams.horizontal_scans, horizontal_points, rover.horizontal_lidar.spec
    )  # S_1
    v_points, v_origins, v_times, v_sigmas, v_ranges, v_angles = _scan_samples(
        streams.vertical_scans, vertical, rover.vertical_lidar.spec
    )  # S_2T, eq. 2
    if progress:
        progress(label, 0.25)
    n_h = sum(len(p) for p in h_points)
    n_v = sum(len(p) for p in v_points)
    if n_h + n_v == 0:
        raise RoverscanError(
            f"rover '{streams.rover_id}': no valid lidar samples in {len(streams.horizontal_scans)} "
            f"horizontal and {len(streams.vertical_scans)} vertical scans"
        )
    combined = np.concatenate(h_points + v_points)  # S_C, eq. 3
    times = np.concatenate(h_times + v_times)
    sigmas = np.concatenate(h_sigmas + v_sigmas)
    source = np.concatenate(
        [np.full(n_h, PointSource.HORIZONTAL, np.uint8), np.full(n_v, PointSource.VERTICAL, np.uint8)]
    )
    in_base = lidar_to_base(combined, rover.horizontal_lidar.mount)

    poses = np.asarray(pose_at(times), dtype=np.float64)
    if poses.shape != (len(times), 3):
        raise RoverscanError(
            f"rover '{streams.rover_id}': the trajectory gave poses of shape {poses.shape} "
            f"for {len(times)} sample times, expected ({len(times)}, 3)"
        )
    has_pose = np.isfinite(poses).all(axis=1)
    if not has_pose.any():
        raise RoverscanError(
            f"rover '{streams.rover_id}': the trajectory has no pose for any lidar sample time "
            f"({times.min():.3f}–{times.max():.3f} s)"
        )
    if progress:
        progress(label, 0.5)
    in_map = base_to_map(in_base[has_pose], poses[has_pose])  # S_G, eq. 4
    source = source[has_pose]
    raw_samples = len(in_map)
    origins = lidar_to_base(np.concatenate(h_origins + v_origins), rover.horizontal_lidar.mount)
    origins = base_to_map(origins[has_pose], poses[has_pose])
    sigmas = sigmas[has_pose]
    times = times[has_pose]
    weights = np.ones(len(in_map), np.int64)
    if standstill is not None:
        # Each lidar's standstills are found on its own scans; a run is one lidar's.
        scan_of = np.concatenate([_scan_index(h_points), len(h_points) + _scan_index(v_points)])
        h_runs = standstill_runs(scan_of[:n_h], poses[:n_h], len(h_points), standstill)
        v_runs = standstill_runs(scan_of[n_h:] - len(h_points), poses[n_h:], len(v_points), standstill)
        v_runs = np.where(v_runs >= 0, v_runs + int(h_runs.max(initial=-1)) + 1, -1)
        run = np.concatenate([h_runs, v_runs])[scan_of][has_pose]
        still = run >= 0
        if still.any():
            merged = combine_runs(
                run[still],
                np.concatenate(h_angles + v_angles)[has_pose][still],
                np.concatenate(h_ranges + v_ranges)[has_pose][still],
                in_map[still],
                origins[still],
                times[still],
                sigmas[still],
                min(rover.horizontal_lidar.spec.near_sigma_m, rover.vertical_lidar.spec.near_sigma_m),
                standstill,
                # A far bin's σ no smaller than the datasheet's σ at the near limit (1.5 cm).
                min(
                    spec.far_sigma_fraction * spec.near_limit_m
                    for spec in (rover.horizontal_lidar.spec, rover.vertical_lidar.spec)
                ),
            )
            first_of_run = np.zeros(int(run.max()) + 1, np.int64)
            first_of_run[run[still][::-1]] = np.flatnonzero(still)[::-1]
            move = ~still
            in_map = np.concatenate([in_map[move], merged.points])
            origins = np.concatenate([origins[move], merged.origins])
            times = np.concatenate([times[move], merged.times])
            sigmas = np.concatenate([sigmas[move], merged.sigmas])
            source = np.concatenate([source[move], source[first_of_run[merged.runs]]])
            weights = np.concatenate([weights[move], merged.counts])
    if best_of_cell_m > 0:
        precise = PRECISE_SIGMA_FACTOR * max(
            rover.horizontal_lidar.spec.near_sigma_m, rover.vertical_lidar.spec.near_sigma_m
        )
        best = best_measurements(
            in_map, origins, sigmas, precise, best_of_cell_m, max_ray_angle_deg=best_ray_angle_deg
        )
        in_map, source, origins, sigmas = in_map[best], source[best], origins[best], sigmas[best]
        times, weights = times[best], weights[best]
    towards = origins - in_map
    towards /= np.maximum(np.linalg.norm(towards, axis=1), 1e-9)[:, None]
    if progress:
        progress(label, 0.75)
    if voxel_m > 0:
        # Times relative to the first sample keep their mean's precision.
        t0 = float(times.min())
        pts, src, counts, values = voxel_downsample_with_values(
            in_map, source, voxel_m, np.column_stack([towards, sigmas, times - t0]), weights=weights
        )
        cloud = Cloud(pts, src, counts, voxel_m, raw_samples, values[:, :3], values[:, 3], values[:, 4] + t0)
    else:
        cloud = Cloud(in_map, source, weights, 0.0, raw_samples, towards, sigmas, times)
    if progress:
        progress(label, 1.0)
    return cloud


def merge_clouds(clouds: Sequence[Cloud], voxel_m: float | None = None) -> Cloud:
    """Concatenate clouds already in one map frame, each one downsampled again by itself at
    ``voxel_m`` (no voxel averages points of two clouds), with each point's ``rover``: the
    index of the cloud it came from.

    Every point keeps its time (``stamps``, when every cloud has them) and its rover, so a point's
    time means one rover's pose at that time: what corrects a stretch of one rover's track or pairs
    two returns of one revolution can tell the rovers apart. ``voxel_m`` defaults to the largest
    voxel size of the inputs; 0 keeps every point. One cloud is returned as a one-rover cloud
    (``rover`` None).
    """
    if not clouds:
        raise RoverscanError("no clouds to merge")
    voxel = max(c.voxel_m for c in clouds) if voxel_m is None else voxel_m
    if len(clouds) > np.iinfo(np.uint8).max + 1:
        raise RoverscanError(f"cannot merge {len(clouds)} clouds: at most 256 rovers")
    has_view = all(c.view is not None for c in clouds)
    has_sigma = all(c.range_sigma_m is not None for c in clouds)
    has_stamps = all(c.stamps is not None for c in clouds)
    # Times relative to the earliest keep their means' precision.
    t0 = min((float(c.stamps.min()) for c in clouds if c.stamps is not None and len(c.stamps)), default=0.0)
    parts: list[Cloud] = []
    for cloud in clouds:
        values = [
            v
            for v, wanted in (
                (cloud.view, has_view),
                (None if cloud.range_sigma_m is None else cloud.range_sigma_m[:, None], has_sigma),
                (None if cloud.stamps is None else cloud.stamps[:, None] - t0, has_stamps),
            )
            if wanted and v is not None
        ]
        if voxel <= 0 or len(cloud.points) == 0:
            points, src, counts = cloud.points, cloud.source, cloud.sample_counts
            means = np.hstack(values) if values else np.zeros((len(points), 0))
        elif values:
            points, src, counts, means = voxel_downsample_with_values(
                cloud.points, cloud.source, voxel, np.hstack(values), weights=cloud.sample_counts
            )
        else:
            points, src, counts = voxel_downsample(
                cloud.points, cloud.source, voxel, weights=cloud.sample_counts
            )
            means = np.zeros((len(points), 0))
        k = 3 if has_view else 0
        parts.append(
            Cloud(
                points,
                src,
                counts,
                voxel if voxel > 0 else 0.0,
                cloud.raw_samples,
                means[:, :3] if has_view else None,
                means[:, k] if has_sigma else None,
                means[:, -1] + t0 if has_stamps else None,
            )
        )
    rover = (
        None
        if len(clouds) == 1
        else np.repeat(np.arange(len(parts), dtype=np.uint8), [len(c.points) for c in parts])
    )
    return Cloud(
        np.concatenate([c.points for c in parts]),
        np.concatenate([c.source for c in parts]),
        np.concatenate([c.sample_counts for c in parts]),
        voxel if voxel > 0 else 0.0,
        sum(c.raw_samples for c in clouds),
        np.concatenate([c.view for c in parts if c.view is not None]) if has_view else None,
        np.concatenate([c.range_sigma_m for c in parts if c.range_sigma_m is not None])
        if has_sigma
        else None,
        np.concatenate([c.stamps for c in parts if c.stamps is not None]) if has_stamps else None,
        rover,
    )
