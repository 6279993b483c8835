"""Merging a team's maps: meetings → relations → placements → one survey cloud (seed section IV-B).

For every pair of rovers:

1. UWB identities and ranges say whether and when the two came near each other (``Encounter``);
2. during each encounter both rovers' horizontal scans (and cameras) look for the other rover;
3. the seed's filter (eq. 5–9) and our estimator (``relative_pose``) each give B's map frame in
   A's; ours is then refined by point-to-plane ICP of the overlapping 3D clouds, and the ICP
   result is kept only when the clouds overlap well enough to trust it and it agrees with the
   meeting estimate within its uncertainty;
4. a pair that never met but whose occupancy grids overlap is registered grid to grid
   (``map_registration``) and marked lower confidence.

Then the team graph places every rover it can reach from the reference rover (``graph``) and the
placed rovers' clouds are moved into the survey frame (eq. 9) and accumulated (eq. 10).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from roverscan.errors import RoverscanError
from roverscan.slam.se2 import compose, inverse, transform_points
from roverscan.team.camera_tag import CameraTagDetector
from roverscan.team.graph import MapRelation, TeamPlacement, place_rovers
from roverscan.team.icp import IcpResult, refine_transform_icp
from roverscan.team.joint_graph import JointGraph, merged_grid, optimise_team
from roverscan.team.observations import FloatArray, PeerSighting
from roverscan.team.relative_pose import MeetingObservations, RelativePose, estimate_relative_pose
from roverscan.team.scan_rover import ScanRoverDetector
from roverscan.team.seed_kf import SeedEstimate, accumulate_maps, run_seed_kf, transform_cloud
from roverscan.team.uwb_proximity import Encounter, UwbPeerTrack, mutual_encounters, peer_tracks

if TYPE_CHECKING:
    from roverscan.cloud.build import Cloud
    from roverscan.process import RoverMap, SurveyMap

# ICP is trusted when this share of B's overlapping points finds a partner within 5 cm, and its
# correction stays within this many standard deviations of the meeting estimate.
ICP_MIN_FITNESS = 0.3
ICP_MAX_MAHALANOBIS = 3.0
# ICP runs on the clouds within this distance (m) of rover A at the meeting.
ICP_RADIUS_M = 4.0
# Fewest sightings (both rovers together) for a meeting estimate.
MIN_SIGHTINGS = 3
# Scans are searched from this long before the encounter's start to this long after its end.
SEARCH_MARGIN_S = 1.0


@dataclass
class PairMeeting:
    """One meeting of rovers ``a`` and ``b``: what was seen, and every estimate made from it."""

    a: str
    b: str
    encounter: Encounter
    observations: MeetingObservations
    estimate: RelativePose
    seed: SeedEstimate | None
    icp: IcpResult | None
    icp_accepted: bool
    final_pose: FloatArray
    stamp: float  # the last sighting: the rovers have stopped
    notes: list[str] = field(default_factory=list)
    # B's map frame in A's where the jointly optimised trajectories meet (None: no joint graph).
    joint_pose: FloatArray | None = None
    # B's map frame in A's relating the two maps as wholes through the corrected trajectories.
    map_pose: FloatArray | None = None

    def relation(self) -> MapRelation:
        """The meeting as an edge of the team graph."""
        return MapRelation(self.a, self.b, self.final_pose, self.estimate.covariance, "meeting", "high")

    def entry(self) -> dict[str, Any]:
        """The report's ``merge.pairs`` entry (ground-truth errors are added by scoring)."""
        sx, sy, syaw = self.estimate.sigma
        out: dict[str, Any] = {
            "a": self.a,
            "b": self.b,
            "t": round(self.stamp, 3),
            "method": "meeting",
            "confidence": "high",
            "encounter": {
                "t_start": round(self.encounter.t_start, 3),
                "t_end": round(self.encounter.t_end, 3),
                "closest_uwb_m": round(self.encounter.closest_m, 3),
            },
            "transform": _pose_entry(self.final_pose if self.map_pose is None else self.map_pose),
            "sigma": {"x_m": round(sx, 4), "y_m": round(sy, 4), "yaw_deg": round(math.degrees(syaw), 4)},
            "meeting_estimate": _pose_entry(self.estimate.pose),
            "before_joint_graph": _pose_entry(self.final_pose),
            **({"at_meeting": _pose_entry(self.joint_pose)} if self.joint_pose is not None else {}),
            "uwb_bias_m": round(self.estimate.uwb_bias_m, 3),
            "residual_rms": round(self.estimate.residual_rms, 3),
            "observations": self.observations.counts(),
            "notes": list(self.notes),
        }
        if self.icp is not None:
            out["icp"] = {
                "accepted": self.icp_accepted,
                "ran": self.icp.ran,
                "fitness": round(self.icp.fitness, 4),
                "inlier_rmse_m": round(self.icp.inlier_rmse_m, 4)
                if math.isfinite(self.icp.inlier_rmse_m)
                else None,
                "transform": _pose_entry(self.icp.pose),
            }
        if self.seed is not None:
            out["seed_kf"] = {
                "t_h_m": round(self.seed.range_m, 4),
                "theta_h_deg": round(math.degrees(self.seed.bearing_rad), 3),
                "measurements": self.seed.measurements,
                "transform": _pose_entry(self.seed.map_transform),
            }
        return out


def _pose_entry(pose: FloatArray) -> dict[str, float]:
    return {
        "x_m": round(float(pose[0]), 4),
        "y_m": round(float(pose[1]), 4),
        "yaw_deg": round(math.degrees(float(pose[2])), 4),
    }


@dataclass
class TeamMerge:
    """Everything the merge found: meetings, fallback relations, the placement, and why pairs failed."""

    meetings: list[PairMeeting]
    relations: list[MapRelation]
    placement: TeamPlacement
    pair_failures: dict[str, str]
    joint: JointGraph | None = None  # the joint pose graph of the placed rovers, when it ran

    def report_section(self) -> dict[str, Any]:
        """The report's ``merge`` section."""
        pairs = [m.entry() for m in self.meetings]
        for rel in self.relations:
            if rel.method != "meeting":
                pairs.append(
                    {
                        "a": rel.a,
                        "b": rel.b,
                        "t": None,
                        "method": rel.method,
                        "confidence": rel.confidence,
                        "transform": _pose_entry(rel.pose),
                        "sigma": {
                            "x_m": round(math.sqrt(rel.covariance[0, 0]), 4),
                            "y_m": round(math.sqrt(rel.covariance[1, 1]), 4),
                            "yaw_deg": round(math.degrees(math.sqrt(rel.covariance[2, 2])), 4),
                        },
                    }
                )
        return {
            "reference": self.placement.reference,
            "pairs": pairs,
            "placements": {r: _pose_entry(p) for r, p in self.placement.placements.items()},
            "unplaced": dict(self.placement.unplaced),
            "pair_failures": dict(self.pair_failures),
            **({"joint_graph": self.joint.report_section()} if self.joint is not None else {}),
        }


def _sightings(
    observer: RoverMap, peer: RoverMap, track: UwbPeerTrack | None, t_start: float, t_end: float
) -> list[PeerSighting]:
    """The observer's lidar and camera sightings of the peer between ``t_start`` and ``t_end``."""
    detector = ScanRoverDetector.for_peer(peer.config.body)
    scans = [s for s in observer.streams.horizontal_scans if t_start <= s.stamp <= t_end]
    gate = track.range_at if track is not None and track.stamps.size else None
    found = detector.detect(scans, observer.config.horizontal_lidar.mount, gate)
    info = observer.streams.camera_info
    if info is not None and observer.streams.images:
        images = [im for im in observer.streams.images if t_start <= im.stamp <= t_end]
        camera = CameraTagDetector(peer.config.tag)
        found += camera.detect(images, info, observer.config.camera.mount, gate)
    return sorted(found, key=lambda s: s.stamp)


def meet_pair(
    a: RoverMap,
    b: RoverMap,
    encounter: Encounter,
    tracks: dict[str, dict[str, UwbPeerTrack]],
) -> PairMeeting:
    """Estimate B's map in A's from one encounter (steps 2–3 of the module docstring)."""
    t0, t1 = encounter.t_start - SEARCH_MARGIN_S, encounter.t_end + SEARCH_MARGIN_S
    a_sees_b = _sightings(a, b, tracks.get(a.rover_id, {}).get(b.rover_id), t0, t1)
    b_sees_a = _sightings(b, a, tracks.get(b.rover_id, {}).get(a.rover_id), t0, t1)
    if len(a_sees_b) + len(b_sees_a) < MIN_SIGHTINGS:
        raise RoverscanError(
            f"{a.rover_id} and {b.rover_id} came within {encounter.closest_m:.1f} m (UWB) but their lidars "
            f"and cameras sighted each other only {len(a_sees_b) + len(b_sees_a)} time(s)"
        )
    uwb = [
        u
        for u in (*a.streams.uwb_ranges, *b.streams.uwb_ranges)
        if t0 <= u.stamp <= t1 and u.peer_id in (a.rover_id, b.rover_id) and u.quality >= 0.75
    ]
    obs = MeetingObservations(a_sees_b, b_sees_a, uwb)
    estimate = estimate_relative_pose(
        obs, a.slam.pose_at, b.slam.pose_at, a.config.uwb.antenna, b.config.uwb.antenna
    )
    stamp = max(s.stamp for s in (*a_sees_b, *b_sees_a))
    notes: list[str] = []
    seed = None
    a_lidar = [s for s in a_sees_b if s.source == "lidar"]
    if a_lidar:
        last = np.array([a_lidar[-1].stamp])
        seed = run_seed_kf(a_lidar, a.slam.pose_at(last)[0], b.slam.pose_at(last)[0])
    else:
        notes.append(f"{a.rover_id}'s lidar never sighted {b.rover_id}: no seed estimate")
    centre = a.slam.pose_at(np.array([stamp]))[0]
    icp = refine_transform_icp(
        a.cloud, b.cloud, estimate.pose, centre=centre, radius_m=ICP_RADIUS_M, min_fitness=ICP_MIN_FITNESS
    )
    accepted = False
    if not icp.ran:
        notes.append(
            f"ICP stopped: only {icp.fitness:.2f} of the overlapping points found a partner "
            f"(at least {ICP_MIN_FITNESS} needed)"
        )
    elif icp.fitness < ICP_MIN_FITNESS:
        notes.append(f"ICP not used: the clouds overlap too little (fitness {icp.fitness:.2f})")
    else:
        delta = _at_meeting(icp.pose, b, stamp) - _at_meeting(estimate.pose, b, stamp)
        delta[2] = math.remainder(delta[2], 2 * math.pi)
        distance = float(np.sqrt(delta @ np.linalg.solve(estimate.covariance, delta)))
        accepted = distance <= ICP_MAX_MAHALANOBIS
        if not accepted:
            notes.append(f"ICP not used: it disagrees with the meeting by {distance:.1f} sigma")
    final = icp.pose if accepted else estimate.pose
    return PairMeeting(
        a.rover_id, b.rover_id, encounter, obs, estimate, seed, icp, accepted, final, stamp, notes
    )


def _at_meeting(pose: FloatArray, b: RoverMap, stamp: float) -> FloatArray:
    """Rover B's base_link at the meeting placed with map transform ``pose`` (differences between
    two transforms are compared where they matter: at the meeting, not at B's far-away origin)."""
    return compose(pose, b.slam.pose_at(np.array([stamp]))[0])


def merge_team(rover_maps: list[RoverMap]) -> TeamMerge:
    """Find every pair's meetings, relate the maps and place the rovers (module docstring).

    Grid-to-grid registration is tried only for pairs that did not meet and whose rovers the
    meetings left in different groups: it is the costly, lower-confidence last resort.
    """
    by_id = {m.rover_id: m for m in rover_maps}
    ids = [m.rover_id for m in rover_maps]
    tracks = {m.rover_id: peer_tracks(m.rover_id, m.streams.uwb_ranges) for m in rover_maps}
    encounters = mutual_encounters(tracks)
    meetings: list[PairMeeting] = []
    relations: list[MapRelation] = []
    failures: dict[str, str] = {}
    unmet: list[tuple[str, str]] = []
    for i, a_id in enumerate(ids):
        for b_id in ids[i + 1 :]:
            key = (a_id, b_id) if a_id < b_id else (b_id, a_id)
            pair = f"{a_id}-{b_id}"
            found = encounters.get(key, [])
            for encounter in found:
                try:
                    meeting = meet_pair(by_id[a_id], by_id[b_id], encounter, tracks)
                except RoverscanError as exc:
                    failures[pair] = str(exc)
                    continue
                meetings.append(meeting)
                relations.append(meeting.relation())
            if any(m.a == a_id and m.b == b_id for m in meetings):
                failures.pop(pair, None)
                continue
            if not found:
                if not tracks[a_id] and not tracks[b_id]:
                    failures[pair] = "no UWB ranges from either rover: no meeting can be found"
                else:
                    failures[pair] = "UWB never had them within meeting distance"
            unmet.append((a_id, b_id))
    for a_id, b_id in unmet:
        groups = place_rovers(ids, a_id, relations)
        if b_id in groups.placements:
            continue  # already related through other meetings
        pair = f"{a_id}-{b_id}"
        fallback = _register_maps(by_id[a_id], by_id[b_id])
        if fallback is not None:
            relations.append(fallback)
            failures[pair] += "; maps registered grid to grid instead (lower confidence)"
        else:
            failures[pair] += "; their occupancy grids could not be registered either"
    reasons = {
        r: "; ".join(f"{p}: {why}" for p, why in failures.items() if r in p.split("-")) or "no relation found"
        for r in ids
    }
    placement = place_rovers(ids, ids[0], relations, reasons)
    return TeamMerge(meetings, relations, placement, failures)


def _register_maps(a: RoverMap, b: RoverMap) -> MapRelation | None:
    """The no-meeting fallback: grid-to-grid registration, or None when the grids do not overlap."""
    from roverscan.team.map_registration import register_grids

    result = register_grids(a.slam.grid, b.slam.grid)
    if result is None:
        return None
    return MapRelation(a.rover_id, b.rover_id, result.pose, result.covariance, "map_registration", "low")


def combine_team(rover_maps: list[RoverMap]) -> SurveyMap:
    """The survey map of a team: every placed rover's cloud moved into the reference rover's frame
    (eq. 9) and accumulated with it (eq. 10)."""
    from roverscan.process import SurveyMap

    reference = rover_maps[0]
    if len(rover_maps) == 1:
        return _single_rover(reference)
    merge = merge_team(rover_maps)
    placements = merge.placement.placements
    grid = None
    if len(placements) > 1:
        joint = optimise_team(
            rover_maps, placements, merge.meetings, reference.rover_id, merge.placement.used
        )
        merge.joint = joint
        for meeting in merge.meetings:
            if meeting.a in joint.chains and meeting.b in joint.chains:
                by_id = {m.rover_id: m for m in rover_maps}
                meeting.joint_pose = joint.relation_at(by_id[meeting.a], by_id[meeting.b], meeting.stamp)
                meeting.map_pose = joint.map_relation(by_id[meeting.a], by_id[meeting.b])
        clouds = [
            rebuilt_cloud(m, joint, placements[m.rover_id]) for m in rover_maps if m.rover_id in placements
        ]
        cloud = accumulate_maps(clouds[0], clouds[1:])
        grid = merged_grid(rover_maps, joint)
        trajectories = {
            m.rover_id: joint.pose_at(m.rover_id)(m.slam.stamps)
            for m in rover_maps
            if m.rover_id in placements
        }
    else:
        cloud = reference.cloud
        trajectories = {reference.rover_id: reference.slam.poses}
    return SurveyMap(
        reference=reference.rover_id,
        rovers=rover_maps,
        placements=placements,
        cloud=cloud,
        unplaced=merge.placement.unplaced,
        merge=merge,
        grid=grid,
        trajectories=trajectories,
    )


# Whether a rover surveying alone has its trajectory corrected by a one-rover joint graph (its
# trajectory and its sightings of long straight walls) before the products.
SINGLE_ROVER_JOINT_GRAPH = False


def _single_rover(rover: RoverMap) -> SurveyMap:
    """The survey of one rover: its own map, or (``SINGLE_ROVER_JOINT_GRAPH``) its cloud moved by a
    joint graph of its trajectory and the long straight walls it saw."""
    from roverscan.process import SurveyMap

    placements = {rover.rover_id: np.zeros(3)}
    if not SINGLE_ROVER_JOINT_GRAPH:
        return SurveyMap(rover.rover_id, [rover], placements, rover.cloud)
    joint = optimise_team([rover], placements, [], rover.rover_id)
    cloud = rebuilt_cloud(rover, joint, placements[rover.rover_id])
    merge = TeamMerge([], [], TeamPlacement(rover.rover_id, placements, [], {}), {}, joint)
    return SurveyMap(
        rover.rover_id,
        [rover],
        placements,
        cloud,
        merge=merge,
        grid=merged_grid([rover], joint),
        trajectories={rover.rover_id: joint.pose_at(rover.rover_id)(rover.slam.stamps)},
    )


# A rover whose trajectory the joint graph moved less than this from its rigid placement keeps its
# cloud moved rigidly (eq. 9); the others' points are moved by the graph's local correction.
REBUILD_CORRECTION_M = 0.005


def rebuilt_cloud(rover: RoverMap, joint: JointGraph, placement: FloatArray) -> Cloud:
    """The rover's cloud in the survey frame as its corrected trajectory places it: each point is
    moved by the joint graph's correction (survey ← rigidly placed survey frame) at the mean time
    of the samples behind it, interpolated on SE(2) between the graph's nodes around that time
    (``JointGraph.correction_at``) — or, for a cloud without times, at the rover's scan pose
    nearest to it in the plane; the cloud is moved rigidly (eq. 9) when the graph left the rover
    where it was. Building the cloud again from every sample with the corrected poses (eq. 2–4)
    gave the same wall RMSE within 0.2 cm in every built-in world and cost most of the merge
    (new-building ×3: 2.2 of 7.0 s CPU; docs/team.md)."""
    from roverscan.cloud.build import Cloud

    cloud = rover.cloud
    if joint.largest_correction_m(rover.rover_id) < REBUILD_CORRECTION_M or len(cloud.points) == 0:
        return transform_cloud(cloud, placement)
    if cloud.stamps is not None:
        frames = compose(joint.correction_at(rover.rover_id, cloud.stamps), placement)
    else:
        placed = compose(placement, rover.slam.poses)
        # Per scan pose: its map frame's pose in the survey frame after the graph (correction ⊕ placement).
        corrected = joint.pose_at(rover.rover_id)(rover.slam.stamps)
        moved_frame = compose(compose(corrected, inverse(placed)), placement)
        frames = moved_frame[_nearest_pose(rover.slam.poses[:, :2], cloud.points[:, :2])]
    points = cloud.points.copy()
    points[:, :2] = transform_points(frames, cloud.points[:, :2])
    view = None
    if cloud.view is not None:
        # The directions towards the lidar turn by each point's own correction, without translation.
        turn = frames.copy()
        turn[:, :2] = 0.0
        view = cloud.view.copy()
        view[:, :2] = transform_points(turn, cloud.view[:, :2])
    moved = Cloud(
        points,
        cloud.source,
        cloud.sample_counts,
        cloud.voxel_m,
        cloud.raw_samples,
        view,
        cloud.range_sigma_m,
        cloud.stamps,
        cloud.rover,
    )
    joint.rebuilt_clouds[rover.rover_id] = moved
    return moved


# Cloud points are looked up by cells of this size (m): the nearest scan pose of the cell's centre.
NEAREST_POSE_CELL_M = 0.05
# Up to this many cells (a 50 × 50 m extent) the occupied ones are found with a dense table.
NEAREST_POSE_TABLE_CELLS = 1_000_000


def _nearest_pose(positions: FloatArray, points: FloatArray) -> NDArray[np.intp]:
    """Index of the nearest of ``positions`` (M, 2) to each of ``points`` (N, 2), looked up once per
    ``NEAREST_POSE_CELL_M`` cell (the points of a voxelised cloud share far fewer cells than points)."""
    from scipy.spatial import cKDTree

    cells = np.floor(points / NEAREST_POSE_CELL_M).astype(np.int64)
    low = cells.min(axis=0)
    cells -= low
    width = int(cells[:, 1].max()) + 1
    keys = cells[:, 0] * width + cells[:, 1]
    extent = int(keys.max()) + 1
    if extent > NEAREST_POSE_TABLE_CELLS:
        unique, inverse_index = np.unique(keys, return_inverse=True)
    else:
        # The occupied cells marked in a dense table of the cloud's extent (no sort of the points).
        occupied = np.zeros(extent, dtype=bool)
        occupied[keys] = True
        unique = np.flatnonzero(occupied)
    centres = (np.column_stack([unique // width, unique % width]) + low + 0.5) * NEAREST_POSE_CELL_M
    _, nearest = cKDTree(positions).query(centres)
    if extent > NEAREST_POSE_TABLE_CELLS:
        return np.asarray(nearest, dtype=np.intp)[inverse_index]
    lookup = np.zeros(extent, dtype=np.intp)
    lookup[unique] = nearest
    return lookup[keys]
