"""Parameters of the wing study and their construction from the config (no simulation code)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .fe import PlateParams
from .kinematics import Kinematics
from .model import LOAD_MODELS
from .reduction import BasisParams
from .second_order import NONLINEAR_MODELS, SecondOrderParams, SecondOrderSpec
from .stiffness_profiles import STIFFNESS

__all__ = [
    "EncoderParams",
    "SimulationParams",
    "WingSetup",
    "basis_from",
    "encoder_from",
    "loads_from",
    "chunk_range",
    "kinematics_from",
    "model_params",
    "peak_centrifugal",
    "plate_from",
    "second_order_from",
    "setup_from_config",
    "simulation_from",
    "STIFFNESS",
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
    """All parameters of the wing study, validated (see ``config/config.yaml``).

    ``strain`` is the output strain: ``"total"`` (membrane + bending) or ``"bending"``.
    ``Q`` is the Wiener covariance rate ((rad/s)^2/s) after the config's reading of its
    units (``Q_units``: ``"rate"`` takes the number as the rate, ``"per_step"`` as the
    variance of one output step's increment, so the rate is Q / dt). ``noise`` is
    ``"independent"`` (the paper's method) or ``"common"`` (see
    :func:`stochgram.empirical_gramian`).
    """

    plate: PlateParams
    basis: BasisParams
    kinematics: Kinematics
    simulation: SimulationParams
    encoder: EncoderParams
    strain: str
    Q: np.ndarray
    builds: int
    chunks: int
    noise: str = "independent"
    loads: str = "first_order"
    second_order: SecondOrderSpec | None = None

    @property
    def model_args(self) -> dict:
        """The keyword arguments of :func:`.model.build_wing_model` for this setup."""
        return {
            "plate": self.plate,
            "basis": self.basis,
            "loads": self.loads,
            "second_order": self.second_order,
        }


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
    keys = ("amplitude", "f1", "f2", "harmonic_ratio", "omega", "ramp_start", "ramp_end")
    return Kinematics(**{k: cfg[k] for k in keys})


def _stiffness(cfg: dict) -> dict:
    """The stiffness gradient's PlateParams keys from ``wing.stiffness`` and
    ``wing.stiffness_gradient``."""
    if cfg["stiffness"] not in STIFFNESS:
        raise ValueError(f"wing.stiffness must be one of {STIFFNESS}, got {cfg['stiffness']!r}")
    if cfg["stiffness"] == "uniform":
        return {}
    g = cfg["stiffness_gradient"]
    return {
        "stiffness_orders": float(g["orders"]),
        "stiffness_chord_share": float(g["chord_share"]),
    }


def plate_from(cfg: dict, mesh: str | None = None) -> PlateParams:
    """:class:`PlateParams` from the ``wing`` config section: ``plate`` with the named mesh
    (``mesh``, by default ``wing.mesh``) of ``meshes`` and the stiffness profile
    (``stiffness``, ``stiffness_gradient``)."""
    name = cfg["mesh"] if mesh is None else mesh
    if name not in cfg["meshes"]:
        raise ValueError(f"wing.mesh: unknown mesh {name!r}; named meshes: {list(cfg['meshes'])}")
    graded = _stiffness(cfg)
    try:
        return PlateParams(**cfg["plate"], **cfg["meshes"][name], **graded)
    except ValueError as err:
        if graded and "stiffness" in str(err):
            raise ValueError(f"wing.stiffness_gradient: {err}") from None
        raise


def loads_from(cfg: dict) -> str:
    """``wing.loads``, validated (one of :data:`.model.LOAD_MODELS`)."""
    if cfg["loads"] not in LOAD_MODELS:
        raise ValueError(f"wing.loads must be one of {LOAD_MODELS}, got {cfg['loads']!r}")
    return cfg["loads"]


def second_order_from(cfg: dict) -> SecondOrderSpec | None:
    """``wing.nonlinear`` and ``wing.second_order``, validated: the spec of the second-order
    terms (:mod:`.second_order`), or None for linear theory."""
    model = cfg["nonlinear"]
    if model not in NONLINEAR_MODELS:
        raise ValueError(f"wing.nonlinear must be one of {NONLINEAR_MODELS}, got {model!r}")
    if model == "linear":
        return None
    if loads_from(cfg) != "first_order":
        raise ValueError("wing.nonlinear: second_order needs wing.loads: first_order")
    try:
        params = SecondOrderParams(**cfg["second_order"])
    except (TypeError, ValueError) as err:
        raise ValueError(f"wing.second_order: {err}") from None
    return SecondOrderSpec(
        params, kinematics_from(cfg["kinematics"]), simulation_from(cfg["simulation"])
    )


def basis_from(cfg: dict, kin: Kinematics) -> BasisParams:
    """:class:`BasisParams` from ``wing.basis``; tension fractions become absolute levels."""
    b = dict(cfg)
    peak = peak_centrifugal(kin)
    levels = tuple(sorted({float(f) * peak for f in b.pop("tension_fractions")}))
    return BasisParams(**b, tension_levels=levels)


def model_params(cfg: dict, mesh: str | None = None) -> tuple[PlateParams, BasisParams, str]:
    """Plate, basis and load model of the reduced model from the ``wing`` config section (its
    keys ``plate``, ``mesh``, ``meshes``, ``stiffness``, ``stiffness_gradient``, ``basis``,
    ``kinematics`` and ``loads`` only): the arguments of :func:`.model.build_wing_model`."""
    basis = basis_from(cfg["basis"], kinematics_from(cfg["kinematics"]))
    return plate_from(cfg, mesh), basis, loads_from(cfg)


def simulation_from(cfg: dict) -> SimulationParams:
    """:class:`SimulationParams` from the ``wing.simulation`` config section."""
    keys = ("dt", "substeps", "t_end", "t0", "t1", "eps", "noise_start")
    return SimulationParams(**{k: cfg[k] for k in keys})


def encoder_from(cfg: dict) -> EncoderParams:
    """:class:`EncoderParams` from the ``wing.encoder`` config section."""
    e = cfg
    return EncoderParams(
        a=e["a"],
        b=e["b"],
        omega_sta=e["omega_sta"],
        c=e["c"],
        d=e["d"],
        N=e["N"],
        C_xi=None if e["C_xi"] == "auto" else float(e["C_xi"]),
    )


def setup_from_config(cfg: dict) -> WingSetup:
    """Build a :class:`WingSetup` from the ``wing`` section of the config."""
    kin = kinematics_from(cfg["kinematics"])
    s = cfg["simulation"]
    sim = simulation_from(s)
    enc = encoder_from(cfg["encoder"])
    if enc.N > sim.t0:
        raise ValueError("the encoder's filter length N must not exceed the perturbation time t0")
    Q = np.asarray(s["Q"], dtype=float)
    if s["Q_units"] not in ("rate", "per_step"):
        raise ValueError(
            f"wing.simulation.Q_units must be 'rate' or 'per_step', got {s['Q_units']!r}"
        )
    if s["Q_units"] == "per_step":
        Q = Q / sim.dt
    if int(s["chunks"]) > int(s["builds"]):
        raise ValueError(f"wing.simulation.chunks ({s['chunks']}) exceeds builds ({s['builds']})")
    if cfg["strain"] not in ("total", "bending"):
        raise ValueError(f"wing.strain must be 'total' or 'bending', got {cfg['strain']!r}")
    return WingSetup(
        plate=plate_from(cfg),
        basis=basis_from(cfg["basis"], kin),
        kinematics=kin,
        simulation=sim,
        encoder=enc,
        strain=cfg["strain"],
        Q=Q,
        builds=int(s["builds"]),
        chunks=int(s["chunks"]),
        noise=s["noise"],
        loads=loads_from(cfg),
        second_order=second_order_from(cfg),
    )


def chunk_range(builds: int, chunks: int, chunk: int) -> tuple[int, int]:
    """``(first_build, count)`` of chunk ``chunk`` when ``builds`` are split into ``chunks``."""
    if not 0 <= chunk < chunks:
        raise ValueError(f"chunk {chunk} is outside 0..{chunks - 1}")
    edges = np.linspace(0, builds, chunks + 1).round().astype(int)
    return int(edges[chunk]), int(edges[chunk + 1] - edges[chunk])
