"""The wing study of the paper (Sec. 6.2): Gramian ensembles from a reduced model.

Usage without Snakemake::

    setup = setup_from_config(config["wing"])
    model = build_wing_model(setup.plate)
    ens = ensemble_dataset(model, setup, builds=40, seed=1)
    maps = maps_dataset(ens, ensemble_dataset(model, setup, builds=1, stochastic=False))

(``setup_from_config`` from :mod:`.config`, ``maps_dataset`` from :mod:`.maps`.)
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import xarray as xr

from .config import SimulationParams, WingSetup, peak_centrifugal
from .plate import WingModel
from .simulate import STATES, ReducedWing, gramian_ensemble, nominal_c_xi

__all__ = ["ensemble_dataset", "prepare", "required_substeps"]


def required_substeps(model: WingModel, sim: SimulationParams, peak: float) -> int:
    """RK4 steps per dt that keep ``omega_max h <= 2`` (stability limit 2.83) at peak tension."""
    lam_g = max(0.0, float(np.linalg.eigvalsh(model.G[0]).max()))
    omega_max = np.sqrt(float(np.max(model.omega0**2)) + peak * lam_g)
    return max(sim.substeps, int(np.ceil(omega_max * sim.dt / 2.0)))


def prepare(model: WingModel, setup: WingSetup) -> tuple[ReducedWing, SimulationParams, float]:
    """The simulator, the simulation parameters with stable substeps, and C_xi."""
    sim = replace(
        setup.simulation,
        substeps=required_substeps(model, setup.simulation, peak_centrifugal(setup.kinematics)),
    )
    wing = ReducedWing(model, setup.kinematics, setup.load_model)
    C_xi = setup.encoder.C_xi or nominal_c_xi(wing, sim, setup.encoder)
    return wing, sim, C_xi


def ensemble_dataset(
    model: WingModel,
    setup: WingSetup,
    *,
    builds: int,
    seed=0,
    first_build: int = 0,
    stochastic: bool = True,
) -> xr.Dataset:
    """Projected stimuli and per-node Gramians of ``builds`` builds (or the noise-free case).

    The stimulus of the 4 perturbed simulations is stored as centre and half-difference,
    ``xi^{+i} = xi_center + xi_halfdiff``, ``xi^{-i} = xi_center - xi_halfdiff`` (float32):
    the half-difference keeps its own relative precision, which the small differences
    caused by eps would lose if each xi were rounded to float32.
    """
    wing, sim, C_xi = prepare(model, setup)
    out = gramian_ensemble(
        wing,
        sim,
        setup.encoder,
        C_xi,
        Q=setup.Q if stochastic else None,
        builds=builds,
        seed=seed,
        first_build=first_build,
    )
    xi = out["xi"]
    K = xi.shape[0]
    center = 0.5 * (xi[:, 0::2] + xi[:, 1::2])
    half = 0.5 * (xi[:, 0::2] - xi[:, 1::2])
    dims4 = ("build", "state", "time", "node")
    ds = xr.Dataset(
        {
            "xi_center": (
                dims4,
                center.astype(np.float32),
                {"long_name": "projected stimulus, mean of the +/- simulations"},
            ),
            "xi_halfdiff": (
                dims4,
                half.astype(np.float32),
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
            "C_xi": float(C_xi),
            "Q": repr(setup.Q.tolist()) if stochastic else "none",
            "stochastic": int(stochastic),
            "encoder_c": setup.encoder.c,
            "encoder_d": setup.encoder.d,
            "load_model": setup.load_model,
            "noise_start": sim.noise_start,
            "substeps": sim.substeps,
        }
    )
    return ds
