"""One pose graph over every placed rover's trajectory, optimised together (deliverable 4).

The meeting estimate and the rigid placement move each rover's whole SLAM trajectory as one
block; a rover's own drift along its route stays. The joint graph lets the trajectories bend where
the other rovers' observations say they should:

- **nodes**: each rover's SLAM poses at its keyframes and at the instants of every inter-rover
  observation, placed in the survey frame by the rover's placement (the reference rover's first
  node is anchored, the gauge);
- **trajectory edges**: consecutive nodes of one rover tied by their SLAM relative pose, with the
  SLAM back end's keyframe σ per keyframe step (× ``TRAJECTORY_SIGMA_SCALE``) as a random walk:
  each step's variance is its share of a keyframe step's;
- **sighting edges**: every lidar or camera sighting of B by A at t ties A's node at t to B's node
  at t: B's base_link is at the sighted (x, y) in A's base_link, information from the range and
  bearing σ (turn-rate widened as in ``relative_pose``), none on the heading — B's sightings of A
  give the opposite edges, so mutual bearings fix the relative heading;
- **UWB edges**: a range at t, linearised about the current estimate along the line between the
  antennas (rank-one information 1/σ² along it, the meeting's pair bias β taken off);
- **scan-matching edges**: every fourth keyframe of B matched against a submap of A's nearest
  keyframes (the SLAM's own loop-closure matcher: correlative search, point-to-line ICP, inlier,
  rms and ambiguity checks), for every pair of placed rovers, wherever their keyframes lie within
  ``SCAN_MATCH_RADIUS_M`` of each other in the placement; and every fourth keyframe of B matched
  scan-to-map against A's whole occupancy grid (occupied cells) in a tight window (±0.3 m, ±2°)
  around its placement, so that B's route is tied to A's map wherever A saw it from afar. A match
  tells where B is, not which way it faces (``position_only``), and the matches of a pair taken
  close together along B's travel share one match's information (``_independent_shares``);
- **wall-line edges**: every long straight wall among the placed rovers' keyframe returns is a
  node, and every keyframe that sees it is tied to it across the wall and in heading
  (``wall_lines``): a corridor wall both rovers saw is one line, so the placed rover's walls far
  from the meeting must lie on the reference's, and each rover's own slow drift across it bends out.

All inter-rover edges are robust (the pose graph's Cauchy kernel); the graph is solved by
``slam.posegraph``, and the solution is then laid back onto the reference rover's own trajectory as
a whole (``_reference_gauge``). A rover's corrected trajectory is its SLAM pose_at with the node corrections
(survey ← map, per node) interpolated in time, so every sample between nodes moves smoothly.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from roverscan.scoring import align_se2
from roverscan.slam.config import SlamConfig
from roverscan.slam.deskew import deskew, motion_from_odometry, mount_pose_array, scan_to_base
from roverscan.slam.grid import OccupancyGrid
from roverscan.slam.loops import LoopSearchSettings, Submap, match_loop, submap_points
from roverscan.slam.pipeline import new_map_levels, update_map
from roverscan.slam.posegraph import PoseGraph
from roverscan.slam.se2 import compose, interpolate_se2, inverse, relative, transform_points
from roverscan.team import wall_lines
from roverscan.team.observations import FloatArray, sightings_array
from roverscan.team.relative_pose import UWB_SIGMA_M, _with_turn_rate_sigma
from roverscan.team.wall_lines import (
    KeyframeView,
    candidate_sightings,
    find_wall_lines,
    line_candidates,
    line_facing,
    near_points,
)

if TYPE_CHECKING:
    from roverscan.cloud.build import Cloud
    from roverscan.process import RoverMap
    from roverscan.team.graph import MapRelation
    from roverscan.team.merge import PairMeeting

PoseAt = Callable[[FloatArray], FloatArray]

# Keyframes of two rovers this close in the placement are matched scan to submap.
SCAN_MATCH_RADIUS_M = 2.0
# Every this many keyframes of the matched rover is tried (neighbours see nearly the same, and
# matches within MATCH_CORRELATION_M share one's information anyway). 4 instead of 2, with the
# wall lines, on cached maps (seeds 7/1/8 × four scenarios): the same figures within noise
# (aligned meeting error 1.58 -> 1.52 cm mean, placed walls 3.48 -> 3.41 cm) at half the matching.
SCAN_MATCH_STRIDE = 4
# ... but a short survey keeps at least this many keyframes of B tried: a rover of a dozen
# keyframes matched at every fourth gave four matches in a two-rover corridor drive of 1.5 m, and
# the joint graph, free along the travel of mostly degenerate steps, turned it 24° onto them
# (every other keyframe: six matches, the map kept).
SCAN_MATCH_MIN_TRIED = 6
# A's submap holds its nearest keyframe and this many either side.
SUBMAP_HALF_KEYFRAMES = 3
# UWB ranges are pooled over this long (s): both radios range at ~10 Hz each.
UWB_SPACING_S = 1.0
# Exchanges with a weaker first path than this are reflected or blocked (uwb_proximity).
UWB_MIN_QUALITY = 0.75
# A bin's σ never falls below this (m): timing and antenna-mount doubts do not average out.
UWB_BIN_SIGMA_FLOOR_M = 0.02
# Ranges within this (m) are the meeting's own; farther ones are used where the SLAM was degenerate.
UWB_NEAR_M = 4.5
# How many scans around a range judge whether the SLAM was degenerate there.
UWB_DEGENERACY_SCANS = 10
# The SLAM back end's keyframe σ (2 %/m) are sized to let loop closures absorb long drift; the
# scan-matched trajectory itself is far tighter (ATE ~3 cm over ~35 m, about 0.1 %), and with the
# full σ the graph bent both trajectories to absorb the meeting's few-millimetre residuals
# (academic-block r2 walls 2.9 → 4.1 cm). At 0.1 × σ it leaves them rigid unless scans disagree.
TRAJECTORY_SIGMA_SCALE = 0.1
# A rover standing still whose SLAM heading moves (another rover driving in its view swings it by
# up to 1.4°) has that turn as an extra heading σ on the step: the odometry says it did not turn.
# Cached maps of the current SLAM, seven scenarios (fifteen rovers): walls 3.40 -> 3.32 cm mean
# (academic-block r2 4.04 -> 3.62, new-building x3 r1 3.41 -> 2.95 cm).
STANDSTILL_TURN_RATE = math.radians(0.5)
STANDSTILL_SPEED_MPS = 0.01
# A scan whose position information is this much weaker in its worst direction than in its best
# left the travel to the odometry (``SlamResult.degeneracy``).
DEGENERATE_RATIO = 0.1
# Scan-to-map: B's keyframes against A's whole occupancy grid (occupied cells as the submap), in a
# tight window around the placement so that repeating features (pillars, bays) cannot alias.
GRID_MATCH_WINDOW_M = 0.3
GRID_MATCH_WINDOW_RAD = 0.035
GRID_MATCH_MIN_INLIER_SHARE = 0.5
GRID_MATCH_ENABLED = True
# A match whose weakest position direction holds less than this share of its strongest one's
# information keeps only the strong direction and the heading (``well_constrained``).
MATCH_DEGENERACY_RATIO = 0.15
# Inter-rover matches taken within this much of B's travel (m) of each other share one match's
# information (``_independent_shares``); 0 counts every match as independent.
MATCH_CORRELATION_M = 3.0
# Whether inter-rover matches tell the graph B's heading. They do not: measured against the truth
# over five pairs (seeds 7 and 8), the mean heading a pair's grid matches imply for B's map was
# 0.36° rms off (0.26° on average one way), the meeting estimate's 0.21° rms (0.04°), and a rover's
# own keyframes matched to its own grid scatter by 0.3–0.7° in heading. The heading is left to the
# meeting (mutual bearings); the matches keep their position information (``position_only``).
MATCH_HEADING = False
# Long straight walls as line nodes, tied to every keyframe that sees them (``wall_lines``).
WALL_LINES = True
# After solving, the survey is laid back onto the reference rover's own trajectory as a whole
# (``_reference_gauge``) instead of staying pinned at its first pose.
REGAUGE = True
# The survey is laid back onto the reference rover's SLAM positions (least squares) rather than its
# headings (``trajectory_fit``) when they spread this far (m, rms about their mean).
GAUGE_BY_POSITIONS = True
GAUGE_MIN_SPREAD_M = 1.0
# Observation instants closer than this to an existing node share it.
NODE_MERGE_S = 1e-3
# The graph may move a pair's maps relative to each other by at most this many standard deviations
# of the relation they were placed with (Mahalanobis, x, y, yaw) unless it holds at least
# ``MIN_PAIR_EDGES`` inter-rover edges between them (sightings, UWB bins, scan matches, sightings
# of the straight walls both saw); beyond that the placement is kept (``placement_departures``).
# A 1.5 m two-rover corridor drive of a dozen keyframes, matched at every fourth keyframe, had four
# matches and no other tie; the graph turned one rover 24° (0.5 m at its far end) against a grid
# registration of σ 1°.
PLACEMENT_MAX_SIGMA = 5.0
MIN_PAIR_EDGES = 20


@dataclass
class KeyframeScan:
    """A keyframe's returns in base_link (de-skewed by the odometry), for matching and the grid."""

    stamp: float
    points: FloatArray
    beam_order: NDArray[np.intp]
    sample_count: int


@dataclass
class RoverChain:
    """One rover's nodes: their stamps, graph indices and the placed SLAM poses they started at."""

    rover_id: str
    stamps: FloatArray
    nodes: NDArray[np.intp]
    initial: FloatArray
    keyframes: list[KeyframeScan]
    keyframe_nodes: NDArray[np.intp]

    def node_at(self, stamp: float) -> int:
        """The node at ``stamp`` (it was inserted there)."""
        k = int(np.argmin(np.abs(self.stamps - stamp)))
        return int(self.nodes[k])


@dataclass(frozen=True)
class Departure:
    """How far the graph moved rover ``b``'s map from where its relation to ``a`` placed it: the
    change of the relation (x, y, yaw) and its Mahalanobis distance under the relation's covariance,
    with the inter-rover edges between the two that the graph held."""

    a: str
    b: str
    method: str
    change: FloatArray
    sigma: float
    edges: int

    @property
    def refused(self) -> bool:
        """Far beyond the relation's own uncertainty on thin inter-rover evidence."""
        return self.sigma > PLACEMENT_MAX_SIGMA and self.edges < MIN_PAIR_EDGES

    def reason(self) -> str:
        return (
            f"the joint graph moved {self.b}'s map {math.hypot(self.change[0], self.change[1]):.2f} m and "
            f"{math.degrees(self.change[2]):+.1f}° from its placement ({self.sigma:.1f} σ of the "
            f"{self.method} relation) on {self.edges} inter-rover edge(s): the rigid placement is kept"
        )

    def entry(self) -> dict[str, Any]:
        return {
            "change": {
                "x_m": round(float(self.change[0]), 4),
                "y_m": round(float(self.change[1]), 4),
                "yaw_deg": round(math.degrees(float(self.change[2])), 3),
            },
            "sigma": round(self.sigma, 2),
            "inter_rover_edges": self.edges,
            "kept": not self.refused,
        }


@dataclass
class JointGraph:
    """The optimised team graph: each placed rover's corrected trajectory in the survey frame."""

    chains: dict[str, RoverChain]
    corrected: dict[str, FloatArray]  # rover → node poses after optimisation (K, 3)
    edge_counts: dict[str, int]
    scan_matches: dict[str, int]  # "a-b" → accepted scan-to-submap matches
    downweighted: dict[str, int]  # edge kind → edges the robust kernel weighed below 0.1
    iterations: int
    initial_cost: float
    final_cost: float
    _pose_at: dict[str, PoseAt] = field(default_factory=dict, repr=False)
    wall_lines: int = 0  # straight walls held as line nodes
    # Per relation of the placement ("a-b"): how far the graph moved it (``placement_departures``).
    departures: dict[str, Departure] = field(default_factory=dict)
    # Why the graph's solution was refused and the rigid placement kept ("" when it was used).
    fallback: str = ""
    # Clouds built again from the corrected trajectories (survey frame), by rover.
    rebuilt_clouds: dict[str, Cloud] = field(default_factory=dict, repr=False)

    def pose_at(self, rover_id: str) -> PoseAt:
        """base_link of ``rover_id`` in the survey frame at any times (M,) → (M, 3)."""
        return self._pose_at[rover_id]

    def correction_at(self, rover_id: str, times: FloatArray) -> FloatArray:
        """The graph's correction of ``rover_id`` (survey ← rigidly placed survey frame) at any
        times (M,) → (M, 3), interpolated on SE(2) between the nodes around each time."""
        chain = self.chains[rover_id]
        return interpolate_se2(chain.stamps, compose(self.corrected[rover_id], inverse(chain.initial)), times)

    def largest_correction_m(self, rover_id: str) -> float:
        """How far (m) the graph moved the rover's farthest node from its rigid placement."""
        moved = self.corrected[rover_id][:, :2] - self.chains[rover_id].initial[:, :2]
        return float(np.max(np.hypot(moved[:, 0], moved[:, 1]))) if len(moved) else 0.0

    def map_relation(self, a: RoverMap, b: RoverMap) -> FloatArray:
        """B's map frame in A's as the corrected trajectories relate the two maps as wholes: each
        rover's SLAM trajectory laid rigidly onto its corrected one (``trajectory_fit``), the
        relation of the two fits. Where the graph stretched a trajectory (the far UWB ranges along a
        featureless corridor), the map's best rigid placement moves with the stretch, while the
        relation at the meeting (``relation_at``) keeps the map pinned where the rovers met."""
        fit_a = trajectory_fit(a.slam.poses, self.pose_at(a.rover_id)(a.slam.stamps))
        fit_b = trajectory_fit(b.slam.poses, self.pose_at(b.rover_id)(b.slam.stamps))
        return compose(inverse(fit_a), fit_b)

    def relation_at(self, a: RoverMap, b: RoverMap, stamp: float) -> FloatArray:
        """B's map frame in A's as the corrected trajectories place them at ``stamp``: B's SLAM
        pose there lands where the graph put B relative to A (what a meeting's transform means)."""
        t = np.array([stamp])
        between = relative(self.pose_at(a.rover_id)(t)[0], self.pose_at(b.rover_id)(t)[0])
        return compose(compose(a.slam.pose_at(t)[0], between), inverse(b.slam.pose_at(t)[0]))

    def report_section(self) -> dict[str, Any]:
        """The report's ``merge.joint_graph`` section."""
        return {
            "nodes": {r: len(c.nodes) for r, c in self.chains.items()},
            "edges": dict(self.edge_counts),
            "scan_matches": dict(self.scan_matches),
            "wall_lines": self.wall_lines,
            "downweighted_edges": dict(self.downweighted),
            "iterations": self.iterations,
            "cost": {"initial": round(self.initial_cost, 2), "final": round(self.final_cost, 2)},
            "largest_correction_m": {r: round(self.largest_correction_m(r), 4) for r in self.chains},
            "placement_departures": {pair: d.entry() for pair, d in self.departures.items()},
            **({"fallback": self.fallback} if self.fallback else {}),
        }


def trajectory_fit(poses: FloatArray, onto: FloatArray) -> FloatArray:
    """The rigid motion (x, y, yaw) that best lays the trajectory ``poses`` onto ``onto`` (the same
    instants): the circular mean of the heading differences for the rotation (defined even for a
    rover that hardly moves, where a fit of positions alone would turn freely), then the mean
    position offset of the rotated positions."""
    dyaw = onto[:, 2] - poses[:, 2]
    yaw = math.atan2(float(np.mean(np.sin(dyaw))), float(np.mean(np.cos(dyaw))))
    c, s = math.cos(yaw), math.sin(yaw)
    offset = np.mean(onto[:, :2] - poses[:, :2] @ np.array([[c, s], [-s, c]]), axis=0)
    return np.array([offset[0], offset[1], yaw])


def keyframe_scans(rover: RoverMap) -> list[KeyframeScan]:
    """The rover's SLAM keyframes' returns in base_link (every 0.3 m by distance when the SLAM ran
    without its back end), de-skewed with the odometry when there is one."""
    slam = rover.slam
    scans = rover.streams.horizontal_scans
    config = SlamConfig()
    index = slam.keyframe_scans
    if len(index) < 2:
        steps = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(slam.poses[:, :2], axis=0).T))])
        index = np.searchsorted(steps, np.arange(0.0, steps[-1] + 1e-9, config.keyframe_distance_m))
        index = np.unique(np.minimum(index, len(scans) - 1))
    mount = rover.config.horizontal_lidar.mount
    mount_pose = mount_pose_array(mount.x_m, mount.y_m, mount.yaw)
    out: list[KeyframeScan] = []
    for k in index:
        scan = scans[int(k)]
        sp = scan_to_base(scan, mount_pose, config.min_range_m, min(config.max_range_m, scan.range_max))
        points = sp.points
        if slam.odometry_track is not None and len(points):
            offsets = scan.time_offsets[sp.beam_order]
            points = deskew(points, motion_from_odometry(slam.odometry_track, scan.stamp, offsets))
        out.append(KeyframeScan(float(slam.stamps[int(k)]), points, sp.beam_order, sp.sample_count))
    return out


def _motion_information(
    z: FloatArray, config: SlamConfig, degenerate: bool = False, heading_doubt_rad: float = 0.0
) -> FloatArray:
    """Information of the SLAM motion ``z`` between two consecutive nodes, from the SLAM back end's
    σ between keyframes (``keyframe_sigma_*``, × ``TRAJECTORY_SIGMA_SCALE``) as a random walk:
    nodes are denser than keyframes (every sighting adds one), so a step's variance is its share
    of one keyframe step's — N short steps making up a keyframe step add up to that step's
    variance, and a rover standing still stays stiff instead of turning freely in N tiny steps.

    ``degenerate``: the scans of this step left the position along the travel unconstrained (the
    SLAM front end leaned on the odometry there), so along the travel the step carries the SLAM's
    full keyframe σ, not its scaled-down share; across the travel the scans still fixed it.

    ``heading_doubt_rad`` is added in quadrature to the heading σ, not scaled down: the SLAM turned
    while the odometry says the rover stood still (``_standstill_turns``)."""
    return _motion_informations(
        np.asarray(z, dtype=np.float64)[None, :],
        config,
        np.array([degenerate]),
        np.array([heading_doubt_rad]),
    )[0]


def _motion_informations(
    z: FloatArray, config: SlamConfig, degenerate: NDArray[np.bool_], heading_doubt_rad: FloatArray
) -> FloatArray:
    """``_motion_information`` of every step ``z`` (K, 3) at once → (K, 3, 3)."""
    distance = np.hypot(z[:, 0], z[:, 1])
    turn = np.abs(z[:, 2])
    step_m, step_rad = config.keyframe_distance_m, config.keyframe_angle_rad
    share_m, share_rad = distance / step_m, turn / step_rad
    share = np.maximum(np.maximum(share_m, share_rad), 1e-3)
    variance_t = share_m * (config.keyframe_sigma_translation_per_m * step_m) ** 2 + share * (
        config.keyframe_sigma_translation_min_m**2
    )
    variance_r = (
        share_m * (config.keyframe_sigma_rotation_per_m * step_m) ** 2
        + share_rad * (config.keyframe_sigma_rotation_per_rad * step_rad) ** 2
        + share * config.keyframe_sigma_rotation_min_rad**2
    )
    scale = TRAJECTORY_SIGMA_SCALE**2
    information = np.zeros((len(z), 3, 3))
    information[:, 0, 0] = information[:, 1, 1] = 1.0 / (variance_t * scale)
    information[:, 2, 2] = 1.0 / (variance_r * scale + np.asarray(heading_doubt_rad) ** 2)
    free = np.asarray(degenerate, dtype=bool) & (distance > 1e-6)
    if free.any():
        # The pose graph's error is written in the frame rotated by z's heading (posegraph module).
        c, s = np.cos(z[free, 2]), np.sin(z[free, 2])
        ux, uy = z[free, 0] / distance[free], z[free, 1] / distance[free]
        along = np.column_stack([c * ux + s * uy, -s * ux + c * uy])
        weight = (1.0 - scale) / (variance_t[free] * scale)
        information[free, :2, :2] -= weight[:, None, None] * along[:, :, None] * along[:, None, :]
    return information


def _standstill_turns(rover: RoverMap, node_stamps: FloatArray, local: FloatArray) -> FloatArray:
    """Per step between consecutive nodes: how far (rad) the SLAM turned where the wheel odometry
    says the rover stood still (turning slower than ``STANDSTILL_TURN_RATE``, moving slower than
    ``STANDSTILL_SPEED_MPS``), less the odometry's own turn; 0 elsewhere and without odometry."""
    track = rover.slam.odometry_track
    if track is None or len(node_stamps) < 2:
        return np.zeros(max(len(node_stamps) - 1, 0))
    odometry = track.at(node_stamps)
    dt = np.maximum(np.diff(node_stamps), 1e-3)
    odometry_turn = np.diff(np.unwrap(odometry[:, 2]))
    odometry_travel = np.hypot(*np.diff(odometry[:, :2], axis=0).T)
    still = (np.abs(odometry_turn) <= STANDSTILL_TURN_RATE * dt) & (
        odometry_travel <= STANDSTILL_SPEED_MPS * dt
    )
    slam_turn = np.diff(np.unwrap(local[:, 2]))
    return np.where(still, np.abs(slam_turn - odometry_turn), 0.0)


def _degenerate_steps(rover: RoverMap, node_stamps: FloatArray) -> NDArray[np.bool_]:
    """Per step between consecutive nodes: whether the SLAM's scan nearest the step's middle left
    a direction unconstrained (``SlamResult.degeneracy`` below ``DEGENERATE_RATIO``)."""
    slam = rover.slam
    if len(node_stamps) < 2 or len(slam.degeneracy) == 0:
        return np.zeros(max(len(node_stamps) - 1, 0), dtype=bool)
    middles = 0.5 * (node_stamps[1:] + node_stamps[:-1])
    nearest = np.clip(np.searchsorted(slam.stamps, middles), 0, len(slam.stamps) - 1)
    return np.asarray(slam.degeneracy[nearest] < DEGENERATE_RATIO)


def _sighting_information(rows: FloatArray) -> FloatArray:
    """Information (E, 3, 3) on the sighted position from range σ and bearing σ; none on heading."""
    out = np.zeros((len(rows), 3, 3))
    for k, (_, r, b, sr, sb) in enumerate(rows):
        c, s = math.cos(b), math.sin(b)
        rot = np.array([[c, -s], [s, c]])
        cov = rot @ np.diag([sr * sr, (r * sb) ** 2 + 1e-8]) @ rot.T
        out[k, :2, :2] = np.linalg.inv(cov)
    return out


def uwb_range_bins(a: RoverMap, b: RoverMap) -> list[tuple[float, float, float]]:
    """(stamp, range, σ) of the UWB ranges between ``a`` and ``b`` over the whole survey — both
    radios' exchanges with a clear first path (quality ≥ ``UWB_MIN_QUALITY``) — pooled in bins of
    ``UWB_SPACING_S``: the bin's median range at its mean stamp, σ = ``UWB_SIGMA_M``/√n (floor
    ``UWB_BIN_SIGMA_FLOOR_M``). The far ranges of the approach tie the two rovers' travel together:
    their sum is what the merged map's length between the rovers' two ends depends on.

    A bin farther than ``UWB_NEAR_M`` is kept only where both rovers' scans around it left the
    travel to the odometry (median ``SlamResult.degeneracy`` of the ``UWB_DEGENERACY_SCANS``
    nearest scans below ``DEGENERATE_RATIO``): there the SLAM's length is the odometry's and the
    ranges can correct it; where the scans fixed the travel the trajectory is tighter than the
    ranges, and pulling on it there bent it (new-building ×3, reference walls 3.0 → 4.5 cm)."""
    t0 = max(float(a.slam.stamps[0]), float(b.slam.stamps[0]))
    t1 = min(float(a.slam.stamps[-1]), float(b.slam.stamps[-1]))
    rows = [
        (u.stamp, u.range_m)
        for observer, peer in ((a, b), (b, a))
        for u in observer.streams.uwb_ranges
        if u.peer_id == peer.rover_id and u.quality >= UWB_MIN_QUALITY and t0 <= u.stamp <= t1
    ]
    if not rows:
        return []
    values = np.array(sorted(rows), dtype=np.float64)
    bins = np.floor((values[:, 0] - t0) / UWB_SPACING_S).astype(np.intp)
    cuts = np.flatnonzero(np.diff(bins)) + 1
    out: list[tuple[float, float, float]] = []
    for part in np.split(values, cuts):
        stamp, range_m = float(part[:, 0].mean()), float(np.median(part[:, 1]))
        if range_m > UWB_NEAR_M and not (_degenerate_at(a, stamp) and _degenerate_at(b, stamp)):
            continue
        sigma = max(UWB_SIGMA_M / math.sqrt(len(part)), UWB_BIN_SIGMA_FLOOR_M)
        out.append((stamp, range_m, sigma))
    return out


def _degenerate_at(rover: RoverMap, stamp: float) -> bool:
    """Whether the rover's scans around ``stamp`` left a direction unconstrained (the median
    degeneracy of the ``UWB_DEGENERACY_SCANS`` scans nearest to it below ``DEGENERATE_RATIO``)."""
    degeneracy = rover.slam.degeneracy
    if len(degeneracy) == 0:
        return False
    k = int(np.searchsorted(rover.slam.stamps, stamp))
    half = UWB_DEGENERACY_SCANS // 2
    return bool(np.median(degeneracy[max(k - half, 0) : k + half]) < DEGENERATE_RATIO)


def optimise_team(
    rover_maps: Sequence[RoverMap],
    placements: dict[str, FloatArray],
    meetings: Sequence[PairMeeting],
    reference: str,
    relations: Sequence[MapRelation] = (),
) -> JointGraph:
    """Build and optimise the joint graph of every placed rover (module docstring).

    ``relations`` are the pair relations the rovers were placed with: a relation that is not a
    meeting (a grid-to-grid registration) has no sightings in the graph, so it enters as an edge
    between the two rovers' first nodes with its own covariance (``_relation_edge``); and every
    relation is the yardstick of ``placement_departures``, which keeps the placement when the
    graph moved a pair far beyond it on thin inter-rover evidence."""
    config = SlamConfig()
    placed = [m for m in rover_maps if m.rover_id in placements]
    by_id = {m.rover_id: m for m in placed}
    used = [m for m in meetings if m.a in by_id and m.b in by_id]
    extra: dict[str, list[float]] = {r: [] for r in by_id}
    # The pair's ranges over the whole survey enter once, with its first meeting's bias.
    first_of_pair = {(m.a, m.b): k for k, m in reversed(list(enumerate(used)))}
    uwb_by_meeting = [
        uwb_range_bins(by_id[m.a], by_id[m.b]) if first_of_pair[(m.a, m.b)] == k else []
        for k, m in enumerate(used)
    ]
    for meeting, uwb in zip(used, uwb_by_meeting, strict=True):
        obs = meeting.observations
        stamps = [s.stamp for s in (*obs.a_sees_b, *obs.b_sees_a)] + [t for t, _, _ in uwb]
        extra[meeting.a] += stamps
        extra[meeting.b] += stamps

    graph = PoseGraph()
    chains: dict[str, RoverChain] = {}
    counts = {"trajectory": 0, "relation": 0, "sighting": 0, "uwb": 0, "scan_match": 0, "wall_line": 0}
    kinds: list[str] = []
    for rover in placed:
        keyframes = keyframe_scans(rover)
        key_stamps = np.array([k.stamp for k in keyframes])
        node_stamps = np.unique(
            np.concatenate([key_stamps, np.asarray(extra[rover.rover_id], dtype=np.float64)])
        )
        node_stamps = node_stamps[np.concatenate([[True], np.diff(node_stamps) > NODE_MERGE_S])]
        local = rover.slam.pose_at(node_stamps)
        initial = compose(placements[rover.rover_id], local)
        nodes = np.array([graph.add_node(p) for p in initial], dtype=np.intp)
        degenerate = _degenerate_steps(rover, node_stamps)
        doubt = _standstill_turns(rover, node_stamps, local)
        steps = relative(local[:-1], local[1:])
        infos = _motion_informations(steps, config, degenerate, doubt)
        for k in range(len(nodes) - 1):
            graph.add_edge(int(nodes[k]), int(nodes[k + 1]), steps[k], infos[k])
            kinds.append("trajectory")
        key_nodes = nodes[np.clip(np.searchsorted(node_stamps, key_stamps - NODE_MERGE_S), 0, len(nodes) - 1)]
        chains[rover.rover_id] = RoverChain(rover.rover_id, node_stamps, nodes, initial, keyframes, key_nodes)
    graph.anchor(int(chains[reference].nodes[0]))
    poses = graph.poses
    pair_edges: dict[str, int] = {}
    for relation in relations:
        if relation.method == "meeting" or relation.a not in chains or relation.b not in chains:
            continue
        a, b = chains[relation.a], chains[relation.b]
        z, information = _relation_edge(relation, by_id[relation.a], by_id[relation.b], a, b)
        graph.add_edge(int(a.nodes[0]), int(b.nodes[0]), z, information)
        kinds.append("relation")

    for meeting, uwb in zip(used, uwb_by_meeting, strict=True):
        a, b = chains[meeting.a], chains[meeting.b]
        for observer, peer, sightings in (
            (a, b, meeting.observations.a_sees_b),
            (b, a, meeting.observations.b_sees_a),
        ):
            rows = _with_turn_rate_sigma(sightings_array(sightings), by_id[observer.rover_id].slam.pose_at)
            for row, info in zip(rows, _sighting_information(rows), strict=True):
                i, j = observer.node_at(row[0]), peer.node_at(row[0])
                z = np.array([row[1] * math.cos(row[2]), row[1] * math.sin(row[2]), 0.0])
                graph.add_edge(i, j, z, info, robust=True)
                kinds.append("sighting")
                _count(pair_edges, meeting.a, meeting.b)
        ant_a = by_id[meeting.a].config.uwb.antenna
        ant_b = by_id[meeting.b].config.uwb.antenna
        dz = ant_a.z_m - ant_b.z_m
        for stamp, range_m, sigma in uwb:
            i, j = a.node_at(stamp), b.node_at(stamp)
            rel = relative(poses[i], poses[j])
            antenna_b = transform_points(rel, np.array([[ant_b.x_m, ant_b.y_m]]))[0]
            d = antenna_b - np.array([ant_a.x_m, ant_a.y_m])
            planar = float(np.hypot(d[0], d[1]))
            if planar < 0.05:
                continue
            measured = math.sqrt(max((range_m - meeting.estimate.uwb_bias_m) ** 2 - dz * dz, 0.0))
            u = d / planar
            info = np.zeros((3, 3))
            info[:2, :2] = np.outer(u, u) / sigma**2
            z = np.array([*(rel[:2] + (measured - planar) * u), 0.0])
            graph.add_edge(i, j, z, info, robust=True)
            kinds.append("uwb")
            _count(pair_edges, meeting.a, meeting.b)

    scan_matches: dict[str, int] = {}
    settings = LoopSearchSettings(window_m=config.loop_window_m, window_rad=config.loop_window_rad)
    ids = [m.rover_id for m in placed]
    for x, a_id in enumerate(ids):
        for b_id in ids[x + 1 :]:
            edges = _scan_match_edges(chains[a_id], chains[b_id], poses, settings)
            if GRID_MATCH_ENABLED:
                edges += _grid_match_edges(by_id[a_id], chains[a_id], chains[b_id], placements[a_id], poses)
            for edge, share in zip(edges, _independent_shares(edges), strict=True):
                information = edge.information if MATCH_HEADING else position_only(edge.information)
                graph.add_edge(edge.i, edge.j, edge.z, information * share, robust=True)
            kinds += ["scan_match"] * len(edges)
            scan_matches[f"{a_id}-{b_id}"] = len(edges)
            _count(pair_edges, a_id, b_id, len(edges))

    line_count = _add_wall_lines(graph, placed, chains, poses, kinds, pair_edges) if WALL_LINES else 0

    optimised, report = graph.optimize_with_report(max_iterations=30)
    for kind in kinds:
        counts[kind] += 1
    weights = report.edge_weights
    downweighted = {
        k: int(sum(1 for kind, w in zip(kinds, weights, strict=True) if kind == k and w < 0.1))
        for k in counts
        if k != "trajectory"
    }
    corrected = {r: optimised[c.nodes] for r, c in chains.items()}
    if REGAUGE:
        corrected = _reference_gauge(by_id[reference], placements[reference], chains[reference], corrected)
    departures = placement_departures(relations, placements, chains, corrected, pair_edges)
    refused = {pair: d for pair, d in departures.items() if d.refused}
    if refused:
        # The placement is kept: every rover's nodes where the rigid placement put them.
        corrected = {r: c.initial.copy() for r, c in chains.items()}
    pose_at = {r: _corrected_pose_at(by_id[r], placements[r], c, corrected[r]) for r, c in chains.items()}
    return JointGraph(
        chains,
        corrected,
        counts,
        scan_matches,
        downweighted,
        report.iterations,
        report.initial_cost,
        report.final_cost,
        pose_at,
        wall_lines=line_count,
        departures=departures,
        fallback="; ".join(f"{pair}: {d.reason()}" for pair, d in refused.items()),
    )


def _pair_key(a: str, b: str) -> str:
    """The key of the pair ``a``, ``b`` in ``pair_edges`` (either order)."""
    return f"{a}-{b}" if a < b else f"{b}-{a}"


def _count(pair_edges: dict[str, int], a: str, b: str, n: int = 1) -> None:
    """Count ``n`` inter-rover edges between ``a`` and ``b`` (either order)."""
    key = _pair_key(a, b)
    pair_edges[key] = pair_edges.get(key, 0) + n


def _relation_edge(
    relation: MapRelation, a_map: RoverMap, b_map: RoverMap, a: RoverChain, b: RoverChain
) -> tuple[FloatArray, FloatArray]:
    """A relation (B's map frame in A's, with covariance) as an edge from A's first node to B's:
    B's first SLAM pose placed by the relation, seen from A's first, with the relation's covariance
    carried there to first order."""
    s_a = a_map.slam.pose_at(a.stamps[:1])[0]
    s_b = b_map.slam.pose_at(b.stamps[:1])[0]
    pose = np.asarray(relation.pose, dtype=np.float64)
    z = relative(s_a, compose(pose, s_b))
    c, s = math.cos(pose[2]), math.sin(pose[2])
    # B's first pose in A's map frame: T ⊕ s_b; its derivative by T's (x, y, yaw).
    lever = np.array([-s * s_b[0] - c * s_b[1], c * s_b[0] - s * s_b[1]])
    to_b = np.eye(3)
    to_b[:2, 2] = lever
    ca, sa = math.cos(s_a[2]), math.sin(s_a[2])
    to_a = np.array([[ca, sa, 0.0], [-sa, ca, 0.0], [0.0, 0.0, 1.0]])  # into A's first pose's frame
    jacobian = to_a @ to_b
    covariance = jacobian @ np.asarray(relation.covariance, dtype=np.float64) @ jacobian.T
    return z, np.linalg.inv(covariance + 1e-12 * np.eye(3))


def placement_departures(
    relations: Sequence[MapRelation],
    placements: dict[str, FloatArray],
    chains: dict[str, RoverChain],
    corrected: dict[str, FloatArray],
    pair_edges: dict[str, int],
) -> dict[str, Departure]:
    """Per relation the rovers were placed with: how far the solved graph moved B's map from where
    the relation put it, relative to A's (each rover's keyframe nodes laid rigidly onto their
    corrected poses, ``trajectory_fit``), in the relation's standard deviations. A short survey's
    graph may hold only a handful of inter-rover edges (a few scan matches along a corridor, each
    free along it); with those alone the graph can turn a rover far from a relation that knew better,
    and ``Departure.refused`` says when the placement is kept instead."""
    out: dict[str, Departure] = {}
    for relation in relations:
        if relation.a not in chains or relation.b not in chains:
            continue
        frames = []
        for rover in (relation.a, relation.b):
            chain = chains[rover]
            k = np.searchsorted(chain.nodes, chain.keyframe_nodes)
            if len(k) == 0:
                k = np.arange(len(chain.nodes))
            fit = trajectory_fit(chain.initial[k], corrected[rover][k])
            frames.append(compose(fit, placements[rover]))
        moved = compose(inverse(frames[0]), frames[1])
        change = moved - np.asarray(relation.pose, dtype=np.float64)
        change[2] = math.remainder(float(change[2]), 2 * math.pi)
        covariance = np.asarray(relation.covariance, dtype=np.float64) + 1e-12 * np.eye(3)
        sigma = math.sqrt(max(float(change @ np.linalg.solve(covariance, change)), 0.0))
        out[f"{relation.a}-{relation.b}"] = Departure(
            relation.a,
            relation.b,
            relation.method,
            change,
            sigma,
            pair_edges.get(_pair_key(relation.a, relation.b), 0),
        )
    return out


def _reference_gauge(
    reference: RoverMap, placement: FloatArray, chain: RoverChain, corrected: dict[str, FloatArray]
) -> dict[str, FloatArray]:
    """Every corrected trajectory moved by the one rigid motion that lays the reference rover's
    corrected trajectory back onto its own SLAM trajectory (``trajectory_fit`` over its scans).
    The graph's anchor, the reference's first node, only fixes the solver's gauge: where the graph
    bends the reference's route, pinning its first pose turns the whole survey about it, and the
    survey frame — the reference's map frame — drifts from the map the reference made."""
    stamps = reference.slam.stamps
    correction = compose(corrected[reference.rover_id], inverse(chain.initial))
    placed = compose(placement, reference.slam.pose_at(stamps))
    moved = compose(interpolate_se2(chain.stamps, correction, stamps), placed)
    gauge = position_fit(moved, placed) if GAUGE_BY_POSITIONS else None
    if gauge is None:
        gauge = trajectory_fit(moved, placed)
    return {r: compose(gauge, poses) for r, poses in corrected.items()}


def position_fit(poses: FloatArray, onto: FloatArray) -> FloatArray | None:
    """The rigid motion (x, y, yaw) that lays the positions of ``poses`` onto those of ``onto``
    in the least-squares sense (Umeyama, SE(2)), or None when the positions span less than
    ``GAUGE_MIN_SPREAD_M`` (a rover waiting in place: the rotation is not defined by them)."""
    a = poses[:, :2]
    spread = a - a.mean(axis=0)
    if math.sqrt(float(np.mean(np.sum(spread * spread, axis=1)))) < GAUGE_MIN_SPREAD_M:
        return None
    rotation, offset = align_se2(a, onto[:, :2])
    return np.array([offset[0], offset[1], math.atan2(rotation[1, 0], rotation[0, 0])])


def _add_wall_lines(
    graph: PoseGraph,
    placed: Sequence[RoverMap],
    chains: dict[str, RoverChain],
    poses: FloatArray,
    kinds: list[str],
    pair_edges: dict[str, int],
) -> int:
    """The long straight walls of the placed rovers' keyframes as line nodes, and every keyframe's
    sighting of one as an edge (``wall_lines``); returns how many lines were added. A line seen by
    two rovers ties them: both rovers' sightings of it count in ``pair_edges``."""
    views: dict[str, list[KeyframeView]] = {}
    for rover in placed:
        chain = chains[rover.rover_id]
        mount = rover.config.horizontal_lidar.mount
        mount_xy = np.array([mount.x_m, mount.y_m])
        views[rover.rover_id] = []
        for node, keyframe in zip(chain.keyframe_nodes, chain.keyframes, strict=True):
            near = near_points(keyframe.points, mount_xy)
            if len(near):
                views[rover.rover_id].append(
                    KeyframeView(int(node), near, transform_points(poses[node], near), mount_xy)
                )
    survey_points = [v.survey for rover_views in views.values() for v in rover_views]
    lines = find_wall_lines(np.concatenate(survey_points)) if survey_points else []
    if not lines:
        return 0
    line_nodes = [graph.add_node(line.pose) for line in lines]
    seen: list[dict[str, int]] = [{} for _ in lines]  # per line: rover → sightings
    candidates = {r: line_candidates(lines, rover_views, poses) for r, rover_views in views.items()}
    # A face is seen from one side: judged over every rover's views of it (``wall_lines``).
    facing = (
        line_facing(len(lines), [c for found in candidates.values() for c in found])
        if wall_lines.ONE_SIDED_FACES
        else None
    )
    for rover in placed:
        sigma = rover.config.horizontal_lidar.spec.range_sigma
        for sighting in candidate_sightings(lines, candidates[rover.rover_id], poses, sigma, facing):
            node = line_nodes[sighting.line]
            graph.add_edge(node, sighting.node, sighting.z, sighting.information, robust=True)
            kinds.append("wall_line")
            seen[sighting.line][rover.rover_id] = seen[sighting.line].get(rover.rover_id, 0) + 1
    for by_rover in seen:
        ids = sorted(by_rover)
        for x, a_id in enumerate(ids):
            for b_id in ids[x + 1 :]:
                _count(pair_edges, a_id, b_id, by_rover[a_id] + by_rover[b_id])
    return len(lines)


def well_constrained(information: FloatArray) -> FloatArray:
    """A scan match's information (3×3, position and heading) with the position direction its
    Hessian leaves nearly free taken out, when that direction carries less than
    ``MATCH_DEGENERACY_RATIO`` of the best one's information (as the SLAM's degeneracy detection
    judges a scan). Along a corridor a match slides: its weak direction's information, computed at
    the slid optimum, overstates how well it knows where along the corridor it is (measured in
    academic-block: five accepted matches 7–12 cm off along their weak direction at 2–5 σ)."""
    values, vectors = np.linalg.eigh(information[:2, :2])
    if values[0] >= MATCH_DEGENERACY_RATIO * values[1]:
        return information
    weak = np.array([vectors[0, 0], vectors[1, 0], 0.0])
    projection = np.eye(3) - np.outer(weak, weak)
    return projection @ information @ projection


@dataclass(frozen=True)
class MatchEdge:
    """A verified inter-rover match: B's node ``j`` seen from A's node ``i`` at ``z``, with its
    information, and how far (m) B had travelled along its keyframes when it was taken."""

    i: int
    j: int
    z: FloatArray
    information: FloatArray
    travel_m: float


def _keyframe_travel(b: RoverChain, poses: FloatArray) -> FloatArray:
    """Distance (m) B has travelled at each of its keyframes (along its placed keyframe poses)."""
    positions = poses[b.keyframe_nodes][:, :2]
    steps = np.hypot(*np.diff(positions, axis=0).T) if len(positions) > 1 else np.zeros(0)
    return np.concatenate([[0.0], np.cumsum(steps)])


def _independent_shares(edges: Sequence[MatchEdge]) -> FloatArray:
    """Per match, the share of its information it keeps: 1 / (the pair's matches taken within
    ``MATCH_CORRELATION_M`` of its travel, itself included). Matches a few keyframes apart see the
    same walls of A's map from nearly the same place through nearly the same stretch of both
    rovers' SLAM, so their errors are one error, not independent ones (new-building, seed 7: five
    matches within 2.5 m of B's travel all placed B's map 0.2–0.6° off the same way, each with a
    heading σ of 0.25–0.3°; counted as five they outweighed the meeting's 0.29° and turned B's
    whole map by 0.4°). Matches along a long shared stretch keep their weight."""
    if not edges or MATCH_CORRELATION_M <= 0:
        return np.ones(len(edges))
    travel = np.array([e.travel_m for e in edges])
    together = np.abs(travel[:, None] - travel[None, :]) <= MATCH_CORRELATION_M
    return 1.0 / together.sum(axis=1)


def position_only(information: FloatArray) -> FloatArray:
    """A match's information (3×3) on its position alone: the heading marginalised out (the
    Schur complement of the heading block), so the edge pins where B is, not which way it faces."""
    out = np.zeros((3, 3))
    if information[2, 2] <= 0.0:
        out[:2, :2] = information[:2, :2]
        return out
    out[:2, :2] = information[:2, :2] - np.outer(information[:2, 2], information[2, :2]) / information[2, 2]
    return out


def _match_stride(keyframes: int) -> int:
    """Every how many of B's ``keyframes`` is matched: ``SCAN_MATCH_STRIDE``, less where that would
    try fewer than ``SCAN_MATCH_MIN_TRIED`` of them."""
    return max(1, min(SCAN_MATCH_STRIDE, keyframes // SCAN_MATCH_MIN_TRIED))


def _scan_match_edges(
    a: RoverChain, b: RoverChain, poses: FloatArray, settings: LoopSearchSettings
) -> list[MatchEdge]:
    """Match every ``_match_stride``-th keyframe of B against a submap of A's nearest
    keyframes; each verified match becomes an edge (added to the graph by the caller)."""
    if len(a.keyframes) == 0 or len(b.keyframes) == 0:
        return []
    a_poses = poses[a.keyframe_nodes]
    travel = _keyframe_travel(b, poses)
    submaps: dict[int, Submap] = {}
    edges: list[MatchEdge] = []
    for k in range(0, len(b.keyframes), _match_stride(len(b.keyframes))):
        b_pose = poses[b.keyframe_nodes[k]]
        distance = np.hypot(a_poses[:, 0] - b_pose[0], a_poses[:, 1] - b_pose[1])
        centre = int(np.argmin(distance))
        if distance[centre] > SCAN_MATCH_RADIUS_M or len(b.keyframes[k].points) < 20:
            continue
        submap = submaps.get(centre)
        if submap is None:
            members = range(
                max(centre - SUBMAP_HALF_KEYFRAMES, 0), min(centre + SUBMAP_HALF_KEYFRAMES + 1, len(a_poses))
            )
            points = submap_points(
                [a.keyframes[m].points for m in members], a_poses[list(members)], centre - members.start
            )
            submap = submaps[centre] = Submap(points, settings)
        match = match_loop(submap, b.keyframes[k].points, relative(a_poses[centre], b_pose))
        if match is None:
            continue
        edges.append(
            MatchEdge(
                int(a.keyframe_nodes[centre]),
                int(b.keyframe_nodes[k]),
                match.z,
                well_constrained(match.information),
                float(travel[k]),
            )
        )
    return edges


def _grid_match_edges(
    a_map: RoverMap, a: RoverChain, b: RoverChain, a_placement: FloatArray, poses: FloatArray
) -> list[MatchEdge]:
    """Match every ``_match_stride``-th keyframe of B against A's occupancy grid (its occupied
    cells, in A's map frame = A's first node) within a tight window; each verified match becomes an
    edge from A's first node (tried: from A's keyframe nearest to B, which let B's matches bend A —
    new-building ×3 reference walls 3.0 → 4.5 cm)."""
    grid = a_map.slam.grid
    rows, cols = np.nonzero(grid.probabilities > 0.65)
    if len(rows) < 50:
        return []
    cells = np.column_stack(
        [grid.origin[0] + (cols + 0.5) * grid.resolution, grid.origin[1] + (rows + 0.5) * grid.resolution]
    )
    settings = LoopSearchSettings(
        window_m=GRID_MATCH_WINDOW_M,
        window_rad=GRID_MATCH_WINDOW_RAD,
        min_inlier_share=GRID_MATCH_MIN_INLIER_SHARE,
    )
    submap = Submap(cells, settings)
    frame = np.asarray(a_placement, dtype=np.float64)  # A's map frame in the survey frame
    first = int(a.nodes[0])  # the edge is written from A's first node, wherever it sits
    travel = _keyframe_travel(b, poses)
    edges: list[MatchEdge] = []
    for k in range(0, len(b.keyframes), _match_stride(len(b.keyframes))):
        guess = relative(frame, poses[b.keyframe_nodes[k]])
        if len(b.keyframes[k].points) < 20:
            continue
        match = match_loop(submap, b.keyframes[k].points, guess)
        if match is None:
            continue
        z = compose(relative(poses[first], frame), match.z)
        information = well_constrained(match.information)
        edges.append(MatchEdge(first, int(b.keyframe_nodes[k]), z, information, float(travel[k])))
    return edges


def _corrected_pose_at(
    rover: RoverMap, placement: FloatArray, chain: RoverChain, corrected: FloatArray
) -> PoseAt:
    """The rover's SLAM pose_at, placed, with the graph's correction (survey ← placed survey, one
    per node) interpolated in time between its nodes."""
    corrections = compose(corrected, inverse(chain.initial))
    slam_pose_at = rover.slam.pose_at

    def pose_at(times: FloatArray) -> FloatArray:
        t = np.atleast_1d(np.asarray(times, dtype=np.float64))
        return compose(interpolate_se2(chain.stamps, corrections, t), compose(placement, slam_pose_at(t)))

    return pose_at


def merged_grid(rover_maps: Sequence[RoverMap], joint: JointGraph) -> OccupancyGrid:
    """One occupancy grid of the team in the survey frame: every placed rover's keyframe scans
    entered at their corrected poses (log-odds, free fans, occupied endpoints as the SLAM does)."""
    config = SlamConfig(levels=1)
    levels = new_map_levels(config, (0.0, 0.0))
    for rover in rover_maps:
        chain = joint.chains.get(rover.rover_id)
        if chain is None:
            continue
        mount = rover.config.horizontal_lidar.mount
        mount_pose = mount_pose_array(mount.x_m, mount.y_m, mount.yaw)
        poses = joint.corrected[rover.rover_id][np.searchsorted(chain.nodes, chain.keyframe_nodes)]
        for pose, scan in zip(poses, chain.keyframes, strict=True):
            if len(scan.points):
                update_map(levels, pose, scan.points, scan.beam_order, scan.sample_count, mount_pose)
    return levels[0].to_occupancy_grid()
