"""The peer's coloured tag cylinder in the webcam's frames (seed Fig. 14), found with OpenCV.

Per frame:

1. the JPEG is decoded and converted to HSV; pixels within ``hue_tolerance`` of the peer's tag hue
   (``TagConfig.rgb``) and saturated and bright enough form a mask, opened once to drop speckle;
2. each connected blob is a candidate when its shape fits an upright cylinder seen from the side:
   a filled rectangle (fill ratio ≥ ``min_fill``) whose height-to-width ratio is near the tag's
   (``height_m / diameter_m``), at least ``min_width_px`` wide;
3. the blob's width gives the range (pinhole: r = f_x · diameter / width) and its centre column the
   bearing (atan of the column's offset from the principal point over f_x); both move from the
   camera's mount into base_link. The bearing's σ is a quarter of the blob's width (at least a
   pixel) and at least ``bearing_floor_rad``: in the simulated meetings the tag's bearing was off by
   0.25–0.5° in the same direction frame after frame (the lidar's by ±0.02° at a standstill), an
   error that a meeting's fifteen-odd frames do not average out;
4. with a UWB range at hand, blobs whose range disagrees with it by more than the camera's own
   range uncertainty plus the UWB's are dropped; of the rest the largest blob wins.

Colour look-alikes (a red fire extinguisher, a wide red poster) fail the shape test or the range
test; another rover's tag of a different colour fails the colour test.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import cv2
import numpy as np

from roverscan.config.rover import Mount, TagConfig
from roverscan.session.records import CameraInfo, CompressedImage
from roverscan.team.observations import PeerSighting


@dataclass(frozen=True)
class TagBlob:
    """A candidate tag in one frame: centre column and row, width and height in pixels."""

    u: float
    v: float
    width_px: float
    height_px: float


@dataclass(frozen=True)
class CameraTagDetector:
    """Colour and shape thresholds of the tag detector (module docstring)."""

    tag: TagConfig
    hue_tolerance: int = 12  # OpenCV hue units (0–180)
    min_saturation: int = 90
    min_value: int = 50
    min_width_px: int = 3
    min_fill: float = 0.6
    aspect_tolerance: float = 0.45  # allowed relative deviation of height/width from the tag's
    range_fraction_sigma: float = 0.15  # camera range σ per metre of range (width quantisation)
    # Bearing σ floor (rad) of one frame: the tag's edges fall on the same pixels frame after frame
    # (a 160-px frame's pixel is ~0.4°), so the centroid's error does not average out over a meeting.
    bearing_floor_rad: float = math.radians(1.0)
    uwb_gate_m: float = 0.6

    def tag_hue(self) -> int:
        """The tag colour's hue in OpenCV units."""
        rgb = np.array([[self.tag.rgb]], dtype=np.uint8)
        return int(cv2.cvtColor(rgb, cv2.COLOR_RGB2HSV)[0, 0, 0])

    def blobs(self, bgr: np.ndarray) -> list[TagBlob]:
        """Tag-coloured, tag-shaped blobs in a BGR frame."""
        hsv = cv2.cvtColor(bgr, cv2.COLOR_BGR2HSV)
        hue = hsv[:, :, 0].astype(np.int16)
        distance = np.abs(hue - self.tag_hue())
        distance = np.minimum(distance, 180 - distance)  # hue is circular
        mask = (
            (distance <= self.hue_tolerance)
            & (hsv[:, :, 1] >= self.min_saturation)
            & (hsv[:, :, 2] >= self.min_value)
        ).astype(np.uint8)
        mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, np.ones((2, 2), np.uint8))
        count, _, stats, centroids = cv2.connectedComponentsWithStats(mask, connectivity=8)
        expected_aspect = self.tag.height_m / self.tag.diameter_m
        found = []
        for k in range(1, count):
            _, _, w, h, area = (int(v) for v in stats[k])
            if w < self.min_width_px or h < 2:
                continue
            if area / float(w * h) < self.min_fill:
                continue
            if abs((h / w) / expected_aspect - 1.0) > self.aspect_tolerance:
                continue
            found.append(TagBlob(float(centroids[k][0]), float(centroids[k][1]), float(w), float(h)))
        return found

    def detect(
        self,
        images: Sequence[CompressedImage],
        info: CameraInfo,
        mount: Mount,
        expected_range: Callable[[float], float | None] | None = None,
    ) -> list[PeerSighting]:
        """Sightings of the peer's tag in ``images`` of a camera with intrinsics ``info`` on ``mount``."""
        fx, cx = info.k[0], info.k[2]
        c, s = math.cos(mount.yaw), math.sin(mount.yaw)
        sightings = []
        for image in images:
            frame = cv2.imdecode(np.frombuffer(image.data, np.uint8), cv2.IMREAD_COLOR)
            if frame is None:
                continue
            expected = expected_range(image.stamp) if expected_range is not None else None
            best: tuple[float, PeerSighting] | None = None
            for blob in self.blobs(frame):
                # Pixel columns grow to the right, bearings to the left (REP 103).
                bearing_cam = math.atan2(-(blob.u - cx), fx)
                range_cam = fx * self.tag.diameter_m / blob.width_px / math.cos(bearing_cam)
                x = mount.x_m + c * range_cam * math.cos(bearing_cam) - s * range_cam * math.sin(bearing_cam)
                y = mount.y_m + s * range_cam * math.cos(bearing_cam) + c * range_cam * math.sin(bearing_cam)
                r = math.hypot(x, y)
                sigma_r = self.range_fraction_sigma * r + 0.02
                if expected is not None and abs(r - expected) > 2.0 * sigma_r + self.uwb_gate_m:
                    continue
                sighting = PeerSighting(
                    stamp=image.stamp,
                    range_m=r,
                    bearing_rad=math.atan2(y, x),
                    range_sigma_m=sigma_r,
                    bearing_sigma_rad=math.hypot(max(1.0, 0.25 * blob.width_px) / fx, self.bearing_floor_rad),
                    source="camera",
                )
                if best is None or blob.width_px > best[0]:
                    best = (blob.width_px, sighting)
            if best is not None:
                sightings.append(best[1])
        return sightings
