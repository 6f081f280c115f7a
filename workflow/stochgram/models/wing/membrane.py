"""The wing plate's quasi-static plane-stress membrane: the in-plane inertial loads.

Vector ``ElementQuad2`` on the plate's mesh and quadrature, root clamped, factorised once
(:class:`Membrane`). :func:`membrane_fields` solves it for the loads of the undeformed plate
(one field per load scalar s1..s4 of :mod:`.kinematics`), whose stress resultants give the
geometric stiffness (:func:`.fe.geometric_stiffness`) and whose spanwise strain ``u_x,x`` is
the membrane part of the output. :class:`DeflectionMembrane` solves it for the loads
proportional to the deflection (Coriolis, Euler and centripetal accelerations of a deflected
point, k1..k4), linear in ``w`` and ``w'``: in linear theory they change the membrane strain
only (their stresses act on the deflection at second order).
"""

from __future__ import annotations

import copy

import numpy as np
import scipy.sparse as sp
from skfem import Basis, BilinearForm, ElementQuad2, ElementVector, LinearForm, asm
from skfem.helpers import ddot, eye, sym_grad, trace

from .fe import Plate, corner_basis, corner_operator, factorise, youngs_modulus_field

__all__ = ["MEMBRANE_FIELDS", "DeflectionMembrane", "Membrane", "membrane_fields"]


#: In-plane body-force fields per unit load scalar (per unit rho h): s1 (x, 0), s2 (0, y),
#: s3 (-y, 0), s4 (0, -x); see :mod:`.kinematics`.
MEMBRANE_FIELDS = {
    "s1": lambda x: (x[0], 0 * x[0]),
    "s2": lambda x: (0 * x[0], x[1]),
    "s3": lambda x: (-x[1], 0 * x[0]),
    "s4": lambda x: (0 * x[0], -x[0]),
}


class Membrane:
    """The plate's quasi-static plane-stress membrane problem, factorised once.

    Vector ``ElementQuad2`` on the plate's mesh and quadrature, root clamped; the
    stiffness ``int N(u) : sym grad v`` with ``N = E h / (1 - nu^2) ((1 - nu) eps + nu tr(eps)
    I)`` and E the plate's (graded) Young's modulus.

    Attributes
    ----------
    basis : skfem.Basis
        The membrane basis (all DOFs).
    free : ndarray
        Its DOFs off the root.
    strain_op : sparse (nodes, free DOFs)
        Spanwise strain ``u_x,x`` at the nodes (corner values averaged).
    """

    def __init__(self, plate: Plate):
        p = plate.params
        element = ElementVector(ElementQuad2())
        self.plate = plate
        self.basis = Basis(plate.mesh, element, quadrature=plate.basis.quadrature)
        self._stiffness_per_E = p.thickness / (1 - p.poisson**2)
        Km = asm(BilinearForm(self._form), self.basis)
        root = self.basis.get_dofs(lambda x: np.isclose(x[0], 0.0)).all()
        self.free = self.basis.complement_dofs(root)
        self.lu = factorise(Km[self.free][:, self.free])
        corners = corner_basis(plate, element)
        self.strain_op = corner_operator(plate.mesh, corners, lambda phi: phi[0].grad[0, 0])[
            :, self.free
        ].tocsr()

    def resultant(self, eps, x):
        """Stress resultants N (N/m) of the membrane strain eps at points x (m)."""
        nu = self.plate.params.poisson
        A = self._stiffness_per_E * youngs_modulus_field(self.plate.params, x)
        return A * ((1 - nu) * eps + nu * eye(trace(eps), 2))

    def _form(self, u, v, w):
        return ddot(self.resultant(sym_grad(u), w.x), sym_grad(v))

    def solve(self, f: np.ndarray) -> np.ndarray:
        """Displacements on the free DOFs (free, ...) for loads f on them (free, ...)."""
        return self.lu.solve(np.asarray(f, dtype=float))

    def resultants(self, u_free: np.ndarray) -> np.ndarray:
        """Stress resultants N (2, 2, elements, points) (N/m) at the quadrature points."""
        u = np.zeros(self.basis.N)
        u[self.free] = u_free
        x = np.asarray(self.basis.global_coordinates())
        return self.resultant(sym_grad(self.basis.interpolate(u)), x)


def membrane_fields(plate: Plate, fields: dict | None = None, membrane: Membrane | None = None):
    """Quasi-static plane-stress membrane solutions, one per in-plane load field.

    Parameters
    ----------
    plate : Plate
    fields : dict, optional
        ``{name: b}`` with ``b(x) -> (bx, by)`` the body force per unit ``rho h`` at points
        x (2, ...); the four fields of :data:`MEMBRANE_FIELDS` by default.
    membrane : Membrane, optional
        The plate's factorised membrane problem, to reuse.

    Returns
    -------
    resultants : dict
        ``{name: N}``: stress resultants N (N/m per unit load scalar) of shape
        (2, 2, elements, points) at the plate's quadrature points.
    strain : (nodes, len(fields)) ndarray
        Spanwise membrane strain ``u_x,x`` at the nodes per unit load scalar (s^2/rad^2 for
        the default fields).
    """
    fields = MEMBRANE_FIELDS if fields is None else fields
    mem = Membrane(plate) if membrane is None else membrane
    rh = plate.params.areal_density
    resultants, strain = {}, []
    for name, field in fields.items():

        @LinearForm
        def load(v, w, field=field):
            bx, by = field(w.x)
            return rh * (bx * v[0] + by * v[1])

        u = mem.solve(asm(load, mem.basis)[mem.free])
        resultants[name] = mem.resultants(u)
        strain.append(mem.strain_op @ u)
    return resultants, np.column_stack(strain)


class DeflectionMembrane:
    """Membrane strain of in-plane body forces shaped like transverse fields of the plate.

    The in-plane inertial loads of a deflected point are ``rho h (f_x, f_y)`` with ``f_x``,
    ``f_y`` linear combinations of ``w`` and ``w'`` (:func:`.kinematics.load_scalars`,
    k1..k4). For fields given by their coefficients on the plate's free (BFS) DOFs,
    :meth:`strain` solves the membrane problem with the consistent loads
    ``int rho h (f_x v_x + f_y v_y)`` and returns the spanwise strain at the nodes.
    """

    def __init__(self, plate: Plate, membrane: Membrane | None = None):
        self.membrane = Membrane(plate) if membrane is None else membrane
        rh = plate.params.areal_density
        mem = self.membrane

        def coupling(component):
            form = BilinearForm(lambda u, v, w: rh * u * v[component])
            return asm(form, plate.basis, mem.basis)[mem.free][:, plate.free].tocsr()

        self.coupling = (coupling(0), coupling(1))

    def in_dofs(self, order: np.ndarray, scale: np.ndarray) -> DeflectionMembrane:
        """The same operator for fields given on reordered, scaled free DOFs: entry i holds
        the coefficient of free DOF ``order[i]`` divided by ``scale[i]``."""
        out = copy.copy(self)
        out.coupling = tuple((C[:, order] @ sp.diags(scale)).tocsr() for C in self.coupling)
        return out

    def strain(self, fx: np.ndarray | None, fy: np.ndarray | None) -> np.ndarray:
        """Spanwise membrane strain (nodes, ...) for the body force ``rho h (f_x, f_y)`` whose
        fields have the coefficients fx, fy (free plate DOFs, ...); None is a zero field."""
        loads = [C @ f for C, f in zip(self.coupling, (fx, fy), strict=True) if f is not None]
        if not loads:
            raise ValueError("need at least one of fx, fy")
        mem = self.membrane
        return mem.strain_op @ mem.solve(sum(loads))
