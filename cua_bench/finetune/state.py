"""Training checkpoints: everything a killed run needs to continue weight for weight.

``<out>/checkpoints/u<update>/`` holds, written together through one temporary
directory renamed into place (a kill leaves the previous checkpoint whole):

- ``policy/`` (or ``policy.<os>/`` per OS with ``--per-os``): a pixel policy checkpoint,
  usable as ``--policy pixel:<dir>`` in ``rollout``, ``evaluate`` and ``finetune``;
- ``trainer.safetensors``: the optimizers' tensors and the torch RNG state;
- ``trainer.json``: the update count, the task cursor, the optimizers' settings and
  the run's config.

Nothing here is a pickle: tensors go through safetensors, the rest through JSON.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import torch
from safetensors.torch import load_file

from cua_bench.errors import CuaBenchError
from cua_bench.io import atomic_directory
from cua_bench.policies.pixel import (
    PixelActorCritic,
    load_checkpoint,
    save_checkpoint,
    write_safetensors,
)

STATE_FORMAT = "cua-bench/finetune-state"
CHECKPOINTS = "checkpoints"
TRAINER_JSON = "trainer.json"
TRAINER_TENSORS = "trainer.safetensors"


def policy_dir_name(group: str) -> str:
    """``policy`` for the unified model, ``policy.<os>`` for a per-OS one."""
    return "policy" if group == "all" else f"policy.{group}"


def checkpoint_path(out: Path, update: int) -> Path:
    return out / CHECKPOINTS / f"u{update:06d}"


def latest_checkpoint(out: Path) -> Path | None:
    """The newest complete checkpoint of a run directory (temporaries are skipped)."""
    root = out / CHECKPOINTS
    if not root.is_dir():
        return None
    done = [p for p in root.glob("u[0-9]*") if (p / TRAINER_JSON).is_file()]
    return max(done, key=lambda p: int(p.name[1:]), default=None)


def _optimizer_tensors(group: str, opt: torch.optim.Optimizer) -> tuple[dict, dict]:
    state = opt.state_dict()
    tensors: dict[str, torch.Tensor] = {}
    scalars: dict[str, dict[str, float]] = {}
    for pid, entry in state["state"].items():
        for key, value in entry.items():
            if isinstance(value, torch.Tensor):
                tensors[f"opt.{group}.{pid}.{key}"] = value.detach().cpu().contiguous()
            else:
                scalars.setdefault(str(pid), {})[key] = value
    return tensors, {"param_groups": state["param_groups"], "scalars": scalars}


def save_state(
    out: Path,
    update: int,
    models: dict[str, PixelActorCritic],
    optimizers: dict[str, torch.optim.Optimizer],
    *,
    cursor: int,
    config: dict[str, Any],
    meta: dict[str, Any],
    keep: int,
) -> Path:
    """Write the checkpoint after ``update`` updates; keep the last ``keep`` + 1."""
    path = checkpoint_path(out, update)
    tensors: dict[str, torch.Tensor] = {"rng.torch": torch.get_rng_state()}
    optim: dict[str, Any] = {}
    for group, opt in optimizers.items():
        part, doc = _optimizer_tensors(group, opt)
        tensors.update(part)
        optim[group] = doc
    body = {
        "format": STATE_FORMAT,
        "update": update,
        "cursor": cursor,
        "groups": sorted(models),
        "optimizers": optim,
        "config": config,
    }
    with atomic_directory(path, overwrite=True) as tmp:
        for group, model in models.items():
            save_checkpoint(tmp / policy_dir_name(group), model, {**meta, "update": update})
        write_safetensors(tensors, tmp / TRAINER_TENSORS)
        (tmp / TRAINER_JSON).write_text(json.dumps(body, indent=2, sort_keys=True) + "\n")
    if keep:
        older = sorted(
            (p for p in (out / CHECKPOINTS).glob("u[0-9]*") if p.is_dir() and p != path),
            key=lambda p: int(p.name[1:]),
        )
        for stale in older[: max(0, len(older) - keep)]:
            shutil.rmtree(stale, ignore_errors=True)
    return path


def load_state(
    path: Path,
    models: dict[str, PixelActorCritic],
    optimizers: dict[str, torch.optim.Optimizer],
) -> dict[str, Any]:
    """Load a checkpoint into ``models`` and ``optimizers`` (built as the run builds
    them) and the torch RNG; returns trainer.json. A damaged one is a clear error."""
    try:
        doc = json.loads((path / TRAINER_JSON).read_text(encoding="utf-8"))
        if doc.get("format") != STATE_FORMAT:
            raise ValueError(f"format {doc.get('format')!r}")
        tensors = load_file(str(path / TRAINER_TENSORS))
    except Exception as err:  # json, OS and safetensors errors alike
        raise CuaBenchError(f"{path}: unreadable training checkpoint ({err})") from None
    if sorted(doc["groups"]) != sorted(models):
        raise CuaBenchError(
            f"{path}: holds models {doc['groups']}, this run trains {sorted(models)}"
        )
    for group, model in models.items():
        saved, _meta, _extra = load_checkpoint(path / policy_dir_name(group))
        model.load_state_dict(saved.state_dict())
        opt_doc = doc["optimizers"][group]
        state: dict[Any, dict[str, Any]] = {}
        prefix = f"opt.{group}."
        for key, value in tensors.items():
            if key.startswith(prefix):
                pid, name = key[len(prefix) :].split(".", 1)
                state.setdefault(int(pid), {})[name] = value
        for pid, extra in opt_doc["scalars"].items():
            state.setdefault(int(pid), {}).update(extra)
        optimizers[group].load_state_dict({"state": state, "param_groups": opt_doc["param_groups"]})
    torch.set_rng_state(tensors["rng.torch"])
    return doc
