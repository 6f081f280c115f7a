"""Sensors on veins: the r-sensor layouts of the wing with every sensor on a vein.

The seed paper's future work asks for sensors "constrained to be on the vein of an insect
wing". The veins are polylines in the wing frame (``literature.veins.curves``), a
:class:`stochgram.placement.curves.CurveNetwork`; the venation the project ships is
illustrative, not measured. Two objectives, each against the same objective on the free
wing:

- the paper's ``kappa + w_nu nu`` on the training ensemble: the best node design on points
  along the veins (greedy + 1-swaps on points ``arc_step`` apart along each vein) seeds PSO on the
  veins' arc length, refined by the interior point (:func:`~stochgram.placement.pso_ipm`);
  scored on the training builds and on the held-out test builds (paired over builds);
- an information design (A: ``tr F^-1`` of the noise-free sensitivity of the ``probability``
  output, :mod:`.design`) on the points along the veins; scored by its design cost and by
  held-out estimation (:mod:`.judge`, ML; the free and the vein layout see the same
  measurement noise, so the MSE ratio is paired over realisations).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ...placement.continuous import pso_ipm
from ...placement.curves import CurveNetwork
from ...placement.pso import SwarmOptions
from ...placement.select import select
from ...seeds import job_seed
from .design import DESIGN_OBJECTIVES, EstimationProblem, design_layouts
from .judge import estimate, paired_ratio
from .placement.domain import PlacementProblem

__all__ = ["information_on_veins", "paper_on_veins", "veins_figure"]


def _paired(a: np.ndarray, b: np.ndarray) -> dict:
    ratio, se = paired_ratio(a, b)
    return {"ratio": ratio, "se": se}


def paper_on_veins(
    problem: PlacementProblem,
    test: PlacementProblem,
    network: CurveNetwork,
    free: dict[float, np.ndarray],
    *,
    r: int,
    arc_step: float,
    seed,
    pso: dict,
    refine_maxiter: int,
) -> dict:
    """The paper's objective on the veins per weight, against the free wing's layout.

    Parameters
    ----------
    problem, test : PlacementProblem
        The training and the held-out test ensemble (same sensors and spacing).
    free : dict
        w_nu -> the free wing's r-sensor layout (r, 2) (m), the placement sweep's.
    arc_step : float
        Arc-length step between the node design's candidate points along the veins (m).
    seed : SeedSequence or int
        PSO run k of weight w: child k of ``job_seed(seed, "literature", "veins", w)``.
    pso : dict
        ``runs, particles, iterations, inertia, c1, c2, vmax, patience`` (``placement.pso``).
    """
    problem = replace(problem, compiled=True)
    pts, s = network.sample(arc_step)
    W = problem.point_gramians(pts)
    out = {}
    for w, free_pos in free.items():
        p = problem.with_weight(w)
        node = select(
            W,
            r,
            objective=p.objective,
            method="grid",
            coords=pts,
            d_allowed=p.d_allowed,
            certify=False,
            dims=("candidate", "build", "row", "col"),
        )
        runs = int(pso["runs"])
        rngs = [
            np.random.default_rng(c)
            for c in job_seed(seed, "literature", "veins", f"w={w:g}").spawn(runs)
        ]
        sel = pso_ipm(
            network.domain(p.domain()),
            r,
            rngs,
            swarm=SwarmOptions.from_config(pso),
            init=s[node.outputs][:, None],
            refine_maxiter=refine_maxiter,
        )
        t = test.with_weight(w)
        vein_test, free_test = t.build_costs(sel.positions), t.build_costs(np.asarray(free_pos))
        out[f"w{w:g}"] = {
            "w_nu": float(w),
            "veins": {
                "positions": sel.positions.tolist(),
                "arc_length_m": sel.info["layout"][:, 0].tolist(),
                "curve": [network.names[k] for k in network.curve_of(sel.info["layout"][:, 0])],
                "cost": float(sel.cost),
                "node_design_cost": float(node.cost),
                "test_cost": float(vein_test.mean()),
            },
            "free": {
                "positions": np.asarray(free_pos).tolist(),
                "cost": float(p.cost(np.asarray(free_pos)[None])[0]),
                "test_cost": float(free_test.mean()),
            },
            "test_cost_ratio": _paired(vein_test, free_test),
            "test_builds": int(vein_test.size),
        }
    return out


def information_on_veins(
    problem: EstimationProblem,
    truth: np.ndarray,
    network: CurveNetwork,
    *,
    r: int,
    arc_step: float,
    design: str,
    horizon: float,
    sigma_y: float,
    d_allowed: float,
    seed,
) -> dict:
    """The information design ``design`` on the points along the veins and on the free
    wing's candidates, by its cost and by held-out estimation (paired noise): MSE of
    (phidot, omega) summed, its SE, and each state's SNR ``|delta| / RMSE``."""
    objective = {design: DESIGN_OBJECTIVES[design]}
    found = {}
    for name, pts in (("veins", network.sample(arc_step)[0]), ("free", problem.candidates)):
        info = problem.candidate_information(pts, "probability", [horizon])[:, 0]
        found[name] = design_layouts(info, pts, [r], objective, d_allowed)[0]
    err = {}
    for name, d in found.items():
        rng = np.random.default_rng(job_seed(seed, "literature", "veins", "noise", design))
        pos = np.asarray(d["positions"])
        est = estimate(problem, truth, pos, "probability", horizon, rng, sigma_y=sigma_y)
        err[name] = (est["ml"] - problem.delta) ** 2  # (realisation, state)
    out = {
        name: {
            "positions": d["positions"],
            "design_cost": float(d["cost"]),
            "mse": float(err[name].sum(axis=1).mean()),
            "mse_se": float(err[name].sum(axis=1).std(ddof=1) / np.sqrt(err[name].shape[0])),
            "snr": dict(
                zip(
                    ("phidot", "omega"),
                    (np.abs(problem.delta) / np.sqrt(err[name].mean(axis=0))).tolist(),
                    strict=True,
                )
            ),
        }
        for name, d in found.items()
    }
    return out | {
        "objective": design,
        "horizon_s": horizon,
        "sigma_y": sigma_y,
        "mse_units": "(rad/s)^2, phidot and omega summed",
        "mse_ratio": _paired(err["veins"].sum(axis=1), err["free"].sum(axis=1)),
        "realisations": int(truth.shape[0]),
    }


def veins_figure(report: dict, network: CurveNetwork, span: float, chord: float):
    """The layouts on the veins (filled) and on the free wing (open), one panel per
    objective, with the held-out ratios (veins over free) in the titles."""
    import matplotlib.pyplot as plt

    panels = [(k, v) for k, v in report["paper"].items()] + [("info", report["information"])]
    fig, axes = plt.subplots(
        1, len(panels), figsize=(7.0, 2.6), layout="constrained", sharey=True, squeeze=False
    )
    for k, (ax, (name, entry)) in enumerate(zip(axes[0], panels, strict=True)):
        ax.add_patch(
            plt.Rectangle(
                (-span * 1e3, -chord / 2 * 1e3),
                span * 1e3,
                chord * 1e3,
                fill=False,
                lw=0.8,
                color="black",
            )
        )
        for i, pts in enumerate(network.curves.values()):
            ax.plot(
                pts[:, 0] * 1e3,
                pts[:, 1] * 1e3,
                color="0.6",
                lw=1.5,
                label="veins (illustrative)" if i == 0 else None,
            )
        free, veins = (
            np.asarray(entry["free"]["positions"]),
            np.asarray(entry["veins"]["positions"]),
        )
        ax.plot(
            free[:, 0] * 1e3, free[:, 1] * 1e3, "o", mfc="none", mec="C0", ms=5, label="free wing"
        )
        ax.plot(veins[:, 0] * 1e3, veins[:, 1] * 1e3, "o", color="C3", ms=4, label="on veins")
        if name == "info":
            ratio = entry["mse_ratio"]
            title = (
                f"{entry['objective']} design: MSE ratio {ratio['ratio']:.2f} ± {ratio['se']:.2f}"
            )
        else:
            ratio = entry["test_cost_ratio"]
            title = f"κ + {entry['w_nu']:g} ν: test-cost ratio"
            title += f" {ratio['ratio']:.2f} ± {ratio['se']:.2f}"
        ax.set_title(f"({'abcd'[k]}) {title}", fontsize=7)
        ax.set_xlabel("x (mm), root at 0")
        ax.set_aspect("equal")
    axes[0, 0].set_ylabel("y (mm), leading edge up")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncol=3, frameon=False, fontsize=7)
    return fig
