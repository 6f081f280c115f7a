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


def test_patch_weights_give_the_closed_form_means_of_bilinear_fields(rng):
    """Closed forms the weights cannot be tuned to: the mean of a bilinear function over a
    square is its value at the centre, on any grid; the mean of one node's hat function
    over a patch that covers its support is (x_{k+1} - x_{k-1}) / (2 s) times the same in
    y; a patch overhanging the grid reads the part on it; size 0 is the point value."""
    from stochgram.geometry import bilinear_weights, patch_weights

    xs = np.unique(np.r_[0.0, np.sort(rng.random(9)) * 3, 3.0])
    ys = np.unique(np.r_[0.0, np.sort(rng.random(5)) * 2, 2.0])
    X, Y = np.meshgrid(xs, ys)
    f = (1 + 2 * X - 3 * Y + 0.5 * X * Y).ravel()
    pts = np.column_stack([rng.uniform(0.3, 2.7, 30), rng.uniform(0.3, 1.7, 30)])
    idx, w = patch_weights(xs, ys, pts, 0.5)
    x, y = pts.T
    np.testing.assert_allclose((w * f[idx]).sum(1), 1 + 2 * x - 3 * y + 0.5 * x * y, atol=1e-13)
    np.testing.assert_allclose(w.sum(1), 1.0, atol=1e-14)
    assert np.all(w >= 0)
    i, j = 4, 3  # one hat function
    hat = np.zeros(xs.size * ys.size)
    hat[j * xs.size + i] = 1.0
    s = 2.0 * max(xs[i + 1] - xs[i - 1], ys[j + 1] - ys[j - 1])
    centre = np.array([[xs[i], ys[j]]])
    idx, w = patch_weights(xs, ys, centre, s)
    lo, hi = np.maximum(centre[0] - s / 2, 0), np.minimum(centre[0] + s / 2, [3.0, 2.0])
    area = np.prod(hi - lo)  # the patch clipped to the grid
    expected = (xs[i + 1] - xs[i - 1]) / 2 * (ys[j + 1] - ys[j - 1]) / 2 / area
    np.testing.assert_allclose((w * hat[idx]).sum(), expected, rtol=1e-13)
    i0, w0 = bilinear_weights(xs, ys, pts)
    i1, w1 = patch_weights(xs, ys, pts, 0.0)
    np.testing.assert_array_equal(i0, i1)
    np.testing.assert_array_equal(w0, w1)
    with pytest.raises(ValueError, match="size"):
        patch_weights(xs, ys, pts, -0.1)


def test_patches_centred_outside_the_grid_are_clamped_onto_it():
    """As points are: an optimiser's trial step beyond the wing reads the edge's patch."""
    from stochgram.geometry import patch_weights

    xs, ys = np.linspace(0, 3, 7), np.linspace(0, 2, 5)
    inside, w_in = patch_weights(xs, ys, [[3.0, 1.0]], 0.5)
    outside, w_out = patch_weights(xs, ys, [[5.0, 1.0]], 0.5)
    np.testing.assert_array_equal(inside, outside)
    np.testing.assert_array_equal(w_in, w_out)
