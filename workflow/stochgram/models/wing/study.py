"""The wing study of the paper (Sec. 6.2): Gramian ensembles from a reduced model.

Usage without Snakemake::

    setup = setup_from_config(config["wing"])
    model = build_wing_model(**setup.model_args)
    nominal = nominal_from_dataset(nominal_dataset(model, setup))
    ens = ensemble_dataset(model, setup, nominal, builds=40, seed=1)
    det = ensemble_dataset(model, setup, nominal, builds=1, stochastic=False)
    maps = maps_dataset(ens, det)

(``setup_from_config`` from :mod:`.setup`, ``build_wing_model`` from
:mod:`stochgram.models.wing.model`, ``maps_dataset`` from :mod:`.maps`.)
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import xarray as xr

from .model import WingModel
from .reduced import required_substeps
from .setup import SimulationParams, WingSetup, peak_centrifugal
from .simulate import (
    STATES,
    NominalRun,
    ReducedWing,
    histories,
    node_gramian_ensemble,
    nominal_run,
    stimulus,
)

__all__ = [
    "ensemble_dataset",
    "nominal_dataset",
    "nominal_from_dataset",
    "prepare",
    "linear_reference",
    "required_substeps",
    "truth_dataset",
]


def linear_reference(model: WingModel, setup: WingSetup, builds: int, seed):
    """Linear theory's nominal run and per-node Gramians (the noise-free build, then builds
    0 to ``builds - 1`` of ``seed``'s streams) of ``model``: what the full-order model, which
    is linear, is compared with when the model has second-order terms."""
    wing, sim = prepare(model.linear(), setup)
    nom = nominal_run(wing, sim, setup.encoder, setup.strain)
    kw = {"strain": setup.strain}
    det = node_gramian_ensemble(wing, sim, setup.encoder, nom, **kw)["W"]
    ens = node_gramian_ensemble(
        wing, sim, setup.encoder, nom, Q=setup.Q, builds=builds, seed=seed, noise=setup.noise, **kw
    )["W"]
    return nom, np.concatenate([det, ens])


def prepare(model: WingModel, setup: WingSetup) -> tuple[ReducedWing, SimulationParams]:
    """The simulator and the simulation parameters with stable substeps."""
    sim = replace(
        setup.simulation,
        substeps=required_substeps(model, setup.simulation, peak_centrifugal(setup.kinematics)),
    )
    return ReducedWing(model, setup.kinematics), sim


def nominal_dataset(model: WingModel, setup: WingSetup) -> xr.Dataset:
    """The shared nominal run (``results/wing/nominal.nc``): state at t0, filter history,
    C_xi and the nominal stimulus over the Gramian window."""
    wing, sim = prepare(model, setup)
    nom = nominal_run(wing, sim, setup.encoder, setup.strain)
    time = sim.t0 + sim.dt * np.arange(nom.xi.shape[0])
    return xr.Dataset(
        {
            "z0": (("state",), nom.z0, {"long_name": "state at the perturbation time t0"}),
            "before": (
                ("lag", "output"),
                nom.before,
                {"long_name": "output coordinates [eta, s1..s4] from t0 - N to t0"},
            ),
            "xi": (("time", "node"), nom.xi, {"long_name": "nominal projected stimulus"}),
            "x": (("node",), model.x, {"units": "m"}),
            "y": (("node",), model.y, {"units": "m"}),
        },
        coords={"time": ("time", time, {"units": "s"}), "node": np.arange(model.x.size)},
        attrs={"C_xi": nom.C_xi, "strain": setup.strain, "substeps": sim.substeps},
    )


def nominal_from_dataset(ds: xr.Dataset) -> NominalRun:
    """Inverse of :func:`nominal_dataset`."""
    return NominalRun(
        ds["z0"].values, ds["before"].values, float(ds.attrs["C_xi"]), ds["xi"].values
    )


def ensemble_dataset(
    model: WingModel,
    setup: WingSetup,
    nominal: NominalRun,
    *,
    builds: int,
    seed=0,
    first_build: int = 0,
    stochastic: bool = True,
) -> xr.Dataset:
    """Projected stimuli and per-node Gramians of ``builds`` builds (or the noise-free case).

    The stimulus of the 4 perturbed simulations is stored node-major as centre and
    half-difference, ``xi^{+i} = xi_center + xi_halfdiff``, ``xi^{-i} = xi_center -
    xi_halfdiff`` (float32):
    the half-difference keeps its own relative precision, which the small differences
    caused by eps would lose if each xi were rounded to float32.
    """
    wing, sim = prepare(model, setup)
    out = node_gramian_ensemble(
        wing,
        sim,
        setup.encoder,
        nominal,
        strain=setup.strain,
        Q=setup.Q if stochastic else None,
        builds=builds,
        seed=seed,
        first_build=first_build,
        noise=setup.noise,
    )
    xi = out["xi"]
    K = xi.shape[0]
    # node-major (node, build, state, time): a reader gathers each node's samples as one
    # contiguous row (the placement jobs read every node's whole history)
    center = np.moveaxis(0.5 * (xi[:, 0::2] + xi[:, 1::2]), -1, 0)
    half = np.moveaxis(0.5 * (xi[:, 0::2] - xi[:, 1::2]), -1, 0)
    dims4 = ("node", "build", "state", "time")
    ds = xr.Dataset(
        {
            "xi_center": (
                dims4,
                np.ascontiguousarray(center, dtype=np.float32),
                {"long_name": "projected stimulus, mean of the +/- simulations"},
            ),
            "xi_halfdiff": (
                dims4,
                np.ascontiguousarray(half, dtype=np.float32),
                {"long_name": "projected stimulus, half the +/- difference"},
            ),
            "W": (
                ("build", "node", "row", "col"),
                out["W"],
                {
                    "long_name": "per-node stochastic empirical Gramian of P_fire",
                    "units": "s / (rad/s)^2",
                },
            ),
            "x": (("node",), model.x, {"units": "m"}),
            "y": (("node",), model.y, {"units": "m"}),
        },
        coords={
            "build": np.arange(first_build, first_build + K),
            "state": list(STATES),
            "row": list(STATES),
            "col": list(STATES),
            "time": ("time", out["time"], {"units": "s"}),
            "node": np.arange(model.x.size),
        },
    )
    ds.attrs.update(
        {
            "eps": sim.eps,
            "dt": sim.dt,
            "t0": sim.t0,
            "t1": sim.t1,
            "C_xi": nominal.C_xi,
            "Q": repr(setup.Q.tolist()) if stochastic else "none",
            "stochastic": int(stochastic),
            "noise": setup.noise if stochastic else "none",
            "encoder_c": setup.encoder.c,
            "encoder_d": setup.encoder.d,
            "strain": setup.strain,
            "noise_start": sim.noise_start,
            "substeps": sim.substeps,
        }
    )
    return ds


def truth_dataset(
    model: WingModel, setup: WingSetup, nominal: NominalRun, *, delta, realisations: int, seed
) -> xr.Dataset:
    """Projected stimulus (realisation, time, node) of the truth: delta at t0, own noise."""
    wing, sim = prepare(model, setup)
    q = histories(
        wing, sim, nominal, [delta], Q=setup.Q, builds=realisations, seed=seed, noise="common"
    )
    xi = stimulus(wing, sim, setup.encoder, nominal, q, setup.strain)[:, 0]
    return xr.Dataset(
        {
            "xi": (("realisation", "time", "node"), xi.astype(np.float32)),
            "x": (("node",), model.x, {"units": "m"}),
            "y": (("node",), model.y, {"units": "m"}),
        },
        attrs={"delta": list(map(float, delta)), "C_xi": nominal.C_xi},
    )
