"""The ray caster's inner loop compiled (numba): every ray against the world's faces, the ledges
inside their openings, and the floor and ceiling, in one pass (``AVAILABLE`` is False without
numba, and geometry.py then casts with its numpy formulation).

The numpy caster forms (rays × faces) matrices per chunk of 2048 rays: for a 320 × 240 camera
frame that is ~40 chunks of a dozen temporaries each, ~60 ms a frame. Here each ray walks the
candidate faces of its chunk (those within reach of the chunk's origins and seen from the front by
at least one of them, the numpy caster's broad phase) and keeps the nearest hit. The nearest hit
of each ray is the same as the numpy caster's: ties go to the first candidate as with argmin, and
every comparison is the same; ranges agree to rounding (the numpy caster's matrix products may
fuse multiply and add).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from roverscan.compiled import AVAILABLE, compile_kernel

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]

NO_SURFACE = -1
FLOOR_SURFACE = -2
CEILING_SURFACE = -3
OBSTACLE_SURFACE_BASE = -100
LEDGE_SURFACE_BASE = -100_000


def _angle(axis_x: float, axis_y: float, x: float, y: float) -> float:
    """Signed angle (radians) of the vector (x, y) from the unit axis."""
    return math.atan2(axis_x * y - axis_y * x, x * axis_x + y * axis_y)


def _fan(d: FloatArray, start: int, stop: int) -> FloatArray:
    """The horizontal fan of rays ``start``–``stop``: (width, axis x, axis y, lowest and highest
    angle from the axis); width 2π when the rays have no common direction."""
    sum_x, sum_y = 0.0, 0.0
    for i in range(start, stop):
        sum_x += d[i, 0]
        sum_y += d[i, 1]
    norm = math.hypot(sum_x, sum_y)
    out = np.zeros(5)
    out[0] = 2.0 * np.pi
    if norm < 1e-9:
        return out
    axis_x, axis_y = sum_x / norm, sum_y / norm
    lo, hi = np.inf, -np.inf
    for i in range(start, stop):
        a = _angle(axis_x, axis_y, d[i, 0], d[i, 1])
        lo = min(lo, a)
        hi = max(hi, a)
    out[0], out[1], out[2], out[3], out[4] = hi - lo, axis_x, axis_y, lo, hi
    return out


def _cast_static(
    o: FloatArray,
    d: FloatArray,
    chunk: int,
    reach: float,
    p0: FloatArray,
    e: FloatArray,
    n: FloatArray,
    length: FloatArray,
    z0: FloatArray,
    z1: FloatArray,
    openings: FloatArray,
    opening_count: IntArray,
    reflectivity: FloatArray,
    bbox: FloatArray,
    offset: FloatArray,
    e_offset: FloatArray,
    ledge_corner: FloatArray,
    ledge_along: FloatArray,
    ledge_across: FloatArray,
    ledge_length: FloatArray,
    ledge_depth: FloatArray,
    ledge_z: FloatArray,
    ledge_facing: FloatArray,
    ledge_reflectivity: FloatArray,
    ledge_bbox: FloatArray,
    floor_z: float,
    ceiling_z: float,
    floor_reflectivity: float,
    ceiling_reflectivity: float,
    best_t: FloatArray,
    best_cos: FloatArray,
    best_refl: FloatArray,
    best_surface: IntArray,
) -> None:
    """Fill ``best_*`` (range, |cos incidence|, reflectivity, surface code) for every ray."""
    count = o.shape[0]
    n_faces = p0.shape[0]
    n_ledges = ledge_z.shape[0]
    candidates = np.empty(n_faces, dtype=np.int64)
    ledges = np.empty(n_ledges, dtype=np.int64)
    for start in range(0, count, chunk):
        stop = min(start + chunk, count)
        lo_x, lo_y, hi_x, hi_y = np.inf, np.inf, -np.inf, -np.inf
        for i in range(start, stop):
            lo_x = min(lo_x, o[i, 0])
            lo_y = min(lo_y, o[i, 1])
            hi_x = max(hi_x, o[i, 0])
            hi_y = max(hi_y, o[i, 1])
        # Broad phase: faces within reach of the origins' box and in front of one of its corners.
        n_cand = 0
        for f in range(n_faces):
            if not (
                bbox[f, 0] <= hi_x + reach
                and bbox[f, 2] >= lo_x - reach
                and bbox[f, 1] <= hi_y + reach
                and bbox[f, 3] >= lo_y - reach
            ):
                continue
            seen = max(
                max(lo_x * n[f, 0] + lo_y * n[f, 1], lo_x * n[f, 0] + hi_y * n[f, 1]),
                max(hi_x * n[f, 0] + lo_y * n[f, 1], hi_x * n[f, 0] + hi_y * n[f, 1]),
            )
            if seen > offset[f]:
                candidates[n_cand] = f
                n_cand += 1
        n_led = 0
        for q in range(n_ledges):
            if (
                ledge_bbox[q, 0] <= hi_x + reach
                and ledge_bbox[q, 2] >= lo_x - reach
                and ledge_bbox[q, 1] <= hi_y + reach
                and ledge_bbox[q, 3] >= lo_y - reach
            ):
                ledges[n_led] = q
                n_led += 1
        if max(hi_x - lo_x, hi_y - lo_y) < 1e-6:
            # One origin (a camera frame): keep what overlaps the fan of the chunk's directions.
            fan = _fan(d, start, stop)
            if fan[0] < 0.9 * np.pi:
                axis_x, axis_y, fan_lo, fan_hi = fan[1], fan[2], fan[3], fan[4]
                kept = 0
                for c in range(n_cand):
                    f = candidates[c]
                    sx, sy = p0[f, 0] - lo_x, p0[f, 1] - lo_y
                    a0 = _angle(axis_x, axis_y, sx, sy)
                    a1 = _angle(axis_x, axis_y, sx + e[f, 0] * length[f], sy + e[f, 1] * length[f])
                    face_lo, face_hi = min(a0, a1), max(a0, a1)
                    if face_hi - face_lo > np.pi:  # the face wraps round behind the origin
                        overlap = fan_hi >= face_hi - 1e-9 or fan_lo <= face_lo + 1e-9
                    else:
                        overlap = face_hi >= fan_lo - 1e-9 and face_lo <= fan_hi + 1e-9
                    if overlap:
                        candidates[kept] = f
                        kept += 1
                n_cand = kept
                kept = 0
                for c in range(n_led):
                    q = ledges[c]
                    face_lo, face_hi = np.inf, -np.inf
                    for corner in range(4):
                        x = ledge_corner[q, 0] - lo_x
                        y = ledge_corner[q, 1] - lo_y
                        if corner == 1 or corner == 3:
                            x += ledge_along[q, 0] * ledge_length[q]
                            y += ledge_along[q, 1] * ledge_length[q]
                        if corner >= 2:
                            x += ledge_across[q, 0] * ledge_depth[q]
                            y += ledge_across[q, 1] * ledge_depth[q]
                        a = _angle(axis_x, axis_y, x, y)
                        face_lo, face_hi = min(face_lo, a), max(face_hi, a)
                    # A rectangle spanning more than π may surround the origin: kept.
                    if face_hi - face_lo > np.pi or (face_hi >= fan_lo - 1e-9 and face_lo <= fan_hi + 1e-9):
                        ledges[kept] = q
                        kept += 1
                n_led = kept
        for i in range(start, stop):
            ox, oy, oz = o[i, 0], o[i, 1], o[i, 2]
            dx, dy, dz = d[i, 0], d[i, 1], d[i, 2]
            t_best = np.inf
            cos_best = 0.0
            refl_best = 0.0
            surface_best = NO_SURFACE
            for c in range(n_cand):
                f = candidates[c]
                approach = dx * n[f, 0] + dy * n[f, 1]
                if not approach < 0.0:
                    continue
                ahead = ox * n[f, 0] + oy * n[f, 1] - offset[f]
                t = ahead / -approach
                if not (t > 0.0 and t < t_best):
                    continue
                along = ox * e[f, 0] + oy * e[f, 1] - e_offset[f] + t * (dx * e[f, 0] + dy * e[f, 1])
                half_length = length[f] / 2.0
                if not abs(along - half_length) <= half_length:
                    continue
                z = oz + t * dz
                if not abs(z - (z1[f] + z0[f]) / 2.0) <= (z1[f] - z0[f]) / 2.0:
                    continue
                through = False
                for k in range(opening_count[f]):
                    if (
                        along > openings[f, k, 0]
                        and along < openings[f, k, 1]
                        and z > openings[f, k, 2]
                        and z < openings[f, k, 3]
                    ):
                        through = True
                        break
                if through:
                    continue
                t_best = t
                cos_best = -approach
                refl_best = reflectivity[f]
                surface_best = f
            if abs(dz) > 1e-9:
                t_ledge = np.inf
                ledge_best = -1
                for c in range(n_led):
                    q = ledges[c]
                    if not dz * ledge_facing[q] < 0.0:
                        continue
                    t = (ledge_z[q] - oz) / dz
                    if not (t > 0.0 and t < t_ledge):
                        continue
                    rel_x = ox + t * dx - ledge_corner[q, 0]
                    rel_y = oy + t * dy - ledge_corner[q, 1]
                    along = rel_x * ledge_along[q, 0] + rel_y * ledge_along[q, 1]
                    across = rel_x * ledge_across[q, 0] + rel_y * ledge_across[q, 1]
                    half_length = ledge_length[q] / 2.0
                    half_depth = ledge_depth[q] / 2.0
                    if abs(along - half_length) <= half_length and abs(across - half_depth) <= half_depth:
                        t_ledge = t
                        ledge_best = q
                if ledge_best >= 0 and t_ledge < t_best:
                    t_best = t_ledge
                    cos_best = abs(dz)
                    refl_best = ledge_reflectivity[ledge_best]
                    surface_best = LEDGE_SURFACE_BASE - ledge_best
            if dz < -1e-12:
                t = (floor_z - oz) / dz
                if t >= 0.0 and t < t_best:
                    t_best = t
                    cos_best = abs(dz)
                    refl_best = floor_reflectivity
                    surface_best = FLOOR_SURFACE
            if dz > 1e-12:
                t = (ceiling_z - oz) / dz
                if t >= 0.0 and t < t_best:
                    t_best = t
                    cos_best = abs(dz)
                    refl_best = ceiling_reflectivity
                    surface_best = CEILING_SURFACE
            best_t[i] = t_best
            best_cos[i] = cos_best
            best_refl[i] = refl_best
            best_surface[i] = surface_best


def _cast_cylinders(
    o: FloatArray,
    d: FloatArray,
    centres: FloatArray,
    radius: FloatArray,
    z_min: FloatArray,
    z_max: FloatArray,
    reflectivity: FloatArray,
    best_t: FloatArray,
    best_cos: FloatArray,
    best_refl: FloatArray,
    best_surface: IntArray,
) -> None:
    """Where a ray enters a moving cylinder (centre ``centres[i, m]`` for ray i) nearer than its
    ``best_t``, the cylinder replaces the hit (surface OBSTACLE_SURFACE_BASE − m)."""
    for i in range(o.shape[0]):
        dx, dy = d[i, 0], d[i, 1]
        a = dx * dx + dy * dy
        if not a > 1e-12:
            continue
        t_first = np.inf
        m_first = -1
        for m in range(radius.shape[0]):
            rel_x = o[i, 0] - centres[i, m, 0]
            rel_y = o[i, 1] - centres[i, m, 1]
            half_b = rel_x * dx + rel_y * dy
            c = rel_x * rel_x + rel_y * rel_y - radius[m] * radius[m]
            disc = half_b * half_b - a * c
            # Only rays heading towards a cylinder they start outside of and whose line crosses it.
            if not (disc > 0.0 and half_b < 0.0 and c > 0.0):
                continue
            t = (-half_b - math.sqrt(disc)) / a
            z = o[i, 2] + t * d[i, 2]
            if z >= z_min[m] and z <= z_max[m] and t < t_first:
                t_first = t
                m_first = m
        if m_first >= 0 and t_first < best_t[i]:
            hit_x = o[i, 0] - centres[i, m_first, 0] + t_first * dx
            hit_y = o[i, 1] - centres[i, m_first, 1] + t_first * dy
            best_t[i] = t_first
            best_cos[i] = abs(hit_x * dx + hit_y * dy) / radius[m_first]
            best_refl[i] = reflectivity[m_first]
            best_surface[i] = OBSTACLE_SURFACE_BASE - m_first


if AVAILABLE:
    _cast_cylinders = compile_kernel(_cast_cylinders)
    _angle = compile_kernel(_angle)
    _fan = compile_kernel(_fan)
    _cast_static = compile_kernel(_cast_static)

cast_static = _cast_static
cast_cylinders = _cast_cylinders
