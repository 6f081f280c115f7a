"""Shared figure style and the atomic save of every figure (PDF and PNG).

Sizes are for a single paper column (about 3.4 in) or a full width (about 7 in), with fonts
readable at that size; every figure module of the experiments draws with this style.
"""

from __future__ import annotations

import os

import matplotlib.pyplot as plt

from .io import atomic_path

__all__ = ["save"]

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


def save(fig, *paths: str | os.PathLike) -> None:
    """Save ``fig`` to every path (format from the suffix), atomically, then close it."""
    for path in paths:
        fmt = os.path.splitext(str(path))[1].lstrip(".") or "png"
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=fmt)
    plt.close(fig)
