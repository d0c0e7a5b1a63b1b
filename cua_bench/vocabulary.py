"""The names every record and option draws from: OSes, splits, action kinds, reward
modes. Plain constants with no imports, so a command's options can use them without
paying for :mod:`cua_bench.schema` (pydantic and pyarrow) before ``--help`` answers;
the schema re-exports them.
"""

from __future__ import annotations

OS_NAMES = ("macos", "windows", "linux", "web", "android", "ios", "unknown")
GENERATED_OSES = ("macos", "windows", "linux")
SPLIT_NAMES = ("rl_train", "rl_test", "calibration")
RL_SPLITS = ("rl_train", "rl_test")
ACTION_KINDS = (
    "click",
    "double_click",
    "triple_click",
    "right_click",
    "middle_click",
    "drag",
    "move",
    "mouse_down",
    "mouse_up",
    "type",
    "hotkey",
    "key_down",
    "key_up",
    "scroll",
    "wait",
    "finished",
    "fail",
    "noop",
)
EPISODE_OUTCOMES = ("finished", "truncated", "error")
REWARD_MODES = ("raw", "raw-scaled", "corrected", "soft-corrected", "ground-truth")
RATES_AT = ("estimate", "lower", "upper")
NORM_MODES = ("none", "global", "per-stratum")
"""Return and advantage normalization of the trainer (``--return-norm``, ``--adv-norm``)."""
LABEL_BASES = ("trajectory", "final_only")
GROUND_TRUTH_JUDGE = "ground-truth"
"""Judge id of ground-truth reward rows (their calibration hash is empty)."""
VERDICTS = ("yes", "no", "abstain")
SCREENSHOT_FORMATS = ("qoi", "tga", "webp", "png")
"""How logged frames may be encoded (:mod:`cua_bench.screenshots`)."""
DEFAULT_SCREENSHOT_FORMAT = "qoi"
"""The fastest to write, and the smallest in a log (``benchmarks/bench_screenshots.py``)."""
