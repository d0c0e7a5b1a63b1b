"""The PPO fine-tuner (``cua-bench finetune``): the loop in :mod:`.loop`, its config,
environment workers, checkpoints and metrics.

The names below are imported on first use, so ``cua-bench --help`` and the config
(which the CLI reads to build its options) never pay for torch.
"""

from __future__ import annotations

from cua_bench.lazy import lazy_exports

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


__getattr__ = lazy_exports(__name__, _EXPORTS, globals())
