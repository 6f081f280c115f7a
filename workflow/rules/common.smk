# Shared helpers: config validation, library-module inputs, wildcard labels.
import datetime
import functools
import os
import sys
from pathlib import Path

# The checkout holding this workflow (this file is workflow/rules/common.smk), also when it
# runs from another working directory (--directory) or as a module of another workflow.
ROOT = Path(str(workflow.current_basedir)).resolve().parents[1]
sys.path.insert(0, str(ROOT / "workflow"))
from stochgram.geometry import max_sensors  # noqa: E402
from stochgram.pipeline.config import refuse_placeholders, validate_config  # noqa: E402
from stochgram.pipeline.deps import (  # noqa: E402
    code_stamp,
    library_modules,
    use_disk_cache,
)
from stochgram.pipeline.provenance import checkout_version, use_checkout  # noqa: E402
from stochgram.models.wing.stiffness_profiles import STIFFNESS  # noqa: E402

validate_config(config, ROOT / "workflow" / "schemas" / "config.schema.yaml")
# What made this run, for the HTML report's home page (workflow/report/workflow.rst); added
# after validation; no rule reads it but docs_results (the version), so it reruns nothing.
config["made_by"] = {
    "configfiles": [os.path.relpath(f, ROOT) for f in workflow.configfiles],
    "version": checkout_version(ROOT),
    "date": datetime.date.today().isoformat(),
}
refuse_placeholders(getattr(workflow.resource_settings.default_resources, "args", None))

# The jobs import the library of this checkout, the code whose stamps are their inputs,
# whatever the environment has installed (stochgram.pipeline.provenance).
use_checkout(ROOT / "workflow" / "stochgram")

# glibc's malloc gives freed temporaries above its dynamic mmap threshold back to the
# system and page-faults the next ones in; with the threshold fixed at 64 MiB (and trimming
# from 256 MiB) the placement evaluation runs 13-17 % faster (python
# benchmarks/malloc.py). Allocation changes no number. The jobs inherit it; a value the
# user set is kept; other C libraries ignore it.
os.environ.setdefault(
    "GLIBC_TUNABLES",
    "glibc.malloc.mmap_threshold=67108864:glibc.malloc.trim_threshold=268435456",
)


wildcard_constraints:
    q=r"[0-9]+(\.[0-9]+)?(e-?[0-9]+)?",
    c=r"[0-9]+",
    r=r"[0-9]+",
    w=r"[0-9]+(\.[0-9]+)?(e-?[0-9]+)?",


CODE_STAMPS = "results/code"
# what parsing the library gives, kept between Snakemake starts (keyed by the files' bytes)
use_disk_cache(".snakemake/stochgram_parsed.json")
stamp = functools.cache(
    lambda module: str(code_stamp(module, ROOT / "workflow", CODE_STAMPS))
)


def lib(script):
    """Code stamps of the library modules the rule's script imports (transitively), as
    inputs of the rule.

    A stamp (stochgram.pipeline.deps.code_stamp) holds the hash of a module's code without
    comments, docstrings or formatting, and is rewritten only when that hash changes: a
    change of code reruns exactly the rules whose scripts use the module, a comment or a
    docstring reruns nothing. The stamps live in the working directory (Snakemake's, i.e.
    ``--directory``) under results/code/; to rerun a rule whatever changed, use
    ``snakemake -R <rule>`` (or ``--forcerun``).
    """
    found = library_modules(ROOT / "scripts" / script, ROOT / "workflow" / "stochgram")
    return [stamp(f) for f in found]


def canonical(value):
    """Params in a canonical form (dict keys sorted, recursively).

    Snakemake compares params by their text: without this, reordering keys in the
    config would rerun jobs whose parameters did not change.
    """
    if isinstance(value, dict):
        return {k: canonical(value[k]) for k in sorted(value)}
    if isinstance(value, (list, tuple)):
        return [canonical(v) for v in value]
    return value


def qlabel(q):
    """Wildcard label of a noise level (shortest round-trip form, e.g. 0.05)."""
    return f"{float(q):g}"


def check_placement_fits():
    """Fail before any job if the sensors cannot keep d_allowed on the wing (disc packing)."""
    p, plate = config["placement"], config["wing"]["plate"]
    d = p["d_allowed"]
    fit = max_sensors(plate["span"], plate["chord"], d)
    if max(p["sensors"]) > fit:
        raise ValueError(
            f"config key 'placement.sensors': {max(p['sensors'])} sensors cannot be "
            f"placement.d_allowed = {d} m apart on the wing; at most {fit} fit"
        )


check_placement_fits()


def check_estimation_placement():
    """Fail before any job on horizons or a spike bin that are no whole number of samples,
    and on a sensor patch that does not fit on the wing's chord."""
    e = config["estimation"]["placement"]
    dt = config["wing"]["simulation"]["dt"]
    for key, values in (("horizons", e["horizons"]), ("spike_bin", [e["spike_bin"]])):
        for v in values:
            if abs(v / dt - round(v / dt)) > 1e-9 * v / dt:
                raise ValueError(
                    f"config key 'estimation.placement.{key}': {v} s is not a multiple of "
                    f"wing.simulation.dt = {dt} s"
                )
    size, chord = config["placement"]["sensor_size"], config["wing"]["plate"]["chord"]
    if not 0 <= size < chord:
        raise ValueError(
            f"config key 'placement.sensor_size': {size} m must be >= 0 and smaller than "
            f"the chord ({chord} m)"
        )


check_estimation_placement()
# How a sensor reads the wing and how close two may be: every job that builds a placement
# problem gets exactly these (stochgram.models.wing.placement.domain.PlacementProblem).
SENSORS = canonical({k: config["placement"][k] for k in ("d_allowed", "sensor_size")})
# The stiffness profiles the workflow does not run (wing_profile_model and
# wing_profile_nominal build them once).
OTHER_PROFILES = [p for p in STIFFNESS if p != config["wing"]["stiffness"]]
# The wing's studies: their settings change their own jobs only.
WING_STUDIES = (
    "full_order",
    "mesh_study",
    "stiffness_study",
    "nonlinearity",
    "pod_study",
)


def wing_study_params(study):
    """The wing config a study's job reads: the run's and its own section."""
    wing = config["wing"]
    return canonical(
        {**{k: v for k, v in wing.items() if k not in WING_STUDIES}, study: wing[study]}
    )


# What a job that optimises layouts reads of the placement config (not the lists of r and
# w_nu, so that adding a sensor count or a weight runs only the new cases and the aggregates).
PLACEMENT_JOB = canonical(
    {
        **{
            k: config["placement"][k]
            for k in ("d_allowed", "sensor_size", "penalty", "pso", "refine")
        },
        "random_layouts": config["placement"]["baselines"]["random_layouts"],
    }
)
UAV_LEVELS = [qlabel(q) for q in config["uav"]["noise_levels"]]
if len(set(UAV_LEVELS)) != len(UAV_LEVELS):
    raise ValueError(f"config key 'uav.noise_levels' has repeated levels: {UAV_LEVELS}")


def uav_outputs():
    return expand("results/uav/gramians_Q{q}.nc", q=UAV_LEVELS) + [
        "results/uav/gramian_deterministic.nc",
        "results/uav/measures.csv",
        "results/uav/cost_table.csv",
        "results/uav/cost_table.tex",
        "results/uav/summary.json",
    ]


def pod_study_outputs():
    """The POD-size study of the second-order terms (none for linear theory)."""
    if config["wing"]["nonlinear"] != "second_order":
        return []
    return [
        "results/wing/pod_convergence.json",
        "results/figures/wing_pod_convergence.pdf",
        "results/figures/wing_pod_convergence.png",
    ]


def pod_variant_inputs(wc):
    """The layouts of the sweep; for the workflow's own r its model and builds too."""
    own = int(wc.r) == config["wing"]["second_order"]["pod_modes"]
    return variant_inputs("wing_pod_variant.py", own_model=own, own_builds=own)


def wing_outputs():
    return pod_study_outputs() + [
        "results/wing/model.nc",
        "results/wing/nominal.nc",
        "results/wing/ensemble.nc",
        "results/wing/ensemble_test.nc",
        "results/wing/deterministic.nc",
        "results/wing/maps.nc",
        "results/wing/verification.json",
        "results/wing/full_order.json",
        "results/wing/mesh_convergence.json",
        "results/wing/stiffness.json",
        "results/wing/nonlinearity.json",
    ]


def placement_cases(r=None, stage=None):
    """Case files of the sweep (all sensor counts, or those in ``r``), every w_nu: the
    scored ones, or with ``stage="train"`` the optimiser's (which never saw the test builds),
    with ``stage="layouts"`` those completed with the baselines computed once per r.
    """
    p = config["placement"]
    folder = "results/placement" if stage is None else f"results/placement/{stage}"
    return expand(
        f"{folder}/r{{r}}_w{{w}}.json",
        r=p["sensors"] if r is None else r,
        w=[qlabel(w) for w in p["w_nu"]],
    )


def placement_outputs():
    return placement_cases() + [
        "results/placement/summary.csv",
        "results/placement/claims.json",
        "results/placement/certificates.csv",
    ]


def noise_study_outputs():
    return [
        "results/noise_study/uav_summary.json",
        "results/noise_study/wing_maps.nc",
        "results/noise_study/wing_summary.json",
    ]


def estimation_outputs():
    return [
        "results/estimation/wing.csv",
        "results/estimation/wing_summary.json",
        "results/estimation/uav.csv",
        "results/estimation/placement_for_estimation.csv",
        "results/estimation/layouts.json",
        "results/estimation/claims.json",
        "results/estimation/correlations.csv",
    ]


def literature_outputs():
    return [
        "results/literature/mohren2018.csv",
        "results/literature/mohren2018_comparison.csv",
        "results/literature/mohren2018_layouts.json",
        "results/literature/weber.json",
        "results/literature/veins.json",
        "results/figures/literature.pdf",
        "results/figures/literature.png",
        "results/figures/veins.pdf",
        "results/figures/veins.png",
    ]


def docs_figures():
    """The figures the docs' results pages show (results/figures/, PNG)."""
    names = [
        "uav_measures",
        "placement_cost",
        f"placement_r{config['placement']['layout_r']}",
    ]
    return [f"results/figures/{n}.png" for n in (*names, "literature", "veins")]


def docs_outputs():
    return [f"results/docs/{page}.md" for page in ("uav", "placement", "literature")]


def figure_outputs():
    return expand(
        "results/figures/{name}.{ext}",
        name=[
            "uav_measures",
            "wing_model",
            "encoder",
            "wing_maps",
            "wing_convergence",
            "wing_mesh_convergence",
            "placement_cost",
            "placement_gap",
            "estimation_wing",
            "estimation_uav",
            "placement_for_estimation",
            "placement_for_estimation_layouts",
            "noise_study_uav",
            "noise_study_wing",
            f"placement_r{config['placement']['layout_r']}",
        ],
        ext=["pdf", "png"],
    )


def variant_inputs(script, *, own_model, own_builds):
    """Inputs of a study variant (stochgram.models.wing.mesh_study.reused_runs): the
    sweep's r = layout_r layouts, and the workflow's model and its nominal run and builds
    where the variant reuses them."""
    inputs = {
        "cases": placement_cases(r=[config["placement"]["layout_r"]], stage="train"),
        "lib": lib(script),
    }
    if own_model:
        inputs["model"] = "results/wing/model.nc"
    if own_builds:
        inputs["nominal"] = "results/wing/nominal.nc"
        inputs["ensemble"] = "results/wing/ensemble.nc"
    return inputs


def profile_files(kind):
    """The model or nominal run ("model", "nominal") of every stiffness profile the workflow
    does not run, in the order of OTHER_PROFILES."""
    return expand(
        f"results/wing/profiles/{{profile}}/{kind}.nc", profile=OTHER_PROFILES
    )


def weber_profile_inputs(wc):
    """The workflow's own stiffness profile reuses its model, nominal run and trials; the
    other profile its model and nominal run (wing_profile_model, wing_profile_nominal).
    """
    inputs = {"lib": lib("literature_weber_profile.py")}
    if wc.profile == config["wing"]["stiffness"]:
        return inputs | {
            "model": "results/wing/model.nc",
            "nominal": "results/wing/nominal.nc",
            "trials": "results/literature/mohren2018_trials.nc",
        }
    return inputs | {
        "model": f"results/wing/profiles/{wc.profile}/model.nc",
        "nominal": f"results/wing/profiles/{wc.profile}/nominal.nc",
    }


def mesh_variant_inputs(wc):
    """The layouts of the sweep; for the workflow's own mesh its model and builds too
    (the builds only with its strain)."""
    own = wc.mesh == config["wing"]["mesh"] and int(wc.f) == 1
    return variant_inputs(
        "wing_mesh_variant.py", own_model=own, own_builds=own and not wc.strain
    )


# The longest jobs (full-order reference, mesh variants) and the cases whose layouts the mesh
# variants wait for start first, so that with -j2 none of them is left running alone at
# the end (the scheduler otherwise picks among ready jobs without regard to their length).
LONG_JOB_PRIORITY = 10


def layout_case_priority(wc):
    return LONG_JOB_PRIORITY if int(wc.r) == config["placement"]["layout_r"] else 0
