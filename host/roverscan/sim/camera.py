"""The webcam: a pinhole colour camera rendering the world by ray casting, frames as JPEG.

The camera's intrinsics come from ``CameraConfig`` scaled to the simulated frame size (default
320×240 at 4 fps: fine enough for the floor odometry, slam/floor_odometry.py, as well as for tag
detection and colouring) and its pose from its mount; its
optical axis is the mount's x axis. Frames are rendered without lens distortion, and the
``CameraInfo`` says so.

Surfaces carry procedural textures so that image features exist and are stable in the world:
walls are laid in blocks (0.5 m × 0.25 m, alternate rows offset by half a block) with mortar lines
and a per-block shade, pillars are speckled concrete, the floor is 0.4 m tiles with grout, the
ceiling 0.6 m panels. Other rovers are grey cylinders under their coloured tag cylinder. Shading
follows the incidence angle; a little sensor noise is added before JPEG compression.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from roverscan.config.rover import RoverConfig
from roverscan.errors import RoverscanError
from roverscan.frames import mount_transform, planar_poses_to_world, rot_z
from roverscan.session.records import CameraInfo, CompressedImage
from roverscan.sim import shade_kernel
from roverscan.sim.geometry import (
    CEILING_SURFACE,
    FACE_PILLAR,
    FLOOR_SURFACE,
    Cylinders,
    Hits,
    WorldGeometry,
    is_ledge,
    is_obstacle,
    ledge_index,
    obstacle_index,
)
from roverscan.sim.motion import Trajectory

if TYPE_CHECKING:
    from roverscan.sim.scenario import RoverBodies

FloatArray = NDArray[np.float64]

_NOTHING_RGB = np.array([28.0, 32.0, 38.0])  # what lies beyond an opening with nothing behind it


@dataclass(frozen=True)
class CameraSettings:
    """Simulated frame size and rate, and the renderer's noise and reach."""

    width_px: int = 320
    height_px: int = 240
    fps: float = 4.0
    noise_sigma: float = 2.0  # grey levels, before compression
    max_range_m: float = 60.0

    @classmethod
    def parse(cls, text: str) -> CameraSettings:
        """Settings from ``WIDTHxHEIGHT@FPS`` (e.g. ``320x240@4``), the rest at their defaults."""
        size, at, rate = text.strip().partition("@")
        width, x, height = size.partition("x")
        try:
            settings = cls(width_px=int(width), height_px=int(height), fps=float(rate))
        except ValueError:
            settings = None
        if not at or not x or settings is None:
            raise RoverscanError(f"camera '{text}': give the frames as WIDTHxHEIGHT@FPS, e.g. 320x240@4")
        if not (
            8 <= settings.width_px <= 1920 and 6 <= settings.height_px <= 1440 and 0 < settings.fps <= 30
        ):
            raise RoverscanError(
                f"camera '{text}': frames must be 8–1920 × 6–1440 px at more than 0 and at most 30 fps"
            )
        return settings

    @property
    def text(self) -> str:
        """The ``WIDTHxHEIGHT@FPS`` form :meth:`parse` reads."""
        return f"{self.width_px}x{self.height_px}@{self.fps:g}"


@dataclass(frozen=True)
class PinholeModel:
    """Intrinsics of the rendered frames."""

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float

    @classmethod
    def scaled(cls, rover: RoverConfig, settings: CameraSettings) -> PinholeModel:
        """The configured camera's intrinsics scaled to the simulated frame size."""
        cam = rover.camera
        sx, sy = settings.width_px / cam.width_px, settings.height_px / cam.height_px
        return cls(
            width=settings.width_px,
            height=settings.height_px,
            fx=cam.fx_px * sx,
            fy=cam.fy_px * sy,
            cx=(cam.cx_px + 0.5) * sx - 0.5,
            cy=(cam.cy_px + 0.5) * sy - 0.5,
        )

    def camera_info(self, stamp: float) -> CameraInfo:
        """sensor_msgs/CameraInfo of these frames (no distortion)."""
        k = (self.fx, 0.0, self.cx, 0.0, self.fy, self.cy, 0.0, 0.0, 1.0)
        return CameraInfo(stamp=stamp, width=self.width, height=self.height, k=k)

    def ray_directions(self) -> FloatArray:
        """Unit directions (W·H, 3) of every pixel in the camera's mount frame (x forward, z up).

        Column by column (pixel (u, v) is row u·H + v): chunks of rays then form narrow fans,
        which lets the caster skip the faces outside them.
        """
        u, v = np.meshgrid(
            np.arange(self.width, dtype=float), np.arange(self.height, dtype=float), indexing="ij"
        )
        d = np.stack([np.ones_like(u), -(u - self.cx) / self.fx, -(v - self.cy) / self.fy], axis=-1).reshape(
            -1, 3
        )
        return d / np.linalg.norm(d, axis=1, keepdims=True)


def _cell_hash(ix: NDArray[np.int64], iy: NDArray[np.int64], salt: NDArray[np.int64] | int) -> FloatArray:
    """A repeatable pseudo-random value in [0, 1) for each integer cell."""
    h = (
        ix.astype(np.uint64) * np.uint64(73856093)
        ^ iy.astype(np.uint64) * np.uint64(19349663)
        ^ np.asarray(salt).astype(np.uint64) * np.uint64(83492791)
    )
    h = (h ^ (h >> np.uint64(13))) * np.uint64(0x5BD1E995)
    h ^= h >> np.uint64(15)
    return (h & np.uint64(0xFFFFFF)).astype(float) / float(0x1000000)


def _wall_texture(along: FloatArray, z: FloatArray, line: NDArray[np.int64]) -> FloatArray:
    """Brightness factor of block walls: per-block shade, darker mortar lines."""
    row = np.floor(z / 0.25).astype(np.int64)
    shifted = along + 0.25 * (row % 2)
    block = np.floor(shifted / 0.5).astype(np.int64)
    shade = 0.82 + 0.3 * _cell_hash(block, row, line)
    mortar = (np.mod(z, 0.25) < 0.015) | (np.mod(shifted, 0.5) < 0.015)
    return np.where(mortar, 0.55, shade)


def _speckle(along: FloatArray, z: FloatArray, salt: NDArray[np.int64]) -> FloatArray:
    """Brightness factor of speckled concrete: 5 cm cells of random shade."""
    return 0.8 + 0.35 * _cell_hash(
        np.floor(along / 0.05).astype(np.int64), np.floor(z / 0.05).astype(np.int64), salt
    )


def _grid_texture(x: FloatArray, y: FloatArray, cell: float, line_width: float, salt: int) -> FloatArray:
    """Brightness factor of a tiled plane: per-tile shade, dark joints."""
    ix, iy = np.floor(x / cell).astype(np.int64), np.floor(y / cell).astype(np.int64)
    shade = 0.85 + 0.25 * _cell_hash(ix, iy, salt)
    joint = (np.mod(x, cell) < line_width) | (np.mod(y, cell) < line_width)
    return np.where(joint, 0.5, shade)


def shade_hits(geometry: WorldGeometry, hits: Hits, obstacle_colours: NDArray[np.uint8] | None) -> FloatArray:
    """RGB (N, 3) floats in 0–255 of each hit: surface colour × texture × incidence shading."""
    if not shade_kernel.AVAILABLE:
        return shade_hits_numpy(geometry, hits, obstacle_colours)
    rgb = np.empty((hits.range.size, 3))
    shade_kernel.shade(
        hits.surface,
        np.ascontiguousarray(hits.point),
        hits.cos_incidence,
        hits.range,
        geometry.e,
        geometry.n,
        geometry.kind,
        geometry.colour.astype(float),
        geometry.ledge_colour.astype(float).reshape(-1, 3),
        np.zeros((0, 3)) if obstacle_colours is None else obstacle_colours.astype(float).reshape(-1, 3),
        np.asarray(geometry.floor_colour, dtype=float),
        np.asarray(geometry.ceiling_colour, dtype=float),
        _NOTHING_RGB,
        FACE_PILLAR,
        rgb,
    )
    return rgb


def shade_hits_numpy(
    geometry: WorldGeometry, hits: Hits, obstacle_colours: NDArray[np.uint8] | None
) -> FloatArray:
    """:func:`shade_hits` as numpy array expressions (without numba, and the compiled shading's
    reference)."""
    n = hits.range.size
    rgb = np.tile(_NOTHING_RGB, (n, 1))
    point = np.nan_to_num(hits.point)
    surface = hits.surface
    light = 0.55 + 0.45 * hits.cos_incidence

    faces = surface >= 0
    if np.any(faces):
        f = surface[faces]
        p = point[faces]
        along = np.einsum("ij,ij->i", p[:, :2], geometry.e[f])
        # Faces on one line share a texture: key it on the quantised line offset and direction.
        offset = np.einsum("ij,ij->i", p[:, :2], geometry.n[f])
        line = np.rint(offset * 20.0).astype(np.int64) * 7919 + np.rint(geometry.e[f, 0] * 1000).astype(
            np.int64
        )
        texture = np.where(
            geometry.kind[f] == FACE_PILLAR, _speckle(along, p[:, 2], f), _wall_texture(along, p[:, 2], line)
        )
        rgb[faces] = geometry.colour[f].astype(float) * texture[:, None]
    floor = surface == FLOOR_SURFACE
    if np.any(floor):
        tex = _grid_texture(point[floor, 0], point[floor, 1], 0.4, 0.012, 1)
        rgb[floor] = np.asarray(geometry.floor_colour, dtype=float) * tex[:, None]
    ceiling = surface == CEILING_SURFACE
    if np.any(ceiling):
        tex = _grid_texture(point[ceiling, 0], point[ceiling, 1], 0.6, 0.02, 2)
        rgb[ceiling] = np.asarray(geometry.ceiling_colour, dtype=float) * tex[:, None]
    obstacle = is_obstacle(surface)
    if np.any(obstacle) and obstacle_colours is not None:
        rgb[obstacle] = obstacle_colours[obstacle_index(surface[obstacle])].astype(float)
    ledge = is_ledge(surface)
    if np.any(ledge):
        rgb[ledge] = geometry.ledge_colour[ledge_index(surface[ledge])].astype(float) * 0.9
    lit = np.isfinite(hits.range)
    rgb[lit] *= light[lit, None]
    return rgb


def render_frame(
    geometry: WorldGeometry,
    model: PinholeModel,
    camera_pose_origin: FloatArray,
    pixel_directions_world: FloatArray,
    circles: Cylinders | None,
    obstacle_colours: NDArray[np.uint8] | None,
    max_range: float,
) -> FloatArray:
    """One frame as an (H, W, 3) RGB float image (0–255) seen from ``camera_pose_origin``."""
    origins = np.broadcast_to(camera_pose_origin, pixel_directions_world.shape)
    hits = geometry.cast(origins, pixel_directions_world, circles, max_range=max_range)
    return (
        shade_hits(geometry, hits, obstacle_colours).reshape(model.width, model.height, 3).transpose(1, 0, 2)
    )


def simulate_camera(
    geometry: WorldGeometry,
    rover: RoverConfig,
    trajectory: Trajectory,
    t_start: float,
    t_end: float,
    rng: np.random.Generator,
    others: RoverBodies | None = None,
    session_start: float = 0.0,
    settings: CameraSettings | None = None,
) -> tuple[list[CompressedImage], CameraInfo]:
    """JPEG frames of the rover's webcam between ``t_start`` and ``t_end`` and their CameraInfo."""
    try:
        import cv2
    except ImportError as exc:  # opencv belongs to the host extras
        raise RoverscanError("the simulated camera needs OpenCV: install roverscan[host]") from exc
    cfg = settings or CameraSettings()
    model = PinholeModel.scaled(rover, cfg)
    transform = mount_transform(rover.camera.mount)
    base_dirs = model.ray_directions() @ transform[:3, :3].T  # pixel rays in base_link
    count = base_dirs.shape[0]
    period = 1.0 / cfg.fps
    first = t_start + float(rng.uniform(0.0, period))
    times = np.arange(first, t_end, period)
    times = times + rng.normal(0.0, 0.002, times.size)  # USB frame timing jitter
    params = [int(cv2.IMWRITE_JPEG_QUALITY), rover.camera.jpeg_quality]
    images: list[CompressedImage] = []
    for t in times:
        pose = trajectory.pose_at(np.array([t]))
        origin = planar_poses_to_world(pose, transform, np.zeros((1, 3)))[0]
        dirs = base_dirs @ rot_z(float(pose[0, 2])).T
        circles = None
        if others is not None:
            at_t = others.at(np.array([t]))
            circles = Cylinders(
                np.broadcast_to(at_t.centres, (count, *at_t.centres.shape[1:])),
                at_t.radius,
                at_t.z_min,
                at_t.z_max,
                at_t.reflectivity,
            )
        rgb = render_frame(
            geometry,
            model,
            origin,
            dirs,
            circles,
            others.colour if others is not None else None,
            cfg.max_range_m,
        )
        rgb = rgb + cfg.noise_sigma * rng.standard_normal(rgb.shape)
        bgr = np.clip(rgb[:, :, ::-1], 0, 255).astype(np.uint8)
        ok, encoded = cv2.imencode(".jpg", bgr, params)
        if not ok:
            raise RoverscanError(f"JPEG encoding of the simulated frame at t={t:.2f} s failed")
        images.append(CompressedImage(stamp=session_start + float(t), data=encoded.tobytes()))
    return images, model.camera_info(session_start + (float(times[0]) if times.size else t_start))
