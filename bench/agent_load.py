"""Agent CPU, memory, message loss and command latency with the whole simulated rover at full rates.

    .venv/bin/python bench/agent_load.py --seconds 60
    .venv/bin/python bench/agent_load.py --seconds 600     # the 10-minute run

Runs the ``roverscan sim`` machinery for one rover (two lidar emulators, the 640×480 virtual camera at
10 fps, the UNO firmware in simavr, the emulated Nano) with the agent in its own process and a
station on loopback that subscribes to everything *before* the agent starts and drives at 20 Hz.

* CPU and RSS of the agent process, sampled every second after the warm-up; RSS is printed at ten
  points of the run with its slope over the second half (memory steady: the slope is ~0).
* Loss, exact per key: at the end the simulated devices are stopped while the agent keeps running;
  once its counters have settled, the ``published_<stream>`` counts of its last health report are
  compared with what the station received over the whole run (health itself: the last report's
  own count against the reports received up to it). Continuity: every header stamp must be later
  than the previous one on its key, and gaps over 2.5 median periods are counted.
* Drive command to PWM: the station steps the commanded speed every ``--step-s`` (0, +0.15, 0,
  -0.15 m/s, …); the latency of a step is the first line of the harness's trace where both PWMs
  show it (non-zero with the step's sign, or both 0), at the host clock the harness writes on every
  line (``wall``, ``CLOCK_MONOTONIC`` = ``time.monotonic()``), minus the time the station put the
  command. The harness is paced at real time; how far it fell behind (which adds to the latency)
  is printed beside it, and the latency again over the steps during which it kept up.
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse
import json
import socket
import statistics
import struct
import threading
import time
from collections import defaultdict

import numpy as np
import psutil

from roverscan.config.team import default_team
from roverscan.rover_sim.team import SimulatedRover, SimulatedTeam
from roverscan.sim.world import load_world
from roverscan.transport import codecs, keys
from roverscan.transport.session import client_settings, open_session, router_settings

STEP_SPEEDS_MPS = (0.0, 0.15, 0.0, -0.15)
SETTLE_S = 5.0  # after the devices stop: the agent's board time-out (3 s) and one health period


class Station:
    """Counts every key's samples, checks header-stamp continuity, keeps the health reports."""

    def __init__(self, endpoint: str, rover_id: str) -> None:
        self.rover_id = rover_id
        self.session = open_session(client_settings(endpoint))
        self.lock = threading.Lock()
        self.received: dict[str, int] = defaultdict(int)
        self.stamps: dict[str, list[int]] = defaultdict(list)
        self.health: list[tuple[int, codecs.HealthReport]] = []  # (health received so far, report)
        self.session.declare_subscriber(f"{keys.rover_prefix(rover_id)}/**", self._on)

    def _on(self, sample) -> None:  # type: ignore[no-untyped-def]
        name = str(sample.key_expr).split("/", 2)[2]
        if name == keys.DRIVE:  # the station's own commands
            return
        payload = sample.payload.to_bytes()
        sec, nsec = struct.unpack_from("<iI", payload, 4)  # CDR header (or Log) stamp after encapsulation
        with self.lock:
            self.received[name] += 1
            self.stamps[name].append(sec * 1_000_000_000 + nsec)
            if name == keys.HEALTH:
                self.health.append((self.received[name], codecs.decode_health(payload)))

    def drive(self, linear_mps: float, sequence: int) -> float:
        """Puts one drive command; returns the ``time.monotonic()`` just after the put."""
        command = codecs.DriveCommand(time.time(), linear_mps, 0.0, sequence)
        self.session.put(keys.drive_key(self.rover_id), codecs.encode_drive(command, self.rover_id))
        return time.monotonic()


def stream_name(key_name: str) -> str:
    """The agent's ``published_<name>`` counter name of a key below ``roverscan/<rover_id>/``."""
    info = keys.parse_key(f"{keys.PREFIX}/r1/{key_name}")
    return info.stream if info.stream is not None else key_name


def continuity(stamps: list[int]) -> tuple[int, int, float]:
    """(stamps not later than the one before, gaps over 2.5 median periods, largest gap in s)."""
    if len(stamps) < 3:
        return 0, 0, 0.0
    steps = np.diff(np.asarray(stamps, dtype=np.int64))
    period = float(np.median(steps[steps > 0])) if np.any(steps > 0) else 0.0
    backwards = int(np.count_nonzero(steps <= 0))
    gaps = int(np.count_nonzero(steps > 2.5 * period)) if period > 0 else 0
    return backwards, gaps, float(steps.max()) / 1e9


def step_latencies(
    rover: SimulatedRover, steps: list[tuple[float, float]]
) -> tuple[list[tuple[float, float]], float]:
    """For each speed step: seconds from its put to the first trace line whose PWMs show it, and how
    much further the harness fell behind real time meanwhile; and how far (99th percentile, seconds)
    the harness fell behind real time during the run."""
    lines, behind = [], []
    for line in rover.uno.trace.read_text().splitlines():  # type: ignore[union-attr]
        if '"left_pwm"' in line and '"wall": 0.000000' not in line:  # before the first I/O step
            record = json.loads(line)
            lines.append((record["wall"], record["left_pwm"], record["right_pwm"]))
            behind.append(record["wall"] - record["t"])
    times = np.array([t for t, _l, _r in lines])
    lag = float(np.percentile(np.array(behind) - min(behind), 99)) if behind else 0.0
    latencies = []
    for (sent, speed), (following, _next_speed) in zip(steps, [*steps[1:], (float("inf"), 0.0)], strict=True):
        first = int(np.searchsorted(times, sent))
        for j in range(first, len(lines)):
            t, left, right = lines[j]
            if t >= following:
                break
            stopped = speed == 0 and left == 0 and right == 0
            if stopped or (speed != 0 and left * speed > 0 and right * speed > 0):
                latencies.append((t - sent, behind[j] - behind[max(0, first - 1)]))
                break
    return latencies, lag


def main() -> None:
    """Runs the rover, measures, and prints the figures."""
    parser = argparse.ArgumentParser()
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--step-s", type=float, default=1.0, help="time between commanded speed steps")
    args = parser.parse_args()
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        endpoint = f"tcp/127.0.0.1:{s.getsockname()[1]}"
    router = open_session(router_settings([endpoint]))
    station = Station(endpoint, "r1")
    team = SimulatedTeam(load_world("corridor"), default_team(1), endpoint).start()
    rover = team.rovers[0]
    sequence = 0
    deadline = time.monotonic() + 30.0
    while not (station.received["camera/image/compressed"] and station.received["scan/vertical"] > 2):
        assert time.monotonic() < deadline, "the simulated rover did not stream within 30 s"
        sequence += 1
        station.drive(0.0, sequence)
        time.sleep(0.05)
    agent = psutil.Process(rover.agent.pid)  # type: ignore[union-attr]
    agent.cpu_percent(None)
    cpu: list[float] = []
    rss: list[tuple[float, float]] = []
    steps: list[tuple[float, float]] = []
    start = time.monotonic()
    next_sample, next_step, step = start + 1.0, start, 0
    speed = 0.0
    while (now := time.monotonic()) < start + args.seconds:
        if now >= next_step:
            speed = STEP_SPEEDS_MPS[step % len(STEP_SPEEDS_MPS)]
            step, next_step = step + 1, next_step + args.step_s
            sequence += 1
            steps.append((station.drive(speed, sequence), speed))
        else:
            sequence += 1
            station.drive(speed, sequence)
        if now >= next_sample:
            next_sample += 1.0
            cpu.append(agent.cpu_percent(None))
            rss.append((now - start, agent.memory_info().rss / 1e6))
        time.sleep(0.05)
    rover.stop_devices()  # the agent keeps running: its counters stop for the data streams
    time.sleep(SETTLE_S)
    with station.lock:
        received_at_health, last_health = station.health[-1]
    time.sleep(1.0)  # anything published before that report has arrived
    with station.lock:
        received = dict(station.received)
        stamps = {k: list(v) for k, v in station.stamps.items()}
    latencies, lag = step_latencies(rover, steps)
    team.stop()
    station.session.close()
    router.close()

    published = last_health.part("agent").values
    p95 = sorted(cpu)[int(0.95 * (len(cpu) - 1))]
    print(f"run: {args.seconds:.0f} s after warm-up; {len(cpu)} one-second CPU samples")
    print(f"agent CPU: mean {statistics.mean(cpu):.1f} %, p95 {p95:.1f} %, max {max(cpu):.1f} % of one core")
    points = [rss[round(i * (len(rss) - 1) / 9)] for i in range(10)]
    half = np.array(rss[len(rss) // 2 :])
    slope = float(np.polyfit(half[:, 0], half[:, 1], 1)[0]) * 60 if len(half) > 2 else float("nan")
    print("agent RSS MB: " + ", ".join(f"{t:.0f} s {mb:.1f}" for t, mb in points))
    largest = max(mb for _t, mb in rss)
    print(f"agent RSS: max {largest:.1f} MB; slope over the second half {slope:+.3f} MB/min")
    total_lost = 0
    columns = ("published", "received", "lost", "backwards", "gaps", "max gap s")
    print(f"{'key':26s} " + " ".join(f"{c:>9s}" for c in columns))
    for key in sorted(received):
        if key == keys.HEALTH:
            sent, got = int(published[f"published_{keys.HEALTH}"]) + 1, received_at_health
        else:
            sent, got = int(published.get(f"published_{stream_name(key)}", "0")), received[key]
        lost = sent - got
        total_lost += max(lost, 0)
        backwards, gaps, largest_gap = continuity(stamps[key])
        print(f"{key:26s} {sent:9d} {got:9d} {lost:9d} {backwards:9d} {gaps:9d} {largest_gap:9.3f}")
    print(f"messages lost: {total_lost}")
    if latencies:
        ms, fell_behind = (np.array(c) * 1000 for c in zip(*latencies, strict=True))
        print(
            f"drive command -> PWM: {len(ms)} of {len(steps)} steps; median {np.median(ms):.1f} ms, "
            f"p99 {np.percentile(ms, 99):.1f} ms, max {ms.max():.1f} ms "
            f"(harness behind real time: p99 {lag * 1000:.0f} ms)"
        )
        kept = ms[fell_behind < 10.0]
        if kept.size:
            print(
                f"  steps during which the harness kept real time (fell < 10 ms further behind): "
                f"{kept.size}; median {np.median(kept):.1f} ms, p99 {np.percentile(kept, 99):.1f} ms, "
                f"max {kept.max():.1f} ms"
            )


if __name__ == "__main__":
    main()
