"""``cua-bench pretrain``: behaviour cloning of the pixel policy on oracle trajectories,
an imperfect starting policy for PPO (the analogue of the paper's zero-shot UI-TARS).

Only episodes of ``rl_train`` tasks are used: episodes of other splits are refused and
counted by split, so neither calibration nor test tasks leak into the start. Of those,
only successful episodes are cloned (a failed oracle run is not a demonstration), and a
step the pixel policy cannot express (a drag, text that is no span of the instruction)
is skipped and counted. The loss is the negative log-likelihood of the demonstrated
action under the factorized action distribution; the critic is not trained here.
"""

from __future__ import annotations

import math
import time
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from cua_bench.errors import CuaBenchError, first_line
from cua_bench.policies.pixel import (
    HEADS,
    PixelActorCritic,
    PixelConfig,
    downscale,
    from_action,
    instruction_of,
    log_prob,
    save_checkpoint,
    token_ids,
)
from cua_bench.schema import Action
from cua_bench.screenshots import decode_screenshot

TRAIN_SPLIT = "rl_train"


@dataclass
class Demonstrations:
    """Encoded (screen, instruction, budget) -> action examples, and what was left out."""

    screens: torch.Tensor  # (N, 3, H, W) uint8
    tokens: torch.Tensor  # (N, L) long
    budget: torch.Tensor  # (N,) float
    actions: dict[str, torch.Tensor]  # head -> (N,) long
    episodes: int
    refused_by_split: dict[str, int] = field(default_factory=dict)
    unsuccessful: int = 0
    inexpressible_steps: int = 0


def _rgb(frame: bytes) -> np.ndarray:
    return np.asarray(decode_screenshot(frame))


def load_demonstrations(logs: Path, config: PixelConfig) -> Demonstrations:
    """The successful rl_train episodes of ``logs`` as cloning examples."""
    from cua_bench.logs import LogReader

    reader = LogReader(logs)
    rows = reader.summaries(with_screenshot=False, with_verdicts=False).to_pylist()
    table = reader.episodes_table(["episode_id", "max_steps"])
    budgets = dict(
        zip(
            table.column("episode_id").to_pylist(),
            table.column("max_steps").to_pylist(),
            strict=True,
        )
    )
    refused: Counter[str] = Counter()
    keep: dict[str, dict[str, Any]] = {}
    unsuccessful = 0
    for r in rows:
        if r["split"] != TRAIN_SPLIT:
            refused[r["split"] or "none"] += 1
        elif r["success"] is not True:
            unsuccessful += 1
        else:
            keep[r["episode_id"]] = r
    steps = reader.steps_table(["episode_id", "index", "screenshot", "action"])
    screens, tokens, budget, picks = [], [], [], []
    skipped = 0
    for eid, index, shot, action in zip(
        *(steps.column(c).to_pylist() for c in ("episode_id", "index", "screenshot", "action")),
        strict=True,
    ):
        row = keep.get(eid)
        png = shot.get("bytes") if isinstance(shot, dict) else shot  # the Image feature
        if row is None or not png:
            continue
        try:
            rgb = _rgb(png)
            step_action = Action(**action)
        except (OSError, ValueError, TypeError) as err:  # PIL's and pydantic's errors
            first = first_line(err)
            raise CuaBenchError(
                f"--logs {logs}: episode {eid}, step {index}: unreadable step ({first})"
            ) from None
        enc = instruction_of(config, row["instruction"])
        picked = from_action(config, step_action, enc, rgb.shape[1], rgb.shape[0])
        if picked is None:
            skipped += 1
            continue
        small = downscale(rgb, config.width, config.height)
        screens.append(torch.from_numpy(small.copy()).permute(2, 0, 1))
        tokens.append(token_ids(enc, config.max_tokens))
        max_steps = budgets.get(eid)
        budget.append(1.0 - index / max_steps if max_steps else 1.0)
        picks.append(picked)
    if not picks:
        by_split = ", ".join(f"{k} {v}" for k, v in sorted(refused.items())) or "none"
        raise CuaBenchError(
            f"--logs {logs}: no successful {TRAIN_SPLIT} step to clone (episodes of other "
            f"splits refused: {by_split}; unsuccessful {TRAIN_SPLIT} episodes: {unsuccessful})"
        )
    return Demonstrations(
        screens=torch.stack(screens),
        tokens=torch.stack(tokens),
        budget=torch.tensor(budget, dtype=torch.float32),
        actions={h: torch.tensor([p[h] for p in picks], dtype=torch.long) for h in HEADS},
        episodes=len({e for e in steps.column("episode_id").to_pylist() if e in keep}),
        refused_by_split=dict(sorted(refused.items())),
        unsuccessful=unsuccessful,
        inexpressible_steps=skipped,
    )


@dataclass(frozen=True)
class PretrainResult:
    episodes: int
    steps: int
    losses: list[float]
    kind_accuracy: float
    seconds: float
    demonstrations: Demonstrations


def pretrain(
    logs: Path,
    out: Path,
    *,
    epochs: int = 30,
    batch_size: int = 16,
    lr: float = 1e-3,
    max_grad_norm: float = 5.0,
    seed: int = 0,
    config: PixelConfig | None = None,
    overwrite: bool = False,
    progress: Any = None,
) -> PretrainResult:
    """Clone the demonstrations of ``logs`` into a new pixel policy saved at ``out``."""
    config = config or PixelConfig()
    if out.exists() and not overwrite:
        raise CuaBenchError(f"--out {out} already exists; pass --overwrite to replace it")
    demos = load_demonstrations(logs, config)
    torch.manual_seed(seed)
    model = PixelActorCritic(config)
    opt = torch.optim.Adam(model.parameters(), lr=lr, eps=1e-5)
    gen = torch.Generator().manual_seed(seed)
    n = demos.budget.shape[0]
    losses = []
    start = time.perf_counter()
    model.train()
    for _epoch in range(epochs):
        order = torch.randperm(n, generator=gen)
        total = 0.0
        for lo in range(0, n, batch_size):
            idx = order[lo : lo + batch_size]
            logits, _ = model(
                demos.screens[idx].float() / 255.0, demos.tokens[idx], demos.budget[idx]
            )
            loss = -log_prob(config, logits, {h: v[idx] for h, v in demos.actions.items()}).mean()
            opt.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), max_grad_norm)
            opt.step()
            total += loss.item() * len(idx)
        losses.append(total / n)
        if progress is not None:
            progress(losses[-1])
    model.eval()
    with torch.no_grad():
        logits, _ = model(demos.screens.float() / 255.0, demos.tokens, demos.budget)
        accuracy = (logits["kind"].argmax(-1) == demos.actions["kind"]).float().mean().item()
    meta = {
        "trained_by": "cua-bench pretrain",
        "logs": str(logs),
        "episodes": demos.episodes,
        "steps": n,
        "epochs": epochs,
        "batch_size": batch_size,
        "lr": lr,
        "seed": seed,
        "final_loss": losses[-1] if losses else math.nan,
        "refused_by_split": demos.refused_by_split,
    }
    save_checkpoint(out, model, meta, overwrite=overwrite)
    return PretrainResult(demos.episodes, n, losses, accuracy, time.perf_counter() - start, demos)
