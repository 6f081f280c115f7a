"""Shared figure style and the atomic save of every figure (PDF and PNG).

Sizes are for a single paper column (about 3.4 in) or a full width (about 7 in), with fonts
readable at that size; every figure module of the experiments draws with this style.
"""

from __future__ import annotations

import os

import matplotlib.pyplot as plt

from .io import atomic_path

__all__ = ["METHOD_STYLES", "method_style", "save"]

plt.rcParams.update(
    {
        "font.size": 9,
        "axes.labelsize": 9,
        "axes.titlesize": 9,
        "legend.fontsize": 8,
        "xtick.labelsize": 8,
        "ytick.labelsize": 8,
        "savefig.dpi": 200,
        "savefig.bbox": "tight",
    }
)

#: Colour and marker of each placement method, by its registry key
#: (:data:`stochgram.placement.REGISTRY`).
METHOD_STYLES: dict[str, tuple[str, str]] = {
    "greedy": ("tab:orange", "^"),
    "grid": ("tab:blue", "s"),
    "exhaustive": ("black", "*"),
    "relaxation": ("tab:purple", "D"),
    "pso_ipm": ("black", "o"),
    "pso": ("0.4", "o"),
    "random": ("tab:gray", "x"),
    "pysensors_qr": ("tab:green", "v"),
}


def method_style(name: str) -> tuple[str, str]:
    """(colour, marker) of a placement method; a method without an entry in
    :data:`METHOD_STYLES` (e.g. one a user registered) gets a colour of the default cycle
    chosen by its name, and a dot."""
    if name in METHOD_STYLES:
        return METHOD_STYLES[name]
    return f"C{sum(map(ord, name)) % 10}", "."


def save(fig, *paths: str | os.PathLike) -> None:
    """Save ``fig`` to every path (format from the suffix), atomically, then close it."""
    for path in paths:
        fmt = os.path.splitext(str(path))[1].lstrip(".") or "png"
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=fmt)
    plt.close(fig)
