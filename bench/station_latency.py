"""Key press → applied PWM in the simulated drive firmware, over the whole station → rover path.

One simulated rover (`roverscan.rover_sim.team.SimulatedTeam`: the drive UNO's firmware in simavr,
emulated lidars and Nano, the real agent in its own process) behind a Zenoh router on loopback;
the station's `Teleop` in this process, its 20 Hz sender running as in `roverscan teleop`.
Each trial presses a key with `Teleop.handle_key` (stamped with `time.monotonic()` just before) and
finds the first line of the harness's motor trace at which the PWMs show the change:

* `w` from standing still → the first trace line with a non-zero PWM;
* Space while driving → the first trace line with both PWMs zero.

Trace times are simulated time paced at real time from the harness's start, mapped to
`time.monotonic()` by `SimulatedRover.uno_clock`. The harness reports at exit how far its simulated
time fell behind the wall clock (printed as "harness lag"); latencies are only as good as that.

`w` is measured twice: with the default ramp (0.6 m/s², so the first command after the key may be
a tiny speed that the PID turns into PWM 0 — what the operator gets) and with a steep ramp
(the step applied at once: the transport and firmware alone).

    .venv/bin/python bench/station_latency.py --trials 60
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse
import json
import os
import socket
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

from roverscan.config.team import default_team
from roverscan.rover_sim.team import SimulatedRover, SimulatedTeam
from roverscan.sim.world import load_world
from roverscan.station.teleop import Teleop, TeleopLimits
from roverscan.transport.session import client_settings, open_session, router_settings


def free_port() -> int:
    """A TCP port nobody listens on now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def motor_lines(trace: Path) -> list[dict[str, float]]:
    """The harness's motor trace lines (a line still being written is skipped)."""
    lines = []
    for text in trace.read_text().splitlines():
        if '"left_pwm"' in text:
            try:
                lines.append(json.loads(text))
            except json.JSONDecodeError:
                continue
    return lines


def first_change(
    rover: SimulatedRover, lines: list[dict[str, float]], pressed: float, to_zero: bool
) -> float:
    """Seconds from ``pressed`` to the first trace line whose PWMs show the change (nan if none)."""
    for line in lines:
        at = rover.uno_clock(line["t"])
        if at <= pressed:
            continue
        zero = line["left_pwm"] == 0 and line["right_pwm"] == 0
        if zero == to_zero:
            return at - pressed
    return float("nan")


def run_trials(
    rover: SimulatedRover, teleop: Teleop, trials: int, settle_s: float
) -> tuple[list[float], list[float]]:
    """Press `w` from standstill and Space while driving, ``trials`` times; returns both latencies."""
    presses: list[tuple[float, bool]] = []
    for _ in range(trials):
        time.sleep(settle_s)
        presses.append((time.monotonic(), False))
        teleop.handle_key("w")
        time.sleep(settle_s)
        presses.append((time.monotonic(), True))
        teleop.handle_key(" ")
    time.sleep(1.0)  # the harness writes its trace in blocks: let the last lines reach the file
    lines = motor_lines(rover.uno.trace)  # type: ignore[arg-type]
    start, stop = [], []
    for pressed, to_zero in presses:
        (stop if to_zero else start).append(first_change(rover, lines, pressed, to_zero))
    return start, stop


def describe(name: str, latencies: list[float]) -> str:
    """p50 / p99 / max in milliseconds, and how many presses showed no change."""
    values = np.array(latencies) * 1e3
    seen = values[np.isfinite(values)]
    missing = len(values) - len(seen)
    if not len(seen):
        return f"{name}: no change seen in {len(values)} presses"
    p50, p99 = np.percentile(seen, [50, 99])
    return f"{name}: n={len(seen)} p50 {p50:.1f} ms, p99 {p99:.1f} ms, max {seen.max():.1f} ms" + (
        f", {missing} presses with no change" if missing else ""
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=60)
    parser.add_argument("--settle", type=float, default=0.35, help="Seconds between presses.")
    args = parser.parse_args()
    load_before = os.getloadavg()[0]
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    router = open_session(router_settings([endpoint]))
    with tempfile.TemporaryDirectory() as tmp:
        team = SimulatedTeam(
            load_world("corridor"), default_team(1), endpoint, directory=Path(tmp), camera=False
        )
        team.start()
        station = open_session(client_settings(endpoint))
        try:
            rover = team.rovers[0]
            results = {}
            for label, limits in (
                ("default ramp", TeleopLimits()),
                ("steep ramp", TeleopLimits(linear_accel_mps2=100.0)),
            ):
                teleop = Teleop(station, [rover.config.id], limits)
                sender = threading.Thread(target=teleop.run_sender, daemon=True)
                sender.start()
                deadline = time.monotonic() + 30
                while not teleop.stats[rover.config.id].alive and time.monotonic() < deadline:
                    time.sleep(0.1)
                time.sleep(1.0)
                results[label] = run_trials(rover, teleop, args.trials, args.settle)
                teleop.quit.set()
                sender.join()
                teleop.close()
        finally:
            station.close()
            team.stop()  # stops the harness, which reports its simulated and wall time
            router.close()
    summary = team.rovers[0].uno.summary if team.rovers else {}
    for label, (start, stop) in results.items():
        print(describe(f"w from standstill → PWM ≠ 0 ({label})", start))
        print(describe(f"Space while driving → PWM = 0 ({label})", stop))
    both = [v for start, stop in results.values() for v in (*start, *stop)]
    print(describe("all presses", both))
    print(
        f"load average (1 min) {load_before:.1f} before, {os.getloadavg()[0]:.1f} after, "
        f"{os.cpu_count()} cores"
    )
    if summary:
        lag = float(summary["wall_s"]) - float(summary["sim_s"])
        print(f"harness lag at exit: {lag * 1e3:.1f} ms over {summary['wall_s']:.0f} s")


if __name__ == "__main__":
    main()
