"""The veins of the config (``literature.veins.curves``) as a curve network on the wing,
validated without importing the wing model, so that the workflow refuses a bad polyline when
it reads the config (:mod:`.veins` places sensors on them)."""

from __future__ import annotations

import numpy as np

from ...placement.curves import CurveNetwork

__all__ = ["vein_network", "wing_box"]


def wing_box(span: float, chord: float, sensor_size: float) -> tuple[np.ndarray, np.ndarray]:
    """Where a sensor's centre may sit (m): the wing shrunk by half the sensor size."""
    h = sensor_size / 2
    return np.array([-span + h, -chord / 2 + h]), np.array([-h, chord / 2 - h])


def vein_network(curves: list, span: float, chord: float, sensor_size: float) -> CurveNetwork:
    """The veins of ``literature.veins.curves`` (a list of ``{name, points}``), refused
    (naming the key and the curve) if a name repeats, a polyline has fewer than two points
    or it leaves the part of the wing where a sensor fits."""
    key = "literature.veins.curves"
    if not isinstance(curves, list) or not curves:
        raise ValueError(f"{key} must list at least one polyline")
    named = {}
    for i, c in enumerate(curves):
        if not isinstance(c, dict) or set(c) != {"name", "points"}:
            raise ValueError(f"{key}[{i}] must have exactly the keys name and points")
        if c["name"] in named:
            raise ValueError(f"{key}: the name {c['name']!r} is used twice")
        named[c["name"]] = c["points"]
    try:
        network = CurveNetwork(named)
        if next(iter(network.curves.values())).shape[1] != 2:
            raise ValueError("the curves' points must be [x, y] pairs (m)")
        network.check_inside(*wing_box(span, chord, sensor_size), "the wing")
    except ValueError as err:
        raise ValueError(f"{key}: {err}") from None
    return network
