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
    "pairwise_distances",
    "spacing_mask",
    "tensor_grid",
]

#: Relative tolerance of the spacing rule: d_ij >= d (1 - SPACING_RTOL) counts as d apart.
SPACING_RTOL = 1e-9


def far_enough(distance, d: float) -> np.ndarray:
    """Whether distances are at least ``d`` (with the relative tolerance SPACING_RTOL)."""
    return np.asarray(distance) >= d * (1.0 - SPACING_RTOL)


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


def interpolate_nodes(x: np.ndarray, y: np.ndarray, values, pts: np.ndarray) -> np.ndarray:
    """Values (..., nodes) at nodes (x, y) of a tensor grid, interpolated at points (P, 2).

    Only the corners of the points' cells are read (no copy of ``values`` in grid order).
    """
    xs, ys, node = grid_order(x, y)
    idx, w = bilinear_weights(xs, ys, pts)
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
    """Smallest spacing of each layout (inf for a single point)."""
    d = pairwise_distances(pos)
    return d.min(axis=-1) if d.shape[-1] else np.full(pos.shape[:-2], np.inf)


def spacing_mask(coords: np.ndarray, chosen, d: float) -> np.ndarray:
    """Which of the points ``coords`` (p, 2) are at least ``d`` from every chosen point."""
    ok = np.ones(coords.shape[0], dtype=bool)
    for k in chosen:
        ok &= far_enough(np.linalg.norm(coords - coords[k], axis=1), d)
    return ok


def max_sensors(width: float, height: float, d: float) -> int:
    """Upper bound on how many points at least ``d`` apart fit in a ``width x height`` box.

    Discs of diameter d around the points are disjoint and lie in the box grown by d/2, and
    no packing of discs is denser than the hexagonal one (pi / sqrt(12)).
    """
    return int((width + d) * (height + d) * 2.0 / (np.sqrt(3.0) * d**2))
