"""The calibrate-judge pipeline: logs (or typed-in confusion matrices) -> estimates ->
the sealed ``calibration.json`` document."""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import Any

from cua_bench.calibrate.artifact import seal_calibration, stratum_json
from cua_bench.calibrate.data import CalibrationData, load_calibration_data
from cua_bench.calibrate.estimate import (
    DEFAULT_MIN_SEPARABILITY,
    POSTERIOR_DRAWS,
    StratumEstimate,
    _reason,
    estimate_strata,
    top_level,
)
from cua_bench.calibrate.strata import parent_of
from cua_bench.calibration import CalibrationError, parse_confusion, rates_from_confusion
from cua_bench.schema import SCHEMA_VERSION


def judge_json(data: CalibrationData) -> dict[str, Any]:
    identity = data.judge.model_dump(mode="json") if data.judge is not None else {}
    return {
        **identity,
        "judge_id": data.judge_id,
        "judged_frame": data.judged_frame,
        "simulated": identity.get("model") == "simulated",
    }


def calibrate_logs(
    logs: Path,
    *,
    judge_id: str | None = None,
    by: tuple[str, ...] = ("os",),
    truth_rule: str = "checker-else-labels",
    min_separability: float = DEFAULT_MIN_SEPARABILITY,
    allow_any_split: bool = False,
    seed: int = 0,
    n_boot: int = 2000,
) -> tuple[dict[str, Any], dict[str, StratumEstimate], CalibrationData]:
    """Calibrate one judge on one log directory; returns the sealed document, the
    estimates and the rows."""
    from cua_bench.logs import LogReader, UnverifiedLogWarning

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UnverifiedLogWarning)
        reader = LogReader(logs)
        data = load_calibration_data(
            reader, judge_id=judge_id, truth_rule=truth_rule, allow_any_split=allow_any_split
        )
    strata = estimate_strata(data, by, min_separability=min_separability, seed=seed, n_boot=n_boot)
    body = {
        "source": "logs",
        "judge": judge_json(data),
        "truth": data.truth,
        "by": list(by),
        "settings": {
            "min_separability": min_separability,
            "level": 0.95,
            "prior": [1.0, 1.0],
            "seed": seed,
            "n_boot": n_boot,
            "posterior_draws": POSTERIOR_DRAWS,
            "allow_any_split": allow_any_split,
        },
        "logs": [
            {
                "path": str(logs),
                "schema_version": SCHEMA_VERSION,
                "rows": len(data),
                "rows_sha256": data.rows_sha256,
                "left_out": data.left_out,
            }
        ],
        "strata": {name: stratum_json(est) for name, est in strata.items()},
        "top_level": [s.name for s in top_level(strata)],
    }
    return seal_calibration(body), strata, data


def calibrate_confusion(
    values: tuple[str, ...],
    *,
    n: int | None = None,
    per_class_rows: bool = False,
    min_separability: float = DEFAULT_MIN_SEPARABILITY,
    seed: int = 0,
) -> tuple[dict[str, Any], dict[str, StratumEstimate]]:
    """Calibrate from typed-in ``STRATUM=TP,FN,FP,TN`` matrices (no episodes)."""
    strata: dict[str, StratumEstimate] = {}
    specs = []
    for value in values:
        spec = parse_confusion(value, n=n, per_class_rows=per_class_rows)
        if spec.stratum in strata:
            raise CalibrationError(f"--from-confusion stratum {spec.stratum!r} is given twice")
        rates = rates_from_confusion(spec, seed=seed)
        counts = (rates.n11, rates.n10, rates.n01, rates.n00)
        est = StratumEstimate(
            name=spec.stratum,
            depth=spec.stratum.count("/") + (0 if spec.stratum == "all" else 1),
            n=int(round(sum(counts))) if rates.has_intervals else 0,
            n_abstain=0,
            n_tasks=0,
            max_episodes_per_task=1,
            counts=counts,
            rates=rates,
            bootstrap=None,
            shrunk=None,
            probability=None,
            unusable=None,
            soft_unusable="typed-in confusion matrices give no probabilities",
        )
        est.unusable = _reason(spec.stratum, rates, counts, est.d_interval, min_separability)
        strata[spec.stratum] = est
        specs.append(
            {
                "value": value,
                "kind": spec.kind,
                "n": spec.n,
                "per_class_rows": spec.per_class_rows,
                "assumption": rates.assumption,
            }
        )
    for est in strata.values():
        at: str | None = est.name
        while at is not None and (at not in strata or strata[at].unusable is not None):
            at = parent_of(at)
        est.uses = at
    least = min(s.depth for s in strata.values())
    deepest = max(s.depth for s in strata.values())
    body = {
        "source": "confusion",
        "judge": {"judge_id": None, "simulated": False},
        "truth": {"rule": "typed-in confusion matrices"},
        # names are read as the strata of `--by os,app`: `windows`, `windows/notes`
        "by": ["os", "app"][:deepest],
        "confusion": specs,
        "settings": {"min_separability": min_separability, "level": 0.95, "seed": seed},
        "logs": [],
        "strata": {name: stratum_json(est) for name, est in strata.items()},
        "top_level": [s.name for s in strata.values() if s.depth == least],
    }
    return seal_calibration(body), strata
