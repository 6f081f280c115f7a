"""The second-order terms: the strip that found them, against the exact beam, and the plate
model's, against the strip's closed forms and as a second-order correction."""

from dataclasses import replace

import numpy as np
import pytest
from test_wing import small_cfg

from stochgram.models.wing.beam import Beam, beam_from_plate, linear_response
from stochgram.models.wing.fe import PlateParams
from stochgram.models.wing.kinematics import Kinematics
from stochgram.models.wing.model import WingModel, build_wing_model
from stochgram.models.wing.nonlinearity import plate_strain
from stochgram.models.wing.second_order import SecondOrderParams, shortening_coefficients
from stochgram.models.wing.second_order_beam import TERMS, SecondOrderBeam
from stochgram.models.wing.setup import setup_from_config
from stochgram.models.wing.simulate import chord_mean

PLATE = PlateParams(0.05, 0.025, 12.7e-6, 0.3e9, 0.35, 1180.0, 500.0, 0.0, 4, 2)
#: Flapping from rest at 0, full amplitude after 20 ms; the runs end at 60 ms.
KIN = Kinematics(np.pi / 6, 25.0, 50.0, 0.2, 0.0, 0.0, 0.02)
TIMES = 5e-4 * np.arange(1, 121)
LATE = TIMES > 0.04


def _rel(a, b):
    """Median over the span of max_t |a - b| / max_t |b| over the last 20 ms."""
    return float(np.median(np.abs(a - b)[LATE].max(0) / np.abs(b)[LATE].max(0)))


@pytest.fixture(scope="module")
def exact():
    beam = Beam(beam_from_plate(PLATE, 80))
    nonlinear, _ = beam.run(KIN, 0.0, TIMES, 2)
    linear, _ = linear_response(beam, KIN, 0.0, TIMES, 2)
    return beam, nonlinear, linear


def test_strip_integrals_match_closed_forms():
    """int_0^X s^2 = X^3 / 3 and int_X^L s^2 = (L^3 - X^3) / 3 at the Gauss points, within
    1e-3 of L^3 / 3 (the trapezoidal rule's O(h^2) on 30 graded elements)."""
    strip = SecondOrderBeam(beam_from_plate(PLATE, 30))
    X, L = strip.X, PLATE.span
    assert np.allclose(strip.cumulative(X**2), X**3 / 3, atol=1e-3 * L**3 / 3)
    assert np.allclose(strip.tail(X**2), (L**3 - X**3) / 3, atol=1e-3 * L**3 / 3)


def test_strip_without_terms_is_the_exact_beams_linear_theory(exact):
    """Hermite Euler-Bernoulli elements against the exact beam's own linearisation: median
    below 1.5 % (measured 0.77 % with 40 / 80 elements, 3 % with 40 / 40: the O(h^2) of the
    exact beam's linear elements; 0.3 % with 60 / 160 over the default run's window)."""
    beam, _, linear = exact
    strain, _ = SecondOrderBeam(replace(beam.p, elements=40)).run(KIN, 0.0, TIMES, 2, beam.mid)
    assert _rel(strain, linear) < 0.015


def test_all_three_terms_reproduce_the_exact_beam_and_fewer_do_not(exact):
    """With every term of TERMS the strip is at least 3 times closer to the exact beam than
    linear theory is; with the first two alone it is not (the shortening's inertia is the
    term without which the others overshoot; the default run: 6 % against 53 %)."""
    beam, nonlinear, linear = exact
    params = replace(beam.p, elements=20)
    full, _ = SecondOrderBeam(params, TERMS).run(KIN, 0.0, TIMES, 2, beam.mid)
    partial, _ = SecondOrderBeam(params, TERMS[:2]).run(KIN, 0.0, TIMES, 2, beam.mid)
    gap = _rel(linear, nonlinear)
    assert _rel(full, nonlinear) < gap / 3
    assert _rel(partial, nonlinear) > gap / 2


def test_unknown_strip_term_is_refused():
    with pytest.raises(ValueError, match="unknown terms"):
        SecondOrderBeam(beam_from_plate(PLATE, 4), ["stretching"])


@pytest.fixture(scope="module")
def plate_model():
    cfg = small_cfg()
    cfg.update(nonlinear="second_order", second_order={"pod_modes": 4, "stress_tolerance": 1e-4})
    s = setup_from_config(cfg)
    return s, build_wing_model(**s.model_args)


def test_second_order_model_round_trips_through_netcdf(plate_model):
    _, model = plate_model
    back = WingModel.from_dataset(model.to_dataset())
    assert back.nonlinear == "second_order"
    for k in ("pod", "g1", "p1", "g2", "p2", "tx", "ty", "strain", "zeta_max"):
        assert np.array_equal(getattr(back.second_order, k), getattr(model.second_order, k)), k
    assert WingModel.from_dataset(model.linear().to_dataset()).second_order is None


def test_inertia_map_is_the_derivative_of_the_shortening_stress_in_the_acceleration(plate_model):
    """zeta2 = c2 p2^T is affine in xi'' (through Q''): its exact derivative, from two
    evaluations, must be inertia_map (to round-off of the O(1) coefficients)."""
    _, model = plate_model
    so, rng = model.second_order, np.random.default_rng(3)
    B, r = 3, model.second_order.r
    xi, xid, xidd = (rng.standard_normal((B, r)) for _ in range(3))
    s, oz = rng.standard_normal((B, 11)), rng.standard_normal(B)

    def zeta2(acc):
        return shortening_coefficients(so.pairs, xi, xid, s, oz, acc)[0] @ so.p2.T

    Z = so.inertia_map(xi)  # (B, r2, r)
    for j in range(r):
        e = np.zeros((B, r))
        e[:, j] = 1.0
        column = zeta2(xidd + e) - zeta2(xidd)
        assert np.allclose(Z[:, :, j], column, rtol=1e-10, atol=1e-12 * np.abs(so.p2).max())


def test_second_order_terms_are_quadratic_in_the_deflection(plate_model):
    """Scaling the transverse drive by d scales the deflection's strain by d and the
    second-order part relative to it by d (the tension of the deflection; the shortening's
    part goes with d^2): halving d halves it, within 10 %. The strain of the undeformed
    plate (the centrifugal membrane strain, independent of d) is taken out first."""
    s, model = plate_model
    late = slice(-80, None)  # the last 40 ms
    rest = plate_strain(replace(model, fx=0 * model.fx, fy=0 * model.fy), s)["strain"][late]

    def second_order_share(d):
        scaled = replace(model, fx=model.fx * d, fy=model.fy * d)
        a = plate_strain(scaled, s)["strain"][late]
        b = plate_strain(scaled.linear(), s)["strain"][late]
        return np.abs(a - b).max() / np.abs(b - rest).max()

    ratio = second_order_share(0.01) / second_order_share(0.02)
    assert ratio == pytest.approx(0.5, rel=0.1)


def test_shortening_membrane_strain_matches_the_strip_formula(plate_model):
    """Along the linear run, the chord mean of group 2's membrane strain (the shortening's
    loads and inertia) against the strip's ``int_X^L rho A (s1 u - u'') / EA`` with ``u =
    -1/2 int_0^X w_X^2`` from the chord-mean curvature: correlated > 0.95 at mid-span and
    the amplitudes within 15 % (the default run: 0.997 and 3 %)."""
    from stochgram.models.wing.kinematics import trajectory_scalars
    from stochgram.models.wing.second_order import omega_z, shortening_coefficients
    from stochgram.models.wing.study import prepare

    s, model = plate_model
    so, m = model.second_order, model.dim
    wing, sim = prepare(model.linear(), s)
    z, zero, Z, T = np.zeros((1, wing.size)), np.zeros((1, 2)), [], []
    for k in range(sim.index(0.12)):
        z = wing.advance(z, k * sim.dt, sim.dt, sim.substeps, zero)
        Z.append(z[0])
        T.append((k + 1) * sim.dt)
    Z, T = np.array(Z), np.array(T)
    eta, etad = Z[:, 3 : 3 + m], Z[:, 3 + m :]
    xi, xid, xidd = eta @ so.pod, etad @ so.pod, np.gradient(etad, sim.dt, axis=0) @ so.pod
    S = np.array(
        [
            trajectory_scalars(s.kinematics, t, r[None, :3], zero, True)[0][0]
            for t, r in zip(T, Z, strict=True)
        ]
    )
    oz = np.array(
        [omega_z(s.kinematics, t, r[None, :3], True)[0] for t, r in zip(T, Z, strict=True)]
    )
    c2 = shortening_coefficients(so.pairs, xi, xid, S, oz, xidd)[0]
    plate = chord_mean(model.x, model.y, (c2 @ so.p2.T) @ so.strain.T)
    h, p = s.plate.thickness, s.plate
    xs = np.unique(np.round(model.x, 12))
    order = np.argsort(-xs)
    span = -xs[order]
    wxx = -2 / h * chord_mean(model.x, model.y, eta @ model.strain_shapes.T)[:, order]

    def from_root(f):
        inc = 0.5 * (f[:, 1:] + f[:, :-1]) * np.diff(span)
        return np.concatenate([np.zeros((f.shape[0], 1)), np.cumsum(inc, axis=1)], axis=1)

    u = -0.5 * from_root(from_root(wxx) ** 2)
    udd = np.gradient(np.gradient(u, sim.dt, axis=0), sim.dt, axis=0)
    force = p.density * h * p.chord * (S[:, 0:1] * u - udd)
    tension = from_root(force)[:, -1:] - from_root(force)
    strip = tension / (p.youngs_modulus * h * p.chord)
    late = T > 0.09
    mid = int(np.argmin(np.abs(span - 0.5 * p.span)))
    a, b = plate[:, order][late, mid], strip[late, mid]
    assert np.corrcoef(a, b)[0, 1] > 0.95
    assert np.abs(a).max() == pytest.approx(np.abs(b).max(), rel=0.15)


@pytest.mark.parametrize(
    ("change", "key"),
    [
        ({"nonlinear": "cubic"}, "wing.nonlinear"),
        ({"loads": "undeformed"}, "wing.loads: first_order"),
        ({"second_order": {"pod_modes": 0, "stress_tolerance": 1e-4}}, "wing.second_order"),
        ({"second_order": {"pod_modes": 4, "stress_tolerance": 0.0}}, "wing.second_order"),
    ],
)
def test_bad_second_order_config_is_refused_by_name(change, key):
    cfg = small_cfg()
    cfg.update(nonlinear="second_order", second_order={"pod_modes": 4, "stress_tolerance": 1e-4})
    cfg.update(change)
    with pytest.raises(ValueError, match=key):
        setup_from_config(cfg)


def test_second_order_params_check_their_ranges():
    with pytest.raises(ValueError, match="pod_modes"):
        SecondOrderParams(pod_modes=0)
