"""The examples and the README's library snippet run, and their results hold."""

import re
import runpy
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_cantilever_example_chooses_gauges_within_its_certificate():
    example = runpy.run_path(str(ROOT / "examples/cantilever_strain_gauges.py"))
    out, W = example["main"](builds=12)
    example["figure"](W, out)
    best = out["exhaustive"].cost
    for name, res in out.items():
        assert res.bound is not None and res.bound <= best * (1 + 1e-9), name
        assert res.cost >= best * (1 - 1e-12), name
        assert len(set(res.outputs)) == 3
    assert out["relaxation"].gap < 0.1


def test_cantilever_examples_integration_matches_the_damped_modes_closed_form():
    """Deterministic per-gauge Gramian of the example's Euler integration against the closed
    form: perturbing q_k(0) by eps gives q_k = eps phi_k(t), phi_k = exp(-zeta w t) (cos w_d t
    + zeta / sqrt(1 - zeta^2) sin w_d t), so W_kk(x) = C_k(x)^2 sum_i phi_k(t_i)^2 dt on the
    same rectangle rule. Tolerance 6 %: explicit Euler adds energy at (w h)^2 / 2 per step
    against the damping's zeta w h, a ratio w h / (2 zeta) = 4.9 % for mode 3."""
    from stochgram import Integration, empirical_gramian

    ex = runpy.run_path(str(ROOT / "examples/cantilever_strain_gauges.py"))
    t = np.arange(0.0, ex["T1"] + 1e-9, ex["DT"])
    W = empirical_gramian(
        ex["f"],
        ex["h"],
        np.zeros(6),
        t,
        1e-2,
        states=[0, 1, 2],
        per_output=True,
        integration=Integration(substeps=ex["SUBSTEPS"]),
    )
    w, z = ex["OMEGA"], ex["ZETA"]
    wd = w * np.sqrt(1 - z**2)
    phi = np.exp(-z * w * t[:, None]) * (
        np.cos(wd * t[:, None]) + z / np.sqrt(1 - z**2) * np.sin(wd * t[:, None])
    )
    exact = ex["C"] ** 2 * (phi**2).sum(axis=0) * ex["DT"]  # (gauge, mode)
    got = np.diagonal(W.values[0], axis1=-2, axis2=-1)
    np.testing.assert_allclose(got, exact, rtol=0.06)
    assert np.abs(got / exact - 1)[:, :2].max() < 0.025  # modes 1 and 2: w h / (2 zeta) < 2 %


def test_compiled_example_matches_the_plain_path_and_shows_the_noise_floor():
    """The user's compiled Duffing model gives the plain path's ensemble to round-off (1e-12
    of the largest entry: same operations, same noise increments; numba's libm may differ
    from NumPy's by an ulp), and its ensemble is nearly all noise floor at eps = 1e-3 but
    mostly signal at eps = 0.05 (the floor does not shrink with eps, the signal does)."""
    ex = runpy.run_path(str(ROOT / "examples/compiled_user_model.py"))
    out = ex["main"](builds=8)
    assert out["difference"] < 1e-12
    assert np.all(out["share_small_eps"] > 0.9) and np.all(out["share"] < 0.2)
    ex["figure"](out)


def test_rod_example_certifies_every_layout_against_one_bound():
    """Every layout's cost lies above the certificate (to 1e-9 relative), both methods
    report the same bound for each r (to the solver's 1e-6), and every layout keeps the
    spacing."""
    ex = runpy.run_path(str(ROOT / "examples/placement_certificate.py"))
    out = ex["main"](builds=6, r_values=(5, 8))
    for r in (5, 8):
        g, rel = out["greedy", r], out["relaxation", r]
        assert g.bound == pytest.approx(rel.bound, rel=1e-6)
        for res in (g, rel):
            assert res.bound <= res.cost + 1e-9 * abs(res.cost) and len(set(res.outputs)) == r
            assert (
                np.min(np.diff(np.sort(ex["CANDIDATES"][res.outputs]))) >= ex["D_ALLOWED"] - 1e-12
            )
    ex["figure"](out)


@pytest.mark.parametrize("page", ["README.md", "docs/usage.md"])
def test_every_python_block_of_the_readme_and_the_usage_page_runs(page, capsys):
    """All blocks, in order, each in a fresh namespace: a block that needs another's names
    fails here (the quickstart is copied block by block)."""
    text = (ROOT / page).read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert len(blocks) >= 2, page
    for k, code in enumerate(blocks):
        namespace: dict = {}
        exec(compile(code, f"{page}, block {k + 1}", "exec"), namespace)
        assert capsys.readouterr().out.strip(), (page, k)  # each block prints its result


def test_quickstart_gramian_and_selection_hold():
    text = (ROOT / "README.md").read_text()
    first, second = re.findall(r"```python\n(.*?)```", text, flags=re.S)[:2]
    ns: dict = {}
    exec(compile(first, "README.md, block 1", "exec"), ns)
    W = ns["W"]
    assert W.dims == ("build", "row", "col") and np.all(np.isfinite(W.values))
    ns = {}
    exec(compile(second, "README.md, block 2", "exec"), ns)
    res = ns["res"]
    assert len(res.outputs) == 2 and res.bound <= res.cost * (1 + 1e-9) and res.gap < 1e-3
