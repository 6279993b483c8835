"""Compiled loops of the loop-closure search (numba; ``AVAILABLE`` is False without it, and the
callers use their numpy / scipy formulation, which gives the same numbers to rounding).

- ``scan_normals``: each return's normal from the scatter of its neighbours along the scan (the
  numpy formulation in loops.scan_normals builds (N, 7, 2) temporaries: ~0.3 ms per 180-beam
  keyframe, 0.25–0.3 s over Freiburg 079's 885 keyframes in submaps).
- ``unclosed_path``: every keyframe's shortest path to the newest along the keyframe chain, the
  accepted loops as shortcuts (Dijkstra; scipy's csgraph.dijkstra with its sparse matrix built
  per search was ~1 ms per search on the SICK logs, 0.16 s of ACES's 2.7 s).
"""

from __future__ import annotations

import heapq
import math

import numpy as np
from numpy.typing import NDArray

from roverscan.compiled import AVAILABLE, compile_kernel

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


def _scan_normals(points: FloatArray, half_window: int, max_gap_m: float) -> FloatArray:
    """loops.scan_normals in one loop over the returns (see there)."""
    count = points.shape[0]
    normals = np.full((count, 2), np.nan)
    width = 2 * half_window + 1
    patch_x = np.empty(width)
    patch_y = np.empty(width)
    near = np.empty(width, dtype=np.bool_)
    for n in range(count):
        weight = 0.0
        sum_x = 0.0
        sum_y = 0.0
        for k in range(width):
            m = n - half_window + k
            near[k] = False
            if m < 0 or m >= count:
                continue
            dx = points[m, 0] - points[n, 0]
            dy = points[m, 1] - points[n, 1]
            patch_x[k] = dx
            patch_y[k] = dy
            if math.hypot(dx, dy) <= max_gap_m:
                near[k] = True
                weight += 1.0
                sum_x += dx
                sum_y += dy
        if weight < 3:
            continue
        mean_x = sum_x / weight
        mean_y = sum_y / weight
        sxx = 0.0
        syy = 0.0
        sxy = 0.0
        for k in range(width):
            if near[k]:
                cx = patch_x[k] - mean_x
                cy = patch_y[k] - mean_y
                sxx += cx * cx
                syy += cy * cy
                sxy += cx * cy
        direction = 0.5 * math.atan2(2.0 * sxy, sxx - syy)
        normals[n, 0] = -math.sin(direction)
        normals[n, 1] = math.cos(direction)
    return normals


def _unclosed_path(steps: FloatArray, loop_first: IntArray, loop_second: IntArray, node: int) -> FloatArray:
    """Shortest path (m) from ``node`` to every node 0 … len(steps) of a chain whose link k–k+1 is
    ``steps[k]`` long, with the links ``loop_first[i]``–``loop_second[i]`` 1e-6 m long
    (Dijkstra with a binary heap)."""
    count = steps.shape[0] + 1
    # The loop links of every node, as a compressed adjacency.
    degree = np.zeros(count + 1, dtype=np.int64)
    for i in range(loop_first.shape[0]):
        degree[loop_first[i] + 1] += 1
        degree[loop_second[i] + 1] += 1
    start = np.cumsum(degree)
    fill = start[:-1].copy()
    other = np.empty(2 * loop_first.shape[0], dtype=np.int64)
    for i in range(loop_first.shape[0]):
        a = loop_first[i]
        b = loop_second[i]
        other[fill[a]] = b
        fill[a] += 1
        other[fill[b]] = a
        fill[b] += 1
    distance = np.full(count, np.inf)
    done = np.zeros(count, dtype=np.bool_)
    distance[node] = 0.0
    heap = [(0.0, node)]
    while len(heap) > 0:
        d, u = heapq.heappop(heap)
        if done[u]:
            continue
        done[u] = True
        if u > 0 and d + steps[u - 1] < distance[u - 1]:
            distance[u - 1] = d + steps[u - 1]
            heapq.heappush(heap, (distance[u - 1], u - 1))
        if u < count - 1 and d + steps[u] < distance[u + 1]:
            distance[u + 1] = d + steps[u]
            heapq.heappush(heap, (distance[u + 1], u + 1))
        for p in range(start[u], start[u + 1]):
            v = other[p]
            if d + 1e-6 < distance[v]:
                distance[v] = d + 1e-6
                heapq.heappush(heap, (distance[v], v))
    return distance


def _gaussian_field(
    cells: NDArray[np.intp], rows: int, cols: int, kernel: NDArray[np.float32]
) -> NDArray[np.float32]:
    """A likelihood field on a rows × cols grid as the largest, cell by cell, of ``kernel`` (a
    (2R + 1)² field of one occupied cell at its centre) laid at every occupied cell of ``cells``
    (N, 2: column, row); 0 farther than R cells from all of them. With a kernel that falls with the
    distance, the field's value is the kernel's at the nearest occupied cell."""
    radius = kernel.shape[0] // 2
    width = kernel.shape[0]
    field = np.zeros((rows, cols), dtype=np.float32)
    done = np.zeros((rows, cols), dtype=np.bool_)
    for k in range(cells.shape[0]):
        c = cells[k, 0]
        r = cells[k, 1]
        if done[r, c]:
            continue
        done[r, c] = True
        for a in range(width):
            rr = r - radius + a
            if rr < 0 or rr >= rows:
                continue
            for b in range(width):
                cc = c - radius + b
                if 0 <= cc < cols and kernel[a, b] > field[rr, cc]:
                    field[rr, cc] = kernel[a, b]
    return field


def _nearest_k(points: FloatArray, queries: NDArray[np.intp], k: int, cell_size: float) -> NDArray[np.int64]:
    """The ``k`` nearest of ``points`` (N, 2; k ≤ N) to each point ``queries`` names, nearest first
    (equal squared distances by index), as scipy's cKDTree.query(points[queries], k) finds them:
    the points bucketed in square cells of ``cell_size``, each query searching rings of cells
    outwards until no cell farther out can hold a nearer point than its k-th."""
    count = points.shape[0]
    x0 = points[0, 0]
    y0 = points[0, 1]
    x1 = x0
    y1 = y0
    for i in range(count):
        x0 = min(x0, points[i, 0])
        y0 = min(y0, points[i, 1])
        x1 = max(x1, points[i, 0])
        y1 = max(y1, points[i, 1])
    cols = int((x1 - x0) / cell_size) + 1
    rows = int((y1 - y0) / cell_size) + 1
    cell_of = np.empty(count, dtype=np.int64)
    starts = np.zeros(rows * cols + 1, dtype=np.int64)
    for i in range(count):
        c = min(int((points[i, 0] - x0) / cell_size), cols - 1)
        r = min(int((points[i, 1] - y0) / cell_size), rows - 1)
        cell_of[i] = r * cols + c
        starts[cell_of[i] + 1] += 1
    for j in range(rows * cols):
        starts[j + 1] += starts[j]
    members = np.empty(count, dtype=np.int64)
    filled = starts[:-1].copy()
    for i in range(count):  # in index order within every cell
        members[filled[cell_of[i]]] = i
        filled[cell_of[i]] += 1
    result = np.empty((queries.shape[0], k), dtype=np.int64)
    best_d = np.empty(k)
    best_i = np.empty(k, dtype=np.int64)
    for q in range(queries.shape[0]):
        qx = points[queries[q], 0]
        qy = points[queries[q], 1]
        qc = min(int((qx - x0) / cell_size), cols - 1)
        qr = min(int((qy - y0) / cell_size), rows - 1)
        found = 0
        ring = 0
        while True:
            for r in range(qr - ring, qr + ring + 1):
                if r < 0 or r >= rows:
                    continue
                edge_row = r == qr - ring or r == qr + ring
                step = 1 if edge_row else 2 * ring
                c = qc - ring
                while c <= qc + ring:
                    if 0 <= c < cols:
                        cell = r * cols + c
                        for m in range(starts[cell], starts[cell + 1]):
                            i = members[m]
                            dx = points[i, 0] - qx
                            dy = points[i, 1] - qy
                            d = dx * dx + dy * dy
                            if found < k:
                                j = found
                                found += 1
                            elif d < best_d[k - 1] or (d == best_d[k - 1] and i < best_i[k - 1]):
                                j = k - 1
                            else:
                                continue
                            while j > 0 and (best_d[j - 1] > d or (best_d[j - 1] == d and best_i[j - 1] > i)):
                                best_d[j] = best_d[j - 1]
                                best_i[j] = best_i[j - 1]
                                j -= 1
                            best_d[j] = d
                            best_i[j] = i
                    if step == 0:
                        break
                    c += step
            # Every point outside the rings searched lies beyond the nearest edge of their block.
            reach = min(
                qx - (x0 + (qc - ring) * cell_size),
                x0 + (qc + ring + 1) * cell_size - qx,
                qy - (y0 + (qr - ring) * cell_size),
                y0 + (qr + ring + 1) * cell_size - qy,
            )
            covers = qc - ring <= 0 and qr - ring <= 0 and qc + ring >= cols - 1 and qr + ring >= rows - 1
            if covers or (found == k and reach > 0.0 and best_d[k - 1] < reach * reach):
                break
            ring += 1
        for j in range(k):
            result[q, j] = best_i[j]
    return result


def _submap_returns(
    points: FloatArray,
    normals: FloatArray,
    starts: IntArray,
    frames: FloatArray,
    frame_cosines: FloatArray,
    frame_sines: FloatArray,
    turn_cosines: FloatArray,
    turn_sines: FloatArray,
) -> tuple[FloatArray, FloatArray]:
    """loops.submap_points and loops.submap_normals in one loop over the members' returns: member
    m's returns points[starts[m] : starts[m + 1]] moved by frames[m] (its cosine and sine given, as
    numpy computes them; se2.transform_points' arithmetic), their normals rotated by its turn
    (likewise)."""
    count = points.shape[0]
    moved = np.empty((count, 2))
    rotated = np.empty((count, 2))
    for m in range(frames.shape[0]):
        c = frame_cosines[m]
        s = frame_sines[m]
        ct = turn_cosines[m]
        st = turn_sines[m]
        for i in range(starts[m], starts[m + 1]):
            px = points[i, 0]
            py = points[i, 1]
            moved[i, 0] = frames[m, 0] + c * px - s * py
            moved[i, 1] = frames[m, 1] + s * px + c * py
            nx = normals[i, 0]
            ny = normals[i, 1]
            rotated[i, 0] = ct * nx - st * ny
            rotated[i, 1] = st * nx + ct * ny
    return moved, rotated


def _cell_index(
    points: FloatArray, origin_x: float, origin_y: float, cell_size: float
) -> tuple[IntArray, IntArray, IntArray, int, int]:
    """loops._cell_index's buckets in compiled loops: the points' cells of side ``cell_size`` from
    the origin (np.floor of the same quotients), their ids row · columns + column, the points in
    id order (a stable counting sort: equal ids in index order, as a stable argsort gives them),
    the occupied ids (sorted) with where each one's run starts; with the columns and rows."""
    count = points.shape[0]
    cols_of = np.empty(count, dtype=np.int64)
    rows_of = np.empty(count, dtype=np.int64)
    columns = 0
    rows = 0
    for i in range(count):
        cols_of[i] = np.int64(np.floor((points[i, 0] - origin_x) / cell_size))
        rows_of[i] = np.int64(np.floor((points[i, 1] - origin_y) / cell_size))
        columns = max(columns, cols_of[i])
        rows = max(rows, rows_of[i])
    columns += 2
    rows += 2
    flat = rows_of * columns + cols_of
    counts = np.zeros(rows * columns + 1, dtype=np.int64)
    for i in range(count):
        counts[flat[i] + 1] += 1
    occupied = 0
    for j in range(rows * columns):
        if counts[j + 1] > 0:
            occupied += 1
        counts[j + 1] += counts[j]
    order = np.empty(count, dtype=np.int64)
    filled = counts[:-1].copy()
    for i in range(count):
        order[filled[flat[i]]] = i
        filled[flat[i]] += 1
    ids = np.empty(occupied, dtype=np.int64)
    starts = np.empty(occupied + 1, dtype=np.int64)
    k = 0
    for j in range(rows * columns):
        if counts[j + 1] > counts[j]:
            ids[k] = j
            starts[k] = counts[j]
            k += 1
    starts[occupied] = count
    return ids, starts, order, columns, rows


if AVAILABLE:
    _scan_normals = compile_kernel(_scan_normals)
    _unclosed_path = compile_kernel(_unclosed_path)
    _gaussian_field = compile_kernel(_gaussian_field)
    _nearest_k = compile_kernel(_nearest_k)
    _submap_returns = compile_kernel(_submap_returns)
    _cell_index = compile_kernel(_cell_index)

scan_normals = _scan_normals
unclosed_path = _unclosed_path
gaussian_field = _gaussian_field
nearest_k = _nearest_k
submap_returns = _submap_returns
cell_index = _cell_index
