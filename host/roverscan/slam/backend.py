"""The SLAM back end: keyframes in a pose graph, loop closures between them, robust optimisation.

The front end (pipeline.py) hands over every scan's pose; every ``keyframe_distance_m`` /
``keyframe_angle_rad`` of motion one becomes a keyframe: a node of the :class:`PoseGraph`, tied
to the previous keyframe by the front end's relative motion (σ growing with distance and turn).
Each new keyframe is matched against older keyframes near it in the current estimate
(loops.py: correlative search, ICP, geometric checks); a verified match becomes a robust edge
(Cauchy kernel). While the trajectory keeps re-tracing a place whose loop was just closed, a
search is made only every ``loop_tracking_search_distance_m`` of travel (the next keyframes'
loops would repeat the same constraint). The graph is optimised at once when a new loop says
the estimate is off by ``map_rebuild_correction_m`` or more (the front end's map must follow),
else in batches of ``loop_batch_size`` loops, and once more at the end (:meth:`finish`).
Every scan's final pose is its keyframe's optimised pose composed with the front end's motion
since that keyframe, with the disagreement at the next keyframe spread linearly in time over the
scans between them.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra
from scipy.spatial import cKDTree

from roverscan.slam import kernels, loop_kernels
from roverscan.slam.config import SlamConfig
from roverscan.slam.loops import (
    LoopSearchSettings,
    Submap,
    match_loop,
    match_loop_wide,
    scan_normals,
    submap_points_and_normals,
)
from roverscan.slam.posegraph import PoseGraph
from roverscan.slam.se2 import compose, exp_twist, log_pose, relative, wrap_angle

FloatArray = NDArray[np.float64]


# Submaps kept for later loop searches (each a few hundred kB: field, k-d tree, normals).
_SUBMAP_CACHE = 64
# A loop saying the newest keyframe is off by this much heading is corrected at once (as the
# translation by ``map_rebuild_correction_m``), matching the front end's map-rebuild threshold.
_URGENT_TURN_RAD = float(np.radians(0.5))
# The front end's drift grows with the path between two keyframes that no loop shortens: the loop
# search window grows with it (m and rad per m of that path, up to the maxima) where it would
# exceed the configured window, and the candidates' radius with it. On ACES the front end alone
# was 5.2 m and 13° off after the first 166 m (at d91a1fc): beyond a ±2 m search, so whether its
# first big loop closed was luck (loops within 0.05 m with 5 of 9 odometry seeds, now 9 of 9).
_DRIFT_PER_M = 0.035
_DRIFT_RAD_PER_M = 0.002
_WIDE_WINDOW_MAX_M = 8.0
_WIDE_WINDOW_MAX_RAD = 0.5


def turn_during_scan(
    previous_pose: FloatArray, pose: FloatArray, interval_s: float, time_offsets: FloatArray
) -> float:
    """How far (rad) the rover turned while a scan was taken: the front end's turn rate since the
    scan before, times the scan's duration (its samples' time span; 0 for scanners whose samples
    carry no times). A keyframe taken in a fast turn is distorted as much as the de-skew misjudges
    that turn; on the simulated new-building survey every loop edge whose heading was off by
    2–4° had such a keyframe (a turn in place at 20–60°/s)."""
    if interval_s <= 0 or len(time_offsets) == 0:
        return 0.0
    rate = abs(float(wrap_angle(pose[2] - previous_pose[2]))) / interval_s
    return rate * float(np.max(time_offsets) - np.min(time_offsets))


@dataclass(frozen=True)
class LoopClosure:
    """An accepted loop edge: keyframe ``query`` seen from keyframe ``candidate``."""

    candidate: int
    query: int
    z: FloatArray
    score: float
    inlier_share: float


@dataclass
class KeyframeGraph:
    """Keyframes, their pose graph and the loop closures found so far."""

    config: SlamConfig
    graph: PoseGraph = field(default_factory=PoseGraph)
    scan_index: list[int] = field(default_factory=list)
    points: list[FloatArray] = field(default_factory=list)
    front_poses: list[FloatArray] = field(default_factory=list)
    motions: list[FloatArray] = field(default_factory=list)  # front end's motion to the next keyframe
    travelled: list[float] = field(default_factory=list)  # front end's path length at each keyframe
    loop_usable: list[bool] = field(default_factory=list)  # not taken in a fast turn
    turns: list[float] = field(default_factory=list)  # turn during each keyframe's scan (rad)
    drawn: list[FloatArray] = field(default_factory=list)  # where the front end's map has each keyframe
    loops: list[LoopClosure] = field(default_factory=list)
    rejected_candidates: int = 0
    loop_searches: int = 0
    optimizations: int = 0
    pending_loops: int = 0
    _normals: list[FloatArray | None] = field(default_factory=list)
    _corners: list[FloatArray] = field(default_factory=list)  # each keyframe's box of returns (4, 2)
    _last_search: int = -1
    _last_search_accepted: bool = False
    _submaps: dict[int, tuple[FloatArray, Submap]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        c = self.config
        self.settings = LoopSearchSettings(
            window_m=c.loop_window_m, window_rad=c.loop_window_rad, range_weight_m=c.loop_range_weight_m
        )

    def is_due(self, front_pose: FloatArray) -> bool:
        """Whether the front end moved far enough since the last keyframe for a new one."""
        if not self.front_poses:
            return True
        step = relative(self.front_poses[-1], front_pose)
        return bool(
            np.hypot(step[0], step[1]) >= self.config.keyframe_distance_m
            or abs(step[2]) >= self.config.keyframe_angle_rad
        )

    def add(self, scan_index: int, front_pose: FloatArray, points: FloatArray, turn_rad: float = 0.0) -> int:
        """Add a keyframe at the front end's pose with its base_link returns; returns its index.
        ``turn_rad`` is how far the rover turned while the scan was taken (:func:`turn_during_scan`):
        beyond ``loop_max_turn_during_scan_rad`` its returns are not trusted for loop closure."""
        if self.front_poses:
            z = relative(self.front_poses[-1], front_pose)
            guess = compose(self.graph.pose(-1), z)
            node = self.graph.add_node(guess)
            turns = float(np.hypot(self.turns[-1], turn_rad))
            self.graph.add_edge(node - 1, node, z, self._motion_information(z, turns))
            self.motions.append(z)
            self.travelled.append(self.travelled[-1] + float(np.hypot(z[0], z[1])))
        else:
            node = self.graph.add_node(front_pose)
            self.graph.anchor(node)
            self.travelled.append(0.0)
        self.scan_index.append(scan_index)
        self.points.append(np.asarray(points, dtype=np.float64))
        self._normals.append(None)
        kept = self.points[-1]
        if len(kept):
            if kernels.AVAILABLE:  # the same extremes in one compiled pass
                (x0, y0), (x1, y1) = kernels.box_around(kept, kept[0].copy())
            else:
                (x0, y0), (x1, y1) = kept.min(axis=0), kept.max(axis=0)
            self._corners.append(np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]]))
        else:
            self._corners.append(np.zeros((4, 2)))
        self.loop_usable.append(bool(turn_rad <= self.config.loop_max_turn_during_scan_rad))
        self.turns.append(float(turn_rad))
        self.front_poses.append(np.asarray(front_pose, dtype=np.float64).copy())
        self.drawn.append(self.front_poses[-1].copy())
        return node

    def close_loops(self, node: int) -> bool:
        """Search loop closures for keyframe ``node`` when one is due; optimise when a new loop
        disagrees with the estimate or a batch of loops is pending. Returns whether the graph
        was optimised."""
        c = self.config
        poses = self.graph.poses
        older = node - c.loop_min_keyframe_gap
        if older < 0 or len(self.points[node]) < 20 or not self.loop_usable[node]:
            return False
        # Right after an accepted loop the graph already holds this place: the estimate is good
        # to centimetres, so the search window shrinks (≈ 20× fewer poses to score), and while the
        # path re-traces it a search is due only every loop_tracking_search_distance_m.
        since_loop = self.travelled[node] - self.travelled[self.loops[-1].query] if self.loops else np.inf
        tracking = since_loop <= c.loop_tracking_search_distance_m + c.keyframe_distance_m
        since_search = (
            self.travelled[node] - self.travelled[self._last_search] if self._last_search >= 0 else np.inf
        )
        if tracking and self._last_search_accepted and since_search < c.loop_tracking_search_distance_m:
            return False
        # After a search found nothing, the next one only once the rover has moved on: the same
        # candidates seen from a few decimetres further rarely match where they did not.
        if not self._last_search_accepted and since_search < c.loop_retry_distance_m:
            return False
        window = (c.loop_tracking_window_m, c.loop_tracking_window_rad) if tracking else None
        distance = np.hypot(*(poses[: older + 1, :2] - poses[node, :2]).T)
        # Each candidate's search window grows with the drift the front end can have gathered
        # between it and the new keyframe: the shortest path between them through the graph,
        # accepted loops counted as shortcuts. The candidates' radius grows with the window.
        windows_m = np.full(older + 1, c.loop_window_m)
        windows_rad = np.full(older + 1, c.loop_window_rad)
        if not tracking:
            unclosed = self._unclosed_path(node)[: older + 1]
            windows_m = np.maximum(windows_m, np.minimum(_DRIFT_PER_M * unclosed, _WIDE_WINDOW_MAX_M))
            windows_rad = np.maximum(
                windows_rad, np.minimum(_DRIFT_RAD_PER_M * unclosed, _WIDE_WINDOW_MAX_RAD)
            )
        order = np.argsort(distance)
        order = order[distance[order] <= c.loop_search_radius_m + windows_m[order] - c.loop_window_m]
        usable = np.array(self.loop_usable[: older + 1], dtype=bool)
        order = order[usable[order]]
        tried: list[int] = []
        added = 0
        urgent = False
        for candidate in order:
            if len(tried) >= c.loop_candidates_per_keyframe:
                break
            if any(abs(int(candidate) - t) <= c.submap_half_keyframes for t in tried):
                continue
            tried.append(int(candidate))
            submap = self._submap(int(candidate), poses)
            guess = relative(poses[candidate], poses[node])
            if window is None:
                match = match_loop_wide(
                    submap,
                    self.points[node],
                    guess,
                    (float(windows_m[candidate]), float(windows_rad[candidate])),
                )
            else:
                match = match_loop(submap, self.points[node], guess, window)
            if match is None:
                self.rejected_candidates += 1
                continue
            self.graph.add_edge(int(candidate), node, match.z, match.information, robust=True)
            self.loops.append(LoopClosure(int(candidate), node, match.z, match.score, match.inlier_share))
            added += 1
            # Where the loop puts the new keyframe against where the graph has it.
            implied = relative(poses[node], compose(poses[candidate], match.z))
            urgent |= bool(
                np.hypot(implied[0], implied[1]) >= c.map_rebuild_correction_m
                or abs(implied[2]) >= _URGENT_TURN_RAD
            )
        if tried:
            self.loop_searches += 1
            self._last_search = node
            self._last_search_accepted = added > 0
        self.pending_loops += added
        if urgent or self.pending_loops >= c.loop_batch_size:
            self._optimize(max_iterations=10)
            return True
        return False

    def finish(self) -> None:
        """The final optimisation, to convergence, once every loop is in the graph."""
        if self.loops:
            self._optimize(max_iterations=30)

    def scan_poses(
        self, scan_keyframe: NDArray[np.intp], scan_offsets: FloatArray, stamps: FloatArray
    ) -> FloatArray:
        """Every scan's pose: its keyframe's optimised pose ⊕ the front end's motion since then,
        plus the share (linear in time) of the disagreement found at the next keyframe."""
        node_poses = self.graph.poses
        poses = compose(node_poses[scan_keyframe], scan_offsets)
        key_stamps = stamps[np.array(self.scan_index, dtype=np.intp)]
        for node in range(len(node_poses) - 1):
            start, stop = self.scan_index[node], self.scan_index[node + 1]
            if stop - start < 2:
                continue
            # The front end's motion to the next keyframe, against where the graph put it.
            reached = compose(node_poses[node], self.motions[node])
            disagreement = log_pose(relative(reached, node_poses[node + 1]))
            span = slice(start + 1, stop)
            share = (stamps[span] - key_stamps[node]) / (key_stamps[node + 1] - key_stamps[node])
            poses[span] = compose(poses[span], exp_twist(share[:, None] * disagreement[None, :]))
        poses[:, 2] = wrap_angle(poses[:, 2])
        return poses

    def restart_front_end(self) -> FloatArray:
        """The front end continues from the newest keyframe's optimised pose, its map rebuilt from
        every keyframe at its optimised pose; later motions are measured from there. Returns that
        pose."""
        poses = self.graph.poses
        self.front_poses[-1] = poses[-1].copy()
        self.drawn = list(poses)
        return poses[-1]

    def map_box(self, keyframes: list[int]) -> tuple[FloatArray, FloatArray]:
        """A box (lower, upper corner) holding the returns of ``keyframes`` at their optimised
        poses and those poses: the corners of each keyframe's box of returns moved by its pose,
        without moving every return (a keyframe turned against the map's axes reaches a little
        beyond its returns; the union over a map's keyframes is nearly the returns' own box)."""
        poses = self.graph.poses
        lower, upper = poses[:, :2].min(axis=0), poses[:, :2].max(axis=0)
        if not keyframes:
            return lower, upper
        chosen = np.asarray(keyframes, dtype=np.intp)
        corners = np.stack([self._corners[k] for k in chosen])  # (K, 4, 2)
        c, s = np.cos(poses[chosen, 2])[:, None], np.sin(poses[chosen, 2])[:, None]
        x = poses[chosen, 0][:, None] + c * corners[..., 0] - s * corners[..., 1]
        y = poses[chosen, 1][:, None] + s * corners[..., 0] + c * corners[..., 1]
        lower = np.minimum(lower, [x.min(), y.min()])
        upper = np.maximum(upper, [x.max(), y.max()])
        return lower, upper

    def map_keyframes(self) -> list[int]:
        """The keyframes a rebuilt map is drawn from, in order: every keyframe, except that where
        the path passed the same place again (within ``map_keyframe_spacing_m`` and
        ``keyframe_angle_rad`` of a newer keyframe at the optimised poses) only the newest is
        drawn — re-traced corridors would otherwise be re-rasterised once per pass."""
        spacing = self.config.map_keyframe_spacing_m
        poses = self.graph.poses
        if spacing <= 0 or len(poses) == 0:
            return list(range(len(poses)))
        # Pairs of keyframes closer than the spacing and the angle, each with its newer one.
        pairs = cKDTree(poses[:, :2]).query_pairs(spacing * (1 + 1e-9), output_type="ndarray")
        older, newer = pairs.min(axis=1), pairs.max(axis=1)
        close = (np.hypot(poses[newer, 0] - poses[older, 0], poses[newer, 1] - poses[older, 1]) < spacing) & (
            np.abs(wrap_angle(poses[newer, 2] - poses[older, 2])) < self.config.keyframe_angle_rad
        )
        older, newer = older[close], newer[close]
        order = np.argsort(older, kind="stable")
        older, newer = older[order], newer[order]
        starts = np.searchsorted(older, np.arange(len(poses) + 1))
        kept = np.ones(len(poses), dtype=bool)
        # Newest first: a keyframe is left out when a newer one close to it is drawn.
        for k in range(len(poses) - 1, -1, -1):
            if kept[newer[starts[k] : starts[k + 1]]].any():
                kept[k] = False
        return [int(k) for k in np.flatnonzero(kept)]

    def local_map_disagrees(self) -> bool:
        """Whether the optimised graph moved the keyframes around the newest one (within the loop
        search radius) against it by ``map_rebuild_correction_m`` (or turned them by as much at the
        newest keyframe's median return range, at most half the lidar's) from where the front
        end's map has them: then the map must be
        rebuilt. A correction that moves the whole neighbourhood rigidly leaves the map as good as
        it was for matching: the front end goes on in its own frame and its motions keep tying the
        keyframes (a rebuild costs a re-rasterised fan per keyframe)."""
        c = self.config
        drawn = np.array(self.drawn)
        poses = self.graph.poses
        near = np.hypot(*(drawn[:, :2] - drawn[-1, :2]).T) <= c.loop_search_radius_m
        in_map = relative(drawn[-1], drawn[near])
        optimised = relative(poses[-1], poses[near])
        moved = float(np.hypot(*(optimised[:, :2] - in_map[:, :2]).T).max())
        turned = float(np.abs(wrap_angle(optimised[:, 2] - in_map[:, 2])).max())
        # A heading change counts by how far it moves the newest keyframe's returns at their median
        # range (at most half the lidar's): what the front end matches next is there.
        points = self.points[-1]
        lever = 0.5 * c.max_range_m
        if len(points):
            lever = min(lever, float(np.median(np.hypot(points[:, 0], points[:, 1]))))
        return moved >= c.map_rebuild_correction_m or turned * lever >= c.map_rebuild_correction_m

    # --- internals ---
    def _unclosed_path(self, node: int) -> FloatArray:
        """Every keyframe's shortest path (m) to ``node`` along the keyframe chain, an accepted
        loop taken as a shortcut of no length."""
        count = node + 1
        steps = np.maximum(np.diff(np.array(self.travelled[:count])), 1e-6)
        loops = [(lc.candidate, lc.query) for lc in self.loops if lc.query < count]
        if loop_kernels.AVAILABLE:
            first = np.array([a for a, _ in loops], dtype=np.int64)
            second = np.array([b for _, b in loops], dtype=np.int64)
            return np.asarray(loop_kernels.unclosed_path(steps, first, second, node))
        chain = np.arange(count - 1)
        rows = np.concatenate([chain, np.array([a for a, _ in loops], dtype=np.intp)])
        cols = np.concatenate([chain + 1, np.array([b for _, b in loops], dtype=np.intp)])
        weights = np.concatenate([steps, np.full(len(loops), 1e-6)])
        graph = coo_matrix((weights, (rows, cols)), shape=(count, count)).tocsr()
        return np.asarray(dijkstra(graph, directed=False, indices=node))

    def _optimize(self, max_iterations: int) -> None:
        self.graph.optimize(max_iterations=max_iterations)
        self.optimizations += 1
        self.pending_loops = 0

    def _keyframe_normals(self, keyframe: int) -> FloatArray:
        normals = self._normals[keyframe]
        if normals is None:
            normals = self._normals[keyframe] = scan_normals(self.points[keyframe])
        return normals

    def _submap(self, centre: int, poses: FloatArray) -> Submap:
        """The submap around keyframe ``centre`` at the current poses; a cached one is reused
        while its keyframes keep their relative poses (within 5 mm and 0.1°)."""
        half = self.config.submap_half_keyframes
        members = [
            m
            for m in range(max(centre - half, 0), min(centre + half + 1, len(self.points)))
            if self.loop_usable[m]
        ]
        frames = relative(poses[centre], poses[members])
        cached = self._submaps.get(centre)
        if cached is not None:
            stored_frames, submap = cached
            if len(stored_frames) == len(frames):
                change = frames - stored_frames
                moved = float(np.abs(change[:, :2]).max())
                turned = float(np.abs(wrap_angle(change[:, 2])).max())
                if moved < 0.005 and turned < 0.0017:
                    return submap
        member_poses = poses[members]
        at = members.index(centre)
        points, normals = submap_points_and_normals(
            [self.points[m] for m in members],
            [self._keyframe_normals(m) for m in members],
            member_poses,
            at,
        )
        submap = Submap(points, self.settings, normals)
        self._submaps.pop(centre, None)
        self._submaps[centre] = (frames, submap)
        while len(self._submaps) > _SUBMAP_CACHE:
            self._submaps.pop(next(iter(self._submaps)))
        return submap

    def _motion_information(self, z: FloatArray, turn_during_scans_rad: float = 0.0) -> FloatArray:
        """Information of the front end's motion ``z`` between keyframes. A keyframe scanned in a
        turn adds its turn during the scan to the heading σ: the de-skew of a fast turn is off by
        up to that much (simulated new-building: 2–5° heading errors at 17–60°/s turns in place
        against a σ of 0.2–0.35° without it)."""
        c = self.config
        distance = float(np.hypot(z[0], z[1]))
        sigma_t = max(c.keyframe_sigma_translation_per_m * distance, c.keyframe_sigma_translation_min_m)
        sigma_r = max(
            c.keyframe_sigma_rotation_per_m * distance + c.keyframe_sigma_rotation_per_rad * abs(float(z[2])),
            c.keyframe_sigma_rotation_min_rad,
        )
        sigma_r = float(np.hypot(sigma_r, turn_during_scans_rad))
        return np.diag([1.0 / sigma_t**2, 1.0 / sigma_t**2, 1.0 / sigma_r**2])
