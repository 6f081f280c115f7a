"""The settings of the rotation-classification trials (:mod:`.rotation_trials`), validated
from the config without importing the wing model, so that the workflow refuses bad input
when it reads the config."""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["RotationTrials"]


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
