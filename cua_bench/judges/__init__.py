"""Judges: the interface, the registry (``--judge NAME --judge-arg KEY=VALUE``), the
``simulated`` judge (a simulation that flips ground truth at known rates), the
``openai`` judge (a model behind an OpenAI-compatible server), the ``hf`` judge (a
vision-language model run through transformers, with a teacher-forced P(yes)) and the
``ocr`` judge (an offline baseline: the instruction's quoted strings looked up in the
screen's OCR text)."""

from cua_bench.judges.answer_probe import ANSWER_PREFIX, AnswerProbe, ProbeError, answer_probe
from cua_bench.judges.base import (
    FINAL_FRAME,
    BaseJudge,
    Judge,
    JudgeInput,
    JudgeOutput,
    judged_frame_name,
    verdict_rows,
)
from cua_bench.judges.hf_judge import HFJudge  # registers "hf"
from cua_bench.judges.ocr_judge import OCRJudge  # registers "ocr"
from cua_bench.judges.openai_judge import JudgeRequestError, OpenAIJudge  # registers "openai"
from cua_bench.judges.parsing import ParsedVerdict, parse_verdict
from cua_bench.judges.prompts import Prompt, PromptError, load_prompt, prompt_versions
from cua_bench.judges.registry import (
    JudgeArgError,
    Param,
    judge_names,
    make_judge,
    register_judge,
)
from cua_bench.judges.simulated import SimulatedJudge, is_near_miss  # registers "simulated"

__all__ = [
    "ANSWER_PREFIX",
    "AnswerProbe",
    "FINAL_FRAME",
    "HFJudge",
    "ProbeError",
    "answer_probe",
    "judged_frame_name",
    "BaseJudge",
    "Judge",
    "JudgeArgError",
    "JudgeInput",
    "JudgeOutput",
    "JudgeRequestError",
    "OCRJudge",
    "OpenAIJudge",
    "Param",
    "ParsedVerdict",
    "Prompt",
    "PromptError",
    "SimulatedJudge",
    "is_near_miss",
    "judge_names",
    "load_prompt",
    "make_judge",
    "parse_verdict",
    "prompt_versions",
    "register_judge",
    "verdict_rows",
]
