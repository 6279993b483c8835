"""The SE(2) pose graph: Jacobians against finite differences, a noisy loop recovers the truth,
a false loop closure is switched off by the robust kernel, anchoring, and bad input."""

from __future__ import annotations

import numpy as np
import pytest

from roverscan.errors import RoverscanError
from roverscan.slam.posegraph import PoseGraph, _errors_and_jacobians
from roverscan.slam.se2 import compose, relative, wrap_angle

# A loop closure good to 5 cm and 1°.
LOOP_INFORMATION = np.diag([400.0, 400.0, 3300.0])


def square_loop(count_per_side: int = 10, side_m: float = 4.0) -> np.ndarray:
    """True poses driving a square, turning left at each corner."""
    poses = [np.zeros(3)]
    step = np.array([side_m / count_per_side, 0.0, 0.0])
    turn = np.array([0.0, 0.0, np.pi / 2])
    for side in range(4):
        for k in range(count_per_side):
            move = step if not (k == count_per_side - 1 and side < 4) else compose(step, turn)
            poses.append(compose(poses[-1], move))
    return np.array(poses)


def noisy_graph(truth: np.ndarray, seed: int, kernel: str = "cauchy") -> tuple[PoseGraph, np.ndarray]:
    rng = np.random.default_rng(seed)
    graph = PoseGraph(kernel=kernel)  # type: ignore[arg-type]
    sigma = np.array([0.02, 0.02, 0.01])
    information = np.diag(1.0 / sigma**2)
    guess = [truth[0]]
    for k in range(len(truth) - 1):
        z = relative(truth[k], truth[k + 1]) + rng.normal(size=3) * sigma
        guess.append(compose(guess[-1], z))
    for pose in guess:
        graph.add_node(pose)
    rng = np.random.default_rng(seed)
    for k in range(len(truth) - 1):
        z = relative(truth[k], truth[k + 1]) + rng.normal(size=3) * sigma
        graph.add_edge(k, k + 1, z, information)
    return graph, np.array(guess)


def position_rms(poses: np.ndarray, truth: np.ndarray) -> float:
    return float(np.sqrt(np.mean(np.sum((poses[:, :2] - truth[:, :2]) ** 2, axis=1))))


def test_jacobians_match_finite_differences() -> None:
    rng = np.random.default_rng(3)
    poses = rng.normal(size=(2, 3))
    z = rng.normal(size=(1, 3))
    i, j = np.array([0]), np.array([1])
    e0, a, b = _errors_and_jacobians(poses, i, j, z)
    h = 1e-6
    for node, jac in ((0, a[0]), (1, b[0])):
        for d in range(3):
            moved = poses.copy()
            moved[node, d] += h
            e1, _, _ = _errors_and_jacobians(moved, i, j, z)
            diff = (e1[0] - e0[0]) / h
            diff[2] = wrap_angle(diff[2] * h) / h
            np.testing.assert_allclose(diff, jac[:, d], atol=1e-5)


def test_the_error_is_zero_when_the_measurement_matches() -> None:
    graph = PoseGraph()
    a = graph.add_node([1.0, 2.0, 0.3])
    b = graph.add_node([2.0, 2.5, 1.3])
    graph.add_edge(a, b, relative([1.0, 2.0, 0.3], [2.0, 2.5, 1.3]), np.eye(3))
    errors, chi2 = graph.edge_errors()
    np.testing.assert_allclose(errors, 0.0, atol=1e-12)
    assert chi2[0] == pytest.approx(0.0, abs=1e-20)


def test_a_loop_closure_pulls_the_drifted_chain_back() -> None:
    truth = square_loop()
    graph, guess = noisy_graph(truth, seed=1)
    before = position_rms(guess, truth)
    graph.add_edge(len(truth) - 1, 0, relative(truth[-1], truth[0]), LOOP_INFORMATION, robust=True)
    poses, report = graph.optimize_with_report(max_iterations=100)
    after = position_rms(poses, truth)
    assert after < 0.7 * before
    assert report.final_cost < report.initial_cost
    assert report.edge_weights[-1] > 0.9  # a true loop keeps its full weight
    np.testing.assert_allclose(poses[0], truth[0], atol=1e-12)  # node 0 is the anchor


@pytest.mark.parametrize("kernel", ["cauchy"])
def test_a_false_loop_closure_is_switched_off(kernel: str) -> None:
    truth = square_loop()
    graph, _ = noisy_graph(truth, seed=2, kernel=kernel)
    last = len(truth) - 1
    for i, j in ((last, 0), (last - 1, 1), (30, 2)):
        graph.add_edge(i, j, relative(truth[i], truth[j]), LOOP_INFORMATION, robust=True)
    # A wrong loop: node 15 claimed to be 3 m from where it is, seen from node 35.
    wrong = compose(relative(truth[35], truth[15]), [3.0, -1.0, 0.5])
    graph.add_edge(35, 15, wrong, LOOP_INFORMATION, robust=True)
    poses, report = graph.optimize_with_report(max_iterations=100)
    assert report.edge_weights[-1] < 0.05
    assert position_rms(poses, truth) < 0.15


def test_without_robust_kernel_the_false_loop_wrecks_the_map() -> None:
    truth = square_loop()
    graph, _ = noisy_graph(truth, seed=2)
    wrong = compose(relative(truth[35], truth[15]), [3.0, -1.0, 0.5])
    graph.add_edge(35, 15, wrong, LOOP_INFORMATION, robust=False)
    poses = graph.optimize(max_iterations=100)
    assert position_rms(poses, truth) > 0.5


def test_anchored_nodes_stay_put() -> None:
    graph = PoseGraph()
    for x in range(4):
        graph.add_node([x + 0.3, 0.0, 0.0])
    for k in range(3):
        graph.add_edge(k, k + 1, [1.0, 0.0, 0.0], np.eye(3) * 100)
    graph.anchor(2)
    poses = graph.optimize()
    np.testing.assert_allclose(poses[2], [2.3, 0.0, 0.0])
    np.testing.assert_allclose(poses[:, 0], [0.3, 1.3, 2.3, 3.3], atol=1e-8)


def test_bad_input_is_refused_with_one_line_errors() -> None:
    graph = PoseGraph()
    graph.add_node([0, 0, 0])
    with pytest.raises(RoverscanError, match="finite"):
        graph.add_node([np.nan, 0, 0])
    with pytest.raises(RoverscanError, match="two distinct nodes"):
        graph.add_edge(0, 0, [1, 0, 0], np.eye(3))
    graph.add_node([1, 0, 0])
    with pytest.raises(RoverscanError, match="3×3"):
        graph.add_edge(0, 1, [1, 0, 0], np.eye(2))
    with pytest.raises(RoverscanError, match="PSD"):
        graph.add_edge(0, 1, [1, 0, 0], -np.eye(3))
    with pytest.raises(RoverscanError, match="kernel"):
        PoseGraph(kernel="tukey")  # type: ignore[arg-type]
    with pytest.raises(RoverscanError, match="empty"):
        PoseGraph().optimize()


def test_one_node_pose_is_the_poses_row() -> None:
    """PoseGraph.pose(node) is poses[node] (also counted from the end), a copy; a node the graph
    does not hold is refused."""
    graph = PoseGraph()
    for k in range(5):
        graph.add_node([0.5 * k, -0.1 * k, 0.2 * k])
    for node in (0, 3, -1, -5):
        np.testing.assert_array_equal(graph.pose(node), graph.poses[node])
    graph.pose(2)[0] = 99.0
    assert graph.poses[2, 0] == 1.0
    with pytest.raises(RoverscanError):
        graph.pose(5)
