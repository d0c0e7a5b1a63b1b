"""The ``simulated`` judge: a SIMULATION that flips the environment's ground truth at
configured error rates. It never looks at a frame; it exists to test calibration and
reward correction at known rates, and every verdict it writes says it is simulated.

Arguments (``--judge-arg KEY=VALUE``):

- ``e_plus`` / ``e_minus``: global false-negative rate P(no | done) and false-positive
  rate P(yes | not done) (default 0: a perfect judge).
- ``e_plus.<os>`` / ``e_minus.<os>`` (``e_plus.macos=0.174``): the rate on one OS.
- ``e_plus.app.<app>`` / ``e_minus.app.<app>`` (``e_minus.app.notes=0.3``): the rate on
  one app, on every OS. An app rate overrides an OS rate, which overrides the global one.
- ``near_miss_e_minus``: the false-positive rate on a near miss, a failed episode one check
  short of success (``checks_total >= 2`` and ``checks_passed == checks_total - 1``; a
  single-check task never counts), whatever the policy; it overrides every other
  ``e_minus``. Unset (the default), near misses use the ordinary ``e_minus``.
- ``soft=true``: also give P(yes), drawn from a Beta per true class, independently of the
  verdict given the class: Beta(``soft_a1``, ``soft_b1``) = Beta(5, 2) (mean 5/7 = 0.714)
  when the task was done, Beta(``soft_a0``, ``soft_b0``) = Beta(2, 5) (mean 2/7 = 0.286)
  when not, so m1 = a1 / (a1 + b1) and m0 = a0 / (a0 + b0) in soft correction.
- ``seed``: the judge's seed (also ``cua-bench judge --seed``).

Draws depend on (judge seed, episode id) only: sha256 of both seeds a numpy Generator per
episode, so two episodes of one task get independent draws, a rerun gives the same
verdicts and the order or batching of episodes changes nothing. The verdict draw comes
first, so ``soft`` leaves the verdicts as they are. An episode without ground truth (a
task with no checker) gets ``abstain``.
"""

from __future__ import annotations

import hashlib
import json
from typing import Any

import numpy as np

from cua_bench.judges.base import BaseJudge, JudgeInput, JudgeOutput
from cua_bench.judges.registry import Param, parse_args, register_judge
from cua_bench.schema import JudgeIdentity

PROMPT_VERSION = "simulated-v1"
NOTE = "simulation: the environment's ground truth flipped at configured rates, no model"

_RATE = {"type": float, "lo": 0.0, "hi": 1.0}
_SHAPE = {"type": float, "lo": 1e-3, "hi": 1e3}


def is_near_miss(item: JudgeInput) -> bool:
    """A failed episode one check short of success (never a single-check task)."""
    total, passed = item.checks_total, item.checks_passed
    return (
        item.success is False
        and total is not None
        and passed is not None
        and total >= 2
        and passed == total - 1
    )


@register_judge("simulated")
class SimulatedJudge(BaseJudge):
    """A simulated judge (see the module docstring): ground truth flipped at given rates."""

    name = "simulated"
    needs_frames = False
    params = (
        Param("e_plus", default=0.0, help="global P(no | done)", **_RATE),
        Param("e_minus", default=0.0, help="global P(yes | not done)", **_RATE),
        Param("e_plus.<os>", help="P(no | done) on one OS", **_RATE),
        Param("e_minus.<os>", help="P(yes | not done) on one OS", **_RATE),
        Param("e_plus.app.<app>", help="P(no | done) on one app", **_RATE),
        Param("e_minus.app.<app>", help="P(yes | not done) on one app", **_RATE),
        Param("near_miss_e_minus", help="P(yes | near miss)", **_RATE),
        Param("soft", type=bool, default=False, help="also give P(yes) from a Beta"),
        Param("soft_a1", default=5.0, help="Beta a of P(yes) when done", **_SHAPE),
        Param("soft_b1", default=2.0, help="Beta b of P(yes) when done", **_SHAPE),
        Param("soft_a0", default=2.0, help="Beta a of P(yes) when not done", **_SHAPE),
        Param("soft_b0", default=5.0, help="Beta b of P(yes) when not done", **_SHAPE),
        Param("seed", type=int, default=0, help="seed of the draws", lo=0),
    )

    def __init__(self, args: dict[str, Any] | None = None) -> None:
        defaults = parse_args(self.params, {})
        self.args = {**defaults, **(args or {})}
        self._identity = JudgeIdentity(
            model="simulated",
            prompt_version=PROMPT_VERSION,
            extra={"simulation": True, "args": dict(sorted(self.args.items()))},
        )

    def identity(self) -> JudgeIdentity:
        return self._identity

    def judge_id(self) -> str:
        return self._identity.judge_id()

    def rate(self, item: JudgeInput) -> tuple[float, str]:
        """(flip rate, the argument it comes from) for an episode with ground truth."""
        if is_near_miss(item) and self.args.get("near_miss_e_minus") is not None:
            return self.args["near_miss_e_minus"], "near_miss_e_minus"
        base = "e_plus" if item.success else "e_minus"
        for key in (f"{base}.app.{item.app}", f"{base}.{item.os}", base):
            if self.args.get(key) is not None:
                return self.args[key], key
        raise AssertionError("the global rate always has a value")

    def _rng(self, episode_id: str) -> np.random.Generator:
        blob = f"{PROMPT_VERSION}\x1f{self.args['seed']}\x1f{episode_id}".encode()
        return np.random.default_rng(int.from_bytes(hashlib.sha256(blob).digest()[:16], "big"))

    def judge(self, batch: list[JudgeInput]) -> list[JudgeOutput]:
        return [self._one(item) for item in batch]

    def _one(self, item: JudgeInput) -> JudgeOutput:
        if item.success is None:
            raw = {"simulated": True, "note": NOTE, "truth": None, "why": "no ground truth"}
            return JudgeOutput("abstain", None, json.dumps(raw, sort_keys=True))
        rng = self._rng(item.episode_id)
        rate, source = self.rate(item)
        flipped = bool(rng.random() < rate)
        said_yes = item.success != flipped
        probability = None
        if self.args["soft"]:
            k = "1" if item.success else "0"
            probability = float(rng.beta(self.args[f"soft_a{k}"], self.args[f"soft_b{k}"]))
        raw = {
            "simulated": True,
            "note": NOTE,
            "truth": int(item.success),
            "flip_rate": rate,
            "rate_from": source,
            "flipped": flipped,
            "near_miss": is_near_miss(item),
            "probability": probability,
        }
        return JudgeOutput(
            "yes" if said_yes else "no", probability, json.dumps(raw, sort_keys=True)
        )
