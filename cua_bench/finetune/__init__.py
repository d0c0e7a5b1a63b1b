"""The PPO fine-tuner (``cua-bench finetune``): the loop in :mod:`.loop`, its config,
environment workers, checkpoints and metrics.

The names below are imported on first use, so ``cua-bench --help`` and the config
(which the CLI reads to build its options) never pay for torch.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    "FinetuneConfig": "config",
    "EnvSlot": "envpool",
    "LocalPool": "envpool",
    "ProcessPool": "envpool",
    "SlotSpec": "envpool",
    "RayPool": "raypool",
    "make_pool": "raypool",
    "TrainInterrupted": "loop",
    "TrainResult": "loop",
    "collect": "loop",
    "train": "loop",
    "METRICS_FILE": "metrics",
    "read_metrics": "metrics",
    "latest_checkpoint": "state",
    "load_state": "state",
    "policy_dir_name": "state",
    "save_state": "state",
    "TaskStream": "tasks",
    "select_tasks": "tasks",
}

__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name not in _EXPORTS:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(importlib.import_module(f"{__name__}.{_EXPORTS[name]}"), name)
    globals()[name] = value
    return value
