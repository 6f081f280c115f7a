"""Finite-element model of the wing: a clamped Kirchhoff plate, reduced to its natural modes.

Discretisation: scikit-fem's conforming (C1) Bogner--Fox--Schmit element
``ElementQuadBFS`` on a structured mesh of ``elements_span x elements_chord`` rectangles
over x in [-L, 0] (span, root at x = 0), y in [-c/2, c/2] (chord); the root edge is
clamped (w = w_x = w_y = w_xy = 0). Bending stiffness
``D int (1 - nu) w_,ij v_,ij + nu lap(w) lap(v)``, ``D = E h^3 / (12 (1 - nu^2))``; mass
``rho h int w v``; Rayleigh damping ``C = alpha M + beta K``.

The in-plane inertial loads (see :mod:`.kinematics`) load a quasi-static plane-stress
membrane problem (vector ``ElementQuad2`` on the same mesh and quadrature, root clamped);
its stress resultants ``N`` give the geometric stiffness ``int N_ij w_,i v_,j``. One
membrane solve per load field gives the four matrices ``K_G^(i)`` per unit load scalar.

Modal reduction: the first ``modes`` mass-normalised modes ``Phi`` of the unstressed plate;
``eta`` are modal coordinates (m sqrt(kg)). Strain output: spanwise normal strain on the top
surface ``eps_xx = -(h/2) w_,xx`` at the FE nodes, the element values at a node averaged.
"""

from __future__ import annotations

import logging
from dataclasses import asdict, dataclass

import numpy as np
import scipy.sparse.linalg as sla
import xarray as xr
from skfem import (
    Basis,
    BilinearForm,
    ElementQuad2,
    ElementQuadBFS,
    ElementVector,
    LinearForm,
    MeshQuad,
    asm,
)
from skfem.helpers import dd, ddot, eye, grad, sym_grad, trace

from .maps import mirror_nodes

__all__ = ["PlateParams", "WingModel", "build_plate", "build_wing_model"]
log = logging.getLogger(__name__)

#: The load fields, in the order of the load scalars (see kinematics.load_scalars).
LOADS = ("s1", "s2", "s3", "s4")


@dataclass(frozen=True)
class PlateParams:
    """Plate geometry, material and discretisation (SI units).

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
        nu (-).
    density : float
        rho (kg/m^3).
    alpha : float
        Rayleigh mass-proportional damping (1/s).
    beta : float
        Rayleigh stiffness-proportional damping (s).
    elements_span, elements_chord : int
        Mesh size.
    modes : int
        Vectors per tension level of the reduction basis (see :func:`reduction_basis`).
    tension_levels : tuple of float
        Centrifugal load levels sigma (rad^2/s^2) whose stressed modes span the basis;
        ``(0.0,)`` gives the classical basis of unstressed natural modes.
    static_vectors : bool
        Add the static responses to the two transverse load fields at every level.
    intorder : int
        Quadrature order (exact for the bicubic products up to degree 6; 8 by default).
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
    modes: int
    tension_levels: tuple = (0.0,)
    static_vectors: bool = False
    intorder: int = 8

    def __post_init__(self):
        for name in ("span", "chord", "thickness", "youngs_modulus", "density"):
            if not getattr(self, name) > 0:
                raise ValueError(f"plate parameter {name} must be > 0, got {getattr(self, name)}")
        if not -1.0 < self.poisson < 0.5:
            raise ValueError(f"Poisson's ratio must be in (-1, 0.5), got {self.poisson}")
        if self.alpha < 0 or self.beta < 0:
            raise ValueError("Rayleigh damping coefficients must be >= 0")
        if min(self.elements_span, self.elements_chord, self.modes) < 1:
            raise ValueError("elements_span, elements_chord and modes must be >= 1")
        object.__setattr__(self, "tension_levels", tuple(float(v) for v in self.tension_levels))
        if not self.tension_levels or min(self.tension_levels) < 0:
            raise ValueError("tension_levels must be a non-empty list of values >= 0")

    @property
    def flexural_rigidity(self) -> float:
        """D = E h^3 / (12 (1 - nu^2)) (N m)."""
        return self.youngs_modulus * self.thickness**3 / (12 * (1 - self.poisson**2))

    @property
    def areal_density(self) -> float:
        """rho h (kg/m^2)."""
        return self.density * self.thickness


@dataclass
class Plate:
    """Assembled FE matrices of the unstressed plate (free DOFs only) and its bases."""

    params: PlateParams
    mesh: MeshQuad
    basis: Basis
    K: object
    M: object
    free: np.ndarray


def build_plate(p: PlateParams) -> Plate:
    """Assemble bending stiffness and mass of the clamped plate."""
    L, c = p.span, p.chord
    mesh = MeshQuad.init_tensor(
        np.linspace(-L, 0.0, p.elements_span + 1), np.linspace(-c / 2, c / 2, p.elements_chord + 1)
    )
    basis = Basis(mesh, ElementQuadBFS(), intorder=p.intorder)
    D, nu, rh = p.flexural_rigidity, p.poisson, p.areal_density

    @BilinearForm
    def bending(u, v, w):
        return D * ((1 - nu) * ddot(dd(u), dd(v)) + nu * trace(dd(u)) * trace(dd(v)))

    @BilinearForm
    def mass(u, v, w):
        return rh * u * v

    K, M = asm(bending, basis), asm(mass, basis)
    root = basis.get_dofs(lambda x: np.isclose(x[0], 0.0)).all()
    return Plate(p, mesh, basis, K, M, basis.complement_dofs(root))


def natural_modes(plate: Plate, k: int, extra=None):
    """Lowest ``k`` circular frequencies (rad/s) and mass-normalised modes (free DOFs).

    ``extra`` is an optional sparse matrix added to the stiffness (e.g. a stressed state).
    """
    free = plate.free
    Kf, Mf = plate.K[free][:, free], plate.M[free][:, free]
    if extra is not None:
        Kf = Kf + extra
    # a fixed start vector: ARPACK's default one is random, which makes the modes (and all
    # results) differ in the last digits from run to run
    v0 = np.cos(np.arange(Kf.shape[0]) * 0.7) + 1.0
    lam, X = sla.eigsh(Kf.tocsc(), k=k, M=Mf, sigma=0.0, which="LM", v0=v0)
    order = np.argsort(lam)
    lam, X = lam[order], X[:, order]
    X /= np.sqrt(np.einsum("ij,ij->j", X, Mf @ X))
    # fix the sign of each mode: its largest entry is positive
    X *= np.sign(X[np.argmax(np.abs(X), axis=0), np.arange(X.shape[1])])
    return np.sqrt(np.clip(lam, 0.0, None)), X


def membrane_resultants(plate: Plate) -> dict[str, np.ndarray]:
    """Membrane stress resultants N (N/m per unit load scalar) at the plate's quadrature points.

    Returns a dict ``{"s1": N, ...}`` with ``N`` of shape (2, 2, elements, points).
    """
    p = plate.params
    E, nu, h, rh = p.youngs_modulus, p.poisson, p.thickness, p.areal_density
    mb = Basis(plate.mesh, ElementVector(ElementQuad2()), quadrature=plate.basis.quadrature)
    A = E * h / (1 - nu**2)

    def resultant(eps):
        return A * ((1 - nu) * eps + nu * eye(trace(eps), 2))

    @BilinearForm
    def membrane(u, v, w):
        return ddot(resultant(sym_grad(u)), sym_grad(v))

    fields = {
        "s1": lambda x: (x[0], 0 * x[0]),
        "s2": lambda x: (0 * x[0], x[1]),
        "s3": lambda x: (-x[1], 0 * x[0]),
        "s4": lambda x: (0 * x[0], -x[0]),
    }
    Km = asm(membrane, mb)
    root = mb.get_dofs(lambda x: np.isclose(x[0], 0.0)).all()
    free = mb.complement_dofs(root)
    lu = sla.splu(Km[free][:, free].tocsc())
    out = {}
    for name, field in fields.items():

        @LinearForm
        def load(v, w, field=field):
            bx, by = field(w.x)
            return rh * (bx * v[0] + by * v[1])

        f = asm(load, mb)
        u = np.zeros(mb.N)
        u[free] = lu.solve(f[free])
        out[name] = resultant(sym_grad(mb.interpolate(u)))
    return out


def geometric_stiffness(plate: Plate, N: np.ndarray):
    """``K_G = int N_ij w_,i v_,j`` for resultants N at the plate's quadrature points."""

    @BilinearForm
    def geo(u, v, w):
        Ngu = np.einsum("ij...,j...->i...", w.N, grad(u))
        return np.einsum("i...,i...->...", Ngu, grad(v))

    return asm(geo, plate.basis, N=N)


def transverse_loads(plate: Plate):
    """Load vectors ``int rho h x v`` and ``int rho h y v`` (per unit cx, cy)."""
    rh = plate.params.areal_density

    @LinearForm
    def fx(v, w):
        return rh * w.x[0] * v

    @LinearForm
    def fy(v, w):
        return rh * w.x[1] * v

    return asm(fx, plate.basis), asm(fy, plate.basis)


def nodal_strain_shapes(plate: Plate, X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Top-surface strain ``-(h/2) w_,xx`` of each mode at the mesh nodes (element average).

    Returns ``(S, counts)``: S of shape (nodes, modes), and how many elements meet at each
    node.
    """
    mesh, h = plate.mesh, plate.params.thickness
    corners = np.array([[0.0, 1.0, 1.0, 0.0], [0.0, 0.0, 1.0, 1.0]])
    cb = Basis(mesh, ElementQuadBFS(), quadrature=(corners, np.full(4, 0.25)))
    xq = np.asarray(cb.global_coordinates())  # (2, elements, 4)
    # the mesh node at each evaluation point
    p = mesh.p
    dx = plate.params.span / plate.params.elements_span
    dy = plate.params.chord / plate.params.elements_chord

    def key(x, y):
        ix = np.rint((x + plate.params.span) / dx).astype(np.int64)
        iy = np.rint((y + plate.params.chord / 2) / dy).astype(np.int64)
        return ix * (plate.params.elements_chord + 1) + iy

    lookup = {k: i for i, k in enumerate(key(p[0], p[1]))}
    node = np.vectorize(lookup.__getitem__)(key(xq[0], xq[1]))
    counts = np.bincount(node.ravel(), minlength=p.shape[1])
    S = np.zeros((p.shape[1], X.shape[1]))
    full = np.zeros(plate.basis.N)
    for j in range(X.shape[1]):
        full[plate.free] = X[:, j]
        wxx = cb.interpolate(full).hess[0, 0]  # (elements, 4)
        np.add.at(S[:, j], node.ravel(), -0.5 * h * wxx.ravel())
    return S / counts[:, None], counts


@dataclass
class WingModel:
    """The reduced (modal) wing model: everything needed to simulate and observe it.

    Attributes
    ----------
    params : PlateParams
    omega0 : (m,) ndarray
        Natural circular frequencies of the unstressed plate (rad/s).
    x, y : (nodes,) ndarray
        Node coordinates (m).
    strain_shapes : (nodes, m) ndarray
        Top-surface spanwise strain per unit modal coordinate.
    G : (4, m, m) ndarray
        Modal geometric stiffness per unit load scalar s1..s4 (1/s^2 per (rad/s)^2).
    fx, fy : (m,) ndarray
        Modal transverse loads per unit cx, cy.
    damping : (m,) ndarray
        Modal damping ``alpha + beta omega0^2`` (1/s).
    natural_omega : (k,) ndarray
        The lowest natural circular frequencies of the unstressed plate (rad/s).

    ``omega0`` are the Ritz frequencies of the basis (the reduced stiffness is
    ``diag(omega0^2)``); they equal the natural frequencies for a basis of natural modes.
    """

    params: PlateParams
    omega0: np.ndarray
    x: np.ndarray
    y: np.ndarray
    strain_shapes: np.ndarray
    G: np.ndarray
    fx: np.ndarray
    fy: np.ndarray
    damping: np.ndarray
    natural_omega: np.ndarray

    @property
    def modes(self) -> int:
        return self.omega0.size

    def truncated(self, m: int) -> WingModel:
        """The same model with only the first ``m`` modes."""
        if not 1 <= m <= self.modes:
            raise ValueError(f"cannot keep {m} of {self.modes} modes")
        return WingModel(
            self.params,
            self.omega0[:m],
            self.x,
            self.y,
            self.strain_shapes[:, :m],
            self.G[:, :m, :m],
            self.fx[:m],
            self.fy[:m],
            self.damping[:m],
            self.natural_omega,
        )

    def to_dataset(self) -> xr.Dataset:
        """The model as an xarray Dataset (for ``results/wing/model.nc``)."""
        ds = xr.Dataset(
            {
                "omega0": (
                    ("mode",),
                    self.omega0,
                    {"units": "rad/s", "long_name": "Ritz circular frequencies of the basis"},
                ),
                "x": (("node",), self.x, {"units": "m", "long_name": "spanwise coordinate"}),
                "y": (("node",), self.y, {"units": "m", "long_name": "chordwise coordinate"}),
                "strain_shapes": (
                    ("node", "mode"),
                    self.strain_shapes,
                    {
                        "units": "1/(m sqrt(kg))",
                        "long_name": "top-surface eps_xx per modal coordinate",
                    },
                ),
                "G": (
                    ("load", "mode", "mode_2"),
                    self.G,
                    {"long_name": "modal geometric stiffness per unit load scalar"},
                ),
                "fx": (("mode",), self.fx, {"long_name": "modal load per unit cx"}),
                "fy": (("mode",), self.fy, {"long_name": "modal load per unit cy"}),
                "damping": (("mode",), self.damping, {"units": "1/s"}),
                "natural_frequency": (
                    ("natural_mode",),
                    self.natural_omega / (2 * np.pi),
                    {"units": "Hz", "long_name": "natural frequencies of the unstressed plate"},
                ),
            },
            coords={
                "mode": np.arange(self.modes),
                "node": np.arange(self.x.size),
                "load": list(LOADS),
            },
        )
        ds.attrs.update({f"plate_{k}": v for k, v in asdict(self.params).items()})
        return ds

    @classmethod
    def from_dataset(cls, ds: xr.Dataset) -> WingModel:
        """Inverse of :meth:`to_dataset`."""
        kw = {k: ds.attrs[f"plate_{k}"] for k in PlateParams.__dataclass_fields__}
        for k in ("elements_span", "elements_chord", "modes", "intorder"):
            kw[k] = int(kw[k])
        for k in ("span", "chord", "thickness", "youngs_modulus", "poisson", "density"):
            kw[k] = float(kw[k])
        kw["alpha"], kw["beta"] = float(kw["alpha"]), float(kw["beta"])
        kw["tension_levels"] = tuple(float(v) for v in np.atleast_1d(kw["tension_levels"]))
        kw["static_vectors"] = bool(kw["static_vectors"])
        return cls(
            PlateParams(**kw),
            ds["omega0"].values,
            ds["x"].values,
            ds["y"].values,
            ds["strain_shapes"].values,
            ds["G"].values,
            ds["fx"].values,
            ds["fy"].values,
            ds["damping"].values,
            2 * np.pi * ds["natural_frequency"].values,
        )


def reduction_basis(plate: Plate, p: PlateParams, KG1, Fx, Fy) -> np.ndarray:
    """Ritz basis spanning stressed modes at several centrifugal load levels.

    At each level sigma of ``params.tension_levels`` the plate's stiffness under a steady
    centrifugal load, ``K + sigma (K_G^(1) - M)`` (spanwise tension and the softening term,
    the dominant and strongly time-varying part of the flapping loads), gives its lowest
    ``params.modes`` modes and, if ``static_vectors``, its static responses to the
    transverse load fields. The union is M-orthonormalised and rotated to diagonalise the
    unstressed stiffness (Ritz vectors). With ``tension_levels = (0,)`` and no static
    vectors these are the natural modes.

    Why: under flapping the membrane tension dominates the bending stiffness by three
    orders of magnitude and changes twice per wingbeat; its bending boundary layer at the
    root (width sqrt(D / N), about 1 mm) and the quasi-static tilt of the tensioned plate
    are poorly spanned by unstressed modes (the strain converges slowly with their number),
    but are spanned by the stressed modes.
    """
    free = plate.free
    Mf = plate.M[free][:, free]
    Kf = plate.K[free][:, free]
    vecs = []
    for sigma in p.tension_levels:
        log.info("basis: %d stressed modes at sigma = %.4g rad^2/s^2", p.modes, sigma)
        extra = sigma * (KG1 - Mf) if sigma else None
        _, X = natural_modes(plate, p.modes, extra)
        vecs.append(X)
        if p.static_vectors:
            A = Kf + extra if extra is not None else Kf
            lu = sla.splu(A.tocsc())
            vecs.append(np.column_stack([lu.solve(Fx), lu.solve(Fy)]))
    V = np.hstack(vecs)
    # Split by parity about y = 0 so that the reduced model keeps the plate's symmetry
    # exactly (a symmetric load then gives an exactly symmetric response).
    perm, sign = mirror_dofs(plate)
    mirrored = sign[:, None] * V[perm]
    blocks = []
    for part in (0.5 * (V + mirrored), 0.5 * (V - mirrored)):
        gram = part.T @ (Mf @ part)
        lam, U = np.linalg.eigh(0.5 * (gram + gram.T))
        keep = lam > 1e-10 * lam.max()
        part = part @ (U[:, keep] / np.sqrt(lam[keep]))
        Kr = part.T @ (Kf @ part)
        lam, Q = np.linalg.eigh(0.5 * (Kr + Kr.T))
        blocks.append((lam, part @ Q))
    lam = np.concatenate([b[0] for b in blocks])
    V = np.hstack([b[1] for b in blocks])[:, np.argsort(lam, kind="stable")]
    V *= np.sign(V[np.argmax(np.abs(V), axis=0), np.arange(V.shape[1])])
    return V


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


def build_wing_model(p: PlateParams, plate: Plate | None = None, report_modes: int = 10):
    """Assemble, solve the membrane problems and reduce onto :func:`reduction_basis`."""
    plate = build_plate(p) if plate is None else plate
    mesh_keys = (
        "span",
        "chord",
        "thickness",
        "youngs_modulus",
        "poisson",
        "density",
        "elements_span",
        "elements_chord",
        "intorder",
    )
    if any(getattr(plate.params, k) != getattr(p, k) for k in mesh_keys):
        raise ValueError("the given plate was assembled with other parameters than p")
    free = plate.free
    KG = [
        geometric_stiffness(plate, N)[free][:, free] for N in membrane_resultants(plate).values()
    ]
    Fx, Fy = (f[free] for f in transverse_loads(plate))
    natural, _ = natural_modes(plate, report_modes)
    V = reduction_basis(plate, p, KG[0], Fx, Fy)
    Kr = V.T @ (plate.K[free][:, free] @ V)
    omega = np.sqrt(np.clip(np.diag(Kr), 0.0, None))
    G = np.stack([V.T @ (A @ V) for A in KG])
    G = 0.5 * (G + G.transpose(0, 2, 1))
    S, _ = nodal_strain_shapes(plate, V)
    return WingModel(
        p,
        omega,
        plate.mesh.p[0].copy(),
        plate.mesh.p[1].copy(),
        S,
        G,
        V.T @ Fx,
        V.T @ Fy,
        p.alpha + p.beta * omega**2,
        natural,
    )
