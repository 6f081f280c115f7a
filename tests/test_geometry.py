"""Geometry: interpolation on a tensor grid of nodes given in any order."""

import numpy as np
import pytest

from stochgram.geometry import interpolate_nodes


def test_interpolation_reproduces_bilinear_fields_from_shuffled_nodes(rng):
    """A field a + b x + c y + d x y is bilinear in every cell: interpolation from nodes in
    any order reproduces it (to round-off) at random points, over leading axes of values."""
    xs, ys = np.array([0.0, 0.3, 1.0, 1.7]), np.array([-1.0, 0.0, 0.5])
    X, Y = np.meshgrid(xs, ys)
    perm = rng.permutation(X.size)
    x, y = X.ravel()[perm], Y.ravel()[perm]
    coef = rng.standard_normal((2, 3, 4))  # leading axes (2, 3)
    values = coef[..., 0, None] + coef[..., 1, None] * x + coef[..., 2, None] * y
    values = values + coef[..., 3, None] * x * y
    pts = np.column_stack([rng.uniform(0, 1.7, 50), rng.uniform(-1, 0.5, 50)])
    px, py = pts[:, 0], pts[:, 1]
    exact = coef[..., 0, None] + coef[..., 1, None] * px + coef[..., 2, None] * py
    exact = exact + coef[..., 3, None] * px * py
    # tolerance: a few eps of the field's magnitude (about 10)
    np.testing.assert_allclose(interpolate_nodes(x, y, values, pts), exact, atol=1e-13)
    # at the nodes the values themselves, exactly
    np.testing.assert_array_equal(interpolate_nodes(x, y, values, np.column_stack([x, y])), values)


def test_interpolation_rejects_nodes_that_are_not_a_tensor_grid():
    x, y = np.array([0.0, 1.0, 0.0, 0.0]), np.array([0.0, 0.0, 1.0, 1.0])  # duplicate node
    with pytest.raises(ValueError, match="tensor grid"):
        interpolate_nodes(x, y, np.zeros(4), np.zeros((1, 2)))
