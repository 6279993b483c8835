"""The pose graph's compiled solve and sums (slam/sparse_ldl.py, slam/posegraph_kernels.py)
against dense linear algebra and the numpy/SuperLU formulation: the same step, the same
optimised graph."""

from __future__ import annotations

import numpy as np
import pytest
import scipy.sparse as sp

from roverscan.slam import posegraph, posegraph_kernels, sparse_ldl
from roverscan.slam.posegraph import PoseGraph, _errors_and_jacobians, _order_of_stand_in, _SparsePattern
from roverscan.slam.se2 import compose, relative

pytestmark = pytest.mark.skipif(not sparse_ldl.AVAILABLE, reason="numba is not installed")


def chain_with_loops(count: int, loops: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Edges (i, j) of a chain of ``count`` nodes plus ``loops`` random long-range links."""
    rng = np.random.default_rng(seed)
    first = list(range(count - 1))
    second = list(range(1, count))
    for _ in range(loops):
        i, j = sorted(rng.choice(count, size=2, replace=False))
        first.append(int(i))
        second.append(int(j))
    return np.array(first), np.array(second)


def block_matrix(first: np.ndarray, second: np.ndarray, count: int, seed: int) -> sp.csc_matrix:
    """A symmetric positive definite matrix with a dense 3×3 block per node pair of an edge."""
    rng = np.random.default_rng(seed)
    size = 3 * count
    dense = np.zeros((size, size))
    for i, j in zip(first, second, strict=True):
        jacobian = rng.normal(size=(3, 6))
        columns = np.r_[3 * i : 3 * i + 3, 3 * j : 3 * j + 3]
        dense[np.ix_(columns, columns)] += jacobian.T @ jacobian
    dense += np.eye(size) * 1e-3
    matrix = sp.csc_matrix(dense)
    matrix.sort_indices()
    return matrix


def node_order(first: np.ndarray, second: np.ndarray, count: int) -> np.ndarray:
    """The minimum-degree order of the free nodes' graph from its edges ``first``–``second`` (block
    columns), the stand-in matrix made through scipy's COO sums: the order the pose graph's
    block pattern must give (``posegraph._block_order``)."""
    ones = np.ones(len(first))
    adjacency = sp.coo_matrix((ones, (first, second)), shape=(count, count))
    adjacency = (adjacency + adjacency.T).tocsc()
    adjacency.data[:] = 1.0
    degree = np.asarray(adjacency.getnnz(axis=0), dtype=np.float64)
    stand_in = (adjacency + sp.diags(degree + 1.0)).tocsc()
    return _order_of_stand_in(stand_in, count)


def test_sparse_ldl_solves_like_dense_linear_algebra() -> None:
    count = 60
    first, second = chain_with_loops(count, 12, seed=4)
    matrix = block_matrix(first, second, count, seed=5)
    rhs = np.random.default_rng(6).normal(size=3 * count)
    order = node_order(first, second, count)
    assert sorted(order) == list(range(3 * count))
    ldl = sparse_ldl.SparseLDL(matrix.indptr, matrix.indices, order)
    assert ldl.factor(matrix.data)
    expected = np.linalg.solve(matrix.toarray(), rhs)
    np.testing.assert_allclose(ldl.solve(rhs), expected, rtol=1e-9, atol=1e-9 * np.abs(expected).max())
    # The minimum-degree order fills far less than the natural one on a chain with loops.
    natural = sparse_ldl.SparseLDL(matrix.indptr, matrix.indices, np.arange(3 * count))
    assert ldl.factor_entries < natural.factor_entries
    # Refactoring with other values of the same pattern.
    scaled = matrix.data * 2.0
    assert ldl.factor(scaled)
    np.testing.assert_allclose(ldl.solve(rhs), expected / 2.0, rtol=1e-9, atol=1e-9 * np.abs(expected).max())


def test_sparse_ldl_refuses_a_matrix_that_is_not_positive_definite() -> None:
    count = 10
    first, second = chain_with_loops(count, 0, seed=1)
    matrix = block_matrix(first, second, count, seed=2)
    indefinite = matrix - sp.identity(3 * count, format="csc") * 50.0
    indefinite = sp.csc_matrix(indefinite)
    indefinite.sort_indices()
    ldl = sparse_ldl.SparseLDL(indefinite.indptr, indefinite.indices, node_order(first, second, count))
    assert not ldl.factor(indefinite.data)
    with pytest.raises(RuntimeError):
        ldl.solve(np.ones(3 * count))


def drifted_graph(seed: int) -> PoseGraph:
    """Two laps of a square (40 nodes a lap) with drifting motion edges and loop edges between laps."""
    rng = np.random.default_rng(seed)
    step = np.array([0.4, 0.0, 0.0])
    truth = [np.zeros(3)]
    for k in range(80):
        move = compose(step, np.array([0.0, 0.0, np.pi / 2])) if k % 10 == 9 else step
        truth.append(compose(truth[-1], move))
    graph = PoseGraph()
    guess = truth[0]
    graph.add_node(guess)
    for k in range(80):
        z = relative(truth[k], truth[k + 1]) + rng.normal(size=3) * [0.01, 0.01, 0.005] + [0.0, 0.0, 0.004]
        guess = compose(guess, z)
        graph.add_node(guess)
        graph.add_edge(k, k + 1, z, np.diag([1e4, 1e4, 4e4]))
    for k in range(0, 40, 5):
        z = relative(truth[k], truth[k + 40]) + rng.normal(size=3) * [0.02, 0.02, 0.005]
        graph.add_edge(k, k + 40, z, np.diag([2500.0, 2500.0, 4e4]), robust=True)
    return graph


def test_compiled_normal_equations_equal_the_numpy_ones(monkeypatch: pytest.MonkeyPatch) -> None:
    graph = drifted_graph(seed=3)
    x = graph.poses
    edge_i, edge_j, z, omega, robust = graph._edge_arrays()
    free = np.ones(len(x), dtype=bool)
    free[[0, 5]] = False  # two anchored nodes: their blocks are left out
    column = np.cumsum(free) - 1
    pattern = _SparsePattern(edge_i, edge_j, free, column, int(free.sum()))
    e, a, b = _errors_and_jacobians(x, edge_i, edge_j, z)
    weight = np.where(robust, 0.3, 1.0)
    compiled = posegraph._assemble(a, b, e, omega, weight, pattern)
    monkeypatch.setattr(posegraph_kernels, "AVAILABLE", False)
    reference = posegraph._assemble(a, b, e, omega, weight, pattern)
    np.testing.assert_allclose(compiled[0], reference[0], rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(compiled[1], reference[1], rtol=1e-12, atol=1e-9)
    assert np.abs(reference[1]).max() > 1.0  # the drift gives a real gradient


def test_optimisation_is_the_same_with_the_compiled_parts_and_without(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    compiled_graph = drifted_graph(seed=7)
    start = compiled_graph.poses
    compiled = compiled_graph.optimize()
    monkeypatch.setattr(posegraph_kernels, "AVAILABLE", False)
    monkeypatch.setattr(sparse_ldl, "AVAILABLE", False)
    reference = drifted_graph(seed=7).optimize()
    np.testing.assert_allclose(compiled, reference, atol=1e-9)
    assert np.abs(compiled - start).max() > 0.05  # the loops moved the second lap


def test_the_block_pattern_orders_as_the_node_graph() -> None:
    # The ordering read from the normal equations' block pattern is the one made from the edges
    # (repeated edges, an anchored node and a node whose only edge reaches it).
    count = 80
    first, second = chain_with_loops(count, 25, seed=9)
    first = np.concatenate([first, first[:5], [0]])
    second = np.concatenate([second, second[:5], [count - 1]])
    free = np.ones(count, dtype=bool)
    free[[0, 41]] = False
    column = np.cumsum(free) - 1
    free_count = int(free.sum())
    pattern = _SparsePattern(first, second, free, column, free_count)
    keep = free[first] & free[second]
    expected = node_order(column[first[keep]], column[second[keep]], free_count)
    assert pattern._ldl is not None
    np.testing.assert_array_equal(pattern._ldl.order, expected)
    assert sorted(expected) == list(range(3 * free_count))


def test_compiled_edge_errors_are_the_numpy_ones() -> None:
    graph = drifted_graph(seed=3)
    edge_i, edge_j, z, omega, _ = graph._edge_arrays()
    poses = graph.poses + np.random.default_rng(4).normal(scale=[0.3, 0.3, 2.0], size=graph.poses.shape)
    e, a, b, chi2 = posegraph_kernels.errors_and_jacobians(
        poses, edge_i.astype(np.int64), edge_j.astype(np.int64), z, omega
    )
    reference = _errors_and_jacobians(poses, edge_i, edge_j, z)
    for compiled, expected in zip((e, a, b), reference, strict=True):
        np.testing.assert_array_equal(compiled, expected)
    np.testing.assert_array_equal(chi2, np.einsum("ea,eab,eb->e", *(reference[0], omega, reference[0])))
    assert np.abs(e[:, 2]).max() > 1.0  # the headings wrapped across ±π somewhere
