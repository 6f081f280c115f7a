"""The wing study of the paper (Sec. 6.2): config -> model -> Gramian ensembles -> maps.

Each function is one stage of the workflow and works on plain objects or xarray
Datasets, so a user can run the study without Snakemake::

    setup = setup_from_config(config["wing"])
    model = build_wing_model(setup.plate)
    ens = ensemble_dataset(model, setup, builds=40, seed=1)
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import xarray as xr

from ... import measures
from .kinematics import Kinematics
from .plate import PlateParams, WingModel
from .simulate import (
    STATES,
    EncoderParams,
    ReducedWing,
    SimulationParams,
    gramian_ensemble,
    nominal_c_xi,
)

__all__ = [
    "WingSetup",
    "kinematics_from",
    "plate_from",
    "prepare",
    "chunk_range",
    "ensemble_dataset",
    "maps_dataset",
    "merge_ensembles",
    "peak_centrifugal",
    "required_substeps",
    "setup_from_config",
    "xi_from_dataset",
]


@dataclass(frozen=True)
class WingSetup:
    """All parameters of the wing study, validated (see ``config/config.yaml``)."""

    plate: PlateParams
    kinematics: Kinematics
    simulation: SimulationParams
    encoder: EncoderParams
    load_model: str
    Q: np.ndarray
    builds: int
    chunks: int


def peak_centrifugal(kin: Kinematics) -> float:
    """Largest nominal ``phidot^2 + omega^2`` after the ramp (rad^2/s^2), on a 10 us grid.

    The nominal motion is periodic after the ramp with the period of ``f1`` (``f2`` is
    taken as a harmonic of it), so one period after ``ramp_end`` holds the peak.
    """
    t = kin.ramp_end + np.linspace(0.0, 1.0 / kin.f1, int(np.ceil(1.0 / kin.f1 / 1e-5)) + 1)
    phidot, omega, _, _ = kin.rates(t)
    return float(np.max(phidot**2 + omega**2))


def kinematics_from(cfg: dict) -> Kinematics:
    """:class:`Kinematics` from the ``wing.kinematics`` config section."""
    k = cfg
    return Kinematics(
        k["amplitude"],
        k["f1"],
        k["f2"],
        k["harmonic_ratio"],
        k["omega"],
        k["ramp_start"],
        k["ramp_end"],
    )


def plate_from(cfg: dict, kin: Kinematics) -> PlateParams:
    """:class:`PlateParams` from ``wing.plate``; tension fractions become absolute levels."""
    p = dict(cfg)
    peak = peak_centrifugal(kin)
    levels = tuple(sorted({float(f) * peak for f in p.pop("tension_fractions")}))
    return PlateParams(**p, tension_levels=levels)


def setup_from_config(cfg: dict) -> WingSetup:
    """Build a :class:`WingSetup` from the ``wing`` section of the config."""
    kin = kinematics_from(cfg["kinematics"])
    s = cfg["simulation"]
    sim = SimulationParams(
        s["dt"], s["substeps"], s["t_end"], s["t0"], s["t1"], s["eps"], s["noise_start"]
    )
    e = cfg["encoder"]
    enc = EncoderParams(
        e["a"],
        e["b"],
        e["omega_sta"],
        e["c"],
        e["d"],
        e["N"],
        None if e["C_xi"] == "auto" else float(e["C_xi"]),
    )
    if enc.N > sim.t0:
        raise ValueError("the encoder's filter length N must not exceed the perturbation time t0")
    Q = np.asarray(s["Q"], dtype=float)
    if int(s["chunks"]) > int(s["builds"]):
        raise ValueError(f"wing.simulation.chunks ({s['chunks']}) exceeds builds ({s['builds']})")
    return WingSetup(
        plate_from(cfg["plate"], kin),
        kin,
        sim,
        enc,
        cfg["load_model"],
        Q,
        int(s["builds"]),
        int(s["chunks"]),
    )


def chunk_range(builds: int, chunks: int, chunk: int) -> tuple[int, int]:
    """``(first_build, count)`` of chunk ``chunk`` when ``builds`` are split into ``chunks``."""
    if not 0 <= chunk < chunks:
        raise ValueError(f"chunk {chunk} is outside 0..{chunks - 1}")
    edges = np.linspace(0, builds, chunks + 1).round().astype(int)
    return int(edges[chunk]), int(edges[chunk + 1] - edges[chunk])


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


def merge_ensembles(parts: list[xr.Dataset]) -> xr.Dataset:
    """Concatenate chunk datasets along ``build`` (sorted by build index)."""
    ds = xr.concat(
        parts,
        dim="build",
        data_vars="minimal",
        coords="minimal",
        compat="override",
        join="override",
    )
    ds = ds.sortby("build")
    if len(np.unique(ds["build"].values)) != ds.sizes["build"]:
        raise ValueError("the chunks overlap: a build index occurs twice")
    return ds


def xi_from_dataset(ds: xr.Dataset) -> np.ndarray:
    """Reconstruct ``xi`` (K, 4, T, nodes) in float64 from centre and half-difference."""
    c = ds["xi_center"].values.astype(float)
    h = ds["xi_halfdiff"].values.astype(float)
    xi = np.empty((c.shape[0], 4, *c.shape[2:]))
    xi[:, 0::2] = c + h
    xi[:, 1::2] = c - h
    return xi


def maps_dataset(ensemble: xr.Dataset, deterministic: xr.Dataset) -> xr.Dataset:
    """Per-node ensemble statistics of nu and kappa and the noise-free values."""
    W = ensemble["W"].values
    nu, kappa = measures.unobservability_index(W), measures.condition_number(W)
    Wd = deterministic["W"].values[0]
    data = {}
    for name, v, unit in (("nu", nu, "(rad/s)^2 / s"), ("kappa", kappa, "1")):
        data[f"{name}_mean"] = (("node",), v.mean(axis=0), {"units": unit})
        data[f"{name}_std"] = (
            ("node",),
            v.std(axis=0, ddof=1) if v.shape[0] > 1 else np.zeros(v.shape[1]),
            {"units": unit},
        )
        data[f"{name}_median"] = (("node",), np.median(v, axis=0), {"units": unit})
    data["nu_deterministic"] = (
        ("node",),
        measures.unobservability_index(Wd),
        {"units": "(rad/s)^2 / s"},
    )
    data["kappa_deterministic"] = (("node",), measures.condition_number(Wd), {"units": "1"})
    data["x"] = ensemble["x"]
    data["y"] = ensemble["y"]
    ds = xr.Dataset(data, coords={"node": ensemble["node"].values})
    ds.attrs.update({"builds": int(W.shape[0])})
    return ds
