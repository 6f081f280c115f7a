"""Kinematics of a flapping wing on a rotating body, in the wing-fixed frame.

Frames: the wing frame has x along the span (the wing occupies x in [-L, 0], root at
x = 0), y along the root chord and z normal to the plate. The wing flaps by the angle
phi about the root chord axis y; the body turns at the rate omega about its yaw axis,
which is the wing normal at phi = 0. With ``R(t) = R_z(psi) R_y(phi)`` (psi' = omega)
mapping wing to inertial coordinates, the wing frame's angular velocity is

    Omega = phi' e_y + omega n(phi),     n(phi) = (-sin phi, 0, cos phi),

and a material point r = (x, y, 0) of the undeformed plate (root fixed in inertial
space) accelerates as ``a = Omega' x r + Omega x (Omega x r)`` in wing components, where
``Omega'`` includes the term from n(phi) turning as phi changes.

The inertial loads per unit area factorise into scalar functions of time
(:func:`load_scalars`) times fixed spatial fields or the deflection:

    in-plane  b = -rho h (a_x, a_y) = rho h [s1 (x, 0) + s2 (0, y) + s3 (-y, 0) + s4 (0, -x)]
    transverse p = -rho h a_z       = rho h (cx x + cy y)
    centrifugal term on the deflection  +rho h s5 w,   s5 = Omega_x^2 + Omega_y^2,

and, first order in the deflection w e_z of a point and its rate (Coriolis ``2 Omega x w'
e_z``, Euler ``Omega' x w e_z``, centripetal ``Omega x (Omega x w e_z)``), in-plane

    b_w = rho h [(k1 w' + k2 w), (k3 w' + k4 w)],
    k1 = -2 Omega_y,  k2 = -(Omega'_y + Omega_x Omega_z),
    k3 = 2 Omega_x,   k4 = Omega'_x - Omega_y Omega_z.

(The transverse Coriolis load of the in-plane velocity, ``2 rho h (Omega_y u' - Omega_x
v')``, is neglected: the membrane displacements are of order rho phidot^2 L^3 / E, about
1e-4 of the deflection.)

Units: angles rad, rates rad/s, accelerations rad/s^2, lengths m.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = [
    "SCALARS",
    "Kinematics",
    "acceleration",
    "deflection_loads",
    "frame_rates",
    "load_scalars",
    "trajectory_scalars",
]


def frame_rates(phi, phidot, omega, phiddot, omegadot):
    """Angular velocity ``Omega`` and its rate ``Omega'`` of the wing frame (wing components).

    All arguments broadcast; the results have a trailing axis of length 3 (rad/s, rad/s^2).
    """
    s, c = np.sin(phi), np.cos(phi)
    Om = np.stack(np.broadcast_arrays(-omega * s, phidot, omega * c), axis=-1)
    dOm = np.stack(
        np.broadcast_arrays(
            -omegadot * s - omega * phidot * c, phiddot, omegadot * c - omega * phidot * s
        ),
        axis=-1,
    )
    return Om, dOm


def acceleration(r, Om, dOm):
    """Acceleration ``Omega' x r + Omega x (Omega x r)`` of wing-fixed points r (m/s^2)."""
    r = np.asarray(r, dtype=float)
    return np.cross(dOm, r) + np.cross(Om, np.cross(Om, r))


#: Names of the load scalars, in the order of :func:`load_scalars`.
SCALARS = ("s1", "s2", "s3", "s4", "s5", "cx", "cy", "k1", "k2", "k3", "k4")


def load_scalars(Om, dOm):
    """The load scalars :data:`SCALARS` of the inertial model (module docstring).

    Returns an array with a trailing axis of length 11 (units rad^2/s^2 or rad/s^2; k1 and
    k3 rad/s).
    """
    Ox, Oy, Oz = Om[..., 0], Om[..., 1], Om[..., 2]
    dOx, dOy, dOz = dOm[..., 0], dOm[..., 1], dOm[..., 2]
    return np.stack(
        [
            Oy**2 + Oz**2,  # s1: in-plane (x, 0)
            Ox**2 + Oz**2,  # s2: in-plane (0, y)
            Ox * Oy - dOz,  # s3: in-plane (-y, 0)
            dOz + Ox * Oy,  # s4: in-plane (0, -x)
            Ox**2 + Oy**2,  # s5: centrifugal softening of w
            dOy - Oz * Ox,  # cx: transverse x
            -(dOx + Oz * Oy),  # cy: transverse y
            -2.0 * Oy,  # k1: in-plane x per w' (Coriolis)
            -(dOy + Ox * Oz),  # k2: in-plane x per w (Euler, centripetal)
            2.0 * Ox,  # k3: in-plane y per w'
            dOx - Oy * Oz,  # k4: in-plane y per w
        ],
        axis=-1,
    )


@dataclass(frozen=True)
class Kinematics:
    """Nominal flapping and rotation (paper eq. for phi'; linear ramp over the 2nd beat).

    ``phi'(t) = ramp(t) A (2 pi f1 cos 2 pi f1 t + r 2 pi f2 cos 2 pi f2 t)`` and
    ``omega(t) = ramp(t) omega_max``; the ramp is 0 before ``ramp_start``, 1 after
    ``ramp_end`` and linear in between.

    Attributes
    ----------
    amplitude : float
        A (rad).
    f1, f2 : float
        Harmonic frequencies (Hz).
    harmonic_ratio : float
        r, amplitude ratio of the second harmonic (the paper's 1/5).
    omega : float
        omega_max, body rotation rate after the ramp (rad/s).
    ramp_start, ramp_end : float
        Ramp interval (s).
    """

    amplitude: float
    f1: float
    f2: float
    harmonic_ratio: float
    omega: float
    ramp_start: float
    ramp_end: float

    def __post_init__(self):
        if not self.ramp_end > self.ramp_start >= 0:
            raise ValueError(
                f"need 0 <= ramp_start < ramp_end, got {self.ramp_start}, {self.ramp_end}"
            )

    def _ramp(self, t, left: bool = False):
        T = self.ramp_end - self.ramp_start
        r = np.clip((t - self.ramp_start) / T, 0.0, 1.0)
        if left:
            inside = (t > self.ramp_start) & (t <= self.ramp_end)
        else:
            inside = (t >= self.ramp_start) & (t < self.ramp_end)
        return r, np.where(inside, 1.0 / T, 0.0)

    def _steady(self, t):
        w1, w2 = 2 * np.pi * self.f1, 2 * np.pi * self.f2
        A, q = self.amplitude, self.harmonic_ratio
        v = A * (w1 * np.cos(w1 * t) + q * w2 * np.cos(w2 * t))
        dv = -A * (w1**2 * np.sin(w1 * t) + q * w2**2 * np.sin(w2 * t))
        return v, dv

    def rates(self, t, left: bool = False):
        """Nominal ``(phi', omega, phi'', omega')`` at times t (rad/s, rad/s^2).

        The accelerations jump at the ends of the ramp; there they are the limits from the
        right, or from the left with ``left=True`` (for the end of an integration step).
        """
        t = np.asarray(t, dtype=float)
        r, dr = self._ramp(t, left)
        v, dv = self._steady(t)
        return r * v, r * self.omega, dr * v + r * dv, dr * self.omega


def deflection_loads(s, w, wd):
    """The in-plane loads of the deflection per unit rho h, ``(k1 w' + k2 w, k3 w' + k4 w)``,
    for load scalars s (..., 11) and deflection coordinates w, w' (..., n)."""
    return s[..., 7:8] * wd + s[..., 8:9] * w, s[..., 9:10] * wd + s[..., 10:11] * w


def trajectory_scalars(
    kin: Kinematics, t: float, rigid: np.ndarray, rates: np.ndarray, left: bool = False
):
    """Load scalars of a batch of trajectories at time t.

    Parameters
    ----------
    kin : Kinematics
        The nominal motion.
    t : float
        Time (s).
    rigid : (B, 3) ndarray
        ``(dphidot, domega, phi)`` of each trajectory: deviations of the rates from the
        nominal ones (rad/s) and the flapping angle (rad).
    rates : (B, 2) ndarray
        ``d(dphidot)/dt, d(domega)/dt`` (rad/s^2): the realised noise accelerations.
    left : bool
        Nominal accelerations as limits from the left (see :meth:`Kinematics.rates`).

    Returns
    -------
    s : (B, 11) ndarray
        :func:`load_scalars` of the realised motion.
    phidot : (B,) ndarray
        The realised flapping rate (rad/s).
    """
    pd_n, om_n, pdd_n, omd_n = kin.rates(t, left)
    phidot = pd_n + rigid[:, 0]
    Om, dOm = frame_rates(
        rigid[:, 2], phidot, om_n + rigid[:, 1], pdd_n + rates[:, 0], omd_n + rates[:, 1]
    )
    return load_scalars(Om, dOm), phidot
