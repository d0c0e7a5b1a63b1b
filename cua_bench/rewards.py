"""Training rewards: one terminal reward per episode, from a judge's verdict and a
calibration, as rows of the reward table.

Modes (``--reward``), with r~ in {0, 1} the verdict and the rates those of the
episode's stratum (or of the nearest usable ancestor, as ``calibration.json`` says):

- ``raw``: r~ (no calibration needed);
- ``raw-scaled``: r~ / D, a control that has the correction's scale but not its shift;
- ``corrected``: (r~ - e-) / D, unbiased: E[r^ | r*] = r*;
- ``soft-corrected``: (p - m0) / (m1 - m0) from the judge's P(yes);
- ``ground-truth``: r* from the environment's checker (only when named: it is what
  a judge stands in for).

``rates_at`` (``--rates-at``) = ``lower`` / ``upper`` puts both rates at the ends of
their intervals that give D its lower / upper bound (e+ and e- both at their upper
ends for D's lower bound), a sensitivity run; see
:meth:`cua_bench.calibrate.Calibration.rates`.

A calibration made for another judge identity than the verdicts' is refused with both
ids: its rates describe a different judge (one from typed-in matrices names no judge
and is taken as given). An abstention counts as the judge
identity's ``abstain_as`` (``drop``: the episode gets no reward and is counted). The
KL penalty is not a reward: it lives in the PPO loss.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from cua_bench.calibrate import Calibration
from cua_bench.calibration import CalibrationError
from cua_bench.errors import CuaBenchError
from cua_bench.schema import (
    GROUND_TRUTH_JUDGE,
    RATES_AT,
    REWARD_MODES,
    Reward,
    Verdict,
    utc_now,
)

NEEDS_CALIBRATION = ("raw-scaled", "corrected", "soft-corrected")


class RewardError(CuaBenchError):
    """A reward cannot be computed: a missing verdict or truth, a mismatched calibration,
    a mode its inputs do not support."""


@dataclass(frozen=True)
class Rewarder:
    """Computes :class:`~cua_bench.schema.Reward` rows for one run (see the module
    docstring). Build it with :meth:`make`, which checks the inputs fit together."""

    mode: str
    judge_id: str
    rates_at: str | None
    calibration: Calibration | None
    abstain_as: str
    run_id: str | None

    @classmethod
    def make(
        cls,
        mode: str,
        *,
        judge_id: str | None = None,
        calibration: Calibration | None = None,
        rates_at: str = "estimate",
        abstain_as: str = "no",
        run_id: str | None = None,
    ) -> Rewarder:
        if mode not in REWARD_MODES:
            raise RewardError(f"reward mode {mode!r}: choose from {', '.join(REWARD_MODES)}")
        if rates_at not in RATES_AT:
            raise RewardError(f"--rates-at {rates_at!r}: choose from {', '.join(RATES_AT)}")
        if mode == "ground-truth":
            return cls(mode, GROUND_TRUTH_JUDGE, None, None, abstain_as, run_id)
        if not judge_id:
            raise RewardError(f"reward mode {mode}: needs a judge")
        if mode in NEEDS_CALIBRATION and calibration is None:
            raise RewardError(f"reward mode {mode}: needs a calibration (--calibration FILE)")
        if calibration is not None:
            # typed-in matrices (--from-confusion) name no judge: the user vouches for them
            if calibration.judge_id is not None and calibration.judge_id != judge_id:
                raise RewardError(
                    f"calibration {calibration.source} was made for judge "
                    f"{calibration.judge_id}, but the verdicts are from judge {judge_id}: "
                    "its rates describe another judge; calibrate this one"
                )
            abstain_as = calibration.abstain_as
        if mode == "raw" and rates_at != "estimate":
            raise RewardError("--rates-at lower/upper changes corrected rewards, not raw ones")
        at = rates_at if mode in ("raw-scaled", "corrected") else None
        return cls(mode, judge_id, at, calibration, abstain_as, run_id)

    def reward(self, episode: Mapping[str, Any], verdict: Verdict | None) -> Reward | None:
        """The reward of one episode (a summary row or an Episode's fields: episode_id,
        os, app, category, template_id, success_visible, success); None when the
        verdict is an abstention the judge drops."""
        eid = episode["episode_id"]
        if self.mode == "ground-truth":
            truth = episode.get("success")
            if truth is None:
                raise RewardError(f"episode {eid}: no ground truth for a ground-truth reward")
            value = 1.0 if truth else 0.0
            return self._row(eid, value, raw=value)
        if verdict is None:
            raise RewardError(f"episode {eid}: no verdict from judge {self.judge_id}")
        if verdict.judge_id != self.judge_id:
            raise RewardError(
                f"episode {eid}: verdict of judge {verdict.judge_id}, expected {self.judge_id}"
            )
        if self.calibration is None:  # raw without a calibration
            said = verdict.verdict if verdict.verdict != "abstain" else self.abstain_as
            if said == "drop":
                return None
            value = 1.0 if said == "yes" else 0.0
            return self._row(eid, value, raw=value)
        fields = {
            "os": episode.get("os"),
            "app": episode.get("app"),
            "category": episode.get("category"),
            "template": episode.get("template_id"),
            "visible": episode.get("success_visible"),
        }
        try:
            out = self.calibration.correct(
                verdict.verdict,
                verdict.probability,
                mode=self.mode,
                rates_at=self.rates_at or "estimate",
                **fields,
            )
        except CalibrationError as err:
            raise RewardError(f"episode {eid}: {err}") from None
        if out is None:
            return None
        return self._row(
            eid,
            out.reward,
            raw=out.raw_reward,
            stratum=out.corrected_with or out.stratum,
            e_plus=out.e_plus,
            e_minus=out.e_minus,
            m0=out.m0,
            m1=out.m1,
        )

    def _row(self, eid: str, value: float, **kw: Any) -> Reward:
        return Reward(
            episode_id=eid,
            judge_id=self.judge_id,
            calibration_hash=self.calibration.calibration_hash
            if self.calibration is not None and self.mode in NEEDS_CALIBRATION
            else "",
            mode=self.mode,
            rates_at=self.rates_at,
            reward=float(value),
            run_id=self.run_id,
            raw_reward=kw.pop("raw"),
            created_at=utc_now(),
            **kw,
        )
