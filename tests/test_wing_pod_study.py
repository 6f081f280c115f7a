"""The POD-size study of the second-order terms: its setup and its report."""

import numpy as np
import pytest
import xarray as xr
from test_wing import small_cfg

from stochgram.models.wing.pod_study import COST_TOLERANCE, pod_report, pod_setup
from stochgram.models.wing.setup import setup_from_config


def variant(cost: np.ndarray, nu: float, c_xi: float = 1.0) -> xr.Dataset:
    """A mesh_variant-shaped dataset: 2 layouts x K builds of cost, 3 points."""
    k = cost.shape[1]
    return xr.Dataset(
        {
            "xi": (("time", "point"), np.ones((2, 3))),
            "nu": (("build", "point"), np.full((k, 3), nu)),
            "kappa": (("build", "point"), np.full((k, 3), 2.0)),
            "layout_build_cost": (("layout", "build"), cost),
            "layout_cost": (("layout",), cost.mean(axis=1)),
            "layout_cost_point": (("layout",), cost.mean(axis=1)),
            "px": (("point",), np.array([-1e-3, -2e-2, -4e-2])),
            "py": (("point",), np.zeros(3)),
        },
        coords={"layout": ["w0", "w0.1"]},
        attrs={"C_xi": c_xi},
    )


def test_report_gives_each_r_against_the_largest_with_paired_errors():
    base = np.array([[10.0, 12.0, 11.0, 13.0], [100.0, 90.0, 110.0, 95.0]])
    noise = np.array([[0.1, -0.1, 0.2, -0.2], [1.0, -1.0, 0.5, -0.5]])
    ref = variant(base, nu=1.0)
    close = variant(base * 1.01 + noise, nu=1.02)  # 1 % up, with build-wise scatter
    far = variant(base * 1.10, nu=1.5)
    report = pod_report({20: ref, 14: close, 10: far}, default=14)
    assert report["reference_r"] == 20 and report["default_r"] == 14
    change = report["default_vs_reference"]["nu_map_median_change"]
    assert change == pytest.approx(0.02, rel=1e-12)
    w0 = report["pod_sizes"]["14"]["layout_cost_change"]["w0"]
    d = (base[0] * 1.01 + noise[0]) - base[0]
    assert w0["change"] == pytest.approx(d.mean() / base[0].mean(), rel=1e-12)
    assert w0["se"] == pytest.approx(d.std(ddof=1) / 2 / base[0].mean(), rel=1e-12)
    assert report["pod_sizes"]["10"]["layout_cost_change"]["w0.1"]["change"] == pytest.approx(0.1)
    assert report["converged"] is True  # 1 % < COST_TOLERANCE
    assert "layout_cost_change" not in report["pod_sizes"]["20"]
    moved = pod_report({20: ref, 14: far}, default=14)
    assert 0.1 > COST_TOLERANCE and moved["converged"] is False


def test_report_needs_the_workflows_r_and_a_larger_one():
    ds = variant(np.ones((2, 3)), nu=1.0)
    with pytest.raises(ValueError, match="workflow's r = 14"):
        pod_report({10: ds, 20: ds}, default=14)
    with pytest.raises(ValueError, match="an r above"):
        pod_report({10: ds, 14: ds}, default=14)


def test_setup_replaces_only_the_pod_size():
    cfg = small_cfg()
    cfg.update(nonlinear="second_order", second_order={"pod_modes": 6, "stress_tolerance": 1e-4})
    setup = setup_from_config(cfg)
    other = pod_setup(setup, 9)
    assert other.second_order.params.pod_modes == 9
    assert other.second_order.params.stress_tolerance == setup.second_order.params.stress_tolerance
    assert other.plate == setup.plate and setup.second_order.params.pod_modes == 6
    with pytest.raises(ValueError, match="pod_modes must be >= 1"):
        pod_setup(setup, 0)
    with pytest.raises(ValueError, match="needs wing.nonlinear: second_order"):
        pod_setup(setup_from_config({**cfg, "nonlinear": "linear"}), 9)
