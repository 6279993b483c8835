"""The pose graph's normal equations summed in one compiled loop over the edges (numba;
``AVAILABLE`` is False without it, and posegraph.py then sums them with numpy).

Per Levenberg-Marquardt iteration the normal equations H = Σ JᵀwΩJ, g = Σ JᵀwΩe take every edge's
four 3×3 blocks; as numpy expressions (einsum, block products, bincount into the compressed-column
entries) that was ~1.1 ms per iteration on the Freiburg 079 log's 1440-node graph, about as much
as the compiled factorisation (sparse_ldl) that follows.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from roverscan.slam.kernels import AVAILABLE

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


def _normal_equations(
    a: FloatArray,
    b: FloatArray,
    e: FloatArray,
    omega: FloatArray,
    weight: FloatArray,
    edge_slots: IntArray,
    gradient_slots: IntArray,
    entry_count: int,
    size: int,
) -> tuple[FloatArray, FloatArray]:
    """Entries of H (at ``edge_slots[k, p, q, r, c]``, the entry of row r, column c of edge k's
    block (p, q), p and q 0 for its first node and 1 for its second, −1 for a block of an
    anchored node) and g (at ``gradient_slots[k, p, r]``), from the Jacobians ``a`` = ∂e/∂x_i and
    ``b`` = ∂e/∂x_j (E, 3, 3), the errors ``e`` (E, 3), information ``omega`` (E, 3, 3) and the
    robust weights ``weight`` (E,)."""
    entries = np.zeros(entry_count)
    gradient = np.zeros(size)
    left = np.empty((2, 3, 3))  # Jᵀ w Ω of both ends
    for k in range(a.shape[0]):
        w = weight[k]
        for r in range(3):
            for c in range(3):
                sa = 0.0
                sb = 0.0
                for s in range(3):
                    sa += a[k, s, r] * omega[k, s, c]
                    sb += b[k, s, r] * omega[k, s, c]
                left[0, r, c] = sa * w
                left[1, r, c] = sb * w
        for p in range(2):
            if gradient_slots[k, p, 0] < 0:
                continue
            for r in range(3):
                g = 0.0
                for s in range(3):
                    g += left[p, r, s] * e[k, s]
                gradient[gradient_slots[k, p, r]] += g
            for q in range(2):
                if edge_slots[k, p, q, 0, 0] < 0:
                    continue
                for r in range(3):
                    for c in range(3):
                        h = 0.0
                        for s in range(3):
                            if q == 0:
                                h += left[p, r, s] * a[k, s, c]
                            else:
                                h += left[p, r, s] * b[k, s, c]
                        entries[edge_slots[k, p, q, r, c]] += h
    return entries, gradient


if AVAILABLE:
    from numba import njit

    _normal_equations = njit(cache=True, nogil=True)(_normal_equations)

normal_equations = _normal_equations
