import numpy as np
import pandas as pd
import pytest

from stochgram.models.uav.ensemble import mean_cost, measures_frame, pearson
from stochgram.models.uav.summary import cost_frame, uav_summary
from stochgram.models.uav.tables import cost_table_tex


def ensemble(scale):
    return np.stack([np.diag([4.0, 2.0, 1.0]) * scale, np.diag([8.0, 2.0, 1.0]) * scale])


def test_measures_frame_and_mean_cost():
    df = measures_frame(ensemble(1.0))
    assert list(df.columns) == ["build", "nu", "kappa", "det_root", "inv_det_root"]
    np.testing.assert_allclose(df["kappa"], [4.0, 8.0])
    assert mean_cost(ensemble(1.0), 2.0) == pytest.approx((4 + 2 + 8 + 2) / 2)
    costs = cost_frame({0.1: ensemble(1.0), 1.0: ensemble(2.0)}, [0.0, 2.0])
    assert list(costs.columns) == ["q", "w_nu", "cost"] and len(costs) == 4
    row = costs[(costs.q == 1.0) & (costs.w_nu == 2.0)]["cost"].iloc[0]
    assert row == pytest.approx(6.0 + 2.0 * 0.5)


def test_pearson():
    assert pearson([1, 2, 3], [2, 4, 6.5]) == pytest.approx(
        np.corrcoef([1, 2, 3], [2, 4, 6.5])[0, 1]
    )
    assert np.isnan(pearson([1, 1, 1], [1, 2, 3]))


def test_summary_and_table_layout():
    ens = {0.1: ensemble(1.0), 1.0: ensemble(3.0)}
    table = pd.concat([measures_frame(W).assign(q=q) for q, W in ens.items()])
    costs = cost_frame(ens, [0.0, 5.0])
    paper = {
        "noise_levels": [0.1, 1.0],
        "kappa_mean": [6.0, 6.0],
        "cost_weighted": [7.0, 6.5],
        "corr_nu_invdet": 0.5,
    }
    s = uav_summary(table, costs, np.diag([1.0, 1.0, 0.0]), paper)
    assert s["deterministic_rank"] == 2 and s["all_stochastic_nonsingular"]
    assert s["nu_mean_decreasing"] and s["nu_mean"] == pytest.approx([1.0, 1 / 3])
    comp = s["paper_comparison"]["per_level"][0]
    assert comp["ratio_w0"] == pytest.approx(1.0)
    assert comp["weighted_nu_term"] == pytest.approx(5.0) and comp["ratio_weighted_nu_term"] == 5.0
    tex = cost_table_tex(costs)
    assert r"\toprule" in tex and r"\bottomrule" in tex and "$0.1I_2$" in tex
    assert r"$5\times10^{0}$ & $11.00$ & $7.67$ \\" in tex
