"""``calibration.json``: what calibrate-judge measured, and the API that corrects with it.

The file is versioned and self-checking: ``calibration_hash`` is the sha256 of the
canonical JSON of everything else, so a reward row that names the hash names exactly
these rates. :class:`Calibration` loads it (refusing a newer version or a file whose
hash does not match its content) and corrects a verdict or a probability for an
episode's stratum, falling back to the nearest usable ancestor as the report says.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cua_bench.calibrate.estimate import StratumEstimate
from cua_bench.calibrate.strata import ROOT, parent_of, stratum_name
from cua_bench.calibration import (
    CalibrationError,
    corrected_reward,
    raw_scaled_reward,
    soft_corrected_reward,
)
from cua_bench.schema import canonical_json

FORMAT = "cua-bench/calibration"
VERSION = 1
MODES = ("raw", "raw-scaled", "corrected", "soft-corrected")
RATES_AT = ("estimate", "lower", "upper")


def _iv(interval: Any) -> list[float] | None:
    return None if interval is None else [interval.lower, interval.upper]


def _finite(x: float | None) -> float | None:
    return None if x is None or not math.isfinite(x) else float(x)


def stratum_json(est: StratumEstimate) -> dict[str, Any]:
    """One stratum as plain JSON (no NaN or infinity: null)."""
    n11, n10, n01, n00 = est.counts
    total = sum(est.counts)
    out: dict[str, Any] = {
        "name": est.name,
        "parent": est.parent,
        "depth": est.depth,
        "episodes": est.n,
        "abstentions": est.n_abstain,
        "abstention_rate": est.n_abstain / est.n if est.n else None,
        "tasks": est.n_tasks,
        "max_episodes_per_task": est.max_episodes_per_task,
        "counts": {"n11": n11, "n10": n10, "n01": n01, "n00": n00},
        "normalized_confusion": None
        if total == 0
        else {"TP": n11 / total, "FN": n10 / total, "FP": n01 / total, "TN": n00 / total},
        "usable": est.unusable is None,
        "unusable_reason": est.unusable,
        "soft_usable": est.soft_unusable is None,
        "soft_unusable_reason": est.soft_unusable,
        "corrected_with": est.uses,
        "d_interval_used": list(est.d_interval) if est.d_interval else None,
        "shrunk": est.shrunk
        and {k: (_finite(v) if isinstance(v, float) else v) for k, v in est.shrunk.items()},
        "probability": est.probability.to_json() if est.probability is not None else None,
    }
    r = est.rates
    if r is not None:
        out["metrics"] = {
            k: _finite(getattr(r, k))
            for k in ("accuracy", "precision", "recall", "npv", "tnr", "f1", "kappa")
        }
        for key, rate in (("e_plus", r.e_plus), ("e_minus", r.e_minus)):
            out[key] = {
                "estimate": rate.estimate,
                "errors": rate.errors,
                "n": rate.n,
                "wilson": _iv(rate.wilson),
                "posterior": _iv(rate.posterior),
            }
        out["d"] = {"estimate": r.d, "posterior": _iv(r.d_interval)}
        out["inv_d2"] = {"estimate": _finite(r.inv_d2), "posterior": None}
        if r.inv_d2_interval is not None:
            out["inv_d2"]["posterior"] = [_finite(x) for x in _iv(r.inv_d2_interval)]
        if r.assumption:
            out["assumption"] = r.assumption
    if est.bootstrap is not None:
        b = est.bootstrap
        out["e_plus"]["task_bootstrap"] = _iv(b.e_plus_interval)
        out["e_minus"]["task_bootstrap"] = _iv(b.e_minus_interval)
        out["d"]["task_bootstrap"] = _iv(b.d_interval)
        out["bootstrap"] = {"method": b.method, "n_boot": b.n_boot, "n_valid": b.n_valid}
    return out


def seal_calibration(body: dict[str, Any]) -> dict[str, Any]:
    """``body`` with its format, version and ``calibration_hash`` added."""
    doc = {"format": FORMAT, "version": VERSION, **body}
    doc.pop("calibration_hash", None)
    doc["calibration_hash"] = hashlib.sha256(canonical_json(doc).encode()).hexdigest()
    return doc


def write_calibration(path: Path, doc: dict[str, Any]) -> None:
    path.write_text(json.dumps(doc, indent=2, sort_keys=True, allow_nan=False) + "\n")


@dataclass(frozen=True)
class CorrectedReward:
    """A reward and where it came from."""

    reward: float
    raw_reward: float
    mode: str
    rates_at: str | None
    stratum: str  # the episode's stratum
    corrected_with: str | None  # the stratum whose rates were used
    e_plus: float | None = None
    e_minus: float | None = None
    d: float | None = None
    m0: float | None = None
    m1: float | None = None


class Calibration:
    """A loaded ``calibration.json``."""

    def __init__(self, doc: dict[str, Any], *, source: str = "<memory>") -> None:
        if doc.get("format") != FORMAT:
            raise CalibrationError(f"{source}: not a cua-bench calibration file")
        version = doc.get("version")
        if not isinstance(version, int) or version > VERSION:
            raise CalibrationError(
                f"{source}: calibration version {version!r} is newer than the {VERSION} this "
                "cua-bench reads; upgrade cua-bench"
            )
        claimed = doc.get("calibration_hash")
        if seal_calibration(doc)["calibration_hash"] != claimed:
            raise CalibrationError(
                f"{source}: calibration_hash does not match the content (edited by hand?)"
            )
        self.doc = doc
        self.source = source
        self.strata: dict[str, dict[str, Any]] = doc["strata"]
        self.by: tuple[str, ...] = tuple(doc.get("by") or ())

    @classmethod
    def load(cls, path: str | Path) -> Calibration:
        path = Path(path)
        try:
            doc = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
            raise CalibrationError(f"{path}: cannot read calibration: {err}") from None
        if not isinstance(doc, dict):
            raise CalibrationError(f"{path}: not a cua-bench calibration file")
        return cls(doc, source=str(path))

    @property
    def calibration_hash(self) -> str:
        return str(self.doc["calibration_hash"])

    @property
    def judge_id(self) -> str | None:
        return (self.doc.get("judge") or {}).get("judge_id")

    @property
    def abstain_as(self) -> str:
        return (self.doc.get("judge") or {}).get("abstain_as") or "no"

    def stratum_for(self, **fields: Any) -> str:
        """The deepest stratum this calibration has for an episode's fields (os=, app=,
        category=, template=, visible=); missing strata fall back to their parent."""
        for depth in range(len(self.by), -1, -1):
            name = stratum_name(self.by, fields, depth)
            if name in self.strata:
                return name
        if ROOT in self.strata:
            return ROOT
        raise CalibrationError(f"{self.source}: no stratum for {fields}")

    def _source(self, stratum: str) -> dict[str, Any]:
        name = self.strata[stratum].get("corrected_with")
        if name is None:
            raise CalibrationError(
                f"{self.source}: stratum {stratum!r} and its ancestors are unusable for "
                f"correction ({self.strata[stratum].get('unusable_reason')})"
            )
        return self.strata[name]

    def rates(self, stratum: str, rates_at: str = "estimate") -> dict[str, float]:
        """e+, e-, D used to correct episodes of ``stratum`` (shrunk below the root).

        ``lower`` / ``upper`` put both rates at the ends of their 95% intervals that give
        D its lower / upper bound (e+ and e- at their upper ends for D's lower bound; the
        task-bootstrap intervals where tasks repeat, else the Beta posterior ones), and D
        = 1 - e+ - e- from them, so the corrected reward stays (r~ - e-) / D with rates
        that belong together."""
        if rates_at not in RATES_AT:
            raise CalibrationError(f"rates_at {rates_at!r}: choose from {', '.join(RATES_AT)}")
        src = self._source(stratum)
        if rates_at == "estimate":
            shrunk = src.get("shrunk")
            ep = shrunk["e_plus"] if shrunk else src["e_plus"]["estimate"]
            em = shrunk["e_minus"] if shrunk else src["e_minus"]["estimate"]
        else:
            end = 1 if rates_at == "lower" else 0
            ends = []
            for key in ("e_plus", "e_minus"):
                rate = src[key]
                interval = rate.get("task_bootstrap") or rate.get("posterior")
                if not interval:
                    raise CalibrationError(
                        f"{self.source}: stratum {src['name']!r} has no interval for {key} "
                        "(fractions without --n): only rates_at=estimate"
                    )
                ends.append(interval[end])
            ep, em = ends
            if 1 - ep - em <= 0:
                raise CalibrationError(
                    f"{self.source}: stratum {src['name']!r}: D at the lower ends of its "
                    f"rates' intervals is {1 - ep - em:.3f}, not > 0: too few episodes "
                    "for a lower-bound run"
                )
        return {"stratum": src["name"], "e_plus": ep, "e_minus": em, "d": 1 - ep - em}

    def correct(
        self,
        verdict: str | None = None,
        probability: float | None = None,
        *,
        mode: str = "corrected",
        rates_at: str = "estimate",
        **fields: Any,
    ) -> CorrectedReward | None:
        """The reward of one episode (``None`` for an abstention the judge drops)."""
        if mode not in MODES:
            raise CalibrationError(f"mode {mode!r}: choose from {', '.join(MODES)}")
        stratum = self.stratum_for(**fields)
        if mode == "soft-corrected":
            if probability is None:
                raise CalibrationError("soft-corrected rewards need the judge's probability")
            src = self._soft_source(stratum)
            soft = src["probability"]["soft"]
            value = soft_corrected_reward(probability, soft["m0"], soft["m1"])
            return CorrectedReward(
                value, probability, mode, None, stratum, src["name"], m0=soft["m0"], m1=soft["m1"]
            )
        if verdict not in ("yes", "no", "abstain"):
            raise CalibrationError(f"verdict {verdict!r}: expected yes, no or abstain")
        if verdict == "abstain":
            if self.abstain_as == "drop":
                return None
            verdict = self.abstain_as
        r_tilde = 1.0 if verdict == "yes" else 0.0
        if mode == "raw":
            return CorrectedReward(r_tilde, r_tilde, mode, None, stratum, None)
        rates = self.rates(stratum, rates_at)
        if mode == "raw-scaled":
            value = raw_scaled_reward(r_tilde, rates["d"])
        else:
            value = corrected_reward(r_tilde, rates["e_minus"], rates["d"])
        return CorrectedReward(
            value,
            r_tilde,
            mode,
            rates_at,
            stratum,
            rates["stratum"],
            rates["e_plus"],
            rates["e_minus"],
            rates["d"],
        )

    def _soft_source(self, stratum: str) -> dict[str, Any]:
        at: str | None = stratum
        while at is not None:
            s = self.strata.get(at)
            if s is not None and s.get("soft_usable"):
                return s
            at = parent_of(at)
        raise CalibrationError(
            f"{self.source}: no usable soft calibration for stratum {stratum!r} "
            f"({self.strata[stratum].get('soft_unusable_reason')})"
        )
