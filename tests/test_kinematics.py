import numpy as np
import pytest

from stochgram.models.wing.kinematics import (
    Kinematics,
    acceleration,
    frame_rates,
    load_scalars,
)


def Ry(p):
    c, s = np.cos(p), np.sin(p)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def Rz(p):
    c, s = np.cos(p), np.sin(p)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def test_acceleration_equals_second_derivative_of_rotated_point(rng):
    """a(r) = R^T d^2(R r)/dt^2 with R = R_z(psi) R_y(phi), psi' = omega.

    Fourth-order central differences with h = 1e-3 s: truncation ~ h^4 f^(6) ~ 1e-11 and
    round-off ~ 1e-16 |r| / h^2 ~ 1e-11 for these O(1) motions, so 1e-8 relative is strict.
    """
    a1, w1, c1, a2, w2, g = rng.uniform(0.3, 1.5, 6)

    def phi(t):
        return a1 * np.sin(w1 * t + c1)

    def psi(t):
        return a2 * np.sin(w2 * t) + g * t

    def pos(t, r):
        return Rz(psi(t)) @ Ry(phi(t)) @ r

    h = 1e-3
    for _ in range(5):
        t = rng.uniform(0, 3)
        r = np.array([-rng.uniform(0, 0.05), rng.uniform(-0.0125, 0.0125), 0.0])
        d2 = (
            -pos(t + 2 * h, r)
            + 16 * pos(t + h, r)
            - 30 * pos(t, r)
            + 16 * pos(t - h, r)
            - pos(t - 2 * h, r)
        ) / (12 * h**2)
        a_fd = (Rz(psi(t)) @ Ry(phi(t))).T @ d2
        phid = a1 * w1 * np.cos(w1 * t + c1)
        phidd = -a1 * w1**2 * np.sin(w1 * t + c1)
        om = a2 * w2 * np.cos(w2 * t) + g
        omd = -a2 * w2**2 * np.sin(w2 * t)
        Om, dOm = frame_rates(phi(t), phid, om, phidd, omd)
        np.testing.assert_allclose(acceleration(r, Om, dOm), a_fd, rtol=1e-8, atol=1e-10)


def test_load_fields_reproduce_minus_rho_h_a(rng):
    Om, dOm = rng.standard_normal(3), rng.standard_normal(3)
    s1, s2, s3, s4, s5, cx, cy, k1, k2, k3, k4 = load_scalars(Om, dOm)
    for _ in range(5):
        x, y = rng.uniform(-0.05, 0), rng.uniform(-0.0125, 0.0125)
        a = acceleration(np.array([x, y, 0.0]), Om, dOm)
        b = (
            s1 * np.array([x, 0])
            + s2 * np.array([0, y])
            + s3 * np.array([-y, 0])
            + s4 * np.array([0, -x])
        )
        np.testing.assert_allclose(b, -a[:2], rtol=1e-12, atol=1e-14)
        assert cx * x + cy * y == pytest.approx(-a[2], rel=1e-12, abs=1e-14)
    # centrifugal term on a deflection w e_z: -[Omega x (Omega x w e_z)]_z = (Ox^2 + Oy^2) w
    ez = np.array([0.0, 0.0, 1.0])
    assert -np.cross(Om, np.cross(Om, ez))[2] == pytest.approx(s5)
    # in-plane loads of first order in a deflection w and its rate w' (Coriolis 2 Omega x w'
    # e_z): the in-plane part of -(a(r + w e_z) + 2 Omega x w' e_z - a(r))
    w, wd = rng.standard_normal(2)
    r = np.array([-0.02, 0.004, 0.0])
    extra = acceleration(r + w * ez, Om, dOm) - acceleration(r, Om, dOm)
    extra += 2 * np.cross(Om, wd * ez)
    np.testing.assert_allclose([k1 * wd + k2 * w, k3 * wd + k4 * w], -extra[:2], rtol=1e-12)
    Om0, dOm0 = frame_rates(0.3, 0.0, 0.0, 0.0, 0.0)  # phidot = omega = 0: they vanish
    assert not np.any(load_scalars(Om0, dOm0)[7:])


def test_nominal_kinematics_ramp_and_derivatives():
    kin = Kinematics(np.pi / 6, 25.0, 50.0, 0.2, 0.02, 0.04, 0.08)
    t = np.linspace(0, 0.2, 20001)
    pd, om, pdd, omd = kin.rates(t)
    assert np.all(pd[t < 0.04] == 0) and np.all(om[t < 0.04] == 0)
    assert np.allclose(om[t > 0.08], 0.02)
    steady = (
        np.pi / 6 * (50 * np.pi * np.cos(50 * np.pi * t) + 20 * np.pi * np.cos(100 * np.pi * t))
    )
    np.testing.assert_allclose(pd[t > 0.08], steady[t > 0.08])
    inner = (t > 0.001) & (np.abs(t - 0.04) > 1e-4) & (np.abs(t - 0.08) > 1e-4) & (t < 0.199)
    fd = np.gradient(pd, t)
    np.testing.assert_allclose(pdd[inner], fd[inner], rtol=1e-3, atol=1e-2 * np.abs(pdd).max())
    with pytest.raises(ValueError, match="ramp"):
        Kinematics(1, 1, 1, 0, 0, 0.1, 0.05)
