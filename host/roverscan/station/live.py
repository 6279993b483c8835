"""The live view: a Foxglove WebSocket server with every rover's streams, its live map and obstacle scan.

Every Zenoh sample of a rover is forwarded unchanged (ROS 2 CDR with its ``ros2msg`` schema) on
the session topic ``/<rover>/<name>``: both lidars' scans, the camera, odometry, ticks, UWB,
health and log. Each rover's horizontal scans are matched as they arrive by the online SLAM
(``roverscan.slam.online.OnlineSlam``: the post-processing front end, one scan at a time, one map
growing over the whole drive) in one mapping thread, and every ``map_period_s`` the station publishes

* ``/<rover>/map`` — ``nav_msgs/OccupancyGrid`` in ``<rover>/map`` (base_link at the first scan
  the station received), the whole drive so far;
* ``/<rover>/virtual_scan/minimum`` — the minimum virtual 2D scan (seed 001) of the cloud of the
  latest ``map_window_scans`` scans of both lidars, placed with the online poses, from the latest
  pose, in ``<rover>/base_link``: per bearing the closest return 0.1–1.0 m above the floor, the
  obstacles the rover would hit.

The layout ``hardware/foxglove/layout.json`` arranges them for rover ``r1``.
"""

from __future__ import annotations

import threading
import time
from collections import deque
from dataclasses import dataclass, field

import foxglove
import numpy as np
import zenoh

from roverscan.cloud.build import build_cloud
from roverscan.cloud.virtual_scans import virtual_scans
from roverscan.config.rover import RoverConfig
from roverscan.errors import RoverscanError
from roverscan.session import messages as m
from roverscan.session.records import LaserScan, Odometry, RoverStreams
from roverscan.slam import OccupancyGrid
from roverscan.slam.online import OnlineSlam
from roverscan.transport import codecs, keys

MAP_TYPE = "nav_msgs/msg/OccupancyGrid"


@dataclass
class RoverWindow:
    """One rover's online SLAM, what waits to be matched, and the latest scans for the obstacle scan."""

    slam: OnlineSlam
    horizontal: deque[LaserScan]
    vertical: deque[LaserScan]
    waiting_scans: list[LaserScan] = field(default_factory=list)  # decoded, not matched yet
    waiting_odometry: list[Odometry] = field(default_factory=list)  # arrived since the last match
    pending_halves: dict[tuple[str, int], bytes] = field(default_factory=dict)
    new_scans: int = 0  # matched since the last map was published
    dropped_scans: int = 0  # refused by the SLAM (e.g. out of order)


def occupancy_grid_payload(grid: OccupancyGrid, stamp: float, frame_id: str) -> bytes:
    """``nav_msgs/OccupancyGrid`` of a SLAM map: 0–100 occupancy, −1 where never observed."""
    types = m.session_typestore().types
    probabilities = np.asarray(grid.probabilities, dtype=np.float64)
    data = np.round(probabilities * 100).astype(np.int8)
    data[np.abs(probabilities - 0.5) < 1e-6] = -1
    sec, nanosec = divmod(m.stamp_to_ns(stamp), m.NS_PER_S)
    time_msg = types["builtin_interfaces/msg/Time"](sec=sec, nanosec=nanosec)
    origin = types["geometry_msgs/msg/Pose"](
        position=types["geometry_msgs/msg/Point"](x=float(grid.origin[0]), y=float(grid.origin[1]), z=0.0),
        orientation=types["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0),
    )
    message = types[MAP_TYPE](
        header=types["std_msgs/msg/Header"](stamp=time_msg, frame_id=frame_id),
        info=types["nav_msgs/msg/MapMetaData"](
            map_load_time=time_msg,
            resolution=float(grid.resolution),
            width=int(data.shape[1]),
            height=int(data.shape[0]),
            origin=origin,
        ),
        data=data.reshape(-1),
    )
    return m.serialize(message, MAP_TYPE)


class LiveView:
    """Forwards the rovers' streams to Foxglove and publishes the live maps; ``close()`` to stop."""

    def __init__(
        self,
        session: zenoh.Session,
        team: list[RoverConfig],
        *,
        host: str = "127.0.0.1",
        port: int = 8765,
        map_window_scans: int = 200,
        map_period_s: float = 2.0,
    ) -> None:
        if map_window_scans < 10:
            raise RoverscanError(f"map window must hold at least 10 scans, got {map_window_scans}")
        self.configs = {c.id: c for c in team}
        self.map_period_s = map_period_s
        self.map_window_scans = map_window_scans
        try:
            self.server = foxglove.start_server(host=host, port=port, name="roverscan station")
        except Exception as exc:  # the SDK raises its own error types for a busy port
            raise RoverscanError(f"cannot serve Foxglove on {host}:{port}: {exc}") from None
        self._channels: dict[str, foxglove.Channel] = {}
        self._windows: dict[str, RoverWindow] = {}
        self._lock = threading.Lock()
        # One matcher at a time: the map thread and a caller of update_maps must not feed the same
        # online SLAM together, nor count its new scans while the other is still matching them.
        self._matching = threading.RLock()
        self._stop = threading.Event()
        self.forwarded = 0
        self.maps_published = 0
        self.scans_matched = 0
        self.map_seconds = 0.0  # CPU time of the mapping thread (matching, maps, obstacle scans), all rovers
        self._subscriber = session.declare_subscriber(keys.all_rovers_streams(), self._on_sample)
        self._mapper = threading.Thread(target=self._map_loop, name="live-map", daemon=True)
        self._mapper.start()

    @property
    def port(self) -> int:
        """The port Foxglove connects to (ws://host:port)."""
        return int(self.server.port)

    def _channel(self, topic: str, msgtype: str) -> foxglove.Channel:
        channel = self._channels.get(topic)
        if channel is None:
            schema = foxglove.Schema(name=msgtype, encoding="ros2msg", data=m.schema_text(msgtype).encode())
            channel = foxglove.Channel(topic, schema=schema, message_encoding="cdr")
            self._channels[topic] = channel
        return channel

    def _on_sample(self, sample: zenoh.Sample) -> None:
        try:
            info = keys.parse_key(str(sample.key_expr))
        except RoverscanError:
            return
        if info.name == keys.DRIVE:
            return
        payload = sample.payload.to_bytes()
        with self._lock:
            self._channel(f"/{info.rover_id}/{info.name}", info.msgtype).log(payload)
            self.forwarded += 1
            if info.rover_id in self.configs and info.stream is not None:
                self._keep(info.rover_id, info.stream, info.msgtype, payload)

    def _window(self, rover_id: str) -> RoverWindow:
        window = self._windows.get(rover_id)
        if window is None:
            n = self.map_window_scans
            slam = OnlineSlam(self.configs[rover_id].horizontal_lidar.mount)
            window = RoverWindow(slam, deque(maxlen=n), deque(maxlen=n))
            self._windows[rover_id] = window
        return window

    def _keep(self, rover_id: str, stream: str, msgtype: str, payload: bytes) -> None:
        """Keep what the map needs: decoded scans (both halves paired by stamp) and odometry."""
        window = self._window(rover_id)
        if stream == "odom":
            window.waiting_odometry.append(codecs.decode_stream("odom", payload))
            return
        if not stream.startswith("scan_"):
            return
        kind = "horizontal" if stream.startswith("scan_horizontal") else "vertical"
        stamp = codecs.scan_stamp_ns(payload, msgtype)
        half = "timing" if stream.endswith("_timing") else "scan"
        other = window.pending_halves.pop((f"{kind}/{'scan' if half == 'timing' else 'timing'}", stamp), None)
        if other is None:
            window.pending_halves[(f"{kind}/{half}", stamp)] = payload
            if len(window.pending_halves) > 20:  # a half that never found its partner
                window.pending_halves.pop(next(iter(window.pending_halves)))
            return
        scan_bytes, timing_bytes = (payload, other) if half == "scan" else (other, payload)
        scan = codecs.decode_scan(scan_bytes, timing_bytes)
        (window.horizontal if kind == "horizontal" else window.vertical).append(scan)
        if kind == "horizontal":
            window.waiting_scans.append(scan)

    def match_waiting(self) -> int:
        """Match every rover's waiting horizontal scans into its online SLAM; returns scans matched."""
        with self._matching:
            return self._match_waiting()

    def _match_waiting(self) -> int:
        matched = 0
        for rover_id in list(self._windows):
            with self._lock:
                window = self._windows[rover_id]
                scans, window.waiting_scans = window.waiting_scans, []
                odometry, window.waiting_odometry = window.waiting_odometry, []
            if not scans:
                window.slam.add_odometry(odometry)
                continue
            started = time.thread_time()
            window.slam.add_odometry(odometry)
            for scan in scans:
                try:
                    window.slam.add_scan(scan)
                except RoverscanError:
                    window.dropped_scans += 1
                    continue
                window.new_scans += 1
                matched += 1
            self.map_seconds += time.thread_time() - started
        self.scans_matched += matched
        return matched

    def update_maps(self) -> int:
        """Match what waits, then publish the map and obstacle scan of every rover with new scans."""
        with self._matching:
            return self._publish_new_maps()

    def _publish_new_maps(self) -> int:
        self.match_waiting()
        made = 0
        for rover_id in list(self._windows):
            window = self._windows[rover_id]
            if window.new_scans == 0:
                continue
            window.new_scans = 0
            with self._lock:
                horizontal = list(window.horizontal)
                vertical = list(window.vertical)
            started = time.thread_time()
            self._publish_map(rover_id, window.slam, horizontal, vertical)
            self.map_seconds += time.thread_time() - started
            made += 1
        self.maps_published += made
        return made

    def _publish_map(
        self, rover_id: str, slam: OnlineSlam, horizontal: list[LaserScan], vertical: list[LaserScan]
    ) -> None:
        config = self.configs[rover_id]
        stamp = float(slam.stamps[-1])
        payload = occupancy_grid_payload(slam.grid, stamp, f"{rover_id}/map")
        self._channel(f"/{rover_id}/map", MAP_TYPE).log(payload)
        first = float(slam.stamps[0])  # scans before the SLAM's first have no pose
        streams = RoverStreams(
            rover_id=rover_id,
            horizontal_scans=[s for s in horizontal if s.stamp >= first],
            vertical_scans=[s for s in vertical if s.stamp >= first],
        )
        cloud = build_cloud(streams, config, slam.pose_at, voxel_m=0.05)
        points = np.asarray(cloud.points, dtype=np.float64)
        pose = slam.pose
        if len(points) and pose is not None:
            _maximum, minimum = virtual_scans(points, pose)
            scan = minimum.to_laser_scan(stamp, range_max=30.0)
            scan_bytes, _timing = m.encode_laser_scan(scan, m.stamp_to_ns(stamp), m.base_frame(rover_id))
            self._channel(f"/{rover_id}/virtual_scan/minimum", m.ROS_LASER_SCAN).log(scan_bytes)

    def _map_loop(self) -> None:
        next_publish = time.monotonic() + self.map_period_s
        while not self._stop.wait(0.05):
            try:
                if time.monotonic() >= next_publish:
                    next_publish = time.monotonic() + self.map_period_s
                    self.update_maps()
                else:
                    self.match_waiting()
            except RoverscanError:
                continue  # a cloud or map the products refuse (e.g. too few returns): try again next period

    def close(self) -> None:
        """Stop mapping and forwarding, and stop the server."""
        self._stop.set()
        self._mapper.join(30)
        self._subscriber.undeclare()
        self.server.stop()
