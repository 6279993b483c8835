"""Write a relations file in the format of the Freiburg SLAM evaluation set for a log with
reference poses (the shared CARMEN logs' corrected poses, or a TUM file): the consecutive pairs and
the loop pairs (closer than 1.5 m in the reference, more than 60 scans apart) of the built-in
benchmark, so `roverscan bench slam LOG --relations FILE` can be checked against its own figures.

    .venv/bin/python bench/slam_relations.py LOG OUT.relations [--reference TRAJ.tum]
        [--pairs all|consecutive|loops]
"""

from __future__ import annotations

import roverscan  # noqa: F401  (before numpy: one BLAS thread, roverscan/__init__.py)

# isort: split

import argparse
from pathlib import Path

import numpy as np

from roverscan.session.inputs import open_slam_input
from roverscan.slam.cli import read_tum
from roverscan.slam.evaluation import consecutive_pairs, loop_pairs, write_relations


def main() -> None:
    """Write the file and say how many relations of each kind it holds."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("log", type=Path)
    parser.add_argument("out", type=Path)
    parser.add_argument("--reference", type=Path, default=None, help="TUM reference (else the log's poses)")
    parser.add_argument("--pairs", choices=("all", "consecutive", "loops"), default="all")
    args = parser.parse_args()
    data = open_slam_input(args.log)
    stamps = np.array([s.stamp for s in data.scans])
    reference = read_tum(args.reference)[1] if args.reference else data.reference
    if reference is None or len(reference) != len(stamps):
        raise SystemExit(f"{args.log}: no reference poses, one per scan (give --reference TRAJ.tum)")
    consecutive = consecutive_pairs(len(stamps)) if args.pairs != "loops" else np.zeros((0, 2), np.intp)
    loops = loop_pairs(reference) if args.pairs != "consecutive" else np.zeros((0, 2), np.intp)
    write_relations(args.out, stamps, reference, np.concatenate([consecutive, loops]))
    print(f"{args.out}: {len(consecutive)} consecutive relations, {len(loops)} loop pairs")


if __name__ == "__main__":
    main()
