"""Geometry helpers: tensor grids, mirror images, sensor spacing.

One rule decides whether two points are "at least d apart": :func:`far_enough`, with a
relative tolerance, so that neighbours of a grid whose spacing is d up to round-off (e.g.
0.999999999999994 mm for d = 1 mm) count as feasible. Every spacing test of the library
(PSO penalty, refinement, greedy, grid, relaxation rounding, QR ranking, random layouts)
goes through it. Lengths are in the caller's unit (the wing uses m).
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "SPACING_RTOL",
    "bilinear_weights",
    "far_enough",
    "grid_order",
    "interpolate_nodes",
    "max_sensors",
    "min_distance",
    "mirror_nodes",
    "patch_domain",
    "patch_weights",
    "pairwise_distances",
    "spacing_mask",
    "tensor_grid",
]

#: Relative tolerance of the spacing rule: d_ij >= d_allowed (1 - SPACING_RTOL) counts as
#: d_allowed apart.
SPACING_RTOL = 1e-9


def far_enough(distance, d_allowed: float) -> np.ndarray:
    """Whether distances are at least ``d_allowed`` (with the relative tolerance
    SPACING_RTOL)."""
    return np.asarray(distance) >= d_allowed * (1.0 - SPACING_RTOL)


def tensor_grid(x: np.ndarray, y: np.ndarray):
    """Grid lines and indices of nodes on a tensor grid: ``(xs, ys, ix, iy)``.

    ``xs``, ``ys`` are the sorted distinct coordinates (any spacing); node ``n`` sits at
    ``(xs[ix[n]], ys[iy[n]])``. Coordinates are compared to 1e-12 (in the unit of x, y).
    """
    xr_, yr_ = np.round(x, 12), np.round(y, 12)
    xs, ys = np.unique(xr_), np.unique(yr_)
    return xs, ys, np.searchsorted(xs, xr_), np.searchsorted(ys, yr_)


def bilinear_weights(xs: np.ndarray, ys: np.ndarray, pts: np.ndarray):
    """Bilinear interpolation on the tensor grid ``xs x ys`` at points (N, 2).

    Returns the indices (N, 4) of the four corners of each point's cell in the row-major
    (y, x) numbering ``j * xs.size + i``, and their weights (N, 4). Points outside the grid
    are clamped onto it.
    """
    pts = np.asarray(pts, dtype=float).reshape(-1, 2)
    px = np.clip(pts[:, 0], xs[0], xs[-1])
    py = np.clip(pts[:, 1], ys[0], ys[-1])
    i = np.clip(np.searchsorted(xs, px, side="right") - 1, 0, xs.size - 2)
    j = np.clip(np.searchsorted(ys, py, side="right") - 1, 0, ys.size - 2)
    fx = (px - xs[i]) / (xs[i + 1] - xs[i])
    fy = (py - ys[j]) / (ys[j + 1] - ys[j])
    nx = xs.size
    idx = np.stack([j * nx + i, j * nx + i + 1, (j + 1) * nx + i, (j + 1) * nx + i + 1], -1)
    w = np.stack([(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy], -1)
    return idx, w


def _axis_weights(g: np.ndarray, lo: np.ndarray, hi: np.ndarray, width: int):
    """Nodes (N, width) and weights (N, width) of the mean over ``[lo, hi]`` of the
    piecewise-linear interpolant on the increasing grid ``g``: the integral of each node's
    hat function over the interval divided by its length (unused slots weigh 0)."""
    first = np.clip(np.searchsorted(g, lo, side="right") - 1, 0, g.size - 1)
    k = first[:, None] + np.arange(width)  # candidate nodes, from the left end's cell
    valid = k < g.size
    k = np.minimum(k, g.size - 1)
    left = np.where(k > 0, g[np.maximum(k - 1, 0)], g[k])  # the hat's support [left, right]
    right = np.where(k < g.size - 1, g[np.minimum(k + 1, g.size - 1)], g[k])
    x, a, b = g[k], lo[:, None], hi[:, None]
    # rising half on [left, x]: (t - left) / (x - left); falling half on [x, right]
    u, v = np.clip(a, left, x), np.clip(b, left, x)
    with np.errstate(divide="ignore", invalid="ignore"):
        rise = np.where(x > left, ((v - left) ** 2 - (u - left) ** 2) / (2 * (x - left)), 0.0)
        u, v = np.clip(a, x, right), np.clip(b, x, right)
        fall = np.where(right > x, ((right - u) ** 2 - (right - v) ** 2) / (2 * (right - x)), 0.0)
    w = np.where(valid, rise + fall, 0.0) / (b - a)
    return k, w


def patch_domain(xs: np.ndarray, ys: np.ndarray, size: float):
    """Where square patches of side ``size`` fit on the grid's box, and the candidate
    positions there.

    Returns
    -------
    lo, hi : (2,) ndarray
        Corners of the box of patch centres: the grid's box shrunk by ``size / 2``.
    nodes : (p, 2) ndarray
        The grid lines clamped into that box, crossed: the nodes inside it and, where the
        box's edge falls between grid lines, the edge itself (the best sensors often sit
        against the clamped root, as close as their patch allows). Row-major over (y, x).
    """
    half = 0.5 * float(size)
    lo, hi = np.array([xs[0], ys[0]]) + half, np.array([xs[-1], ys[-1]]) - half
    gx, gy = np.unique(np.clip(xs, lo[0], hi[0])), np.unique(np.clip(ys, lo[1], hi[1]))
    X, Y = np.meshgrid(gx, gy)
    return lo, hi, np.column_stack([X.ravel(), Y.ravel()])


def patch_weights(xs: np.ndarray, ys: np.ndarray, pts: np.ndarray, size: float):
    """Nodes and weights of the mean over square patches of a bilinear field on a grid.

    The mean of the bilinear interpolant of nodal values over the square of side ``size``
    centred at each point, clipped to the grid's box (a patch that overhangs an edge reads
    the part on the grid; a centre outside the box is clamped onto it, as
    :func:`bilinear_weights` clamps points), is ``sum_c w[:, c] f[idx[:, c]]`` with the
    exact weights below: the interpolant is a tensor product of hat functions, so each
    weight is the product of the hats' integrals over the patch's sides. ``size = 0`` is
    the point value, :func:`bilinear_weights`.

    Parameters
    ----------
    xs, ys : ndarray
        Increasing grid lines (length unit of the caller, m on the wing).
    pts : (N, 2) array_like
        Patch centres.
    size : float
        Side of the square patch (the unit of xs), >= 0.

    Returns
    -------
    idx : (N, M) int ndarray
        Nodes in the row-major numbering ``j * xs.size + i``; M is the same for every
        point (the most nodes a patch of this size can touch on this grid), with unused
        slots pointing at a used node and weighing 0.
    w : (N, M) ndarray
        Weights, summing to 1 for each point.
    """
    size = float(size)
    if not (np.isfinite(size) and size >= 0):
        raise ValueError(f"size must be a finite length >= 0, got {size!r}")
    if size == 0:
        return bilinear_weights(xs, ys, pts)
    pts = np.asarray(pts, dtype=float).reshape(-1, 2)
    half = 0.5 * size
    axes = []
    for g, p in ((xs, pts[:, 0]), (ys, pts[:, 1])):
        p = np.clip(p, g[0], g[-1])  # centres outside the grid are clamped onto it
        lo, hi = np.clip(p - half, g[0], g[-1]), np.clip(p + half, g[0], g[-1])
        # an interval of length <= size meets at most the nodes of the densest window + 2
        width = int(np.max(np.searchsorted(g, g + size, side="right") - np.arange(g.size))) + 2
        axes.append(_axis_weights(g, lo, hi, min(width, g.size)))
    (ix, wx), (iy, wy) = axes
    idx = (iy[:, :, None] * xs.size + ix[:, None, :]).reshape(pts.shape[0], -1)
    w = (wy[:, :, None] * wx[:, None, :]).reshape(pts.shape[0], -1)
    return idx, w


def grid_order(x: np.ndarray, y: np.ndarray, what: str = "the nodes"):
    """Grid lines and the node at each grid position: ``(xs, ys, node)``.

    ``node[j * xs.size + i]`` is the index of the node at ``(xs[i], ys[j])`` (the row-major
    numbering of :func:`bilinear_weights`). Raises ``ValueError`` naming ``what`` unless
    every grid position holds exactly one node.
    """
    xs, ys, ix, iy = tensor_grid(x, y)
    position = iy * xs.size + ix  # grid position of each node
    if xs.size * ys.size != x.size or np.unique(position).size != x.size:
        raise ValueError(f"{what} do not form a tensor grid")
    node = np.empty(x.size, dtype=np.intp)
    node[position] = np.arange(x.size)
    return xs, ys, node


def interpolate_nodes(
    x: np.ndarray, y: np.ndarray, values, pts: np.ndarray, size: float = 0.0
) -> np.ndarray:
    """Values (..., nodes) at nodes (x, y) of a tensor grid, interpolated at points (P, 2),
    or averaged over square patches of side ``size`` centred there (:func:`patch_weights`).

    Only the nodes the readings use are read (no copy of ``values`` in grid order).
    """
    xs, ys, node = grid_order(x, y)
    idx, w = patch_weights(xs, ys, pts, size)
    return np.einsum("...pc,pc->...p", np.asarray(values)[..., node[idx]], w)


def mirror_nodes(x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Index of each node's mirror image about y = 0 (coordinates compared to 1e-12).

    Raises ``ValueError`` if a node has no mirror image.
    """
    pts = list(zip(np.round(x, 12), np.round(y, 12), strict=True))
    key = {p: i for i, p in enumerate(pts)}
    try:
        return np.array([key[(a, -b)] for a, b in pts])
    except KeyError as exc:
        raise ValueError(f"node {exc.args[0]} has no mirror image about y = 0") from None


def pairwise_distances(pos: np.ndarray) -> np.ndarray:
    """Distances between the points of each layout: (..., r, 2) -> (..., r (r - 1) / 2)."""
    r = pos.shape[-2]
    i, j = np.triu_indices(r, k=1)
    return np.linalg.norm(pos[..., i, :] - pos[..., j, :], axis=-1)


def min_distance(pos: np.ndarray) -> np.ndarray:
    """Smallest distance between the points of each layout, the paper's d_min (inf for a
    single point)."""
    d = pairwise_distances(pos)
    return d.min(axis=-1) if d.shape[-1] else np.full(pos.shape[:-2], np.inf)


def spacing_mask(coords: np.ndarray, chosen, d_allowed: float) -> np.ndarray:
    """Which of the points ``coords`` (p, 2) are at least ``d_allowed`` from every chosen
    point."""
    ok = np.ones(coords.shape[0], dtype=bool)
    for k in chosen:
        ok &= far_enough(np.linalg.norm(coords - coords[k], axis=1), d_allowed)
    return ok


def max_sensors(width: float, height: float, d_allowed: float) -> int:
    """Upper bound on how many points at least ``d_allowed`` apart fit in a ``width x
    height`` box.

    Discs of diameter d_allowed around the points are disjoint and lie in the box grown by
    d_allowed/2, and no packing of discs is denser than the hexagonal one (pi / sqrt(12)).
    """
    d = d_allowed
    return int((width + d) * (height + d) * 2.0 / (np.sqrt(3.0) * d**2))
