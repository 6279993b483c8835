"""Compiled inner loops of the scan matcher (numba), with the numpy formulation as the reference.

The Gauss-Newton step of Kohlbrecher et al. 2011 (eq. 1–3 bilinear map value and gradient,
eq. 5 the scan moved by the pose, eq. 10–11 the Hessian and Jacobian) reads the map at every
return 10–15 times per scan. As numpy array expressions that is ~25 temporaries per read and the
interpreter's overhead dominates (≈ 70 µs per read of 330 returns); fused into one loop over the
returns it is a few µs. ``gauss_newton_level`` runs all iterations of one map level without
returning to Python. Measured on the simulated academic block (1345 scans): front end CPU
2.6 s → see docs/slam.md.

``AVAILABLE`` is False where numba is not installed (the agent side); the matcher then uses its
numpy formulation, which gives the same poses to rounding.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from roverscan.compiled import AVAILABLE, compile_kernel

FloatArray = NDArray[np.float64]


def _hessian(
    probability: NDArray[np.float32],
    origin_x: float,
    origin_y: float,
    resolution: float,
    points: FloatArray,
    x: float,
    y: float,
    yaw: float,
    weights: FloatArray,
    hessian: FloatArray,
    rhs: FloatArray,
) -> float:
    """H (eq. 10) and Σ w [∇M ∂S/∂ξ]ᵀ [1 − M] (eq. 9) at pose (x, y, yaw) into ``hessian`` and
    ``rhs``; returns Σ [1 − M]². Points outside the grid read as unknown (0.5), no gradient."""
    rows, cols = probability.shape
    c = math.cos(yaw)
    s = math.sin(yaw)
    for a in range(3):
        rhs[a] = 0.0
        for b in range(3):
            hessian[a, b] = 0.0
    squared = 0.0
    for i in range(points.shape[0]):
        sx = points[i, 0]
        sy = points[i, 1]
        u = (x + c * sx - s * sy - origin_x) / resolution - 0.5  # eq. 5, in cells
        v = (y + s * sx + c * sy - origin_y) / resolution - 0.5
        c0 = math.floor(u)
        r0 = math.floor(v)
        m = 0.5
        gx = 0.0
        gy = 0.0
        if c0 >= 0 and r0 >= 0 and c0 < cols - 1 and r0 < rows - 1:
            ci = int(c0)
            ri = int(r0)
            fu = u - c0
            fv = v - r0
            p00 = probability[ri, ci]
            p01 = probability[ri, ci + 1]
            p10 = probability[ri + 1, ci]
            p11 = probability[ri + 1, ci + 1]
            bottom = p01 - p00
            top = p11 - p10
            lower = p00 + fu * bottom
            m = lower + fv * (p10 + fu * top - lower)  # eq. 1
            gx = (bottom + fv * (top - bottom)) / resolution  # eq. 2
            gy = (p10 - p00 + fu * (top - bottom)) / resolution  # eq. 3
        residual = 1.0 - m
        squared += residual * residual
        j0 = gx  # eq. 11
        j1 = gy
        j2 = gx * (-s * sx - c * sy) + gy * (c * sx - s * sy)
        w = weights[i]
        wj0 = w * j0
        wj1 = w * j1
        wj2 = w * j2
        hessian[0, 0] += wj0 * j0
        hessian[0, 1] += wj0 * j1
        hessian[0, 2] += wj0 * j2
        hessian[1, 1] += wj1 * j1
        hessian[1, 2] += wj1 * j2
        hessian[2, 2] += wj2 * j2
        rhs[0] += wj0 * residual
        rhs[1] += wj1 * residual
        rhs[2] += wj2 * residual
    hessian[1, 0] = hessian[0, 1]
    hessian[2, 0] = hessian[0, 2]
    hessian[2, 1] = hessian[1, 2]
    return squared


def _pose_scores(
    probability: NDArray[np.float32],
    origin_x: float,
    origin_y: float,
    resolution: float,
    points: FloatArray,
    weights: FloatArray,
    poses: FloatArray,
    scores: FloatArray,
) -> None:
    """Σ w·M (eq. 1, bilinear) of the returns ``points`` placed at each of ``poses`` (K, 3) into
    ``scores`` (K,): the correlative search's reading of a map level. Outside the grid reads 0.5."""
    rows, cols = probability.shape
    for k in range(poses.shape[0]):
        x = poses[k, 0]
        y = poses[k, 1]
        c = math.cos(poses[k, 2])
        s = math.sin(poses[k, 2])
        total = 0.0
        for i in range(points.shape[0]):
            sx = points[i, 0]
            sy = points[i, 1]
            u = (x + c * sx - s * sy - origin_x) / resolution - 0.5
            v = (y + s * sx + c * sy - origin_y) / resolution - 0.5
            c0 = math.floor(u)
            r0 = math.floor(v)
            m = 0.5
            if c0 >= 0 and r0 >= 0 and c0 < cols - 1 and r0 < rows - 1:
                ci = int(c0)
                ri = int(r0)
                fu = u - c0
                fv = v - r0
                p00 = probability[ri, ci]
                p01 = probability[ri, ci + 1]
                p10 = probability[ri + 1, ci]
                p11 = probability[ri + 1, ci + 1]
                lower = p00 + fu * (p01 - p00)
                m = lower + fv * (p10 + fu * (p11 - p10) - lower)
            total += weights[i] * m
        scores[k] = total


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2.0 * math.pi) - math.pi


def _gauss_newton_level(
    probability: NDArray[np.float32],
    origin_x: float,
    origin_y: float,
    resolution: float,
    points: FloatArray,
    pose: FloatArray,
    prior_pose: FloatArray,
    prior_information: FloatArray,
    residual_weight: float,
    iterations: int,
    convergence_m: float,
    convergence_rad: float,
    max_step_m: float,
    max_step_rad: float,
    weights: FloatArray,
) -> int:
    """Gauss-Newton iterations on one level, ``pose`` updated in place; the iterations done.

    Normal equations (H/σ² + Ω) Δξ = b/σ² − Ω(ξ − ξ_odo) (matcher module); Ω all zero for pure
    scan matching."""
    hessian = np.zeros((3, 3))
    rhs = np.zeros(3)
    done = 0
    for _ in range(iterations):
        _hessian(
            probability,
            origin_x,
            origin_y,
            resolution,
            points,
            pose[0],
            pose[1],
            pose[2],
            weights,
            hessian,
            rhs,
        )
        done += 1
        error = pose - prior_pose
        error[2] = _wrap(error[2])
        normal = residual_weight * hessian + prior_information
        b = residual_weight * rhs - prior_information @ error
        damping = 1e-9 * (normal[0, 0] + normal[1, 1] + normal[2, 2]) + 1e-12
        for a in range(3):
            normal[a, a] += damping
        step = np.linalg.solve(normal, b)
        translation = math.hypot(step[0], step[1])
        if translation > max_step_m:
            step[0] *= max_step_m / translation
            step[1] *= max_step_m / translation
        step[2] = min(max(step[2], -max_step_rad), max_step_rad)
        pose[0] += step[0]
        pose[1] += step[1]
        pose[2] = _wrap(pose[2] + step[2])
        if abs(step[0]) < convergence_m and abs(step[1]) < convergence_m and abs(step[2]) < convergence_rad:
            break
    return done


def _match_levels(
    finest: NDArray[np.float32],
    middle: NDArray[np.float32],
    coarsest: NDArray[np.float32],
    levels: int,
    origins: FloatArray,
    resolutions: FloatArray,
    points: FloatArray,
    pose: FloatArray,
    prior_pose: FloatArray,
    prior_information: FloatArray,
    residual_weight: float,
    iterations_coarse: int,
    iterations_finest: int,
    convergence_m: float,
    convergence_rad: float,
    max_step_m: float,
    max_step_rad: float,
    weights: FloatArray,
    hessian: FloatArray,
) -> int:
    """matcher._match_compiled's levels in one call (up to three: ``finest``, ``middle``,
    ``coarsest`` the probabilities of levels 0, 1, 2, the unused ones any array): _gauss_newton_level
    on every level, coarsest first, ``pose`` updated in place, then the finest level's scan
    Hessian at the solution into ``hessian``; the iterations done."""
    done = 0
    for level in range(levels - 1, -1, -1):
        probability = finest if level == 0 else middle if level == 1 else coarsest
        done += _gauss_newton_level(
            probability,
            origins[level, 0],
            origins[level, 1],
            resolutions[level],
            points,
            pose,
            prior_pose,
            prior_information,
            residual_weight,
            iterations_finest if level == 0 else iterations_coarse,
            convergence_m,
            convergence_rad,
            max_step_m,
            max_step_rad,
            weights,
        )
    _hessian(
        finest,
        origins[0, 0],
        origins[0, 1],
        resolutions[0],
        points,
        pose[0],
        pose[1],
        pose[2],
        weights,
        hessian,
        np.zeros(3),
    )
    return done


def _update_cells(
    log_odds: NDArray[np.float32],
    probability: NDArray[np.float32],
    fan: NDArray[np.uint8],
    fan_words: NDArray[np.uint64],
    row0: int,
    col0: int,
    hit_cells: NDArray[np.intp],
    log_odds_free: float,
    log_odds_occupied: float,
    limit: float,
    probability_too: bool,
) -> None:
    """Hector's map update of one scan: every cell hit by a return gets ``log_odds_occupied`` once,
    every other cell of the rasterised free fan (``fan`` = 1, its window at row0, col0) gets
    ``log_odds_free``; clamped to ±limit, the probability kept in step (unless not
    ``probability_too``: a map being rebuilt computes its probabilities once at the end).

    ``fan_words`` is ``fan`` seen as 64-bit words (its rows padded to a multiple of 8 cells,
    :func:`fan_mask`): a fan fills a minority of its box (an ACES corridor's 25 m fan ~15 %), and
    the eight cells of a zero word are passed over in one test. Every word is left zero (the
    hit cells' marks included), so the caller can use the mask again for the next fan.

    A free cell's probability follows from its old one without an exponential: with p = 1/(1+e^−l),
    p' = 1/(1+e^−(l+l_free)) = p / (p + (1 − p)·e^−l_free) (the exponentials were ~⅓ of the
    update's time); a clamped cell takes the probability of −limit."""
    for k in range(hit_cells.shape[0]):
        r = hit_cells[k, 1]
        c = hit_cells[k, 0]
        if fan[r - row0, c - col0] == 2:
            continue
        fan[r - row0, c - col0] = 2
        value = min(log_odds[r, c] + log_odds_occupied, limit)
        log_odds[r, c] = value
        if probability_too:
            probability[r, c] = 1.0 / (1.0 + math.exp(-value))
    shrink = math.exp(-log_odds_free)
    floor_probability = 1.0 / (1.0 + math.exp(limit))
    for i in range(fan.shape[0]):
        fan_row = fan[i]
        words_row = fan_words[i]
        log_odds_row = log_odds[row0 + i]
        probability_row = probability[row0 + i]
        for w in range(words_row.shape[0]):
            if words_row[w] == 0:
                continue
            for j in range(8 * w, 8 * w + 8):
                if fan_row[j] != 1:
                    continue
                value = log_odds_row[col0 + j] + log_odds_free
                if not probability_too:
                    log_odds_row[col0 + j] = max(value, -limit)
                elif value <= -limit:
                    log_odds_row[col0 + j] = -limit
                    probability_row[col0 + j] = floor_probability
                else:
                    log_odds_row[col0 + j] = value
                    p = probability_row[col0 + j]
                    probability_row[col0 + j] = p / (p + (1.0 - p) * shrink)
            words_row[w] = 0


def _observed_log_odds(log_odds: NDArray[np.float32]) -> FloatArray:
    """The negated log-odds −l of every observed cell (l ≠ 0), in row-major order, in double
    precision: what grid.refresh_probability takes numpy's exponential of (a grid is mostly
    never-observed cells, whose probability is 0.5 without one)."""
    rows, cols = log_odds.shape
    count = 0
    for r in range(rows):
        for c in range(cols):
            if log_odds[r, c] != 0.0:
                count += 1
    values = np.empty(count)
    k = 0
    for r in range(rows):
        for c in range(cols):
            value = log_odds[r, c]
            if value != 0.0:
                values[k] = -float(value)
                k += 1
    return values


def _place_probabilities(
    log_odds: NDArray[np.float32], probability: NDArray[np.float32], observed: FloatArray
) -> None:
    """probability = 0.5 where log_odds is 0, else the next of ``observed`` (in row-major order,
    as _observed_log_odds gave them, turned into probabilities)."""
    rows, cols = log_odds.shape
    k = 0
    for r in range(rows):
        for c in range(cols):
            if log_odds[r, c] != 0.0:
                probability[r, c] = observed[k]
                k += 1
            else:
                probability[r, c] = 0.5


def _max_pool(fine: NDArray[np.float32], coarse: NDArray[np.float32], outside: float) -> None:
    """grid._max_pool in one compiled loop: each coarse cell the largest of its 2 × 2 fine cells
    (``outside`` for those past an odd edge)."""
    rows, cols = fine.shape
    for r in range(coarse.shape[0]):
        r0 = 2 * r
        for c in range(coarse.shape[1]):
            c0 = 2 * c
            best = fine[r0, c0]
            if c0 + 1 < cols:
                best = max(best, fine[r0, c0 + 1])
            else:
                best = max(best, outside)
            if r0 + 1 < rows:
                best = max(best, fine[r0 + 1, c0])
                if c0 + 1 < cols:
                    best = max(best, fine[r0 + 1, c0 + 1])
            else:
                best = max(best, outside)
            coarse[r, c] = best


def fan_mask(rows: int, columns: int) -> NDArray[np.uint8]:
    """A zeroed mask for a fan's window of ``rows`` × ``columns`` cells, its rows padded to a
    multiple of 8 cells (never drawn: the fan lies within the window) so :func:`update_cells`
    can read them eight at a time."""
    return np.zeros((rows, (columns + 7) // 8 * 8), dtype=np.uint8)


def _fan_polygons(
    sensor_x: float,
    sensor_y: float,
    endpoints: FloatArray,
    beam_order: NDArray[np.intp],
    sample_count: int,
    resolutions: FloatArray,
    origins: FloatArray,
    corners: NDArray[np.int64],
    shift: int,
) -> tuple[NDArray[np.int32], NDArray[np.intp]]:
    """_fan_outline then _fan_cells for every map level at once (level k: cells of
    ``resolutions[k]``, its grid's origin ``origins[k]``, its window's first column and row
    ``corners[k]``, each return pulled back by one of its cells): the beams' directions and
    incidences, which do not depend on the level, are computed once. The same numbers as those two
    level by level; polygons (L, M, 1, 2) and the returns' cells (L, N, 2)."""
    count = endpoints.shape[0]
    levels = resolutions.shape[0]
    beam_x = np.empty(count)
    beam_y = np.empty(count)
    incidence = np.empty(count)
    half_length = np.empty(count)
    for i in range(count):
        bx, by, length, sin_incidence = _beam_geometry(sensor_x, sensor_y, endpoints, i)
        beam_x[i] = bx
        beam_y[i] = by
        incidence[i] = max(sin_incidence, 0.1)
        half_length[i] = 0.5 * length
    polygons = np.empty((levels, sample_count + 1, 1, 2), dtype=np.int32)
    cells = np.empty((levels, count, 2), dtype=np.intp)
    outline = np.empty((sample_count + 1, 2))
    for level in range(levels):
        resolution = resolutions[level]
        for i in range(sample_count + 1):
            outline[i, 0] = sensor_x
            outline[i, 1] = sensor_y
        for i in range(count):
            pull_back = min(resolution / incidence[i], half_length[i])
            outline[beam_order[i] + 1, 0] = endpoints[i, 0] - beam_x[i] * pull_back
            outline[beam_order[i] + 1, 1] = endpoints[i, 1] - beam_y[i] * pull_back
        polygon, level_cells = _fan_cells(
            outline,
            endpoints,
            origins[level, 0],
            origins[level, 1],
            resolution,
            corners[level, 0],
            corners[level, 1],
            shift,
        )
        polygons[level] = polygon
        cells[level] = level_cells
    return polygons, cells


def _fan_batch(
    first: int,
    xs: FloatArray,
    ys: FloatArray,
    cosines: FloatArray,
    sines: FloatArray,
    sensors: FloatArray,
    points: FloatArray,
    starts: NDArray[np.int64],
    beam_orders: NDArray[np.intp],
    sample_counts: NDArray[np.int64],
    resolutions: FloatArray,
    origins: FloatArray,
    shapes: NDArray[np.int64],
    shift: int,
) -> tuple[
    FloatArray,
    FloatArray,
    NDArray[np.int64],
    int,
    NDArray[np.int32],
    NDArray[np.int64],
    NDArray[np.intp],
]:
    """Everything of the map updates of fans ``first`` … F − 1 but the fill, in one compiled call:
    fan f has the base_link returns points[starts[f] : starts[f + 1]] (beam_orders likewise, its
    scan's sample_counts[f]) seen from pose (xs, ys, yaw with cosines, sines as numpy computes
    them) and its sensor at sensors[f]. Per fan: its returns moved and boxed with the sensor
    (:func:`_fan_endpoints`), then per map level (its resolution, origin and shape, rows × columns)
    the update's window (grid.LogOddsGrid._update_window) and :func:`_fan_polygons`' polygon and
    return cells — the same numbers, fan by fan. The fans are taken in order up to the first whose
    box plus the grids' 4-cell margin does not fit in every level (the grid must grow first,
    ``LogOddsGrid.ensure_contains``); returns (endpoints (P, 2) of all the fans, boxes (F, 4:
    lower x, y, upper x, y), windows (F, L, 4: first column, first row, end column, end row),
    the number of fans done, polygons (L, Σ (sample count + 1), 1, 2) and where each fan's start
    (F + 1), the returns' cells (L, P, 2))."""
    fans = xs.shape[0]
    levels = resolutions.shape[0]
    total = points.shape[0]
    endpoints = np.empty((total, 2))
    boxes = np.empty((fans, 4))
    windows = np.zeros((fans, levels, 4), dtype=np.int64)
    polygon_starts = np.zeros(fans + 1, dtype=np.int64)
    for f in range(fans):
        polygon_starts[f + 1] = polygon_starts[f] + (sample_counts[f] + 1 if f >= first else 0)
    polygons = np.empty((levels, polygon_starts[fans], 1, 2), dtype=np.int32)
    cells = np.empty((levels, total, 2), dtype=np.intp)
    corners = np.empty((levels, 2), dtype=np.int64)
    done = first
    for f in range(first, fans):
        a = starts[f]
        b = starts[f + 1]
        moved, lower, upper = _fan_endpoints(
            xs[f], ys[f], cosines[f], sines[f], points[a:b], sensors[f, 0], sensors[f, 1]
        )
        endpoints[a:b] = moved
        boxes[f, 0] = lower[0]
        boxes[f, 1] = lower[1]
        boxes[f, 2] = upper[0]
        boxes[f, 3] = upper[1]
        fits = True
        for level in range(levels):
            res = resolutions[level]
            margin = 4 * res
            origin_x = origins[level, 0]
            origin_y = origins[level, 1]
            if not (
                math.floor((lower[0] - margin - origin_x) / res) >= 0
                and math.floor((lower[1] - margin - origin_y) / res) >= 0
                and math.ceil((upper[0] + margin - origin_x) / res) <= shapes[level, 1]
                and math.ceil((upper[1] + margin - origin_y) / res) <= shapes[level, 0]
            ):
                fits = False
            windows[f, level, 0] = math.floor((lower[0] - origin_x) / res) - 1
            windows[f, level, 1] = math.floor((lower[1] - origin_y) / res) - 1
            windows[f, level, 2] = math.ceil((upper[0] - origin_x) / res) + 2
            windows[f, level, 3] = math.ceil((upper[1] - origin_y) / res) + 2
            corners[level, 0] = windows[f, level, 0]
            corners[level, 1] = windows[f, level, 1]
        if not fits:
            break
        done = f + 1
        if b == a:
            continue
        fan_polygons, fan_cells = _fan_polygons(
            sensors[f, 0],
            sensors[f, 1],
            endpoints[a:b],
            beam_orders[a:b],
            sample_counts[f],
            resolutions,
            origins,
            corners,
            shift,
        )
        polygons[:, polygon_starts[f] : polygon_starts[f + 1]] = fan_polygons
        cells[:, a:b] = fan_cells
    return endpoints, boxes, windows, done, polygons, polygon_starts, cells


def _box_around(points: FloatArray, centre: FloatArray) -> tuple[FloatArray, FloatArray]:
    """The smallest box (lower corner, upper corner) holding the points (N, 2) and ``centre``."""
    lower = centre.copy()
    upper = centre.copy()
    for i in range(points.shape[0]):
        for a in range(2):
            lower[a] = min(lower[a], points[i, a])
            upper[a] = max(upper[a], points[i, a])
    return lower, upper


def _fan_endpoints(
    x: float, y: float, cos: float, sin: float, points: FloatArray, sensor_x: float, sensor_y: float
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """A map update's returns and box in one compiled pass: se2.transform_points(pose, points) for
    one pose (its cosine and sine given, as numpy computes them; the same arithmetic in the same
    order) and _box_around of them and the sensor. Returns (endpoints, lower, upper)."""
    count = points.shape[0]
    moved = np.empty((count, 2))
    lower = np.empty(2)
    upper = np.empty(2)
    lower[0] = sensor_x
    lower[1] = sensor_y
    upper[0] = sensor_x
    upper[1] = sensor_y
    for i in range(count):
        px = points[i, 0]
        py = points[i, 1]
        mx = x + cos * px - sin * py
        my = y + sin * px + cos * py
        moved[i, 0] = mx
        moved[i, 1] = my
        lower[0] = min(lower[0], mx)
        lower[1] = min(lower[1], my)
        upper[0] = max(upper[0], mx)
        upper[1] = max(upper[1], my)
    return moved, lower, upper


def _deskew_by_velocity(points: FloatArray, twist: FloatArray, time_offsets: FloatArray) -> FloatArray:
    """deskew.deskew(points, deskew.motion_from_velocity(twist, time_offsets)) in one compiled
    loop: return i (base_link at its own time) moved by the pose reached in time_offsets[i] under
    the constant body twist (se2.exp_twist, the same arithmetic) into base_link at the stamp."""
    count = points.shape[0]
    moved = np.empty((count, 2))
    for i in range(count):
        vx = time_offsets[i] * twist[0]
        vy = time_offsets[i] * twist[1]
        w = time_offsets[i] * twist[2]
        if abs(w) < 1e-9:
            sin_term = 1.0 - w * w / 6.0
            cos_term = w / 2.0
        else:
            sin_term = math.sin(w) / w
            cos_term = (1.0 - math.cos(w)) / w
        x = sin_term * vx - cos_term * vy
        y = cos_term * vx + sin_term * vy
        heading = _wrap(w)
        c = math.cos(heading)
        s = math.sin(heading)
        moved[i, 0] = x + c * points[i, 0] - s * points[i, 1]
        moved[i, 1] = y + s * points[i, 0] + c * points[i, 1]
    return moved


def _facing_returns(points: FloatArray, direction_x: float, direction_y: float, max_sine: float) -> int:
    """pipeline.facing_returns in one compiled loop: the returns whose tangent (from the neighbours
    either side, 1 µm to 0.5 m long) makes a sine below ``max_sine`` with the direction."""
    count = 0
    for i in range(1, points.shape[0] - 1):
        tx = points[i + 1, 0] - points[i - 1, 0]
        ty = points[i + 1, 1] - points[i - 1, 1]
        length = math.hypot(tx, ty)
        if length > 1e-6 and length < 0.5:
            if abs(tx * direction_x + ty * direction_y) / max(length, 1e-9) < max_sine:
                count += 1
    return count


def _scan_to_base(
    ranges: FloatArray,
    cosines: FloatArray,
    sines: FloatArray,
    sensor_min_m: float,
    sensor_max_m: float,
    min_range_m: float,
    max_range_m: float,
    mount_x: float,
    mount_y: float,
    mount_cos: float,
    mount_sin: float,
) -> tuple[FloatArray, NDArray[np.intp]]:
    """deskew.scan_to_base in one compiled loop: the returns finite, inside the sensor's
    [sensor_min_m, sensor_max_m] and inside [min_range_m, max_range_m], at r·(cos, sin) of their
    angle (given, as numpy computes them), moved by the mount — the same arithmetic, in the same
    order, as se2.transform_points."""
    low = max(sensor_min_m, min_range_m)
    high = min(sensor_max_m, max_range_m)
    index = np.empty(ranges.shape[0], dtype=np.intp)
    points = np.empty((ranges.shape[0], 2))
    k = 0
    for i in range(ranges.shape[0]):
        r = ranges[i]
        if math.isfinite(r) and r >= low and r <= high:
            px = r * cosines[i]
            py = r * sines[i]
            points[k, 0] = mount_x + mount_cos * px - mount_sin * py
            points[k, 1] = mount_y + mount_sin * px + mount_cos * py
            index[k] = i
            k += 1
    return points[:k].copy(), index[:k].copy()


def _beam_geometry(
    sensor_x: float, sensor_y: float, endpoints: FloatArray, i: int
) -> tuple[float, float, float, float]:
    """Return ``i``'s unit direction from the sensor, its range, and the sine of its incidence on the
    surface (the surface's tangent from the neighbouring returns; 1 with fewer than three)."""
    count = endpoints.shape[0]
    ox = endpoints[i, 0] - sensor_x
    oy = endpoints[i, 1] - sensor_y
    length = max(math.hypot(ox, oy), 1e-9)
    bx = ox / length
    by = oy / length
    sin_incidence = 1.0
    if count >= 3:
        a = max(i - 1, 0) if i < count - 1 else count - 2
        b = min(i + 1, count - 1) if i > 0 else 1
        tx = endpoints[b, 0] - endpoints[a, 0]
        ty = endpoints[b, 1] - endpoints[a, 1]
        norm = max(math.hypot(tx, ty), 1e-9)
        sin_incidence = abs(bx * ty - by * tx) / norm
    return bx, by, length, sin_incidence


def _fan_outline(
    sensor_x: float,
    sensor_y: float,
    endpoints: FloatArray,
    beam_order: NDArray[np.intp],
    sample_count: int,
    clearance_m: float,
) -> FloatArray:
    """pipeline.fan_outline in one compiled loop: the closed free-space polygon (sample_count + 1,
    2) from the sensor, every return pulled back until it is ``clearance_m`` off its surface across
    the surface (its tangent from the neighbouring returns), at most half its range."""
    count = endpoints.shape[0]
    outline = np.empty((sample_count + 1, 2))
    for i in range(sample_count + 1):
        outline[i, 0] = sensor_x
        outline[i, 1] = sensor_y
    for i in range(count):
        bx, by, length, sin_incidence = _beam_geometry(sensor_x, sensor_y, endpoints, i)
        pull_back = min(clearance_m / max(sin_incidence, 0.1), 0.5 * length)
        outline[beam_order[i] + 1, 0] = endpoints[i, 0] - bx * pull_back
        outline[beam_order[i] + 1, 1] = endpoints[i, 1] - by * pull_back
    return outline


def _fan_cells(
    outline: FloatArray,
    endpoints: FloatArray,
    origin_x: float,
    origin_y: float,
    resolution: float,
    col0: int,
    row0: int,
    shift: int,
) -> tuple[NDArray[np.int32], NDArray[np.intp]]:
    """The fan outline as cv2.fillPoly's fixed-point vertices (``shift`` fractional bits) in the
    window whose corner cell is (row0, col0), moved by half a cell (cv2 puts integer coordinates
    at pixel centres), and the cells (column, row) of the returns."""
    scale = float(1 << shift)
    polygon = np.empty((outline.shape[0], 1, 2), dtype=np.int32)
    half = 1 << (shift - 1)
    for i in range(outline.shape[0]):
        polygon[i, 0, 0] = np.int32(np.round((outline[i, 0] - origin_x) / resolution * scale)) - (
            (col0 << shift) + half
        )
        polygon[i, 0, 1] = np.int32(np.round((outline[i, 1] - origin_y) / resolution * scale)) - (
            (row0 << shift) + half
        )
    cells = np.empty((endpoints.shape[0], 2), dtype=np.intp)
    for k in range(endpoints.shape[0]):
        cells[k, 0] = math.floor((endpoints[k, 0] - origin_x) / resolution)
        cells[k, 1] = math.floor((endpoints[k, 1] - origin_y) / resolution)
    return polygon, cells


def _nearest_in_cells(
    points: FloatArray,
    x: float,
    y: float,
    yaw: float,
    map_points: FloatArray,
    cell_first: NDArray[np.int64],
    cell_order: NDArray[np.int64],
    origin_x: float,
    origin_y: float,
    cell_size: float,
    columns: int,
    rows: int,
    max_distance: float,
    nearest: NDArray[np.int64],
) -> None:
    """For every scan point moved by the pose (eq. 5), the index of the nearest map point within
    ``max_distance`` into ``nearest`` (−1 if none). The map points are bucketed in square cells of
    side ``cell_size`` ≥ ``max_distance`` (``cell_order`` sorted by cell, ``cell_first[k]`` where
    cell k's run starts, ``cell_first[-1]`` the end), so only the 3×3 cells around a point are
    searched."""
    c = math.cos(yaw)
    s = math.sin(yaw)
    limit = max_distance * max_distance
    for i in range(points.shape[0]):
        wx = x + c * points[i, 0] - s * points[i, 1]
        wy = y + s * points[i, 0] + c * points[i, 1]
        col = math.floor((wx - origin_x) / cell_size)
        row = math.floor((wy - origin_y) / cell_size)
        best = -1
        best_d2 = limit
        for r in range(row - 1, row + 2):
            if r < 0 or r >= rows:
                continue
            for q in range(col - 1, col + 2):
                if q < 0 or q >= columns:
                    continue
                cell = r * columns + q
                for k in range(cell_first[cell], cell_first[cell + 1]):
                    j = cell_order[k]
                    dx = map_points[j, 0] - wx
                    dy = map_points[j, 1] - wy
                    d2 = dx * dx + dy * dy
                    if d2 < best_d2:
                        best_d2 = d2
                        best = j
        nearest[i] = best


def _point_to_line_normal_equations(
    scan: FloatArray,
    target: FloatArray,
    normal: FloatArray,
    weights: FloatArray,
    x: float,
    y: float,
    yaw: float,
    inverse_variance: float,
    cauchy_c2: float,
    hessian: FloatArray,
    rhs: FloatArray,
) -> None:
    """H = Σ w JᵀJ and b = −Σ w J r of the point-to-line residuals r = n·(S_i(ξ) − q) (eq. 5, and
    eq. 11 with the line normal n in place of ∇M), w = weight / σ² · Cauchy(r)."""
    c = math.cos(yaw)
    s = math.sin(yaw)
    for a in range(3):
        rhs[a] = 0.0
        for b in range(3):
            hessian[a, b] = 0.0
    for i in range(scan.shape[0]):
        sx = scan[i, 0]
        sy = scan[i, 1]
        nx = normal[i, 0]
        ny = normal[i, 1]
        residual = nx * (x + c * sx - s * sy - target[i, 0]) + ny * (y + s * sx + c * sy - target[i, 1])
        j2 = nx * (-s * sx - c * sy) + ny * (c * sx - s * sy)
        w = weights[i] * inverse_variance / (1.0 + residual * residual / cauchy_c2)
        hessian[0, 0] += w * nx * nx
        hessian[0, 1] += w * nx * ny
        hessian[0, 2] += w * nx * j2
        hessian[1, 1] += w * ny * ny
        hessian[1, 2] += w * ny * j2
        hessian[2, 2] += w * j2 * j2
        rhs[0] -= w * nx * residual
        rhs[1] -= w * ny * residual
        rhs[2] -= w * j2 * residual
    hessian[1, 0] = hessian[0, 1]
    hessian[2, 0] = hessian[0, 2]
    hessian[2, 1] = hessian[1, 2]


def _refine_point_to_line(
    points: FloatArray,
    weights: FloatArray,
    pose: FloatArray,
    map_points: FloatArray,
    map_normals: FloatArray,
    cell_first: NDArray[np.int64],
    cell_order: NDArray[np.int64],
    origin_x: float,
    origin_y: float,
    cell_size: float,
    columns: int,
    rows: int,
    inverse_variance: float,
    cauchy_c2: float,
    iterations: int,
    degenerate_ratio: float,
    min_pairs: int,
) -> int:
    """matcher.refine_point_to_line in one compiled call: pair every point with its nearest map
    point (``_nearest_in_cells``), then Gauss-Newton on the point-to-line residuals with the step
    only along the eigenvectors of H whose eigenvalue is at least ``degenerate_ratio`` of the
    largest; ``pose`` updated in place. Returns the number of pairs (no step below ``min_pairs``)."""
    count = points.shape[0]
    nearest = np.empty(count, dtype=np.int64)
    _nearest_in_cells(
        points,
        pose[0],
        pose[1],
        pose[2],
        map_points,
        cell_first,
        cell_order,
        origin_x,
        origin_y,
        cell_size,
        columns,
        rows,
        cell_size,
        nearest,
    )
    pairs = 0
    for i in range(count):
        if nearest[i] >= 0:
            pairs += 1
    if pairs < min_pairs:
        return pairs
    scan = np.empty((pairs, 2))
    target = np.empty((pairs, 2))
    normal = np.empty((pairs, 2))
    paired_weights = np.empty(pairs)
    k = 0
    for i in range(count):
        j = nearest[i]
        if j >= 0:
            scan[k, 0] = points[i, 0]
            scan[k, 1] = points[i, 1]
            target[k, 0] = map_points[j, 0]
            target[k, 1] = map_points[j, 1]
            normal[k, 0] = map_normals[j, 0]
            normal[k, 1] = map_normals[j, 1]
            paired_weights[k] = weights[i]
            k += 1
    hessian = np.zeros((3, 3))
    rhs = np.zeros(3)
    for _ in range(iterations):
        _point_to_line_normal_equations(
            scan,
            target,
            normal,
            paired_weights,
            pose[0],
            pose[1],
            pose[2],
            inverse_variance,
            cauchy_c2,
            hessian,
            rhs,
        )
        eigenvalues, eigenvectors = np.linalg.eigh(hessian)
        largest = eigenvalues[2]
        if largest <= 0.0:
            break
        step = np.zeros(3)
        for e in range(3):
            if eigenvalues[e] >= degenerate_ratio * largest:
                projection = (
                    eigenvectors[0, e] * rhs[0] + eigenvectors[1, e] * rhs[1] + eigenvectors[2, e] * rhs[2]
                ) / eigenvalues[e]
                for a in range(3):
                    step[a] += projection * eigenvectors[a, e]
        pose[0] += step[0]
        pose[1] += step[1]
        pose[2] = _wrap(pose[2] + step[2])
    return pairs


def _nearest_in_sparse_cells(
    points: FloatArray,
    x: float,
    y: float,
    yaw: float,
    map_points: FloatArray,
    cell_ids: NDArray[np.int64],
    cell_starts: NDArray[np.int64],
    cell_order: NDArray[np.int64],
    origin_x: float,
    origin_y: float,
    cell_size: float,
    columns: int,
    rows: int,
    max_distance: float,
    nearest: NDArray[np.int64],
) -> None:
    """:func:`_nearest_in_cells` over an index that lists only the occupied cells: their ids
    (row · columns + column, sorted) in ``cell_ids``, the run of cell k in ``cell_order`` from
    ``cell_starts[k]`` to ``cell_starts[k + 1]`` — found by binary search, so the index grows
    with the points and not with their bounding box (a SICK submap's box holds ~10⁵ cells)."""
    c = math.cos(yaw)
    s = math.sin(yaw)
    limit = max_distance * max_distance
    occupied = cell_ids.shape[0]
    for i in range(points.shape[0]):
        wx = x + c * points[i, 0] - s * points[i, 1]
        wy = y + s * points[i, 0] + c * points[i, 1]
        col = math.floor((wx - origin_x) / cell_size)
        row = math.floor((wy - origin_y) / cell_size)
        best = -1
        best_d2 = limit
        for r in range(row - 1, row + 2):
            if r < 0 or r >= rows:
                continue
            for q in range(col - 1, col + 2):
                if q < 0 or q >= columns:
                    continue
                cell = r * columns + q
                k = np.searchsorted(cell_ids, cell)
                if k >= occupied or cell_ids[k] != cell:
                    continue
                for m in range(cell_starts[k], cell_starts[k + 1]):
                    j = cell_order[m]
                    dx = map_points[j, 0] - wx
                    dy = map_points[j, 1] - wy
                    d2 = dx * dx + dy * dy
                    if d2 < best_d2:
                        best_d2 = d2
                        best = j
        nearest[i] = best


def _loop_icp(
    scan: FloatArray,
    weights: FloatArray,
    pose: FloatArray,
    map_points: FloatArray,
    map_normals: FloatArray,
    cell_ids: NDArray[np.int64],
    cell_starts: NDArray[np.int64],
    cell_order: NDArray[np.int64],
    origin_x: float,
    origin_y: float,
    cell_size: float,
    columns: int,
    rows: int,
    stage_distances: FloatArray,
    stage_iterations: int,
    convergence: float,
    inlier_distance: float,
    hessian: FloatArray,
) -> tuple[float, float]:
    """loops.Submap.refine in one compiled call: point-to-line ICP (Censi 2008) from ``pose``
    (updated in place), re-pairing every return with its nearest submap point each iteration
    (``_nearest_in_sparse_cells``, cells of side ``cell_size`` ≥ every stage distance). One stage per
    entry of ``stage_distances`` (the pairing limit), each of at most ``stage_iterations``
    steps, ending early once a step is below ``convergence``. Each pair counts with its return's
    ``weights`` entry; the last iteration's weighted Hessian JᵀWJ goes into ``hessian``. Returns
    the share of returns within ``inlier_distance`` of the submap at the final pose and their rms
    distance (0 and inf when a stage had fewer than 10 pairs)."""
    count = scan.shape[0]
    nearest = np.empty(count, dtype=np.int64)
    for stage in range(stage_distances.shape[0]):
        limit = stage_distances[stage]
        for _ in range(stage_iterations):
            _nearest_in_sparse_cells(
                scan,
                pose[0],
                pose[1],
                pose[2],
                map_points,
                cell_ids,
                cell_starts,
                cell_order,
                origin_x,
                origin_y,
                cell_size,
                columns,
                rows,
                limit,
                nearest,
            )
            c = math.cos(pose[2])
            s = math.sin(pose[2])
            for a in range(3):
                for b in range(3):
                    hessian[a, b] = 0.0
            g0 = 0.0
            g1 = 0.0
            g2 = 0.0
            pairs = 0
            for i in range(count):
                j = nearest[i]
                if j < 0:
                    continue
                pairs += 1
                arm_x = c * scan[i, 0] - s * scan[i, 1]  # the return about the pose's position
                arm_y = s * scan[i, 0] + c * scan[i, 1]
                nx = map_normals[j, 0]
                ny = map_normals[j, 1]
                dx = pose[0] + arm_x - map_points[j, 0]
                dy = pose[1] + arm_y - map_points[j, 1]
                w = weights[i]
                residual = nx * dx + ny * dy
                j2 = ny * arm_x - nx * arm_y
                hessian[0, 0] += w * nx * nx
                hessian[0, 1] += w * nx * ny
                hessian[0, 2] += w * nx * j2
                hessian[1, 1] += w * ny * ny
                hessian[1, 2] += w * ny * j2
                hessian[2, 2] += w * j2 * j2
                g0 += w * nx * residual
                g1 += w * ny * residual
                g2 += w * j2 * residual
            if pairs < 10:
                return 0.0, math.inf
            hessian[1, 0] = hessian[0, 1]
            hessian[2, 0] = hessian[0, 2]
            hessian[2, 1] = hessian[1, 2]
            damped = hessian + np.eye(3) * 1e-6
            step = np.linalg.solve(damped, -np.array([g0, g1, g2]))
            pose[0] += step[0]
            pose[1] += step[1]
            pose[2] = _wrap(pose[2] + step[2])
            if max(abs(step[0]), abs(step[1]), abs(step[2])) < convergence:
                break
    _nearest_in_sparse_cells(
        scan,
        pose[0],
        pose[1],
        pose[2],
        map_points,
        cell_ids,
        cell_starts,
        cell_order,
        origin_x,
        origin_y,
        cell_size,
        columns,
        rows,
        inlier_distance,
        nearest,
    )
    c = math.cos(pose[2])
    s = math.sin(pose[2])
    inliers = 0
    squared = 0.0
    for i in range(count):
        j = nearest[i]
        if j < 0:
            continue
        dx = pose[0] + c * scan[i, 0] - s * scan[i, 1] - map_points[j, 0]
        dy = pose[1] + s * scan[i, 0] + c * scan[i, 1] - map_points[j, 1]
        inliers += 1
        squared += dx * dx + dy * dy
    if inliers == 0:
        return 0.0, math.inf
    return inliers / count, math.sqrt(squared / inliers)


def _point_image(
    scan: FloatArray, x: float, y: float, yaw: float, origin_x: float, origin_y: float, resolution: float
) -> tuple[NDArray[np.float32], int, int]:
    """The scan's returns moved by the pose (eq. 5) counted into the cells of a grid with the given
    origin and resolution, cropped to the cells they occupy: the image (rows, columns) and its
    first cell's column and row — the template of the loop search's correlation."""
    count = scan.shape[0]
    c = math.cos(yaw)
    s = math.sin(yaw)
    cols = np.empty(count, dtype=np.int64)
    rows = np.empty(count, dtype=np.int64)
    for i in range(count):
        cols[i] = math.floor((x + c * scan[i, 0] - s * scan[i, 1] - origin_x) / resolution)
        rows[i] = math.floor((y + s * scan[i, 0] + c * scan[i, 1] - origin_y) / resolution)
    col0 = cols.min()
    row0 = rows.min()
    image = np.zeros((rows.max() - row0 + 1, cols.max() - col0 + 1), dtype=np.float32)
    for i in range(count):
        image[rows[i] - row0, cols[i] - col0] += 1.0
    return image, col0, row0


def _cell_correlation(
    scan: FloatArray,
    x: float,
    y: float,
    yaw: float,
    field: NDArray[np.float32],
    origin_x: float,
    origin_y: float,
    resolution: float,
    half: int,
) -> NDArray[np.float32]:
    """The mean field value of the scan's returns moved by the pose (eq. 5) and then by every
    translation of ±``half`` cells (scores[half + dr, half + dc], 0 off the field: the numbers of
    ``cv2.matchTemplate`` TM_CCORR of the scan's point image with the field, read at the returns
    only), with the returns that fall into the same field cell counted once, with
    their number as weight: the same scores (to rounding), with the window read once per cell —
    near walls several returns share a 0.1 m cell (a 360-beam scan's returns are closer than
    that within 5.7 m)."""
    count = scan.shape[0]
    c = math.cos(yaw)
    s = math.sin(yaw)
    size = 2 * half + 1
    field_rows, field_cols = field.shape
    keys = np.empty(count, dtype=np.int64)
    for i in range(count):
        col = math.floor((x + c * scan[i, 0] - s * scan[i, 1] - origin_x) / resolution)
        row = math.floor((y + s * scan[i, 0] + c * scan[i, 1] - origin_y) / resolution)
        # Rows and columns shifted to be non-negative for any scan within 2^20 cells of the field.
        keys[i] = (row + (1 << 20)) * (1 << 22) + (col + (1 << 20))
    keys = np.sort(keys)
    sums = np.zeros((size, size))
    i = 0
    while i < count:
        j = i + 1
        while j < count and keys[j] == keys[i]:
            j += 1
        weight = float(j - i)
        row = keys[i] // (1 << 22) - (1 << 20)
        col = keys[i] % (1 << 22) - (1 << 20)
        for a in range(size):
            r = row - half + a
            if r < 0 or r >= field_rows:
                continue
            for b in range(size):
                q = col - half + b
                if 0 <= q < field_cols:
                    sums[a, b] += weight * field[r, q]
        i = j
    scores = np.empty((size, size), dtype=np.float32)
    for a in range(size):
        for b in range(size):
            scores[a, b] = sums[a, b] / count
    return scores


def _correlation_peaks(
    scan: FloatArray,
    x: float,
    y: float,
    first_yaw: float,
    angle_step: float,
    steps: int,
    field: NDArray[np.float32],
    origin_x: float,
    origin_y: float,
    resolution: float,
    half: int,
    exclusion: int,
) -> tuple[FloatArray, NDArray[np.int64], NDArray[np.int64], FloatArray]:
    """:func:`_cell_correlation` at every rotation first_yaw + k·angle_step (k = −steps … steps)
    and, per rotation, what loops._rotation_peak takes from its scores: the top score, its column
    and row (the first in row-major order, as cv2.minMaxLoc finds it) and the best score outside
    ±``exclusion`` cells of it."""
    count = 2 * steps + 1
    tops = np.empty(count)
    cols = np.empty(count, dtype=np.int64)
    rows = np.empty(count, dtype=np.int64)
    elsewhere = np.empty(count)
    for k in range(count):
        yaw = first_yaw + (k - steps) * angle_step
        scores = _cell_correlation(scan, x, y, yaw, field, origin_x, origin_y, resolution, half)
        size = scores.shape[0]
        best = scores[0, 0]
        best_row = 0
        best_col = 0
        for a in range(size):
            for b in range(size):
                if scores[a, b] > best:
                    best = scores[a, b]
                    best_row = a
                    best_col = b
        rest = np.float32(0.0)
        first = True
        for a in range(size):
            for b in range(size):
                if abs(a - best_row) <= exclusion and abs(b - best_col) <= exclusion:
                    value = np.float32(0.0)
                else:
                    value = scores[a, b]
                if first or value > rest:
                    rest = value
                    first = False
        tops[k] = best
        cols[k] = best_col
        rows[k] = best_row
        elsewhere[k] = rest
    return tops, cols, rows, elsewhere


if AVAILABLE:
    # Compiled in dependency order: the level loop calls the compiled Hessian and wrap.
    _hessian = compile_kernel(_hessian)
    _pose_scores = compile_kernel(_pose_scores)
    _wrap = compile_kernel(_wrap)
    _gauss_newton_level = compile_kernel(_gauss_newton_level)
    _match_levels = compile_kernel(_match_levels)
    _update_cells = compile_kernel(_update_cells)
    _max_pool = compile_kernel(_max_pool)
    _observed_log_odds = compile_kernel(_observed_log_odds)
    _place_probabilities = compile_kernel(_place_probabilities)
    _beam_geometry = compile_kernel(_beam_geometry)
    _fan_outline = compile_kernel(_fan_outline)
    _scan_to_base = compile_kernel(_scan_to_base)
    _facing_returns = compile_kernel(_facing_returns)
    _deskew_by_velocity = compile_kernel(_deskew_by_velocity)
    _box_around = compile_kernel(_box_around)
    _fan_endpoints = compile_kernel(_fan_endpoints)
    _fan_cells = compile_kernel(_fan_cells)
    _fan_polygons = compile_kernel(_fan_polygons)
    _fan_batch = compile_kernel(_fan_batch)
    _nearest_in_cells = compile_kernel(_nearest_in_cells)
    _point_to_line_normal_equations = compile_kernel(_point_to_line_normal_equations)
    _refine_point_to_line = compile_kernel(_refine_point_to_line)
    _nearest_in_sparse_cells = compile_kernel(_nearest_in_sparse_cells)
    _loop_icp = compile_kernel(_loop_icp)
    _point_image = compile_kernel(_point_image)
    _cell_correlation = compile_kernel(_cell_correlation)
    _correlation_peaks = compile_kernel(_correlation_peaks)
hessian_kernel = _hessian
pose_scores = _pose_scores
update_cells = _update_cells
max_pool = _max_pool
observed_log_odds = _observed_log_odds
place_probabilities = _place_probabilities
fan_outline = _fan_outline
scan_to_base = _scan_to_base
facing_returns = _facing_returns
deskew_by_velocity = _deskew_by_velocity
box_around = _box_around
fan_endpoints = _fan_endpoints
fan_cells = _fan_cells
fan_polygons = _fan_polygons
fan_batch = _fan_batch
gauss_newton_level = _gauss_newton_level
match_levels = _match_levels
nearest_in_cells = _nearest_in_cells
point_to_line_normal_equations = _point_to_line_normal_equations
refine_point_to_line = _refine_point_to_line
loop_icp = _loop_icp
point_image = _point_image
cell_correlation = _cell_correlation
correlation_peaks = _correlation_peaks
