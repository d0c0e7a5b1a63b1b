"""A judge's error rates from confusion counts, with honest 95% intervals.

Counts follow DESIGN.md section 3: ``n11`` true 1 judged 1, ``n10`` true 1 judged 0,
``n01`` true 0 judged 1, ``n00`` true 0 judged 0. Then

    e+ = n10 / (n10 + n11)      false-negative rate
    e- = n01 / (n01 + n00)      false-positive rate
    D  = 1 - e+ - e-            separability

Each rate gets a Wilson score interval and an equal-tailed Beta posterior interval
(prior Beta(a, b); e+ ~ Beta(a + n10, b + n11)). D's interval comes from seeded posterior
draws of 1 - e+ - e- (never by adding interval ends). Counts may be non-integer (a
fraction times ``n``); the formulas are the same.
"""

from __future__ import annotations

import functools
import math
import numbers
from dataclasses import dataclass

import numpy as np
from scipy import special, stats

from cua_bench.errors import CuaBenchError

DEFAULT_LEVEL = 0.95
DEFAULT_DRAWS = 20_000


class CalibrationError(CuaBenchError):
    """Calibration input that cannot give a meaningful estimate (names the stratum)."""


def _where(stratum: str | None) -> str:
    return f"stratum {stratum!r}: " if stratum else ""


@functools.lru_cache(maxsize=16)
def _z(level: float) -> float:
    return float(stats.norm.ppf(0.5 + level / 2))


def wilson_interval(k, n, level: float = DEFAULT_LEVEL):
    """Wilson score interval for k successes in n trials; arrays broadcast."""
    k = np.asarray(k, dtype=float)
    n = np.asarray(n, dtype=float)
    z = _z(level)
    p = k / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z / denom * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return np.clip(centre - half, 0.0, 1.0), np.clip(centre + half, 0.0, 1.0)


def beta_interval(k, n, prior: tuple[float, float] = (1.0, 1.0), level: float = DEFAULT_LEVEL):
    """Equal-tailed interval of the posterior Beta(a + k, b + n - k); arrays broadcast."""
    a, b = prior
    k = np.asarray(k, dtype=float)
    n = np.asarray(n, dtype=float)
    tail = (1 - level) / 2
    # betaincinv is beta.ppf without scipy.stats' argument handling (10x less overhead)
    return special.betaincinv(a + k, b + n - k, tail), special.betaincinv(
        a + k, b + n - k, 1 - tail
    )


@dataclass(frozen=True)
class Interval:
    lower: float
    upper: float

    def contains(self, x: float) -> bool:
        return self.lower <= x <= self.upper


@dataclass(frozen=True)
class RateEstimate:
    """One error rate: ``errors`` out of ``n`` (the class's examples)."""

    estimate: float
    errors: float
    n: float
    wilson: Interval | None
    posterior: Interval | None


@dataclass(frozen=True)
class JudgeRates:
    """Everything a calibration report says about one stratum.

    ``wilson``/``posterior`` intervals are ``None`` when the counts are fractions with no
    ``n`` (point estimates only). Metrics undefined for the data (precision with no
    judged positive, say) are ``None``.
    """

    stratum: str | None
    n11: float
    n10: float
    n01: float
    n00: float
    e_plus: RateEstimate
    e_minus: RateEstimate
    d: float
    d_interval: Interval | None
    inv_d2: float
    inv_d2_interval: Interval | None
    accuracy: float
    precision: float | None
    recall: float
    npv: float | None
    tnr: float
    f1: float | None
    kappa: float | None
    prior: tuple[float, float]
    level: float
    seed: int
    assumption: str | None = None

    @property
    def total(self) -> float:
        return self.n11 + self.n10 + self.n01 + self.n00

    @property
    def normalized_confusion(self) -> tuple[float, float, float, float]:
        """(TP, FN, FP, TN) as fractions of all episodes: the paper's Table 1 order."""
        t = self.total
        return (self.n11 / t, self.n10 / t, self.n01 / t, self.n00 / t)

    @property
    def has_intervals(self) -> bool:
        return self.d_interval is not None

    def usable(self, min_separability: float = 0.15) -> str | None:
        """``None`` when usable for correction, else the reason it is not.

        The test is D's lower bound; with no interval (fractions without ``n``) it falls
        back to the point estimate and says so in the reason.
        """
        if self.d_interval is None:
            if self.d < min_separability:
                return (
                    f"{_where(self.stratum)}D = {self.d:.3f} (point estimate, no interval) is "
                    f"below the minimum separability {min_separability}"
                )
            return None
        if self.d_interval.lower < min_separability:
            return (
                f"{_where(self.stratum)}D's {self.level:.0%} lower bound "
                f"{self.d_interval.lower:.3f} (D = {self.d:.3f}) is below the minimum "
                f"separability {min_separability}"
            )
        return None


def _ratio(num: float, den: float) -> float | None:
    return num / den if den > 0 else None


def _rate(errors: float, n: float, prior, level, with_intervals: bool) -> RateEstimate:
    if not with_intervals:
        return RateEstimate(errors / n, errors, n, None, None)
    wl, wu = wilson_interval(errors, n, level)
    bl, bu = beta_interval(errors, n, prior, level)
    return RateEstimate(
        errors / n, errors, n, Interval(float(wl), float(wu)), Interval(float(bl), float(bu))
    )


def judge_rates(
    n11: float,
    n10: float,
    n01: float,
    n00: float,
    *,
    stratum: str | None = None,
    prior: tuple[float, float] = (1.0, 1.0),
    level: float = DEFAULT_LEVEL,
    seed: int = 0,
    draws: int = DEFAULT_DRAWS,
    with_intervals: bool = True,
    assumption: str | None = None,
) -> JudgeRates:
    """Rates, intervals and agreement metrics from confusion counts.

    Raises :class:`CalibrationError` for a negative or non-finite count or a class with
    no examples. ``with_intervals=False`` is for fractions with no ``n``.
    """
    counts = {"n11": n11, "n10": n10, "n01": n01, "n00": n00}
    for name, value in counts.items():
        if not isinstance(value, numbers.Real) or isinstance(value, bool):
            raise CalibrationError(f"{_where(stratum)}count {name} is not a number: {value!r}")
        if not math.isfinite(value) or value < 0:
            raise CalibrationError(f"{_where(stratum)}count {name} must be >= 0, got {value}")
    n11, n10, n01, n00 = (float(v) for v in counts.values())
    a, b = prior
    if not (a > 0 and b > 0):
        raise CalibrationError(f"{_where(stratum)}Beta prior must be positive, got {prior}")
    pos, neg = n11 + n10, n01 + n00
    if pos == 0:
        raise CalibrationError(f"{_where(stratum)}no true-positive-class examples (n11 + n10 = 0)")
    if neg == 0:
        raise CalibrationError(f"{_where(stratum)}no true-negative-class examples (n01 + n00 = 0)")

    ep = _rate(n10, pos, prior, level, with_intervals)
    em = _rate(n01, neg, prior, level, with_intervals)
    d = 1.0 - ep.estimate - em.estimate
    d_iv = inv_iv = None
    if with_intervals:
        rng = np.random.default_rng(seed)
        dd = 1.0 - rng.beta(a + n10, b + n11, draws) - rng.beta(a + n01, b + n00, draws)
        tail = (1 - level) / 2
        lo, hi = np.quantile(dd, [tail, 1 - tail])
        d_iv = Interval(float(lo), float(hi))
        # 1/D^2 is decreasing on D > 0, so its quantiles are D's, mapped.
        inv_iv = Interval(1 / hi**2 if hi > 0 else math.inf, 1 / lo**2 if lo > 0 else math.inf)

    total = pos + neg
    precision = _ratio(n11, n11 + n01)
    recall = n11 / pos
    f1 = _ratio(2 * n11, 2 * n11 + n10 + n01)
    p_obs = (n11 + n00) / total
    p_exp = (pos * (n11 + n01) + neg * (n10 + n00)) / total**2
    kappa = (p_obs - p_exp) / (1 - p_exp) if p_exp < 1 else None
    return JudgeRates(
        stratum=stratum,
        n11=n11,
        n10=n10,
        n01=n01,
        n00=n00,
        e_plus=ep,
        e_minus=em,
        d=d,
        d_interval=d_iv,
        inv_d2=1 / d**2 if d > 0 else math.inf,
        inv_d2_interval=inv_iv,
        accuracy=p_obs,
        precision=precision,
        recall=recall,
        npv=_ratio(n00, n00 + n10),
        tnr=n00 / neg,
        f1=f1,
        kappa=kappa,
        prior=(float(a), float(b)),
        level=level,
        seed=seed,
        assumption=assumption,
    )
