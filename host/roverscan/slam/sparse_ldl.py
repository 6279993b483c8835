"""Sparse LDLᵀ factorisation of a symmetric positive definite matrix, for the pose graph's normal
equations (compiled with numba; ``AVAILABLE`` is False without it).

The pose graph solves (H + λ·diag H) Δx = −g several times per optimisation with the same sparsity
pattern. SuperLU (scipy.sparse.linalg.splu) orders, analyses and pivots afresh on every call: on
the Freiburg 079 log's 1440-node graph (4314 unknowns, ~40 000 entries in the factor) one call took
5–6 ms, almost all of it overhead. Here the fill-reducing ordering and the symbolic analysis (the
elimination tree and the column counts of L) are made once per pattern and each factorisation is
numeric only: the up-looking LDLᵀ of T. A. Davis, "Algorithm 849: A concise sparse Cholesky
factorization package" (ACM TOMS 31(4), 2005) — for every row k, the pattern of L's row k is the
reach of A's column k in the elimination tree, and a sparse triangular solve gives its values.
No pivoting: H + λ·diag H is positive definite; a pivot that is not positive is reported and the
caller falls back or raises its damping.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from roverscan.compiled import AVAILABLE, compile_kernel

FloatArray = NDArray[np.float64]
IntArray = NDArray[np.int64]


def _symbolic(
    n: int, indptr: IntArray, indices: IntArray, order: IntArray, inverse: IntArray
) -> tuple[IntArray, IntArray]:
    """The elimination tree (parent of every column, −1 at a root) and L's column counts of the
    matrix with rows and columns permuted to ``order`` (A[order][:, order]); ``inverse`` is the
    inverse permutation. Only the entries above the diagonal of the permuted matrix are read."""
    parent = np.full(n, -1, dtype=np.int64)
    counts = np.zeros(n, dtype=np.int64)
    flag = np.full(n, -1, dtype=np.int64)
    for k in range(n):
        flag[k] = k
        column = order[k]
        for p in range(indptr[column], indptr[column + 1]):
            i = inverse[indices[p]]
            if i < k:
                # Walk from i up the tree to the root or a node already reached for row k.
                while flag[i] != k:
                    if parent[i] == -1:
                        parent[i] = k
                    counts[i] += 1
                    flag[i] = k
                    i = parent[i]
    return parent, counts


def _numeric(
    n: int,
    indptr: IntArray,
    indices: IntArray,
    values: FloatArray,
    order: IntArray,
    inverse: IntArray,
    parent: IntArray,
    column_start: IntArray,
    l_rows: IntArray,
    l_values: FloatArray,
    diagonal: FloatArray,
) -> int:
    """The numeric LDLᵀ of A[order][:, order] into ``l_rows``/``l_values`` (L's strictly lower
    part by columns, each column starting at ``column_start``) and ``diagonal`` (D). Returns −1,
    or the first column whose pivot is not positive (the factorisation then stops)."""
    y = np.zeros(n)
    pattern = np.empty(n, dtype=np.int64)
    flag = np.full(n, -1, dtype=np.int64)
    filled = np.zeros(n, dtype=np.int64)
    for k in range(n):
        # Row k of L: scatter A's column k (above the diagonal) into y and collect its pattern,
        # the nodes reached from each entry up the elimination tree, in topological order.
        top = n
        flag[k] = k
        column = order[k]
        for p in range(indptr[column], indptr[column + 1]):
            i = inverse[indices[p]]
            if i <= k:
                y[i] += values[p]
                length = 0
                while flag[i] != k:
                    pattern[length] = i
                    length += 1
                    flag[i] = k
                    i = parent[i]
                while length > 0:
                    top -= 1
                    length -= 1
                    pattern[top] = pattern[length]
        d = y[k]
        y[k] = 0.0
        # The sparse triangular solve for L's row k, which also completes D[k].
        while top < n:
            i = pattern[top]
            top += 1
            yi = y[i]
            y[i] = 0.0
            start = column_start[i]
            stop = start + filled[i]
            for p in range(start, stop):
                y[l_rows[p]] -= l_values[p] * yi
            lki = yi / diagonal[i]
            d -= lki * yi
            l_rows[stop] = k
            l_values[stop] = lki
            filled[i] += 1
        if not d > 0.0:
            return k
        diagonal[k] = d
    return -1


def _solve(
    n: int,
    column_start: IntArray,
    l_rows: IntArray,
    l_values: FloatArray,
    diagonal: FloatArray,
    order: IntArray,
    rhs: FloatArray,
) -> FloatArray:
    """x = A⁻¹ rhs from the factor of A[order][:, order]: L z = P rhs, D w = z, Lᵀ v = w, x = Pᵀ v."""
    x = np.empty(n)
    for k in range(n):
        x[k] = rhs[order[k]]
    for j in range(n):
        xj = x[j]
        for p in range(column_start[j], column_start[j + 1]):
            x[l_rows[p]] -= l_values[p] * xj
    for j in range(n):
        x[j] /= diagonal[j]
    for j in range(n - 1, -1, -1):
        s = x[j]
        for p in range(column_start[j], column_start[j + 1]):
            s -= l_values[p] * x[l_rows[p]]
        x[j] = s
    out = np.empty(n)
    for k in range(n):
        out[order[k]] = x[k]
    return out


if AVAILABLE:
    _symbolic = compile_kernel(_symbolic)
    _numeric = compile_kernel(_numeric)
    _solve = compile_kernel(_solve)


class SparseLDL:
    """LDLᵀ of symmetric positive definite matrices that share one sparsity pattern (CSC
    ``indptr``/``indices`` holding both triangles): the ordering and symbolic analysis made once,
    :meth:`factor` numeric only, :meth:`solve` after it."""

    def __init__(self, indptr: NDArray[np.integer], indices: NDArray[np.integer], order: IntArray) -> None:
        self.size = len(indptr) - 1
        self.indptr = np.ascontiguousarray(indptr, dtype=np.int64)
        self.indices = np.ascontiguousarray(indices, dtype=np.int64)
        self.order = np.ascontiguousarray(order, dtype=np.int64)
        self.inverse = np.empty(self.size, dtype=np.int64)
        self.inverse[self.order] = np.arange(self.size, dtype=np.int64)
        self.parent, counts = _symbolic(self.size, self.indptr, self.indices, self.order, self.inverse)
        self.column_start = np.zeros(self.size + 1, dtype=np.int64)
        np.cumsum(counts, out=self.column_start[1:])
        self.l_rows = np.zeros(int(self.column_start[-1]), dtype=np.int64)
        self.l_values = np.zeros(int(self.column_start[-1]))
        self.diagonal = np.zeros(self.size)
        self._factored = False

    @property
    def factor_entries(self) -> int:
        """Entries of L below the diagonal."""
        return int(self.column_start[-1])

    def factor(self, values: FloatArray) -> bool:
        """Factor the matrix with entries ``values`` (in the pattern's order); False when it is not
        positive definite (to rounding)."""
        failed = _numeric(
            self.size,
            self.indptr,
            self.indices,
            np.ascontiguousarray(values, dtype=np.float64),
            self.order,
            self.inverse,
            self.parent,
            self.column_start,
            self.l_rows,
            self.l_values,
            self.diagonal,
        )
        self._factored = failed < 0
        return self._factored

    def solve(self, rhs: FloatArray) -> FloatArray:
        """A⁻¹ rhs with the last successful :meth:`factor`."""
        if not self._factored:
            raise RuntimeError("no positive definite factorisation to solve with")
        return _solve(
            self.size,
            self.column_start,
            self.l_rows,
            self.l_values,
            self.diagonal,
            self.order,
            np.ascontiguousarray(rhs, dtype=np.float64),
        )
