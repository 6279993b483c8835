"""numba, where it is installed (the laptop's packages): whether it is, and how every compiled
loop of the package is compiled — the SLAM's kernels and the simulator's caster and shading alike.

Kept outside ``roverscan.slam`` so the simulator, which every side has (a rover's install runs the
lidar emulator and ``roverscan sim`` without the laptop's packages), can use it without importing
the SLAM and its scipy.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

try:
    from numba import njit
except ImportError:  # pragma: no cover - exercised only where numba is absent
    AVAILABLE = False
else:
    AVAILABLE = True


def compile_kernel(function: Callable[..., Any]) -> Any:
    """``function`` compiled with the options of every kernel (numba only): cached on disk,
    without the GIL, and numba's "numpy" error model — a division is compiled without Python's
    zero-divisor test and its ZeroDivisionError (a branch in every inner loop that divides);
    wherever a run did not raise before, the numbers are the same bit for bit."""
    return njit(cache=True, nogil=True, error_model="numpy")(function)
