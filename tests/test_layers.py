"""The library's layers: the core imports no placement, experiment or workflow glue."""

from pathlib import Path

import pytest

from stochgram.pipeline.deps import library_modules

ROOT = Path(__file__).resolve().parents[1]
LIB = ROOT / "workflow" / "stochgram"
CORE = (
    "simulate",
    "noise_sources",
    "gramian",
    "measures",
    "io",
    "seeds",
    "noise",
    "fisher",
    "geometry",
    "compiled/core",
    "compiled/kalman",
    "compiled/normals",
    "perturbations",
    "checks",
    "spikes",
)


@pytest.mark.parametrize("module", CORE)
def test_core_modules_import_only_the_core(module):
    used = {Path(p).relative_to(LIB).parts[0] for p in library_modules(LIB / f"{module}.py", LIB)}
    assert not used & {"placement", "models", "pipeline"}, used


def test_generic_placement_imports_no_experiment():
    for module in ("select", "candidates", "objectives", "relax", "pso", "continuous", "curves"):
        used = library_modules(LIB / "placement" / f"{module}.py", LIB)
        assert not any("models" in Path(p).parts for p in used), (module, used)


def test_the_wing_model_does_not_depend_on_the_measures():
    """So that editing measures.py does not rebuild the wing model (reruns follow imports)."""
    used = library_modules(ROOT / "scripts" / "wing_model.py", LIB)
    assert not any(Path(p).name == "measures.py" for p in used), used


#: The longest a library module may be (lines): one job each (the developers' guide).
MAX_LINES = 400


def test_no_library_module_exceeds_the_line_limit():
    long = {
        str(p.relative_to(LIB)): n
        for p in LIB.rglob("*.py")
        if (n := len(p.read_text().splitlines())) > MAX_LINES
    }
    assert not long, long


def test_scripts_hold_only_the_rule_scripts():
    """One thin script per rule in scripts/ (plus the SLURM helpers); benchmarks live in
    benchmarks/."""
    import re

    used = set()
    for smk in (ROOT / "workflow" / "rules").glob("*.smk"):
        used |= set(re.findall(r'"\.\./\.\./scripts/([\w.]+)"', smk.read_text()))
    present = {p.name for p in (ROOT / "scripts").iterdir() if p.name != "__pycache__"}
    helpers = {"slurm_resources.py", "slurm_smoke.sh"}
    assert present - helpers == used, (present - helpers) ^ used
    assert (ROOT / "benchmarks" / "workflow_cost.py").is_file()
