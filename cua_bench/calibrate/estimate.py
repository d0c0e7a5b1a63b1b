"""Per-stratum estimates: counts, the paper's metrics, e+ / e- / D with intervals, the
task bootstrap, shrinkage toward the parent stratum, probability metrics, usability.

A stratum is usable for correction when it has both classes and D's lower bound (the
task bootstrap's when tasks have several episodes, else the Beta posterior's) is at
least the minimum separability. An unusable stratum is corrected with the rates of its
nearest usable ancestor, shrunk as that ancestor's are, and the report names it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from cua_bench.calibrate.data import CalibrationData
from cua_bench.calibrate.strata import ROOT, parent_of, stratum_codes
from cua_bench.calibration import (
    BootstrapRates,
    CalibrationError,
    JudgeRates,
    bootstrap_tasks,
    judge_rates,
    probability_metrics,
    shrink_rates,
)

DEFAULT_MIN_SEPARABILITY = 0.15
POSTERIOR_DRAWS = 10_000
"""Draws of D's posterior per stratum: its 2.5% quantile to about +-0.001 at the
paper's rates and a few hundred episodes."""


@dataclass
class StratumEstimate:
    """Everything calibration says about one stratum."""

    name: str
    depth: int
    n: int  # episodes (abstentions included)
    n_abstain: int
    n_tasks: int
    max_episodes_per_task: int
    counts: tuple[float, float, float, float]  # n11, n10, n01, n00 (after abstain_as)
    rates: JudgeRates | None
    bootstrap: BootstrapRates | None
    shrunk: dict[str, float] | None  # e_plus, e_minus, d, prior strengths; None for all
    probability: Any | None  # ProbabilityMetrics, for judges that give P(yes)
    unusable: str | None  # why hard correction cannot use this stratum's rates
    soft_unusable: str | None  # why soft correction cannot
    uses: str | None = None  # the stratum whose rates correct this one's episodes
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def parent(self) -> str | None:
        return parent_of(self.name)

    @property
    def d_interval(self) -> tuple[float, float] | None:
        """The interval usability and sensitivity runs use: the task bootstrap's when
        tasks repeat, else the posterior's."""
        if self.bootstrap is not None:
            return (self.bootstrap.d_interval.lower, self.bootstrap.d_interval.upper)
        if self.rates is not None and self.rates.d_interval is not None:
            return (self.rates.d_interval.lower, self.rates.d_interval.upper)
        return None

    def effective(self) -> dict[str, float]:
        """e+, e- used for correction: shrunk below the root, raw at the root."""
        if self.shrunk is not None:
            return {"e_plus": self.shrunk["e_plus"], "e_minus": self.shrunk["e_minus"]}
        assert self.rates is not None
        return {"e_plus": self.rates.e_plus.estimate, "e_minus": self.rates.e_minus.estimate}


def _cells(done: np.ndarray, verdict: np.ndarray, abstain_as: str) -> tuple[np.ndarray, np.ndarray]:
    """Per row the confusion cell (0: n11, 1: n10, 2: n01, 3: n00) and whether it counts."""
    judged = verdict == "yes"
    abstain = verdict == "abstain"
    if abstain_as == "yes":
        judged = judged | abstain
    counted = ~abstain if abstain_as == "drop" else np.ones(len(verdict), dtype=bool)
    cell = (1 - done.astype(int)) * 2 + (1 - judged.astype(int))
    return cell, counted


def _reason(name: str, rates: JudgeRates | None, counts, d_iv, min_sep: float) -> str | None:
    n11, n10, n01, n00 = counts
    if n11 + n10 == 0:
        return f"{name}: no episode that truly succeeded (no positive)"
    if n01 + n00 == 0:
        return f"{name}: no episode that truly failed (no negative)"
    assert rates is not None
    if d_iv is None:
        return None if rates.d >= min_sep else f"{name}: D = {rates.d:.3f} is below {min_sep}"
    if d_iv[0] < min_sep:
        return (
            f"{name}: D's 95% lower bound {d_iv[0]:.3f} (D = {rates.d:.3f}) is below the "
            f"minimum separability {min_sep}"
        )
    return None


def estimate_strata(
    data: CalibrationData,
    by: tuple[str, ...],
    *,
    min_separability: float = DEFAULT_MIN_SEPARABILITY,
    seed: int = 0,
    n_boot: int = 2000,
    bins: int = 10,
    draws: int = POSTERIOR_DRAWS,
) -> dict[str, StratumEstimate]:
    """Estimates for ``all`` and every stratum of every level of ``by``, in level order."""
    if len(data) == 0:
        raise CalibrationError("no judged episode with known truth to calibrate on")
    abstain_as = data.judge.abstain_as if data.judge is not None else "no"
    cell, counted = _cells(data.done, data.verdict, abstain_as)
    abstain = data.verdict == "abstain"
    task_names, task = np.unique(data.columns["task_id"], return_inverse=True)
    n_tasks_all = len(task_names)
    with_p = data.has_probabilities
    out: dict[str, StratumEstimate] = {}
    for depth, (names, code) in enumerate(stratum_codes(data.columns, by)):
        n_strata = len(names)
        counts = np.zeros((n_strata, 4))
        np.add.at(counts, (code[counted], cell[counted]), 1)
        n_rows = np.bincount(code, minlength=n_strata)
        n_abst = np.bincount(code[abstain], minlength=n_strata)
        order = np.argsort(code, kind="stable")
        bounds = np.concatenate([[0], np.cumsum(n_rows)])
        # (stratum, task) pairs sort by stratum first: each stratum's tasks are one slice
        pair, pair_of_row = np.unique(code * n_tasks_all + task, return_inverse=True)
        pair_rows = np.bincount(pair_of_row, minlength=len(pair))
        pair_counts = np.zeros((len(pair), 4))
        np.add.at(pair_counts, (pair_of_row[counted], cell[counted]), 1)
        pair_bounds = np.searchsorted(pair // n_tasks_all, np.arange(n_strata + 1))
        for k, name in enumerate(names):
            rows = order[bounds[k] : bounds[k + 1]]
            c = tuple(float(x) for x in counts[k])
            use = rows[counted[rows]]
            lo, hi = pair_bounds[k], pair_bounds[k + 1]
            per_task = pair_rows[lo:hi]
            rates = boot = None
            if c[0] + c[1] > 0 and c[2] + c[3] > 0:
                rates = judge_rates(*c, stratum=name, seed=seed, draws=draws)
                if per_task.max() > 1:
                    boot = bootstrap_tasks(pair_counts[lo:hi], n_boot=n_boot, seed=seed)
            prob = soft = None
            if with_p and len(use) and c[0] + c[1] > 0 and c[2] + c[3] > 0:
                kwargs = {"task_ids": task[use]} if per_task.max() > 1 else {}
                try:
                    prob = probability_metrics(
                        data.probability[use],
                        data.done[use],
                        bins=bins,
                        stratum=str(name),
                        seed=seed,
                        n_boot=n_boot,
                        **kwargs,
                    )
                    soft = prob.soft.usable()
                except CalibrationError as err:  # e.g. one example of a class: no interval
                    soft = str(err)
            est = StratumEstimate(
                name=str(name),
                depth=depth,
                n=int(n_rows[k]),
                n_abstain=int(n_abst[k]),
                n_tasks=len(per_task),
                max_episodes_per_task=int(per_task.max()),
                counts=c,  # type: ignore[arg-type]
                rates=rates,
                bootstrap=boot,
                shrunk=None,
                probability=prob,
                unusable=None,
                soft_unusable=soft if with_p else "the judge gives no probabilities",
            )
            est.unusable = _reason(str(name), rates, c, est.d_interval, min_separability)
            if with_p and prob is None and soft is None:
                est.soft_unusable = est.unusable
            out[est.name] = est
    _shrink(out)
    _fallbacks(out)
    return out


def _shrink(strata: dict[str, StratumEstimate]) -> None:
    """Shrink each parent's children toward it (e+ and e- separately)."""
    families: dict[str, list[StratumEstimate]] = {}
    for est in strata.values():
        if est.parent is not None:
            families.setdefault(est.parent, []).append(est)
    for parent, children in families.items():
        fits = {}
        for rate, (err, other) in {"e_plus": (1, 0), "e_minus": (2, 3)}.items():
            given = {c.name: (c.counts[err], c.counts[err] + c.counts[other]) for c in children}
            if sum(n for _, n in given.values()) == 0:
                continue
            fits[rate] = shrink_rates(given)
        for child in children:
            if len(fits) < 2:
                continue
            ep = fits["e_plus"].children[child.name].shrunk
            em = fits["e_minus"].children[child.name].shrunk
            child.shrunk = {
                "e_plus": ep,
                "e_minus": em,
                "d": 1 - ep - em,
                "prior_strength_e_plus": fits["e_plus"].prior_strength,
                "prior_strength_e_minus": fits["e_minus"].prior_strength,
                "toward": parent,
            }


def _fallbacks(strata: dict[str, StratumEstimate]) -> None:
    """Each stratum's correction source: itself when usable, else its nearest usable
    ancestor (None when no ancestor is usable either)."""
    for est in strata.values():
        at: str | None = est.name
        while at is not None and (strata[at].unusable is not None or strata[at].rates is None):
            at = parent_of(at)
        est.uses = at


def top_level(strata: dict[str, StratumEstimate]) -> list[StratumEstimate]:
    """The strata of the first ``--by`` level (``all`` when there is none)."""
    first = [s for s in strata.values() if s.depth == 1]
    return first or [strata[ROOT]]
