"""The world as arrays of surfaces, and a vectorised ray caster over them.

Every solid thing in a world is a vertical rectangle ("face") seen from one side: both long faces
and both end caps of every wall slab, the jambs at the sides of every opening, the four faces of
every pillar. Each face runs from ``p0`` along the unit vector ``e`` for ``length`` metres, its
outward normal ``n`` is ``e`` turned 90° to the left, and it spans ``z0``–``z1`` in height minus
its openings (rectangles in (along-face, height) through which rays pass: doors, and windows,
whose glass lidars and this camera see through). Inside each opening, the sill's top and the
head's underside are horizontal "ledges" across the wall's thickness. The floor and ceiling are
horizontal planes.

Where two slabs meet end to end (a polyline corner or two walls sharing an end point), both are
lengthened by half their thickness so the corner is solid and square.

Moving obstacles (the other rovers' bodies and tag cylinders) are vertical cylinders whose centre
is given per ray, because every lidar sample has its own time.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from roverscan.sim import cast_kernel
from roverscan.sim.cast_kernel import (
    CEILING_SURFACE,
    FLOOR_SURFACE,
    LEDGE_SURFACE_BASE,
    NO_SURFACE,
    OBSTACLE_SURFACE_BASE,
)
from roverscan.sim.world import World, pillar_corners, wall_slabs

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

# Surface codes besides face indices (defined with the compiled caster): NO_SURFACE,
# FLOOR_SURFACE and CEILING_SURFACE; moving cylinder m is OBSTACLE_SURFACE_BASE - m, ledge k (a
# sill top or head underside) LEDGE_SURFACE_BASE - k.

FACE_WALL = 0
FACE_END_CAP = 1
FACE_JAMB = 2
FACE_PILLAR = 3

_JOINT_TOLERANCE_M = 1e-6
_CHUNK_RAYS = 2048


@dataclass(frozen=True)
class Cylinders:
    """Vertical cylinders that move: centre of cylinder m as seen by ray i is ``centres[i, m]``."""

    centres: FloatArray  # (N, M, 2)
    radius: FloatArray  # (M,)
    z_min: FloatArray  # (M,)
    z_max: FloatArray  # (M,)
    reflectivity: FloatArray  # (M,)

    @property
    def count(self) -> int:
        """Number of cylinders."""
        return int(self.radius.shape[0])

    def subset(self, rows: slice | NDArray[np.int64]) -> Cylinders:
        """The same cylinders for a subset of the rays."""
        return Cylinders(self.centres[rows], self.radius, self.z_min, self.z_max, self.reflectivity)


@dataclass(frozen=True)
class Hits:
    """The first solid surface along each ray; ``range`` is ``inf`` and ``surface`` -1 for none."""

    range: FloatArray  # (N,) metres along the (unit) direction
    cos_incidence: FloatArray  # (N,) |cos| of the angle between the ray and the surface normal
    reflectivity: FloatArray  # (N,)
    surface: IntArray  # (N,) face index ≥ 0, or FLOOR_SURFACE, CEILING_SURFACE, obstacle codes
    point: FloatArray  # (N, 3) world point of the hit (nan for none)


def is_obstacle(surface: IntArray) -> NDArray[np.bool_]:
    """Which surface codes are moving cylinders."""
    return (surface <= OBSTACLE_SURFACE_BASE) & (surface > LEDGE_SURFACE_BASE)


def is_ledge(surface: IntArray) -> NDArray[np.bool_]:
    """Which surface codes are sill tops or head undersides."""
    return surface <= LEDGE_SURFACE_BASE


def obstacle_index(surface: IntArray) -> IntArray:
    """The cylinder index of obstacle surface codes (meaningless for other codes)."""
    return OBSTACLE_SURFACE_BASE - surface


def ledge_index(surface: IntArray) -> IntArray:
    """The ledge index of ledge surface codes (meaningless for other codes)."""
    return LEDGE_SURFACE_BASE - surface


@dataclass(frozen=True)
class WorldGeometry:
    """Precomputed arrays of every vertical face of a world, plus its floor and ceiling."""

    p0: FloatArray  # (F, 2) face start
    e: FloatArray  # (F, 2) unit direction along the face
    n: FloatArray  # (F, 2) outward unit normal
    length: FloatArray  # (F,)
    z0: FloatArray  # (F,)
    z1: FloatArray  # (F,)
    openings: FloatArray  # (F, K, 4): along-face start, end, sill, head (empty: start > end)
    reflectivity: FloatArray  # (F,)
    colour: NDArray[np.uint8]  # (F, 3) RGB
    kind: IntArray  # (F,) FACE_WALL, FACE_END_CAP, FACE_JAMB or FACE_PILLAR
    bbox: FloatArray  # (F, 4) min x, min y, max x, max y
    offset: FloatArray  # (F,) n·p0: a point o is in front of face f when n·o > offset
    e_offset: FloatArray  # (F,) e·p0
    # Horizontal rectangles inside openings (sill tops facing up, head undersides facing down):
    # corner, unit axes along the wall and across it, their extents, height, facing (+1 up, −1 down).
    ledge_corner: FloatArray  # (L, 2)
    ledge_along: FloatArray  # (L, 2)
    ledge_across: FloatArray  # (L, 2)
    ledge_length: FloatArray  # (L,)
    ledge_depth: FloatArray  # (L,)
    ledge_z: FloatArray  # (L,)
    ledge_facing: FloatArray  # (L,)
    ledge_reflectivity: FloatArray  # (L,)
    ledge_colour: NDArray[np.uint8]  # (L, 3)
    ledge_bbox: FloatArray  # (L, 4) min x, min y, max x, max y
    floor_z: float
    ceiling_z: float
    floor_reflectivity: float
    ceiling_reflectivity: float
    floor_colour: tuple[int, int, int]
    ceiling_colour: tuple[int, int, int]

    @property
    def face_count(self) -> int:
        """Number of vertical faces."""
        return int(self.length.shape[0])

    @classmethod
    def from_world(cls, world: World) -> WorldGeometry:
        """Build the face arrays of ``world``: wall slabs, their end caps and jambs, pillars."""
        faces: list[
            tuple[
                FloatArray,
                FloatArray,
                float,
                float,
                list[tuple[float, float, float, float]],
                float,
                tuple[int, int, int],
                int,
            ]
        ] = []

        def add(
            p0: FloatArray,
            p1: FloatArray,
            z0: float,
            z1: float,
            openings: list[tuple[float, float, float, float]],
            refl: float,
            colour: tuple[int, int, int],
            kind: int,
        ) -> None:
            faces.append((p0, p1, z0, z1, openings, refl, colour, kind))

        ledges: list[
            tuple[FloatArray, FloatArray, FloatArray, float, float, float, float, float, tuple[int, int, int]]
        ] = []
        slabs = wall_slabs(world)
        ends = [(s.a, s.b) for s in slabs]
        floor = world.floor_z_m
        for i, slab in enumerate(slabs):
            e = slab.direction
            n = slab.normal
            half = slab.thickness / 2.0
            ext_a = half if _is_joint(slab.a, i, ends) else 0.0
            ext_b = half if _is_joint(slab.b, i, ends) else 0.0
            a = slab.a - e * ext_a
            b = slab.b + e * ext_b
            length = slab.length + ext_a + ext_b
            top = floor + slab.height
            # Openings in along-slab metres from the lengthened start, and absolute heights.
            ops = [
                (s0 + ext_a, s1 + ext_a, floor + sill, floor + head) for s0, s1, sill, head in slab.openings
            ]
            # Left face runs a→b (outward normal +n); right face runs b→a (outward normal −n).
            add(a + n * half, b + n * half, floor, top, ops, slab.reflectivity, slab.colour, FACE_WALL)
            add(
                b - n * half,
                a - n * half,
                floor,
                top,
                [(length - s1, length - s0, lo, hi) for s0, s1, lo, hi in ops],
                slab.reflectivity,
                slab.colour,
                FACE_WALL,
            )
            cap_a = [(0.0, slab.thickness, lo, hi) for s0, _s1, lo, hi in ops if s0 <= ext_a + 1e-9]
            cap_b = [(0.0, slab.thickness, lo, hi) for _s0, s1, lo, hi in ops if s1 >= length - ext_b - 1e-9]
            add(a - n * half, a + n * half, floor, top, cap_a, slab.reflectivity, slab.colour, FACE_END_CAP)
            add(b + n * half, b - n * half, floor, top, cap_b, slab.reflectivity, slab.colour, FACE_END_CAP)
            for s0, s1, lo, hi in ops:
                # Sill top and head underside: horizontal, across the wall's thickness.
                corner = a + e * s0 - n * half
                if lo > floor + 1e-9:
                    ledges.append(
                        (corner, e, n, s1 - s0, slab.thickness, lo, 1.0, slab.reflectivity, slab.colour)
                    )
                if hi < top - 1e-9:
                    ledges.append(
                        (corner, e, n, s1 - s0, slab.thickness, hi, -1.0, slab.reflectivity, slab.colour)
                    )
                # Jambs: the sides of the hole through the wall, facing into the opening.
                if s0 > ext_a + 1e-9:
                    c0 = a + e * s0
                    add(c0 + n * half, c0 - n * half, lo, hi, [], slab.reflectivity, slab.colour, FACE_JAMB)
                if s1 < length - ext_b - 1e-9:
                    c1 = a + e * s1
                    add(c1 - n * half, c1 + n * half, lo, hi, [], slab.reflectivity, slab.colour, FACE_JAMB)
        for pillar in world.pillars:
            corners = pillar_corners(pillar)  # counter-clockwise: walk them backwards for outward normals
            for k in range(4):
                p_start, p_end = corners[(k + 1) % 4], corners[k]
                add(
                    p_start,
                    p_end,
                    floor,
                    world.ceiling_z_m,
                    [],
                    pillar.reflectivity,
                    pillar.colour,
                    FACE_PILLAR,
                )

        count = len(faces)
        max_openings = max((len(f[4]) for f in faces), default=0)
        p0 = np.array([f[0] for f in faces], dtype=float).reshape(count, 2)
        p1 = np.array([f[1] for f in faces], dtype=float).reshape(count, 2)
        delta = p1 - p0
        length_arr = np.linalg.norm(delta, axis=1)
        e_arr = delta / length_arr[:, None]
        n_arr = np.stack([-e_arr[:, 1], e_arr[:, 0]], axis=1)
        openings = np.empty((count, max(max_openings, 1), 4))
        openings[:] = (np.inf, -np.inf, np.inf, -np.inf)
        for i, f in enumerate(faces):
            for k, op in enumerate(f[4]):
                openings[i, k] = op
        bbox = np.concatenate([np.minimum(p0, p1), np.maximum(p0, p1)], axis=1)
        n_ledges = len(ledges)
        return cls(
            ledge_corner=np.array([q[0] for q in ledges], dtype=float).reshape(n_ledges, 2),
            ledge_along=np.array([q[1] for q in ledges], dtype=float).reshape(n_ledges, 2),
            ledge_across=np.array([q[2] for q in ledges], dtype=float).reshape(n_ledges, 2),
            ledge_length=np.array([q[3] for q in ledges], dtype=float),
            ledge_depth=np.array([q[4] for q in ledges], dtype=float),
            ledge_z=np.array([q[5] for q in ledges], dtype=float),
            ledge_facing=np.array([q[6] for q in ledges], dtype=float),
            ledge_reflectivity=np.array([q[7] for q in ledges], dtype=float),
            ledge_colour=np.array([q[8] for q in ledges], dtype=np.uint8).reshape(n_ledges, 3),
            ledge_bbox=_rectangle_bboxes(ledges),
            p0=p0,
            e=e_arr,
            n=n_arr,
            length=length_arr,
            z0=np.array([f[2] for f in faces], dtype=float),
            z1=np.array([f[3] for f in faces], dtype=float),
            openings=openings,
            reflectivity=np.array([f[5] for f in faces], dtype=float),
            colour=np.array([f[6] for f in faces], dtype=np.uint8).reshape(count, 3),
            kind=np.array([f[7] for f in faces], dtype=np.int64),
            bbox=bbox,
            offset=np.einsum("fi,fi->f", n_arr, p0),
            e_offset=np.einsum("fi,fi->f", e_arr, p0),
            floor_z=world.floor_z_m,
            ceiling_z=world.ceiling_z_m,
            floor_reflectivity=world.floor_reflectivity,
            ceiling_reflectivity=world.ceiling_reflectivity,
            floor_colour=world.floor_colour,
            ceiling_colour=world.ceiling_colour,
        )

    def _cast_ledges(self, o: FloatArray, d: FloatArray, ledges: IntArray) -> tuple[FloatArray, IntArray]:
        """Nearest of the given sill tops and head undersides along each ray: (range, ledge index)."""
        dz = d[:, 2:3]
        corner, along_axis, across_axis = (
            self.ledge_corner[ledges],
            self.ledge_along[ledges],
            self.ledge_across[ledges],
        )
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (self.ledge_z[ledges] - o[:, 2:3]) / dz  # (N, L)
            rel_x = o[:, 0:1] + t * d[:, 0:1] - corner[:, 0]
            rel_y = o[:, 1:2] + t * d[:, 1:2] - corner[:, 1]
            along = rel_x * along_axis[:, 0] + rel_y * along_axis[:, 1]
            across = rel_x * across_axis[:, 0] + rel_y * across_axis[:, 1]
            half_length = self.ledge_length[ledges] / 2.0
            half_depth = self.ledge_depth[ledges] / 2.0
            hit = (t > 0.0) & (dz * self.ledge_facing[ledges] < 0.0)
            hit &= np.abs(along - half_length) <= half_length
            hit &= np.abs(across - half_depth) <= half_depth
        t = np.where(hit, t, np.inf)
        first = np.argmin(t, axis=1)
        return t[np.arange(o.shape[0]), first], ledges[first]

    @property
    def opening_count(self) -> IntArray:
        """Number of openings through each face."""
        return np.sum(self.openings[:, :, 0] < self.openings[:, :, 1], axis=1)

    def _ledges_in_fan(self, origin: FloatArray, d2: FloatArray, ledges: IntArray) -> NDArray[np.bool_]:
        """Which ledges may overlap the horizontal fan of ray directions from one origin."""
        corner = self.ledge_corner[ledges] - origin
        along = self.ledge_along[ledges] * self.ledge_length[ledges, None]
        across = self.ledge_across[ledges] * self.ledge_depth[ledges, None]
        corners = np.stack([corner, corner + along, corner + across, corner + along + across], axis=1)
        return _in_fan(d2, corners)

    def _faces_in_fan(self, origin: FloatArray, d2: FloatArray, candidates: IntArray) -> NDArray[np.bool_]:
        """Which candidate faces overlap the horizontal fan of ray directions from one origin."""
        start = self.p0[candidates] - origin
        end = start + self.e[candidates] * self.length[candidates, None]
        return _in_fan(d2, np.stack([start, end], axis=1))

    def cast(
        self,
        origins: FloatArray,
        directions: FloatArray,
        circles: Cylinders | None = None,
        max_range: float = np.inf,
    ) -> Hits:
        """The first solid surface along each ray (``directions`` must be unit vectors).

        Faces farther than ``max_range`` from every origin of a chunk of rays are skipped, as are
        faces every origin of the chunk sees from behind.
        """
        origins = np.asarray(origins, dtype=float)
        directions = np.asarray(directions, dtype=float)
        if cast_kernel.AVAILABLE:
            return self._cast_compiled(origins, directions, circles, max_range)
        return self.cast_numpy(origins, directions, circles, max_range)

    def cast_numpy(
        self, origins: FloatArray, directions: FloatArray, circles: Cylinders | None, max_range: float
    ) -> Hits:
        """:meth:`cast` as numpy array expressions over chunks of rays (without numba, and the
        compiled caster's reference)."""
        count = origins.shape[0]
        rng = np.full(count, np.inf)
        cos_inc = np.zeros(count)
        refl = np.zeros(count)
        surface = np.full(count, NO_SURFACE, dtype=np.int64)
        for start in range(0, count, _CHUNK_RAYS):
            rows = slice(start, min(start + _CHUNK_RAYS, count))
            chunk_circles = circles.subset(rows) if circles is not None else None
            r, c, f, s = self._cast_chunk(origins[rows], directions[rows], chunk_circles, max_range)
            rng[rows], cos_inc[rows], refl[rows], surface[rows] = r, c, f, s
        point = origins + directions * np.where(np.isfinite(rng), rng, np.nan)[:, None]
        return Hits(rng, cos_inc, refl, surface, point)

    def _cast_compiled(
        self, origins: FloatArray, directions: FloatArray, circles: Cylinders | None, max_range: float
    ) -> Hits:
        """:meth:`cast` with the faces, ledges and planes in one compiled loop (cast_kernel)."""
        count = origins.shape[0]
        o = np.ascontiguousarray(origins)
        d = np.ascontiguousarray(directions)
        rng = np.empty(count)
        cos_inc = np.empty(count)
        refl = np.empty(count)
        surface = np.empty(count, dtype=np.int64)
        cast_kernel.cast_static(
            o,
            d,
            _CHUNK_RAYS,
            float(max_range) if np.isfinite(max_range) else np.inf,
            self.p0,
            self.e,
            self.n,
            self.length,
            self.z0,
            self.z1,
            self.openings,
            self.opening_count,
            self.reflectivity,
            self.bbox,
            self.offset,
            self.e_offset,
            self.ledge_corner,
            self.ledge_along,
            self.ledge_across,
            self.ledge_length,
            self.ledge_depth,
            self.ledge_z,
            self.ledge_facing,
            self.ledge_reflectivity,
            self.ledge_bbox,
            float(self.floor_z),
            float(self.ceiling_z),
            float(self.floor_reflectivity),
            float(self.ceiling_reflectivity),
            rng,
            cos_inc,
            refl,
            surface,
        )
        if circles is not None and circles.count:
            cast_kernel.cast_cylinders(
                o,
                d,
                circles.centres,
                np.asarray(circles.radius, dtype=float),
                np.asarray(circles.z_min, dtype=float),
                np.asarray(circles.z_max, dtype=float),
                np.asarray(circles.reflectivity, dtype=float),
                rng,
                cos_inc,
                refl,
                surface,
            )
        point = origins + directions * np.where(np.isfinite(rng), rng, np.nan)[:, None]
        return Hits(rng, cos_inc, refl, surface, point)

    def _cast_chunk(
        self, o: FloatArray, d: FloatArray, circles: Cylinders | None, max_range: float
    ) -> tuple[FloatArray, FloatArray, FloatArray, IntArray]:
        n_rays = o.shape[0]
        o2, d2 = o[:, :2], d[:, :2]
        best_t = np.full(n_rays, np.inf)
        best_cos = np.zeros(n_rays)
        best_refl = np.zeros(n_rays)
        best_surface = np.full(n_rays, NO_SURFACE, dtype=np.int64)

        # Broad phase: faces near enough to some origin and in front of at least one of them.
        lo, hi = o2.min(axis=0), o2.max(axis=0)
        reach = max_range if np.isfinite(max_range) else np.inf
        near = (
            (self.bbox[:, 0] <= hi[0] + reach)
            & (self.bbox[:, 2] >= lo[0] - reach)
            & (self.bbox[:, 1] <= hi[1] + reach)
            & (self.bbox[:, 3] >= lo[1] - reach)
        )
        candidates = np.flatnonzero(near)
        if candidates.size:
            # n·o − c is linear in o, so its largest value over the origins' box is at a corner.
            corners = np.array([[lo[0], lo[1]], [lo[0], hi[1]], [hi[0], lo[1]], [hi[0], hi[1]]])
            seen = np.max(corners @ self.n[candidates].T, axis=0) > self.offset[candidates]
            candidates = candidates[seen]
        if candidates.size and float(np.max(hi - lo)) < 1e-6:
            candidates = candidates[self._faces_in_fan(o2[0], d2, candidates)]
        if candidates.size:
            ahead = o2 @ self.n[candidates].T - self.offset[candidates]  # (N, F) height above the face
            approach = d2 @ self.n[candidates].T  # (N, F) d·n: negative when the ray heads into the face
            with np.errstate(divide="ignore", invalid="ignore"):
                t = ahead / -approach
                along = (
                    o2 @ self.e[candidates].T - self.e_offset[candidates] + t * (d2 @ self.e[candidates].T)
                )
                z = o[:, 2:3] + t * d[:, 2:3]
                half_length = self.length[candidates] / 2.0
                half_height = (self.z1[candidates] - self.z0[candidates]) / 2.0
                mid_height = (self.z1[candidates] + self.z0[candidates]) / 2.0
                hit = (t > 0.0) & (approach < 0.0)
                hit &= np.abs(along - half_length) <= half_length
                hit &= np.abs(z - mid_height) <= half_height
            # Openings: only the few faces that have any.
            holed = np.flatnonzero(self.opening_count[candidates] > 0)
            if holed.size:
                ops = self.openings[candidates[holed]]
                along_h, z_h = along[:, holed], z[:, holed]
                solid = hit[:, holed]
                for k in range(int(self.opening_count[candidates[holed]].max())):
                    s0, s1, sill, head = ops[:, k, 0], ops[:, k, 1], ops[:, k, 2], ops[:, k, 3]
                    solid &= ~((along_h > s0) & (along_h < s1) & (z_h > sill) & (z_h < head))
                hit[:, holed] = solid
            t = np.where(hit, t, np.inf)
            first = np.argmin(t, axis=1)
            rows = np.arange(n_rays)
            t_first = t[rows, first]
            found = np.isfinite(t_first)
            best_t = np.where(found, t_first, best_t)
            best_cos = np.where(found, -approach[rows, first], best_cos)
            best_refl = np.where(found, self.reflectivity[candidates][first], best_refl)
            best_surface = np.where(found, candidates[first], best_surface)

        # Ledges: only rays that climb or fall, and ledges within reach.
        steep = np.flatnonzero(np.abs(d[:, 2]) > 1e-9)
        ledges = np.flatnonzero(
            (self.ledge_bbox[:, 0] <= hi[0] + reach)
            & (self.ledge_bbox[:, 2] >= lo[0] - reach)
            & (self.ledge_bbox[:, 1] <= hi[1] + reach)
            & (self.ledge_bbox[:, 3] >= lo[1] - reach)
        )
        if steep.size and ledges.size:
            # Sill tops are seen only from above by falling rays, head undersides from below by rising ones.
            z_l, facing = self.ledge_z[ledges], self.ledge_facing[ledges]
            from_above = (facing > 0) & (float(o[:, 2].max()) > z_l) & bool(np.any(d[:, 2] < 0))
            from_below = (facing < 0) & (float(o[:, 2].min()) < z_l) & bool(np.any(d[:, 2] > 0))
            ledges = ledges[from_above | from_below]
        if steep.size and ledges.size and float(np.max(hi - lo)) < 1e-6:
            ledges = ledges[self._ledges_in_fan(o2[0], d2, ledges)]
        if steep.size and ledges.size:
            t_l, l_first = self._cast_ledges(o[steep], d[steep], ledges)
            closer = t_l < best_t[steep]
            rows_l = steep[closer]
            best_t[rows_l] = t_l[closer]
            best_cos[rows_l] = np.abs(d[rows_l, 2])
            best_refl[rows_l] = self.ledge_reflectivity[l_first[closer]]
            best_surface[rows_l] = LEDGE_SURFACE_BASE - l_first[closer]

        # Floor and ceiling planes.
        dz = d[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            t_floor = np.where(dz < -1e-12, (self.floor_z - o[:, 2]) / dz, np.inf)
            t_ceiling = np.where(dz > 1e-12, (self.ceiling_z - o[:, 2]) / dz, np.inf)
        for t_plane, refl_plane, code in (
            (t_floor, self.floor_reflectivity, FLOOR_SURFACE),
            (t_ceiling, self.ceiling_reflectivity, CEILING_SURFACE),
        ):
            closer = (t_plane >= 0.0) & (t_plane < best_t)
            best_t = np.where(closer, t_plane, best_t)
            best_cos = np.where(closer, np.abs(dz), best_cos)
            best_refl = np.where(closer, refl_plane, best_refl)
            best_surface = np.where(closer, code, best_surface)

        if circles is not None and circles.count:
            t_c, cos_c, m_c = _cast_cylinders(o, d, circles)
            closer = t_c < best_t
            best_t = np.where(closer, t_c, best_t)
            best_cos = np.where(closer, cos_c, best_cos)
            best_refl = np.where(closer, circles.reflectivity[m_c], best_refl)
            best_surface = np.where(closer, OBSTACLE_SURFACE_BASE - m_c, best_surface)
        return best_t, best_cos, best_refl, best_surface


def _rectangle_bboxes(
    ledges: list[
        tuple[FloatArray, FloatArray, FloatArray, float, float, float, float, float, tuple[int, int, int]]
    ],
) -> FloatArray:
    """Bounding boxes (L, 4) of horizontal rectangles given by corner, axes and extents."""
    boxes = np.empty((len(ledges), 4))
    for k, (corner, along, across, length, depth, *_rest) in enumerate(ledges):
        pts = np.array(
            [
                corner,
                corner + along * length,
                corner + across * depth,
                corner + along * length + across * depth,
            ]
        )
        boxes[k] = (*pts.min(axis=0), *pts.max(axis=0))
    return boxes


def _in_fan(d2: FloatArray, points: FloatArray) -> NDArray[np.bool_]:
    """Which shapes, given by points (S, P, 2) relative to the rays' common origin, the fan may meet.

    The fan is the range of horizontal directions ``d2``; a shape's angular extent is that of its
    points. Everything is kept when the fan is too wide to test.
    """
    mean = d2.sum(axis=0)
    norm = float(np.hypot(mean[0], mean[1]))
    if norm < 1e-9:
        return np.ones(points.shape[0], dtype=bool)
    axis = mean / norm
    rays = _fan_angles(axis, d2)
    fan_lo, fan_hi = float(rays.min()), float(rays.max())
    if fan_hi - fan_lo > 0.9 * np.pi:
        return np.ones(points.shape[0], dtype=bool)
    angles = _fan_angles(axis, points)  # (S, P)
    face_lo, face_hi = angles.min(axis=1), angles.max(axis=1)
    # An extent wider than π wraps round behind the origin. A segment (two points) then covers
    # [hi, π] ∪ [−π, lo]; a shape of more points may surround the origin, so it is kept.
    wraps = face_hi - face_lo > np.pi
    overlap = (face_hi >= fan_lo - 1e-9) & (face_lo <= fan_hi + 1e-9)
    if points.shape[1] == 2:
        wrapped_overlap = (fan_hi >= face_hi - 1e-9) | (fan_lo <= face_lo + 1e-9)
    else:
        wrapped_overlap = np.ones(points.shape[0], dtype=bool)
    return np.where(wraps, wrapped_overlap, overlap)


def _fan_angles(axis: FloatArray, vectors: FloatArray) -> FloatArray:
    """Signed angles (radians) of 2D ``vectors`` from the unit ``axis``."""
    return np.arctan2(axis[0] * vectors[..., 1] - axis[1] * vectors[..., 0], vectors[..., :2] @ axis)


def _cast_cylinders(
    o: FloatArray, d: FloatArray, circles: Cylinders
) -> tuple[FloatArray, FloatArray, IntArray]:
    """First entry of each ray into any cylinder: (range, |cos incidence|, cylinder index)."""
    n = o.shape[0]
    t_first = np.full(n, np.inf)
    cos_first = np.zeros(n)
    m_first = np.zeros(n, dtype=np.int64)
    rel_x = o[:, 0:1] - circles.centres[:, :, 0]  # (N, M)
    rel_y = o[:, 1:2] - circles.centres[:, :, 1]
    dx, dy = d[:, 0:1], d[:, 1:2]
    half_b = rel_x * dx + rel_y * dy
    c = rel_x * rel_x + rel_y * rel_y - circles.radius**2
    a = dx * dx + dy * dy
    disc = half_b * half_b - a * c
    # Only rays heading towards a cylinder they start outside of and whose line crosses it.
    ray, m = np.nonzero((disc > 0.0) & (half_b < 0.0) & (c > 0.0) & (a > 1e-12))
    if ray.size == 0:
        return t_first, cos_first, m_first
    t = (-half_b[ray, m] - np.sqrt(disc[ray, m])) / a[ray, 0]
    z = o[ray, 2] + t * d[ray, 2]
    inside = (z >= circles.z_min[m]) & (z <= circles.z_max[m])
    ray, m, t = ray[inside], m[inside], t[inside]
    # Keep the nearest cylinder of each ray: sort by range, then the first entry per ray wins.
    order = np.lexsort((t, ray))
    ray, m, t = ray[order], m[order], t[order]
    first = np.ones(ray.size, dtype=bool)
    first[1:] = ray[1:] != ray[:-1]
    ray, m, t = ray[first], m[first], t[first]
    hit_x = rel_x[ray, m] + t * d[ray, 0]
    hit_y = rel_y[ray, m] + t * d[ray, 1]
    t_first[ray] = t
    cos_first[ray] = np.abs(hit_x * d[ray, 0] + hit_y * d[ray, 1]) / circles.radius[m]
    m_first[ray] = m
    return t_first, cos_first, m_first


def _is_joint(point: FloatArray, own: int, ends: list[tuple[FloatArray, FloatArray]]) -> bool:
    """Whether another slab ends (or starts) at ``point``."""
    for j, (a, b) in enumerate(ends):
        if j == own:
            continue
        if np.linalg.norm(a - point) < _JOINT_TOLERANCE_M or np.linalg.norm(b - point) < _JOINT_TOLERANCE_M:
            return True
    return False
