"""Workflow tests: dry-run plans, a quick run end to end, and rerun behaviour.

The quick run is shared by the whole session (``quick_run``, conftest.py); a test that runs
Snakemake on it works in a copy (:func:`copy_run`).
"""

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml
from workflow_helpers import ROOT, copy_project, planned, snakemake

from stochgram.geometry import min_distance
from stochgram.io import read_netcdf
from stochgram.models.wing.weber_report import CLAIMS
from stochgram.pipeline.docs import newest_reference
from stochgram.placement.curves import CurveNetwork
from stochgram.placement.select import REGISTRY

pytestmark = pytest.mark.workflow


OUTPUT_FILES = [
    "uav/gramian_deterministic.nc",
    "uav/measures.csv",
    "uav/cost_table.csv",
    "uav/cost_table.tex",
    "uav/summary.json",
    "figures/uav_measures.pdf",
    "figures/uav_measures.png",
    "wing/model.nc",
    "wing/nominal.nc",
    "wing/ensemble.nc",
    "wing/ensemble_test.nc",
    "wing/ensemble_common.nc",
    "wing/ensemble_per_step.nc",
    "wing/deterministic.nc",
    "wing/maps.nc",
    "wing/verification.json",
    "wing/full_order.json",
    "wing/mesh_convergence.json",
    "wing/pod_convergence.json",
    "figures/wing_pod_convergence.png",
    "figures/wing_model.png",
    "figures/encoder.png",
    "figures/wing_maps.pdf",
    "figures/wing_maps.png",
    "figures/wing_convergence.pdf",
    "figures/wing_convergence.png",
    "figures/wing_mesh_convergence.png",
    "placement/train/r1_w0.json",
    "placement/layouts/r1_w0.json",
    "placement/r1_w0.json",
    "placement/r3_w0.1.json",
    "placement/summary.csv",
    "placement/claims.json",
    "figures/placement_cost.pdf",
    "figures/placement_r3.png",
    "placement/certificates.csv",
    "figures/placement_gap.png",
    "noise_study/uav_positions.csv",
    "noise_study/uav_summary.json",
    "noise_study/wing_maps.nc",
    "noise_study/wing_summary.json",
    "figures/noise_study_uav.png",
    "figures/noise_study_wing.png",
    "estimation/wing_truth.nc",
    "estimation/wing.csv",
    "estimation/wing_summary.json",
    "estimation/uav.csv",
    "figures/estimation_wing.png",
    "figures/estimation_uav.png",
    "estimation/runs.nc",
    "estimation/designs/probability.json",
    "estimation/designs/spikes.json",
    "estimation/judge/probability.csv",
    "estimation/judge/spikes_errors.nc",
    "estimation/placement_for_estimation.csv",
    "estimation/layouts.json",
    "estimation/claims.json",
    "estimation/correlations.csv",
    "figures/placement_for_estimation.pdf",
    "figures/placement_for_estimation_layouts.png",
    "literature/mohren2018.csv",
    "literature/mohren2018_comparison.csv",
    "literature/mohren2018_layouts.json",
    "literature/weber/graded.json",
    "literature/weber.json",
    "literature/veins.json",
    "figures/literature.png",
    "figures/veins.png",
]


QUICK = yaml.safe_load((ROOT / "config/quick.yaml").read_text())


def segment_distance(p, polyline) -> float:
    """Distance (m) of the point p from a polyline (m, 2)."""
    a, b = polyline[:-1], polyline[1:]
    t = np.clip(np.einsum("sd,sd->s", p - a, b - a) / np.einsum("sd,sd->s", b - a, b - a), 0, 1)
    return float(np.min(np.linalg.norm(a + t[:, None] * (b - a) - p, axis=1)))


def copy_run(src: Path, dest: Path) -> Path:
    """A copy of a finished run (results and Snakemake metadata, mtimes kept)."""
    shutil.copytree(src, dest, symlinks=True)
    return dest


def test_default_config_plans_the_paper_jobs(tmp_path):
    root = copy_project(tmp_path)
    assert planned(root) == {
        "all": 1,
        "uav_gramians": 5,
        "uav_deterministic": 1,
        "uav_aggregate": 1,
        "uav_figure": 1,
        "wing_model": 1,
        "wing_nominal": 1,
        "wing_profile_model": 1,  # the graded wing, for the stiffness study and Weber's claims
        "wing_profile_nominal": 1,
        "wing_chunk": 2 + 5 + 2 + 2,  # training, test, common-noise and per-step-Q builds
        "wing_deterministic": 1,
        "wing_merge": 4,
        "wing_maps": 1,
        "wing_verification": 1,
        "wing_full_order": 1,
        "wing_mesh_variant": 5,  # paper and graded, each x1 and x2; graded with bending strain
        "wing_mesh_convergence": 1,
        "wing_pod_variant": 3,  # r = 10, 20 and the workflow's 14
        "wing_pod_convergence": 1,
        "literature_trials": 1,
        "literature_mohren2018": 1,
        "literature_weber_profile": 2,  # uniform and graded stiffness
        "literature_weber": 1,
        "literature_veins": 1,
        "literature_figure": 1,
        "docs_results": 1,  # the docs' results pages
        "wing_stiffness": 1,  # uniform against graded
        "wing_nonlinearity": 1,  # the beam, nonlinear against linear
        "wing_figures": 1,
        "wing_model_figures": 1,
        "placement_node_gramians": 2,  # training and test ensembles
        "placement_case": 20,  # one job per r, every w_nu
        "placement_qr_basis": 1,
        "placement_layouts": 20,
        "placement_evaluate": 20,
        "placement_summary": 1,
        "placement_figures": 1,
        "placement_certificates": 1,
        "placement_gap_figure": 1,
        "noise_study_uav": 2,
        "noise_study_uav_summary": 1,
        "noise_study_wing": 1,
        "estimation_truth": 1,
        "estimation_wing": 1,
        "estimation_uav": 1,
        "estimation_figures": 1,
        "estimation_runs": 1,
        "estimation_designs": 2,  # probability and spikes outputs
        "estimation_judge": 2,
        "estimation_placement": 1,
    }


def test_quick_run_writes_every_output(quick_run):
    res = quick_run / "results"
    for name in OUTPUT_FILES + ["uav/gramians_Q0.1.nc", "uav/gramians_Q1.nc"]:
        assert (res / name).stat().st_size > 0, name
    m = pd.read_csv(res / "uav/measures.csv")
    assert list(m.columns) == ["q", "build", "nu", "kappa", "det_root", "inv_det_root"]
    assert len(m) == 2 * 8
    c = pd.read_csv(res / "uav/cost_table.csv")
    assert list(c.columns) == ["q", "w_nu", "cost"] and len(c) == 4
    assert not list(res.rglob(".*.tmp")), "temporary files left behind"
    for log in ("uav/gramians_Q0.1.log", "uav/aggregate.log"):
        assert (res / "logs" / log).exists()
    assert (res / "benchmarks/uav_gramians/gramians_Q0.1.tsv").exists()
    ens = read_netcdf(res / "wing/ensemble.nc", variables=["W", "xi_center", "xi_halfdiff"])
    assert ens.sizes["build"] == 4 and ens["xi_center"].dtype == np.float32
    assert ens.sizes["node"] == 21 * 11 and ens["W"].shape[1:] == (21 * 11, 2, 2)
    assert read_netcdf(res / "wing/ensemble_test.nc").attrs["seed_label"] == "wing-test"
    maps = read_netcdf(res / "wing/maps.nc", variables=["nu_mean", "kappa_mean"])
    assert np.all(np.isfinite(maps["nu_mean"].values))
    summary = pd.read_csv(res / "placement/summary.csv")
    assert {"cost_train", "cost_test", "cost_test_se"} <= set(summary.columns)
    certs = pd.read_csv(res / "placement/certificates.csv")
    for table in (summary, certs):  # results name methods by their registry keys
        assert set(table["method"]) <= set(REGISTRY), set(table["method"]) - set(REGISTRY)
    assert set(certs.loc[certs.method == "relaxation", "w_nu"].isna()) == {True}
    assert set(certs["w_nu"].dropna()) == {0.0, 0.1}
    est = json.loads((res / "estimation/wing_summary.json").read_text())
    assert est["data_model"] == "simulated" and est["realisations"] == 8
    assert read_netcdf(res / "estimation/runs.nc").attrs["seed_label"] == "estimation/judge"
    pfe = pd.read_csv(res / "estimation/placement_for_estimation.csv")
    assert list(pfe.columns[:12]) == [
        "objective", "output_model", "horizon_s", "sigma_y", "r", "mse_phidot", "mse_omega",
        "mse_phidot_se", "mse_omega_se", "snr_phidot", "snr_omega", "layout_id",
    ]  # fmt: skip
    assert set(pfe["objective"]) == {"A", "D", "E", "P", "paper_w0", "paper_w0.1"}
    layouts = json.loads((res / "estimation/layouts.json").read_text())
    assert set(pfe["layout_id"]) <= set(layouts)
    claims = json.loads((res / "estimation/claims.json").read_text())
    assert {"best_objective_by_r", "ratio_to_paper", "resolvable", "a_optimal_gap"} <= set(claims)
    model = read_netcdf(res / "wing/model.nc")
    assert model.attrs["nonlinear"] == "second_order" and "so_g2" in model  # quick.yaml's
    nl = json.loads((res / "wing/nonlinearity.json").read_text())
    rungs = nl["term_ladder"]["rungs"]
    assert [len(r["terms"]) for r in rungs] == [0, 1, 2, 3]
    assert "against_linear_theory" in rungs[0]
    for key in ("plate_linear_vs_beam", "plate_second_order_vs_beam"):
        assert set(nl[key]["layout_sites"]) == {"w_nu = 0", "w_nu = 0.1"}, key
    fo = json.loads((res / "wing/full_order.json").read_text())
    assert fo["reduced_model"].startswith("linear theory of the model")
    pod = json.loads((res / "wing/pod_convergence.json").read_text())
    assert (pod["default_r"], pod["reference_r"], sorted(pod["pod_sizes"])) == (
        6,
        8,
        ["4", "6", "8"],
    )
    assert set(pod["default_vs_reference"]["layout_cost_change"]) == {"w0", "w0.1"}
    assert isinstance(pod["converged"], bool)
    weber = json.loads((res / "literature/weber.json").read_text())
    assert set(weber["claims"]) == set(CLAIMS) - {"five_sensors_near_peak"}  # quick r: 1, 3
    for name, claim in weber["claims"].items():
        assert claim["holds"] in ("holds", "does not hold"), name
        assert np.isfinite(claim["value"]) and claim["se"] >= 0, name
    veins = json.loads((res / "literature/veins.json").read_text())
    veins_cfg = QUICK["literature"]["veins"]
    network = CurveNetwork({c["name"]: c["points"] for c in veins_cfg["curves"]})
    for entry in [*veins["paper"].values(), veins["information"]]:
        pos = np.asarray(entry["veins"]["positions"])
        assert len(pos) == QUICK["placement"]["layout_r"]
        assert min_distance(pos[None])[0] >= QUICK["placement"]["d_allowed"] * (1 - 1e-9)
        for p in pos:  # every sensor on a vein, to round-off (m)
            assert min(segment_distance(p, c) for c in network.curves.values()) < 1e-12, p


def test_second_dry_run_has_nothing_to_do(quick_run, tmp_path):
    root = copy_run(quick_run, tmp_path / "run")
    assert planned(root, "--configfile", "config/quick.yaml") == {}


def test_new_noise_level_schedules_only_its_job_and_the_aggregates(quick_run, tmp_path):
    root = copy_run(quick_run, tmp_path / "run")
    cfg = yaml.safe_load((root / "config/quick.yaml").read_text())
    cfg["uav"]["noise_levels"].append(0.3)
    (root / "config/more.yaml").write_text(yaml.safe_dump(cfg))
    assert planned(root, "--configfile", "config/more.yaml") == {
        "all": 1,
        "uav_gramians": 1,
        "uav_aggregate": 1,
        "uav_figure": 1,
        "noise_study_uav": 2,  # both scenarios hold every level
        "noise_study_uav_summary": 1,
        "estimation_uav": 1,
        "estimation_figures": 1,
        "docs_results": 1,  # the cost table
    }


# --- rerun behaviour -------------------------------------------------------------------


# what the sweep's case files feed: the evaluation (held-out scores and certificates), the
# aggregates, the mesh study (the layout_r layouts) and the estimation study
SWEEP = {
    "placement_layouts": 2,
    "placement_evaluate": 2,
    "placement_summary": 1,
    "placement_figures": 1,
    "placement_certificates": 1,
    "placement_gap_figure": 1,
    "wing_mesh_variant": 3,
    "wing_mesh_convergence": 1,
    "wing_pod_variant": 3,
    "wing_pod_convergence": 1,
    "wing_nonlinearity": 1,  # the layouts' sites
    "estimation_wing": 1,
    "estimation_figures": 1,
    "estimation_judge": 2,  # the paper's layouts beside the designs
    "estimation_placement": 1,
    "literature_mohren2018": 1,  # the paper's layouts and the designs
    "literature_veins": 1,  # the layout_r layouts on the free wing
    "literature_figure": 1,
    "docs_results": 1,  # the docs' tables of the summary and the figures
}
PLACEMENT_ALL = {"placement_case": 2, **SWEEP}
LITERATURE = {"literature_mohren2018": 1, "literature_figure": 1, "docs_results": 1}
# Weber's claims: both stiffness profiles' studies, then the report
WEBER = {
    "literature_weber_profile": 2,
    "literature_weber": 1,
    "literature_figure": 1,
    "docs_results": 1,
}
DOCS = {"docs_results": 1}
WING_AFTER_ENCODER = {
    "all": 1,
    "wing_nominal": 1,
    "wing_profile_nominal": 1,
    "wing_chunk": 8,
    "wing_deterministic": 1,
    "wing_merge": 4,
    "wing_maps": 1,
    "wing_figures": 1,
    "wing_model_figures": 1,
    "wing_verification": 1,
    "wing_full_order": 1,
    "wing_stiffness": 1,
    "noise_study_wing": 1,
    "estimation_truth": 1,
    "estimation_runs": 1,
    "estimation_designs": 2,
    "placement_node_gramians": 2,
    "placement_qr_basis": 1,
    "literature_trials": 1,
    **WEBER,
    **PLACEMENT_ALL,
}
UAV_EST = {"estimation_uav": 1, "estimation_figures": 1}
UAV_STUDY = {"noise_study_uav": 2, "noise_study_uav_summary": 1}


@pytest.mark.parametrize(
    "module, expected",
    [
        ("models/wing/encoder.py", WING_AFTER_ENCODER),
        (
            "models/uav/model.py",
            {
                "all": 1,
                "uav_gramians": 2,
                "uav_deterministic": 1,
                "uav_aggregate": 1,
                "uav_figure": 1,
                **UAV_STUDY,
                **UAV_EST,
                **DOCS,
            },
        ),
        (
            "models/uav/tables.py",
            {"all": 1, "uav_aggregate": 1, "uav_figure": 1, **UAV_EST, **DOCS},
        ),
        ("fisher.py", {"all": 1, **UAV_STUDY}),
        ("models/wing/full_order.py", {"all": 1, "wing_full_order": 1}),
        (
            "models/wing/judge.py",
            {
                "all": 1,
                "estimation_judge": 2,
                "estimation_placement": 1,
                "literature_mohren2018": 1,  # reads the designs' table
                "literature_veins": 1,  # judges its design
                **WEBER,  # judges the layouts
            },
        ),
        (
            "models/wing/classification.py",
            {"all": 1, "literature_mohren2018": 1, **WEBER},
        ),
        ("placement/curves.py", {"all": 1, "literature_veins": 1, **DOCS}),
        ("pipeline/logs.py", {}),  # logging only: declared by no rule
    ],
)
def test_editing_a_library_module_reruns_exactly_its_users(quick_run, tmp_path, module, expected):
    root = copy_run(quick_run, tmp_path / "run")
    path = root / "workflow" / "stochgram" / module
    path.write_text(path.read_text() + "\n_AN_EDIT = 1\n")  # a change of code
    assert planned(root, "--configfile", "config/quick.yaml") == expected


def test_comments_docstrings_and_formatting_rerun_nothing(quick_run, tmp_path):
    """Only code changes count: a comment, a docstring, blank lines and a reformatted line
    in the module nearly every rule uses leave every job up to date."""
    root = copy_run(quick_run, tmp_path / "run")
    path = root / "workflow/stochgram/measures.py"
    text = path.read_text()
    edited = text.replace('"""Gramian-based', '"""Edited docstring. Gramian-based', 1)
    edited = edited.replace("import math\n", "import math  # a comment\n\n", 1)
    edited = edited.replace(
        "return 10.0 * n * np.finfo(float).eps",
        "return (10.0 * n\n            * np.finfo(float).eps)",
        1,
    )
    assert edited.count("Edited docstring") == 1 and "(10.0 * n" in edited
    path.write_text(edited + "\n# a trailing comment\n")
    assert planned(root, "--configfile", "config/quick.yaml") == {}
    # the same file with one number changed reruns its users (here: nearly all)
    path.write_text(edited.replace("10.0 * n", "11.0 * n", 1))
    assert planned(root, "--configfile", "config/quick.yaml").get("uav_aggregate") == 1


def edited_config(root: Path, edit) -> str:
    cfg = yaml.safe_load((root / "config/quick.yaml").read_text())
    edit(cfg)
    (root / "config/edited.yaml").write_text(yaml.safe_dump(cfg))
    return "config/edited.yaml"


@pytest.mark.parametrize(
    "edit, expected",
    [
        (
            lambda c: c["uav"]["noise_levels"].__setitem__(1, 2.0),
            {
                "all": 1,
                "uav_gramians": 1,
                "uav_aggregate": 1,
                "uav_figure": 1,
                **UAV_STUDY,
                **UAV_EST,
                **DOCS,
            },
        ),
        (
            lambda c: c["uav"]["paper"].update(corr_nu_invdet=0.5),
            {"all": 1, "uav_aggregate": 1, "uav_figure": 1, **UAV_EST, **DOCS},
        ),
        (lambda c: c["estimation"]["uav"].update(runs=3), {"all": 1, **UAV_EST}),
        (lambda c: c["noise_study"]["uav"].update(heading_noise=2e-3), {"all": 1, **UAV_STUDY}),
        (lambda c: c["wing"]["encoder"].update(c=12.0), {**WING_AFTER_ENCODER}),
        (
            lambda c: c["wing"]["basis"].update(modes_per_level=11),
            {**WING_AFTER_ENCODER, "wing_model": 1, "wing_profile_model": 1},
        ),
        (lambda c: c["wing"]["full_order"].update(substeps=3), {"all": 1, "wing_full_order": 1}),
        (
            lambda c: c["wing"]["mesh_study"].update(builds=3),
            {"all": 1, "wing_mesh_variant": 3, "wing_mesh_convergence": 1},
        ),
        (
            lambda c: c["estimation"]["wing"].update(realisations=9),
            {"all": 1, "estimation_truth": 1, "estimation_wing": 1, "estimation_figures": 1},
        ),
        (
            lambda c: c["placement"].update(test_builds=4),  # test chunks, then the evaluation
            {
                "all": 1,
                "wing_chunk": 2,
                "wing_merge": 1,
                "placement_node_gramians": 1,
                "placement_evaluate": 2,
                "placement_summary": 1,
                "placement_figures": 1,
                "placement_certificates": 1,
                "placement_gap_figure": 1,
                "estimation_placement": 1,  # the correlations' test-ensemble measures
                "literature_veins": 1,  # scores on the test builds
                **LITERATURE,  # reads the designs' table
            },
        ),
        (
            lambda c: c["estimation"]["placement"].update(realisations=7),
            {
                "all": 1,
                "estimation_runs": 1,
                "estimation_designs": 2,
                "estimation_judge": 2,
                "estimation_placement": 1,
                "literature_veins": 1,  # judges on the runs
                **LITERATURE,
            },
        ),
        (
            lambda c: c["placement"]["sensors"].append(2),
            {
                "all": 1,
                "placement_case": 1,  # the new r's cases, both weights
                "placement_layouts": 1,
                "placement_evaluate": 1,
                "placement_summary": 1,
                "placement_figures": 1,
                "placement_certificates": 1,
                "placement_gap_figure": 1,
                "estimation_wing": 1,
                "estimation_figures": 1,
                "estimation_designs": 2,
                "estimation_judge": 2,
                "estimation_placement": 1,
                **LITERATURE,
            },
        ),
        (
            lambda c: c["placement"]["w_nu"].append(1.0),
            # each r's job reruns for its new case (the old ones come out the same)
            {"all": 1, "placement_case": 2, "noise_study_wing": 1, "wing_stiffness": 1, **SWEEP},
        ),
        (
            lambda c: c["placement"]["pso"].update(iterations=6),
            {"all": 1, "wing_stiffness": 1, **PLACEMENT_ALL},  # its layouts are PSO's too
        ),
        (
            lambda c: c["wing"]["stiffness_study"].update(builds=1),
            {"all": 1, "wing_stiffness": 1},
        ),
        (
            lambda c: c["wing"]["nonlinearity"].update(elements=30),
            {"all": 1, "wing_nonlinearity": 1},
        ),
        (
            lambda c: c["wing"]["pod_study"].update(builds=3),
            {"all": 1, "wing_pod_variant": 3, "wing_pod_convergence": 1},
        ),
        (
            lambda c: c["literature"]["mohren2018"].update(random_layouts=3),
            {"all": 1, **LITERATURE},
        ),
        (
            lambda c: c["literature"]["mohren2018"].update(trials=5),
            {"all": 1, "literature_trials": 1, "literature_mohren2018": 1, **WEBER},
        ),
        (lambda c: c["literature"]["weber"].update(random_layouts=2), {"all": 1, **WEBER}),
        (  # the report's resampling only
            lambda c: c["literature"]["weber"].update(bootstrap=300),
            {"all": 1, "literature_weber": 1, "literature_figure": 1, **DOCS},
        ),
        (
            lambda c: c["literature"]["veins"].update(arc_step=1e-3),
            {"all": 1, "literature_veins": 1, **DOCS},
        ),
        (  # a new r runs alone, then the comparison
            lambda c: c["wing"]["pod_study"]["pod_modes"].append(9),
            {"all": 1, "wing_pod_variant": 1, "wing_pod_convergence": 1},
        ),
    ],
)
def test_config_changes_rerun_only_the_jobs_that_use_them(quick_run, tmp_path, edit, expected):
    root = copy_run(quick_run, tmp_path / "run")
    assert planned(root, "--configfile", edited_config(root, edit)) == expected


# --- determinism and faults ------------------------------------------------------------


#: A part of the quick DAG that runs every kind of stage with randomness (UAV ensembles, wing
#: chunks of the training and test ensembles, a placement case and its evaluation, the UAV
#: noise study): the determinism and fault tests run it instead of the whole DAG.
#: The randomised part of the DAG that the interruption test runs: the UAV's noise levels and
#: the wing's model, nominal run and training chunks (every job kind that draws from a seed
#: and is merged from parts; the test ensemble, the noise studies and the placement cases
#: draw the same way and are left to the shared run, to keep the suite short).
TARGETS = [
    "results/uav/measures.csv",
    "results/wing/ensemble.nc",
]


def outputs(root: Path) -> dict[str, Path]:
    res = root / "results"
    return {
        str(p.relative_to(res)): p
        for p in sorted(res.rglob("*"))
        if p.suffix in (".nc", ".csv", ".json") and not p.name.startswith(".")
    }


def _without_runtimes(value):
    if isinstance(value, dict):
        return {k: _without_runtimes(v) for k, v in value.items() if not k.startswith("runtime")}
    if isinstance(value, list):
        return [_without_runtimes(v) for v in value]
    return value


def assert_same_outputs(a: Path, b: Path) -> None:
    """Every output of run a (NetCDF data variables, CSV columns, JSON values) equals run b's,
    bit for bit, except wall-clock runtimes (measurements of the run, not results)."""
    oa, ob = outputs(a), outputs(b)
    assert oa, "run a has no outputs"
    assert set(oa) <= set(ob), sorted(set(oa) - set(ob))
    for name in oa:
        if name.endswith(".csv"):
            ca, cb = pd.read_csv(oa[name], dtype=str), pd.read_csv(ob[name], dtype=str)
            keep = [c for c in ca.columns if not c.startswith("runtime")]
            pd.testing.assert_frame_equal(ca[keep], cb[keep], obj=name)
        elif name.endswith(".json"):
            ja, jb = (json.loads(p.read_text()) for p in (oa[name], ob[name]))
            assert _without_runtimes(ja) == _without_runtimes(jb), name
        else:
            da, db = read_netcdf(oa[name]), read_netcdf(ob[name])
            assert set(da.data_vars) == set(db.data_vars), name
            for v in da.data_vars:
                assert np.array_equal(da[v].values, db[v].values, equal_nan=True), (name, v)


def assert_no_half_written_outputs(root: Path) -> None:
    for path in outputs(root).values():
        if path.suffix == ".nc":
            read_netcdf(path)  # raises on a truncated file
        elif path.suffix == ".csv":
            pd.read_csv(path)
        else:
            json.loads(path.read_text())


def interrupt(root: Path, sig: int, started: str) -> None:
    """Start the TARGETS run with -j2 and send ``sig`` to its process group half a second
    after the job that writes the log ``started`` began; wait for the run to end."""
    cmd = [sys.executable, "-m", "snakemake", *TARGETS, "--cores", "2", "--rerun-incomplete"]
    cmd += ["--configfile", "config/quick.yaml"]
    proc = subprocess.Popen(
        cmd, cwd=root, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    log = root / started
    deadline = time.monotonic() + 120
    while not log.exists() and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.05)
    assert proc.poll() is None, f"the run ended before {started} was written"
    time.sleep(0.5)  # mid-job
    os.killpg(proc.pid, sig)
    try:
        proc.wait(timeout=60)
    except subprocess.TimeoutExpired as err:
        ps = subprocess.run(
            ["ps", "-o", "pid,stat,etime,cmd", "-g", str(proc.pid)], capture_output=True, text=True
        ).stdout
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=60)
        if sig != signal.SIGTERM:
            raise AssertionError(
                f"snakemake did not end within 60 s of signal {sig}:\n{ps}"
            ) from err
        # Snakemake 9.27's SIGTERM handler takes the scheduler's non-reentrant lock: if the
        # main thread holds it when the signal lands, the run hangs (docs/running.md: Faults). The
        # run is then killed, as a user would; what is tested is what that leaves behind.
        warnings.warn(f"snakemake hung after SIGTERM (its lock), killed:\n{ps}", stacklevel=2)


def test_interrupted_runs_recover_and_a_j1_run_equals_the_j2_run(quick_run, tmp_path):
    """One run of the randomised part of the DAG, SIGTERM-ed while the wing model builds,
    restarted and SIGKILL-ed while the training ensemble's chunks run, then completed with
    one core: no half-written output at any point, and every output equals the shared -j2
    run bit for bit. Then one chunk deleted and rerun alone comes out the same."""
    root = copy_project(tmp_path)
    interrupt(root, signal.SIGTERM, "results/logs/wing/model.log")
    assert not (root / "results/wing/ensemble.nc").exists()
    assert_no_half_written_outputs(root)
    interrupt(root, signal.SIGKILL, "results/logs/wing/ensemble_0.log")
    assert not (root / "results/wing/ensemble.nc").exists()
    assert_no_half_written_outputs(root)
    snakemake(root, "--unlock")
    snakemake(
        root, *TARGETS, "--configfile", "config/quick.yaml", "--rerun-incomplete", "--cores", "1"
    )
    assert_same_outputs(root, quick_run)
    target = "results/wing/chunks/ensemble_1.nc"
    before = read_netcdf(root / target)
    (root / target).unlink()
    snakemake(root, target, "--configfile", "config/quick.yaml")
    after = read_netcdf(root / target)
    for v in before.data_vars:
        assert np.array_equal(before[v].values, after[v].values), v


def test_a_second_clone_runs_its_own_library_from_another_working_directory(tmp_path):
    """snakemake -s <clone>/Snakefile --directory <elsewhere>, with the environment's
    stochgram installed from this checkout, not the clone: the DAG plans, a real job writes
    only into the working directory and imports the clone's library (its log says so), and
    an edit of the clone's code reruns exactly its users."""
    (tmp_path / "clone").mkdir()
    clone = copy_project(tmp_path / "clone")
    installed = subprocess.run(
        [sys.executable, "-c", "import stochgram; print(stochgram.__file__)"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        check=True,
    ).stdout.strip()
    assert not Path(installed).is_relative_to(clone), installed  # the env points elsewhere
    work = tmp_path / "elsewhere"
    work.mkdir()
    args = ["-s", str(clone / "Snakefile"), "--directory", str(work)]
    args += ["--configfile", str(clone / "config/quick.yaml")]
    plan = planned(work, *args)
    assert plan["all"] == 1 and plan["placement_case"] > 0, plan
    target = "results/uav/gramian_deterministic.nc"
    snakemake(work, target, *args)  # targets first: --configfile takes several values
    assert (work / target).exists()
    assert not (clone / "results").exists()
    first = (work / "results/logs/uav/gramian_deterministic.log").read_text().splitlines()[0]
    assert first.endswith(f"from {clone / 'workflow/stochgram'}"), first
    assert (work / "results/code/stochgram/models/uav/model.py.sha256").is_file()
    assert planned(work, target, *args) == {}
    model = clone / "workflow/stochgram/models/uav/model.py"
    model.write_text(model.read_text() + "\n# a comment\n")
    assert planned(work, target, *args) == {}
    model.write_text(model.read_text() + "\n_AN_EDIT = 1\n")
    assert planned(work, target, *args) == {"uav_deterministic": 1}


# --- bad input, report, profiles -------------------------------------------------------


def test_truncated_input_netcdf_fails_with_its_name_and_writes_nothing(quick_run, tmp_path):
    root = copy_run(quick_run, tmp_path / "run")
    model = root / "results/wing/model.nc"
    data = model.read_bytes()
    model.write_bytes(data[: len(data) // 2])
    proc = snakemake(root, "--configfile", "config/quick.yaml", check=False)
    assert proc.returncode != 0
    assert "model.nc is not a readable NetCDF file" in proc.stdout + proc.stderr
    # the failed jobs removed their old outputs and wrote none; jobs not started kept theirs
    before = [
        p.relative_to(quick_run)
        for p in (quick_run / "results").rglob("*")
        if p.is_file() and not {"logs", "benchmarks"} & set(p.relative_to(quick_run).parts)
    ]
    missing = [rel for rel in before if not (root / rel).exists()]
    assert missing, "no job that reads model.nc started"
    for rel in before:
        if (root / rel).exists() and rel != model.relative_to(root):
            assert (root / rel).read_bytes() == (quick_run / rel).read_bytes(), rel
    assert not list((root / "results").rglob(".*.tmp"))


def test_html_report_builds(quick_run, tmp_path):
    root = copy_run(quick_run, tmp_path / "run")
    snakemake(root, "--configfile", "config/quick.yaml", "--report", "results/report.html")
    html = (root / "results/report.html").read_text(errors="ignore")
    assert len(html) > 10_000
    for word in ("uav_measures.png", "wing_maps.png", "UAV", "Wing", "veins.png"):
        assert word in html, word
    # the home page names the config that made the run, and says a quick run is not the paper's
    for word in ("config/quick.yaml", "tiny test variant", "(seed 7)"):
        assert word in html, word
    # a caption says what the run drew: the quick run's two r get no polynomial fit
    assert "placement_cost.png" in html and "fourth-degree polynomial" not in html
    plate = QUICK["wing"]["plate"]  # captions quote the run's config, not the paper's
    size = f"{plate['span'] * 1e3:g} x {plate['chord'] * 1e3:g} mm"
    assert size in html, size


def test_slurm_profile_refuses_its_placeholders_and_plans_the_dag(tmp_path):
    pytest.importorskip("snakemake_executor_plugin_slurm")  # requirements-slurm.txt
    root = copy_project(tmp_path)
    with pytest.raises(AssertionError, match="default resource 'slurm_(account|partition)' is"):
        planned(root, "--workflow-profile", "profiles/slurm")
    resources = ["slurm_account=lab", "slurm_partition=short", "mem_mb=1000", "runtime=5"]
    counts = planned(
        root, "--workflow-profile", "profiles/slurm", "--default-resources", *resources
    )
    assert counts["wing_chunk"] == 11 and counts["uav_gramians"] == 5


#: The smallest node the SLURM profile is sized for (its header says so).
NODE = {"cpus_per_task": 2, "mem_mb": 8000}


def test_every_job_and_group_of_the_slurm_profile_fits_the_stated_node():
    """A job or group larger than every node stays PENDING for ever on SLURM, silently."""
    profile = yaml.safe_load((ROOT / "profiles/slurm/config.yaml").read_text())
    default = profile["default-resources"]
    res = {
        rule: {k: r.get(k, default[k]) for k in NODE}
        for rule, r in profile["set-resources"].items()
    }
    for rule, r in res.items():
        assert all(r[k] <= NODE[k] for k in NODE), (rule, r)
    members: dict[str, list[str]] = {}
    for rule, group in profile.get("groups", {}).items():
        members.setdefault(group, []).append(rule)
    for group, rules in members.items():  # at worst every component is the largest rule
        n = profile.get("group-components", {}).get(group, 1)
        for k in NODE:
            assert n * max(res[r][k] for r in rules) <= NODE[k], (group, k)
    assert "squeue" == profile["slurm-status-command"]  # works without accounting


def test_every_rule_has_resources_in_the_slurm_profile():
    """scripts/slurm_resources.py writes an entry for every rule that ran; the profile in
    the repository must cover every rule of the workflow but the target rule."""
    profile = yaml.safe_load((ROOT / "profiles/slurm/config.yaml").read_text())
    rules = set()
    for smk in (ROOT / "workflow/rules").glob("*.smk"):
        text = smk.read_text()
        rules |= set(re.findall(r"^rule (\w+):", text, flags=re.M))
        rules |= set(re.findall(r"^use rule \w+ as (\w+) with:", text, flags=re.M))
    assert rules - set(profile["set-resources"]) == set()
    for name, res in profile["set-resources"].items():
        assert res["mem_mb"] >= 500 and res["runtime"] >= 5, name
    # SLURM limits the job's cgroup: the rule's measured peak plus the job's two Snakemake
    # processes and file cache (about 100 MB over the script's peak in scripts/slurm_smoke.sh)
    for name, (_, mb) in profile_measured().items():
        assert profile["set-resources"][name]["mem_mb"] >= mb + 150, name


def profile_measured() -> dict[str, tuple[float, float]]:
    """Each rule's measured wall time (s) and peak memory (MB; 0 where not sampled, for jobs
    under a second) in the default run, from the SLURM profile's resource comments (written
    by scripts/slurm_resources.py)."""
    text = (ROOT / "profiles/slurm/config.yaml").read_text()
    found = re.findall(r"^  (\w+):  # measured ([\d.]+) s, (?:(\d+) MB|memory)", text, re.M)
    return {rule: (float(s), float(mb or 0)) for rule, s, mb in found}


def test_only_light_rules_run_on_the_submit_host():
    """The Snakefile's localrules run inside the Snakemake process on a cluster's submit
    host: each must be measured at most 10 s and 600 MB in the default run (the profile's
    resource comments, written by scripts/slurm_resources.py)."""
    block = re.search(r"^localrules:\n((?:    \w+,\n)+)", (ROOT / "Snakefile").read_text(), re.M)
    local = set(re.findall(r"\w+", block.group(1)))
    cost = profile_measured()
    assert local <= set(cost), local - set(cost)
    heavy = {r: cost[r] for r in local if cost[r][0] > 10 or cost[r][1] > 600}
    assert heavy == {}, heavy
    assert len(local) >= 10  # the figure, table and page rules of the workflow


@pytest.mark.parametrize(
    "edit, message",
    [
        (
            lambda c: c["literature"]["veins"]["curves"].append(
                {"name": "stray", "points": [[-0.001, 0.0], [-0.06, 0.0]]}
            ),
            "literature.veins.curves: curve 'stray' leaves the wing",
        ),
        (
            lambda c: c["literature"]["veins"].update(horizon=0.03),
            "literature.veins.horizon: 0.03 s is not one of",
        ),
        (
            lambda c: c["literature"]["weber"].update(horizon=0.01005),
            "literature.weber.horizon",
        ),
    ],
)
def test_bad_literature_settings_are_refused_when_the_config_is_read(tmp_path, edit, message):
    """Before any job runs: the workflow's parse names the key (and the curve)."""
    root = copy_project(tmp_path)
    with pytest.raises(AssertionError, match=re.escape(message)):
        planned(root, "--configfile", edited_config(root, edit))


def test_docs_render_the_runs_results_with_warnings_as_errors(quick_run, tmp_path):
    """The results pages come from the run's files (a number on them is the file's), and the
    site builds with warnings as errors (the API reference is left to the full build)."""
    pytest.importorskip("sphinx")
    pages = quick_run / "results/docs"
    weber = json.loads((quick_run / "results/literature/weber.json").read_text())
    text = (pages / "literature.md").read_text()
    claim = weber["claims"]["accuracy"]
    assert f"{claim['value']:.3g} ± {claim['se']:.2g}" in text
    summary = pd.read_csv(quick_run / "results/placement/summary.csv")
    row = summary[(summary["r"] == QUICK["placement"]["layout_r"])].iloc[0]
    assert f"{row['cost_train']:.4g}" in (pages / "placement.md").read_text()
    env = {**os.environ, "STOCHGRAM_RESULTS": str(quick_run / "results")}
    env["STOCHGRAM_DOCS_NO_API"] = "1"
    out = tmp_path / "html"
    proc = subprocess.run(
        [sys.executable, "-m", "sphinx", "-W", "-E", "-q", "-b", "html", "docs", str(out)],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert proc.returncode == 0, proc.stderr
    html = (out / "results/literature.html").read_text()
    assert "Weber" in html and (out / "_images").is_dir()
    # the Performance page shows the newest release reference's figures
    newest = newest_reference(ROOT / "benchmarks/reference")
    ref = json.loads(newest.read_text())
    perf = (out / "performance.html").read_text()
    assert f"{ref['workflow']['job_wall_s']:.0f} job wall-s" in perf, newest
    assert ref["cpu"]["model"] in perf and (out / "gallery/index.html").is_file()
