"""The judge interface: a batch of episodes (instruction, OS, frames) in, one verdict each out.

A judge sees what the paper's judge sees: the instruction, the OS and the frames, the
last of which is the judged one (the episode's final observation). The ground-truth
fields of :class:`JudgeInput` exist only for judges that simulate one
(:mod:`cua_bench.judges.simulated`); a real judge must never read them.

Every verdict row carries the judge's full :class:`~cua_bench.schema.JudgeIdentity`
(everything that changes its verdicts); ``judge_id()`` is that identity's hash and keys
the verdict table together with the episode id and the judged frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal, Protocol, runtime_checkable

from cua_bench.errors import CuaBenchError
from cua_bench.schema import JudgeIdentity, Verdict, utc_now

FINAL_FRAME = "final_observation"
"""``Verdict.judged_frame`` of a verdict on the observation after the last action."""


def judged_frame_name(frames: int) -> str:
    """``Verdict.judged_frame`` of a judge that sees the last ``frames`` frames: the
    final observation alone, or ``last:K`` (it plus the last K - 1 step screenshots)."""
    if frames < 1:
        raise ValueError(f"frames must be >= 1, got {frames}")
    return FINAL_FRAME if frames == 1 else f"last:{frames}"


@dataclass(frozen=True)
class JudgeInput:
    """One episode as a judge receives it."""

    episode_id: str
    instruction: str
    os: str
    frames: list[bytes] = field(default_factory=list)
    """PNG bytes, oldest first; the last is the judged frame. Empty for a judge whose
    ``needs_frames`` is False (the simulated judge never looks)."""
    app: str | None = None
    """App id of the task (a simulated judge may key its rates on it)."""
    success: bool | None = None
    """Ground truth (simulated judges only); None when the task has no checker."""
    checks_passed: int | None = None
    """Checks of the task's checker that pass (simulated judges only)."""
    checks_total: int | None = None
    """Checks the task's checker has (simulated judges only)."""


@dataclass(frozen=True)
class JudgeOutput:
    """One verdict: yes (done), no (not done) or abstain, P(yes) if given, the raw output."""

    verdict: Literal["yes", "no", "abstain"]
    probability: float | None = None
    raw_output: str | None = None


@runtime_checkable
class Judge(Protocol):
    """What ``cua-bench judge`` and the trainer call. ``judge`` returns one output per
    input, in order."""

    name: str
    needs_frames: bool

    def identity(self) -> JudgeIdentity: ...

    def judge_id(self) -> str: ...

    def judge(self, batch: list[JudgeInput]) -> list[JudgeOutput]: ...


class BaseJudge:
    """Convenience base: ``judge_id()`` from ``identity()``; subclasses set ``name`` and
    implement ``identity`` and ``judge``."""

    name = "base"
    needs_frames = True
    frames = 1
    """How many frames it sees: the final observation and the last ``frames - 1`` step
    screenshots before it (oldest first in ``JudgeInput.frames``)."""

    def judged_frame(self) -> str:
        return judged_frame_name(self.frames)

    def identity(self) -> JudgeIdentity:
        raise NotImplementedError

    def judge_id(self) -> str:
        return self.identity().judge_id()

    def judge(self, batch: list[JudgeInput]) -> list[JudgeOutput]:
        raise NotImplementedError


def verdict_rows(
    judge: Judge, inputs: list[JudgeInput], outputs: list[JudgeOutput]
) -> list[Verdict]:
    """The verdict-table rows of one judged batch (``judge`` returned ``outputs`` for
    ``inputs``); a judge that returned another number of outputs, or whose identity
    changed meanwhile, is refused."""
    if len(outputs) != len(inputs):
        raise CuaBenchError(
            f"judge {judge.judge_id()} returned {len(outputs)} verdict(s) for "
            f"{len(inputs)} episode(s)"
        )
    identity = judge.identity()
    judged = judge.judged_frame() if hasattr(judge, "judged_frame") else FINAL_FRAME
    now = utc_now()
    rows = [
        Verdict(
            episode_id=item.episode_id,
            judge_id=identity.judge_id(),
            judge=identity,
            verdict=out.verdict,
            probability=out.probability,
            raw_output=out.raw_output,
            judged_frame=judged,
            created_at=now,
        )
        for item, out in zip(inputs, outputs, strict=True)
    ]
    if rows and rows[0].judge_id != judge.judge_id():
        raise CuaBenchError(
            f"judge_id {rows[0].judge_id} of the verdicts is not the judge's id "
            f"{judge.judge_id()} (its identity changed during the run)"
        )
    return rows
