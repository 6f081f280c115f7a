"""The settings of the checks against the literature, validated from the config without
importing the wing model, so that the workflow refuses bad input when it reads the config:
the rotation-classification trials (:mod:`.rotation_trials`) and the tests of Weber et al.'s
claims (:mod:`.weber`); the veins' are in :mod:`.vein_network`."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["RotationTrials", "WeberProtocol"]


@dataclass(frozen=True)
class RotationTrials:
    """The trials' settings (``literature.mohren2018`` in the config).

    Attributes
    ----------
    rotation : float
        Body rotation added in class 1 (rad/s).
    disturbance : tuple of float
        Expected standard deviation of the disturbance on (phidot, omega) (rad/s).
    band : tuple of float
        Frequency band of the disturbance's sines (Hz).
    frequencies : int
        Sines per disturbance.
    trials : int
        Trials per class.
    settle, window, sample_dt : float
        Discarded time after t0, recorded window and sample interval (s).
    """

    rotation: float = 10.0
    disturbance: tuple[float, float] = (0.312, 0.1)
    band: tuple[float, float] = (1.0, 10.0)
    frequencies: int = 15
    trials: int = 20
    settle: float = 0.04
    window: float = 0.2
    sample_dt: float = 1e-3

    @classmethod
    def from_config(cls, cfg: dict, dt: float, filter_length: float) -> RotationTrials:
        """Validated settings from ``literature.mohren2018`` (keys as in the config)."""
        key = "literature.mohren2018"
        out = cls(
            rotation=float(cfg["rotation"]),
            disturbance=tuple(map(float, cfg["disturbance"])),
            band=tuple(map(float, cfg["disturbance_band"])),
            frequencies=int(cfg["disturbance_frequencies"]),
            trials=int(cfg["trials"]),
            settle=float(cfg["settle"]),
            window=float(cfg["window"]),
            sample_dt=float(cfg["sample_dt"]),
        )
        if len(out.disturbance) != 2 or min(out.disturbance) < 0:
            raise ValueError(f"{key}.disturbance must be two values >= 0 (rad/s)")
        lo, hi = out.band if len(out.band) == 2 else (0.0, -1.0)
        if not 0 < lo <= hi:
            raise ValueError(
                f"{key}.disturbance_band must be [low, high] with 0 < low <= high (Hz)"
            )
        if out.frequencies < 1 or out.trials < 2:
            raise ValueError(f"{key}: disturbance_frequencies >= 1 and trials >= 2 needed")
        for name in ("settle", "window", "sample_dt"):
            steps = getattr(out, name) / dt
            if abs(steps - round(steps)) > 1e-9 * max(steps, 1) or round(steps) < 1:
                raise ValueError(
                    f"{key}.{name}: {getattr(out, name)} s is not a positive multiple of "
                    f"wing.simulation.dt = {dt} s"
                )
        if out.settle < filter_length:
            raise ValueError(
                f"{key}.settle: {out.settle} s is shorter than the encoder's filter "
                f"(wing.encoder.N = {filter_length} s)"
            )
        return out


@dataclass(frozen=True)
class WeberProtocol:
    """The settings of the tests of Weber et al.'s claims (``literature.weber``).

    Attributes
    ----------
    r : tuple of int
        Sensor counts of the placement-sensitivity and accuracy claims.
    spike_r : int
        Where the optimal spiking sensors sit is read from the layouts r = 1..spike_r.
    horizon : float
        Estimation window after t0 (s).
    realisations : int
        Held-out estimation realisations per stiffness profile.
    sigma_y : float
        Gaussian measurement noise on every P_fire sample (-).
    random_layouts : int
        Random layouts per r.
    bootstrap : int
        Resamples (of realisations or folds) behind the standard errors of ratios.
    """

    r: tuple[int, ...] = (1, 3, 5, 10)
    spike_r: int = 5
    horizon: float = 0.08
    realisations: int = 32
    sigma_y: float = 0.001
    random_layouts: int = 20
    bootstrap: int = 2000

    @classmethod
    def from_config(cls, cfg: dict, dt: float) -> WeberProtocol:
        """Validated settings from ``literature.weber`` (keys as in the config; a missing
        ``bootstrap`` takes its default: the per-profile jobs do not read it)."""
        key = "literature.weber"
        out = cls(
            r=tuple(int(r) for r in cfg["r"]),
            spike_r=int(cfg["spike_r"]),
            horizon=float(cfg["horizon"]),
            realisations=int(cfg["realisations"]),
            sigma_y=float(cfg["sigma_y"]),
            random_layouts=int(cfg["random_layouts"]),
            bootstrap=int(cfg.get("bootstrap", cls.bootstrap)),
        )
        if not out.r or min(out.r) < 1 or len(set(out.r)) != len(out.r):
            raise ValueError(f"{key}.r must be distinct sensor counts >= 1, got {cfg['r']}")
        for name, low in (("spike_r", 1), ("realisations", 2), ("random_layouts", 1)):
            if getattr(out, name) < low:
                raise ValueError(f"{key}.{name} must be >= {low}, got {getattr(out, name)}")
        if out.bootstrap < 100:
            raise ValueError(f"{key}.bootstrap must be >= 100, got {out.bootstrap}")
        if not out.sigma_y > 0:
            raise ValueError(f"{key}.sigma_y must be > 0, got {out.sigma_y}")
        steps = out.horizon / dt
        if not out.horizon > 0 or abs(steps - round(steps)) > 1e-9 * max(steps, 1):
            raise ValueError(
                f"{key}.horizon: {out.horizon} s is not a positive multiple of "
                f"wing.simulation.dt = {dt} s"
            )
        return out
