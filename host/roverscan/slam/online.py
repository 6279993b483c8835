"""Online 2D SLAM: the post-processing front end, one scan at a time, with one map that keeps growing.

:class:`OnlineSlam` runs the same steps as :func:`roverscan.slam.run_slam` for each scan as it
arrives — odometry prediction (its length scale calibrated online, ``pipeline.OdometryScale``),
returns into base_link de-skewed to the stamp, Gauss-Newton scan-to-map matching with the odometry
prior (Hector eq. 1–11, ``slam.matcher``), the point-to-line refinement against the last
keyframes' returns (``matcher.refine_point_to_line``), map update after enough motion
(``slam.pipeline.update_map``) — built from the same functions and the same
:class:`~roverscan.slam.config.SlamConfig`, so a live map and a processed map of one drive agree
up to the back end. The back end (keyframes, loop closure, map rebuild) is not run online: the
live map is the front end's, as an operator needs it while driving.

Odometry is handed in as it arrives (``add_scan(scan, odometry)`` with the readings since the
last scan, or :meth:`OnlineSlam.add_odometry`); the odometry pose at a scan's stamp is
interpolated from the recent readings.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable

import numpy as np
from numpy.typing import NDArray

from roverscan.config.rover import Mount
from roverscan.errors import RoverscanError
from roverscan.session.records import LaserScan, Odometry
from roverscan.slam.config import SlamConfig
from roverscan.slam.deskew import mount_pose_array
from roverscan.slam.grid import OccupancyGrid
from roverscan.slam.matcher import LocalPointMap
from roverscan.slam.pipeline import (
    _MIN_POINTS_TO_MATCH,
    deskewed_returns,
    map_update_due,
    match_with_prior,
    new_local_point_map,
    new_map_levels,
    new_odometry_scale,
    odometry_information,
    refine_and_remember,
    refit_motion,
    update_map,
)
from roverscan.slam.se2 import PoseTrack, compose, exp_twist, log_pose, relative

FloatArray = NDArray[np.float64]

# Odometry older than this before the latest scan is dropped (interpolation needs only the recent).
_ODOMETRY_KEPT_S = 5.0


class OnlineSlam:
    """Incremental SLAM of one rover's horizontal lidar; poses of base_link in the map frame.

    The map frame is base_link at the first scan. ``poses``/``stamps`` hold every scan's pose;
    ``grid`` is the current map (finest level) as an :class:`OccupancyGrid`.
    """

    def __init__(self, lidar_mount: Mount, config: SlamConfig | None = None) -> None:
        self.config = config or SlamConfig()
        self._mount = mount_pose_array(lidar_mount.x_m, lidar_mount.y_m, lidar_mount.yaw)
        self._levels = new_map_levels(self.config, (0.0, 0.0))
        self._odometry: deque[Odometry] = deque()
        self._stamps: list[float] = []
        self._poses: list[FloatArray] = []
        self._previous_odometry_pose: FloatArray | None = None
        self._last_update_pose: FloatArray | None = None
        self._grid: OccupancyGrid | None = None
        self._local_map: LocalPointMap | None = None  # made at the first scan, for its scanner's reach
        self._odometry_scale = new_odometry_scale(self.config, None)  # set again at the first scan
        self.map_updates = 0

    # ----------------------------------------------------------------------------- inputs

    def add_odometry(self, odometry: Odometry | Iterable[Odometry]) -> None:
        """Keep odometry readings (any rate, in time order) for the next scans' predictions."""
        readings = [odometry] if isinstance(odometry, Odometry) else list(odometry)
        for reading in readings:
            if self._odometry and reading.stamp <= self._odometry[-1].stamp:
                continue  # a repeat or a late reading: the track must increase in time
            self._odometry.append(reading)

    def _odometry_track(self) -> PoseTrack | None:
        if len(self._odometry) < 2:
            return None
        stamps = np.array([o.stamp for o in self._odometry])
        poses = np.array([(o.x, o.y, o.yaw) for o in self._odometry])
        return PoseTrack(stamps, poses)

    def add_scan(self, scan: LaserScan, odometry: Odometry | Iterable[Odometry] | None = None) -> FloatArray:
        """Match one horizontal scan (later than the last one), update the map; returns its pose (x, y, ψ).

        ``odometry``: readings received since the last call (or None), as for :meth:`add_odometry`.
        """
        if odometry is not None:
            self.add_odometry(odometry)
        if not np.isfinite(scan.stamp):
            raise RoverscanError("online SLAM: a horizontal scan has a non-finite stamp")
        if self._stamps and scan.stamp <= self._stamps[-1]:
            raise RoverscanError(
                f"online SLAM: scan stamp {scan.stamp:.6f} is not later than the last one "
                f"({self._stamps[-1]:.6f})"
            )
        config = self.config
        k = len(self._stamps)
        if k == 0:
            self._local_map = new_local_point_map(config, float(scan.range_max))
            self._odometry_scale = new_odometry_scale(config, self._local_map)
        track = self._odometry_track()
        odometry_pose = track.at(np.array([scan.stamp]))[0] if track is not None else None

        # 1. Prediction: odometry increment, or constant velocity of the last two poses.
        body_twist = np.zeros(3)
        if k >= 2:
            dt = self._stamps[-1] - self._stamps[-2]
            body_twist = log_pose(relative(self._poses[-2], self._poses[-1])) / dt
        prior_information = None
        raw_increment: FloatArray | None = None
        if k == 0:
            predicted = np.zeros(3)
        elif odometry_pose is not None and self._previous_odometry_pose is not None:
            raw_increment = relative(self._previous_odometry_pose, odometry_pose)
            increment = raw_increment.copy()
            increment[:2] *= self._odometry_scale.prediction_scale
            predicted = compose(self._poses[-1], increment)
            if config.use_odometry_prior:
                prior_information = odometry_information(increment, config)
        else:
            predicted = compose(self._poses[-1], exp_twist(body_twist * (scan.stamp - self._stamps[-1])))
        self._previous_odometry_pose = odometry_pose

        # 2. Returns in base_link, de-skewed to the stamp.
        scan_points, points = deskewed_returns(scan, self._mount, config, track, body_twist, k >= 2)

        # 3. Scan-to-map matching with the odometry prior (Hector eq. 4–11).
        pose = predicted
        if k > 0 and len(points) >= _MIN_POINTS_TO_MATCH:
            pose = match_with_prior(
                self._levels, scan, scan_points, points, predicted, prior_information, config
            ).pose
            twist = refit_motion(
                self._poses[-1], pose, scan.stamp - self._stamps[-1], body_twist, scan.time_offsets, config
            )
            if twist is not None and k >= 2:
                # 3a. De-skewed again with the newer motion, matched again on the finest level.
                scan_points, points = deskewed_returns(
                    scan, self._mount, config, track, twist, True, scan_points
                )
                pose = match_with_prior(
                    self._levels[:1], scan, scan_points, points, predicted, prior_information, config, pose
                ).pose
            # 3b. Point-to-line refinement against the last keyframes' returns.
            pose = refine_and_remember(
                self._local_map, scan, scan_points, points, pose, config, raw_increment
            )
        elif k == 0 and len(points):
            # The first scan seeds the local map.
            pose = refine_and_remember(self._local_map, scan, scan_points, points, pose, config)
        if config.odometry_scale_calibration and raw_increment is not None:
            self._odometry_scale.observe(raw_increment, relative(self._poses[-1], pose), points, config)
        self._stamps.append(float(scan.stamp))
        self._poses.append(np.asarray(pose, dtype=np.float64))
        while len(self._odometry) > 2 and self._odometry[1].stamp < scan.stamp - _ODOMETRY_KEPT_S:
            self._odometry.popleft()

        # 4. Map update after enough motion (the map grows as the rover explores).
        if len(points) and map_update_due(self._last_update_pose, pose, self.config):
            update_map(
                self._levels, pose, points, scan_points.beam_order, scan_points.sample_count, self._mount
            )
            self._last_update_pose = np.array(pose, dtype=np.float64)
            self._grid = None
            self.map_updates += 1
        return self._poses[-1].copy()

    # ----------------------------------------------------------------------------- outputs

    @property
    def scans(self) -> int:
        """Scans added so far."""
        return len(self._stamps)

    @property
    def stamps(self) -> FloatArray:
        """Stamp of every scan added (N,)."""
        return np.array(self._stamps, dtype=np.float64)

    @property
    def poses(self) -> FloatArray:
        """Pose of base_link in the map frame at every scan (N, 3)."""
        return np.array(self._poses, dtype=np.float64).reshape(-1, 3)

    @property
    def pose(self) -> FloatArray | None:
        """The latest pose, or None before the first scan."""
        return self._poses[-1].copy() if self._poses else None

    def pose_at(self, times: FloatArray) -> FloatArray:
        """base_link in the map frame at any times (M,) → (M, 3), linear between scan poses."""
        if not self._poses:
            raise RoverscanError("online SLAM: no scan yet, so no pose")
        return PoseTrack(self.stamps, self.poses).at(np.atleast_1d(np.asarray(times, dtype=np.float64)))

    @property
    def grid(self) -> OccupancyGrid:
        """The map so far (finest level), rebuilt only after the map changed."""
        if self._grid is None:
            self._grid = self._levels[0].to_occupancy_grid()
        return self._grid
