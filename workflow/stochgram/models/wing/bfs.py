"""The Bogner--Fox--Schmit element on axis-aligned rectangles, in closed form.

scikit-fem's :class:`skfem.ElementQuadBFS` is a global element: it finds each element's
basis by inverting a Vandermonde matrix of the bicubic monomials in global coordinates.
Where elements are small against their distance from the origin that inverse loses digits:
on the wing's graded mesh refined twice (42 um root elements 50 mm from the tip) the
assembled mass matrix is mirror-symmetric about the chord's mid-line only to 3.4e-4
(``python benchmarks/wing_fe_symmetry.py``), which also makes results differ between
machines.

On a rectangle the BFS space (bicubics, with w, w_x, w_y, w_xy at the corners) has the
tensor-product basis of the 1D cubic Hermite functions in the local coordinates
``xi = (x - x0) / hx``, ``eta = (y - y0) / hy``. :class:`ElementRectBFS` evaluates that
basis directly (no inverse, exact to round-off of the local coordinates), with the same DOFs
in the same order as scikit-fem's element, so it is a drop-in replacement on meshes of
axis-aligned rectangles (``MeshQuad.init_tensor``).
"""

from __future__ import annotations

import numpy as np
from skfem import ElementQuadBFS
from skfem.element.discrete_field import DiscreteField

__all__ = ["ElementRectBFS", "hermite"]


def hermite(s: np.ndarray, h: np.ndarray, end: np.ndarray, slope: bool) -> tuple:
    """A 1D cubic Hermite function on an interval of length ``h`` and its x-derivatives.

    Parameters
    ----------
    s : ndarray
        Local coordinate in [0, 1].
    h : ndarray
        Interval length (broadcasts against ``s``).
    end : ndarray of bool
        False: the function belongs to the end s = 0, True: to s = 1.
    slope : bool
        False: value 1 at its end (slope 0 at both ends), True: slope 1 at its end (value 0
        at both ends).

    Returns
    -------
    tuple of ndarray
        The function and its first and second derivatives with respect to x = x0 + h s.
    """
    s2, s3 = s * s, s * s * s
    if slope:
        # h (s - 2 s^2 + s^3) at s = 0, h (s^3 - s^2) at s = 1
        f = np.where(end, s3 - s2, s - 2 * s2 + s3) * h
        df = np.where(end, 3 * s2 - 2 * s, 1 - 4 * s + 3 * s2)
        ddf = np.where(end, 6 * s - 2, 6 * s - 4) / h
    else:
        # 1 - 3 s^2 + 2 s^3 at s = 0, 3 s^2 - 2 s^3 at s = 1
        f = np.where(end, 3 * s2 - 2 * s3, 1 - 3 * s2 + 2 * s3)
        sign = np.where(end, 1.0, -1.0)
        df = sign * (6 * s - 6 * s2) / h
        ddf = sign * (6 - 12 * s) / h**2
    return f, df, ddf


class ElementRectBFS(ElementQuadBFS):
    """:class:`skfem.ElementQuadBFS` evaluated as tensor-product Hermite functions.

    The same DOFs (w, w_x, w_y, w_xy per corner, corners in the mesh's order) and the same
    space; valid on axis-aligned rectangles only (raises ValueError otherwise).
    """

    def gbasis(self, mapping, X, i, tind=None):
        mesh = mapping.mesh
        if tind is None:
            tind = np.arange(mesh.t.shape[1])
        x = mapping.F(X, tind=tind)  # (2, elements, points) global coordinates
        corners = mesh.p[:, mesh.t[:, tind]]  # (2, 4, elements)
        lo, hi = corners.min(axis=1), corners.max(axis=1)  # (2, elements)
        on_edge = (corners == lo[:, None]) | (corners == hi[:, None])
        if not np.all(on_edge):
            raise ValueError("ElementRectBFS needs a mesh of axis-aligned rectangles")
        k, j = divmod(int(i), 4)  # corner k of the element, DOF j: w, w_x, w_y, w_xy
        if not 0 <= k < 4:
            self._index_error()
        h = hi - lo
        local = (x - lo[:, :, None]) / h[:, :, None]
        end = corners[:, k] == hi  # (2, elements): which end of each interval the corner is
        fx, dfx, ddfx = hermite(local[0], h[0][:, None], end[0][:, None], j in (1, 3))
        fy, dfy, ddfy = hermite(local[1], h[1][:, None], end[1][:, None], j in (2, 3))
        value = fx * fy
        gradient = np.array([dfx * fy, fx * dfy])
        hessian = np.array([[ddfx * fy, dfx * dfy], [dfx * dfy, fx * ddfy]])
        return (DiscreteField(value=value, grad=gradient, hess=hessian),)
