"""Every export is read back by its own library."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from roverscan.errors import RoverscanError
from roverscan.export.ifc import write_ifc
from roverscan.export.pointcloud import classification_codes, write_e57, write_las, write_ply
from roverscan.measure.spaces import SpaceBox
from roverscan.segment.walls import Opening, WallSegment


def _cloud(n: int = 2000) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    rng = np.random.default_rng(1)
    points = rng.uniform(-5, 5, (n, 3))
    rgb = rng.integers(0, 256, (n, 3)).astype(np.uint8)
    kinds = rng.choice(np.array(["floor", "wall", "ceiling", "other", ""]), n)
    return points, rgb, classification_codes(kinds)


def test_ply_read_by_open3d(tmp_path: Path) -> None:
    import open3d as o3d

    points, rgb, classes = _cloud()
    write_ply(tmp_path / "c.ply", points, rgb, classes)
    pcd = o3d.io.read_point_cloud(str(tmp_path / "c.ply"))
    assert np.allclose(np.asarray(pcd.points), points)
    assert np.allclose(np.asarray(pcd.colors) * 255, rgb, atol=0.5)


def test_las_14_read_by_laspy(tmp_path: Path) -> None:
    import laspy

    points, rgb, classes = _cloud()
    write_las(tmp_path / "c.las", points, rgb, classes)
    las = laspy.read(tmp_path / "c.las")
    assert str(las.header.version) == "1.4"
    assert np.abs(np.asarray(las.x) - points[:, 0]).max() <= 0.0005 + 1e-9
    assert np.array_equal(np.asarray(las.classification), classes)
    assert set(np.unique(classes)) <= {1, 2, 6, 64}
    assert np.array_equal(np.asarray(las.red) // 257, rgb[:, 0])


def test_e57_read_by_pye57(tmp_path: Path) -> None:
    import pye57

    points, rgb, _ = _cloud()
    write_e57(tmp_path / "c.e57", points, rgb)
    data = pye57.E57(str(tmp_path / "c.e57")).read_scan(0, colors=True, ignore_missing_fields=True)
    assert np.allclose(data["cartesianZ"], points[:, 2], atol=1e-5)
    assert np.array_equal(np.asarray(data["colorGreen"]), rgb[:, 1])


def test_e57_writer_failure_is_a_roverscan_error() -> None:
    """libE57's exception (not an OSError) becomes one line naming the file, so the products
    record it under not_produced instead of ending the processing with a traceback."""
    points, rgb, _ = _cloud(10)
    with pytest.raises(RoverscanError, match=r"/proc/roverscan-test\.e57: the E57 writer failed") as failed:
        write_e57(Path("/proc/roverscan-test.e57"), points, rgb)
    # libE57's debug dump (its source files and line numbers) is left out; the OS error is kept.
    message = str(failed.value)
    assert "Debug info" not in message and ".cpp" not in message, message
    assert message.endswith("(open() failed (ErrorOpenFailed): No such file or directory)"), message


def test_ifc_walls_openings_and_spaces_match_the_measurements(tmp_path: Path) -> None:
    import ifcopenshell
    import ifcopenshell.util.element as element

    wall = WallSegment(
        plane_index=0,
        normal=np.array([0.0, 1.0, 0.0]),
        offset_m=0.0,
        u_axis=np.cross([0.0, 0.0, 1.0], [0.0, 1.0, 0.0]),
        u_min_m=-6.0,
        u_max_m=0.0,
        floor_z_m=0.0,
        top_z_m=3.0,
        points=500,
        rms_m=0.005,
        openings=[Opening("door", -4.0, -3.1, 0.0, 2.1), Opening("window", -2.0, -0.5, 0.9, 2.1)],
        thickness_m=0.15,
        thickness_measured=True,
    )
    box = SpaceBox("room-1", np.array([3.0, 2.0]), np.array([1.0, 0.0]), 6.0, 4.0, 0.0, 3.0)
    write_ifc(tmp_path / "m.ifc", [wall], [box], 0.0, 3.0, np.array([[0, 0], [6, 0], [6, 4], [0, 4.0]]))
    model = ifcopenshell.open(str(tmp_path / "m.ifc"))
    assert model.schema == "IFC4"
    assert len(model.by_type("IfcBuildingStorey")) == 1
    walls = model.by_type("IfcWall")
    assert len(walls) == 1 and len(model.by_type("IfcOpeningElement")) == 2
    assert abs(model.by_type("IfcDoor")[0].OverallWidth - 0.9) < 1e-9
    assert abs(model.by_type("IfcWindow")[0].OverallHeight - 1.2) < 1e-9
    assert len(model.by_type("IfcSlab")) == 2
    space = model.by_type("IfcSpace")[0]
    dims = element.get_psets(space)["roverscan_Dimensions"]
    assert (dims["Length"], dims["Width"]) == (6.0, 4.0)
    # The wall's body: 6 m along the face, 3 m high, 0.15 m behind the observed (+y) side.
    import ifcopenshell.geom as geom

    settings = geom.settings()
    settings.set("use-world-coords", True)
    verts = np.array(geom.create_shape(settings, walls[0]).geometry.verts).reshape(-1, 3)
    assert np.allclose(verts.min(axis=0), [0.0, -0.15, 0.0], atol=1e-6)
    assert np.allclose(verts.max(axis=0), [6.0, 0.0, 3.0], atol=1e-6)
    sverts = np.array(geom.create_shape(settings, space).geometry.verts).reshape(-1, 3)
    assert np.allclose(np.ptp(sverts, axis=0), [6.0, 4.0, 3.0], atol=1e-6)
