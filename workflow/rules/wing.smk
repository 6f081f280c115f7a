# Flapping wing (paper Sec. 4 and 6.2): FE model, nominal run, chunked Gramian ensembles,
# maps, the full-order check and the mesh study.


WING = config["wing"]
# The structural model depends on the plate, its mesh and basis, and (for the tension
# levels of the basis) the kinematics only; the ensembles on everything but the studies.
# the keys of wing.simulation that stochgram.models.wing.setup.simulation_from reads
SIMULATION_GRID = ("dt", "substeps", "t_end", "t0", "t1", "eps", "noise_start")
WING_MODEL = canonical(
    {
        "plate": WING["plate"],
        "mesh": WING["mesh"],
        "meshes": {WING["mesh"]: WING["meshes"][WING["mesh"]]},
        "basis": WING["basis"],
        "kinematics": WING["kinematics"],
        "loads": WING["loads"],
        "stiffness": WING["stiffness"],
        "stiffness_gradient": WING["stiffness_gradient"],
        "nonlinear": WING["nonlinear"],
        "second_order": WING["second_order"],
        # the second-order terms are built from runs of the linear model: its time grid
        **(
            {"simulation": {k: WING["simulation"][k] for k in SIMULATION_GRID}}
            if WING["nonlinear"] == "second_order"
            else {}
        ),
    }
)
WING_RUN = canonical({k: v for k, v in WING.items() if k not in WING_STUDIES})

# The training ensemble of the maps and the placement, and the held-out test ensemble that
# only scores layouts: same code, own seed label, chunks of the same size.
_PER_CHUNK = -(-WING["simulation"]["builds"] // WING["simulation"]["chunks"])
_TEST = config["placement"]["test_builds"]
# The noise study's variants: the same builds (seeds) with common noise, or with Q read as
# the variance of one output step.
_TRAIN = {
    "label": "wing",
    "builds": WING["simulation"]["builds"],
    "chunks": WING["simulation"]["chunks"],
}
WING_ENSEMBLES = {
    "ensemble": {**_TRAIN, "simulation": {}},
    "ensemble_test": {
        "label": "wing-test",
        "builds": _TEST,
        "chunks": -(-_TEST // _PER_CHUNK),
        "simulation": {},
    },
    "ensemble_common": {**_TRAIN, "simulation": {"noise": "common"}},
    "ensemble_per_step": {
        **_TRAIN,
        "simulation": {"Q_units": "per_step", "noise": "independent"},
    },
}


wildcard_constraints:
    ensemble="|".join(WING_ENSEMBLES),


rule wing_model:
    input:
        lib("wing_model.py"),
    output:
        "results/wing/model.nc",
    log:
        "results/logs/wing/model.log",
    benchmark:
        "results/benchmarks/wing_model/model.tsv"
    params:
        wing=WING_MODEL,
    script:
        "../../scripts/wing_model.py"


rule wing_nominal:
    input:
        model="results/wing/model.nc",
        lib=lib("wing_nominal.py"),
    output:
        "results/wing/nominal.nc",
    log:
        "results/logs/wing/nominal.log",
    benchmark:
        "results/benchmarks/wing_nominal/nominal.tsv"
    params:
        wing=WING_RUN,
    script:
        "../../scripts/wing_nominal.py"


rule wing_chunk:
    input:
        model="results/wing/model.nc",
        nominal="results/wing/nominal.nc",
        lib=lib("wing_chunk.py"),
    output:
        "results/wing/chunks/{ensemble}_{c}.nc",
    log:
        "results/logs/wing/{ensemble}_{c}.log",
    benchmark:
        "results/benchmarks/wing_chunk/{ensemble}_{c}.tsv"
    params:
        wing=WING_RUN,
        seed=config["seed"],
        ensemble=lambda wc: WING_ENSEMBLES[wc.ensemble],
    script:
        "../../scripts/wing_chunk.py"


rule wing_deterministic:
    input:
        model="results/wing/model.nc",
        nominal="results/wing/nominal.nc",
        lib=lib("wing_deterministic.py"),
    output:
        "results/wing/deterministic.nc",
    log:
        "results/logs/wing/deterministic.log",
    benchmark:
        "results/benchmarks/wing_deterministic/deterministic.tsv"
    params:
        wing=WING_RUN,
    script:
        "../../scripts/wing_deterministic.py"


rule wing_merge:
    input:
        chunks=lambda wc: expand(
            "results/wing/chunks/{ensemble}_{c}.nc",
            ensemble=wc.ensemble,
            c=range(WING_ENSEMBLES[wc.ensemble]["chunks"]),
        ),
        lib=lib("wing_merge.py"),
    output:
        "results/wing/{ensemble}.nc",
    log:
        "results/logs/wing/merge_{ensemble}.log",
    benchmark:
        "results/benchmarks/wing_merge/merge_{ensemble}.tsv"
    script:
        "../../scripts/wing_merge.py"


rule wing_maps:
    input:
        ensemble="results/wing/ensemble.nc",
        deterministic="results/wing/deterministic.nc",
        lib=lib("wing_maps.py"),
    output:
        "results/wing/maps.nc",
    log:
        "results/logs/wing/maps.log",
    benchmark:
        "results/benchmarks/wing_maps/maps.tsv"
    params:
        sensors=SENSORS,
    script:
        "../../scripts/wing_maps.py"


rule wing_verification:
    input:
        maps="results/wing/maps.nc",
        lib=lib("wing_verification.py"),
    output:
        report(
            "results/wing/verification.json",
            caption="../report/wing_verification.rst",
            category="Wing",
        ),
    log:
        "results/logs/wing/verification.log",
    benchmark:
        "results/benchmarks/wing_verification/verification.tsv"
    params:
        wing=canonical(
            {
                k: WING[k]
                for k in ("plate", "mesh", "meshes", "stiffness", "stiffness_gradient")
            }
        ),
    script:
        "../../scripts/wing_verification.py"


rule wing_full_order:
    input:
        model="results/wing/model.nc",
        nominal="results/wing/nominal.nc",
        ensemble="results/wing/ensemble.nc",
        deterministic="results/wing/deterministic.nc",
        lib=lib("wing_full_order.py"),
    output:
        report(
            "results/wing/full_order.json",
            caption="../report/wing_full_order.rst",
            category="Wing",
        ),
    log:
        "results/logs/wing/full_order.log",
    benchmark:
        "results/benchmarks/wing_full_order/full_order.tsv"
    priority: LONG_JOB_PRIORITY
    params:
        wing=wing_study_params("full_order"),
        seed=config["seed"],
    script:
        "../../scripts/wing_full_order.py"


MESH_STUDY = WING["mesh_study"]
for _name in MESH_STUDY["meshes"]:
    if _name not in WING["meshes"]:
        raise ValueError(
            f"config key 'wing.mesh_study.meshes': unknown mesh {_name!r}; "
            f"named meshes: {list(WING['meshes'])}"
        )
MESH_VARIANTS = [
    f"{name}_x{f}"
    for name in sorted(set(MESH_STUDY["meshes"]) | {WING["mesh"]})
    for f in (1, MESH_STUDY["refine"])
] + [
    f"{WING['mesh']}-bending_x1"
]  # the workflow's mesh with the old output (bending strain)


rule wing_mesh_variant:
    input:
        unpack(mesh_variant_inputs),
    output:
        "results/wing/mesh_study/{mesh}{strain}_x{f}.nc",
    log:
        "results/logs/wing/mesh_{mesh}{strain}_x{f}.log",
    benchmark:
        "results/benchmarks/wing_mesh_variant/mesh_{mesh}{strain}_x{f}.tsv"
    wildcard_constraints:
        mesh="[a-zA-Z0-9]+",
        strain="|-bending",
    priority: LONG_JOB_PRIORITY
    params:
        wing=lambda wc: canonical(
            {
                **{
                    k: v
                    for k, v in wing_study_params("mesh_study").items()
                    if k != "meshes"
                },
                "meshes": {wc.mesh: WING["meshes"][wc.mesh]},
                "strain": "bending" if wc.strain else WING["strain"],
            }
        ),
        sensors=SENSORS,
        seed=config["seed"],
    script:
        "../../scripts/wing_mesh_variant.py"


rule wing_mesh_convergence:
    input:
        variants=expand("results/wing/mesh_study/{v}.nc", v=MESH_VARIANTS),
        lib=lib("wing_mesh_convergence.py"),
    output:
        json=report(
            "results/wing/mesh_convergence.json",
            caption="../report/wing_mesh_convergence.rst",
            category="Wing",
        ),
        pdf="results/figures/wing_mesh_convergence.pdf",
        png=report(
            "results/figures/wing_mesh_convergence.png",
            caption="../report/wing_mesh_convergence.rst",
            category="Wing",
        ),
    log:
        "results/logs/wing/mesh_convergence.log",
    benchmark:
        "results/benchmarks/wing_mesh_convergence/mesh_convergence.tsv"
    params:
        default=WING["mesh"],
        refine=WING["mesh_study"]["refine"],
    script:
        "../../scripts/wing_mesh_convergence.py"


POD_STUDY = WING["pod_study"]
POD_SIZES = sorted(set(POD_STUDY["pod_modes"]) | {WING["second_order"]["pod_modes"]})
if (
    WING["nonlinear"] == "second_order"
    and max(POD_SIZES) <= WING["second_order"]["pod_modes"]
):
    raise ValueError(
        "config key 'wing.pod_study.pod_modes' needs an r above wing.second_order.pod_modes "
        f"= {WING['second_order']['pod_modes']} to compare with, got {POD_STUDY['pod_modes']}"
    )


rule wing_pod_variant:
    """The second-order terms with r POD vectors on the workflow's mesh, at the common
    points (the workflow's own r from its model and builds)."""
    input:
        unpack(pod_variant_inputs),
    output:
        "results/wing/pod_study/r{r}.nc",
    log:
        "results/logs/wing/pod_r{r}.log",
    benchmark:
        "results/benchmarks/wing_pod_variant/pod_r{r}.tsv"
    wildcard_constraints:
        r="[0-9]+",
    priority: LONG_JOB_PRIORITY
    params:
        wing=WING_RUN,
        builds=POD_STUDY["builds"],  # not the list of r: a new r runs only its own job
        sensors=SENSORS,
        seed=config["seed"],
    script:
        "../../scripts/wing_pod_variant.py"


rule wing_pod_convergence:
    """Every POD size of the second-order terms against the largest."""
    input:
        variants=expand("results/wing/pod_study/r{r}.nc", r=POD_SIZES),
        lib=lib("wing_pod_convergence.py"),
    output:
        json=report(
            "results/wing/pod_convergence.json",
            caption="../report/wing_pod_convergence.rst",
            category="Wing",
        ),
        pdf="results/figures/wing_pod_convergence.pdf",
        png=report(
            "results/figures/wing_pod_convergence.png",
            caption="../report/wing_pod_convergence.rst",
            category="Wing",
        ),
    log:
        "results/logs/wing/pod_convergence.log",
    benchmark:
        "results/benchmarks/wing_pod_convergence/pod_convergence.tsv"
    params:
        default=WING["second_order"]["pod_modes"],
    script:
        "../../scripts/wing_pod_convergence.py"


# A stiffness profile the workflow does not run (Weber et al. 2023): its model and nominal
# run, built once for the stiffness study and the Weber claims, by the same scripts.
use rule wing_model as wing_profile_model with:
    output:
        "results/wing/profiles/{profile}/model.nc",
    log:
        "results/logs/wing/model_{profile}.log",
    benchmark:
        "results/benchmarks/wing_profile_model/{profile}.tsv"
    wildcard_constraints:
        profile="|".join(OTHER_PROFILES),
    priority: LONG_JOB_PRIORITY
    params:
        wing=lambda wc: {**WING_MODEL, "stiffness": wc.profile},


use rule wing_nominal as wing_profile_nominal with:
    input:
        model="results/wing/profiles/{profile}/model.nc",
        lib=lib("wing_nominal.py"),
    output:
        "results/wing/profiles/{profile}/nominal.nc",
    log:
        "results/logs/wing/nominal_{profile}.log",
    benchmark:
        "results/benchmarks/wing_profile_nominal/{profile}.tsv"
    wildcard_constraints:
        profile="|".join(OTHER_PROFILES),
    params:
        wing=lambda wc: {**WING_RUN, "stiffness": wc.profile},


rule wing_stiffness:
    """Uniform against graded stiffness (Weber et al. 2023): maps and r-sensor layouts of
    both profiles on the workflow's mesh, the configured one from the workflow's builds.
    """
    input:
        model="results/wing/model.nc",
        nominal="results/wing/nominal.nc",
        ensemble="results/wing/ensemble.nc",
        profile_models=profile_files("model"),
        profile_nominals=profile_files("nominal"),
        lib=lib("wing_stiffness.py"),
    output:
        json=report(
            "results/wing/stiffness.json",
            caption="../report/wing_stiffness.rst",
            category="Wing",
        ),
        pdf="results/figures/wing_stiffness.pdf",
        png=report(
            "results/figures/wing_stiffness.png",
            caption="../report/wing_stiffness.rst",
            category="Wing",
        ),
    log:
        "results/logs/wing/stiffness.log",
    benchmark:
        "results/benchmarks/wing_stiffness/stiffness.tsv"
    priority: LONG_JOB_PRIORITY
    params:
        wing=wing_study_params("stiffness_study"),
        placement=canonical(
            {
                **PLACEMENT_JOB,
                "w_nu": config["placement"]["w_nu"],
            }
        ),
        seed=config["seed"],
    script:
        "../../scripts/wing_stiffness.py"


rule wing_nonlinearity:
    """How far linear theory holds: the wing's beam, geometrically exact against its own
    linearisation, along the nominal motion; verified against the elastica."""
    input:
        model="results/wing/model.nc",
        cases=placement_cases(r=[config["placement"]["layout_r"]], stage="train"),
        lib=lib("wing_nonlinearity.py"),
    output:
        json=report(
            "results/wing/nonlinearity.json",
            caption="../report/wing_nonlinearity.rst",
            category="Wing",
        ),
        pdf="results/figures/wing_nonlinearity.pdf",
        png=report(
            "results/figures/wing_nonlinearity.png",
            caption="../report/wing_nonlinearity.rst",
            category="Wing",
        ),
    log:
        "results/logs/wing/nonlinearity.log",
    benchmark:
        "results/benchmarks/wing_nonlinearity/nonlinearity.tsv"
    params:
        wing=wing_study_params("nonlinearity"),
    script:
        "../../scripts/wing_nonlinearity.py"
