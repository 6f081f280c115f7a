"""How far linear theory holds: the wing as a geometrically exact beam, nonlinear against
linear, along the nominal motion (results/wing/nonlinearity.json).

The reference is :mod:`.beam` (verified against the elastica here, :func:`elastica_check`).
Linear theory is that beam's own linearisation (:func:`.beam.linear_response`), so the
difference is the geometric nonlinearity alone, not a difference of discretisation or of
plate against beam. It is read at every element along the span as

    rel(s) = max_t abs(eps_nl(s, t) - eps_lin(s, t)) / max_t abs(eps_lin(s, t))

over the comparison window (the last ``window`` seconds of the nominal run), for the
top-surface strain and for the encoder's STA-filtered strain (the stimulus, up to C_xi),
and at the spanwise positions of given sensor layouts.
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

from . import encoder
from .beam import (
    Beam,
    BeamParams,
    beam_from_plate,
    elastica_tip,
    nominal_response,
    tip_load,
)
from .fe import PlateParams
from .kinematics import Kinematics
from .second_order_beam import TERMS, SecondOrderBeam
from .setup import EncoderParams, SimulationParams

__all__ = [
    "ELASTICA_LOADS",
    "ROOT_REGION",
    "elastica_beam",
    "elastica_check",
    "nonlinearity_study",
    "plate_strain",
    "term_ladder",
]

#: Load parameters P L^2 / EI of the elastica check (small, moderate and large deflection).
ELASTICA_LOADS = (1.0, 3.0, 10.0)
#: The root region s < ROOT_REGION (m), as in the mesh study.
ROOT_REGION = 5e-3


#: Length (m), bending (N m^2) and axial and shear stiffness (N) of the elastica check's beam.
ELASTICA_LENGTH, ELASTICA_EI, ELASTICA_EA = 0.05, 1e-6, 1e3


def elastica_beam(elements: int) -> Beam:
    """The elastica check's beam: uniform, nearly inextensible and shear-stiff (EA L^2 / EI =
    GA L^2 / EI = 2.5e6): :data:`ELASTICA_LENGTH`, :data:`ELASTICA_EI`, :data:`ELASTICA_EA`."""
    return Beam(
        BeamParams(
            ELASTICA_LENGTH,
            lambda s: ELASTICA_EA + 0 * s,
            lambda s: ELASTICA_EA + 0 * s,
            lambda s: ELASTICA_EI + 0 * s,
            1e-3,
            1e-12,
            1e-5,
            0.0,
            elements,
        )
    )


def elastica_check(elements: int = 160) -> dict:
    """Tip of :func:`elastica_beam` of ``elements`` elements (the study's own) under a dead
    tip load against the elastica (:func:`.beam.elastica_tip`) for each load of
    :data:`ELASTICA_LOADS`."""
    L, EI = ELASTICA_LENGTH, ELASTICA_EI
    beam = elastica_beam(elements)
    out = []
    for alpha in ELASTICA_LOADS:
        tip = tip_load(beam, alpha * EI / L**2)[-1]
        ref = elastica_tip(alpha)
        got = {"deflection": tip[1] / L, "shortening": -tip[0] / L, "theta0": tip[2]}
        out.append(
            {
                "alpha": alpha,
                "reference": ref,
                "beam": {k: float(v) for k, v in got.items()},
                "rel_error": {k: float(got[k] / ref[k] - 1) for k in ref},
            }
        )
    return {
        "loads": out,
        "max_rel_error": max(abs(e) for o in out for e in o["rel_error"].values()),
    }


def plate_strain(model, setup) -> dict:
    """The reduced model's top-surface strain along the nominal motion, averaged over the
    chord (:func:`.simulate.chord_mean`), every output interval from rest to ``t_end``.

    Returns ``{"time": (T,), "s": (nx,) distance from the root (m), "strain": (T, nx)}``.
    """
    from .simulate import chord_mean, output_matrix
    from .study import prepare

    wing, sim = prepare(model, setup)
    _, q, _ = wing.run(np.zeros((1, wing.size)), 0, sim.index(sim.t_end), sim)
    strain = chord_mean(model.x, model.y, q[0] @ output_matrix(model, "total").T)
    xs = np.unique(np.round(model.x, 12))
    return {"time": sim.dt * np.arange(q.shape[1]), "s": -xs, "strain": strain}


def term_ladder(beam: Beam, kin, t_start, times, substeps, window_mask, exact, elements, linear):
    """The second-order strip (:class:`.second_order_beam.SecondOrderBeam` of ``elements``
    elements) with the terms of :data:`.second_order_beam.TERMS` added one by one, against
    the exact beam's strain ``exact`` (T, beam elements) over the window: one entry per rung
    with its terms and the statistics of :func:`_stats`; the rung without terms also
    against the exact beam's linear theory ``linear`` (``against_linear_theory``)."""
    params = replace(beam.p, elements=elements)
    out = []
    for k in range(len(TERMS) + 1):
        strip = SecondOrderBeam(params, TERMS[:k])
        strain, _ = strip.run(kin, t_start, times, substeps, beam.mid)
        rel = _rel(strain[window_mask], exact)
        out.append({"terms": list(TERMS[:k]), **_stats(rel, beam.mid, "strain_")})
        if not k:
            rel_lin = _rel(strain[window_mask], linear)
            out[0]["against_linear_theory"] = _stats(rel_lin, beam.mid, "strain_")
    return out


def _plate_against(plate: dict, beam, strain, times):
    """max_t |plate chord mean - beam| / max_t |beam| per span line of the plate, with the
    beam's strain (T, elements) interpolated to the plate's span lines; returns it, the span
    lines' distances from the root and the plate's strain there at ``times``."""
    take = np.isin(np.round(plate["time"], 9), np.round(times, 9))
    beam_at = np.array([np.interp(plate["s"], beam.mid, row) for row in strain])
    ref = plate["strain"][take]
    inside = plate["s"] > beam.mid[0]  # the beam's first mid-point is its first sample
    rel = np.abs(ref - beam_at).max(0)[inside] / np.abs(beam_at).max(0)[inside]
    return rel, plate["s"][inside], ref[:, inside]


def _rel(nl: np.ndarray, lin: np.ndarray) -> np.ndarray:
    return np.abs(nl - lin).max(axis=0) / np.abs(lin).max(axis=0)


def _stats(rel: np.ndarray, s: np.ndarray, prefix: str) -> dict:
    """Median, 95th percentile, the root region's median (``root_region_rel_diff`` for the
    strain, ``<prefix>root_region_rel_diff`` otherwise) and the span fractions above 5 and
    10 % of a relative difference along the span."""
    root = "root_region_rel_diff" if prefix == "strain_" else f"{prefix}root_region_rel_diff"
    return {
        f"{prefix}rel_diff_median": float(np.median(rel)),
        f"{prefix}rel_diff_p95": float(np.percentile(rel, 95)),
        root: float(np.median(rel[s < ROOT_REGION])),
        f"{prefix}span_fraction_above_5pct": float(np.mean(rel > 0.05)),
        f"{prefix}span_fraction_above_10pct": float(np.mean(rel > 0.10)),
    }


def nonlinearity_study(
    plate: PlateParams,
    kin: Kinematics,
    sim: SimulationParams,
    enc: EncoderParams,
    *,
    elements: int,
    substeps: int,
    window: float,
    delta: float,
    layouts: dict[str, np.ndarray] | None = None,
    plate_strains: dict | None = None,
    ladder_elements: int = 60,
) -> tuple[dict, dict]:
    """Nonlinear against linear strain of the beam of the plate (:func:`.beam.beam_from_plate`)
    along the nominal motion ``kin`` (flapping; from rest at the ramp's start to
    ``sim.t_end``, sampled every ``sim.dt``), compared over the last ``window`` s; the
    stimulus through the encoder ``enc``'s STA filter.

    Returns
    -------
    report : dict
        ``strain_rel_diff_median``, ``strain_rel_diff_p95``, ``root_region_rel_diff`` (the
        median over s < 5 mm) and the same for the stimulus (``stimulus_...``), the tip
        deflection and rotation of both, the relative difference at the spanwise positions
        of each layout (``layout_sites``), the elastica check, for each entry ``name: (plate
        strain of :func:`plate_strain`, "linear" or "nonlinear")`` of ``plate_strains`` the
        plate model against that strain of the beam (``plate_<name>_vs_beam``, also at the
        layouts' sites), and the second-order strip's ``term_ladder`` (``ladder_elements``).
    series : dict
        ``s`` (elements,) (m), ``time`` (T,) (s), ``nonlinear``/``linear`` strain (T,
        elements) over the window, and ``strain_rel_diff``, ``stimulus_rel_diff`` (elements,)
        for the figure.
    """
    start = time.perf_counter()
    beam = Beam(beam_from_plate(plate, elements))
    k0 = int(np.ceil(kin.ramp_start / sim.dt - 1e-9))
    times = sim.dt * np.arange(k0 + 1, sim.index(sim.t_end) + 1)
    run = nominal_response(beam, kin, k0 * sim.dt, times, substeps, delta)
    taps = encoder.sta_taps(sim.dt, enc.a, enc.b, enc.omega_sta, enc.N)
    in_window = times > sim.t_end - window + 1e-12
    kinds = ("nonlinear", "linear")
    strain = {k: run[k][in_window] for k in kinds}
    stim = {k: encoder.project(run[k], taps, sim.dt, 1.0, axis=0)[in_window] for k in kinds}
    tip = {k: np.abs(run[f"tip_{k}"][in_window]).max(axis=0) for k in kinds}
    rel_strain = _rel(strain["nonlinear"], strain["linear"])
    rel_stim = _rel(stim["nonlinear"], stim["linear"])
    report = {
        **_stats(rel_strain, beam.mid, "strain_"),
        **_stats(rel_stim, beam.mid, "stimulus_"),
        **{f"tip_deflection_{k}_m": float(tip[k][1]) for k in kinds},
        **{f"tip_rotation_{k}_rad": float(tip[k][2]) for k in kinds},
        "tip_shortening_nonlinear_m": float(tip["nonlinear"][0]),
        "window_s": window,
        "elements": elements,
        "substeps": substeps,
        "delta": delta,
    }
    report["strain_rel_diff_at"] = {
        f"{d * 1e3:g}mm": float(np.interp(d, beam.mid, rel_strain))
        for d in (2e-3, 0.5 * plate.span, 0.9 * plate.span)
    }
    sites = {}
    for name, pos in (layouts or {}).items():
        dist = -np.asarray(pos, dtype=float)[:, 0]
        at = np.interp(dist, beam.mid, rel_strain)
        at_stim = np.interp(dist, beam.mid, rel_stim)
        sites[name] = {
            "strain_rel_diff_max": float(at.max()),
            "strain_rel_diff_median": float(np.median(at)),
            "stimulus_rel_diff_max": float(at_stim.max()),
            "above_10pct": bool(at.max() > 0.10),
        }
    report["layout_sites"] = sites
    plate_series = None
    for name, (plate, kind) in (plate_strains or {}).items():
        # the plate model against the beam: its linear theory against the beam's, and
        # its second-order model against the exact beam
        rel_plate, s_plate, at = _plate_against(plate, beam, strain[kind], times[in_window])
        entry = _stats(rel_plate, s_plate, "strain_")
        entry["against"] = f"the beam's {kind} strain"
        entry["layout_sites"] = {
            layout: float(np.interp(-np.asarray(pos, float)[:, 0], s_plate, rel_plate).max())
            for layout, pos in (layouts or {}).items()
        }
        report[f"plate_{name}_vs_beam"] = entry
        if name == "second_order":
            plate_series = {"s": s_plate, "rel": rel_plate, "strain": at}
    report["term_ladder"] = {
        "elements": ladder_elements,
        "rungs": term_ladder(
            beam,
            kin,
            k0 * sim.dt,
            times,
            substeps,
            in_window,
            strain["nonlinear"],
            ladder_elements,
            strain["linear"],
        ),
    }
    # the same without the span-wise loads of the deflection: how much of the difference is
    # the modulation of the tension by them (linear theory drops its effect on the bending)
    bare = Beam(replace(beam.p, deflection_in_plane=False))
    run0 = nominal_response(bare, kin, k0 * sim.dt, times, substeps, delta)
    rel0 = _rel(run0["nonlinear"][in_window], run0["linear"][in_window])
    report["without_deflection_in_plane_loads"] = _stats(rel0, beam.mid, "strain_")
    report["elastica"] = elastica_check(elements)
    report["runtime_s"] = time.perf_counter() - start
    series = {
        "s": beam.mid,
        "time": times[in_window],
        **strain,
        "strain_rel_diff": rel_strain,
        "stimulus_rel_diff": rel_stim,
        "plate_second_order": plate_series,
    }
    return report, series
