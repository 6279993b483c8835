"""Wall segments and their openings, from the wall planes of a segmentation.

A wall *plane* is infinite and may gather several coplanar faces (the room sides of one corridor
wall, say). A wall *segment* is one bounded face: its extent along the wall and its height. The
steps, per wall plane:

1. Its member points in wall coordinates: u along the wall (the plane's first axis), z up.
2. Columns of ``cell_m`` along u holding any point; runs of columns separated by gaps of at least
   ``split_gap_m`` are separate segments (a door keeps its column: the lintel above it is seen).
3. Openings: the segment's (u, z) occupancy image, closed by ``closing_cells`` to fill the gaps
   between scan lines, is searched for empty rectangles with wall on both sides (the jambs) and
   above (the lintel). Touching the floor makes a door, else a window with its sill. Width, sill
   and head are then read from the points themselves: the innermost wall points at each jamb,
   the lowest lintel point, the highest sill point. An occlusion shadow (behind a pillar) reaches
   from floor to ceiling and has no lintel, so it is not taken for an opening.
4. The observed side: the side of the face where the floor was seen (the rover's side). The
   thickness is the distance to a parallel face looking the other way within ``max_thickness_m``
   behind it and overlapping it along the wall (the other side of the same wall, seen from the
   next room), else ``default_thickness_m``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray

from roverscan.cloud.build import PointSource
from roverscan.segment.planes import UP, Plane, PlaneKind, Segmentation, fit_plane
from roverscan.segment.spaces import map_cells

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class WallParams:
    """Tuning of wall segments and opening detection."""

    cell_m: float = 0.05  # occupancy cell along u and z
    split_gap_m: float = 0.5  # empty columns this long split a plane into segments
    min_segment_length_m: float = 0.3
    min_segment_points: int = 100
    closing_cells: int = 2  # binary closing iterations (3×3) before searching for openings
    min_opening_width_m: float = 0.5
    max_opening_width_m: float = 3.5
    min_opening_height_m: float = 0.6
    min_lintel_m: float = 0.1  # wall above an opening's head, up to the ceiling
    min_fill: float = 0.6  # empty share of the opening's bounding box
    min_support: float = 0.6  # share of columns/rows backing the lintel and the jambs
    door_floor_tolerance_m: float = 0.15  # an opening starting this close to the floor is a door
    jamb_margin_m: float = 0.08  # points this far inside the head/sill are used to find jambs
    default_thickness_m: float = 0.2
    min_thickness_m: float = 0.05
    max_thickness_m: float = 0.5
    side_probe_m: float = 0.6  # floor points within this distance of a face tell its observed side
    reveal_min_depth_m: float = 0.04  # points this far behind the face are on a reveal, head or sill
    reveal_search_m: float = 0.12  # a head's (sill's) points within this of the face's estimate
    reveal_min_points: int = 10
    jamb_window_m: float = 0.02  # a door's jamb face: the densest window of this width ...
    jamb_min_share: float = 0.3  # ... holding at least this share of the points near the jamb
    # ... and at least this many: a door passed once at 1.3 m shows each jamb face to the
    # horizontal lidar in 5–10 precise returns (new building, true poses: 10 required lost them).
    jamb_min_points: int = 5
    # With the cloud's range σ, only returns measured this precisely count towards a jamb face:
    # the horizontal lidar sweeps a door's jamb face from near (σ 0.5 mm), while the room behind
    # the door, seen through it from 2–4 m (σ 2–4 cm), piles up by chance in some 2 cm window.
    jamb_max_sigma_m: float = 0.005
    # Where a jamb face holds too few precise returns, the bound for those that place it instead
    # (inside the wall's thickness, where the room behind is not). A door passed 1.2-1.3 m away
    # shows its jamb faces at 1.4-1.6 m, where the RPLidar's σ steps from 0.5 mm to 1 % of the
    # range: held to 5 mm, a face kept 2-3 of its returns and the row's strays placed the jamb
    # (two-rover corridor seed 7 door-1 −2.8 cm on one SLAM's maps); up to 2 m (σ 2 cm) it keeps
    # those deeper behind the wall's face than 3 σ (docs/processing.md, round 19).
    jamb_face_max_sigma_m: float = 0.02
    # A door passed once at 1.3 m shows each face in 3-5 precise returns, each of its own scan
    # and pose (±1.5 cm along the wall under the SLAM): three place a face 1.4 cm off (new
    # building door-6, two rovers seed 7), so a face takes at least four.
    jamb_min_precise_points: int = 4
    jamb_precise_window_m: float = 0.04
    row_reach_m: float = 0.15  # the row's returns are followed this far into the opening's box ...
    row_max_gap_m: float = 0.03  # ... while consecutive returns are no further apart than this
    # ... and the jamb is the mean of the innermost this many. Each return is one revolution's,
    # with that revolution's pose error along the wall (±1.5 cm under the SLAM); the innermost
    # alone is the most inward of them (new building ×3 door-6, seeds 1 / 8: 3.0 / 3.4 cm in).
    row_jamb_returns: int = 2
    jamb_precise_min_share: float = 0.3
    # With the points' times: a door's width from pairs of precise jamb-face returns, one on each
    # jamb, measured within this time of each other: in one revolution of the horizontal lidar
    # (0.18 s at 5.5 Hz; both jambs 0.02 s apart), whose pose error along the wall (±1.5 cm from
    # revolution to revolution under the SLAM) both then share ...
    jamb_pair_window_s: float = 0.1
    jamb_min_pairs: int = 1  # ... when at least this many such pairs exist
    # A window's jambs from the vertical lidar's lines (with the points' times): a line is one
    # revolution's points (runs of times without a gap over line_gap_s), a pass a run of lines
    # without a gap over pass_gap_s. A line holding points between the sill and the head up to
    # line_reach_m into the opening's box is on the wall; the innermost one holding fewer than
    # straddle_share of its pass's median count of such points crosses the jamb.
    line_gap_s: float = 0.05
    pass_gap_s: float = 0.5
    line_reach_m: float = 0.15
    straddle_share: float = 0.7


@dataclass
class Opening:
    """A door or window found as a gap in a wall segment; u along the wall, heights above the floor."""

    kind: str  # "door" or "window"
    u_start_m: float
    u_end_m: float
    sill_m: float
    head_m: float

    @property
    def width_m(self) -> float:
        """Jamb to jamb."""
        return self.u_end_m - self.u_start_m

    @property
    def height_m(self) -> float:
        """Sill (or floor) to head."""
        return self.head_m - self.sill_m


@dataclass
class WallSegment:
    """One bounded wall face: n · p = offset on it, u along it, from the floor up to ``top_z_m``.

    ``normal`` points to the side the face was observed from (the room the rover was in).
    """

    plane_index: int
    normal: FloatArray
    offset_m: float
    u_axis: FloatArray
    u_min_m: float
    u_max_m: float
    floor_z_m: float
    top_z_m: float
    points: int
    rms_m: float
    openings: list[Opening] = field(default_factory=list)
    thickness_m: float = 0.2
    thickness_measured: bool = False
    partner: int | None = None  # index of the segment on the other side of the same wall
    # The plumb least-squares plane through this face's own points (the plane's members in its
    # run of columns): its unit normal (the plane's sign) and centroid; None when not fitted.
    own_normal: FloatArray | None = None
    own_centroid: FloatArray | None = None

    @property
    def length_m(self) -> float:
        """Extent along the wall."""
        return self.u_max_m - self.u_min_m

    @property
    def height_m(self) -> float:
        """Floor to the top of the face."""
        return self.top_z_m - self.floor_z_m

    def point_at(self, u: float) -> FloatArray:
        """The face's point (x, y) at ``u`` along the wall."""
        p = self.normal * self.offset_m + u * self.u_axis
        return np.asarray(p[:2], dtype=np.float64)

    @property
    def start_xy(self) -> FloatArray:
        """The face's end at ``u_min_m``."""
        return self.point_at(self.u_min_m)

    @property
    def end_xy(self) -> FloatArray:
        """The face's end at ``u_max_m``."""
        return self.point_at(self.u_max_m)

    def summary(self) -> dict[str, Any]:
        """The segment as plain numbers, for reports."""
        return {
            "plane": self.plane_index,
            "start_xy_m": [round(float(c), 3) for c in self.start_xy],
            "end_xy_m": [round(float(c), 3) for c in self.end_xy],
            "length_m": round(self.length_m, 3),
            "height_m": round(self.height_m, 3),
            "thickness_m": round(self.thickness_m, 3),
            "thickness": "measured" if self.thickness_measured else "default",
            "points": self.points,
            "openings": len(self.openings),
        }


def plane_height_at(plane: Plane, xy: FloatArray) -> float:
    """z of a (near-horizontal) plane above the point ``xy``."""
    n = plane.normal
    return float((plane.offset_m - n[0] * xy[0] - n[1] * xy[1]) / n[2])


def _runs(mask: NDArray[np.bool_]) -> list[tuple[int, int]]:
    """Start and end (inclusive) indices of the runs of True in a 1D mask."""
    padded = np.concatenate([[False], mask, [False]])
    edges = np.flatnonzero(np.diff(padded.astype(np.int8)))
    return [(int(a), int(b) - 1) for a, b in zip(edges[::2], edges[1::2], strict=True)]


def _line_spacing(u: FloatArray, max_spacing_m: float = 0.1) -> float:
    """Median spacing of the vertical scan lines among wall points' u positions (0 if unknown)."""
    if u.size < 4:
        return 0.0
    s = np.sort(u)
    lines = np.split(s, np.flatnonzero(np.diff(s) > 0.015) + 1)
    centres = np.array([line.mean() for line in lines])
    if centres.size < 3:
        return 0.0
    gaps = np.diff(centres)
    gaps = gaps[gaps < max_spacing_m]
    return float(np.median(gaps)) if gaps.size else 0.0


# Points of one vertical scan line lie within this width along the wall (range noise, slant).
LINE_WIDTH_M = 0.015


def _jamb(
    u: FloatArray,
    z: FloatArray,
    inward: float,
    box_edge: float,
    through_u: FloatArray,
    row_u: FloatArray | None,
    row_max_gap: float,
    row_returns: int,
) -> float:
    """The jamb's position along the wall from the wall points beside it.

    The horizontal lidar's row sweeps the jamb at a fraction of a line spacing: its innermost
    point is the jamb (with ``row_u``, the mean of its innermost ``row_returns``: each return is
    one revolution's, placed with that revolution's pose). The row is the horizontal lidar's points
    (``row_u``: their positions along the wall, from the cloud's source labels) or, without labels,
    the densest 1 cm of heights (one height, far denser than any other; near a jamb the vertical
    lines can make that test fail). Otherwise the jamb lies between the last vertical scan line on
    the wall beside the opening and the first line that passes through it (seen on the lintel
    above, or the wall below a sill: ``through_u``); the midpoint of the two is unbiased, with an
    error within half the local line spacing. Without a line seen through the opening, half the
    median line spacing beyond the innermost wall line. ``box_edge``: where the opening's
    occupancy box ends, the jamb when there are no points beside it, and where the row is followed
    from into the box while it carries on without a gap over ``row_max_gap``.
    """
    if u.size == 0:
        return box_edge
    if row_u is not None:
        if row_u.size >= 3:
            r = np.sort(row_u * inward)
            start = np.searchsorted(r, box_edge * inward, side="right")
            gaps = np.flatnonzero(np.diff(r[max(start - 1, 0) :]) > row_max_gap)
            if start > 0 and gaps.size:
                r = r[: max(start - 1, 0) + gaps[0] + 1]
            return float(r[-row_returns:].mean() * inward)
    else:
        rows = np.round(z / 0.01).astype(np.int64)  # the row is level within millimetres
        values, counts = np.unique(rows, return_counts=True)
        densest = int(np.argmax(counts))
        if counts.size > 3 and counts[densest] > 4 * np.median(counts):
            in_row = u[rows == values[densest]]
            return float(in_row.max() if inward > 0 else in_row.min())
    inner = u * inward
    edge = float(inner.max())
    last = float(inner[inner > edge - LINE_WIDTH_M].mean())  # the innermost line on the wall
    if through_u.size:
        through = through_u * inward
        ahead = through[through > last + LINE_WIDTH_M]
        if ahead.size and ahead.min() - last < 0.1:
            first = float(ahead[ahead < ahead.min() + LINE_WIDTH_M].mean())  # the first line through
            return 0.5 * (last + first) * inward
    return edge * inward + inward * 0.5 * _line_spacing(u)


@dataclass(frozen=True)
class ScanLines:
    """The vertical lidar's scan lines among some points (``scan_lines``): ``of_point`` is each
    point's line, an index into ``start_s`` (the time of the line's first point) and ``rover`` (its
    rover), −1 for a point on no line. Lines are numbered in the order of (rover, time)."""

    of_point: NDArray[np.int64]
    start_s: FloatArray
    rover: NDArray[np.int64]


def scan_lines(
    t: FloatArray,
    gap_s: float,
    rover: NDArray[np.integer[Any]] | None = None,
    on_line: NDArray[np.bool_] | None = None,
) -> ScanLines:
    """Each point's vertical scan line: one rover's points (``rover``, each point's; one rover
    without it) sorted by time ``t``, a gap over ``gap_s`` starts the next line (one revolution
    sweeps a wall in ~0.04 s). Only the points of ``on_line`` (all without it) are on lines."""
    t = np.asarray(t, dtype=np.float64)
    of_point = np.full(t.size, -1, dtype=np.int64)
    chosen = np.arange(t.size) if on_line is None else np.flatnonzero(on_line)
    key = np.zeros(chosen.size, np.int64) if rover is None else np.asarray(rover, np.int64)[chosen]
    if chosen.size == 0:
        return ScanLines(of_point, np.zeros(0), np.zeros(0, np.int64))
    order = np.lexsort((t[chosen], key))  # by rover, then by time (ties kept in order)
    ts, ks = t[chosen][order], key[order]
    starts = np.concatenate([[True], (np.diff(ts) > gap_s) | (np.diff(ks) != 0)])
    of_point[chosen[order]] = np.cumsum(starts) - 1
    return ScanLines(of_point, ts[starts], ks[starts])


def _jamb_from_lines(
    band_u: FloatArray,
    band_line: NDArray[np.int64],
    off_u: FloatArray,
    off_line: NDArray[np.int64],
    lines: ScanLines,
    inward: float,
    p: WallParams,
) -> float | None:
    """A window's jamb from the vertical lidar's lines beside it, each pass by itself.

    ``band_u`` / ``band_line``: position along the wall and line of the face points between the
    sill and the head (beside the opening and up to ``line_reach_m`` into its box), ``off_u`` /
    ``off_line`` those of the points below the sill and above the head, which every line holds
    whether it crosses the wall or the opening; the lines' times and rovers are ``lines``. Each line
    lies at the mean of its points; it is on the wall where it holds two or more band points. Per
    pass (one rover's lines without a gap over ``pass_gap_s``) the jamb is midway between the
    innermost line on the wall and the next line beyond it (the first through the opening, more than
    ``LINE_WIDTH_M`` on), or at the innermost wall line itself where that holds fewer than
    ``straddle_share`` of the pass's median band points: the line is slanted along the wall by the
    rover's motion during the sweep (0.3 cm per metre of height at 0.25 m/s) and crosses the jamb,
    on the wall over part of the window's height. The passes' jambs are averaged. None without a
    pass that has both kinds of line.
    """
    if band_u.size == 0 or off_u.size == 0:
        return None
    ids, inverse = np.unique(off_line, return_inverse=True)
    known = np.isin(band_line, ids)
    band_index = np.searchsorted(ids, band_line[known])
    band_counts = np.bincount(band_index, minlength=ids.size)
    sums = np.bincount(inverse, weights=off_u, minlength=ids.size)
    sums += np.bincount(band_index, weights=band_u[known], minlength=ids.size)
    pos = sums / (np.bincount(inverse, minlength=ids.size) + band_counts) * inward
    on_wall = band_counts >= 2
    jambs = []
    new_pass = (np.diff(lines.start_s[ids]) > p.pass_gap_s) | (np.diff(lines.rover[ids]) != 0)
    for part in np.split(np.arange(ids.size), np.flatnonzero(new_pass) + 1):
        wall, through = pos[part][on_wall[part]], pos[part][~on_wall[part]]
        if not wall.size or not through.size:
            continue
        k = int(np.argmax(wall))
        last = float(wall[k])
        ahead = through[through > last + LINE_WIDTH_M]
        if not ahead.size or ahead.min() - last > 0.1:
            continue
        counts = band_counts[part][on_wall[part]]
        if counts.size >= 3 and counts[k] < p.straddle_share * float(np.median(counts)):
            jambs.append(last)
        else:
            jambs.append(0.5 * (last + float(ahead.min())))
    return float(np.mean(jambs)) * inward if jambs else None


def _find_openings(
    u: FloatArray,
    z: FloatArray,
    u0: float,
    z0: float,
    z1: float,
    p: WallParams,
    row: NDArray[np.bool_] | None = None,
    precise: NDArray[np.bool_] | None = None,
    lines: ScanLines | None = None,
) -> list[Opening]:
    """Openings of one segment from its points' wall coordinates (z above the floor at z0);
    ``row`` marks the horizontal lidar's points, when known, and ``precise`` those measured from
    near (the row beside a jamb is; returns from behind the opening that fall into the wall's band
    are not). ``lines`` tells each vertical-lidar point's scan line (``scan_lines``; none for the
    horizontal lidar's): with them a jamb the row does not reach is placed by
    ``_jamb_from_lines``. Each jamb is placed by ``_place_jamb``."""
    from scipy import ndimage

    cell = p.cell_m
    cols = int(np.ceil((u.max() - u0) / cell)) + 1
    rows = int(np.ceil((z1 - z0) / cell))
    if cols < 3 or rows < 3:
        return []
    ci = np.clip(((u - u0) / cell).astype(np.int64), 0, cols - 1)
    ri = np.clip(((z - z0) / cell).astype(np.int64), 0, rows - 1)
    occupied = np.zeros((rows, cols), dtype=bool)
    occupied[ri, ci] = True
    closed = ndimage.binary_closing(
        np.pad(occupied, p.closing_cells, mode="edge"), iterations=p.closing_cells
    )[p.closing_cells : -p.closing_cells, p.closing_cells : -p.closing_cells]
    regions, _count = ndimage.label(~closed)
    openings: list[Opening] = []
    lintel_rows = max(1, round(p.min_lintel_m / cell))
    # The vertical lidar's points, and the row's points that can place a jamb (the precise ones).
    vertical = np.ones(u.size, dtype=bool) if row is None else ~row
    jamb_row = row if row is None or precise is None else row & precise
    for k, slices in enumerate(ndimage.find_objects(regions), start=1):
        if slices is None:
            continue
        rs, cs = slices
        r0, r1, c0, c1 = rs.start, rs.stop - 1, cs.start, cs.stop - 1
        width, height = (c1 - c0 + 1) * cell, (r1 - r0 + 1) * cell
        if not (p.min_opening_width_m <= width <= p.max_opening_width_m and height >= p.min_opening_height_m):
            continue
        if c0 == 0 or c1 == cols - 1 or r1 >= rows - lintel_rows:
            continue  # no jamb on one side, or no lintel: the end of what was seen, not an opening
        box = regions[r0 : r1 + 1, c0 : c1 + 1] == k
        if box.mean() < p.min_fill:
            continue
        lintel = occupied[r1 + 1 :, c0 : c1 + 1].any(axis=0).mean()
        jamb_rows = slice(r0, r1 + 1)
        left = closed[jamb_rows, max(c0 - 2, 0) : c0].any(axis=1).mean()
        right = closed[jamb_rows, c1 + 1 : c1 + 3].any(axis=1).mean()
        if min(lintel, left, right) < p.min_support:
            continue
        is_door = r0 * cell <= p.door_floor_tolerance_m
        lo_u, hi_u = u0 + c0 * cell, u0 + (c1 + 1) * cell
        bottom, top = r0 * cell, (r1 + 1) * cell
        # The measured edges, from the points: innermost jamb points within the opening's height,
        # lowest lintel point and highest sill point between the jambs.
        band = (z - z0 > bottom + p.jamb_margin_m) & (z - z0 < top - p.jamb_margin_m)
        # Points of the scan lines through the opening: on the lintel above it, below a sill.
        off_band = (
            ((z - z0 > top + 0.5 * cell) | ((z - z0 < bottom - 0.5 * cell) & (z - z0 > 0.3)))
            & (u > lo_u - 0.5)
            & (u < hi_u + 0.5)
        )
        jamb = (u, z, band, off_band, vertical, jamb_row, lines, p)
        u_start = _place_jamb(lo_u, +1.0, *jamb)
        u_end = _place_jamb(hi_u, -1.0, *jamb)
        between = (u > u_start + p.jamb_margin_m) & (u < u_end - p.jamb_margin_m)
        above = z[between & (z - z0 >= top - cell)] - z0
        head = float(above.min()) if above.size else top
        sill = 0.0
        if not is_door:
            below = z[between & (z - z0 <= bottom + cell)] - z0
            sill = float(below.max()) if below.size else bottom
        openings.append(Opening("door" if is_door else "window", u_start, u_end, sill, head))
    openings.sort(key=lambda o: o.u_start_m)
    return openings


def _place_jamb(
    edge: float,
    inward: float,
    u: FloatArray,
    z: FloatArray,
    band: NDArray[np.bool_],
    off_band: NDArray[np.bool_],
    vertical: NDArray[np.bool_],
    jamb_row: NDArray[np.bool_] | None,
    lines: ScanLines | None,
    p: WallParams,
) -> float:
    """One jamb of an opening whose occupancy box ends at ``edge`` along the wall, the opening on
    the side of ``inward`` (+1: the start jamb, −1: the end jamb), from the segment's points
    (``_find_openings``: ``band`` between the opening's sill and head, ``off_band`` above and below
    it, ``vertical`` the vertical lidar's, ``jamb_row`` the row's precise ones). The row's returns
    beside the jamb and up to ``row_reach_m`` into the box; where they are fewer than three and the
    lines are known, the vertical lines by time (``_jamb_from_lines``); otherwise ``_jamb``.
    Distances are taken on ``inward`` × u, which mirrors the end jamb onto the start's case."""
    s, e = u * inward, edge * inward
    beside = s > e - 0.5
    row_u = None if jamb_row is None else u[band & jamb_row & (s < e + p.row_reach_m) & beside]
    if lines is not None and (row_u is None or row_u.size < 3):
        # Where the row does not reach the jamb (a window): the vertical lines, by time.
        near = vertical & beside
        wall = near & band & (s < e + p.line_reach_m)
        off = near & off_band & (s < e + 0.5)
        found = _jamb_from_lines(u[wall], lines.of_point[wall], u[off], lines.of_point[off], lines, inward, p)
        if found is not None:
            return found
    side = band & (s < e + p.cell_m) & beside
    through = u[off_band & (s > e - p.cell_m)]
    return _jamb(u[side], z[side], inward, edge, through, row_u, p.row_max_gap_m, p.row_jamb_returns)


def _jamb_face(u: FloatArray, p: WallParams, precise: bool = False) -> float | None:
    """Where a door's jamb face lies along the wall, from the points inside the wall near it.

    The jamb face is perpendicular to the wall: its points pile up at one u, within the range
    noise, wherever the horizontal lidar swept it (a door the rover drove through or passed
    close by). Points of the room behind the wall, or of the wall's far face, spread evenly.
    The face is the median of the densest ``jamb_window_m`` of points when that window holds
    at least ``jamb_min_share`` of them (and ``jamb_min_points``); otherwise None: no face seen.
    """
    least = p.jamb_min_precise_points if precise else p.jamb_min_points
    share = p.jamb_precise_min_share if precise else p.jamb_min_share
    if u.size < least:
        return None
    s = np.sort(u)
    width = p.jamb_precise_window_m if precise else p.jamb_window_m
    ends = np.searchsorted(s, s + width, side="right")
    counts = ends - np.arange(s.size)  # the points in [s_i, s_i + width]
    densest = int(np.argmax(counts))
    if counts[densest] < max(least, share * u.size):
        return None
    return float(np.median(s[densest : ends[densest]]))


def _refine_with_reveals(
    openings: list[Opening],
    u: FloatArray,
    depth: FloatArray,
    z: FloatArray,
    p: WallParams,
    precise: NDArray[np.bool_] | None = None,
    stamps: FloatArray | None = None,
    rover: NDArray[np.uint8] | None = None,
    near_faces: NDArray[np.bool_] | None = None,
) -> None:
    """Heads and sills from the opening's own horizontal surfaces, where the lidars saw them.

    ``u``, ``depth`` (behind the face, > 0) and ``z`` (above the floor) are the cloud's points
    inside the wall's thickness near this face. The lintel's underside and the sill's top span
    the thickness; the median height of their points is the head (sill), unbiased, where the
    lowest face point above the opening lies below the head by the range noise (the extreme of
    many noisy samples: 3 to 5 cm on the corridor's windows). ``precise`` marks the points whose
    range σ is within ``jamb_max_sigma_m``: they place a door's jamb face, or where a face has too
    few of them, the points of ``near_faces`` do (range σ within ``jamb_face_max_sigma_m``, and
    deeper behind the face than three of their σ: the wall's face seen from as far is not).
    ``stamps`` (the points' times) pair the precise returns of the two jambs: see ``_paired_width``;
    ``rover`` (which rover measured each point, a team's cloud) pairs only one rover's returns.
    """
    for opening in openings:
        found = (opening.u_start_m, opening.u_end_m)
        across = (u > opening.u_start_m + p.jamb_margin_m) & (u < opening.u_end_m - p.jamb_margin_m)
        inside = across & (depth > p.reveal_min_depth_m)
        head = z[inside & (np.abs(z - opening.head_m) < p.reveal_search_m)]
        if head.size >= p.reveal_min_points:
            opening.head_m = float(np.median(head))
        if opening.kind == "door":
            # The jambs' faces, swept by the horizontal lidar through the door.
            on_faces = (depth > p.reveal_min_depth_m) & (z > 0.05) & (z < opening.head_m - p.jamb_margin_m)
            low = on_faces if precise is None else on_faces & precise
            for side in ("start", "end"):
                edge = opening.u_start_m if side == "start" else opening.u_end_m
                by_edge = np.abs(u - edge) < p.reveal_search_m
                face = _jamb_face(u[low & by_edge], p, precise is not None)
                if face is None and near_faces is not None:
                    # Too few precise returns: those measured from near enough for a face.
                    face = _jamb_face(u[on_faces & near_faces & by_edge], p, True)
                if face is not None:
                    if side == "start":
                        opening.u_start_m = face
                    else:
                        opening.u_end_m = face
            if precise is not None and stamps is not None:
                width = _paired_width(u[low], stamps[low], found, p, None if rover is None else rover[low])
                if width is not None:
                    centre = 0.5 * (opening.u_start_m + opening.u_end_m)
                    opening.u_start_m, opening.u_end_m = centre - 0.5 * width, centre + 0.5 * width
        if opening.kind == "window":
            sill = z[inside & (np.abs(z - opening.sill_m) < p.reveal_search_m)]
            if sill.size >= p.reveal_min_points:
                opening.sill_m = float(np.median(sill))


def _paired_width(
    u: FloatArray,
    t: FloatArray,
    edges: tuple[float, float],
    p: WallParams,
    rover: NDArray[np.uint8] | None = None,
) -> float | None:
    """A door's width from its jambs' precise returns (``u`` along the wall, ``t`` their times)
    near the jambs found first (``edges``): the median of the differences of every pair, one
    return on each jamb, measured within ``jamb_pair_window_s`` of each other; None with fewer
    than ``jamb_min_pairs`` pairs. With ``rover`` (each return's rover) a pair is one rover's:
    two rovers' times are on one clock, but returns of two rovers within 0.1 s share no pose.

    Each jamb face placed by itself carries the pose error of the scans that saw it: under the
    SLAM the rover's position along the wall errs by ±1.5 cm from scan to scan, and a jamb seen
    in two or three scans lands 2 cm off (corridor seeds 1 and 2: a door 2.1 / 2.2 cm too narrow),
    or, with fewer than four precise returns, falls back to the row's innermost return, of
    another pass. Returns measured a few scans apart share most of that error, and their
    difference is the width.
    """
    start = np.abs(u - edges[0]) < p.reveal_search_m
    end = np.abs(u - edges[1]) < p.reveal_search_m
    if not start.any() or not end.any():
        return None
    close = np.abs(t[end][:, None] - t[start][None, :]) < p.jamb_pair_window_s
    if rover is not None:
        close &= rover[end][:, None] == rover[start][None, :]
    if np.count_nonzero(close) < p.jamb_min_pairs:
        return None
    return float(np.median((u[end][:, None] - u[start][None, :])[close]))


FreeTest = Callable[[FloatArray], NDArray[np.bool_]]


def _observed_normal(
    normal: FloatArray,
    offset: float,
    floor_points: FloatArray,
    u_axis: FloatArray,
    u_range: tuple[float, float],
    probe: float,
    is_free: FreeTest | None,
) -> FloatArray:
    """The face's normal turned to the side the rover saw it from.

    With a 2D map: the side whose cells just in front of the face (4–12 cm) are free; the other
    side is the wall's own thickness. Without one: the side where more floor points lie near it.
    """
    if is_free is not None:
        us = np.linspace(u_range[0], u_range[1], max(int((u_range[1] - u_range[0]) / 0.05), 2))
        on_face = normal[None, :2] * offset + us[:, None] * u_axis[None, :2]
        votes = 0
        for depth in (0.04, 0.08, 0.12):
            votes += int(np.count_nonzero(is_free(on_face + depth * normal[:2])))
            votes -= int(np.count_nonzero(is_free(on_face - depth * normal[:2])))
        if votes != 0:
            return normal if votes > 0 else -normal
    if len(floor_points):
        fu = floor_points @ u_axis
        near = (fu > u_range[0]) & (fu < u_range[1])
        d = floor_points[near] @ normal - offset
        front = np.count_nonzero((d > 0.02) & (d < probe))
        back = np.count_nonzero((d < -0.02) & (d > -probe))
        if front != back:
            return normal if front > back else -normal
    return normal


def wall_segments(
    points: FloatArray,
    segmentation: Segmentation,
    params: WallParams | None = None,
    is_free: FreeTest | None = None,
    source: NDArray[np.uint8] | None = None,
    range_sigma: FloatArray | None = None,
    stamps: FloatArray | None = None,
    rover: NDArray[np.uint8] | None = None,
) -> list[WallSegment]:
    """The bounded wall faces of a segmentation, with their openings and thickness; see the module text.

    ``is_free(xy (N, 2)) -> (N,) bool`` says which map positions the 2D map saw free
    (``grid_free_test``); it tells each face's observed side. ``source`` (the cloud's
    ``PointSource`` per point) tells the horizontal lidar's row, whose innermost point beside an
    opening is its jamb. ``range_sigma`` (the cloud's datasheet range σ per point) keeps a door's
    jamb faces, pairs and the row beside them to the precise returns (``jamb_max_sigma_m``; a face
    with too few to those within ``jamb_face_max_sigma_m``); with it, ``stamps`` (the points'
    times) measure a door's width from pairs of its jambs' returns seen together, by one rover
    where ``rover`` (the cloud's rover per point, a team's cloud) tells them apart. The times (and
    rovers) also tell the vertical lidar's scan lines and passes apart, which place a window's
    jambs (``_jamb_from_lines``).
    """
    p = params or WallParams()
    pts = np.asarray(points, dtype=np.float64)
    # The points measured precisely enough to place a door's jamb face.
    precise_all = None if range_sigma is None else np.asarray(range_sigma) <= p.jamb_max_sigma_m
    floor, ceiling = segmentation.floor, segmentation.ceiling
    floor_points = pts[floor.inliers] if floor is not None else np.zeros((0, 3))
    if len(floor_points) > 400_000:  # enough to tell a side; keeps large clouds fast
        floor_points = floor_points[:: len(floor_points) // 400_000 + 1]
    segments: list[WallSegment] = []
    for index, plane in enumerate(segmentation.planes):
        if plane.kind != PlaneKind.WALL:
            continue
        support = plane.inliers if plane.reach is None else np.union1d(plane.inliers, plane.reach)
        members = pts[support]
        member_row = None if source is None else np.asarray(source)[support] == PointSource.HORIZONTAL
        member_precise = None if precise_all is None else precise_all[support]
        normal = plane.normal.copy()
        u_axis = np.cross(UP, normal)
        u_axis /= np.linalg.norm(u_axis)
        u = members @ u_axis
        z = members[:, 2]
        cols = np.floor((u - u.min()) / p.cell_m).astype(np.int64)
        filled = np.zeros(int(cols.max()) + 1, dtype=bool)
        filled[cols] = True
        # Close gaps shorter than split_gap_m, then each run of columns is one segment.
        gap_cols = round(p.split_gap_m / p.cell_m)
        for a, b in _runs(~filled):
            if b - a + 1 < gap_cols:
                filled[a : b + 1] = True
        for a, b in _runs(filled):
            in_run = (cols >= a) & (cols <= b)
            if np.count_nonzero(in_run) < p.min_segment_points:
                continue
            su, sz, sp = u[in_run], z[in_run], members[in_run]
            u_min, u_max = float(su.min()), float(su.max())
            if u_max - u_min < p.min_segment_length_m:
                continue
            mid = sp.mean(axis=0)[:2]
            z0 = plane_height_at(floor, mid) if floor is not None else float(sz.min())
            z1 = plane_height_at(ceiling, mid) if ceiling is not None else float(sz.max())
            top = min(float(sz.max()), z1) if ceiling is None else z1
            rms = float(np.sqrt(np.mean((sp @ normal - plane.offset_m) ** 2)))
            own_normal = fit_plane(sp, plumb=True)[0]
            own_normal = own_normal if float(own_normal @ normal) >= 0.0 else -own_normal
            seen_normal = _observed_normal(
                normal, plane.offset_m, floor_points, u_axis, (u_min, u_max), p.side_probe_m, is_free
            )
            sign = float(seen_normal @ normal)
            seg_u_axis = np.cross(UP, seen_normal)
            seg_u = su * sign  # u along the observed-side axis
            row = None if member_row is None else member_row[in_run]
            precise_run = None if member_precise is None else member_precise[in_run]
            lines = None
            if stamps is not None:
                # Each vertical-lidar point's scan line, one rover's lines apart from another's.
                lines = scan_lines(
                    np.asarray(stamps)[support][in_run],
                    p.line_gap_s,
                    None if rover is None else np.asarray(rover)[support][in_run],
                    None if row is None else ~row,
                )
            openings = _find_openings(seg_u, sz, float(seg_u.min()), z0, z1, p, row, precise_run, lines)
            if openings:
                depth = plane.offset_m * sign - pts @ seen_normal
                near = (depth > 0.0) & (depth < p.max_thickness_m)
                near &= np.abs(pts @ seg_u_axis - 0.5 * (seg_u.min() + seg_u.max())) < 0.5 * (u_max - u_min)
                precise = None if precise_all is None else precise_all[near]
                near_faces = None
                if range_sigma is not None:
                    # For a face with too few precise returns: those within jamb_face_max_sigma_m
                    # deeper than three of their σ (the wall's own face, seen from as far, is not).
                    sigma_near = np.asarray(range_sigma)[near]
                    near_faces = (sigma_near <= p.jamb_face_max_sigma_m) & (depth[near] > 3.0 * sigma_near)
                times = None if stamps is None else np.asarray(stamps)[near]
                by = None if rover is None else np.asarray(rover)[near]
                _refine_with_reveals(
                    openings,
                    pts[near] @ seg_u_axis,
                    depth[near],
                    pts[near, 2] - z0,
                    p,
                    precise,
                    times,
                    by,
                    near_faces,
                )
            segments.append(
                WallSegment(
                    plane_index=index,
                    normal=seen_normal,
                    offset_m=plane.offset_m * sign,
                    u_axis=seg_u_axis,
                    u_min_m=float(seg_u.min()),
                    u_max_m=float(seg_u.max()),
                    floor_z_m=z0,
                    top_z_m=top,
                    points=len(sp),
                    rms_m=rms,
                    openings=openings,
                    thickness_m=p.default_thickness_m,
                    own_normal=own_normal,
                    own_centroid=sp.mean(axis=0),
                )
            )
    _pair_faces(segments, p)
    return segments


def _pair_faces(segments: list[WallSegment], p: WallParams) -> None:
    """Pair each face with the other side of its wall, where that was seen, and set the thickness."""
    for i, a in enumerate(segments):
        best: tuple[float, int] | None = None
        for j, b in enumerate(segments):
            if j == i or float(a.normal @ b.normal) > -0.995:
                continue  # the other side of a wall looks the opposite way
            # b's face lies behind a's: a's normal points away from b
            behind = a.offset_m - float(b.point_at(0.5 * (b.u_min_m + b.u_max_m)) @ a.normal[:2])
            if not p.min_thickness_m <= behind <= p.max_thickness_m:
                continue
            # overlap along a's axis
            bu = sorted(float(b.point_at(s) @ a.u_axis[:2]) for s in (b.u_min_m, b.u_max_m))
            overlap = min(a.u_max_m, bu[1]) - max(a.u_min_m, bu[0])
            if overlap < 0.5 * min(a.length_m, b.length_m):
                continue
            if best is None or behind < best[0]:
                best = (behind, j)
        if best is not None:
            a.thickness_m, a.thickness_measured, a.partner = best[0], True, best[1]


def grid_free_test(
    probabilities: NDArray[np.floating[Any]],
    resolution_m: float,
    origin_xy: tuple[float, float],
    free_below: float = 0.35,
) -> FreeTest:
    """``is_free(xy)`` of an occupancy map (rows along y): inside the map and below ``free_below``."""
    prob = np.asarray(probabilities)

    def is_free(xy: FloatArray) -> NDArray[np.bool_]:
        r, c, inside = map_cells(xy, resolution_m, origin_xy, prob.shape)
        out = np.zeros(len(xy), dtype=bool)
        out[inside] = prob[r[inside], c[inside]] < free_below
        return out

    return is_free
