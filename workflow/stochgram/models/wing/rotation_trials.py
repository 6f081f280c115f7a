"""Trials of the rotation-classification benchmark of Mohren et al. 2018 (PNAS 115:10564)
on this project's wing.

Two classes: the flapping wing (class 0: the nominal motion, body rotation
``kinematics.omega``) and the flapping wing with a body rotation of ``rotation`` rad/s
added at t0 (class 1). Every trial has its own disturbance on both rates, as in Mohren's
model: a band-limited signal, the sum of ``frequencies`` sines with frequencies drawn
uniformly in ``band`` (Hz) and uniform phases, scaled to an expected standard deviation of
``disturbance`` (rad/s) on (phidot, omega). The disturbance is the rates' offset itself
(not integrated noise): the model's offset states follow it exactly at the output times.

A trial starts at t0 from the nominal state, settles for ``settle`` s (at least the
encoder's filter length, so that the nominal filter history before t0 is forgotten) and is
recorded over ``window`` s every ``sample_dt`` s (Mohren: 1 kHz; ``window / sample_dt``
samples, the first one ``sample_dt`` after the settling). Stored per trial are the
STA-filtered output coordinates (``u``, scaled by C_xi: ``xi = u @ rows.T`` at any sensor,
:class:`.readout.Readout`) and the unfiltered ones (``raw``: the strain).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import xarray as xr

from ...noise_sources import noise_streams
from . import encoder
from .model import WingModel
from .protocols import RotationTrials
from .setup import WingSetup
from .simulate import NominalRun, output_matrix
from .study import prepare

__all__ = ["RotationTrials", "band_limited", "rotation_trials"]

#: Class labels: 0 flapping only, 1 flapping with the added body rotation.
CLASSES = ("flapping", "flapping_rotation")


def band_limited(rng: np.random.Generator, t: np.ndarray, std: float, band, count: int):
    """A band-limited disturbance at times t (s): ``std sqrt(2 / count) sum_j sin(2 pi f_j t
    + phi_j)`` with f_j uniform in band (Hz) and phi_j uniform, whose expected variance
    over time is std^2."""
    f = rng.uniform(band[0], band[1], count)
    phase = rng.uniform(0.0, 2 * np.pi, count)
    return std * np.sqrt(2.0 / count) * np.sin(2 * np.pi * np.outer(t, f) + phase).sum(axis=1)


def rotation_trials(
    model: WingModel, setup: WingSetup, nominal: NominalRun, trials: RotationTrials, *, seed
) -> xr.Dataset:
    """Simulate the benchmark's trials (module docstring).

    Parameters
    ----------
    model, setup
        The wing.
    nominal : NominalRun
        The workflow's nominal run: the state at t0, the filter history and C_xi.
    trials : RotationTrials
    seed : SeedSequence or int
        Trial i's disturbance: stream i (:func:`stochgram.noise_sources.noise_streams`); trials
        0..n-1 are class 0, n..2n-1 class 1.

    Returns
    -------
    xarray.Dataset
        ``u`` and ``raw`` (trial, time, coord; float32), ``label`` (trial), ``disturbance``
        (trial, time, rate) (rad/s), ``output_matrix`` (node, coord), ``x``, ``y``;
        attributes C_xi and the settings.
    """
    sim0 = setup.simulation
    horizon = trials.settle + trials.window
    sim_setup = replace(setup, simulation=replace(sim0, t1=horizon, t_end=sim0.t0 + horizon))
    wing, sim = prepare(model, sim_setup)
    # stable steps for the faster of the two classes' rotations
    kin_fast = replace(setup.kinematics, omega=setup.kinematics.omega + trials.rotation)
    _, sim_fast = prepare(model, replace(sim_setup, kinematics=kin_fast))
    sim = replace(sim, substeps=max(sim.substeps, sim_fast.substeps))
    n, B = trials.trials, 2 * trials.trials
    k0, k1 = sim.index(sim.t0), sim.index(sim.t0 + horizon)
    t = sim.t0 + sim.dt * np.arange(k1 - k0 + 1)
    d = np.empty((B, t.size, 2))
    for i, rng in enumerate(noise_streams(seed, B)):
        for j in range(2):
            d[i, :, j] = band_limited(
                rng, t, trials.disturbance[j], trials.band, trials.frequencies
            )
    label = np.repeat([0, 1], n)
    z = np.repeat(nominal.z0[None], B, axis=0)
    z[:, :2] += d[:, 0]
    z[:, 1] += trials.rotation * label
    steps = iter(np.diff(d, axis=1).transpose(1, 0, 2))  # per output step: (B, 2)
    _, q, _ = wing.run(z, k0, k1, sim, noise=lambda: next(steps))
    J = nominal.before.shape[0] - 1
    hist = np.concatenate([np.broadcast_to(nominal.before[:-1], (B, J, q.shape[2])), q], axis=1)
    taps = encoder.sta_taps(
        sim.dt, setup.encoder.a, setup.encoder.b, setup.encoder.omega_sta, setup.encoder.N
    )
    u = encoder.project(hist, taps, sim.dt, nominal.C_xi, axis=-2)[:, J:]
    step = round(trials.sample_dt / sim.dt)  # window / sample_dt samples, the window's end last
    keep = slice(round(trials.settle / sim.dt) + step, None, step)
    time = t[keep]
    return xr.Dataset(
        {
            "u": (
                ("trial", "time", "coord"),
                u[:, keep].astype(np.float32),
                {"long_name": "STA-filtered output coordinates / C_xi"},
            ),
            "raw": (
                ("trial", "time", "coord"),
                q[:, keep].astype(np.float32),
                {"long_name": "output coordinates (strain per unit row)"},
            ),
            "label": (("trial",), label, {"long_name": "0: " + CLASSES[0] + ", 1: " + CLASSES[1]}),
            "disturbance": (("trial", "time", "rate"), d[:, keep], {"units": "rad/s"}),
            "output_matrix": (("node", "coord"), output_matrix(model, setup.strain)),
            "x": (("node",), model.x, {"units": "m"}),
            "y": (("node",), model.y, {"units": "m"}),
        },
        coords={"time": ("time", time, {"units": "s"}), "rate": ["phidot", "omega"]},
        attrs={
            "C_xi": float(nominal.C_xi),
            "dt": sim.dt,
            "substeps": sim.substeps,
            "rotation": trials.rotation,
            "disturbance": list(trials.disturbance),
            "band": list(trials.band),
            "frequencies": trials.frequencies,
            "settle": trials.settle,
            "window": trials.window,
            "sample_dt": trials.sample_dt,
            "encoder_c": setup.encoder.c,
            "encoder_d": setup.encoder.d,
        },
    )
