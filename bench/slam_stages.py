"""Where the SLAM's CPU goes on a CARMEN log: CPU time (``time.process_time``) of each stage of
``run_slam``, exclusive of the stages it calls, over runs after a warm-up run (numba's loading of
the compiled kernels is not counted), with the synthesised drifting odometry of
``roverscan bench slam``.

    .venv/bin/python bench/slam_stages.py [--log PATH] [--odometry-seed S] [--runs N]

Each stage is a wrapper around a function (its calls counted); "rest" is the run's CPU outside
every wrapped function (the per-scan Python of the front end). The wrappers cost ~1 µs a call.
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse
import time
from collections import Counter, defaultdict
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

import roverscan.slam.backend as backend
import roverscan.slam.pipeline as pipeline
from roverscan.config.rover import Mount
from roverscan.session.carmen import read_carmen
from roverscan.slam import run_slam
from roverscan.slam.evaluation import SICK_LOG_CONFIG, OdometryDriftModel, drifting_odometry

# (owner, attribute, label): the stages timed.
STAGES: tuple[tuple[Any, str, str], ...] = (
    (pipeline, "deskewed_returns", "returns into base_link"),
    (pipeline, "match_with_prior", "grid matching"),
    (pipeline, "recover_poor_match", "guards: poor-match check"),
    (pipeline, "prediction_search", "guards: prediction search"),
    (pipeline.OdometryNoise, "observe", "guards: odometry noise"),
    (pipeline, "refit_motion", "de-skew refit check"),
    (pipeline.OdometryScale, "observe", "odometry scale"),
    (pipeline, "update_map", "front-end map updates"),
    (pipeline, "rebuilt_map", "map rebuilds"),
    (backend.KeyframeGraph, "is_due", "keyframe due checks"),
    (backend.KeyframeGraph, "add", "keyframes"),
    (backend.KeyframeGraph, "close_loops", "loop search (own)"),
    (backend.KeyframeGraph, "_unclosed_path", "unclosed paths"),
    (backend.KeyframeGraph, "_submap", "submaps"),
    (backend, "match_loop_wide", "wide loop matches"),
    (backend, "match_loop", "tracking loop matches"),
    (backend.KeyframeGraph, "_optimize", "optimisations"),
    (backend.KeyframeGraph, "local_map_disagrees", "rebuild checks"),
    (backend.KeyframeGraph, "finish", "final optimisation"),
    (backend.KeyframeGraph, "scan_poses", "every scan's pose"),
)


FINAL_MAP = "final map (finest level)"


class StageClock:
    """Exclusive CPU time and calls per stage, the wrappers installed on the stages' owners."""

    def __init__(self) -> None:
        self.seconds: defaultdict[str, float] = defaultdict(float)
        self.calls: Counter[str] = Counter()
        self._inner: list[float] = []

    def wrap(self, function: Callable[..., Any], label: str) -> Callable[..., Any]:
        def timed(*args: Any, **kwargs: Any) -> Any:
            # The run's last rebuild (finest level only) is the map handed on, not the front end's.
            stage = FINAL_MAP if label == "map rebuilds" and args[0].levels == 1 else label
            started = time.process_time()
            self._inner.append(0.0)
            try:
                return function(*args, **kwargs)
            finally:
                spent = time.process_time() - started
                inner = self._inner.pop()
                self.seconds[stage] += spent - inner
                self.calls[stage] += 1
                if self._inner:
                    self._inner[-1] += spent

        return timed

    def reset(self) -> None:
        self.seconds.clear()
        self.calls.clear()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--log", type=Path, default=Path("/work/shared/datasets/aces-corrected.log.gz"))
    parser.add_argument("--odometry-seed", type=int, default=OdometryDriftModel().seed)
    parser.add_argument("--runs", type=int, default=3, help="timed runs after the warm-up run")
    args = parser.parse_args()
    started = time.process_time()
    log = read_carmen(args.log)
    reading = time.process_time() - started
    started = time.process_time()
    stamps = np.array([s.stamp for s in log.scans])
    odometry = drifting_odometry(stamps, log.reference, OdometryDriftModel(seed=args.odometry_seed))
    synthesis = time.process_time() - started
    clock = StageClock()
    for owner, name, label in STAGES:
        setattr(owner, name, clock.wrap(getattr(owner, name), label))
    started = time.process_time()
    run_slam(log.scans, odometry, Mount(), SICK_LOG_CONFIG)  # warm-up: numba loads its kernels
    first = time.process_time() - started
    totals = []
    per_stage: defaultdict[str, list[float]] = defaultdict(list)
    calls: Counter[str] = Counter()
    for _ in range(args.runs):
        clock.reset()
        started = time.process_time()
        run_slam(log.scans, odometry, Mount(), SICK_LOG_CONFIG)
        totals.append(time.process_time() - started)
        for label in [label for _, _, label in STAGES] + [FINAL_MAP]:
            per_stage[label].append(clock.seconds[label])
        per_stage["rest"].append(totals[-1] - sum(clock.seconds.values()))
        calls = clock.calls.copy()
    total = float(np.median(totals))
    print(
        f"{args.log.name}, odometry seed {args.odometry_seed}: {len(log.scans)} scans, CPU "
        f"{' / '.join(f'{t:.3f}' for t in totals)} s (median {total:.3f} s, "
        f"{len(log.scans) / total:.0f} scans/s)"
    )
    print(
        f"  once per process, not in the runs: reading the log {reading:.3f} s, synthesising the "
        f"odometry {synthesis:.3f} s, the first run {first:.3f} s ({first - total:+.3f} s over a later "
        "run: numba loading the compiled kernels and the first calls)"
    )
    for label, values in sorted(per_stage.items(), key=lambda item: -float(np.median(item[1]))):
        median = float(np.median(values))
        count = f"{calls[label]:>5} calls" if label in calls else " " * 11
        print(f"  {label:<28} {median:6.3f} s  {100 * median / total:5.1f} %  {count}")


if __name__ == "__main__":
    main()
