"""RPLidar A1 model: native samples as the device reports them, cast from the moving rover.

Timing. The motor turns at ``scan_rate_hz`` (5.5 Hz typical) with each revolution's period drawn
with ``scan_rate_jitter`` relative spread, and the core samples at ``sample_rate_hz`` (≈2000/s in
the legacy SCAN mode) with a small timing jitter, so the angles of the samples are not integral
degrees and differ from revolution to revolution. Each sample is cast from the lidar's pose at its
own time, so the rover's motion during a revolution is in the data (the processing must deskew).

Measurement. The true range gets Gaussian noise, σ = ``near_sigma_m`` below ``near_limit_m`` and
``far_sigma_fraction`` · range beyond, and is quantised to q2 (0.25 mm). No return (reported as 0):
no surface hit, outside ``range_min_m``–``range_max_m``, incidence beyond ``glancing_limit_deg``, and
random dropouts whose probability rises towards glancing incidence and on dark surfaces
(reflectivity below ``dark_reflectivity``). The quality byte falls with range, incidence and
darkness. Angles are reported clockwise as q6 (1/64°).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from roverscan.config.rover import BodyConfig, LidarSpec
from roverscan.devices.rplidar_samples import (
    QUALITY_MAX,
    NativeScanSamples,
    quantise_angle_q6,
    quantise_distance_q2,
)
from roverscan.frames import planar_directions_to_world, planar_poses_to_world
from roverscan.sim.geometry import Cylinders, WorldGeometry
from roverscan.sim.motion import Trajectory

FloatArray = NDArray[np.float64]
ObstacleSource = Callable[[FloatArray], Cylinders]

_CHASSIS_REFLECTIVITY = 0.35


@dataclass(frozen=True)
class LidarBehaviour:
    """Details of the A1's behaviour beyond its datasheet (``LidarSpec``)."""

    sample_time_jitter: float = 0.03  # 1-sigma of a sample's time, in sample periods
    random_dropout: float = 0.002  # returns lost for no visible reason
    glancing_onset_deg: float = 20.0  # dropouts start this far before the glancing limit
    dark_dropout: float = 0.85  # probability a return from a surface darker than the threshold is lost
    quality_range_m: float = 8.0  # quality halves over roughly this range


def revolution_boundaries(
    spec: LidarSpec, t_start: float, t_end: float, rng: np.random.Generator
) -> FloatArray:
    """Times the motor passes the device's 0° direction, covering [t_start, t_end] with margin."""
    mean_period = 1.0 / spec.scan_rate_hz
    count = math.ceil((t_end - t_start) / mean_period * 1.1) + 4
    rates = spec.scan_rate_hz * (1.0 + spec.scan_rate_jitter * rng.standard_normal(count))
    periods = 1.0 / np.clip(rates, 0.5 * spec.scan_rate_hz, 1.5 * spec.scan_rate_hz)
    first = t_start - float(rng.uniform(0.0, periods[0]))  # the motor is already turning
    boundaries = first + np.concatenate([[0.0], np.cumsum(periods)])
    while boundaries[-1] < t_end:
        boundaries = np.concatenate([boundaries, boundaries[-1:] + mean_period])
    return boundaries


def sample_schedule(
    spec: LidarSpec, behaviour: LidarBehaviour, t_start: float, t_end: float, rng: np.random.Generator
) -> tuple[FloatArray, FloatArray, NDArray[np.bool_]]:
    """Sample times, their true clockwise angles (degrees) and start-of-revolution flags."""
    boundaries = revolution_boundaries(spec, t_start, t_end, rng)
    period = 1.0 / spec.sample_rate_hz
    count = int((t_end - t_start) / period)
    times = t_start + period * (np.arange(count) + behaviour.sample_time_jitter * rng.standard_normal(count))
    times = np.sort(np.clip(times, t_start, t_end))
    revolution = np.searchsorted(boundaries, times, side="right") - 1
    begin, end = boundaries[revolution], boundaries[revolution + 1]
    angle_deg = 360.0 * (times - begin) / (end - begin)
    start_flag = np.zeros(count, dtype=bool)
    start_flag[1:] = revolution[1:] != revolution[:-1]
    return times, angle_deg, start_flag


def chassis_entry_range(origin: FloatArray, directions: FloatArray, body: BodyConfig) -> FloatArray:
    """Range along each ray (base_link frame) at which it enters the rover's chassis box, else inf.

    The chassis is the box ``length × width`` centred on base_link, from the floor to
    ``chassis_height_m`` (slab method; rays starting inside it are not blocked).
    """
    lo = np.array([-body.length_m / 2.0, -body.width_m / 2.0, 0.0])
    hi = np.array([body.length_m / 2.0, body.width_m / 2.0, body.chassis_height_m])
    if np.all((origin > lo) & (origin < hi)):
        return np.full(directions.shape[0], np.inf)
    with np.errstate(divide="ignore", invalid="ignore"):
        t_lo = (lo - origin) / directions
        t_hi = (hi - origin) / directions
    t_near = np.nanmax(np.minimum(t_lo, t_hi), axis=1)
    t_far = np.nanmin(np.maximum(t_lo, t_hi), axis=1)
    enters = (t_near <= t_far) & (t_near > 0.0)
    return np.where(enters, t_near, np.inf)


def simulate_lidar(
    geometry: WorldGeometry,
    spec: LidarSpec,
    sensor_transform: FloatArray,
    trajectory: Trajectory,
    t_start: float,
    t_end: float,
    rng: np.random.Generator,
    obstacles: ObstacleSource | None = None,
    behaviour: LidarBehaviour | None = None,
    own_body: BodyConfig | None = None,
) -> NativeScanSamples:
    """Native samples of one lidar mounted at ``sensor_transform`` (T_base_sensor) on a moving rover.

    Times are seconds on the simulation clock (the trajectory's); ``obstacles`` gives the moving
    cylinders (other rovers) at a set of sample times; ``own_body`` is the rover's chassis, which
    blocks the rays that point at it (the vertical lidar's downward ones).
    """
    beh = behaviour or LidarBehaviour()
    times, angle_deg, start_flag = sample_schedule(spec, beh, t_start, t_end, rng)
    poses = trajectory.pose_at(times)
    return measure_samples(
        geometry, spec, sensor_transform, times, angle_deg, start_flag, poses, rng, obstacles, beh, own_body
    )


def measure_samples(
    geometry: WorldGeometry,
    spec: LidarSpec,
    sensor_transform: FloatArray,
    times: FloatArray,
    angle_deg: FloatArray,
    start_flag: NDArray[np.bool_],
    poses: FloatArray,
    rng: np.random.Generator,
    obstacles: ObstacleSource | None = None,
    behaviour: LidarBehaviour | None = None,
    own_body: BodyConfig | None = None,
) -> NativeScanSamples:
    """The model's measurement of a given schedule: samples at ``times`` (seconds), true clockwise
    angles ``angle_deg``, start-of-revolution flags, cast from the rover's world ``poses`` (N, 3: x, y,
    yaw of base_link at each time). Used by ``simulate_lidar`` and by the live lidar feed.
    """
    beh = behaviour or LidarBehaviour()
    n = times.size
    ccw = -np.radians(angle_deg)
    local_dirs = np.stack([np.cos(ccw), np.sin(ccw), np.zeros(n)], axis=-1)
    origins = planar_poses_to_world(poses, sensor_transform, np.zeros((n, 3)))
    directions = planar_directions_to_world(poses, sensor_transform, local_dirs)
    circles = obstacles(times) if obstacles is not None else None
    hits = geometry.cast(origins, directions, circles, max_range=spec.range_max_m + 1.0)
    true_range, cos_incidence, reflectivity = hits.range, hits.cos_incidence, hits.reflectivity
    if own_body is not None:
        local_in_base = local_dirs @ sensor_transform[:3, :3].T
        chassis = chassis_entry_range(sensor_transform[:3, 3], local_in_base, own_body)
        blocked = chassis < true_range
        true_range = np.where(blocked, chassis, true_range)
        cos_incidence = np.where(blocked, 1.0, cos_incidence)
        reflectivity = np.where(blocked, _CHASSIS_REFLECTIVITY, reflectivity)

    hit = np.isfinite(true_range)
    safe_range = np.where(hit, true_range, 0.0)
    measured = safe_range + spec.range_sigma(safe_range) * rng.standard_normal(n)

    incidence_deg = np.degrees(np.arccos(np.clip(cos_incidence, 0.0, 1.0)))
    onset = spec.glancing_limit_deg - beh.glancing_onset_deg
    glancing = np.clip((incidence_deg - onset) / beh.glancing_onset_deg, 0.0, 1.0) ** 2
    dark = np.where(reflectivity < spec.dark_reflectivity, beh.dark_dropout, 0.0)
    keep_probability = (1.0 - beh.random_dropout) * (1.0 - glancing) * (1.0 - dark)
    kept = rng.random(n) < keep_probability
    returned = (
        hit
        & kept
        & (incidence_deg < spec.glancing_limit_deg)
        & (measured >= spec.range_min_m)
        & (measured <= spec.range_max_m)
    )
    distance_q2 = quantise_distance_q2(np.where(returned, measured, 0.0))
    returned &= distance_q2 > 0

    strength = (
        np.clip(reflectivity, 0.0, 1.0)
        * np.sqrt(np.clip(cos_incidence, 0.0, 1.0))
        / (1.0 + safe_range / beh.quality_range_m)
    )
    quality = np.where(returned, np.clip(np.rint(QUALITY_MAX * strength), 1, QUALITY_MAX), 0).astype(np.uint8)
    return NativeScanSamples(
        time=times,
        angle_q6=quantise_angle_q6(angle_deg),
        distance_q2=np.where(returned, distance_q2, 0).astype(np.uint16),
        quality=quality,
        start_flag=start_flag,
    )
