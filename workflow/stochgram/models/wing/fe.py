"""Finite-element plate of the wing: mesh, assembly, membrane prestress, loads, strain output.

Discretisation: the conforming (C1) Bogner--Fox--Schmit element (scikit-fem's
``ElementQuadBFS``, evaluated in closed form on rectangles by :class:`.bfs.ElementRectBFS`)
on a tensor mesh of rectangles over x in [-L, 0] (span, root at x = 0), y in [-c/2, c/2]
(chord). The spanwise lines are ``elements_span`` uniform elements; the ``root_zone``
elements next to the root are halved and the root element is then bisected
``root_refinement`` times towards the root (see :func:`span_coordinates`), so the graded
mesh keeps every node of the uniform one. The root edge is clamped (w = w_x = w_y = w_xy = 0).

Bending stiffness ``D int (1 - nu) w_,ij v_,ij + nu lap(w) lap(v)``, ``D = E h^3 / (12 (1 -
nu^2))``; mass ``rho h int w v``; Rayleigh damping ``C = alpha M + beta K``. Young's modulus
may be graded (:func:`youngs_modulus_field`): it enters the bending and the membrane
stiffness at every quadrature point.

The in-plane inertial loads (see :mod:`.kinematics`) load a quasi-static plane-stress
membrane problem (:mod:`.membrane`). Its stress resultants ``N`` give the geometric
stiffness ``int N_ij w_,i v_,j`` (:func:`geometric_stiffness`), and its spanwise strain
``u_x,x`` the membrane part of the output.

Strain output (top surface, z = +h/2): ``eps_xx = eps_xx^m - (h/2) w_,xx``, evaluated at
the mesh nodes as the average over the elements that meet there.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as sla
from skfem import (
    Basis,
    BilinearForm,
    LinearForm,
    MeshQuad,
    asm,
)
from skfem.helpers import dd, ddot, grad, trace

from ...geometry import mirror_nodes
from .bfs import ElementRectBFS

__all__ = [
    "LOADS",
    "Plate",
    "PlateParams",
    "bending_strain_operator",
    "build_plate",
    "chord_coordinates",
    "corner_basis",
    "corner_operator",
    "factorise",
    "geometric_stiffness",
    "mirror_dofs",
    "span_coordinates",
    "transverse_loads",
    "youngs_modulus_field",
]

#: The in-plane load fields, in the order of the load scalars s1..s4 (kinematics.load_scalars).
LOADS = ("s1", "s2", "s3", "s4")
#: Reference corners of a quadrilateral, in the order of the mesh's element nodes ``t``.
_CORNERS = np.array([[0.0, 1.0, 1.0, 0.0], [0.0, 0.0, 1.0, 1.0]])


@dataclass(frozen=True)
class PlateParams:
    """Plate geometry, material and mesh (SI units).

    Attributes
    ----------
    span : float
        L (m), along -x from the root.
    chord : float
        c (m), y in [-c/2, c/2].
    thickness : float
        h (m).
    youngs_modulus : float
        E (Pa).
    poisson : float
        Poisson's ratio (-).
    density : float
        rho (kg/m^3).
    alpha : float
        Rayleigh mass-proportional damping (1/s).
    beta : float
        Rayleigh stiffness-proportional damping (s).
    elements_span, elements_chord : int
        Uniform elements along the span and the chord.
    root_refinement : int
        Times the root element is bisected towards the root (0: uniform mesh).
    root_zone : int
        Uniform elements next to the root that are halved along the span.
    edge_zone : int
        Uniform elements at each chordwise (free) edge that are halved along the chord;
        with ``root_zone`` they refine the clamped-free corners, where the strain is
        singular.
    intorder : int
        Quadrature order (exact for the bicubic products up to degree 6; 8 by default).
    stiffness_orders : float
        Size of the stiffness gradient, ``log10(E_max / E_min)`` (-); 0 is a uniform plate.
        See :func:`youngs_modulus_field`.
    stiffness_chord_share : float
        Share of the gradient along the chord (-, in [0, 1]); the rest is along the span.
    """

    span: float
    chord: float
    thickness: float
    youngs_modulus: float
    poisson: float
    density: float
    alpha: float
    beta: float
    elements_span: int
    elements_chord: int
    root_refinement: int = 0
    root_zone: int = 0
    edge_zone: int = 0
    intorder: int = 8
    stiffness_orders: float = 0.0
    stiffness_chord_share: float = 0.5

    def __post_init__(self):
        for name in ("span", "chord", "thickness", "youngs_modulus", "density"):
            if not getattr(self, name) > 0:
                raise ValueError(f"plate parameter {name} must be > 0, got {getattr(self, name)}")
        if not -1.0 < self.poisson < 0.5:
            raise ValueError(f"Poisson's ratio must be in (-1, 0.5), got {self.poisson}")
        if self.alpha < 0 or self.beta < 0:
            raise ValueError("Rayleigh damping coefficients must be >= 0")
        if min(self.elements_span, self.elements_chord) < 1 or self.root_refinement < 0:
            raise ValueError("need elements_span, elements_chord >= 1 and root_refinement >= 0")
        if not 0 <= self.root_zone <= self.elements_span:
            raise ValueError(f"root_zone must be in 0..elements_span, got {self.root_zone}")
        if not 0 <= 2 * self.edge_zone <= self.elements_chord:
            raise ValueError(f"edge_zone must be in 0..elements_chord/2, got {self.edge_zone}")
        if not (np.isfinite(self.stiffness_orders) and self.stiffness_orders >= 0):
            raise ValueError(
                f"stiffness_orders must be finite and >= 0, got {self.stiffness_orders}"
            )
        if not 0.0 <= self.stiffness_chord_share <= 1.0:
            raise ValueError(
                f"stiffness_chord_share must be in [0, 1], got {self.stiffness_chord_share}"
            )
        corners = youngs_modulus_field(
            self, np.array([[0.0, -self.span], [self.chord / 2, -self.chord / 2]])
        )
        if not (np.all(np.isfinite(corners)) and corners.min() > 0):
            raise ValueError(
                f"stiffness_orders = {self.stiffness_orders} makes Young's modulus <= 0 or "
                f"not finite (range {corners.min():.3g}..{corners.max():.3g} Pa)"
            )

    @property
    def mirror_symmetric(self) -> bool:
        """Whether the plate is symmetric about y = 0 (no chordwise stiffness gradient)."""
        return self.stiffness_orders == 0 or self.stiffness_chord_share == 0

    @property
    def flexural_rigidity(self) -> float:
        """D = E h^3 / (12 (1 - nu^2)) (N m) of the mean Young's modulus E."""
        return self.youngs_modulus * self.thickness**3 / (12 * (1 - self.poisson**2))

    @property
    def areal_density(self) -> float:
        """rho h (kg/m^2)."""
        return self.density * self.thickness


def _mean_decay(orders: float) -> float:
    """Mean of ``10^(-orders t)`` over t in [0, 1] (1 at 0 orders)."""
    u = orders * np.log(10.0)
    return 1.0 if u == 0 else float(-np.expm1(-u) / u)


def youngs_modulus_field(p: PlateParams, x: np.ndarray) -> np.ndarray:
    """Young's modulus E (Pa) at points x (2, ...) of the plate.

    Graded after Weber et al. 2023 (J R Soc Interface 20:20220765): stiffest at the root's
    leading edge (x = 0, y = +c/2), decaying exponentially to the tip's trailing edge,

        E = E_mean 10^(-g ((1 - a) s + a t)) / m,   s = -x / L,   t = (c/2 - y) / c,

    with g = ``stiffness_orders``, a = ``stiffness_chord_share`` and m the mean of the
    exponential over the plate (a product of two 1-D means), so the mean of E over the
    plate is ``youngs_modulus`` whatever the gradient.
    """
    x = np.asarray(x, dtype=float)
    g, a = p.stiffness_orders, p.stiffness_chord_share
    if g == 0:
        return np.full(x.shape[1:], p.youngs_modulus)
    s = -x[0] / p.span
    t = (0.5 * p.chord - x[1]) / p.chord
    m = _mean_decay(g * (1 - a)) * _mean_decay(g * a)
    return p.youngs_modulus * 10.0 ** (-g * ((1 - a) * s + a * t)) / m


def span_coordinates(
    span: float, elements: int, root_refinement: int = 0, root_zone: int = 0
) -> np.ndarray:
    """Spanwise node lines (m, increasing, root at 0).

    ``elements`` uniform elements of size h; the ``root_zone`` elements next to the root are
    halved, and then the root element (of size h, or h/2 in a zone) is bisected
    ``root_refinement`` times towards the root. Every node of the uniform mesh is kept.
    """
    xs = np.linspace(-span, 0.0, elements + 1)
    h = span / elements
    zone = xs[elements - root_zone : elements] + h / 2 if root_zone else np.array([])
    root = h / 2 if root_zone else h
    graded = -root * 0.5 ** np.arange(1, root_refinement + 1)
    return np.unique(np.concatenate([xs, zone, graded]))


def chord_coordinates(chord: float, elements: int, edge_zone: int = 0) -> np.ndarray:
    """Chordwise node lines (m, increasing, symmetric about 0): ``elements`` uniform
    elements, the ``edge_zone`` elements at each free edge halved."""
    ys = np.linspace(-chord / 2, chord / 2, elements + 1)
    h = chord / elements
    lower = ys[:edge_zone] + h / 2
    return np.unique(np.round(np.concatenate([ys, lower, -lower]), 15))


@dataclass
class Plate:
    """Assembled FE matrices of the unstressed plate (all DOFs) and the free DOFs."""

    params: PlateParams
    mesh: MeshQuad
    basis: Basis
    K: sp.csr_matrix
    M: sp.csr_matrix
    free: np.ndarray

    def restrict(self, A):
        """The free-DOF block of a matrix (or the free entries of a vector)."""
        if sp.issparse(A):
            return A[self.free][:, self.free].tocsr()
        return np.asarray(A)[self.free]


def build_plate(p: PlateParams) -> Plate:
    """Assemble bending stiffness and mass of the clamped plate."""
    mesh = MeshQuad.init_tensor(
        span_coordinates(p.span, p.elements_span, p.root_refinement, p.root_zone),
        chord_coordinates(p.chord, p.elements_chord, p.edge_zone),
    )
    basis = Basis(mesh, ElementRectBFS(), intorder=p.intorder)
    nu, rh = p.poisson, p.areal_density
    bending_per_E = p.thickness**3 / (12 * (1 - nu**2))

    @BilinearForm
    def bending(u, v, w):
        D = bending_per_E * youngs_modulus_field(p, w.x)
        return D * ((1 - nu) * ddot(dd(u), dd(v)) + nu * trace(dd(u)) * trace(dd(v)))

    @BilinearForm
    def mass(u, v, w):
        return rh * u * v

    K, M = asm(bending, basis), asm(mass, basis)
    root = basis.get_dofs(lambda x: np.isclose(x[0], 0.0)).all()
    return Plate(p, mesh, basis, K.tocsr(), M.tocsr(), basis.complement_dofs(root))


def factorise(A) -> sla.SuperLU:
    """Sparse LU of a symmetric positive definite FE matrix, ordered for symmetry.

    SuperLU's default column ordering (COLAMD, for unsymmetric matrices) fills the plate's
    stiffness twice as much as a minimum-degree ordering of A^T + A with diagonal pivots
    (symmetric mode), whose solves are 3-7 times faster here (``python
    benchmarks/wing_factorisation.py``). The solutions agree to round-off.
    """
    return sla.splu(
        sp.csc_matrix(A),
        permc_spec="MMD_AT_PLUS_A",
        diag_pivot_thresh=0.0,
        options={"SymmetricMode": True},
    )


def corner_operator(mesh: MeshQuad, corners: Basis, value) -> sp.csr_matrix:
    """Sparse map (nodes, DOFs of ``corners``) from a field to a derivative of it at the
    nodes: ``value(phi)`` (elements, 4) of each local basis function at the element corners,
    averaged at each node over the elements that meet there."""
    t = mesh.t  # (4, elements): corner k of element e is node t[k, e]
    counts = np.bincount(t.ravel(), minlength=mesh.p.shape[1])
    rows, cols, vals = [], [], []
    for i, phi in enumerate(corners.basis):
        v = value(phi)
        rows.append(t.T)
        cols.append(np.broadcast_to(corners.element_dofs[i][:, None], v.shape))
        vals.append(v / counts[t.T])
    A = sp.coo_matrix(
        (
            np.concatenate([v.ravel() for v in vals]),
            (np.concatenate([r.ravel() for r in rows]), np.concatenate([c.ravel() for c in cols])),
        ),
        shape=(mesh.p.shape[1], corners.N),
    )
    return A.tocsr()


def corner_basis(plate: Plate, element) -> Basis:
    """A basis of ``element`` on the plate's mesh evaluated at the element corners."""
    return Basis(plate.mesh, element, quadrature=(_CORNERS, np.full(4, 0.25)))


def bending_strain_operator(plate: Plate) -> sp.csr_matrix:
    """Sparse map (nodes, all DOFs) from w to the top-surface bending strain ``-(h/2) w_,xx``.

    Element values at the corners are averaged at each node.
    """
    h = plate.params.thickness
    cb = corner_basis(plate, ElementRectBFS())
    return corner_operator(plate.mesh, cb, lambda phi: -0.5 * h * phi[0].hess[0, 0])


def geometric_stiffness(plate: Plate, N: np.ndarray) -> sp.csr_matrix:
    """``K_G = int N_ij w_,i v_,j`` (all DOFs) for resultants N at the quadrature points."""

    @BilinearForm
    def geo(u, v, w):
        Ngu = np.einsum("ij...,j...->i...", w.N, grad(u))
        return np.einsum("i...,i...->...", Ngu, grad(v))

    return asm(geo, plate.basis, N=N).tocsr()


def transverse_loads(plate: Plate) -> tuple[np.ndarray, np.ndarray]:
    """Load vectors ``int rho h x v`` and ``int rho h y v`` (all DOFs, per unit cx, cy)."""
    rh = plate.params.areal_density

    @LinearForm
    def fx(v, w):
        return rh * w.x[0] * v

    @LinearForm
    def fy(v, w):
        return rh * w.x[1] * v

    return asm(fx, plate.basis), asm(fy, plate.basis)


def mirror_dofs(plate: Plate) -> tuple[np.ndarray, np.ndarray]:
    """Reflection y -> -y on the free DOFs: ``(R v)[i] = sign[i] * v[perm[i]]``.

    BFS DOFs per node are (w, w_x, w_y, w_xy); the reflection maps a node to its mirror
    image and flips the sign of the y-derivatives.
    """
    mesh, nd = plate.mesh, plate.basis.nodal_dofs  # nd: (4, nodes)
    mir = mirror_nodes(mesh.p[0], mesh.p[1])
    full_perm = np.empty(plate.basis.N, dtype=int)
    full_sign = np.empty(plate.basis.N)
    for row, sg in zip(range(4), (1.0, 1.0, -1.0, -1.0), strict=True):
        full_perm[nd[row]] = nd[row, mir]
        full_sign[nd[row]] = sg
    where = -np.ones(plate.basis.N, dtype=int)
    where[plate.free] = np.arange(plate.free.size)
    perm = where[full_perm[plate.free]]
    if np.any(perm < 0):
        raise ValueError("the constrained DOFs are not symmetric about y = 0")
    return perm, full_sign[plate.free]
