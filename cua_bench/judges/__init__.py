"""Judges: the interface, the registry (``--judge NAME --judge-arg KEY=VALUE``) and the
``simulated`` judge (a simulation that flips ground truth at known rates)."""

from cua_bench.judges.base import FINAL_FRAME, BaseJudge, Judge, JudgeInput, JudgeOutput
from cua_bench.judges.registry import (
    JudgeArgError,
    Param,
    judge_names,
    make_judge,
    register_judge,
)
from cua_bench.judges.simulated import SimulatedJudge, is_near_miss  # registers "simulated"

__all__ = [
    "FINAL_FRAME",
    "BaseJudge",
    "Judge",
    "JudgeArgError",
    "JudgeInput",
    "JudgeOutput",
    "Param",
    "SimulatedJudge",
    "is_near_miss",
    "judge_names",
    "make_judge",
    "register_judge",
]
