"""Where the shared real laser logs are: ``$ROVERSCAN_DATASETS``, else ``../shared/datasets`` beside
the repository, else ``/work/shared/datasets``; tests that need one skip when none holds it."""

from __future__ import annotations

import os
from pathlib import Path


def shared_log(name: str) -> Path:
    """The first existing ``name`` among the places above (the first candidate when none has it)."""
    roots = [Path(p) for p in [os.environ.get("ROVERSCAN_DATASETS", "")] if p]
    roots += [
        Path(__file__).resolve().parents[2].parent / "shared" / "datasets",
        Path("/work/shared/datasets"),
    ]
    for root in roots:
        if (root / name).exists():
            return root / name
    return roots[0] / name
