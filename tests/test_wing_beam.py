"""The geometrically exact beam of the nonlinearity study: the elastica, the rotating-frame
loads in closed form, and linear theory as its small-amplitude limit."""

import numpy as np
import pytest

from stochgram.models.wing.beam import (
    Beam,
    beam_from_plate,
    elastica_tip,
    linear_response,
    tip_load,
)
from stochgram.models.wing.fe import PlateParams
from stochgram.models.wing.kinematics import Kinematics
from stochgram.models.wing.nonlinearity import (
    ELASTICA_EI,
    ELASTICA_LENGTH,
    elastica_beam,
    elastica_check,
)


def test_elastica_closed_form_reproduces_bisshopp_and_drucker():
    """P L^2 / EI = 1: tip deflection 0.30172 L, shortening 0.05643 L (their table)."""
    tip = elastica_tip(1.0)
    assert tip["deflection"] == pytest.approx(0.30172, abs=1e-5)
    assert tip["shortening"] == pytest.approx(0.05643, abs=1e-5)


def test_beam_matches_the_elastica_at_large_deflection():
    """Within 1 % (the issue's tolerance; measured 1e-5: O(h^2) of 160 elements and the
    extensibility EI / (EA L^2) = 4e-7) up to a tip rotation of 82 degrees."""
    check = elastica_check()
    assert check["max_rel_error"] < 0.01, check
    assert check["loads"][-1]["reference"]["theta0"] > 1.4


def test_small_tip_load_gives_the_linear_cantilever():
    """P L^3 / (3 EI) at a load 1e-4 of the elastica's unit, within 2e-4: the O(h^2) error of
    80 linear elements with mid-point integration (measured 5e-5; shear adds P L / GA,
    4e-7 of it)."""
    L, EI = ELASTICA_LENGTH, ELASTICA_EI
    beam = elastica_beam(80)
    P = 1e-4 * EI / L**2
    assert tip_load(beam, P, increments=1)[-1, 1] == pytest.approx(P * L**3 / (3 * EI), rel=2e-4)


def test_inertial_loads_match_the_rotating_frame_closed_form():
    """Per unit mass, flapping at phidot about y, in (X along the span, Z): F_X = phidot^2 X +
    phi'' Z + 2 phidot Z', F_Z = phidot^2 Z - phi'' X - 2 phidot X' (minus alpha Z')."""
    p = beam_from_plate(
        PlateParams(0.05, 0.025, 12.7e-6, 0.3e9, 0.35, 1180.0, 500.0, 0.0, 4, 2), 4
    )
    beam = Beam(p)
    rng = np.random.default_rng(1)
    q, v = rng.normal(size=beam.ndof) * 1e-3, rng.normal(size=beam.ndof)
    pd, pdd = 120.0, -3e4
    f, _, _ = beam.inertial(q, v, pd, pdd)
    X = beam.s[1:] + q[0::3]
    Z, VX, VZ = q[1::3], v[0::3], v[1::3]
    m = p.rho_a * beam.lumped
    np.testing.assert_allclose(f[0::3], m * (pd**2 * X + pdd * Z + 2 * pd * VZ), rtol=1e-12)
    np.testing.assert_allclose(
        f[1::3], m * (pd**2 * Z - pdd * X - 2 * pd * VX - p.alpha * VZ), rtol=1e-12
    )
    assert not np.any(f[2::3])


def test_nonlinear_reference_tends_to_linear_theory_at_small_amplitude():
    """The wing's beam (coarse) along one wingbeat: the difference from linear theory is
    O(drive^2) (the first neglected term is quadratic): a ratio of 4 when the drive halves,
    within 25 %, so relative to the linear response it falls as the drive; at drive 0.1 it
    is still 3 % (far above the central difference's error), the size of the effect."""
    plate = PlateParams(0.05, 0.025, 12.7e-6, 0.3e9, 0.35, 1180.0, 500.0, 0.0, 4, 2)
    beam = Beam(beam_from_plate(plate, 40))
    kin = Kinematics(np.pi / 6, 25.0, 50.0, 0.2, 0.0, 0.0, 0.02)
    times = np.arange(1, 121) * 5e-4
    lin, _ = linear_response(beam, kin, 0.0, times, 2)
    e0 = 0.5 * sum(beam.run(kin, 0.0, times, 2, d)[0] for d in (1e-3, -1e-3))
    gaps = []
    for drive in (0.1, 0.05):
        nl, _ = beam.run(kin, 0.0, times, 2, drive)
        pred = e0 + drive * (lin - e0)
        gaps.append(np.abs(nl - pred).max())
        scale = np.abs(pred - e0).max()
    assert gaps[0] / gaps[1] == pytest.approx(4.0, rel=0.25), gaps
    assert gaps[1] / scale > 1e-3
