"""Weber et al.'s claims judged on the held-out data of :mod:`.weber` (``weber.json``).

Each claim gets one statistic, its value with a standard error, the threshold it is judged
against, and a verdict: ``holds`` when the statistic lies on the claim's side of the
threshold by more than two standard errors, ``does not hold`` otherwise; ``note`` says
whether the opposite is shown at two standard errors (``contradicted``) or neither is
(``not resolved at 2 SE``). Standard errors of ratios and of the pooled statistics come from
a bootstrap over the realisations (estimation) or the folds (classification), with the same
resampled indices for every layout and both profiles (the data are paired).

Claims (``uniform`` and ``graded`` are the stiffness profiles of ``wing.stiffness``):

- ``placement_sensitivity_estimation`` and ``_classification`` (Weber et al. 2023): the
  ratio of the median random layout's held-out error to the optimal layout's (estimation:
  MSE of (phidot, omega) summed, optimal = the A design; classification: the error rate,
  optimal = SSPOC) is lower on the graded wing. Statistic: the mean over r of
  ``log(ratio_graded / ratio_uniform)``, threshold 0 (below).
- ``accuracy`` (2023): the graded wing classifies the rotation better. Statistic: the mean
  over r of SSPOC's accuracy, graded minus uniform, threshold 0 (above).
- ``optimal_at_base_or_tip`` (2021, spiking sensors): the spiking output's A-optimal
  sensors for r = 1..spike_r lie in the root or the tip third of the span more often than
  uniform placement would put them (2/3). SE: the binomial one under uniform placement.
- ``single_sensor_above_chance`` (2021): SSPOC's best single sensor beats chance (0.5).
- ``five_sensors_near_peak`` (2021): five sensors reach 90 % of the largest above-chance
  accuracy of the r studied: ``(acc_5 - 0.5) / (max_r acc_r - 0.5)`` above 0.9.

The 2021 claims are read on the uniform wing (theirs was uniform); the graded one's value is
in ``details``.
"""

from __future__ import annotations

import numpy as np

__all__ = ["CLAIMS", "weber_report"]

#: The claims, their sources and what each says.
CLAIMS = {
    "placement_sensitivity_estimation": (
        "Weber et al. 2023",
        "graded stiffness lowers the sensitivity of the estimation error to placement",
    ),
    "placement_sensitivity_classification": (
        "Weber et al. 2023",
        "graded stiffness lowers the sensitivity of the classification error to placement",
    ),
    "accuracy": ("Weber et al. 2023", "graded stiffness raises the rotation-detection accuracy"),
    "optimal_at_base_or_tip": (
        "Weber et al. 2021",
        "optimal spiking sensors concentrate at the base or the tip",
    ),
    "single_sensor_above_chance": ("Weber et al. 2021", "one sensor is well above chance"),
    "five_sensors_near_peak": ("Weber et al. 2021", "about 5 sensors come near peak accuracy"),
}
_PROFILES = ("uniform", "graded")
#: Share of the peak above-chance accuracy that counts as "near the peak".
NEAR_PEAK = 0.9


def _verdict(value: float, se: float, threshold: float, above: bool) -> dict:
    side = (value - threshold) if above else (threshold - value)
    if not np.isfinite(value) or not np.isfinite(se):
        return {"holds": "does not hold", "note": "not defined (an optimal error is zero)"}
    holds = side > 2 * se
    note = "shown at 2 SE" if holds else ("contradicted" if -side > 2 * se else "")
    return {"holds": "holds" if holds else "does not hold", "note": note or "not resolved at 2 SE"}


def _claim(name: str, statistic: str, value, se, threshold, above, details) -> dict:
    source, text = CLAIMS[name]
    return {
        "source": source,
        "claim": text,
        "statistic": statistic,
        "value": float(value),
        "se": float(se),
        "threshold": float(threshold),
        "direction": "above" if above else "below",
        **_verdict(float(value), float(se), threshold, above),
        "details": details,
    }


def _ratios(design: np.ndarray, random: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """Median random error over the design's, per resample: errors per unit (design (U,),
    random (n, U)) averaged over the resampled units idx (B, U)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.median(random[:, idx].mean(axis=-1), axis=0) / design[idx].mean(axis=-1)


def _sensitivity(profiles: dict, judge: str, rng: np.random.Generator, B: int) -> dict:
    """Median-random-over-optimal error ratios per r and profile, and the claim."""
    rs = [r for r in profiles["uniform"][judge] if r.isdigit()]
    errors = {}
    for name in _PROFILES:
        p = profiles[name][judge]
        if judge == "estimation":  # (R,) summed squared errors; (n, R)
            errors[name] = {
                r: (
                    np.sum(p[r]["design"]["sq_error"], axis=-1),
                    np.sum(p[r]["random"]["sq_error"], axis=-1),
                )
                for r in rs
            }
        else:  # error rates per fold
            errors[name] = {
                r: (1 - np.asarray(p[r]["sspoc"]), 1 - np.asarray(p[r]["random"])) for r in rs
            }
    units = errors["uniform"][rs[0]][0].size
    full = np.arange(units)[None]
    idx = rng.integers(0, units, (B, units))
    per_r, logs, logs_boot = {}, [], []
    for r in rs:
        entry, boots = {}, {}
        for name in _PROFILES:
            d, rand = errors[name][r]
            point, boots[name] = _ratios(d, rand, full)[0], _ratios(d, rand, idx)
            entry[name] = {"ratio": float(point), "se": float(np.nanstd(boots[name], ddof=1))}
        lr = np.log(entry["graded"]["ratio"] / entry["uniform"]["ratio"])
        lb = np.log(boots["graded"] / boots["uniform"])
        entry["log_graded_over_uniform"] = {"value": float(lr), "se": float(np.nanstd(lb, ddof=1))}
        per_r[r] = entry
        logs.append(lr)
        logs_boot.append(lb)
    value, boot = float(np.mean(logs)), np.mean(logs_boot, axis=0)
    se = float(np.std(boot, ddof=1)) if np.all(np.isfinite(boot)) else float("nan")
    unit = "realisations" if judge == "estimation" else "folds"
    return _claim(
        f"placement_sensitivity_{judge}",
        f"mean over r of log(ratio graded / ratio uniform); ratio = median random layout's "
        f"held-out error / optimal layout's; SE: bootstrap over {unit}",
        value,
        se,
        0.0,
        False,
        {"per_r": per_r, "units": int(units)},
    )


def _accuracy(profiles: dict) -> dict:
    """SSPOC's accuracy, graded minus uniform, paired over folds."""
    cu, cg = profiles["uniform"]["classification"], profiles["graded"]["classification"]
    rs = [r for r in cu if r.isdigit()]
    diff = np.array([np.subtract(cg[r]["sspoc"], cu[r]["sspoc"]) for r in rs])  # (r, fold)
    per_fold = diff.mean(axis=0)

    def summary(c, key):
        return {r: float(np.mean(c[r][key])) for r in rs}

    details = {
        name: {
            "sspoc": summary(c, "sspoc"),
            "random_mean": {r: float(np.mean(c[r]["random"])) for r in rs},
            "A_design": summary(c, "design"),
            "all_candidates": float(np.mean(c["all"])),
        }
        for name, c in (("uniform", cu), ("graded", cg))
    }
    return _claim(
        "accuracy",
        "mean over r of SSPOC's held-out accuracy, graded minus uniform; SE over folds (paired)",
        per_fold.mean(),
        per_fold.std(ddof=1) / np.sqrt(per_fold.size),
        0.0,
        True,
        details,
    )


def _where(profile: dict) -> dict:
    """Shares of the spiking A designs' sensors in the root and the tip third."""
    span = profile["span_m"]
    s = np.concatenate([-np.asarray(p)[:, 0] / span for p in profile["spike_designs"].values()])
    return {
        "sensors": int(s.size),
        "root_third": float(np.mean(s < 1 / 3)),
        "tip_third": float(np.mean(s > 2 / 3)),
        "base_or_tip": float(np.mean((s < 1 / 3) | (s > 2 / 3))),
        "positions": profile["spike_designs"],
    }


def _base_or_tip(profiles: dict) -> dict:
    where = {name: _where(profiles[name]) for name in _PROFILES}
    n, chance = where["uniform"]["sensors"], 2 / 3
    return _claim(
        "optimal_at_base_or_tip",
        "share of the spiking A-optimal sensors (r = 1..spike_r pooled) in the root or tip "
        "third of the span; SE: binomial under uniform placement",
        where["uniform"]["base_or_tip"],
        np.sqrt(chance * (1 - chance) / n),
        chance,
        True,
        where,
    )


def _single(profiles: dict) -> dict | None:
    c = profiles["uniform"]["classification"]
    if "1" not in c:
        return None
    acc = np.asarray(c["1"]["sspoc"])
    return _claim(
        "single_sensor_above_chance",
        "SSPOC's held-out accuracy with one sensor; SE over folds",
        acc.mean(),
        acc.std(ddof=1) / np.sqrt(acc.size),
        0.5,
        True,
        {"graded": float(np.mean(profiles["graded"]["classification"]["1"]["sspoc"]))},
    )


def _near_peak(profiles: dict, rng: np.random.Generator, B: int) -> dict | None:
    c = profiles["uniform"]["classification"]
    rs = [r for r in c if r.isdigit()]
    if "5" not in rs:
        return None
    acc = np.array([c[r]["sspoc"] for r in rs])  # (r, fold)
    k = rs.index("5")

    def share(a):
        with np.errstate(divide="ignore", invalid="ignore"):
            return (a[k] - 0.5) / (a.max(axis=0) - 0.5)

    folds = acc.shape[1]
    idx = rng.integers(0, folds, (B, folds))
    boot = share(acc[:, idx].mean(axis=-1))
    return _claim(
        "five_sensors_near_peak",
        "SSPOC: (accuracy at r = 5 - 0.5) / (largest accuracy over r - 0.5); SE: bootstrap "
        "over folds",
        share(acc.mean(axis=1)),
        np.nanstd(boot, ddof=1),
        NEAR_PEAK,
        True,
        {"accuracy": {r: float(a) for r, a in zip(rs, acc.mean(axis=1), strict=True)}},
    )


def weber_report(profiles: dict, *, bootstrap: int, seed) -> dict:
    """The claims (module docstring) from :func:`.weber.profile_study` of each profile.

    Parameters
    ----------
    profiles : dict
        ``{"uniform": ..., "graded": ...}``.
    bootstrap : int
        Resamples behind the ratios' standard errors.
    seed : SeedSequence or int
        The resampling.
    """
    missing = set(_PROFILES) - profiles.keys()
    if missing:
        raise ValueError(f"weber_report needs the profiles {_PROFILES}; missing {sorted(missing)}")
    rng = np.random.default_rng(seed)
    claims = [
        _sensitivity(profiles, "estimation", rng, bootstrap),
        _sensitivity(profiles, "classification", rng, bootstrap),
        _accuracy(profiles),
        _base_or_tip(profiles),
        _single(profiles),
        _near_peak(profiles, rng, bootstrap),
    ]
    settings = {k: profiles["uniform"][k] for k in ("delta", "sigma_y", "horizon_s", "span_m")} | {
        "bootstrap": int(bootstrap)
    }
    summary = {
        name: {
            "stiffness_orders": p["stiffness_orders"],
            "C_xi": p["C_xi"],
            "snr_A_design": p["snr_design"],
        }
        for name, p in profiles.items()
    }
    return {
        "claims": {name: c for name, c in zip(CLAIMS, claims, strict=True) if c is not None},
        "profiles": summary,
        "settings": settings,
    }
