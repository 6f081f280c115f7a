"""Workflow tests: dry-run plans, a quick run end to end, and rerun behaviour."""

import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from stochgram.io import read_netcdf

ROOT = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.workflow


def copy_project(dest: Path) -> Path:
    for item in ("Snakefile", "workflow", "scripts", "config"):
        src = ROOT / item
        if src.is_dir():
            shutil.copytree(src, dest / item, ignore=shutil.ignore_patterns("__pycache__"))
        else:
            shutil.copy2(src, dest / item)
    return dest


def snakemake(cwd, *args, check=True):
    cmd = [sys.executable, "-m", "snakemake", "--cores", "2", *args]
    proc = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True, timeout=600)
    if check and proc.returncode != 0:
        raise AssertionError(f"{cmd} failed:\n{proc.stdout}\n{proc.stderr}")
    return proc


def planned(cwd, *args) -> dict[str, int]:
    """Job counts per rule of a dry run ({} when nothing is to be done)."""
    out = snakemake(cwd, "-n", *args)
    text = out.stdout + out.stderr
    if "Nothing to be done" in text:
        return {}
    block = text.split("Job stats:", 1)[1]
    counts = {}
    for line in block.splitlines()[3:]:
        m = re.match(r"^(\w+)\s+(\d+)$", line.strip())
        if not m:
            break
        counts[m.group(1)] = int(m.group(2))
    counts.pop("total", None)
    return counts


UAV_FILES = [
    "uav/gramian_deterministic.nc",
    "uav/measures.csv",
    "uav/cost_table.csv",
    "uav/cost_table.tex",
    "uav/summary.json",
    "figures/uav_measures.pdf",
    "figures/uav_measures.png",
    "wing/model.nc",
    "wing/ensemble.nc",
    "wing/deterministic.nc",
    "wing/maps.nc",
    "wing/verification.json",
    "figures/wing_maps.pdf",
    "figures/wing_maps.png",
    "figures/wing_convergence.pdf",
    "figures/wing_convergence.png",
]


@pytest.fixture(scope="module")
def quick_run(tmp_path_factory):
    """The quick config run once, end to end, in a scratch copy of the project."""
    root = copy_project(tmp_path_factory.mktemp("quick"))
    snakemake(root, "--configfile", "config/quick.yaml")
    return root


def test_default_config_plans_the_paper_jobs(tmp_path):
    root = copy_project(tmp_path)
    assert planned(root) == {
        "all": 1,
        "uav_gramians": 5,
        "uav_deterministic": 1,
        "uav_aggregate": 1,
        "uav_figure": 1,
        "wing_model": 1,
        "wing_chunk": 4,
        "wing_deterministic": 1,
        "wing_merge": 1,
        "wing_maps": 1,
        "wing_verification": 1,
        "wing_figures": 1,
    }


def test_quick_run_writes_every_output(quick_run):
    res = quick_run / "results"
    for name in UAV_FILES + ["uav/gramians_Q0.1.nc", "uav/gramians_Q1.nc"]:
        assert (res / name).stat().st_size > 0, name
    m = pd.read_csv(res / "uav/measures.csv")
    assert list(m.columns) == ["Q", "build", "nu", "kappa", "det_root", "inv_det_root"]
    assert len(m) == 2 * 8
    c = pd.read_csv(res / "uav/cost_table.csv")
    assert list(c.columns) == ["Q", "w_nu", "cost"] and len(c) == 4
    assert not list(res.rglob(".*.tmp")), "temporary files left behind"
    for log in ("uav/gramians_Q0.1.log", "uav/aggregate.log"):
        assert (res / "logs" / log).exists()
    assert (res / "benchmarks/uav/gramians_Q0.1.tsv").exists()
    ens = read_netcdf(res / "wing/ensemble.nc", variables=["W", "xi_center", "xi_halfdiff"])
    assert ens.sizes["build"] == 4 and ens["xi_center"].dtype == np.float32
    assert ens.sizes["node"] == 21 * 11 and ens["W"].shape[1:] == (21 * 11, 2, 2)
    maps = read_netcdf(res / "wing/maps.nc", variables=["nu_mean", "kappa_mean"])
    assert np.all(np.isfinite(maps["nu_mean"].values))


def test_second_dry_run_has_nothing_to_do(quick_run):
    assert planned(quick_run, "--configfile", "config/quick.yaml") == {}


def test_new_noise_level_schedules_only_its_job_and_the_aggregates(quick_run):
    cfg = yaml.safe_load((quick_run / "config/quick.yaml").read_text())
    cfg["uav"]["noise_levels"].append(0.3)
    (quick_run / "config/more.yaml").write_text(yaml.safe_dump(cfg))
    assert planned(quick_run, "--configfile", "config/more.yaml") == {
        "all": 1,
        "uav_gramians": 1,
        "uav_aggregate": 1,
        "uav_figure": 1,
    }


@pytest.mark.parametrize(
    "edit, key",
    [
        (lambda c: c["uav"].pop("builds"), "uav.builds"),
        (lambda c: c["uav"].update(eps=-0.01), "uav.eps"),
        (lambda c: c["uav"]["noise_levels"].append(-1.0), "uav.noise_levels.2"),
        (lambda c: c["uav"].update(t1="long"), "uav.t1"),
    ],
)
def test_malformed_config_fails_before_any_job(tmp_path, edit, key):
    root = copy_project(tmp_path)
    cfg = yaml.safe_load((root / "config/quick.yaml").read_text())
    edit(cfg)
    (root / "config/quick.yaml").write_text(yaml.safe_dump(cfg))
    # Snakefile's configfile is overridden entirely so a missing key stays missing.
    (root / "config/config.yaml").write_text(yaml.safe_dump(cfg))
    proc = snakemake(root, check=False)
    assert proc.returncode != 0
    assert f"config key '{key}'" in proc.stdout + proc.stderr
    assert not (root / "results").exists()
