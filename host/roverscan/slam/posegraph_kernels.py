"""The pose graph's normal equations summed in one compiled loop over the edges (numba;
``AVAILABLE`` is False without it, and posegraph.py then sums them with numpy).

Per Levenberg-Marquardt iteration the normal equations H = Σ JᵀwΩJ, g = Σ JᵀwΩe take every edge's
four 3×3 blocks; as numpy expressions (einsum, block products, bincount into the compressed-column
entries) that was ~1.1 ms per iteration on the Freiburg 079 log's 1440-node graph, about as much
as the compiled factorisation (sparse_ldl) that follows.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from roverscan.compiled import AVAILABLE, compile_kernel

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


def _errors_and_jacobians(
    poses: FloatArray, edge_i: IntArray, edge_j: IntArray, z: FloatArray, omega: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray, FloatArray]:
    """posegraph._errors_and_jacobians in one loop over the edges (~20 numpy expressions over
    every edge's cosines, sines and blocks there) with each edge's χ² = eᵀΩe: e (E, 3), A, B
    (E, 3, 3), χ² (E,) — the same numbers, χ² summed in the order of
    ``np.einsum("ea,eab,eb->e")`` (which alone took as long as the rest)."""
    count = edge_i.shape[0]
    e = np.empty((count, 3))
    a = np.zeros((count, 3, 3))
    b = np.zeros((count, 3, 3))
    chi2 = np.empty(count)
    two_pi = 2.0 * math.pi
    for k in range(count):
        i = edge_i[k]
        j = edge_j[k]
        ci = math.cos(poses[i, 2])
        si = math.sin(poses[i, 2])
        cz = math.cos(z[k, 2])
        sz = math.sin(z[k, 2])
        dx = poses[j, 0] - poses[i, 0]
        dy = poses[j, 1] - poses[i, 1]
        # R_iᵀ (t_j − t_i) and its derivative by ψ_i.
        lx = ci * dx + si * dy
        ly = -si * dx + ci * dy
        dlx = -si * dx + ci * dy
        dly = -ci * dx - si * dy
        ux = lx - z[k, 0]
        uy = ly - z[k, 1]
        e0 = cz * ux + sz * uy
        e1 = -sz * ux + cz * uy
        e2 = (poses[j, 2] - poses[i, 2] - z[k, 2] + math.pi) % two_pi - math.pi
        e[k, 0] = e0
        e[k, 1] = e1
        e[k, 2] = e2
        # R_zᵀ R_iᵀ = rotation by −(ψ_z + ψ_i).
        c = math.cos(z[k, 2] + poses[i, 2])
        s = math.sin(z[k, 2] + poses[i, 2])
        b[k, 0, 0] = c
        b[k, 0, 1] = s
        b[k, 1, 0] = -s
        b[k, 1, 1] = c
        b[k, 2, 2] = 1.0
        a[k, 0, 0] = -c
        a[k, 0, 1] = -s
        a[k, 1, 0] = s
        a[k, 1, 1] = -c
        a[k, 2, 2] = -1.0
        a[k, 0, 2] = cz * dlx + sz * dly
        a[k, 1, 2] = -sz * dlx + cz * dly
        total = 0.0
        for r in range(3):
            for c in range(3):
                total += e[k, r] * omega[k, r, c] * e[k, c]
        chi2[k] = total
    return e, a, b, chi2


if AVAILABLE:
    _normal_equations = compile_kernel(_normal_equations)
    _errors_and_jacobians = compile_kernel(_errors_and_jacobians)

normal_equations = _normal_equations
errors_and_jacobians = _errors_and_jacobians
