"""Sensors on curves: the network's geometry, its spacing rule, its refusals, and
placement on it by the discrete and the continuous methods."""

import numpy as np
import pytest

from stochgram.geometry import min_distance
from stochgram.models.wing.vein_network import vein_network
from stochgram.placement import Domain, Objective, pso_ipm
from stochgram.placement.curves import CurveNetwork
from stochgram.placement.pso import SwarmOptions
from stochgram.placement.select import select

NET = CurveNetwork(
    {
        "spar": [[0.0, 0.0], [3.0, 0.0], [3.0, 4.0]],  # lengths 3 and 4
        "diagonal": [[0.0, 1.0], [3.0, 5.0]],  # length 5
    }
)


def _distance_to_polyline(p, pts):
    a, b = pts[:-1], pts[1:]
    t = np.clip(np.einsum("sd,sd->s", p - a, b - a) / np.einsum("sd,sd->s", b - a, b - a), 0, 1)
    return np.min(np.linalg.norm(a + t[:, None] * (b - a) - p, axis=1))


def test_arc_length_parameter_maps_onto_the_polylines():
    assert NET.lengths.tolist() == [7.0, 5.0] and NET.total_length == 12.0
    # a curve's end belongs to the next curve's start: 7.0 is the diagonal's first point
    np.testing.assert_allclose(
        NET.points([0.0, 1.5, 3.0, 5.0, 7.0 - 1e-12, 7.0]),
        [[0, 0], [1.5, 0], [3, 0], [3, 2], [3, 4], [0, 1]],
        atol=1e-9,
    )
    np.testing.assert_allclose(
        NET.points([7.0 + 2.5, 12.0, 99.0, -1.0]), [[1.5, 3.0], [3, 5], [3, 5], [0, 0]], atol=1e-12
    )
    assert NET.curve_of([0.0, 6.9, 7.1, 12.0]).tolist() == [0, 0, 1, 1]


@pytest.mark.parametrize("arc_step", [0.3, 1.0, 2.2])
def test_sampled_points_lie_on_their_curves_and_keep_the_step_along_each(arc_step):
    pts, s = NET.sample(arc_step)
    curve = NET.curve_of(s)
    for k, (name, poly) in enumerate(NET.curves.items()):
        mine = pts[curve == k]
        assert max(_distance_to_polyline(p, poly) for p in mine) < 1e-12, name
        # equal arcs of at most the step, end to end (the chord of an arc is at most it)
        along = np.diff(s[curve == k])
        assert np.all(along <= arc_step + 1e-9) and np.ptp(along) < 1e-9, name
        assert abs(along.sum() - NET.lengths[k]) < 1e-9, name
    # both ends of every curve are candidates
    ends = np.array([p for poly in NET.curves.values() for p in (poly[0], poly[-1])])
    assert all(np.min(np.linalg.norm(pts - e, axis=1)) < 1e-9 for e in ends)


@pytest.mark.parametrize(
    "curves, match",
    [
        ({"short": [[0.0, 0.0]]}, "curve 'short' needs at least two points"),
        ({"still": [[0.0, 0.0], [0.0, 0.0]]}, "curve 'still' has a segment of zero length"),
        ({}, "at least one curve"),
    ],
)
def test_bad_curves_are_refused_by_name(curves, match):
    with pytest.raises(ValueError, match=match):
        CurveNetwork(curves)


def test_wing_veins_are_refused_by_key_and_name_when_they_leave_the_wing():
    good = [{"name": "le", "points": [[-0.001, 0.0115], [-0.049, 0.0115]]}]
    assert vein_network(good, 0.05, 0.025, 2e-3).names == ["le"]
    out = [{"name": "stray", "points": [[-0.001, 0.0], [-0.06, 0.0]]}]
    with pytest.raises(ValueError, match="literature.veins.curves: curve 'stray' leaves the wing"):
        vein_network(out, 0.05, 0.025, 2e-3)
    edge = [{"name": "edge", "points": [[-0.001, 0.0125], [-0.049, 0.0125]]}]  # patch overhangs
    with pytest.raises(ValueError, match="curve 'edge' leaves the wing"):
        vein_network(edge, 0.05, 0.025, 2e-3)
    with pytest.raises(ValueError, match="curve 'one' needs at least two points"):
        vein_network([{"name": "one", "points": [[-0.01, 0.0]]}], 0.05, 0.025, 2e-3)
    twice = good + good
    with pytest.raises(ValueError, match="the name 'le' is used twice"):
        vein_network(twice, 0.05, 0.025, 2e-3)


def _field(points):
    """A sensor's Gramian (N, 1, 2, 2): informative about state 0 near (3, 4), about state
    1 near (0, 0) (the peaks of a known field)."""
    p = np.asarray(points, dtype=float)
    a = np.exp(-np.sum((p - [3.0, 4.0]) ** 2, axis=-1))
    b = np.exp(-np.sum((p - [0.0, 0.0]) ** 2, axis=-1))
    W = np.zeros((p.shape[0], 1, 2, 2))
    W[:, 0, 0, 0], W[:, 0, 1, 1] = a + 1e-3, b + 1e-3
    return W


def test_pso_on_the_arc_length_finds_the_peaks_and_keeps_the_spacing():
    """Two sensors, trace of the inverse: one at each peak, both at curve points (the
    peaks are vertices of the network), and PSO on the parameter matches the node design."""
    plane = Domain(_field, [-1.0, -1.0], [4.0, 6.0], Objective("trace_inv"), d_allowed=0.5)
    domain = NET.domain(plane)
    rngs = [np.random.default_rng(1)]
    sel = pso_ipm(domain, 2, rngs, swarm=SwarmOptions(particles=20, iterations=40))
    found = sel.positions[np.argsort(sel.positions[:, 0])]
    np.testing.assert_allclose(found, [[0.0, 0.0], [3.0, 4.0]], atol=2e-2)
    assert min_distance(sel.positions[None])[0] >= 0.5
    pts, _ = NET.sample(0.25)
    node = select(
        _field(pts),
        2,
        objective="trace_inv",
        method="grid",
        coords=pts,
        d_allowed=0.5,
        certify=False,
        dims=("candidate", "build", "row", "col"),
    )
    assert sel.cost <= node.cost * (1 + 1e-6)
    # a layout that crowds two sensors on one spot is penalised
    assert np.isinf(domain.cost(np.array([[[1.0], [1.1]]]))[0])


def test_a_network_outside_the_domain_is_refused():
    plane = Domain(_field, [0.5, -1.0], [4.0, 6.0], Objective("trace_inv"))
    with pytest.raises(ValueError, match="curve 'spar' leaves the domain"):
        NET.domain(plane)
