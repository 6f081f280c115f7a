"""Second-order terms of the reduced wing model: the tension of the deflection and the
geometric shortening (``wing.nonlinear: second_order``).

Linear theory keeps the tension of the undeformed plate in the bending and the in-plane
loads of the deflection in the membrane output only. Along the nominal flapping the
exact beam of :mod:`.beam` differs from it by about half the strain, and the
second-order strip of :mod:`.second_order_beam` shows which terms matter: the tension of
those loads, and the shortening of the deflected plate with its loads and its axial inertia.
Here they are, in two dimensions, on a deflection basis ``w ~ Phi xi`` (``xi = U^T eta``,
U the first POD vectors of the linear model's nominal and perturbed runs):

1. **Tension of the deflection's loads.** The membrane stress of the body forces ``rho h
   (k1 w' + k2 w, k3 w' + k4 w)`` (:mod:`.kinematics`) of the POD shapes (2r fields).
2. **Shortening.** The in-plane displacement ``u2`` of the quasi-static membrane under the
   von Karman prestrain ``(1/2) grad w grad w`` (root clamped), quadratic in xi: one field
   per pair p <= q of POD shapes, ``u2 = sum Q_pq U_pq`` with ``Q_pq = xi_p xi_q``. The
   membrane stress of its in-plane loads ``rho h (s1 u_x - s3 u_y + 2 Omega_z u_y' - u_x'',
   s2 u_y - s4 u_x - 2 Omega_z u_x' - u_y'')`` (centripetal, Euler, Coriolis and its own
   inertia), and its transverse loads ``rho h (cx u_x + cy u_y - k1 u_x' - k3 u_y')``.
   Its stretching stress (von Karman's ``C : (sym grad u2 + grad w grad w / 2)``) is left
   out: it vanishes for a cylindrical deflection, which shortens freely, and what the
   membrane mesh leaves of it at the root's bending layer (quadratic displacements against
   the square of a cubic slope) was as large as the strain itself and made the model
   unstable (measured while building this).

Every stress acts on the bending through its geometric stiffness. The stresses of each
group (1 and 2) are compressed to a few fields by a POD of their snapshots in the L2 norm
of the resultants (coefficients ``zeta = P c`` of the raw coefficients c). The stresses of
group 2 add to the membrane output strain (group 1's is already there, exactly); u2's
inertia makes the mass depend on xi, solved for xi'' per trajectory (r x r).
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from skfem import LinearForm, asm
from skfem.helpers import ddot, sym_grad

from .fe import Plate, geometric_stiffness
from .kinematics import Kinematics, deflection_loads, trajectory_scalars
from .membrane import Membrane

__all__ = [
    "NONLINEAR_MODELS",
    "SecondOrder",
    "SecondOrderParams",
    "SecondOrderSpec",
    "build_second_order",
    "linear_snapshots",
    "omega_z",
    "shortening_coefficients",
]
log = logging.getLogger(__name__)
#: ``linear``: linear theory; ``second_order``: with the terms of this module.
NONLINEAR_MODELS = ("linear", "second_order")
#: Raw coefficient blocks of group 2, per pair of POD shapes (module docstring).
GROUP2 = ("xx", "xy", "yx", "yy")


@dataclass(frozen=True)
class SecondOrderParams:
    """Sizes of the second-order terms.

    Attributes
    ----------
    pod_modes : int
        r, POD vectors of the deflection (r (r + 1) / 2 shortening fields).
    stress_tolerance : float
        Each group of stresses keeps the POD fields whose discarded share of the snapshots'
        squared L2 norm stays below this [-].
    """

    pod_modes: int = 6
    stress_tolerance: float = 1e-6

    def __post_init__(self):
        if self.pod_modes < 1:
            raise ValueError(f"pod_modes must be >= 1, got {self.pod_modes}")
        if not 0 < self.stress_tolerance < 1:
            raise ValueError(f"stress_tolerance must be in (0, 1), got {self.stress_tolerance}")


@dataclass(frozen=True)
class SecondOrderSpec:
    """What the second-order terms are built from: their sizes, and the nominal motion and
    time grid (a :class:`.setup.SimulationParams`) of the linear runs whose snapshots give
    the POD bases."""

    params: SecondOrderParams
    kinematics: Kinematics
    simulation: object


def omega_z(kin: Kinematics, t: float, rigid: np.ndarray, left: bool = False) -> np.ndarray:
    """Omega_z = omega cos(phi) (rad/s) of a batch with ``rigid = (dphidot, domega, phi)``
    (B, 3) at time t (s)."""
    _, om_n, _, _ = kin.rates(t, left)
    return (om_n + rigid[:, 1]) * np.cos(rigid[:, 2])


def linear_snapshots(model, spec: SecondOrderSpec) -> list[dict]:
    """Snapshots of the linear model ``model`` (a :class:`.model.WingModel`): runs of the
    nominal motion from the ramp's start to ``t_end``, and of the +-eps offsets on phidot and
    omega from t0 over the Gramian horizon, each a dict of ``eta``, ``etad`` (B, T, m), the
    load scalars ``s`` (B, T, 11), ``oz`` (B, T) and ``dt``; B = 1 for the nominal run and
    4 for the offsets (+phidot, -phidot, +omega, -omega)."""
    from .reduced import ReducedWing, perturbation_offsets, required_substeps
    from .setup import peak_centrifugal

    kin, sim = spec.kinematics, spec.simulation
    wing = ReducedWing(model, kin)
    substeps = required_substeps(model, sim, peak_centrifugal(kin))
    m, dt = wing.m, sim.dt

    def record(z, k_start, k_stop, keep_from, state_at=None):
        """The run from z at k_start to k_stop, kept from index keep_from, and its state
        at index ``state_at``."""
        rows, ts, at = [], [], z if state_at == k_start else None
        zero = np.zeros((z.shape[0], 2))
        for k in range(k_start, k_stop):
            z = wing.advance(z, k * dt, dt, substeps, zero)
            if k + 1 == state_at:
                at = z
            if k + 1 >= keep_from:
                rows.append(z)
                ts.append((k + 1) * dt)
        Z = np.stack(rows, axis=1)  # (B, T, size)
        s = np.stack(
            [trajectory_scalars(kin, t, Z[:, i, :3], zero, True)[0] for i, t in enumerate(ts)],
            axis=1,
        )
        oz = np.stack([omega_z(kin, t, Z[:, i, :3], True) for i, t in enumerate(ts)], axis=1)
        run = {"eta": Z[..., 3 : 3 + m], "etad": Z[..., 3 + m :], "s": s, "oz": oz, "dt": dt}
        return at, run

    k_ramp, k0 = int(np.ceil(kin.ramp_start / dt - 1e-9)), sim.index(sim.t0)
    z0, nominal = record(np.zeros((1, wing.size)), 0, sim.index(sim.t_end), k_ramp, k0)
    zp = np.repeat(z0, 4, axis=0)
    zp[:, :2] += perturbation_offsets(sim.eps)
    _, offsets = record(zp, k0, sim.index(sim.t0 + sim.t1), k0 + 1)
    return [nominal, offsets]


@dataclass
class SecondOrder:
    """The second-order terms of a reduced model (module docstring).

    Attributes
    ----------
    pod : (m, r) ndarray
        U, orthonormal: ``xi = U^T eta``.
    pairs : (n, 2) int ndarray
        The pairs p <= q of POD shapes.
    g1, g2 : (r1, m, m), (r2, m, m) ndarray
        Modal geometric stiffness of the compressed stress fields of groups 1 and 2.
    p1 : (r1, 2r) ndarray
        Their coefficients from ``c1 = [U^T px, U^T py]``.
    p2 : (r2, 4n) ndarray
        ... and from ``c2`` (blocks :data:`GROUP2` of n entries each).
    tx, ty : (n, m) ndarray
        Modal transverse loads of ``rho h (U_pq,x, 0)`` and ``(0, U_pq,y)`` per unit rate.
    strain : (nodes, r2) ndarray
        Spanwise membrane strain ``u_x,x`` of group 2's fields at the nodes.
    zeta_max : (r1 + r2,) ndarray
        The largest ``|zeta|`` of the snapshots (for the step-size bound).
    """

    pod: np.ndarray
    pairs: np.ndarray
    g1: np.ndarray
    p1: np.ndarray
    g2: np.ndarray
    p2: np.ndarray
    tx: np.ndarray
    ty: np.ndarray
    strain: np.ndarray
    zeta_max: np.ndarray

    @property
    def r(self) -> int:
        return self.pod.shape[1]

    @cached_property
    def _inertia_tensor(self) -> np.ndarray:
        """T (r2 r, r) with ``zeta2'' = (T xi) xi''``: the u2'' blocks' coefficients of
        ``xi_p'' xi_q + xi_p xi_q''`` gathered per (field, acceleration, deflection) index."""
        n, r = self.pairs.shape[0], self.r
        p, q = self.pairs.T
        P = -(self.p2[:, 0:n] + self.p2[:, 3 * n : 4 * n])  # (r2, n)
        T = np.zeros((P.shape[0], r, r))
        np.add.at(T, (slice(None), p, q), P)
        np.add.at(T, (slice(None), q, p), P)
        return T.reshape(-1, r)

    def inertia_map(self, xi):
        """d zeta2 / d xi'' (B, r2, r): the u2'' blocks' dependence on the acceleration."""
        return (xi @ self._inertia_tensor.T).reshape(xi.shape[0], -1, self.r)


def shortening_coefficients(pairs, xi, xid, s, oz, xidd=None):
    """Group 2's raw coefficients c2 (B, 4n), and Q, Q' (B, n), for the pairs (n, 2) of POD
    vectors, from xi, xi' (B, r), the load scalars s (B, 11) and Omega_z (B,); without
    ``xidd`` the u2'' blocks hold only the ``2 xi_p' xi_q'`` part of Q''."""
    p, q = pairs.T
    Q = xi[:, p] * xi[:, q]
    Qd = xid[:, p] * xi[:, q] + xi[:, p] * xid[:, q]
    Qdd = 2 * xid[:, p] * xid[:, q]
    if xidd is not None:
        Qdd = Qdd + xidd[:, p] * xi[:, q] + xi[:, p] * xidd[:, q]
    two_oz = 2 * oz[:, None]
    c = [s[:, 0:1] * Q - Qdd, -s[:, 2:3] * Q + two_oz * Qd, -s[:, 3:4] * Q - two_oz * Qd]
    c += [s[:, 1:2] * Q - Qdd]
    return np.concatenate(c, axis=1), Q, Qd


def _pod(snapshots: list[np.ndarray], r: int) -> tuple[np.ndarray, float]:
    """First r left singular vectors of the column-stacked snapshot groups (each scaled to
    unit Frobenius norm) and the share of the squared norm they leave out."""
    X = np.hstack([S / np.linalg.norm(S) for S in snapshots if np.linalg.norm(S) > 0])
    U, sv, _ = np.linalg.svd(X, full_matrices=False)
    return U[:, :r], float(np.sum(sv[r:] ** 2) / np.sum(sv**2))


def _compress(fields: np.ndarray, weights: np.ndarray, blocks: list, tol: float):
    """Stress POD: fields (F, P) sampled at quadrature points of weights (P,), blocks of
    snapshot coefficients (T_i, F), each scaled to unit norm of its stresses. Returns
    (P_map (k, F), combination (k, F), discarded share)."""
    gram = (fields * weights) @ fields.T
    lam, E = np.linalg.eigh(0.5 * (gram + gram.T))
    keep = lam > 1e-12 * lam.max()
    R = E[:, keep] * np.sqrt(lam[keep])  # gram = R R^T
    Y = [b @ R for b in blocks]
    Y = np.vstack([y / np.linalg.norm(y) for y in Y if np.linalg.norm(y) > 0])
    _, sv, Bt = np.linalg.svd(Y, full_matrices=False)
    share = np.cumsum(sv[::-1] ** 2)[::-1] / np.sum(sv**2)  # share[k]: left out keeping k
    k = int(np.argmax(np.append(share[1:], 0.0) < tol)) + 1
    B = Bt[:k].T
    G = (E[:, keep] / np.sqrt(lam[keep])) @ B  # the fields' combinations, gram-orthonormal
    return B.T @ R.T, G.T, float(share[k] if k < share.size else 0.0)


def build_second_order(
    fe: Plate, membrane: Membrane, V: np.ndarray, snapshots: dict, params: SecondOrderParams
) -> tuple[SecondOrder, dict]:
    """The terms of the module docstring on the Ritz basis V (free DOFs, m).

    Parameters
    ----------
    fe, membrane : the plate and its factorised membrane problem.
    V : (free DOFs, m) ndarray
    snapshots : dict
        From the linear model: ``eta``, ``etad`` (T, m) nominal, ``deta`` (T', m) list of
        perturbation differences, ``s`` (T, 11) load scalars and ``oz`` (T,) Omega_z of the
        nominal samples.
    params : SecondOrderParams

    Returns
    -------
    terms : SecondOrder
    info : dict
        The POD's and the compressions' discarded shares and sizes.
    """
    rh = fe.params.areal_density
    nominal, offsets = snapshots
    eta, etad = nominal["eta"][0], nominal["etad"][0]
    deta = offsets["eta"][0::2] - offsets["eta"][1::2]  # (2, T', m) per state
    U, pod_left = _pod([eta.T, etad.T, *[d.T for d in deta]], params.pod_modes)
    r = U.shape[1]
    Phi = np.zeros((fe.basis.N, r))
    Phi[fe.free] = V @ U
    mem, pb = membrane, fe.basis
    wq = np.asarray(pb.dx)  # (E, Q) quadrature weights

    def stress_vector(N):  # (2, 2, E, Q) -> the three resultants times sqrt(weights)
        return np.stack([N[0, 0], N[1, 1], np.sqrt(2) * N[0, 1]]).ravel()

    weights = np.tile(wq.ravel(), 3)

    def body_force_solution(bx, by):  # body force rho h (bx, by) at the quadrature points
        load = LinearForm(lambda v, w: rh * (w.bx * v[0] + w.by * v[1]))
        return mem.solve(asm(load, mem.basis, bx=bx, by=by)[mem.free])

    grads = [pb.interpolate(Phi[:, j]).grad for j in range(r)]  # (2, E, Q) each
    values = [np.asarray(pb.interpolate(Phi[:, j])) for j in range(r)]
    zero = np.zeros_like(values[0])
    # group 1: the body forces of the POD shapes
    u1 = [body_force_solution(values[j], zero) for j in range(r)]
    u1 += [body_force_solution(zero, values[j]) for j in range(r)]
    fields1 = np.array([stress_vector(mem.resultants(u)) for u in u1])
    # group 2: the von Karman shortening of each pair and its loads
    pairs = np.array([(p, q) for p in range(r) for q in range(p, r)])
    prestrain_form = LinearForm(lambda v, w: ddot(mem.resultant(w.e, w.x), sym_grad(v)))
    U2 = []
    for p, q in pairs:
        e = 0.5 * np.einsum("i...,j...->ij...", grads[p], grads[q])
        e = e if p == q else e + np.swapaxes(e, 0, 1)
        u = mem.solve(-asm(prestrain_form, mem.basis, e=e)[mem.free])
        full = np.zeros(mem.basis.N)
        full[mem.free] = u
        U2.append(full)
    disp = [np.asarray(mem.basis.interpolate(u)) for u in U2]  # (2, E, Q) each
    blocks = {"xx": [], "xy": [], "yx": [], "yy": []}
    for d in disp:
        blocks["xx"].append(body_force_solution(d[0], zero))
        blocks["xy"].append(body_force_solution(d[1], zero))
        blocks["yx"].append(body_force_solution(zero, d[0]))
        blocks["yy"].append(body_force_solution(zero, d[1]))
    fields2 = np.array([stress_vector(mem.resultants(u)) for b in GROUP2 for u in blocks[b]])

    # snapshot coefficients of both groups: the nominal run's, and the differences of the
    # offset runs (the stresses of the perturbations, cross terms with the nominal included)
    def coefficients(run):  # c1, c2 (B, T, .) of a run
        e, ed, sc = run["eta"], run["etad"], run["s"]
        xi, xid = e @ U, ed @ U
        px, py = deflection_loads(sc, e, ed)
        c1 = np.concatenate([px @ U, py @ U], axis=-1)
        xidd = np.gradient(xid, run["dt"], axis=1)
        B, T, _ = xi.shape
        c2 = shortening_coefficients(
            pairs,
            *(a.reshape(B * T, -1) for a in (xi, xid, sc)),
            run["oz"].ravel(),
            xidd.reshape(B * T, -1),
        )[0].reshape(B, T, -1)
        return c1, c2

    (n1,), (n2,) = coefficients(nominal)
    o1, o2 = coefficients(offsets)
    blocks1 = [n1, *(o1[0::2] - o1[1::2])]
    blocks2 = [n2, *(o2[0::2] - o2[1::2])]
    P1, comb1, left1 = _compress(fields1, weights, blocks1, params.stress_tolerance)
    P2, comb2, left2 = _compress(fields2, weights, blocks2, params.stress_tolerance)
    log.info(
        "second order: r = %d (POD leaves %.2e), r1 = %d, r2 = %d",
        r,
        pod_left,
        P1.shape[0],
        P2.shape[0],
    )

    def resultant_array(vec):  # inverse of stress_vector
        n00, n11, n01 = vec.reshape(3, *wq.shape)
        n01 = n01 / np.sqrt(2)
        return np.array([[n00, n01], [n01, n11]])

    def modal_geometric(comb, fields):
        out = []
        for c in comb:
            KG = fe.restrict(geometric_stiffness(fe, resultant_array(c @ fields)))
            G = V.T @ (KG @ V)
            out.append(0.5 * (G + G.T))
        return np.array(out)

    # transverse loads of u2 and the output strain of group 2
    def transverse(component):
        form = LinearForm(lambda v, w: rh * w.u * v)
        return np.array([V.T @ fe.restrict(asm(form, pb, u=d[component])) for d in disp])

    n = pairs.shape[0]
    raw_strain = np.column_stack([mem.strain_op @ u for b in GROUP2 for u in blocks[b]])
    terms = SecondOrder(
        pod=U,
        pairs=pairs,
        g1=modal_geometric(comb1, fields1),
        p1=P1,
        g2=modal_geometric(comb2, fields2),
        p2=P2,
        tx=transverse(0),
        ty=transverse(1),
        strain=raw_strain @ comb2.T,
        zeta_max=np.concatenate([np.abs(n1 @ P1.T).max(0), np.abs(n2 @ P2.T).max(0)]),
    )
    info = {
        "pod_modes": r,
        "pod_discarded": pod_left,
        "group1_fields": int(P1.shape[0]),
        "group1_discarded": left1,
        "group2_fields": int(P2.shape[0]),
        "group2_discarded": left2,
        "pairs": int(n),
    }
    return terms, info
