"""Tables in the paper's layout (LaTeX, booktabs)."""

from __future__ import annotations

import pandas as pd

__all__ = ["cost_table_tex"]


def _sci_tex(w: float) -> str:
    if w == 0:
        return "$0$"
    mant, exp = f"{w:.0e}".split("e")
    return f"${mant}\\times10^{{{int(exp)}}}$" if mant != "1" else f"$10^{{{int(exp)}}}$"


def cost_table_tex(costs: pd.DataFrame, caption: str = "Observability Cost of UAV Navigation"):
    """LaTeX table of mean costs: one row per ``w_nu``, one column per noise level ``Q``.

    Parameters
    ----------
    costs : DataFrame
        Tidy ``q, w_nu, cost`` (as written to ``cost_table.csv``).
    """
    wide = costs.pivot(index="w_nu", columns="q", values="cost").sort_index()
    levels = list(wide.columns)
    head = " & ".join(f"${q:g}I_2$" for q in levels)
    lines = [
        r"\begin{table}[ht]",
        r"    \centering",
        f"    \\caption{{{caption}}}",
        f"    \\begin{{tabular}}{{@{{}}l{'c' * len(levels)}@{{}}}}",
        r"        \toprule",
        f"        & \\multicolumn{{{len(levels)}}}{{c}}{{Process Noise Covariance, $Q$}} \\\\ "
        f"\\cmidrule{{2-{len(levels) + 1}}}",
        f"        $w_\\nu$ & {head} \\\\ \\midrule",
    ]
    for w, row in wide.iterrows():
        vals = " & ".join(f"${v:.2f}$" for v in row.values)
        lines.append(f"        {_sci_tex(w)} & {vals} \\\\")
    lines += [r"        \bottomrule", r"    \end{tabular}", r"\end{table}", ""]
    return "\n".join(lines)
