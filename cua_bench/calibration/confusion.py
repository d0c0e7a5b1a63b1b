"""``--from-confusion STRATUM=TP,FN,FP,TN``: a confusion matrix typed in by hand.

The order is the paper's Table 1: TP (true 1, judged 1), FN (true 1, judged 0), FP
(true 0, judged 1), TN. The four values are either all integers (counts) or fractions
of all episodes. Fractions must sum to 1 within :data:`FRACTION_TOLERANCE`; they are
never renormalized. With ``n`` they become counts ``fraction * n`` (not rounded) and get
intervals; without ``n`` they give point estimates only.

``per_class_rows=True`` is the other reading of an inconsistent table: each row (true
class) gives within-class rates, e+ = FN / (TP + FN), e- = FP / (FP + TN), whatever the
rows sum to. With ``n`` the classes get the rows' shares of ``n``. The result's
``assumption`` records the reading.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cua_bench.calibration.rates import CalibrationError, JudgeRates, judge_rates

FRACTION_TOLERANCE = 0.005
CELLS = ("TP", "FN", "FP", "TN")
PER_CLASS_ROWS_ASSUMPTION = (
    "per-class rows: the matrix does not sum to 1, so each true-class row was read as "
    "within-class rates (e+ = FN/(TP+FN), e- = FP/(FP+TN)); this is an assumption"
)


@dataclass(frozen=True)
class ConfusionSpec:
    """A parsed ``STRATUM=TP,FN,FP,TN`` value."""

    stratum: str
    tp: float
    fn: float
    fp: float
    tn: float
    kind: str  # "counts" or "fractions"
    n: int | None = None
    per_class_rows: bool = False

    @property
    def cells(self) -> tuple[float, float, float, float]:
        return (self.tp, self.fn, self.fp, self.tn)


def parse_confusion(
    value: str, *, n: int | None = None, per_class_rows: bool = False
) -> ConfusionSpec:
    """Parse and check one ``STRATUM=TP,FN,FP,TN`` value (errors name the stratum)."""
    stratum, sep, body = value.partition("=")
    stratum = stratum.strip()
    if not sep or not stratum:
        raise CalibrationError(
            f"--from-confusion {value!r}: expected STRATUM=TP,FN,FP,TN (e.g. macos=50,10,5,35)"
        )
    where = f"--from-confusion stratum {stratum!r}"
    parts = [p.strip() for p in body.split(",")]
    if len(parts) != 4:
        raise CalibrationError(
            f"{where}: expected 4 values TP,FN,FP,TN, got {len(parts)} ({body!r})"
        )
    if n is not None and (isinstance(n, bool) or not isinstance(n, int) or n <= 0):
        raise CalibrationError(f"{where}: n must be a positive integer, got {n!r}")
    if all(_is_int(p) for p in parts):
        cells = [int(p) for p in parts]
        kind = "counts"
    else:
        try:
            cells = [float(p) for p in parts]
        except ValueError:
            bad = next(p for p in parts if not _is_float(p))
            raise CalibrationError(f"{where}: {bad!r} is not a number") from None
        kind = "fractions"
    for name, c in zip(CELLS, cells, strict=True):
        if not math.isfinite(c) or c < 0:
            raise CalibrationError(f"{where}: {name} must be >= 0, got {c}")
    if kind == "counts":
        if n is not None and sum(cells) != n:
            raise CalibrationError(f"{where}: counts sum to {sum(cells)}, but n = {n}")
        if sum(cells) == 0:
            raise CalibrationError(f"{where}: all counts are 0")
    else:
        for name, c in zip(CELLS, cells, strict=True):
            if c > 1:
                raise CalibrationError(f"{where}: fraction {name} = {c} is above 1")
        total = sum(cells)
        if not per_class_rows and abs(total - 1) > FRACTION_TOLERANCE:
            raise CalibrationError(
                f"{where}: fractions TP,FN,FP,TN sum to {total:.4f}, not 1 (tolerance "
                f"{FRACTION_TOLERANCE}); refusing to renormalize. If each row is a "
                "within-class rate, say so with --per-class-rows"
            )
    tp, fn, fp, tn = cells
    if tp + fn <= 0 or fp + tn <= 0:
        which = "true-1 (TP + FN)" if tp + fn <= 0 else "true-0 (FP + TN)"
        raise CalibrationError(f"{where}: the {which} class has no examples")
    return ConfusionSpec(stratum, tp, fn, fp, tn, kind, n, per_class_rows)


def rates_from_confusion(
    spec: ConfusionSpec | str,
    *,
    n: int | None = None,
    per_class_rows: bool = False,
    **kwargs,
) -> JudgeRates:
    """:func:`judge_rates` for a parsed (or unparsed) ``--from-confusion`` value.

    ``kwargs`` go to :func:`judge_rates` (prior, level, seed, draws).
    """
    if isinstance(spec, str):
        spec = parse_confusion(spec, n=n, per_class_rows=per_class_rows)
    elif n is not None or per_class_rows:
        raise CalibrationError("pass n and per_class_rows to parse_confusion, not here")
    tp, fn, fp, tn = spec.cells
    assumption = None
    if spec.kind == "fractions" and spec.per_class_rows:
        pos, neg = tp + fn, fp + tn
        # within-class rates from the rows; class shares from the rows' sizes
        share = pos / (pos + neg)
        tp, fn = share * tp / pos, share * fn / pos
        fp, tn = (1 - share) * fp / neg, (1 - share) * tn / neg
        assumption = PER_CLASS_ROWS_ASSUMPTION
        if spec.n is not None:
            assumption += "; class sizes are the rows' shares of n"
    with_intervals = spec.kind == "counts" or spec.n is not None
    if spec.kind == "fractions" and spec.n is not None:
        tp, fn, fp, tn = (c * spec.n for c in (tp, fn, fp, tn))
    return judge_rates(
        tp,
        fn,
        fp,
        tn,
        stratum=spec.stratum,
        with_intervals=with_intervals,
        assumption=assumption,
        **kwargs,
    )


def _is_int(text: str) -> bool:
    return text.lstrip("+-").isdigit()


def _is_float(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True
