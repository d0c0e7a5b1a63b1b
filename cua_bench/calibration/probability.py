"""Soft verdicts: how good is a judge's probability of "yes" (DESIGN.md section 3)?

Per episode the judge gives p = P(yes) in [0, 1]; the truth is y in {0, 1}.

- Brier score: mean (p - y)^2. 0 is perfect; always answering 0.5 scores 0.25.
- Reliability: cut [0, 1] into ``bins`` equal-width bins [k/B, (k+1)/B) (p = 1 goes in
  the last bin). Per bin the mean predicted p against the fraction of true positives;
  a calibrated judge lies on the diagonal.
- ECE (expected calibration error): sum over bins of count/N * |frac_pos - mean_p|.
  Even a calibrated judge shows a small ECE from sampling noise, of order
  sqrt(p(1-p)/count) per bin.
- Soft correction: with m0 = E[p | y=0] and m1 = E[p | y=1], r^ = (p - m0)/(m1 - m0) is
  unbiased (E[r^ | y] = y) whether or not p is calibrated. It only needs the gap
  m1 - m0 to be safely above 0, so the gap gets an interval: a normal interval with
  se = sqrt(var0/n0 + var1/n1) for independent episodes, or, with several episodes per
  task, a seeded bootstrap over tasks (episodes of one task share its difficulty, so
  they are not independent). Intervals for m0 and m1 come from the same method.

The bootstrap works on per-task sums (sum of p and count, per class), so a replicate
is a weighted sum of task rows: the weights (how often each task was drawn) are
counted with ``np.bincount`` and applied with one matrix product, never touching
episodes. A replicate with no example of a class gives no gap and is left out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import stats

from cua_bench.calibration.rates import DEFAULT_LEVEL, CalibrationError, Interval

DEFAULT_BINS = 10
DEFAULT_BOOT = 2000
NORMAL = "normal"
TASK_BOOTSTRAP = "task-bootstrap"
# Bootstrap replicates whose weights go through one matrix product.
_BLOCK = 32


def _where(stratum: str | None) -> str:
    return f"stratum {stratum!r}: " if stratum else ""


def _num(x: float) -> float | None:
    """A JSON-safe float: NaN and infinities become None."""
    x = float(x)
    return x if math.isfinite(x) else None


def _interval_json(iv: Interval) -> dict:
    return {"lower": _num(iv.lower), "upper": _num(iv.upper)}


def _check(p, y, stratum: str | None) -> tuple[np.ndarray, np.ndarray]:
    """Validated 1-d float arrays (p in [0, 1], y in {0, 1}); raises CalibrationError."""
    where = _where(stratum)
    try:
        p = np.asarray(p, dtype=float)
        y = np.asarray(y, dtype=float)
    except (TypeError, ValueError) as err:
        raise CalibrationError(f"{where}p and y must be numeric arrays: {err}") from None
    if p.ndim != 1 or y.ndim != 1:
        raise CalibrationError(f"{where}p and y must be 1-d, got shapes {p.shape} and {y.shape}")
    if p.shape != y.shape:
        raise CalibrationError(f"{where}p has {p.size} episodes but y has {y.size}")
    if p.size == 0:
        raise CalibrationError(f"{where}no episodes")
    if not np.isfinite(p).all():
        raise CalibrationError(f"{where}p has {int((~np.isfinite(p)).sum())} NaN/inf values")
    if p.min() < 0 or p.max() > 1:
        raise CalibrationError(
            f"{where}p must lie in [0, 1], got values in [{p.min():g}, {p.max():g}]"
        )
    bad = (y != 0) & (y != 1)  # NaN is caught here too
    if bad.any():
        raise CalibrationError(f"{where}y must be 0 or 1; {int(bad.sum())} values are not")
    return p, y


def _check_level(level: float, stratum: str | None) -> None:
    if not (0 < level < 1):
        raise CalibrationError(f"{_where(stratum)}level must be in (0, 1), got {level}")


# --- Brier, reliability, ECE -----------------------------------------------------------


def brier_score(p, y, *, stratum: str | None = None) -> float:
    """Mean squared difference between P(yes) and the 0/1 truth."""
    p, y = _check(p, y, stratum)
    return float(np.mean((p - y) ** 2))


@dataclass(frozen=True, eq=False)
class ReliabilityBins:
    """Per-bin calibration, arrays of length ``bins``.

    Bin k is [lower[k], upper[k]), the last one closed. ``mean_p`` and ``frac_pos`` are
    NaN for empty bins (``to_json`` writes None).
    """

    lower: np.ndarray
    upper: np.ndarray
    count: np.ndarray  # int
    mean_p: np.ndarray
    frac_pos: np.ndarray

    @property
    def bins(self) -> int:
        return int(self.count.size)

    @property
    def n(self) -> int:
        return int(self.count.sum())

    def ece(self) -> float:
        """sum_k count_k / N * |frac_pos_k - mean_p_k| over the non-empty bins."""
        full = self.count > 0
        gap = np.abs(self.frac_pos[full] - self.mean_p[full])
        return float(np.sum(self.count[full] * gap) / self.n)

    def to_json(self) -> dict:
        return {
            "n": self.n,
            "bins": [
                {
                    "lower": float(lo),
                    "upper": float(hi),
                    "count": int(c),
                    "mean_p": _num(m),
                    "frac_pos": _num(f),
                }
                for lo, hi, c, m, f in zip(
                    self.lower, self.upper, self.count, self.mean_p, self.frac_pos, strict=True
                )
            ],
        }


def _bin_index(p: np.ndarray, edges: np.ndarray) -> np.ndarray:
    bins = edges.size - 1
    idx = np.minimum((p * bins).astype(np.int64), bins - 1)
    # p * bins can round across an edge (1/49 * 49 < 1): nudge to agree with the edges.
    idx -= p < edges[idx]
    idx += (p >= edges[idx + 1]) & (idx < bins - 1)
    return idx


def reliability_bins(
    p, y, bins: int = DEFAULT_BINS, *, stratum: str | None = None
) -> ReliabilityBins:
    """Equal-width reliability bins on [0, 1]; p == 1 falls in the last bin."""
    p, y = _check(p, y, stratum)
    return _reliability(p, y, bins, stratum)


def _reliability(p: np.ndarray, y: np.ndarray, bins: int, stratum: str | None):
    if isinstance(bins, bool) or not isinstance(bins, (int, np.integer)) or bins < 1:
        raise CalibrationError(f"{_where(stratum)}bins must be a positive integer, got {bins!r}")
    edges = np.arange(bins + 1) / bins  # k / B exactly rounded, unlike linspace
    idx = _bin_index(p, edges)
    count = np.bincount(idx, minlength=bins)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean_p = np.bincount(idx, weights=p, minlength=bins) / count
        frac_pos = np.bincount(idx, weights=y, minlength=bins) / count
    return ReliabilityBins(edges[:-1], edges[1:], count, mean_p, frac_pos)


def ece(p, y, bins: int = DEFAULT_BINS, *, stratum: str | None = None) -> float:
    """Expected calibration error over ``bins`` equal-width bins."""
    return reliability_bins(p, y, bins, stratum=stratum).ece()


# --- soft means m0, m1 and the gap ---------------------------------------------------


@dataclass(frozen=True)
class SoftMeans:
    """m_k = E[p | y = k] and the gap m1 - m0 that soft correction divides by.

    ``method`` is ``"normal"`` (independent episodes) or ``"task-bootstrap"``; the
    bootstrap fields (``n_boot``, ``n_valid``, ``n_tasks``, ``seed``) are None for the
    normal interval. ``se`` is the gap's standard error (the replicates' standard
    deviation for the bootstrap).
    """

    stratum: str | None
    m0: float
    m1: float
    n0: int
    n1: int
    gap: float
    m0_interval: Interval
    m1_interval: Interval
    gap_interval: Interval
    se: float
    method: str
    level: float
    n_boot: int | None = None
    n_valid: int | None = None
    n_tasks: int | None = None
    seed: int | None = None

    def usable(self, min_gap: float = 0.0) -> str | None:
        """None when the gap's lower bound is above ``min_gap``, else the reason."""
        if self.gap_interval.lower > min_gap:
            return None
        return (
            f"{_where(self.stratum)}the gap m1 - m0 = {self.gap:.3f} (m0 = {self.m0:.3f}, "
            f"m1 = {self.m1:.3f}) has {self.level:.0%} lower bound "
            f"{self.gap_interval.lower:.3f} ({self.method}), not above {min_gap:g}: "
            "the judge's probability does not safely separate successes from failures"
        )

    def to_json(self) -> dict:
        return {
            "stratum": self.stratum,
            "m0": _num(self.m0),
            "m1": _num(self.m1),
            "n0": self.n0,
            "n1": self.n1,
            "gap": _num(self.gap),
            "m0_interval": _interval_json(self.m0_interval),
            "m1_interval": _interval_json(self.m1_interval),
            "gap_interval": _interval_json(self.gap_interval),
            "se": _num(self.se),
            "method": self.method,
            "level": float(self.level),
            "n_boot": self.n_boot,
            "n_valid": self.n_valid,
            "n_tasks": self.n_tasks,
            "seed": self.seed,
            "reason": self.usable(),
        }


def soft_means(
    p,
    y,
    *,
    level: float = DEFAULT_LEVEL,
    seed: int = 0,
    n_boot: int = DEFAULT_BOOT,
    task_ids=None,
    stratum: str | None = None,
) -> SoftMeans:
    """m0, m1 and the gap with intervals; a task bootstrap when ``task_ids`` is given.

    Raises :class:`CalibrationError` for bad p or y, or a class with fewer than 2
    examples (no variance, so no interval).
    """
    p, y = _check(p, y, stratum)
    return _soft_means(p, y, level, seed, n_boot, task_ids, stratum)


def _soft_means(p, y, level, seed, n_boot, task_ids, stratum) -> SoftMeans:
    _check_level(level, stratum)
    pos = y == 1
    n1 = int(pos.sum())
    n0 = int(p.size - n1)
    for k, n in ((0, n0), (1, n1)):
        if n < 2:
            raise CalibrationError(
                f"{_where(stratum)}{n} episodes with y = {k}; at least 2 per class are needed"
            )
    p0, p1 = p[~pos], p[pos]
    m0, m1 = float(p0.mean()), float(p1.mean())
    if task_ids is not None:
        return _bootstrap(p, pos, m0, m1, n0, n1, task_ids, level, seed, n_boot, stratum)
    z = float(stats.norm.ppf(0.5 + level / 2))
    se0 = math.sqrt(p0.var(ddof=1) / n0)
    se1 = math.sqrt(p1.var(ddof=1) / n1)
    se = math.hypot(se0, se1)
    gap = m1 - m0
    return SoftMeans(
        stratum=stratum,
        m0=m0,
        m1=m1,
        n0=n0,
        n1=n1,
        gap=gap,
        m0_interval=Interval(m0 - z * se0, m0 + z * se0),
        m1_interval=Interval(m1 - z * se1, m1 + z * se1),
        gap_interval=Interval(gap - z * se, gap + z * se),
        se=se,
        method=NORMAL,
        level=level,
    )


def _task_index(task_ids, size: int, stratum: str | None) -> np.ndarray:
    ids = np.asarray(task_ids)
    if ids.shape != (size,):
        raise CalibrationError(
            f"{_where(stratum)}task_ids must be 1-d with one label per episode "
            f"({size}), got shape {ids.shape}"
        )
    try:
        _, task = np.unique(ids, return_inverse=True)
    except TypeError as err:
        raise CalibrationError(f"{_where(stratum)}task_ids cannot be sorted: {err}") from None
    return task.reshape(-1)


def _bootstrap(p, pos, m0, m1, n0, n1, task_ids, level, seed, n_boot, stratum) -> SoftMeans:
    if isinstance(n_boot, bool) or not isinstance(n_boot, (int, np.integer)) or n_boot < 1:
        raise CalibrationError(f"{_where(stratum)}n_boot must be a positive integer")
    task = _task_index(task_ids, p.size, stratum)
    n_tasks = int(task.max()) + 1
    # Per task: sum of p and count, for y = 0 and for y = 1.
    rows = np.column_stack(
        [
            np.bincount(task, weights=np.where(pos, 0.0, p), minlength=n_tasks),
            np.bincount(task, weights=(~pos).astype(float), minlength=n_tasks),
            np.bincount(task, weights=np.where(pos, p, 0.0), minlength=n_tasks),
            np.bincount(task, weights=pos.astype(float), minlength=n_tasks),
        ]
    )
    totals = _resampled_totals(rows, n_boot, seed)
    ok = (totals[:, 1] > 0) & (totals[:, 3] > 0)
    if not ok.any():
        raise CalibrationError(
            f"{_where(stratum)}no bootstrap replicate has episodes of both classes"
        )
    b0 = totals[ok, 0] / totals[ok, 1]
    b1 = totals[ok, 2] / totals[ok, 3]
    gaps = b1 - b0
    tail = (1 - level) / 2

    def iv(x: np.ndarray) -> Interval:
        lo, hi = np.quantile(x, [tail, 1 - tail])
        return Interval(float(lo), float(hi))

    return SoftMeans(
        stratum=stratum,
        m0=m0,
        m1=m1,
        n0=n0,
        n1=n1,
        gap=m1 - m0,
        m0_interval=iv(b0),
        m1_interval=iv(b1),
        gap_interval=iv(gaps),
        se=float(gaps.std(ddof=1)) if gaps.size > 1 else math.nan,
        method=TASK_BOOTSTRAP,
        level=level,
        n_boot=int(n_boot),
        n_valid=int(ok.sum()),
        n_tasks=n_tasks,
        seed=int(seed),
    )


def _resampled_totals(rows: np.ndarray, n_boot: int, seed: int) -> np.ndarray:
    """Column sums of ``rows`` over ``n_boot`` resamples of its rows, shape (n_boot, 4).

    Each replicate draws len(rows) rows with replacement; how often each row was drawn
    is counted with bincount, and a block of such weight vectors is applied to
    ``rows`` with one matrix product.
    """
    n = rows.shape[0]
    # SFC64 draws bounded integers about twice as fast as the default PCG64.
    rng = np.random.Generator(np.random.SFC64(seed))
    out = np.empty((n_boot, rows.shape[1]))
    weights = np.empty((min(_BLOCK, n_boot), n))
    for start in range(0, n_boot, _BLOCK):
        k = min(_BLOCK, n_boot - start)
        for j in range(k):
            weights[j] = np.bincount(rng.integers(0, n, size=n), minlength=n)
        out[start : start + k] = weights[:k] @ rows
    return out


# --- everything at once ----------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class ProbabilityMetrics:
    """Brier, ECE, reliability bins and soft means of one stratum's judge probabilities."""

    stratum: str | None
    n: int
    base_rate: float  # fraction of episodes with y = 1
    brier: float
    ece: float
    reliability: ReliabilityBins
    soft: SoftMeans

    def to_json(self) -> dict:
        return {
            "stratum": self.stratum,
            "n": self.n,
            "base_rate": _num(self.base_rate),
            "brier": _num(self.brier),
            "ece": _num(self.ece),
            "reliability": self.reliability.to_json(),
            "soft": self.soft.to_json(),
        }


def probability_metrics(
    p, y, bins: int = DEFAULT_BINS, *, stratum: str | None = None, **soft_kwargs
) -> ProbabilityMetrics:
    """All of the above; ``soft_kwargs`` go to :func:`soft_means` (level, seed, n_boot,
    task_ids)."""
    unknown = set(soft_kwargs) - {"level", "seed", "n_boot", "task_ids"}
    if unknown:
        raise TypeError(f"unexpected keyword arguments: {sorted(unknown)}")
    p, y = _check(p, y, stratum)
    rel = _reliability(p, y, bins, stratum)
    soft = _soft_means(
        p,
        y,
        soft_kwargs.get("level", DEFAULT_LEVEL),
        soft_kwargs.get("seed", 0),
        soft_kwargs.get("n_boot", DEFAULT_BOOT),
        soft_kwargs.get("task_ids"),
        stratum,
    )
    return ProbabilityMetrics(
        stratum=stratum,
        n=int(p.size),
        base_rate=float(y.mean()),
        brier=float(np.mean((p - y) ** 2)),
        ece=rel.ece(),
        reliability=rel,
        soft=soft,
    )
