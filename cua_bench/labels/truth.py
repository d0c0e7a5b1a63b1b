"""Ground truth for judge calibration: the environment's checker, human labels, or both.

Each episode's truth comes from one source under a rule:

- ``checker``: the checker's ``success`` (null: no truth);
- ``labels``: the majority of the labellers' latest labels, can't-tell labels left out
  (a yes/no tie, or only can't-tell labels: no truth);
- ``checker-else-labels``: the checker where it has a result, else the labels;
- ``labels-else-checker``: the labels where they give a majority, else the checker.

Alongside, how often the label majority agrees with the checker, and how much the
labellers agree with each other (Cohen's kappa, or the mean over pairs of labellers).
The no-label case (the common one) stays vectorized: 100,000 episodes in milliseconds.
"""

from __future__ import annotations

from dataclasses import dataclass
from itertools import combinations
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from cua_bench.errors import CuaBenchError

TRUTH_RULES = ("checker", "labels", "checker-else-labels", "labels-else-checker")
SOURCES = ("checker", "labels")

# per-episode source codes
_NONE, _CHECKER, _LABELS = 0, 1, 2
# cells of the episode x labeller matrix for kappa
_UNLABELLED = -1


@dataclass(frozen=True)
class Truth:
    """Resolved ground truth per episode (input order) and how it was made."""

    rule: str
    episode_ids: list[str]
    done: list[bool | None]
    """The resolved truth per episode (None: no truth)."""
    source: list[str | None]
    """Where each episode's truth came from: "checker", "labels" or None."""
    counts: dict[str, int]
    """Episodes by source (from_checker, from_labels, no_truth), and by what the labels
    say, over every episode whatever the rule (label_ties, label_cant_tell, labelled,
    checker_null)."""
    agreement: dict
    """Label majority vs checker: n (episodes with both), agree, rate (None when n = 0)."""
    kappa: dict
    """Inter-labeller agreement: labellers, n_pairs_items, pairs, kappa, method."""

    def to_json(self) -> dict[str, Any]:
        """The summary (no per-episode lists), for reports and calibration files."""
        return {
            "rule": self.rule,
            "counts": dict(self.counts),
            "agreement": dict(self.agreement),
            "kappa": dict(self.kappa),
        }


def _check_input(summaries: pa.Table, rule: str) -> None:
    if rule not in TRUTH_RULES:
        raise CuaBenchError(f"unknown truth rule {rule!r}; choose from {', '.join(TRUTH_RULES)}")
    missing = [c for c in ("episode_id", "success", "labels") if c not in summaries.column_names]
    if missing:
        raise CuaBenchError(
            f"episode summaries lack column(s) {', '.join(missing)} (need episode_id, "
            "success, labels)"
        )


def _flat_labels(labels: pa.ChunkedArray | pa.Array) -> tuple[np.ndarray, pa.Array, pa.Array]:
    """(episode index, labeller, done) per label, from the list<struct> column."""
    arr = labels.combine_chunks() if isinstance(labels, pa.ChunkedArray) else labels
    parents = pc.list_parent_indices(arr).to_numpy(zero_copy_only=False)
    values = pc.list_flatten(arr)
    return (
        parents.astype(np.int64),
        pc.struct_field(values, "labeller"),
        pc.struct_field(values, "done"),
    )


def cohen_kappa(a: np.ndarray, b: np.ndarray) -> float | None:
    """Cohen's kappa of two raters' yes/no (bool) ratings of the same items; None when
    undefined (no items, or chance agreement is 1: both raters gave one answer only)."""
    n = len(a)
    if n == 0:
        return None
    a, b = np.asarray(a, dtype=bool), np.asarray(b, dtype=bool)
    observed = float(np.mean(a == b))
    pa_yes, pb_yes = float(np.mean(a)), float(np.mean(b))
    expected = pa_yes * pb_yes + (1 - pa_yes) * (1 - pb_yes)
    if expected >= 1.0:
        return None
    return (observed - expected) / (1.0 - expected)


def _kappa(parents: np.ndarray, labeller: pa.Array, decided: np.ndarray, yes: np.ndarray) -> dict:
    """Inter-labeller kappa over yes/no labels (can't tell left out): Cohen's for two
    labellers, the mean pairwise Cohen's over pairs sharing an episode (and where it is
    defined) for more."""
    out: dict[str, Any] = {
        "labellers": 0,
        "n_pairs_items": 0,
        "pairs": 0,
        "kappa": None,
        "method": None,
    }
    if not decided.any():
        return out
    who = pc.dictionary_encode(labeller.filter(pa.array(decided)))
    codes = who.indices.to_numpy(zero_copy_only=False).astype(np.int64)
    k = len(who.dictionary)
    out["labellers"] = k
    if k < 2:
        return out
    # a matrix of labelled episodes only: the unlabelled majority costs nothing
    eps, row = np.unique(parents[decided], return_inverse=True)
    grid = np.full((len(eps), k), _UNLABELLED, dtype=np.int8)
    grid[row, codes] = yes[decided].astype(np.int8)
    items, values = 0, []
    for i, j in combinations(range(k), 2):
        both = (grid[:, i] != _UNLABELLED) & (grid[:, j] != _UNLABELLED)
        shared = int(both.sum())
        if not shared:
            continue
        items += shared
        value = cohen_kappa(grid[both, i] == 1, grid[both, j] == 1)
        if value is not None:
            values.append(value)
    out["n_pairs_items"] = items
    out["pairs"] = len(values)
    out["method"] = "cohen" if k == 2 else "mean_pairwise_cohen"
    out["kappa"] = float(np.mean(values)) if values else None
    return out


def resolve_truth(summaries: pa.Table, rule: str = "checker-else-labels") -> Truth:
    """Ground truth per episode of ``summaries`` (columns episode_id, success, and
    labels: list<struct<labeller, done, basis>> of the latest labels) under ``rule``."""
    _check_input(summaries, rule)
    n = summaries.num_rows
    success = summaries.column("success").combine_chunks()
    has_checker = pc.is_valid(success).to_numpy(zero_copy_only=False)
    checker_yes = success.fill_null(False).to_numpy(zero_copy_only=False).astype(bool)

    parents, labeller, done = _flat_labels(summaries.column("labels"))
    decided = pc.is_valid(done).to_numpy(zero_copy_only=False)
    yes = done.fill_null(False).to_numpy(zero_copy_only=False).astype(bool)
    n_yes = np.bincount(parents[decided & yes], minlength=n)
    n_no = np.bincount(parents[decided & ~yes], minlength=n)
    n_all = np.bincount(parents, minlength=n)
    has_majority = n_yes != n_no
    majority_yes = n_yes > n_no
    ties = (n_yes == n_no) & (n_yes > 0)
    cant_tell = (n_all > 0) & (n_yes == 0) & (n_no == 0)

    if rule == "checker":
        from_checker, from_labels = has_checker, np.zeros(n, dtype=bool)
    elif rule == "labels":
        from_checker, from_labels = np.zeros(n, dtype=bool), has_majority
    elif rule == "checker-else-labels":
        from_checker = has_checker
        from_labels = ~has_checker & has_majority
    else:  # labels-else-checker
        from_labels = has_majority
        from_checker = ~has_majority & has_checker
    source_code = np.where(from_checker, _CHECKER, np.where(from_labels, _LABELS, _NONE))
    value = np.where(from_checker, checker_yes, majority_yes)
    known = source_code != _NONE
    done_out = pa.array(value, type=pa.bool_(), mask=~known).to_pylist()
    names = (None, *SOURCES)
    source_out = [names[c] for c in source_code.tolist()]

    both = has_checker & has_majority
    agree = int((both & (checker_yes == majority_yes)).sum())
    n_both = int(both.sum())
    counts = {
        "episodes": n,
        "from_checker": int(from_checker.sum()),
        "from_labels": int(from_labels.sum()),
        "no_truth": int((~known).sum()),
        "label_ties": int(ties.sum()),
        "label_cant_tell": int(cant_tell.sum()),
        "labelled": int((n_all > 0).sum()),
        "checker_null": int((~has_checker).sum()),
    }
    return Truth(
        rule=rule,
        episode_ids=summaries.column("episode_id").to_pylist(),
        done=done_out,
        source=source_out,
        counts=counts,
        agreement={"n": n_both, "agree": agree, "rate": agree / n_both if n_both else None},
        kappa=_kappa(parents, labeller, decided, yes),
    )
