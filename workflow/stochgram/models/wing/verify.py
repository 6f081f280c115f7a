"""Verification of the wing model against closed-form and literature values, and checks of
the paper's qualitative claims on the maps (results/wing/verification.json)."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import scipy.linalg as sl
import xarray as xr
from scipy.stats import spearmanr

from ...geometry import mirror_nodes, tensor_grid
from .fe import (
    PlateParams,
    build_plate,
    geometric_stiffness,
    youngs_modulus_field,
)
from .membrane import membrane_fields
from .modes import natural_modes

__all__ = [
    "REFERENCE_LAMBDA",
    "SOUTHWELL_K1",
    "beam_frequencies",
    "claims",
    "frequencies",
    "graded_strip",
    "graded_strip_check",
    "southwell",
]

#: Nondimensional frequencies omega L^2 sqrt(rho h / D) of a clamped-free-free-free plate of
#: aspect ratio span/chord = 2, nu = 0.35 (converged Ritz solution).
REFERENCE_LAMBDA = (3.409, 14.34, 21.20, 46.88, 59.52)
#: First-mode Southwell coefficient of a uniform cantilever spinning about its root.
SOUTHWELL_K1 = 1.193


def _lambda(plate, k=5):
    p = plate.params
    omega, _ = natural_modes(plate, k)
    return omega * p.span**2 * np.sqrt(p.areal_density / p.flexural_rigidity)


def frequencies(p: PlateParams, refine: int = 2) -> dict:
    """Nondimensional frequencies vs the reference, and their change on a mesh ``refine``
    times finer."""
    lam = _lambda(build_plate(p))
    fine = replace(
        p, elements_span=refine * p.elements_span, elements_chord=refine * p.elements_chord
    )
    lam_fine = _lambda(build_plate(fine))
    ref = np.array(REFERENCE_LAMBDA)
    return {
        "lambda": lam.tolist(),
        "reference": ref.tolist(),
        "rel_error": (lam / ref - 1).tolist(),
        "lambda_refined_mesh": lam_fine.tolist(),
        "mesh_change": (lam / lam_fine - 1).tolist(),
        "frequency_hz": (
            lam / p.span**2 * np.sqrt(p.flexural_rigidity / p.areal_density) / (2 * np.pi)
        ).tolist(),
    }


def southwell(p: PlateParams) -> dict:
    """First-order frequency shift of mode 1 under a steady spin about the root chord axis.

    For Omega = Omega e_y the load scalars are s1 = s5 = Omega^2, the rest zero, so
    d(omega_1^2)/d(Omega^2) = phi_1^T K_G^(1) phi_1 - 1 (mass-normalised phi_1): the
    tension part is the Southwell coefficient K1, the -1 the centrifugal softening of a
    deflection normal to the spin axis.
    """
    plate = build_plate(p)
    _, X = natural_modes(plate, 1)
    N1 = membrane_fields(plate)[0]["s1"]
    KG1 = plate.restrict(geometric_stiffness(plate, N1))
    k1 = float(X[:, 0] @ (KG1 @ X[:, 0]))
    return {
        "K1": k1,
        "reference": SOUTHWELL_K1,
        "rel_error": k1 / SOUTHWELL_K1 - 1,
        "net_shift_coefficient": k1 - 1.0,
    }


def beam_frequencies(EI, rho_a, length: float, k: int = 3, points: int = 28) -> np.ndarray:
    """Lowest k circular frequencies (rad/s) of a clamped-free Euler-Bernoulli beam.

    Solves ``(EI(s) w'')'' = rho_a(s) omega^2 w`` on s in [0, L] (clamped at s = 0: w = w' =
    0; free at s = L: EI w'' = (EI w'')' = 0) by Chebyshev collocation on ``points + 1``
    nodes: the boundary conditions replace the equations at the two nodes next to each end
    and the finite generalised eigenvalues are the omega^2. Independent of the plate's FE
    (used to verify it); ``EI(s)`` (N m^2) and ``rho_a(s)`` (kg/m) are callables. The
    collocation converges spectrally (24 and 32 nodes agree to 1e-8 on a strip graded by two
    orders of magnitude) while its round-off grows as ``points^8``: above about 36 nodes the
    graded case loses digits, hence 28.
    """
    n = int(points)
    x = np.cos(np.pi * np.arange(n + 1) / n)  # from +1 to -1
    c = np.r_[2.0, np.ones(n - 1), 2.0] * (-1.0) ** np.arange(n + 1)
    dx = x[:, None] - x[None, :]
    D = np.outer(c, 1 / c) / (dx + np.eye(n + 1))
    D -= np.diag(D.sum(axis=1))
    s = 0.5 * length * (1.0 - x)  # s = 0 at x = +1 (index 0), s = L at index n
    D1 = -2.0 / length * D
    D2 = D1 @ D1
    bend = np.diag(EI(s)) @ D2  # EI w''
    A = D2 @ bend
    B = np.diag(rho_a(s))
    rows = {0: np.eye(n + 1)[0], 1: D1[0], n: bend[n], n - 1: (D1 @ bend)[n]}
    for i, row in rows.items():
        A[i], B[i] = row, 0.0
    lam = sl.eig(A, B, right=False)
    lam = np.sort(lam[np.isfinite(lam) & (np.abs(lam.imag) < 1e-8 * np.abs(lam))].real)
    return np.sqrt(lam[lam > 0][:k])


def graded_strip(p: PlateParams, k: int = 3, modes: int = 8) -> dict:
    """The plate's lowest k bending frequencies against :func:`beam_frequencies`.

    ``p`` is a narrow strip with ``poisson = 0`` and a spanwise gradient only
    (``stiffness_chord_share = 0``): then w = w(x) solves the plate equations exactly and the
    plate's bending modes are those of the beam with ``EI = E(x) c h^3 / 12``. The modes
    even in y are the bending ones (the odd ones twist).
    """
    if p.poisson != 0 or (p.stiffness_orders and p.stiffness_chord_share):
        raise ValueError("graded_strip needs poisson = 0 and no chordwise gradient")
    plate = build_plate(p)
    omega, X = natural_modes(plate, modes)
    w = np.zeros((plate.basis.N, modes))
    w[plate.free] = X
    nodal = w[plate.basis.nodal_dofs[0]]  # deflection at the nodes
    y = plate.mesh.p[1]
    top, bottom = nodal[np.isclose(y, y.max())], nodal[np.isclose(y, y.min())]
    even = np.linalg.norm(top - bottom, axis=0) < 1e-6 * np.linalg.norm(top + bottom, axis=0)
    fe = omega[even][:k]
    b, h = p.chord, p.thickness

    def EI(s):
        return youngs_modulus_field(p, np.stack([-s, 0 * s])) * b * h**3 / 12

    beam = beam_frequencies(EI, lambda s: p.density * b * h + 0 * s, p.span, k)
    return {
        "fe_hz": (fe / (2 * np.pi)).tolist(),
        "beam_hz": (beam / (2 * np.pi)).tolist(),
        "rel_error": (fe / beam - 1).tolist(),
        "stiffness_orders": p.stiffness_orders,
    }


def graded_strip_check(p: PlateParams, orders: float = 2.0) -> dict:
    """:func:`graded_strip` for a strip of the plate's span, thickness, modulus and density
    (chord c/5, nu = 0, 40 x 2 elements), uniform and graded by ``orders`` (the plate's own
    gradient if it has one) along the span."""
    strip = replace(
        p,
        chord=p.chord / 5,
        poisson=0.0,
        elements_span=40,
        elements_chord=2,
        root_refinement=0,
        root_zone=0,
        edge_zone=0,
        stiffness_chord_share=0.0,
    )
    g = p.stiffness_orders or orders
    return {
        "uniform": graded_strip(replace(strip, stiffness_orders=0.0)),
        "graded": graded_strip(replace(strip, stiffness_orders=g)),
    }


def claims(maps: xr.Dataset) -> dict:
    """The paper's qualitative claims on Fig. 4, as numbers.

    - nu grows almost monotonically from root to tip: Spearman correlation of the
      chord-averaged log mean nu with the distance from the root, and the fraction of
      spanwise steps in which it grows.
    - kappa has two separate regions of more balanced eigenvalues: the number of separate
      spanwise intervals where the chord-averaged mean kappa is in its lowest quartile.
    - the maps are asymmetric about the x axis: ||v(y) - v(-y)|| / ||v(y) + v(-y)|| of log10
      of each map.
    """
    x, y = maps["x"].values, maps["y"].values
    xs, _, col, _ = tensor_grid(x, y)

    def chord_mean(v):
        return np.array([np.mean(v[col == j]) for j in range(xs.size)])

    lognu = chord_mean(np.log10(maps["nu_mean"].values))
    dist = -xs  # distance from the root
    order = np.argsort(dist)
    steps = np.diff(lognu[order])
    kap = chord_mean(maps["kappa_mean"].values)[order]
    low = kap <= np.percentile(kap, 25)
    regions = int(np.sum(np.diff(np.concatenate([[0], low.astype(int)])) == 1))
    mirror = mirror_nodes(x, y)
    asym = {}
    for name in ("nu_mean", "kappa_mean", "nu_deterministic", "kappa_deterministic"):
        if name not in maps:
            continue
        v = np.log10(maps[name].values)
        asym[name] = float(np.linalg.norm(v - v[mirror]) / np.linalg.norm(v + v[mirror]))
    return {
        "nu_root_to_tip_spearman": float(spearmanr(dist, lognu).statistic),
        "nu_root_to_tip_increasing_fraction": float(np.mean(steps > 0)),
        "kappa_low_quartile_regions": regions,
        "kappa_low_quartile_x_cm": (xs[order][low] * 100).round(2).tolist(),
        "asymmetry_log10": asym,
    }
