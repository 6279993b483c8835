"""Occupancy grids: the growing log-odds map the scan matcher reads and writes, and the finished
probability map handed to the products (with a ROS map_server PGM/YAML writer).

Cell (row r, column c) covers x ∈ [origin_x + c·res, origin_x + (c+1)·res) and likewise y with r;
its value is taken to sit at the cell's centre, which is where bilinear interpolation anchors it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
from numpy.typing import NDArray

from roverscan.errors import RoverscanError
from roverscan.slam import kernels

FloatArray = NDArray[np.float64]

# Sub-pixel precision of the polygon rasteriser (cv2.fillPoly shift): 1/16 cell.
_POLY_SHIFT = 4
# Rows of the grid whose probabilities are recomputed at a time (LogOddsGrid.refresh_probability).
_PROBABILITY_ROWS = 64


@dataclass
class OccupancyGrid:
    """A finished 2D occupancy map in the map frame.

    ``probabilities[r, c]`` is the occupancy probability of the cell whose lower-left corner is
    ``origin + (c, r)·resolution``; never-observed cells are exactly 0.5.
    """

    resolution: float
    origin: tuple[float, float]
    probabilities: NDArray[np.float32]

    def to_pgm_yaml(
        self, path_yaml: str | Path, occupied_thresh: float = 0.65, free_thresh: float = 0.196
    ) -> Path:
        """Write a ROS map_server pair: ``<stem>.pgm`` beside ``path_yaml`` and the YAML itself.

        Pixels are 254 (free), 0 (occupied) or 205 (unknown) as map_saver writes them; the image's
        top row is the map's largest y. Returns the path of the PGM.
        """
        path_yaml = Path(path_yaml)
        if path_yaml.suffix not in (".yaml", ".yml"):
            raise RoverscanError(f"map file {path_yaml} must end in .yaml")
        path_pgm = path_yaml.with_suffix(".pgm")
        p = self.probabilities
        image = np.full(p.shape, 205, dtype=np.uint8)
        image[p < free_thresh] = 254
        image[p > occupied_thresh] = 0
        height, width = int(np.size(image, 0)), int(np.size(image, 1))
        with open(path_pgm, "wb") as f:
            f.write(f"P5\n# roverscan occupancy map\n{width} {height}\n255\n".encode("ascii"))
            f.write(np.ascontiguousarray(image[::-1]).tobytes())
        path_yaml.write_text(
            f"image: {path_pgm.name}\n"
            f"resolution: {self.resolution:.6f}\n"
            f"origin: [{self.origin[0]:.6f}, {self.origin[1]:.6f}, 0.0]\n"
            "negate: 0\n"
            f"occupied_thresh: {occupied_thresh}\n"
            f"free_thresh: {free_thresh}\n"
            "mode: trinary\n"
        )
        return path_pgm


def _max_pool(fine: NDArray[np.float32], coarse: NDArray[np.float32], outside: float) -> None:
    """coarse[r, c] = the largest of fine[2r : 2r + 2, 2c : 2c + 2] (``outside`` for cells past an
    odd edge); ``coarse`` is ((rows + 1) // 2, (cols + 1) // 2)."""
    if kernels.AVAILABLE:
        kernels.max_pool(fine, coarse, outside)
        return
    rows, cols = fine.shape
    padded = np.full((rows + rows % 2, cols + cols % 2), outside, dtype=fine.dtype)
    padded[:rows, :cols] = fine
    coarse[...] = padded.reshape(padded.shape[0] // 2, 2, padded.shape[1] // 2, 2).max(axis=(1, 3))


def _grown(
    cells: NDArray[np.float32] | None, shape: tuple[int, int], at: tuple[int, int], unknown: float
) -> NDArray[np.float32]:
    """A grid of ``shape`` holding ``cells`` with its first cell at row, column ``at`` and
    ``unknown`` everywhere else (everywhere when ``cells`` is None); each cell written once (filled
    first and then copied over, a grown ACES grid's 2.4 M cells were written twice)."""
    if cells is None:
        if unknown == 0.0:
            return np.zeros(shape, dtype=np.float32)  # pages zeroed as they are first written
        return np.full(shape, unknown, dtype=np.float32)
    grown = np.empty(shape, dtype=np.float32)
    r0, c0 = at
    r1, c1 = r0 + cells.shape[0], c0 + cells.shape[1]
    grown[:r0] = unknown
    grown[r1:] = unknown
    grown[r0:r1, :c0] = unknown
    grown[r0:r1, c1:] = unknown
    grown[r0:r1, c0:c1] = cells
    return grown


def _probability(log_odds: NDArray[np.float32]) -> NDArray[np.float32]:
    """Occupancy probability 1 / (1 + e^−l) of log-odds l."""
    return (1.0 / (1.0 + np.exp(-log_odds))).astype(np.float32)


class LogOddsGrid:
    """One level of the scan matcher's map: log-odds of occupancy, growing as the rover explores."""

    def __init__(
        self,
        resolution: float,
        centre: tuple[float, float],
        size_m: float,
        log_odds_free: float,
        log_odds_occupied: float,
        log_odds_limit: float,
    ) -> None:
        self.resolution = float(resolution)
        cells = int(np.ceil(size_m / resolution))
        self.origin = np.array([centre[0] - cells * resolution / 2, centre[1] - cells * resolution / 2])
        self.log_odds = np.zeros((cells, cells), dtype=np.float32)
        # The occupancy probability 1 / (1 + e^−l) of every cell, kept in step with the log-odds by
        # every update, so the matcher's many reads cost no exponentials.
        self.probability = np.full((cells, cells), 0.5, dtype=np.float32)
        self._probability_deferred = False
        self._mask_buffer = np.zeros(0, dtype=np.uint8)
        # Whether every probability is 1 / (1 + e^−l) of its log-odds computed in double precision
        # (after refresh_probability, until the next update, whose free cells follow from their
        # old probability instead).
        self._probability_exact = True
        self.log_odds_free = float(log_odds_free)
        self.log_odds_occupied = float(log_odds_occupied)
        self.log_odds_limit = float(log_odds_limit)

    # --- geometry ---
    def ensure_contains(
        self, lower: FloatArray, upper: FloatArray, margin_m: float, empty: bool = False
    ) -> None:
        """Grow the grid (keeping its cells aligned) so the box [lower, upper] plus a margin fits.
        ``empty``: the grid was never updated (every cell unknown), so the grown grid is made
        unknown throughout instead of copying the old cells into it (the same grid)."""
        res = self.resolution
        rows, cols = self.log_odds.shape
        # The common case, the box already inside, in scalar arithmetic (the array expressions
        # below cost ~30 µs per map update).
        origin_x, origin_y = float(self.origin[0]), float(self.origin[1])
        if (
            math.floor((float(lower[0]) - margin_m - origin_x) / res) >= 0
            and math.floor((float(lower[1]) - margin_m - origin_y) / res) >= 0
            and math.ceil((float(upper[0]) + margin_m - origin_x) / res) <= cols
            and math.ceil((float(upper[1]) + margin_m - origin_y) / res) <= rows
        ):
            return
        lo_cells = np.floor((lower - margin_m - self.origin) / res).astype(int)
        hi_cells = np.ceil((upper + margin_m - self.origin) / res).astype(int)
        grow_lo = np.maximum(0, -lo_cells)  # x, y cells to add before
        grow_hi = np.maximum(0, hi_cells - np.array([cols, rows]))
        if not (grow_lo.any() or grow_hi.any()):
            return
        # Grow by at least a quarter of the current size, so growth is rare.
        pad_lo = np.where(grow_lo > 0, np.maximum(grow_lo, np.array([cols, rows]) // 4), 0)
        pad_hi = np.where(grow_hi > 0, np.maximum(grow_hi, np.array([cols, rows]) // 4), 0)
        shape = (rows + int(pad_lo[1]) + int(pad_hi[1]), cols + int(pad_lo[0]) + int(pad_hi[0]))
        at = (int(pad_lo[1]), int(pad_lo[0]))
        self.log_odds = _grown(None if empty else self.log_odds, shape, at, 0.0)
        self.probability = _grown(None if empty else self.probability, shape, at, 0.5)
        self.origin = self.origin - pad_lo * res

    @classmethod
    def pooled_from(cls, fine: LogOddsGrid, margin_cells: int = 4) -> LogOddsGrid:
        """A level twice as coarse made from ``fine`` (its probabilities refreshed) instead of
        drawn: each cell the largest log-odds of the 2 × 2 fine cells it covers (cells off the fine
        grid count as unknown), its probability likewise — the same number 1 / (1 + e^−l) gives,
        as the probability rises with l — as Cartographer's precomputation grids take the
        maximum of the finer cells. Its origin lies on the fine lattice, ``margin_cells`` coarse
        cells outside the fine grid."""
        if fine._probability_deferred or not fine._probability_exact:
            raise ValueError("a level is pooled from a fine one whose probabilities are refreshed")
        res = 2.0 * fine.resolution
        rows, cols = fine.log_odds.shape
        shape = ((rows + 1) // 2 + 2 * margin_cells, (cols + 1) // 2 + 2 * margin_cells)
        grid = cls.__new__(cls)
        grid.resolution = res
        grid.origin = fine.origin - margin_cells * res
        grid.log_odds = np.zeros(shape, dtype=np.float32)
        grid.probability = np.full(shape, 0.5, dtype=np.float32)
        grid.log_odds_free = fine.log_odds_free
        grid.log_odds_occupied = fine.log_odds_occupied
        grid.log_odds_limit = fine.log_odds_limit
        inner = (
            slice(margin_cells, margin_cells + (rows + 1) // 2),
            slice(margin_cells, margin_cells + (cols + 1) // 2),
        )
        _max_pool(fine.log_odds, grid.log_odds[inner], 0.0)
        _max_pool(fine.probability, grid.probability[inner], 0.5)
        grid._probability_deferred = False
        grid._probability_exact = True
        grid._mask_buffer = np.zeros(0, dtype=np.uint8)
        return grid

    # --- reading (Kohlbrecher et al. 2011, eq. 1–3) ---
    def interpolate(self, points: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Occupancy probability M(P_m) and its gradient ∇M (per metre) at map points (N, 2).

        Bilinear interpolation of the four surrounding cell centres, eq. 1, and its partial
        derivatives, eq. 2 and 3. Points outside the grid read as unknown (0.5) with no gradient.
        """
        res = self.resolution
        u = (points[:, 0] - self.origin[0]) / res - 0.5
        v = (points[:, 1] - self.origin[1]) / res - 0.5
        c0 = np.floor(u)
        r0 = np.floor(v)
        fu = u - c0
        fv = v - r0
        rows, cols = self.probability.shape
        inside = (c0 >= 0) & (r0 >= 0) & (c0 < cols - 1) & (r0 < rows - 1)
        idx = np.where(inside, r0 * cols + c0, 0).astype(np.intp)
        flat = self.probability.ravel()
        p00 = flat[idx]
        p01 = flat[idx + 1]
        p10 = flat[idx + cols]
        p11 = flat[idx + (cols + 1)]
        bottom = p01 - p00  # along u on the lower row
        top = p11 - p10
        lower = p00 + fu * bottom
        m = lower + fv * (p10 + fu * top - lower)  # eq. 1
        gradient = np.empty((len(points), 2))
        gradient[:, 0] = bottom + fv * (top - bottom)  # eq. 2
        gradient[:, 1] = p10 - p00 + fu * (top - bottom)  # eq. 3
        gradient *= (inside / res)[:, None]
        return np.where(inside, m, 0.5), gradient

    # --- writing ---
    def defer_probability(self) -> None:
        """Stop keeping the probabilities in step with the updates until :meth:`refresh_probability`
        (a map drawn from many keyframes at once is read only when it is finished)."""
        self._probability_deferred = True

    def refresh_probability(self) -> None:
        """Every cell's probability from its log-odds, and keep them in step again."""
        # In double precision, as the compiled update computes a hit cell's probability, into the
        # grid's own array a block of rows at a time (whole-grid temporaries were ~20 MB each on
        # the SICK logs' maps).
        if kernels.AVAILABLE:
            # numpy's exponential of the observed cells only, gathered and placed back in compiled
            # passes: the never-observed ones (~85 % of an ACES rebuild's grid) are 0.5, which is
            # what 1 / (1 + e^−0) gives (the same numbers as below).
            block = kernels.observed_log_odds(self.log_odds)
            np.exp(block, out=block)
            block += 1.0
            np.reciprocal(block, out=block)
            kernels.place_probabilities(self.log_odds, self.probability, block)
            self._probability_deferred = False
            self._probability_exact = True
            return
        rows = self.log_odds.shape[0]
        for first in range(0, rows, _PROBABILITY_ROWS):
            block = self.log_odds[first : first + _PROBABILITY_ROWS].astype(np.float64)
            np.negative(block, out=block)
            np.exp(block, out=block)
            block += 1.0
            np.reciprocal(block, out=block)
            self.probability[first : first + _PROBABILITY_ROWS] = block
        self._probability_deferred = False
        self._probability_exact = True

    def _update_window(self, lower: FloatArray, upper: FloatArray) -> tuple[int, int, int, int]:
        """Grow the grid to hold the box [lower, upper] of an update, and return the update's
        window of cells (first column, first row, end column, end row)."""
        self._probability_exact = False
        res = self.resolution
        self.ensure_contains(lower, upper, margin_m=4 * res)
        origin_x, origin_y = float(self.origin[0]), float(self.origin[1])
        c_lo = math.floor((float(lower[0]) - origin_x) / res) - 1
        r_lo = math.floor((float(lower[1]) - origin_y) / res) - 1
        c_hi = math.ceil((float(upper[0]) - origin_x) / res) + 2
        r_hi = math.ceil((float(upper[1]) - origin_y) / res) + 2
        return c_lo, r_lo, c_hi, r_hi

    def _fan_mask(self, rows: int, columns: int) -> NDArray[np.uint8]:
        """A zeroed mask for a fan's window, as :func:`kernels.fan_mask` makes one, but in the grid's
        own buffer, used again fan after fan: the compiled cell update leaves every word of the mask
        zero again (a fresh 0.1–1 MB mask per fan and level cost ~5–10 µs to allocate and zero)."""
        width = (columns + 7) // 8 * 8
        size = rows * width
        if len(self._mask_buffer) < size:
            self._mask_buffer = np.zeros(max(size, 2 * len(self._mask_buffer)), dtype=np.uint8)
        return self._mask_buffer[:size].reshape(rows, width)

    def _apply_fan(
        self,
        mask: NDArray[np.uint8],
        polygon: NDArray[np.int32],
        cells: NDArray[np.intp],
        r_lo: int,
        c_lo: int,
    ) -> None:
        """Rasterise the fan polygon into ``mask`` (the window at r_lo, c_lo, its rows padded to a
        multiple of 8 cells: ``kernels.fan_mask``) and apply the free and occupied cells (compiled
        path). The cell update leaves the mask zero (:meth:`_fan_mask`'s buffer is used again)."""
        try:
            cv2.fillPoly(mask, [polygon], 1, lineType=cv2.LINE_8, shift=_POLY_SHIFT)
            kernels.update_cells(
                self.log_odds,
                self.probability,
                mask,
                mask.view(np.uint64),
                int(r_lo),
                int(c_lo),
                cells,
                self.log_odds_free,
                self.log_odds_occupied,
                self.log_odds_limit,
                not self._probability_deferred,
            )
        except BaseException:
            mask[...] = 0  # the buffer stays zero for the next fan
            raise

    @staticmethod
    def update_fans(
        levels: list[LogOddsGrid],
        sensor_xy: FloatArray,
        endpoints: FloatArray,
        beam_order: NDArray[np.intp],
        sample_count: int,
        lower: FloatArray,
        upper: FloatArray,
    ) -> None:
        """:meth:`update` of every level in ``levels`` with its fan outline (``pipeline.fan_outline``,
        returns pulled back by one of the level's cells) and the box [lower, upper] of the returns and
        the sensor given: every level's polygon and return cells made in one compiled call
        (``kernels.fan_polygons``: the beams' geometry once for all levels) — the same maps
        (compiled path only)."""
        if len(endpoints) == 0 or not levels:
            return
        windows = [grid._update_window(lower, upper) for grid in levels]  # may grow the grids
        resolutions = np.array([grid.resolution for grid in levels])
        origins = np.array([grid.origin for grid in levels], dtype=np.float64)
        corners = np.array([(w[0], w[1]) for w in windows], dtype=np.int64)
        polygons, cells = kernels.fan_polygons(
            float(sensor_xy[0]),
            float(sensor_xy[1]),
            endpoints,
            beam_order,
            sample_count,
            resolutions,
            origins,
            corners,
            _POLY_SHIFT,
        )
        for k, (grid, (c_lo, r_lo, c_hi, r_hi)) in enumerate(zip(levels, windows, strict=True)):
            grid._apply_fan(grid._fan_mask(r_hi - r_lo, c_hi - c_lo), polygons[k], cells[k], r_lo, c_lo)

    @staticmethod
    def draw_fans(
        levels: list[LogOddsGrid],
        poses: FloatArray,
        sensors: FloatArray,
        points: FloatArray,
        starts: NDArray[np.int64],
        beam_orders: NDArray[np.intp],
        sample_counts: NDArray[np.int64],
    ) -> None:
        """:meth:`update_fans` of every level for fan after fan (compiled path only): fan f's
        base_link returns points[starts[f] : starts[f + 1]] (beam_orders likewise, sample_counts[f]
        samples in its scan) seen from poses[f] with its sensor at sensors[f] — the same maps as
        fan by fan, with the returns, windows, polygons and cells of all the fans made in one
        compiled call (``kernels.fan_batch``) and only the fill and the cell update per fan and
        level (a rebuilt ACES map draws ~155 fans: ~70 µs of Python each before)."""
        fans = len(poses)
        yaw = np.ascontiguousarray(poses[:, 2], dtype=np.float64)
        xs = np.ascontiguousarray(poses[:, 0], dtype=np.float64)
        ys = np.ascontiguousarray(poses[:, 1], dtype=np.float64)
        cosines, sines = np.cos(yaw), np.sin(yaw)
        first = 0
        while first < fans:
            endpoints, boxes, windows, done, polygons, polygon_starts, cells = kernels.fan_batch(
                first,
                xs,
                ys,
                cosines,
                sines,
                sensors,
                points,
                starts,
                beam_orders,
                sample_counts,
                np.array([grid.resolution for grid in levels]),
                np.array([grid.origin for grid in levels], dtype=np.float64),
                np.array([grid.log_odds.shape for grid in levels], dtype=np.int64),
                _POLY_SHIFT,
            )
            window_list = windows.tolist()
            start_list = starts.tolist()
            polygon_list = polygon_starts.tolist()
            for f in range(first, int(done)):
                a, b = start_list[f], start_list[f + 1]
                if a == b:
                    continue
                p0, p1 = polygon_list[f], polygon_list[f + 1]
                for k, grid in enumerate(levels):
                    c_lo, r_lo, c_hi, r_hi = window_list[f][k]
                    grid._probability_exact = False
                    grid._apply_fan(
                        grid._fan_mask(r_hi - r_lo, c_hi - c_lo),
                        polygons[k, p0:p1],
                        cells[k, a:b],
                        r_lo,
                        c_lo,
                    )
            if done >= fans:
                return
            # Fan ``done`` needs a grid grown first: drawn alone, the rest batched again from there.
            f = int(done)
            a, b = start_list[f], start_list[f + 1]
            LogOddsGrid.update_fans(
                levels,
                sensors[f],
                endpoints[a:b],
                beam_orders[a:b],
                int(sample_counts[f]),
                boxes[f, :2].copy(),
                boxes[f, 2:].copy(),
            )
            first = f + 1

    def update(self, sensor_xy: FloatArray, endpoints: FloatArray, free_endpoints: FloatArray) -> None:
        """Hector's map update: cells the beams crossed become freer, the end cells more occupied.

        ``endpoints`` (N, 2) are the returns in the map frame; ``free_endpoints`` (M, 2) is the
        closed fan outline from the sensor (returns pulled back by a cell, the sensor wherever a
        beam had no return). The fan is rasterised as one polygon, so every cell is updated once.
        """
        if len(endpoints) == 0:
            return
        res = self.resolution
        if kernels.AVAILABLE:
            lower, upper = kernels.box_around(endpoints, sensor_xy)
        else:
            lower = np.minimum(endpoints.min(axis=0), sensor_xy)
            upper = np.maximum(endpoints.max(axis=0), sensor_xy)
        c_lo, r_lo, c_hi, r_hi = self._update_window(lower, upper)
        window = self.log_odds[r_lo:r_hi, c_lo:c_hi]
        if kernels.AVAILABLE:
            mask = self._fan_mask(r_hi - r_lo, c_hi - c_lo)
            polygon, cells = kernels.fan_cells(
                free_endpoints,
                endpoints,
                float(self.origin[0]),
                float(self.origin[1]),
                res,
                int(c_lo),
                int(r_lo),
                _POLY_SHIFT,
            )
            self._apply_fan(mask, polygon, cells, r_lo, c_lo)
            return
        mask = np.zeros(window.shape, dtype=np.uint8)
        outline = np.round((free_endpoints - self.origin) / res * (1 << _POLY_SHIFT)).astype(np.int32)
        outline -= np.array([c_lo, r_lo], dtype=np.int32) << _POLY_SHIFT
        # The polygon is in cell-corner coordinates; cv2 treats integer coordinates as pixel
        # centres, so shift by half a cell.
        outline -= 1 << (_POLY_SHIFT - 1)
        cv2.fillPoly(mask, [outline.reshape(-1, 1, 2)], 1, lineType=cv2.LINE_8, shift=_POLY_SHIFT)
        cells = np.floor((endpoints - self.origin) / res).astype(np.intp)
        free = mask.view(bool)
        occupied_rows, occupied_cols = np.divmod(
            np.unique(cells[:, 1] * self.log_odds.shape[1] + cells[:, 0]), self.log_odds.shape[1]
        )
        free[occupied_rows - r_lo, occupied_cols - c_lo] = False
        limit = self.log_odds_limit
        freed = np.maximum(window[free] + self.log_odds_free, -limit)
        window[free] = freed
        self.probability[r_lo:r_hi, c_lo:c_hi][free] = _probability(freed)
        hit = np.minimum(self.log_odds[occupied_rows, occupied_cols] + self.log_odds_occupied, limit)
        self.log_odds[occupied_rows, occupied_cols] = hit
        self.probability[occupied_rows, occupied_cols] = _probability(hit)

    def to_occupancy_grid(self) -> OccupancyGrid:
        """The probabilities of this level, cropped to the observed cells."""
        observed = self.log_odds != 0
        if not observed.any():
            return OccupancyGrid(
                self.resolution,
                (float(self.origin[0]), float(self.origin[1])),
                np.full((1, 1), 0.5, dtype=np.float32),
            )
        rows = np.flatnonzero(observed.any(axis=1))
        cols = np.flatnonzero(observed.any(axis=0))
        r0, r1, c0, c1 = rows[0], rows[-1] + 1, cols[0], cols[-1] + 1
        if self._probability_exact and not self._probability_deferred:
            # A rebuilt map's probabilities were just computed from its log-odds (the same numbers).
            probabilities = self.probability[r0:r1, c0:c1].copy()
        else:
            crop = self.log_odds[r0:r1, c0:c1].astype(np.float64)
            probabilities = (1.0 / (1.0 + np.exp(-crop))).astype(np.float32)
        origin = (float(self.origin[0] + c0 * self.resolution), float(self.origin[1] + r0 * self.resolution))
        return OccupancyGrid(self.resolution, origin, probabilities)
