"""The ICP's overlap region: the cells both clouds cover, by a dense table or by cell keys."""

from __future__ import annotations

import numpy as np
import pytest

from roverscan.team import icp
from roverscan.team.icp import overlap_mask


def test_overlap_is_the_other_clouds_cells_and_their_neighbours() -> None:
    # Coordinates a quarter cell from the cells' edges (the cells start 2 cells below the boxes').
    other = np.array([[0.25, 0.25, 0.25], [3.25, 0.25, 0.25]])
    points = np.array(
        [
            [0.25, 0.25, 0.25],  # the same 0.5 m cell
            [0.75, 0.75, 0.75],  # a neighbouring cell (diagonal)
            [1.25, 0.25, 0.25],  # two cells away
            [3.75, 0.75, 0.75],  # the second cell's diagonal neighbour
            [3.25, 0.25, 1.25],  # two cells above it
        ]
    )
    assert overlap_mask(points, other).tolist() == [True, True, False, True, False]
    assert overlap_mask(points[:0], other).tolist() == []
    assert overlap_mask(points, other[:0]).tolist() == [False] * 5


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_dense_table_and_cell_keys_agree(seed: int, monkeypatch: pytest.MonkeyPatch) -> None:
    rng = np.random.default_rng(seed)
    points = rng.normal(size=(2000, 3)) * [4.0, 3.0, 1.0]
    other = rng.normal(size=(800, 3)) * [3.0, 3.0, 0.8] + [2.0, 0.0, 0.5]
    dense = overlap_mask(points, other)
    assert 0 < dense.sum() < len(points)
    monkeypatch.setattr(icp, "OVERLAP_TABLE_CELLS", 0)
    np.testing.assert_array_equal(overlap_mask(points, other), dense)
