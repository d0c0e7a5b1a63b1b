"""The pixel policy as a :class:`~cua_bench.policies.Policy`, its batched inputs, and its
checkpoints (``config.json`` + ``model.safetensors``: never a pickle)."""

from __future__ import annotations

import json
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch
from safetensors.torch import load_file, save_file

from cua_bench.errors import CuaBenchError
from cua_bench.io import atomic_directory
from cua_bench.policies.base import PolicyOutput
from cua_bench.policies.pixel.encode import EncodedInstruction, encode_instruction, encode_screen
from cua_bench.policies.pixel.model import (
    HEADS,
    PixelActorCritic,
    PixelConfig,
    log_prob,
    sample,
    to_action,
)
from cua_bench.schema import Task

CHECKPOINT_FORMAT = "cua-bench/pixel-policy"
WEIGHTS = "model.safetensors"
CONFIG = "config.json"


def encode_batch(
    model: PixelActorCritic,
    screenshots: Sequence[np.ndarray],
    instructions: Sequence[EncodedInstruction],
    budget_left: Sequence[float],
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """The model's three inputs for a batch of observations."""
    c = model.config
    screens = torch.stack([encode_screen(s, c.width, c.height) for s in screenshots])
    tokens = torch.stack([token_ids(enc, c.max_tokens) for enc in instructions])
    return screens, tokens, torch.tensor(list(budget_left), dtype=torch.float32)


def token_ids(instruction: EncodedInstruction, max_tokens: int) -> torch.Tensor:
    """(max_tokens,) long tensor of an instruction's token ids, 0-padded."""
    ids = torch.zeros(max_tokens, dtype=torch.long)
    ids[: len(instruction.ids)] = torch.tensor(instruction.ids[:max_tokens], dtype=torch.long)
    return ids


def instruction_of(model: PixelActorCritic | PixelConfig, text: str) -> EncodedInstruction:
    """The instruction encoded for a model (or a model's config)."""
    c = model if isinstance(model, PixelConfig) else model.config
    return encode_instruction(text, buckets=c.buckets, max_tokens=c.max_tokens)


def write_safetensors(tensors: dict[str, torch.Tensor], path: Path) -> None:
    """``save_file``, with its I/O failures (a full disk) raised as the OSError they are,
    naming the file, instead of safetensors' own error type."""
    import re

    try:
        save_file(tensors, str(path))
    except Exception as err:  # safetensors' SafetensorError carries the OS error's text
        found = re.search(r"os error (\d+)", str(err))
        if not found:
            raise
        code = int(found.group(1))
        raise OSError(code, os.strerror(code) if code else str(err), str(path)) from None


def save_checkpoint(
    out: str | Path,
    model: PixelActorCritic,
    meta: dict[str, Any] | None = None,
    extra: dict[str, torch.Tensor] | None = None,
    *,
    overwrite: bool = False,
) -> None:
    """Write the model (and ``extra`` tensors, e.g. optimizer state) atomically."""
    tensors = {f"model.{k}": v.detach().contiguous() for k, v in model.state_dict().items()}
    tensors.update({f"extra.{k}": v.detach().contiguous() for k, v in (extra or {}).items()})
    doc = {"format": CHECKPOINT_FORMAT, "config": model.config.to_json(), "meta": meta or {}}
    with atomic_directory(out, overwrite=overwrite) as tmp:
        write_safetensors(tensors, tmp / WEIGHTS)
        (tmp / CONFIG).write_text(json.dumps(doc, indent=2, sort_keys=True) + "\n")


def load_checkpoint(
    path: str | Path,
) -> tuple[PixelActorCritic, dict[str, Any], dict[str, torch.Tensor]]:
    """(model, meta, extra tensors) of a checkpoint directory; a clear error naming the
    file when it is not one."""
    path = Path(path)
    try:
        doc = json.loads((path / CONFIG).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise CuaBenchError(f"{path / CONFIG}: not a pixel policy checkpoint ({err})") from None
    if not isinstance(doc, dict) or doc.get("format") != CHECKPOINT_FORMAT:
        raise CuaBenchError(f"{path / CONFIG}: not a pixel policy checkpoint")
    try:
        config = PixelConfig.from_json(doc["config"])
        tensors = load_file(str(path / WEIGHTS))
    except Exception as err:  # safetensors raises its own error types
        raise CuaBenchError(f"{path}: unreadable pixel policy checkpoint ({err})") from None
    model = PixelActorCritic(config)
    state = {k[len("model.") :]: v for k, v in tensors.items() if k.startswith("model.")}
    try:
        model.load_state_dict(state)
    except RuntimeError as err:
        raise CuaBenchError(f"{path / WEIGHTS}: weights do not fit the config ({err})") from None
    extra = {k[len("extra.") :]: v for k, v in tensors.items() if k.startswith("extra.")}
    return model.eval(), doc.get("meta") or {}, extra


class PixelPolicy:
    """Samples the pixel actor-critic's actions (``greedy`` takes the argmax), seeded
    per episode by ``reset``'s seed."""

    policy_id = "pixel"

    def __init__(
        self,
        model: PixelActorCritic,
        *,
        greedy: bool = False,
        source: str = "",
        max_steps: int | None = None,
    ) -> None:
        self.model = model.eval()
        self.greedy = greedy
        self.episode_max_steps = max_steps
        self.config = {"policy": "pixel", "checkpoint": source, "greedy": greedy}
        self._generator = torch.Generator()
        self._instruction: EncodedInstruction | None = None
        self._max_steps: int | None = None
        self._step = 0

    @classmethod
    def load(
        cls, path: str | Path, *, greedy: bool = False, max_steps: int | None = None
    ) -> PixelPolicy:
        model, _meta, _extra = load_checkpoint(path)
        return cls(model, greedy=greedy, source=str(path), max_steps=max_steps)

    def reset(self, task: Task, env: Any, seed: int) -> None:
        self._generator.manual_seed(seed)
        self._instruction = instruction_of(self.model, task.instruction)
        # the budget the trainer and pretrain feed the critic: 1 - step / max_steps
        self._max_steps = self.episode_max_steps or getattr(env, "max_steps", None)
        self._step = 0

    def budget_left(self) -> float:
        if not self._max_steps:
            return 1.0
        return max(0.0, 1.0 - self._step / self._max_steps)

    def act(self, observation: dict[str, Any]) -> PolicyOutput:
        if self._instruction is None:
            raise RuntimeError("PixelPolicy.act before reset")
        shot = np.asarray(observation["screenshot"])
        inputs = encode_batch(self.model, [shot], [self._instruction], [self.budget_left()])
        with torch.no_grad():
            logits, value = self.model(*inputs)
            picked = sample(logits, self._generator, self.greedy)
            logp = log_prob(self.model.config, logits, picked)
        index = {h: int(picked[h][0]) for h in HEADS}
        action = to_action(
            self.model.config, index, self._instruction, shot.shape[1], shot.shape[0]
        )
        self._step += 1
        return PolicyOutput(
            action=action,
            raw_output=json.dumps(index, sort_keys=True),
            logprob=float(logp[0]),
            value=float(value[0]),
        )
