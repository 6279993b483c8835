"""The camera's shading compiled (numba): each hit's surface colour × procedural texture ×
incidence light in one loop over the pixels (``AVAILABLE`` is False without numba, and camera.py
then shades with its numpy formulation, the reference: the same arithmetic in the same order, so
the frames are the same bit for bit).

As numpy expressions the shading of a 320 × 240 frame took ~28 ms (masks, fancy indexing and
hashes over every surface kind), half of a frame's rendering once the ray caster was compiled.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from roverscan.compiled import AVAILABLE, compile_kernel
from roverscan.sim.cast_kernel import (
    CEILING_SURFACE,
    FLOOR_SURFACE,
    LEDGE_SURFACE_BASE,
    OBSTACLE_SURFACE_BASE,
)

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


def _cell_hash(ix: int, iy: int, salt: int) -> float:
    """camera._cell_hash for one cell."""
    h = (
        (np.uint64(ix) * np.uint64(73856093))
        ^ (np.uint64(iy) * np.uint64(19349663))
        ^ (np.uint64(salt) * np.uint64(83492791))
    )
    h = (h ^ (h >> np.uint64(13))) * np.uint64(0x5BD1E995)
    h ^= h >> np.uint64(15)
    return float(h & np.uint64(0xFFFFFF)) / float(0x1000000)


def _grid(x: float, y: float, cell: float, line_width: float, salt: int) -> float:
    """camera._grid_texture for one point."""
    if np.mod(x, cell) < line_width or np.mod(y, cell) < line_width:
        return 0.5
    return 0.85 + 0.25 * _cell_hash(math.floor(x / cell), math.floor(y / cell), salt)


def _shade(
    surface: IntArray,
    point: FloatArray,
    cos_incidence: FloatArray,
    hit_range: FloatArray,
    e: FloatArray,
    n: FloatArray,
    kind: IntArray,
    colour: FloatArray,
    ledge_colour: FloatArray,
    obstacle_colour: FloatArray,
    floor_colour: FloatArray,
    ceiling_colour: FloatArray,
    nothing: FloatArray,
    pillar_kind: int,
    rgb: FloatArray,
) -> None:
    """Fill ``rgb`` (N, 3) with camera.shade_hits' colours (``obstacle_colour`` empty: none given)."""
    for i in range(surface.shape[0]):
        s = surface[i]
        x, y, z = point[i, 0], point[i, 1], point[i, 2]
        if math.isnan(x):
            x = 0.0
        if math.isnan(y):
            y = 0.0
        if math.isnan(z):
            z = 0.0
        r, g, b = nothing[0], nothing[1], nothing[2]
        if s >= 0:
            along = x * e[s, 0] + y * e[s, 1]
            if kind[s] == pillar_kind:
                texture = 0.8 + 0.35 * _cell_hash(math.floor(along / 0.05), math.floor(z / 0.05), s)
            else:
                offset = x * n[s, 0] + y * n[s, 1]
                line = int(np.rint(offset * 20.0)) * 7919 + int(np.rint(e[s, 0] * 1000))
                row = math.floor(z / 0.25)
                shifted = along + 0.25 * (row % 2)
                if np.mod(z, 0.25) < 0.015 or np.mod(shifted, 0.5) < 0.015:
                    texture = 0.55
                else:
                    texture = 0.82 + 0.3 * _cell_hash(math.floor(shifted / 0.5), row, line)
            r, g, b = colour[s, 0] * texture, colour[s, 1] * texture, colour[s, 2] * texture
        elif s == FLOOR_SURFACE:
            texture = _grid(x, y, 0.4, 0.012, 1)
            r, g, b = floor_colour[0] * texture, floor_colour[1] * texture, floor_colour[2] * texture
        elif s == CEILING_SURFACE:
            texture = _grid(x, y, 0.6, 0.02, 2)
            r, g, b = ceiling_colour[0] * texture, ceiling_colour[1] * texture, ceiling_colour[2] * texture
        elif s <= LEDGE_SURFACE_BASE:
            q = LEDGE_SURFACE_BASE - s
            r, g, b = ledge_colour[q, 0] * 0.9, ledge_colour[q, 1] * 0.9, ledge_colour[q, 2] * 0.9
        elif s <= OBSTACLE_SURFACE_BASE and obstacle_colour.shape[0] > 0:
            m = OBSTACLE_SURFACE_BASE - s
            r, g, b = obstacle_colour[m, 0], obstacle_colour[m, 1], obstacle_colour[m, 2]
        if math.isfinite(hit_range[i]):
            light = 0.55 + 0.45 * cos_incidence[i]
            r, g, b = r * light, g * light, b * light
        rgb[i, 0] = r
        rgb[i, 1] = g
        rgb[i, 2] = b


if AVAILABLE:
    _cell_hash = compile_kernel(_cell_hash)
    _grid = compile_kernel(_grid)
    _shade = compile_kernel(_shade)

shade = _shade
