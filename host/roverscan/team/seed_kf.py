"""The seed paper's meeting estimator, as written (section IV-B, eq. 5–10).

A Kalman filter over X = [t_h; θ_h] — the range and bearing of the approaching rover B seen by
rover A's horizontal lidar — with the identity as state transition A and measurement matrix H,
no control input (B = 0), fed with every scan's range and bearing until the rovers stop:

    X_P = A X_{n−1} + B U_n                       (5)
    P_P = A P_{n−1} Aᵀ + Q                        (6)
    X_n = X_P + K Y,  Y = z_n − H X_P,  K = P_P Hᵀ (H P_P Hᵀ + R)⁻¹    (7)
    P_n = (I − K H) P_P                           (8)

The final t_h is decomposed into its x and y components and, with θ_h, moves every point of B's
map into A's (eq. 9): S_G2T = Trans(t_hx, t_hy, 0) · Rot(z, θ_h) · P_G2, and the maps are
accumulated (eq. 10): S_W = S_G1 + S_G2T.

Eq. 9 relates the rovers' frames at the meeting; the paper leaves implicit that the rovers stand
face to face there. We read it in A's and B's base_link at the stop: B stands at
(t_h cos θ_h, t_h sin θ_h) in A's frame and, being face to face, heads back along the line of sight
(θ_h + π); each rover's SLAM pose at the stop then carries that into the map frames. Nothing else
is used — no mutual bearing, no UWB, no approach geometry — which is exactly what our estimator
(``relative_pose``) adds.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from roverscan.cloud.build import Cloud, merge_clouds
from roverscan.errors import RoverscanError
from roverscan.slam.se2 import compose, inverse, wrap_angle
from roverscan.team.observations import FloatArray, PeerSighting


@dataclass
class SeedKalmanFilter:
    """The filter of eq. 5–8 over X = [t_h (m); θ_h (rad)]."""

    x: FloatArray
    p: FloatArray
    q: FloatArray
    r: FloatArray

    @classmethod
    def start(
        cls,
        first: PeerSighting,
        process_sigma: tuple[float, float] = (0.05, math.radians(2.0)),
        measurement_sigma: tuple[float, float] = (0.02, math.radians(1.0)),
    ) -> SeedKalmanFilter:
        """A filter started at the first measurement, with its measurement covariance as P."""
        r = np.diag(np.square(measurement_sigma))
        return cls(
            x=np.array([first.range_m, first.bearing_rad]),
            p=r.copy(),
            q=np.diag(np.square(process_sigma)),
            r=r,
        )

    def step(self, z: FloatArray) -> None:
        """One prediction (eq. 5–6) and one correction (eq. 7–8) with measurement z = [t_h; θ_h]."""
        a = np.eye(2)  # unity state transition
        h = np.eye(2)  # unity measurement Jacobian
        x_p = a @ self.x  # eq. 5 (B·U = 0)
        p_p = a @ self.p @ a.T + self.q  # eq. 6
        y = z - h @ x_p
        y[1] = float(wrap_angle(y[1]))
        k = p_p @ h.T @ np.linalg.inv(h @ p_p @ h.T + self.r)
        self.x = x_p + k @ y  # eq. 7
        self.x[1] = float(wrap_angle(self.x[1]))
        self.p = (np.eye(2) - k @ h) @ p_p  # eq. 8


@dataclass(frozen=True)
class SeedEstimate:
    """The seed's final t_h, θ_h, the stop time, and the map transform of eq. 9 (B's map in A's)."""

    range_m: float
    bearing_rad: float
    stamp: float
    measurements: int
    map_transform: FloatArray


def run_seed_kf(
    sightings: Sequence[PeerSighting], pose_a_at_stop: FloatArray, pose_b_at_stop: FloatArray
) -> SeedEstimate:
    """Filter A's lidar sightings of B (eq. 5–8) and build the transform of eq. 9.

    ``pose_a_at_stop``/``pose_b_at_stop`` are each rover's SLAM pose at the last sighting (the
    stop), which carry eq. 9's base_link-to-base_link relation into the map frames.
    """
    scans = [s for s in sightings if s.source == "lidar"]
    if not scans:
        raise RoverscanError("the seed's filter needs lidar sightings of the approaching rover: none")
    kf = SeedKalmanFilter.start(scans[0])
    for s in scans[1:]:
        kf.step(np.array([s.range_m, s.bearing_rad]))
    t_h, theta_h = float(kf.x[0]), float(kf.x[1])
    t_hx, t_hy = t_h * math.cos(theta_h), t_h * math.sin(theta_h)  # Fig. 16: t_h's XY components
    b_in_a = np.array([t_hx, t_hy, float(wrap_angle(theta_h + math.pi))])  # face to face (eq. 9)
    transform = compose(compose(pose_a_at_stop, b_in_a), inverse(pose_b_at_stop))
    return SeedEstimate(t_h, theta_h, scans[-1].stamp, len(scans), transform)


def transform_cloud(cloud: Cloud, pose: FloatArray) -> Cloud:
    """Every point of ``cloud`` moved by the planar pose (x, y, yaw): eq. 9,
    Trans(x, y, 0) · Rot(z, yaw) · P."""
    c, s = math.cos(float(pose[2])), math.sin(float(pose[2]))
    rotation = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    points = cloud.points @ rotation.T + np.array([pose[0], pose[1], 0.0])
    # The directions towards the lidar turn with the points (the side each surface was seen from).
    view = None if cloud.view is None else cloud.view @ rotation.T
    sigma = None if cloud.range_sigma_m is None else cloud.range_sigma_m.copy()  # ranges do not change
    return Cloud(
        points,
        cloud.source.copy(),
        cloud.sample_counts.copy(),
        cloud.voxel_m,
        cloud.raw_samples,
        view,
        sigma,
        None if cloud.stamps is None else cloud.stamps.copy(),  # moving a point keeps its time
        None if cloud.rover is None else cloud.rover.copy(),
    )


def accumulate_maps(reference: Cloud, moved: Sequence[Cloud]) -> Cloud:
    """S_W = S_G1 + S_G2T (eq. 10), voxel-downsampled again at the reference's voxel size."""
    return merge_clouds([reference, *moved])
