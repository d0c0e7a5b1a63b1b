"""Empirical-Bayes Beta shrinkage of child strata toward their parent.

For one error rate (e+ or e-) each child stratum c has ``errors_c`` out of ``n_c``. A
Beta(mu * M, (1 - mu) * M) prior is fitted over the children by the method of moments:

- mu is the pooled rate sum(errors) / sum(n), the parent's rate when the children
  partition the parent;
- the between-children variance is tau^2 = s^2 - mu (1 - mu) mean(1 / n_c), the
  spread of the raw child rates less the binomial noise it would have anyway, floored
  at 0;
- the prior strength is M = mu (1 - mu) / tau^2 - 1 (floored at 0). tau^2 = 0 means
  the children look alike: M is infinite and every child gets mu.

Each child's shrunk estimate is its posterior mean (errors_c + mu M) / (n_c + M): a
child with few episodes moves toward mu more than one with many. Children with n = 0
get mu (and no raw estimate) and take no part in the fit; so does the fit with fewer
than two children with data (M is then infinite: the only child is the parent).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from cua_bench.calibration.rates import CalibrationError, JudgeRates


@dataclass(frozen=True)
class ShrunkRate:
    errors: float
    n: float
    raw: float | None  # None when n == 0
    shrunk: float


@dataclass(frozen=True)
class Shrinkage:
    prior_mean: float
    prior_strength: float  # M = a + b; math.inf when the children look alike
    children: dict[str, ShrunkRate]

    @property
    def prior(self) -> tuple[float, float]:
        """The fitted Beta(a, b) (infinite when the prior strength is)."""
        return (self.prior_mean * self.prior_strength, (1 - self.prior_mean) * self.prior_strength)


def shrink_rates(children: Mapping[str, tuple[float, float]]) -> Shrinkage:
    """Shrink ``{name: (errors, n)}`` toward their pooled rate; see the module doc."""
    if not children:
        raise CalibrationError("shrinkage needs at least one child stratum")
    for name, (k, n) in children.items():
        if not (0 <= k <= n) or not math.isfinite(n):
            raise CalibrationError(f"stratum {name!r}: need 0 <= errors <= n, got {k}, {n}")
    total_n = sum(n for _, n in children.values())
    if total_n == 0:
        raise CalibrationError("shrinkage: no child stratum has any examples")
    mu = sum(k for k, _ in children.values()) / total_n
    with_data = [(k, n) for k, n in children.values() if n > 0]
    strength = math.inf
    if len(with_data) >= 2 and 0 < mu < 1:
        p = np.array([k / n for k, n in with_data])
        noise = mu * (1 - mu) * float(np.mean([1 / n for _, n in with_data]))
        tau2 = float(np.var(p, ddof=1)) - noise
        if tau2 > 0:
            strength = max(mu * (1 - mu) / tau2 - 1, 0.0)
    out = {}
    for name, (k, n) in children.items():
        raw = k / n if n > 0 else None
        if math.isinf(strength):
            shrunk = mu
        else:
            shrunk = (k + mu * strength) / (n + strength) if n + strength > 0 else mu
        out[name] = ShrunkRate(float(k), float(n), raw, float(shrunk))
    return Shrinkage(float(mu), strength, out)


@dataclass(frozen=True)
class ShrunkJudgeRates:
    """Raw and shrunk e+, e- and D of one child stratum."""

    e_plus: ShrunkRate
    e_minus: ShrunkRate

    @property
    def d_raw(self) -> float | None:
        if self.e_plus.raw is None or self.e_minus.raw is None:
            return None
        return 1 - self.e_plus.raw - self.e_minus.raw

    @property
    def d_shrunk(self) -> float:
        return 1 - self.e_plus.shrunk - self.e_minus.shrunk


def shrink_judge_rates(children: Mapping[str, JudgeRates]) -> dict[str, ShrunkJudgeRates]:
    """Shrink e+ and e- of each child stratum (separately) toward the pooled parent."""
    plus = shrink_rates({s: (r.n10, r.n10 + r.n11) for s, r in children.items()})
    minus = shrink_rates({s: (r.n01, r.n01 + r.n00) for s, r in children.items()})
    return {s: ShrunkJudgeRates(plus.children[s], minus.children[s]) for s in children}
