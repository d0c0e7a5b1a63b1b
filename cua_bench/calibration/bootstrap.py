"""Seeded percentile bootstraps for e+, e- and D.

With several episodes per task the episodes of a task share the task's difficulty for
the judge, so they are not independent: resample tasks (clusters), keeping each task's
episodes together (:func:`bootstrap_tasks`). :func:`bootstrap_episodes` resamples
episodes as if independent; it is here for comparison and understates the uncertainty
of clustered data.

All replicates are drawn at once with numpy. A replicate that happens to hold no
example of a class gives no rate and is left out; ``n_valid`` says how many remained.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from cua_bench.calibration.rates import DEFAULT_LEVEL, CalibrationError, Interval

DEFAULT_BOOT = 2000


@dataclass(frozen=True)
class BootstrapRates:
    method: str  # "task" or "episode"
    e_plus: float
    e_minus: float
    d: float
    e_plus_interval: Interval
    e_minus_interval: Interval
    d_interval: Interval
    n_boot: int
    n_valid: int
    level: float
    seed: int


def task_counts(task_ids, truth, verdict) -> np.ndarray:
    """Per-task confusion counts, shape (tasks, 4), columns n11, n10, n01, n00.

    ``truth`` and ``verdict`` are 0/1 per episode; ``task_ids`` any hashable labels.
    """
    task_ids = np.asarray(task_ids)
    truth = np.asarray(truth).astype(int)
    verdict = np.asarray(verdict).astype(int)
    if not (task_ids.shape == truth.shape == verdict.shape) or task_ids.ndim != 1:
        raise CalibrationError("task_ids, truth and verdict must be 1-d and of one length")
    if not (np.isin(truth, (0, 1)).all() and np.isin(verdict, (0, 1)).all()):
        raise CalibrationError("truth and verdict must be 0 or 1")
    _, task = np.unique(task_ids, return_inverse=True)
    cell = (1 - truth) * 2 + (1 - verdict)  # 0: n11, 1: n10, 2: n01, 3: n00
    out = np.zeros((task.max() + 1 if task.size else 0, 4))
    np.add.at(out, (task, cell), 1)
    return out


def _summarize(method, totals, observed, n_boot, level, seed) -> BootstrapRates:
    pos = totals[:, 0] + totals[:, 1]
    neg = totals[:, 2] + totals[:, 3]
    ok = (pos > 0) & (neg > 0)
    if not ok.any():
        raise CalibrationError("no bootstrap replicate has examples of both classes")
    ep = totals[ok, 1] / pos[ok]
    em = totals[ok, 2] / neg[ok]
    d = 1 - ep - em
    tail = (1 - level) / 2

    def iv(x):
        lo, hi = np.quantile(x, [tail, 1 - tail])
        return Interval(float(lo), float(hi))

    n11, n10, n01, n00 = observed
    if n11 + n10 == 0 or n01 + n00 == 0:
        raise CalibrationError("the data have no example of one class")
    e_plus, e_minus = n10 / (n11 + n10), n01 / (n01 + n00)
    return BootstrapRates(
        method,
        float(e_plus),
        float(e_minus),
        float(1 - e_plus - e_minus),
        iv(ep),
        iv(em),
        iv(d),
        n_boot,
        int(ok.sum()),
        level,
        seed,
    )


def bootstrap_tasks(
    counts, *, n_boot: int = DEFAULT_BOOT, seed: int = 0, level: float = DEFAULT_LEVEL
) -> BootstrapRates:
    """Bootstrap over tasks: ``counts`` is :func:`task_counts`'s (tasks, 4) array."""
    counts = np.asarray(counts, dtype=float)
    if counts.ndim != 2 or counts.shape[1] != 4 or counts.shape[0] == 0:
        raise CalibrationError("task counts must have shape (tasks, 4) with at least one task")
    # Drawing n tasks with replacement only matters through how many times each distinct
    # count row is drawn: a multinomial over the distinct rows, with their shares. That is
    # the same bootstrap distribution at O(n_boot x distinct rows) instead of
    # O(n_boot x tasks) (a few dozen distinct rows with a few episodes per task).
    rows, inverse = _distinct_rows(counts)
    shares = np.bincount(inverse, minlength=len(rows)) / counts.shape[0]
    rng = np.random.default_rng(seed)
    draws = rng.multinomial(counts.shape[0], shares, size=n_boot).astype(float)
    totals = draws @ rows
    return _summarize("task", totals, counts.sum(axis=0), n_boot, level, seed)


def _distinct_rows(counts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distinct rows of ``counts`` and each row's index among them. Whole counts are
    packed into one integer per row first (``np.unique(axis=0)`` is many times slower)."""
    if np.all(counts == np.round(counts)) and counts.max() < 2**15:
        base = int(counts.max()) + 1
        keys = counts.astype(np.int64) @ (base ** np.arange(4, dtype=np.int64))
        _, first, inverse = np.unique(keys, return_index=True, return_inverse=True)
        return counts[first], inverse.ravel()
    rows, inverse = np.unique(counts, axis=0, return_inverse=True)
    return rows, inverse.ravel()


def bootstrap_episodes(
    n11: float,
    n10: float,
    n01: float,
    n00: float,
    *,
    n_boot: int = DEFAULT_BOOT,
    seed: int = 0,
    level: float = DEFAULT_LEVEL,
) -> BootstrapRates:
    """Bootstrap over episodes, as if independent.

    Resampling N episodes with replacement and counting cells is a multinomial draw
    with the observed cell shares, so that is what is drawn.
    """
    observed = np.array([n11, n10, n01, n00], dtype=float)
    if (observed < 0).any() or observed.sum() == 0:
        raise CalibrationError("episode counts must be >= 0 and not all 0")
    total = int(round(observed.sum()))
    rng = np.random.default_rng(seed)
    totals = rng.multinomial(total, observed / observed.sum(), size=n_boot).astype(float)
    return _summarize("episode", totals, observed, n_boot, level, seed)
