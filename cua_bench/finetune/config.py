"""The trainer's one configuration: every field is a ``cua-bench finetune`` option
(``tasks`` is ``--tasks``, ``return_norm`` is ``--return-norm``), its help the field's
``help`` metadata. A run records the whole config in its manifest, so ``--resume``
can refuse a different one and a checkpoint says how it was made.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, fields
from typing import Any

from cua_bench.vocabulary import GENERATED_OSES, NORM_MODES, RATES_AT, REWARD_MODES

SCREENSHOT_MODES = ("all", "final", "none")


def opt(default: Any, help: str, **click_kw: Any) -> Any:
    """A config field with its CLI help (and extra click arguments: choices, ranges)."""
    kw: dict[str, Any] = {"metadata": {"help": help, "click": click_kw}}
    if isinstance(default, list | dict):
        return field(default_factory=lambda: type(default)(default), **kw)
    return field(default=default, **kw)


@dataclass
class FinetuneConfig:
    """PPO on judged, noise-corrected rewards (DESIGN sections 3 and 4)."""

    # ---------------------------------------------------------------- data
    tasks: str = opt("", "Task dataset written by build-splits.", required=True)
    split: str = opt("rl_train", "Split to train on.", choices=("rl_train", "rl_test"))
    os: list[str] = opt(list(GENERATED_OSES), "OS(es) to train on (comma-separated).")
    apps: list[str] = opt([], "App ids to train on (comma-separated; default all).")
    templates: list[str] = opt(
        [], "Task templates to train on, as app/template (comma-separated; default all)."
    )
    tasks_per_template: int = opt(
        0, "Use only the first N tasks of each template after filters (0: all).", min=0
    )
    limit: int = opt(0, "Use only the first N tasks after filters (0: all).", min=0)
    seeds_per_task: int = opt(
        0,
        "Start states per task: episodes of a task draw their environment seed from N "
        "fixed ones, as benchmarks with one snapshot per task do (0: a new seed every episode).",
        min=0,
    )
    # ---------------------------------------------------------------- environment
    env: str = opt("sim", "Environment: sim (the embedded simulated desktop).")
    width: int = opt(640, "Screen width of the environment.", min=640)
    height: int = opt(400, "Screen height of the environment.", min=400)
    max_steps: int = opt(8, "Step budget of an episode (truncated episodes are judged).", min=1)
    num_envs: int = opt(16, "Environments stepped together (one batched forward each step).", min=1)
    workers: int = opt(0, "Environment worker processes (0: step them in this process).", min=0)
    worker_timeout: float = opt(600.0, "Seconds a worker may take to answer one step.", min=1)
    ray: str = opt(
        "",
        "Step the environments on --workers Ray actors instead of processes: a cluster "
        "address, auto, or local to start Ray here (needs cua-bench[ray]).",
    )
    # ---------------------------------------------------------------- policy
    policy: str = opt(
        "pixel",
        "Starting policy: pixel (a new pixel policy, seeded) or pixel:CHECKPOINT "
        "(e.g. from `cua-bench pretrain`).",
    )
    per_os: bool = opt(
        False, "Train one model per OS on that OS's episodes (the paper's best setting)."
    )
    # ---------------------------------------------------------------- judge and reward
    judge: str = opt("simulated", "Judge of every episode's final frame.")
    judge_arg: list[str] = opt([], "Judge argument KEY=VALUE (repeatable).")
    calibration: str = opt("", "calibration.json of the judge (calibrate-judge).")
    reward: str = opt("corrected", "Reward mode.", choices=REWARD_MODES)
    rates_at: str = opt(
        "estimate", "Where in their intervals the rates are taken.", choices=RATES_AT
    )
    # ---------------------------------------------------------------- PPO
    updates: int = opt(50, "PPO updates (each collects --episodes-per-update episodes).", min=1)
    episodes_per_update: int = opt(32, "Episodes collected per update.", min=1)
    gamma: float = opt(0.99, "Discount over environment steps.", min=0.0, max=1.0)
    gae_lambda: float = opt(0.95, "GAE lambda.", min=0.0, max=1.0)
    epochs: int = opt(4, "PPO epochs over each batch.", min=1)
    minibatch_size: int = opt(64, "Steps per minibatch.", min=1)
    lr: float = opt(2.5e-4, "Adam learning rate.", min=1e-12)
    anneal_lr: bool = opt(True, "Anneal the learning rate linearly to 0 over the run.")
    clip: float = opt(0.2, "PPO ratio clip.", min=0.0)
    value_clip: float = opt(0.2, "Value clip around the rollout's values (0: none).", min=0.0)
    value_coef: float = opt(0.5, "Weight of the value loss.", min=0.0)
    entropy_coef: float = opt(0.01, "Weight of the entropy bonus.", min=0.0)
    kl_coef: float = opt(0.0, "Weight of KL(policy || starting policy) in the loss.", min=0.0)
    max_grad_norm: float = opt(0.5, "Global gradient-norm clip.", min=0.0)
    target_kl: float = opt(
        0.0, "Stop an update's epochs once approx-KL passes this (0: never).", min=0.0
    )
    return_norm: str = opt("global", "Scale of the rewards before GAE.", choices=NORM_MODES)
    adv_norm: str = opt(
        "global", "Advantage normalization.", choices=tuple(n for n in NORM_MODES if n != "none")
    )
    # ---------------------------------------------------------------- output
    out: str = opt(
        "", "Run directory: logs/, checkpoints/, metrics.jsonl, tensorboard/.", required=True
    )
    log_screenshots: str = opt(
        "final", "Step screenshots kept in the logs.", choices=SCREENSHOT_MODES
    )
    checkpoint_every: int = opt(
        10, "Write a checkpoint every N updates (and after the last).", min=1
    )
    keep_checkpoints: int = opt(2, "Checkpoints kept besides the last (0: all).", min=0)
    seed: int = opt(0, "Run seed: tasks, episodes, initial weights and minibatches derive from it.")
    device: str = opt("cpu", "Torch device of the learner.")

    def to_json(self) -> dict[str, Any]:
        return asdict(self)

    def training_fields(self) -> dict[str, Any]:
        """The fields that decide what is learned (not where it goes, not how fast the
        environments step): the part of the config a resume must match."""
        skip = {"out", "workers", "worker_timeout", "ray", "device", "keep_checkpoints"}
        return {k: v for k, v in asdict(self).items() if k not in skip}


def option_name(name: str) -> str:
    return "--" + name.replace("_", "-")


def config_fields() -> list[Any]:
    return list(fields(FinetuneConfig))
