"""A small, general SE(2) pose graph solved by sparse Levenberg-Marquardt with robust kernels.

Nodes are poses x_k = (x, y, ψ) in one frame. An edge (i, j, z, Ω) says "seen from x_i, x_j is
at z" with information Ω (3×3, the inverse covariance of z). Its error is the relative pose left
over once the measurement is undone (Grisetti et al. 2010, "A Tutorial on Graph-Based SLAM",
eq. 30 for SE(2)):

    e_ij = t2v(Z_ij⁻¹ (X_i⁻¹ X_j)),
      e_t = R_zᵀ (R_iᵀ (t_j − t_i) − t_z),   e_ψ = ψ_j − ψ_i − ψ_z  (wrapped),

and the graph minimises F(x) = Σ ρ(e_ijᵀ Ω_ij e_ij) over the free nodes. The Jacobians (eq. 31–32
of the tutorial) are A_ij = ∂e/∂x_i = [[−R_zᵀR_iᵀ, R_zᵀ ∂R_iᵀ/∂ψ (t_j − t_i)], [0, 0, −1]] and
B_ij = ∂e/∂x_j = [[R_zᵀR_iᵀ, 0], [0, 0, 1]]. Each iteration solves the sparse normal equations
(H + λ·diag(H)) Δx = −b with H = Σ JᵀwΩJ, b = Σ JᵀwΩe, by SuperLU (scipy.sparse): the graph's
Hessian is block-tridiagonal plus one block pair per loop, so a direct sparse solve of a few
thousand nodes takes milliseconds.

Robust edges are re-weighted at every iteration (iteratively re-weighted least squares) by the
kernel of their squared Mahalanobis error χ² = eᵀΩe:
- ``"dcs"`` dynamic covariance scaling (Agarwal et al. 2013, eq. 13): s = min(1, 2Φ/(Φ + χ²)),
  weight s² — the closed form of switchable constraints (Sünderhauf & Protzel 2012), so a false
  loop closure is switched off rather than dragging the graph;
- ``"cauchy"``: w = 1 / (1 + χ²/c²);
- ``"huber"``: w = 1 if √χ² ≤ δ else δ/√χ².
Cauchy with c = 3 is the default: measured on a drifted square loop (tests/slam/test_posegraph.py)
it accepts true loops whose initial χ² is in the hundreds and switches off a loop 3 m wrong
(weight 0.002), while DCS with Φ = 1 also switched off the true loops (its cost falls as χ² grows,
so a drifted chain is a local minimum) and Huber let the false loop bend the map (0.22 m rms vs
0.11 m). Non-robust edges (odometry) always weigh 1. At least one node is anchored (node 0 unless said
otherwise), which fixes the gauge freedom of the graph.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla
from numpy.typing import ArrayLike, NDArray

from roverscan.errors import RoverscanError
from roverscan.slam import posegraph_kernels, sparse_ldl
from roverscan.slam.se2 import wrap_angle

FloatArray = NDArray[np.float64]
RobustKernel = Literal["dcs", "cauchy", "huber"]


@dataclass(frozen=True)
class OptimizationReport:
    """What :meth:`PoseGraph.optimize` did: iterations, the robust cost before and after, and
    the final weight of every edge (1 for non-robust edges; near 0 for a switched-off loop)."""

    iterations: int
    initial_cost: float
    final_cost: float
    edge_weights: FloatArray


class PoseGraph:
    """Poses (nodes) tied by relative-pose measurements (edges); see the module docstring."""

    def __init__(self, kernel: RobustKernel = "cauchy", kernel_width: float = 3.0) -> None:
        """``kernel`` and ``kernel_width`` (Φ for DCS, c for Cauchy, δ for Huber, in units of
        √χ² for Cauchy/Huber and χ² for DCS) apply to every edge added with ``robust=True``."""
        if kernel not in ("dcs", "cauchy", "huber"):
            raise RoverscanError(f"pose graph kernel must be dcs, cauchy or huber, got {kernel!r}")
        if not kernel_width > 0:
            raise RoverscanError(f"pose graph kernel width must be positive, got {kernel_width}")
        self.kernel: RobustKernel = kernel
        self.kernel_width = float(kernel_width)
        # Nodes and edges in arrays grown by doubling: the back end reads the poses for every
        # keyframe and the edges for every optimisation (made from lists of 1500 small arrays
        # that took ~0.4 ms per read on the Freiburg 079 log).
        self._node_total = 0
        self._pose_store = np.zeros((16, 3))
        self._anchored: set[int] = set()
        self._edge_total = 0
        self._store_i = np.zeros(16, dtype=np.intp)
        self._store_j = np.zeros(16, dtype=np.intp)
        self._store_z = np.zeros((16, 3))
        self._store_information = np.zeros((16, 3, 3))
        self._store_robust = np.zeros(16, dtype=bool)

    # --- building ---
    def add_node(self, pose: ArrayLike) -> int:
        """Add a node at the initial guess ``pose`` (3,); returns its index."""
        p = np.asarray(pose, dtype=np.float64).reshape(-1)
        if p.shape != (3,) or not np.all(np.isfinite(p)):
            raise RoverscanError(f"pose graph node must be a finite (x, y, yaw), got {pose!r}")
        if self._node_total == len(self._pose_store):
            self._pose_store = np.concatenate([self._pose_store, np.zeros_like(self._pose_store)])
        self._pose_store[self._node_total] = p
        self._node_total += 1
        return self._node_total - 1

    def add_edge(self, i: int, j: int, z: ArrayLike, information: ArrayLike, robust: bool = False) -> int:
        """Add the measurement "x_j seen from x_i is z" (3,) with information (3, 3); returns its
        index. ``robust`` edges (loop closures) are down-weighted by the kernel when they disagree."""
        count = self._node_total
        if not (0 <= i < count and 0 <= j < count) or i == j:
            raise RoverscanError(f"pose graph edge ({i}, {j}) must join two distinct nodes of {count}")
        z_arr = np.asarray(z, dtype=np.float64).reshape(-1)
        omega = np.asarray(information, dtype=np.float64)
        if z_arr.shape != (3,) or not np.all(np.isfinite(z_arr)):
            raise RoverscanError(f"pose graph edge ({i}, {j}) needs a finite (dx, dy, dyaw)")
        if omega.shape != (3, 3) or not np.all(np.isfinite(omega)):
            raise RoverscanError(f"pose graph edge ({i}, {j}) needs a finite 3×3 information matrix")
        omega = 0.5 * (omega + omega.T)
        # A diagonal information (every motion edge) has its diagonal as eigenvalues: no LAPACK
        # call (~10 µs per edge) for those.
        entries = omega.tolist()
        if entries[0][1] == 0.0 and entries[0][2] == 0.0 and entries[1][2] == 0.0:
            smallest = min(entries[0][0], entries[1][1], entries[2][2])
        else:
            smallest = float(np.linalg.eigvalsh(omega)[0])
        if smallest < -1e-9 * max(1.0, float(np.abs(omega).max())):
            raise RoverscanError(f"pose graph edge ({i}, {j}) has an information matrix that is not PSD")
        if self._edge_total == len(self._store_i):
            self._store_i = np.concatenate([self._store_i, np.zeros_like(self._store_i)])
            self._store_j = np.concatenate([self._store_j, np.zeros_like(self._store_j)])
            self._store_z = np.concatenate([self._store_z, np.zeros_like(self._store_z)])
            self._store_information = np.concatenate(
                [self._store_information, np.zeros_like(self._store_information)]
            )
            self._store_robust = np.concatenate([self._store_robust, np.zeros_like(self._store_robust)])
        k = self._edge_total
        self._store_i[k] = int(i)
        self._store_j[k] = int(j)
        self._store_z[k] = z_arr
        self._store_information[k] = omega
        self._store_robust[k] = bool(robust)
        self._edge_total += 1
        return k

    def anchor(self, node: int) -> None:
        """Hold ``node`` at its current pose during optimisation."""
        if not 0 <= node < self._node_total:
            raise RoverscanError(f"cannot anchor node {node}: the graph has {self._node_total} nodes")
        self._anchored.add(int(node))

    # --- reading ---
    @property
    def node_count(self) -> int:
        """Number of nodes."""
        return self._node_total

    @property
    def edge_count(self) -> int:
        """Number of edges."""
        return self._edge_total

    def pose(self, node: int) -> FloatArray:
        """Node ``node``'s current pose (3,), a copy (without copying every pose as :attr:`poses`)."""
        if not -self._node_total <= node < self._node_total:
            raise RoverscanError(f"pose graph has no node {node}: it has {self._node_total} nodes")
        return self._pose_store[node % self._node_total].copy()

    @property
    def poses(self) -> FloatArray:
        """Current node poses (N, 3), a copy."""
        return self._pose_store[: self._node_total].copy()

    @property
    def _edge_information(self) -> FloatArray:
        """Every edge's information (E, 3, 3), a read-only view."""
        view = self._store_information[: self._edge_total]
        view.flags.writeable = False
        return view

    def set_pose(self, node: int, pose: ArrayLike) -> None:
        """Replace a node's current estimate (for example with a better initial guess)."""
        if not 0 <= node < self._node_total:
            raise RoverscanError(f"no node {node}: the graph has {self._node_total} nodes")
        self._pose_store[node] = np.asarray(pose, dtype=np.float64).reshape(3)

    def edge_errors(self, poses: FloatArray | None = None) -> tuple[FloatArray, FloatArray]:
        """Errors e_ij (E, 3) and squared Mahalanobis errors χ² (E,) of every edge at ``poses``."""
        x = self.poses if poses is None else poses
        arrays = self._edge_arrays()
        errors, _, _ = _errors_and_jacobians(x, arrays[0], arrays[1], arrays[2])
        chi2 = np.einsum("ea,eab,eb->e", errors, arrays[3], errors)
        return errors, chi2

    # --- solving ---
    def optimize(
        self,
        max_iterations: int = 30,
        tolerance: float = 1e-9,
        initial_damping: float = 1e-4,
        step_tolerance: float = 1e-10,
    ) -> FloatArray:
        """Minimise the robust cost by Levenberg-Marquardt; updates and returns the poses (N, 3).
        It stops after ``max_iterations``, when an iteration lowers the cost by less than
        ``tolerance`` of it, or when its step moves no pose coordinate by more than
        ``step_tolerance`` (m or rad)."""
        poses, _ = self.optimize_with_report(max_iterations, tolerance, initial_damping, step_tolerance)
        return poses

    def optimize_with_report(
        self,
        max_iterations: int = 30,
        tolerance: float = 1e-9,
        initial_damping: float = 1e-4,
        step_tolerance: float = 1e-10,
    ) -> tuple[FloatArray, OptimizationReport]:
        """As :meth:`optimize`, also returning an :class:`OptimizationReport`."""
        x = self.poses
        count = len(x)
        if count == 0:
            raise RoverscanError("cannot optimise an empty pose graph")
        edge_i, edge_j, z, omega, robust = self._edge_arrays()
        anchored = self._anchored or {0}
        free = np.ones(count, dtype=bool)
        free[list(anchored)] = False
        column = np.cumsum(free) - 1  # free node k → its block column
        free_count = int(free.sum())
        if len(edge_i) == 0 or free_count == 0:
            return x, OptimizationReport(0, 0.0, 0.0, np.ones(len(edge_i)))

        compiled = posegraph_kernels.AVAILABLE
        if compiled:
            edge_i64 = edge_i.astype(np.int64)
            edge_j64 = edge_j.astype(np.int64)

        def robust_cost(poses: FloatArray) -> tuple[float, FloatArray, FloatArray, FloatArray, FloatArray]:
            if compiled:
                e, a, b, chi2 = posegraph_kernels.errors_and_jacobians(poses, edge_i64, edge_j64, z, omega)
            else:
                e, a, b = _errors_and_jacobians(poses, edge_i, edge_j, z)
                chi2 = np.einsum("ea,eab,eb->e", e, omega, e)
            rho, w = self._kernel(chi2)
            rho = np.where(robust, rho, chi2)
            w = np.where(robust, w, 1.0)
            return float(rho.sum()), e, a, b, w

        cost, e, a, b, w = robust_cost(x)
        initial_cost = cost
        damping = initial_damping
        iterations = 0
        pattern = _SparsePattern(edge_i, edge_j, free, column, free_count)
        for _ in range(max_iterations):
            iterations += 1
            values, gradient = _assemble(a, b, e, omega, w, pattern)
            diagonal = values[pattern.diagonal]
            improved = False
            for _attempt in range(10):
                damped_values = values.copy()
                damped_values[pattern.diagonal] += damping * np.maximum(diagonal, 1e-9)
                try:
                    step = pattern.solve(damped_values, -gradient)
                except RuntimeError:
                    step = np.full(gradient.shape, np.nan)
                if np.all(np.isfinite(step)):
                    candidate = x.copy()
                    candidate[free] += step.reshape(-1, 3)
                    candidate[:, 2] = wrap_angle(candidate[:, 2])
                    new_cost, new_e, new_a, new_b, new_w = robust_cost(candidate)
                    if new_cost <= cost:
                        improved = True
                        break
                damping *= 10.0
            if not improved:
                break
            relative_drop = (cost - new_cost) / max(cost, 1e-300)
            x, cost, e, a, b, w = candidate, new_cost, new_e, new_a, new_b, new_w
            damping = max(damping / 10.0, 1e-12)
            if relative_drop < tolerance or float(np.abs(step).max()) < step_tolerance:
                break
        self._pose_store[:count] = x
        return x, OptimizationReport(iterations, initial_cost, cost, w)

    # --- internals ---
    def _edge_arrays(
        self,
    ) -> tuple[NDArray[np.intp], NDArray[np.intp], FloatArray, FloatArray, NDArray[np.bool_]]:
        count = self._edge_total
        return (
            self._store_i[:count].copy(),
            self._store_j[:count].copy(),
            self._store_z[:count].copy(),
            self._store_information[:count].copy(),
            self._store_robust[:count].copy(),
        )

    def _kernel(self, chi2: FloatArray) -> tuple[FloatArray, FloatArray]:
        """Robust cost ρ(χ²) and IRLS weight w = ρ'(χ²) of every edge."""
        width = self.kernel_width
        if self.kernel == "dcs":
            # Agarwal et al. 2013: s = min(1, 2Φ/(Φ+χ²)); the scaled edge costs s²χ².
            s = np.minimum(1.0, 2.0 * width / (width + chi2))
            return s * s * chi2, s * s
        if self.kernel == "cauchy":
            c2 = width * width
            return c2 * np.log1p(chi2 / c2), 1.0 / (1.0 + chi2 / c2)
        norm = np.sqrt(chi2)
        inside = norm <= width
        return np.where(inside, chi2, 2.0 * width * norm - width * width), np.where(
            inside, 1.0, width / np.maximum(norm, 1e-300)
        )


def _errors_and_jacobians(
    poses: FloatArray, edge_i: NDArray[np.intp], edge_j: NDArray[np.intp], z: FloatArray
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """e_ij and the Jacobians A_ij = ∂e/∂x_i, B_ij = ∂e/∂x_j (Grisetti et al. 2010, eq. 30–32)."""
    xi, xj = poses[edge_i], poses[edge_j]
    ci, si = np.cos(xi[:, 2]), np.sin(xi[:, 2])
    cz, sz = np.cos(z[:, 2]), np.sin(z[:, 2])
    dx, dy = xj[:, 0] - xi[:, 0], xj[:, 1] - xi[:, 1]
    # R_iᵀ (t_j − t_i) and its derivative by ψ_i.
    lx, ly = ci * dx + si * dy, -si * dx + ci * dy
    dlx, dly = -si * dx + ci * dy, -ci * dx - si * dy
    ux, uy = lx - z[:, 0], ly - z[:, 1]
    e = np.stack([cz * ux + sz * uy, -sz * ux + cz * uy, wrap_angle(xj[:, 2] - xi[:, 2] - z[:, 2])], axis=-1)
    # R_zᵀ R_iᵀ = rotation by −(ψ_z + ψ_i).
    c, s = np.cos(z[:, 2] + xi[:, 2]), np.sin(z[:, 2] + xi[:, 2])
    count = len(edge_i)
    b = np.zeros((count, 3, 3))
    b[:, 0, 0], b[:, 0, 1], b[:, 1, 0], b[:, 1, 1], b[:, 2, 2] = c, s, -s, c, 1.0
    a = -b
    a[:, 0, 2] = cz * dlx + sz * dly
    a[:, 1, 2] = -sz * dlx + cz * dly
    return e, a, b


class _SparsePattern:
    """Where the blocks of every edge land in the normal equations of the free nodes, fixed for one
    optimisation: each iteration then only sums the new values into the compressed-column
    arrays (building and converting a COO matrix every iteration was ~⅓ of the optimisation's
    time on the Freiburg 079 log's 1450-node graphs)."""

    def __init__(
        self,
        edge_i: NDArray[np.intp],
        edge_j: NDArray[np.intp],
        free: NDArray[np.bool_],
        column: NDArray[np.intp],
        free_count: int,
    ) -> None:
        ends = (edge_i, edge_j)
        offsets = np.arange(3)
        size = 3 * free_count
        self.size = size
        # The pattern is made of 3×3 blocks, one per pair of free nodes that share an edge and one
        # on the diagonal of every free node: the distinct blocks are found among the edges' four
        # blocks (sorting a ninth of the entries that sorting every entry took) and each expands
        # to its nine entries. Column-major order of the distinct entries is the compressed-column
        # layout: within block column c, column 3c + k holds the rows 3r + m of its blocks r in
        # ascending order.
        self.block_keep: dict[tuple[int, int], NDArray[np.bool_]] = {}
        block_keys: list[NDArray[np.intp]] = []
        for p, q in ((0, 0), (0, 1), (1, 0), (1, 1)):
            keep = free[ends[p]] & free[ends[q]]
            self.block_keep[(p, q)] = keep
            block_keys.append(column[ends[q][keep]] * free_count + column[ends[p][keep]])
        block_keys.append(np.arange(free_count) * (free_count + 1))
        blocks, block_of = np.unique(np.concatenate(block_keys), return_inverse=True)
        block_of = block_of.ravel()
        block_row = blocks % free_count
        block_col = blocks // free_count
        per_column = np.bincount(block_col, minlength=free_count)
        first_block = np.concatenate([[0], np.cumsum(per_column)[:-1]])
        self.indptr = np.concatenate([[0], np.cumsum(np.repeat(3 * per_column, 3))]).astype(np.int32)
        # slots[b, m, k]: the entry of row m, column k of block b.
        local = 3 * (np.arange(len(blocks)) - first_block[block_col])
        slots = (
            self.indptr[:-1][3 * block_col[:, None, None] + offsets[None, None, :]]
            + local[:, None, None]
            + offsets[None, :, None]
        ).astype(np.int64)
        self.entry_count = int(self.indptr[-1])
        self.indices = np.empty(self.entry_count, dtype=np.int32)
        self.indices[slots] = (3 * block_row[:, None, None] + offsets[None, :, None]).astype(np.int32)
        diagonal_blocks = block_of[len(block_of) - free_count :]
        self.diagonal = slots[diagonal_blocks][:, offsets, offsets].ravel()
        # Every edge's blocks in the order of block_keep, then the diagonal (the numpy sum).
        edge_blocks = block_of[: len(block_of) - free_count]
        self.slot = np.concatenate([slots[edge_blocks].ravel(), self.diagonal])
        self.gradient_index = [
            ((3 * column[ends[p][free[ends[p]]]])[:, None] + offsets[None, :]).ravel() for p in (0, 1)
        ]
        self.gradient_keep = [free[ends[p]] for p in (0, 1)]
        # The same slots per edge for the compiled sum (posegraph_kernels): −1 where a node is
        # anchored.
        self.edge_slots = np.full((len(edge_i), 2, 2, 3, 3), -1, dtype=np.int64)
        start = 0
        for (p, q), keep in self.block_keep.items():
            kept = np.flatnonzero(keep)
            self.edge_slots[kept, p, q] = slots[edge_blocks[start : start + len(kept)]]
            start += len(kept)
        self.gradient_slots = np.full((len(edge_i), 2, 3), -1, dtype=np.int64)
        for p in (0, 1):
            kept = np.flatnonzero(self.gradient_keep[p])
            self.gradient_slots[kept, p] = self.gradient_index[p].reshape(-1, 3)
        # The compiled LDLᵀ with its ordering and analysis made once for the whole optimisation.
        self._ldl: sparse_ldl.SparseLDL | None = None
        if sparse_ldl.AVAILABLE:
            block_indptr = np.concatenate([[0], np.cumsum(per_column)])
            order = _block_order(block_indptr, block_row, block_col)
            self._ldl = sparse_ldl.SparseLDL(self.indptr, self.indices, order)

    def matrix(self, values: FloatArray) -> sp.csc_matrix:
        """The normal equations' matrix with the entries ``values`` (in the pattern's order)."""
        return sp.csc_matrix((values, self.indices, self.indptr), shape=(self.size, self.size))

    def solve(self, values: FloatArray, rhs: FloatArray) -> FloatArray:
        """Solve the (symmetric, positive definite) system: by the compiled sparse LDLᵀ
        (sparse_ldl; on the Freiburg 079 log's final 1440-node graph 0.8 ms against SuperLU's
        5–6 ms, the same solution to 1e-12 of its size), else — without numba, or where a pivot
        is not positive — by SuperLU with the minimum-degree ordering of AᵀA + A and symmetric
        pivoting (~20 % faster than its default column ordering there)."""
        if self._ldl is not None and self._ldl.factor(values):
            return self._ldl.solve(rhs)
        factor = spla.splu(self.matrix(values), permc_spec="MMD_AT_PLUS_A", options={"SymmetricMode": True})
        return np.asarray(factor.solve(rhs), dtype=np.float64)


def _block_order(
    block_indptr: NDArray[np.intp], block_row: NDArray[np.intp], block_col: NDArray[np.intp]
) -> NDArray[np.int64]:
    """A fill-reducing order of the normal equations' unknowns (3 per free node) from the pattern's
    blocks (by block column, ``block_indptr`` into ``block_row``, a diagonal block in every
    column): the minimum-degree ordering of the free nodes' graph (SuperLU's, on a stand-in matrix
    of its pattern — the off-diagonal blocks are that graph; ~1.5 ms for 1440 nodes against ~6 ms
    on the 4320 unknowns), made directly in compressed columns instead of through scipy's COO
    sums and conversions (~¾ of the ordering's time on the Freiburg 079 log)."""
    count = len(block_indptr) - 1
    degree = np.diff(block_indptr) - 1
    data = np.where(block_row == block_col, degree[block_col] + 1.0, 1.0)
    stand_in = sp.csc_matrix(
        (data, block_row.astype(np.int32), block_indptr.astype(np.int32)), shape=(count, count)
    )
    return _order_of_stand_in(stand_in, count)


def _order_of_stand_in(stand_in: sp.csc_matrix, count: int) -> NDArray[np.int64]:
    """SuperLU's minimum-degree order of the node graph's stand-in matrix, each node's three
    unknowns kept together."""
    factor = spla.splu(stand_in, permc_spec="MMD_AT_PLUS_A", options={"SymmetricMode": True})
    # SuperLU's perm_c maps an old column to its new position.
    nodes = np.empty(count, dtype=np.int64)
    nodes[np.asarray(factor.perm_c, dtype=np.int64)] = np.arange(count, dtype=np.int64)
    return (3 * nodes[:, None] + np.arange(3, dtype=np.int64)[None, :]).ravel()


def _assemble(
    a: FloatArray,
    b: FloatArray,
    e: FloatArray,
    omega: FloatArray,
    weight: FloatArray,
    pattern: _SparsePattern,
) -> tuple[FloatArray, FloatArray]:
    """The sparse normal equations H = Σ JᵀwΩJ (its entries in ``pattern``'s order), g = Σ JᵀwΩe
    over the free nodes, w the edges' robust weights."""
    if posegraph_kernels.AVAILABLE:
        return posegraph_kernels.normal_equations(
            a,
            b,
            e,
            omega,
            weight,
            pattern.edge_slots,
            pattern.gradient_slots,
            pattern.entry_count,
            pattern.size,
        )
    omega = omega * weight[:, None, None]
    at_omega = np.einsum("eba,ebc->eac", a, omega)
    bt_omega = np.einsum("eba,ebc->eac", b, omega)
    factors = {0: (at_omega, a), 1: (bt_omega, b)}  # Aᵀ Ω and A of edge end 0 (i), 1 (j)
    values = []
    for (p, q), keep in pattern.block_keep.items():
        values.append((factors[p][0][keep] @ factors[q][1][keep]).ravel())
    values.append(np.zeros(pattern.size))
    entries = np.asarray(
        np.bincount(pattern.slot, weights=np.concatenate(values), minlength=pattern.entry_count),
        dtype=np.float64,
    )
    gradient = np.zeros(pattern.size)
    for p, left in ((0, at_omega), (1, bt_omega)):
        keep = pattern.gradient_keep[p]
        contribution = np.einsum("eab,eb->ea", left[keep], e[keep])
        gradient += np.bincount(
            pattern.gradient_index[p], weights=contribution.ravel(), minlength=pattern.size
        )
    return entries, gradient
