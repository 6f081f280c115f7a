"""Parameters of the wing study and their construction from the config (no simulation code)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .kinematics import Kinematics
from .plate import PlateParams

__all__ = [
    "EncoderParams",
    "SimulationParams",
    "WingSetup",
    "chunk_range",
    "kinematics_from",
    "peak_centrifugal",
    "plate_from",
    "setup_from_config",
]


@dataclass(frozen=True)
class SimulationParams:
    """Time grid, perturbation and noise timing (s, rad/s).

    Attributes
    ----------
    dt : float
        Output interval (s).
    substeps : int
        RK4 steps per ``dt``.
    t_end : float
        End of the simulation (s).
    t0 : float
        Perturbation time, start of the Gramian window (s).
    t1 : float
        Gramian horizon (s); ``t0 + t1 <= t_end``.
    eps : float
        Perturbation of phidot and omega (rad/s).
    noise_start : {"perturbation", "zero"}
        Noise from ``t0`` on (all 2n simulations of a build share the state at ``t0``) or
        from ``t = 0``.
    """

    dt: float
    substeps: int
    t_end: float
    t0: float
    t1: float
    eps: float
    noise_start: str = "perturbation"

    def __post_init__(self):
        if self.dt <= 0 or self.substeps < 1 or self.eps <= 0:
            raise ValueError("dt and eps must be > 0 and substeps >= 1")
        if self.noise_start not in ("perturbation", "zero"):
            raise ValueError(
                f"noise_start must be 'perturbation' or 'zero', got {self.noise_start}"
            )
        for name in ("t_end", "t0", "t1"):
            if not np.isclose(getattr(self, name) / self.dt, round(getattr(self, name) / self.dt)):
                raise ValueError(f"{name} = {getattr(self, name)} s is not a multiple of dt")
        if self.t0 + self.t1 > self.t_end + 1e-12 or self.t1 <= 0 or self.t0 <= 0:
            raise ValueError("need 0 < t0, 0 < t1 and t0 + t1 <= t_end")

    def index(self, t: float) -> int:
        return int(round(t / self.dt))


@dataclass(frozen=True)
class EncoderParams:
    """STA filter and sigmoid (s, rad/s, -); ``C_xi`` None means the nominal-run default."""

    a: float
    b: float
    omega_sta: float
    c: float
    d: float
    N: float
    C_xi: float | None = None


@dataclass(frozen=True)
class WingSetup:
    """All parameters of the wing study, validated (see ``config/config.yaml``)."""

    plate: PlateParams
    kinematics: Kinematics
    simulation: SimulationParams
    encoder: EncoderParams
    load_model: str
    Q: np.ndarray
    builds: int
    chunks: int


def peak_centrifugal(kin: Kinematics) -> float:
    """Largest nominal ``phidot^2 + omega^2`` after the ramp (rad^2/s^2), on a 10 us grid.

    The nominal motion is periodic after the ramp with the period of ``f1`` (``f2`` is
    taken as a harmonic of it), so one period after ``ramp_end`` holds the peak.
    """
    t = kin.ramp_end + np.linspace(0.0, 1.0 / kin.f1, int(np.ceil(1.0 / kin.f1 / 1e-5)) + 1)
    phidot, omega, _, _ = kin.rates(t)
    return float(np.max(phidot**2 + omega**2))


def kinematics_from(cfg: dict) -> Kinematics:
    """:class:`Kinematics` from the ``wing.kinematics`` config section."""
    k = cfg
    return Kinematics(
        k["amplitude"],
        k["f1"],
        k["f2"],
        k["harmonic_ratio"],
        k["omega"],
        k["ramp_start"],
        k["ramp_end"],
    )


def plate_from(cfg: dict, kin: Kinematics) -> PlateParams:
    """:class:`PlateParams` from ``wing.plate``; tension fractions become absolute levels."""
    p = dict(cfg)
    peak = peak_centrifugal(kin)
    levels = tuple(sorted({float(f) * peak for f in p.pop("tension_fractions")}))
    return PlateParams(**p, tension_levels=levels)


def setup_from_config(cfg: dict) -> WingSetup:
    """Build a :class:`WingSetup` from the ``wing`` section of the config."""
    kin = kinematics_from(cfg["kinematics"])
    s = cfg["simulation"]
    sim = SimulationParams(
        s["dt"], s["substeps"], s["t_end"], s["t0"], s["t1"], s["eps"], s["noise_start"]
    )
    e = cfg["encoder"]
    enc = EncoderParams(
        e["a"],
        e["b"],
        e["omega_sta"],
        e["c"],
        e["d"],
        e["N"],
        None if e["C_xi"] == "auto" else float(e["C_xi"]),
    )
    if enc.N > sim.t0:
        raise ValueError("the encoder's filter length N must not exceed the perturbation time t0")
    Q = np.asarray(s["Q"], dtype=float)
    if int(s["chunks"]) > int(s["builds"]):
        raise ValueError(f"wing.simulation.chunks ({s['chunks']}) exceeds builds ({s['builds']})")
    return WingSetup(
        plate_from(cfg["plate"], kin),
        kin,
        sim,
        enc,
        cfg["load_model"],
        Q,
        int(s["builds"]),
        int(s["chunks"]),
    )


def chunk_range(builds: int, chunks: int, chunk: int) -> tuple[int, int]:
    """``(first_build, count)`` of chunk ``chunk`` when ``builds`` are split into ``chunks``."""
    if not 0 <= chunk < chunks:
        raise ValueError(f"chunk {chunk} is outside 0..{chunks - 1}")
    edges = np.linspace(0, builds, chunks + 1).round().astype(int)
    return int(edges[chunk]), int(edges[chunk + 1] - edges[chunk])
