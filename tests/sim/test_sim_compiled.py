"""The compiled ray caster and camera shading give exactly what their numpy references give."""

from __future__ import annotations

import numpy as np
import pytest

from roverscan.config.team import default_team
from roverscan.frames import mount_transform, planar_poses_to_world, rot_z
from roverscan.sim import cast_kernel, shade_kernel
from roverscan.sim.camera import CameraSettings, PinholeModel, shade_hits, shade_hits_numpy
from roverscan.sim.geometry import Cylinders, WorldGeometry, is_ledge, is_obstacle
from roverscan.sim.motion import drive_route
from roverscan.sim.scenario import RoverBodies
from roverscan.sim.world import load_world

pytestmark = pytest.mark.skipif(
    not (cast_kernel.AVAILABLE and shade_kernel.AVAILABLE), reason="numba is not installed"
)


@pytest.fixture(scope="module")
def academic_block():
    world = load_world("academic-block")
    rovers = default_team(2)
    routes = world.team(2).rovers
    trajectories = [
        drive_route(r, c.drive, np.random.default_rng(1)) for r, c in zip(routes, rovers, strict=True)
    ]
    return WorldGeometry.from_world(world), rovers, trajectories


def test_camera_frames_cast_and_shaded_as_with_numpy(academic_block) -> None:
    geometry, rovers, trajectories = academic_block
    model = PinholeModel.scaled(rovers[0], CameraSettings.parse("320x240@4"))
    mount = mount_transform(rovers[0].camera.mount)
    base_dirs = model.ray_directions() @ mount[:3, :3].T
    bodies = RoverBodies.of([rovers[1]], [trajectories[1]])
    seen = {"ledge": 0, "obstacle": 0}
    for t in np.linspace(5.0, trajectories[0].end_time, 12):
        pose = trajectories[0].pose_at(np.array([t]))
        origin = planar_poses_to_world(pose, mount, np.zeros((1, 3)))[0]
        dirs = base_dirs @ rot_z(float(pose[0, 2])).T
        origins = np.ascontiguousarray(np.broadcast_to(origin, dirs.shape))
        at = bodies.at(np.array([t]))
        circles = Cylinders(
            np.broadcast_to(at.centres, (dirs.shape[0], *at.centres.shape[1:])),
            at.radius,
            at.z_min,
            at.z_max,
            at.reflectivity,
        )
        compiled = geometry.cast(origins, dirs, circles, max_range=60.0)
        reference = geometry.cast_numpy(origins, dirs, circles, 60.0)
        for field in ("range", "cos_incidence", "reflectivity", "surface"):
            np.testing.assert_array_equal(getattr(compiled, field), getattr(reference, field), err_msg=field)
        for colours in (bodies.colour, None):
            np.testing.assert_array_equal(
                shade_hits(geometry, compiled, colours), shade_hits_numpy(geometry, compiled, colours)
            )
        seen["ledge"] += int(np.sum(is_ledge(compiled.surface)))
        seen["obstacle"] += int(np.sum(is_obstacle(compiled.surface)))
    assert seen["ledge"] > 0 and seen["obstacle"] > 0  # the frames covered every kind of surface


def test_lidar_rays_from_moving_origins_cast_as_with_numpy(academic_block) -> None:
    geometry, _rovers, trajectories = academic_block
    rng = np.random.default_rng(5)
    n = 60_000
    poses = trajectories[0].pose_at(np.sort(rng.uniform(0.0, trajectories[0].end_time, n)))
    origins = np.column_stack([poses[:, :2], rng.uniform(0.1, 2.0, n)])
    bearing = rng.uniform(-np.pi, np.pi, n)
    elevation = np.where(rng.random(n) < 0.5, 0.0, rng.uniform(-1.3, 1.3, n))
    directions = np.column_stack(
        [np.cos(bearing) * np.cos(elevation), np.sin(bearing) * np.cos(elevation), np.sin(elevation)]
    )
    for reach in (13.0, np.inf):
        compiled = geometry.cast(origins, directions, max_range=reach)
        reference = geometry.cast_numpy(origins, directions, None, reach)
        np.testing.assert_array_equal(compiled.range, reference.range)
        np.testing.assert_array_equal(compiled.surface, reference.surface)
        assert np.isfinite(compiled.range).mean() > 0.9
