"""Sensors constrained to a network of curves (e.g. the veins of an insect wing).

A :class:`CurveNetwork` is a set of named polylines in the domain's coordinates. A point
of the network is given by one parameter, the arc length ``s`` along the curves laid end to
end (curve 0 from its first vertex, then curve 1, ...), so a layout of r sensors on the
network is r numbers in ``[0, total length]``: :meth:`CurveNetwork.domain` turns any
continuous :class:`~.continuous.Domain` into one on that parameter, which every continuous
method optimises (PSO + interior point, :func:`~.continuous.pso_ipm`). Its spacing rule is
the domain's: every two sensors at least ``d_allowed`` apart in the plane, on the same curve
or on different ones. The discrete methods (node designs) choose among points along the
curves, :meth:`CurveNetwork.sample`: each curve cut into equal arcs of at most ``arc_step``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .continuous import Domain

__all__ = ["CurveNetwork"]


@dataclass(frozen=True)
class CurveNetwork:
    """Named polylines, each an (m, d) array of vertices (m >= 2, no zero-length segment).

    Parameters
    ----------
    curves : dict of str to (m, d) array_like
        The polylines (length units of the domain, e.g. m).
    """

    curves: dict

    def __post_init__(self):
        if not self.curves:
            raise ValueError("a curve network needs at least one curve")
        fixed, dims = {}, set()
        for name, pts in self.curves.items():
            a = np.asarray(pts, dtype=float)
            if a.ndim != 2 or a.shape[0] < 2:
                raise ValueError(f"curve {name!r} needs at least two points, got {pts!r}")
            if np.any(np.linalg.norm(np.diff(a, axis=0), axis=1) <= 0):
                raise ValueError(f"curve {name!r} has a segment of zero length")
            if not np.all(np.isfinite(a)):
                raise ValueError(f"curve {name!r} has a non-finite coordinate")
            fixed[name] = a
            dims.add(a.shape[1])
        if len(dims) != 1:
            raise ValueError(f"the curves' points differ in dimension: {sorted(dims)}")
        object.__setattr__(self, "curves", fixed)
        seg = [np.linalg.norm(np.diff(a, axis=0), axis=1) for a in fixed.values()]
        object.__setattr__(self, "_lengths", np.array([s.sum() for s in seg]))
        # every segment of every curve, in parameter order: start point, direction, start s
        starts = np.concatenate([a[:-1] for a in fixed.values()])
        ends = np.concatenate([a[1:] for a in fixed.values()])
        s_seg = np.concatenate(seg)
        object.__setattr__(self, "_seg", (starts, ends, np.cumsum(s_seg) - s_seg, s_seg))

    @property
    def names(self) -> list[str]:
        return list(self.curves)

    @property
    def lengths(self) -> np.ndarray:
        """Arc length of each curve."""
        return self._lengths

    @property
    def total_length(self) -> float:
        return float(self._lengths.sum())

    def points(self, s) -> np.ndarray:
        """Points (..., d) at parameters s (...): arc length along the curves end to end,
        clipped to ``[0, total_length]``."""
        s = np.clip(np.asarray(s, dtype=float), 0.0, self.total_length)
        starts, ends, s0, ds = self._seg
        k = np.clip(np.searchsorted(s0, s, side="right") - 1, 0, s0.size - 1)
        t = np.clip((s - s0[k]) / ds[k], 0.0, 1.0)[..., None]
        return starts[k] + t * (ends[k] - starts[k])

    def curve_of(self, s) -> np.ndarray:
        """Index of the curve of each parameter s (...)."""
        edges = np.cumsum(self._lengths)[:-1]
        return np.searchsorted(edges, np.asarray(s, dtype=float), side="right")

    def sample(self, arc_step: float) -> tuple[np.ndarray, np.ndarray]:
        """Points (N, d) along every curve, both ends included, each curve cut into equal
        arcs of at most ``arc_step``, and their parameters (N,). The parameter of a curve's
        last point lies 1e-12 of its length before the next curve's first (where the
        parameter passes from one curve to the next)."""
        if not arc_step > 0:
            raise ValueError(f"arc_step must be > 0, got {arc_step!r}")
        params, offset = [], 0.0
        for length in self._lengths:
            n = int(np.ceil(length / arc_step - 1e-9))
            local = np.linspace(0.0, length, n + 1)
            local[-1] = length * (1 - 1e-12)
            params.append(offset + local)
            offset += length
        s = np.concatenate(params)
        return self.points(s), s

    def check_inside(self, lower, upper, what: str) -> None:
        """Raise ValueError naming the first curve with a vertex outside the box (lower,
        upper) (a polyline's segments then stay inside: the box is convex)."""
        lo, hi = np.asarray(lower, dtype=float), np.asarray(upper, dtype=float)
        tol = 1e-12 * max(1.0, float(np.max(np.abs(np.concatenate([lo, hi])))))
        for name, a in self.curves.items():
            out = np.any((a < lo - tol) | (a > hi + tol), axis=1)
            if np.any(out):
                raise ValueError(
                    f"curve {name!r} leaves {what}: point {a[out][0].tolist()} is outside "
                    f"{lo.tolist()} .. {hi.tolist()}"
                )

    def domain(self, plane: Domain) -> Domain:
        """``plane`` restricted to the network: layouts (P, r, 1) of parameters, their
        Gramians those of the points, the spacing measured in the plane."""
        self.check_inside(plane.lower, plane.upper, "the domain")

        def point_gramians(s):
            return plane.point_gramians(self.points(np.asarray(s)[..., 0]))

        return Domain(
            point_gramians,
            np.zeros(1),
            np.array([self.total_length]),
            plane.objective,
            plane.d_allowed,
            plane.penalty,
            embed=lambda s: self.points(np.asarray(s)[..., 0]),
        )
