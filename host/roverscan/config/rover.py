"""Rover hardware as data: geometry, drive train and sensor mounting.

Frames follow ROS REP 103: ``base_link`` has x forward, y left, z up, its origin on the floor
midway between the four wheels. Angles are given in degrees in the files (``*_deg``) and read in
radians through properties. The vertical lidar is mounted relative to the horizontal one with the
seed paper's eq. 2: S_2T = Trans(x2, y2, z2) · Rot(z, θz) · Rot(y, θy) · P_2.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray
from pydantic import BaseModel, ConfigDict, Field, model_validator

Positive = Annotated[float, Field(gt=0)]
NonNegative = Annotated[float, Field(ge=0)]
Fraction = Annotated[float, Field(ge=0, le=1)]


class Strict(BaseModel):
    """Base for every configuration model: unknown keys are errors, not silently ignored."""

    model_config = ConfigDict(extra="forbid", frozen=True)


class Mount(Strict):
    """A sensor's pose on the rover, relative to ``base_link`` (metres, degrees)."""

    x_m: float = 0.0
    y_m: float = 0.0
    z_m: float = 0.0
    roll_deg: float = 0.0
    pitch_deg: float = 0.0
    yaw_deg: float = 0.0

    @property
    def yaw(self) -> float:
        return math.radians(self.yaw_deg)

    @property
    def pitch(self) -> float:
        return math.radians(self.pitch_deg)

    @property
    def roll(self) -> float:
        return math.radians(self.roll_deg)


class VerticalMount(Strict):
    """The vertical lidar relative to the horizontal lidar's frame: the seed's eq. 2 parameters."""

    x2_m: float = 0.0
    y2_m: float = 0.0
    z2_m: float = 0.0
    theta_y_deg: float = 90.0
    theta_z_deg: float = 0.0

    @property
    def theta_y(self) -> float:
        return math.radians(self.theta_y_deg)

    @property
    def theta_z(self) -> float:
        return math.radians(self.theta_z_deg)


class LidarSpec(Strict):
    """What an RPLidar A1M8 does, from its datasheet; the simulator reproduces it."""

    model: str = "RPLidar A1M8"
    range_min_m: Positive = 0.15
    range_max_m: Positive = 12.0
    scan_rate_hz: Annotated[float, Field(ge=1, le=10)] = 5.5
    # Variation of the motor speed between revolutions (fraction of the rate, 1 sigma).
    scan_rate_jitter: Fraction = 0.01
    sample_rate_hz: Positive = 2000.0
    # Distance noise: sub-millimetre below near_limit_m, about 1 % of range beyond.
    near_sigma_m: NonNegative = 0.0005
    near_limit_m: Positive = 1.5
    far_sigma_fraction: NonNegative = 0.01
    # Returns are lost at glancing incidence and on dark surfaces.
    glancing_limit_deg: Annotated[float, Field(gt=0, le=90)] = 80.0
    dark_reflectivity: Fraction = 0.08
    baud: int = 115200

    def range_sigma(self, ranges: ArrayLike) -> NDArray[np.float64]:
        """Distance noise (1 σ, metres) at each range, from the datasheet: ``near_sigma_m`` below
        ``near_limit_m``, ``far_sigma_fraction`` of the range beyond."""
        r = np.asarray(ranges, dtype=np.float64)
        return np.where(r < self.near_limit_m, self.near_sigma_m, self.far_sigma_fraction * r)

    @model_validator(mode="after")
    def _range_order(self) -> LidarSpec:
        if self.range_min_m >= self.range_max_m:
            raise ValueError("range_min_m must be below range_max_m")
        return self


class LidarConfig(Strict):
    """One RPLidar: its spec and the serial port it appears on."""

    spec: LidarSpec = LidarSpec()
    port: str = ""


class HorizontalLidarConfig(LidarConfig):
    port: str = "/dev/roverscan-lidar-h"
    mount: Mount = Mount(x_m=0.02, z_m=0.245)


class VerticalLidarConfig(LidarConfig):
    port: str = "/dev/roverscan-lidar-v"
    mount: VerticalMount = VerticalMount(x2_m=-0.05, z2_m=-0.045)


class DriveConfig(Strict):
    """Four driven wheels as two sides (skid steer); encoders on the front wheels."""

    track_m: Positive = 0.14  # left-right wheel distance
    wheelbase_m: Positive = 0.135  # front-back wheel distance
    wheel_diameter_m: Positive = 0.0625
    wheel_width_m: Positive = 0.025
    encoder_counts_per_rev: Annotated[int, Field(gt=0)] = 40
    encoder_wheels: Literal["front"] = "front"
    # Skid steering turns about a wider virtual track than the geometric one (slip of the
    # wheels across the floor); odometry uses this calibrated factor.
    skid_track_factor: Annotated[float, Field(ge=1.0, le=4.0)] = 1.6
    max_speed_mps: Annotated[float, Field(gt=0, le=1.0)] = 0.3
    max_turn_rate_dps: Positive = 60.0

    @property
    def wheel_circumference_m(self) -> float:
        return math.pi * self.wheel_diameter_m

    @property
    def metres_per_tick(self) -> float:
        return self.wheel_circumference_m / self.encoder_counts_per_rev

    @property
    def effective_track_m(self) -> float:
        return self.track_m * self.skid_track_factor


class BodyConfig(Strict):
    """The rover's outline: a box for the chassis and the scanner platform above it."""

    length_m: Positive = 0.20
    width_m: Positive = 0.17
    chassis_height_m: Positive = 0.10
    platform_height_m: Positive = 0.125
    # What another rover's horizontal lidar sees of this rover: a round cross-section (the
    # scanners on the platform), centred on base_link.
    scan_cross_section_diameter_m: Positive = 0.10


class CameraConfig(Strict):
    """A USB webcam: pinhole intrinsics in pixels and its mounting (optical axis along the mount's x)."""

    width_px: Annotated[int, Field(gt=0)] = 640
    height_px: Annotated[int, Field(gt=0)] = 480
    fx_px: Positive = 520.0
    fy_px: Positive = 520.0
    cx_px: float = 320.0
    cy_px: float = 240.0
    distortion: list[float] = Field(default_factory=lambda: [0.0, 0.0, 0.0, 0.0, 0.0])
    fps: Positive = 10.0
    jpeg_quality: Annotated[int, Field(ge=10, le=100)] = 80
    device: str = "/dev/video0"
    mount: Mount = Mount(x_m=0.09, z_m=0.15)

    @property
    def horizontal_fov_rad(self) -> float:
        return 2.0 * math.atan2(self.width_px / 2.0, self.fx_px)


class UwbConfig(Strict):
    """The DWM1000 module: its 16-bit short address, antenna position and calibration."""

    address: Annotated[int, Field(ge=0, le=0xFFFF)] = 0x0101
    antenna: Mount = Mount(x_m=-0.06, z_m=0.20)
    antenna_delay_ticks: Annotated[int, Field(ge=0, le=0xFFFF)] = 16436
    channel: Annotated[int, Field(ge=1, le=7)] = 5
    rate_hz: Positive = 10.0
    max_range_m: Positive = 40.0


class TagConfig(Strict):
    """The coloured cylinder on a rod on top that identifies the rover to the cameras."""

    colour: str = "red"
    rgb: tuple[int, int, int] = (220, 30, 30)
    diameter_m: Positive = 0.085
    height_m: Positive = 0.075
    base_z_m: Positive = 0.33  # height of the cylinder's bottom above the floor


class RoverConfig(Strict):
    """One rover: everything the agent and the processing need to know about its hardware."""

    id: Annotated[str, Field(pattern=r"^[a-z][a-z0-9_]{0,31}$")] = "r1"
    drive: DriveConfig = DriveConfig()
    body: BodyConfig = BodyConfig()
    horizontal_lidar: HorizontalLidarConfig = HorizontalLidarConfig()
    vertical_lidar: VerticalLidarConfig = VerticalLidarConfig()
    camera: CameraConfig = CameraConfig()
    uwb: UwbConfig = UwbConfig()
    tag: TagConfig = TagConfig()
