"""The reduced wing model: its container, NetCDF form and construction from the FE plate."""

from __future__ import annotations

import logging
from dataclasses import asdict, dataclass, fields, replace

import numpy as np
import xarray as xr

from .fe import (
    LOADS,
    PlateParams,
    bending_strain_operator,
    build_plate,
    geometric_stiffness,
    transverse_loads,
)
from .membrane import DeflectionMembrane, Membrane, membrane_fields
from .modes import natural_modes
from .reduction import BasisParams, reduction_basis
from .second_order import SecondOrder, SecondOrderSpec, build_second_order, linear_snapshots

__all__ = ["LOAD_MODELS", "WingModel", "build_wing_model"]
#: The in-plane loads of the model: ``first_order`` adds those proportional to the
#: deflection and its rate (Coriolis, Euler, centripetal) to the loads of the undeformed
#: plate; ``undeformed`` computes every in-plane load on the undeformed plate (as 0.4).
LOAD_MODELS = ("first_order", "undeformed")
log = logging.getLogger(__name__)


@dataclass
class WingModel:
    """Everything needed to simulate and observe the reduced (Ritz) wing model.

    Attributes
    ----------
    plate : PlateParams
    basis : BasisParams
    omega0 : (m,) ndarray
        Ritz circular frequencies of the basis (rad/s): the reduced stiffness is
        ``diag(omega0^2)`` (mass-normalised vectors).
    x, y : (nodes,) ndarray
        Node coordinates (m).
    strain_shapes : (nodes, m) ndarray
        Top-surface bending strain ``-(h/2) w_,xx`` per unit modal coordinate.
    membrane_strain : (nodes, 4) ndarray
        Spanwise membrane strain per unit load scalar s1..s4 (s^2/rad^2).
    geometric : (4, m, m) ndarray
        Modal geometric stiffness per unit load scalar s1..s4 (1/s^2 per (rad/s)^2).
    fx, fy : (m,) ndarray
        Modal transverse loads per unit cx, cy.
    damping : (m,) ndarray
        Modal damping ``alpha + beta omega0^2`` (1/s).
    natural_omega : (k,) ndarray
        The lowest natural circular frequencies of the unstressed plate (rad/s).
    deflection_strain : (nodes, 2m) or (nodes, 0) ndarray
        Spanwise membrane strain of the in-plane loads ``rho h (phi_j, 0)`` and ``rho h
        (0, phi_j)`` of each Ritz vector phi_j (per unit coefficient, s^2/(m sqrt(kg))); empty
        with ``loads="undeformed"``.
    loads : str
        One of :data:`LOAD_MODELS`.
    second_order : SecondOrder or None
        The second-order terms (:mod:`.second_order`); None is linear theory.
    """

    plate: PlateParams
    basis: BasisParams
    omega0: np.ndarray
    x: np.ndarray
    y: np.ndarray
    strain_shapes: np.ndarray
    membrane_strain: np.ndarray
    geometric: np.ndarray
    fx: np.ndarray
    fy: np.ndarray
    damping: np.ndarray
    natural_omega: np.ndarray
    deflection_strain: np.ndarray
    loads: str = "first_order"
    second_order: SecondOrder | None = None

    def __post_init__(self):
        if self.loads not in LOAD_MODELS:
            raise ValueError(f"loads must be one of {LOAD_MODELS}, got {self.loads!r}")
        width = 2 * self.dim if self.loads == "first_order" else 0
        if self.deflection_strain.shape != (self.x.size, width):
            raise ValueError(
                f"deflection_strain of shape {self.deflection_strain.shape}, expected "
                f"{(self.x.size, width)} for loads={self.loads!r}"
            )

        if self.second_order is not None and self.loads != "first_order":
            raise ValueError("wing.nonlinear: second_order needs wing.loads: first_order")

    @property
    def nonlinear(self) -> str:
        """``linear`` or ``second_order`` (:data:`.second_order.NONLINEAR_MODELS`)."""
        return "linear" if self.second_order is None else "second_order"

    def linear(self) -> WingModel:
        """The same model without its second-order terms (linear theory)."""
        return replace(self, second_order=None)

    @property
    def dim(self) -> int:
        """Number of Ritz vectors (the reduced dimension m)."""
        return self.omega0.size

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
                        "long_name": "top-surface bending strain per modal coordinate",
                    },
                ),
                "membrane_strain": (
                    ("node", "load"),
                    self.membrane_strain,
                    {"units": "s^2/rad^2", "long_name": "membrane strain per load scalar"},
                ),
                "geometric": (
                    ("load", "mode", "mode_2"),
                    self.geometric,
                    {"long_name": "modal geometric stiffness per unit load scalar"},
                ),
                "fx": (("mode",), self.fx, {"long_name": "modal load per unit cx"}),
                "fy": (("mode",), self.fy, {"long_name": "modal load per unit cy"}),
                "damping": (("mode",), self.damping, {"units": "1/s"}),
                "deflection_strain": (
                    ("node", "deflection_coord"),
                    self.deflection_strain,
                    {
                        "long_name": "membrane strain of the in-plane loads per deflection "
                        "coordinate (x loads of the Ritz vectors, then y loads)"
                    },
                ),
                "natural_frequency": (
                    ("natural_mode",),
                    self.natural_omega / (2 * np.pi),
                    {"units": "Hz", "long_name": "natural frequencies of the unstressed plate"},
                ),
            },
            coords={
                "mode": np.arange(self.dim),
                "node": np.arange(self.x.size),
                "load": list(LOADS),
            },
        )
        ds.attrs.update({f"plate_{k}": v for k, v in asdict(self.plate).items()})
        ds.attrs.update({f"basis_{k}": v for k, v in asdict(self.basis).items()})
        ds.attrs["loads"] = self.loads
        ds.attrs["nonlinear"] = self.nonlinear
        if self.second_order is not None:
            so = self.second_order
            ds = ds.assign({f"so_{k}": (dims, getattr(so, k)) for k, dims in _SO_DIMS.items()})
        return ds

    @classmethod
    def from_dataset(cls, ds: xr.Dataset) -> WingModel:
        """Inverse of :meth:`to_dataset`."""

        def params(kind, prefix):
            kw = {}
            for f in fields(kind):
                v = ds.attrs[f"{prefix}{f.name}"]
                if f.name == "tension_levels":
                    kw[f.name] = tuple(float(a) for a in np.atleast_1d(v))
                elif f.type in ("int", int):
                    kw[f.name] = int(v)
                elif f.type in ("bool", bool):
                    kw[f.name] = bool(v)
                else:
                    kw[f.name] = float(v)
            return kind(**kw)

        return cls(
            plate=params(PlateParams, "plate_"),
            basis=params(BasisParams, "basis_"),
            omega0=ds["omega0"].values,
            x=ds["x"].values,
            y=ds["y"].values,
            strain_shapes=ds["strain_shapes"].values,
            membrane_strain=ds["membrane_strain"].values,
            geometric=ds["geometric"].values,
            fx=ds["fx"].values,
            fy=ds["fy"].values,
            damping=ds["damping"].values,
            natural_omega=2 * np.pi * ds["natural_frequency"].values,
            deflection_strain=ds["deflection_strain"].values,
            loads=str(ds.attrs["loads"]),
            second_order=SecondOrder(**{k: ds[f"so_{k}"].values for k in _SO_DIMS})
            if ds.attrs.get("nonlinear", "linear") == "second_order"
            else None,
        )


#: NetCDF dimensions of the :class:`.second_order.SecondOrder` arrays.
_SO_DIMS = {
    "pod": ("mode", "so_pod"),
    "pairs": ("so_pair", "so_two"),
    "g1": ("so_field1", "mode", "mode_2"),
    "p1": ("so_field1", "so_raw1"),
    "g2": ("so_field2", "mode", "mode_2"),
    "p2": ("so_field2", "so_raw2"),
    "tx": ("so_pair", "mode"),
    "ty": ("so_pair", "mode"),
    "strain": ("node", "so_field2"),
    "zeta_max": ("so_field",),
}


def build_wing_model(
    plate: PlateParams,
    basis: BasisParams,
    loads: str = "first_order",
    report_modes: int = 10,
    second_order: SecondOrderSpec | None = None,
) -> WingModel:
    """Assemble the plate, solve the membrane problems and reduce onto the Ritz basis.

    ``loads`` is one of :data:`LOAD_MODELS`; with ``second_order`` the model gets the
    terms of :mod:`.second_order`, built from the snapshots of its linear form.
    """
    if loads not in LOAD_MODELS:
        raise ValueError(f"loads must be one of {LOAD_MODELS}, got {loads!r}")
    fe = build_plate(plate)
    membrane = Membrane(fe)
    resultants, membrane_strain = membrane_fields(fe, membrane=membrane)
    KG = [fe.restrict(geometric_stiffness(fe, N)) for N in resultants.values()]
    Fx, Fy = (fe.restrict(f) for f in transverse_loads(fe))
    natural, _ = natural_modes(fe, report_modes)
    V = reduction_basis(fe, basis, KG, Fx, Fy)
    Kr = V.T @ (fe.restrict(fe.K) @ V)
    omega = np.sqrt(np.clip(np.diag(Kr), 0.0, None))
    G = np.stack([V.T @ (A @ V) for A in KG])
    S = bending_strain_operator(fe)[:, fe.free] @ V
    if loads == "first_order":
        deflection = DeflectionMembrane(fe, membrane)
        Ed = np.hstack([deflection.strain(V, None), deflection.strain(None, V)])
    else:
        Ed = np.zeros((S.shape[0], 0))
    model = WingModel(
        plate=plate,
        basis=basis,
        omega0=omega,
        x=fe.mesh.p[0].copy(),
        y=fe.mesh.p[1].copy(),
        strain_shapes=S,
        membrane_strain=membrane_strain,
        geometric=0.5 * (G + G.transpose(0, 2, 1)),
        fx=V.T @ Fx,
        fy=V.T @ Fy,
        damping=plate.alpha + plate.beta * omega**2,
        natural_omega=natural,
        deflection_strain=Ed,
        loads=loads,
    )
    if second_order is None:
        return model
    if loads != "first_order":
        raise ValueError("wing.nonlinear: second_order needs wing.loads: first_order")
    snaps = linear_snapshots(model, second_order)
    terms, info = build_second_order(fe, membrane, V, snaps, second_order.params)
    log.info("second-order terms: %s", info)
    return replace(model, second_order=terms)
