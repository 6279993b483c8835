"""The approaching rover in a horizontal scan: a small round cluster standing clear of its background.

At the horizontal lidar's height another rover shows its scanner column, a cylinder of diameter
``BodyConfig.scan_cross_section_diameter_m`` centred on its base_link (the seed's Fig. 15: the
"small cyan circle"). Per scan:

1. the valid returns, in angle order, are cut into clusters wherever two neighbours are further
   apart than the beam spacing allows on one surface;
2. a cluster is a candidate when its chord is no wider than the cross-section (plus a margin),
   it has at least ``min_points`` returns, and both neighbours beyond its ends lie clearly further
   away (or return nothing): it stands free in front of the background, as a rover does and a
   pillar, a wall bump or a door frame does not;
3. the circle of the known radius is fitted to the cluster (Gauss-Newton on the point-to-circle
   distance), which puts the centre half a diameter behind the visible surface;
4. when the UWB says how far the peer is, only candidates within ``range_gate_m`` of that range are
   kept — a pole or a table leg of the same size elsewhere is rejected — and of those the one
   closest to the expected range wins.

The centre is returned in the observer's base_link as a :class:`PeerSighting`.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from roverscan.config.rover import BodyConfig, Mount
from roverscan.session.records import LaserScan
from roverscan.team.observations import FloatArray, PeerSighting


@dataclass(frozen=True)
class ScanRoverDetector:
    """Parameters of the cross-section detector (see the module docstring)."""

    diameter_m: float = 0.10
    width_margin_m: float = 0.05
    min_points: int = 2
    max_range_m: float = 3.5
    # Neighbours beyond a cluster's ends must be at least this much further away.
    background_gap_m: float = 0.25
    # Two returns belong to one cluster when closer than this plus the beam spacing.
    cluster_gap_m: float = 0.04
    range_gate_m: float = 0.8
    # Range σ at 0 m; it grows by the same amount per metre (1 % beyond the near range, fewer
    # returns on the cross-section further out).
    range_sigma_m: float = 0.01
    bearing_sigma_rad: float = math.radians(1.0)

    @classmethod
    def for_peer(cls, body: BodyConfig) -> ScanRoverDetector:
        """A detector sized for a peer of the given body."""
        return cls(diameter_m=body.scan_cross_section_diameter_m)

    def candidates(self, scan: LaserScan) -> list[tuple[float, float, float]]:
        """Centres (x, y) in the lidar frame of every free-standing cluster of the right size, each
        with the mean time of its returns (session seconds): the time the peer was there."""
        return self.candidates_of([scan])[0]

    def candidates_of(self, scans: Sequence[LaserScan]) -> list[list[tuple[float, float, float]]]:
        """:meth:`candidates` of every scan, the clusters of all the scans cut, sized and sorted
        out in one pass over their returns laid end to end (a scan's last return always ends a
        cluster); only the few clusters that pass are looked at scan by scan."""
        found: list[list[tuple[float, float, float]]] = [[] for _ in scans]
        kept_scans: list[int] = []
        parts: list[tuple[FloatArray, FloatArray, FloatArray]] = []
        for i, scan in enumerate(scans):
            ok = scan.valid
            angles = scan.angles[ok]
            if angles.size < self.min_points + 2:
                continue
            ranges = scan.ranges[ok]
            times = scan.sample_times[ok]
            if np.any(angles[1:] < angles[:-1]):
                order = np.argsort(angles)
                angles, ranges, times = angles[order], ranges[order], times[order]
            kept_scans.append(i)
            parts.append((angles, ranges, times))
        if not parts:
            return found
        sizes = np.array([len(a) for a, _, _ in parts])
        offsets = np.concatenate([[0], np.cumsum(sizes)])
        angles = np.concatenate([a for a, _, _ in parts])
        ranges = np.concatenate([r for _, r, _ in parts])
        xy = np.column_stack([ranges * np.cos(angles), ranges * np.sin(angles)])
        step = np.diff(angles)
        gap = np.linalg.norm(np.diff(xy, axis=0), axis=1)
        # Neighbours on one surface are at most about one beam spacing apart (plus the incidence).
        allowed = self.cluster_gap_m + 2.5 * np.minimum(ranges[:-1], ranges[1:]) * step
        cut = gap > allowed
        cut[offsets[1:-1] - 1] = True  # no cluster runs from one scan into the next
        breaks = np.flatnonzero(cut) + 1
        starts = np.concatenate([[0], breaks])
        ends = np.concatenate([breaks, [len(ranges)]])
        radius = self.diameter_m / 2.0
        # Size, range and chord of every cluster at once; only the few that pass are looked at.
        nearest = np.minimum.reduceat(ranges, starts)
        chords = np.linalg.norm(xy[ends - 1] - xy[starts], axis=1)
        keep = (
            (ends - starts >= self.min_points)
            & (nearest <= self.max_range_m)
            & (chords <= self.diameter_m + self.width_margin_m)
        )
        owner = np.searchsorted(offsets, starts[keep], side="right") - 1
        max_steps: dict[int, float] = {}
        for part, s, e, near in zip(
            owner.tolist(), starts[keep].tolist(), ends[keep].tolist(), nearest[keep].tolist(), strict=True
        ):
            part_angles, part_ranges, part_times = parts[part]
            first = int(offsets[part])
            if part not in max_steps:
                part_step = np.diff(part_angles)
                max_steps[part] = 3.0 * float(np.median(part_step)) if part_step.size else 0.0
            max_step = max_steps[part]
            s, e = s - first, e - first
            if not (
                _clear_beyond(part_angles, part_ranges, s - 1, s, near, self.background_gap_m, max_step)
                and _clear_beyond(part_angles, part_ranges, e, e - 1, near, self.background_gap_m, max_step)
            ):
                continue
            found[kept_scans[part]].append(
                (*fit_circle_centre(xy[first + s : first + e], radius), float(part_times[s:e].mean()))
            )
        return found

    def detect(
        self,
        scans: Sequence[LaserScan],
        mount: Mount,
        expected_range: Callable[[float], float | None] | None = None,
    ) -> list[PeerSighting]:
        """Sightings of the peer in ``scans`` of a lidar on ``mount``.

        ``expected_range(stamp)`` (from UWB) gates the candidates; without it a scan with more
        than one candidate is skipped, since the peer cannot be told from a look-alike.
        """
        c, s = math.cos(mount.yaw), math.sin(mount.yaw)
        sightings: list[PeerSighting] = []
        for scan, centres in zip(scans, self.candidates_of(scans), strict=True):
            if not centres:
                continue
            base = [(mount.x_m + c * x - s * y, mount.y_m + s * x + c * y) for x, y, _ in centres]
            ranges = [math.hypot(x, y) for x, y in base]
            expected = expected_range(scan.stamp) if expected_range is not None else None
            if expected is None:
                if len(base) != 1:
                    continue
                best = 0
            else:
                misses = [abs(r - expected) for r in ranges]
                best = int(np.argmin(misses))
                if misses[best] > self.range_gate_m:
                    continue
            x, y = base[best]
            sightings.append(
                PeerSighting(
                    stamp=centres[best][2],
                    range_m=ranges[best],
                    bearing_rad=math.atan2(y, x),
                    range_sigma_m=self.range_sigma_m * (1.0 + ranges[best]),
                    bearing_sigma_rad=self.bearing_sigma_rad,
                    source="lidar",
                )
            )
        return sightings


def _clear_beyond(
    angles: FloatArray, ranges: FloatArray, neighbour: int, end: int, near: float, gap: float, max_step: float
) -> bool:
    """True when the return beyond a cluster's end is much further away, or there is none nearby."""
    if neighbour < 0 or neighbour >= len(ranges):
        return True
    if abs(float(angles[neighbour] - angles[end])) > max_step:
        return True  # the beams next to the cluster returned nothing
    return bool(ranges[neighbour] > near + gap)


def fit_circle_centre(points: FloatArray, radius: float, iterations: int = 8) -> tuple[float, float]:
    """Centre of the circle of known ``radius`` that best fits ``points`` (N, 2) seen from the origin.

    Starts half a radius behind the points' mean along the line of sight and minimises
    Σ (|p_i − c| − radius)² by Gauss-Newton; the centre stays on the far side of the points.
    """
    mean = points.mean(axis=0)
    sight = mean / max(float(np.linalg.norm(mean)), 1e-9)
    centre = mean + radius * sight
    for _ in range(iterations):
        d = points - centre
        dist = np.maximum(np.linalg.norm(d, axis=1), 1e-9)
        residual = dist - radius
        jac = -d / dist[:, None]
        # A little damping along the sight line keeps two-point fits from sliding sideways.
        normal = jac.T @ jac + 1e-3 * np.eye(2)
        step = np.linalg.solve(normal, -jac.T @ residual)
        centre = centre + step
        if float(np.linalg.norm(step)) < 1e-6:
            break
    if float(np.dot(centre - mean, sight)) < 0:  # fitted in front of the surface: mirror it back
        centre = mean + radius * sight
    return float(centre[0]), float(centre[1])
