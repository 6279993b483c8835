"""Refining a map-to-map transform on the overlapping 3D clouds (seed 001's ICP schedule).

Point-to-plane ICP (open3d) of rover B's cloud onto rover A's, starting from the meeting estimate,
with a shrinking maximum correspondence distance: 15 iterations at 15 cm, then 5 cm (Kurt3D, seed
001). Both clouds stand on the same floor, so after each stage the motion is projected back onto
SE(2) (yaw and the planar translation; roll, pitch and height are dropped). The clouds are thinned
to ``voxel_m`` and cut to the region both rovers mapped before matching, so the cost stays small
and walls that only one rover saw cannot pull the fit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from roverscan.cloud.build import Cloud
from roverscan.team.observations import FloatArray

# (maximum correspondence distance (m), iterations) per stage: seed 001's 15 cm × 15, then 5 cm.
ICP_SCHEDULE: tuple[tuple[float, int], ...] = ((0.15, 15), (0.05, 15))


@dataclass(frozen=True)
class IcpResult:
    """The refined planar pose, the share of B's points with a partner within the last distance
    (fitness), their RMS point-to-point distance, and how many points took part."""

    pose: FloatArray
    fitness: float
    inlier_rmse_m: float
    points_a: int
    points_b: int
    # False when a stage paired fewer than the fitness check needs (``fitness`` is then that share,
    # at that stage's correspondence distance) and the tighter stages were not run.
    ran: bool = True


def planar_matrix(pose: FloatArray) -> FloatArray:
    """The 4×4 homogeneous transform of a planar pose (x, y, yaw)."""
    c, s = math.cos(float(pose[2])), math.sin(float(pose[2]))
    m = np.eye(4)
    m[:2, :2] = [[c, -s], [s, c]]
    m[:2, 3] = pose[:2]
    return m


def planar_pose(matrix: FloatArray) -> FloatArray:
    """The planar pose closest to a 4×4 transform (its yaw and x, y translation)."""
    return np.array([matrix[0, 3], matrix[1, 3], math.atan2(matrix[1, 0], matrix[0, 0])])


def _placed(points: FloatArray, pose: FloatArray) -> FloatArray:
    """``points`` moved by the planar ``pose``."""
    m = planar_matrix(pose)
    return points @ m[:3, :3].T + m[:3, 3]


# Up to this many cells of the two clouds' box, ``overlap_mask`` marks them in a dense table.
OVERLAP_TABLE_CELLS = 4_000_000


def overlap_mask(points: FloatArray, other: FloatArray, cell_m: float = 0.5) -> NDArray[np.bool_]:
    """Which of ``points`` lie in a 3D cell of ``cell_m`` (or one of its 26 neighbours) that also
    holds points of ``other``: the region both clouds cover."""
    if len(points) == 0 or len(other) == 0:
        return np.zeros(len(points), dtype=bool)
    lo = np.minimum(points.min(axis=0), other.min(axis=0)) - 2 * cell_m
    dims = np.ceil((np.maximum(points.max(axis=0), other.max(axis=0)) + 2 * cell_m - lo) / cell_m).astype(
        np.int64
    )

    other_cells = np.floor((other - lo) / cell_m).astype(np.int64)
    point_cells = np.floor((points - lo) / cell_m).astype(np.int64)
    if int(np.prod(dims)) <= OVERLAP_TABLE_CELLS:
        # A dense table of the cells: the occupied ones marked, grown by one cell along each axis
        # in turn (the 26 neighbours), then looked up per point.
        grown = np.zeros(tuple(int(d) for d in dims), dtype=bool)
        grown[other_cells[:, 0], other_cells[:, 1], other_cells[:, 2]] = True
        for axis in range(3):
            ahead = [slice(None)] * 3
            behind = [slice(None)] * 3
            ahead[axis], behind[axis] = slice(1, None), slice(None, -1)
            shifted = grown.copy()
            shifted[tuple(ahead)] |= grown[tuple(behind)]
            shifted[tuple(behind)] |= grown[tuple(ahead)]
            grown = shifted
        return grown[point_cells[:, 0], point_cells[:, 1], point_cells[:, 2]]

    def keys(cells: NDArray[np.int64]) -> NDArray[np.int64]:
        return (cells[:, 0] * dims[1] + cells[:, 1]) * dims[2] + cells[:, 2]

    # The occupied cells first (far fewer than the points), then their neighbourhoods.
    cells = np.unique(other_cells, axis=0)
    grown_keys = np.unique(
        np.concatenate(
            [
                keys(cells + np.array([dx, dy, dz]))
                for dx in (-1, 0, 1)
                for dy in (-1, 0, 1)
                for dz in (-1, 0, 1)
            ]
        )
    )
    return np.isin(keys(point_cells), grown_keys)


def refine_transform_icp(
    cloud_a: Cloud,
    cloud_b: Cloud,
    start: FloatArray,
    voxel_m: float = 0.05,
    centre: FloatArray | None = None,
    radius_m: float = math.inf,
    min_fitness: float = 0.0,
) -> IcpResult:
    """Point-to-plane ICP of ``cloud_b`` (in B's map) onto ``cloud_a`` (in A's map) from ``start``,
    the pose of B's map in A's; returns the refined pose (module docstring). With ``centre`` (x, y
    in A's map), only the points within ``radius_m`` of it take part: the region around the
    meeting, where the transform is judged and where the two rovers' own drift is smallest.

    The fit is not run (``IcpResult.ran`` False, ``fitness`` the share found) when at the start
    fewer than ``min_fitness`` of B's points have a partner within the first stage's distance, and
    a tighter stage is not run when the stage before it ended with fewer than that paired: a
    tighter distance pairs fewer, and the result is refused below ``min_fitness`` anyway."""
    import open3d as o3d

    reg = o3d.pipelines.registration

    def thinned(points: FloatArray) -> o3d.geometry.PointCloud:
        pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
        return pcd.voxel_down_sample(voxel_m)

    a_near, b_near = cloud_a.points, cloud_b.points
    inverse_start = np.linalg.inv(planar_matrix(start))
    if centre is not None and math.isfinite(radius_m):
        a_near = a_near[np.hypot(*(a_near[:, :2] - centre[:2]).T) <= radius_m]
        centre_in_b = (inverse_start @ np.array([centre[0], centre[1], 0.0, 1.0]))[:2]
        b_near = b_near[np.hypot(*(b_near[:, :2] - centre_in_b).T) <= radius_m]
    b_near = _placed(b_near, start)
    a_full = np.asarray(thinned(a_near).points)
    moved = np.asarray(thinned(b_near).points)
    b_full = moved @ inverse_start[:3, :3].T + inverse_start[:3, 3]
    a_pts = a_full[overlap_mask(a_full, moved)]
    b_pts = b_full[overlap_mask(moved, a_full)]
    if len(a_pts) < 100 or len(b_pts) < 100:
        return IcpResult(np.asarray(start, dtype=float).copy(), 0.0, math.inf, len(a_pts), len(b_pts))
    target = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(a_pts))
    source = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(b_pts))
    pose = np.asarray(start, dtype=float).copy()
    if min_fitness > 0.0:
        paired = reg.evaluate_registration(source, target, ICP_SCHEDULE[0][0], planar_matrix(pose))
        if paired.fitness < min_fitness:
            return IcpResult(pose, float(paired.fitness), math.inf, len(a_pts), len(b_pts), ran=False)
    target.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=3.0 * voxel_m, max_nn=20))
    result = None
    for distance, iterations in ICP_SCHEDULE:
        result = reg.registration_icp(
            source,
            target,
            distance,
            planar_matrix(pose),
            reg.TransformationEstimationPointToPlane(),
            reg.ICPConvergenceCriteria(max_iteration=iterations),
        )
        pose = planar_pose(np.asarray(result.transformation))
        if result.fitness < min_fitness:
            return IcpResult(pose, float(result.fitness), math.inf, len(a_pts), len(b_pts), ran=False)
    assert result is not None
    final = reg.evaluate_registration(source, target, ICP_SCHEDULE[-1][0], planar_matrix(pose))
    return IcpResult(pose, float(final.fitness), float(final.inlier_rmse), len(a_pts), len(b_pts))
