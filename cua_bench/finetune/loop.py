"""``cua-bench finetune``: PPO on judged, noise-corrected rewards, in one file that reads
top to bottom (in the manner of cleanrl's ppo.py). DESIGN sections 3 and 4 fix the
choices; the numbered comments in :func:`train` follow them.

One PPO step is one environment step. Each update collects ``episodes_per_update``
episodes on ``num_envs`` environments (the policy runs one batched forward over every
live environment per step, in the learner: environment workers only step), judges each
episode's final frame, turns the verdict into a terminal reward (``--reward``, with
the calibration's rates), runs GAE over environment steps and then the PPO epochs.

Episodes that end in an environment error are dropped from the batch and counted,
never scored 0; a truncated episode is judged like any other and is terminal, its
remaining step budget an input of the critic. An abstention the judge drops leaves
the batch too (counted). ``--per-os`` trains one model per OS on the same stream of
episodes, so the per-OS models together get the environment steps of the unified one.

Everything derives from the seed and the update number (the episodes of update u, their
seeds, the sampling and the minibatch order), so a run killed at any point and resumed
from its last checkpoint ends with the weights of a run that was never interrupted.
"""

from __future__ import annotations

import contextlib
import copy
import dataclasses
import json
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from cua_bench.errors import CuaBenchError
from cua_bench.finetune.config import FinetuneConfig
from cua_bench.finetune.envpool import Ending, SlotSpec
from cua_bench.finetune.metrics import MetricsLog, episode_metrics
from cua_bench.finetune.raypool import make_pool
from cua_bench.finetune.state import latest_checkpoint, load_state, save_state
from cua_bench.finetune.tasks import TaskStream, WorkItem, select_tasks
from cua_bench.policies.pixel import (
    HEADS,
    PixelActorCritic,
    PixelConfig,
    entropy,
    instruction_of,
    load_checkpoint,
    log_prob,
    sample,
    screen_tensor,
    to_action,
    token_ids,
)
from cua_bench.ppo import explained_variance, gae, normalize, ppo_loss, terminal_rewards
from cua_bench.rollout.ray_pool import ray_session
from cua_bench.rollout.supervisor import sigterm_interrupts
from cua_bench.schema import Episode, Step


class TrainInterrupted(CuaBenchError):
    """Ctrl-C or SIGTERM stopped the run; its last checkpoint and logs stay."""

    exit_code = 130


@dataclass
class Collected:
    """One episode of an update, with what PPO needs of each step."""

    item: WorkItem
    group: str
    screens: list[np.ndarray] = field(default_factory=list)
    budget: list[float] = field(default_factory=list)
    picks: list[dict[str, int]] = field(default_factory=list)
    logps: list[float] = field(default_factory=list)
    values: list[float] = field(default_factory=list)
    actions: list[Any] = field(default_factory=list)
    ending: Ending | None = None


@dataclass
class TrainResult:
    run_id: str
    updates: int
    checkpoint: Path | None
    metrics: list[dict[str, Any]]


def _device(cfg: FinetuneConfig) -> torch.device:
    try:
        return torch.device(cfg.device)
    except RuntimeError as err:
        raise CuaBenchError(f"--device {cfg.device}: {err}") from None


def start_models(cfg: FinetuneConfig, groups: list[str]) -> tuple[dict, str]:
    """The starting weights of every group's model, and where they came from."""
    kind, _, path = cfg.policy.partition(":")
    if kind != "pixel":
        raise CuaBenchError(
            f"--policy {cfg.policy!r}: finetune trains pixel or pixel:CHECKPOINT policies"
        )
    if path:
        if not (Path(path) / "config.json").is_file():
            raise CuaBenchError(f"--policy {cfg.policy}: {path} is not a pixel policy checkpoint")
        base, _meta, _extra = load_checkpoint(path)
    else:
        torch.manual_seed(cfg.seed)  # orthogonal init from the run seed
        base = PixelActorCritic(PixelConfig())
    return {g: copy.deepcopy(base) for g in groups}, path or "new"


# ------------------------------------------------------------------ one update's episodes


def collect(
    pool: Any,
    models: dict[str, PixelActorCritic],
    items: list[WorkItem],
    cfg: FinetuneConfig,
    generator: torch.Generator,
    group_of: Callable[[WorkItem], str],
    device: torch.device,
) -> list[Collected]:
    """Run ``items`` on the pool's slots: a free slot starts the next item; every live
    slot acts from one batched forward of its group's model per step."""
    queue = deque(items)
    free = list(range(len(pool)))
    live: dict[int, Collected] = {}
    screens: dict[int, np.ndarray] = {}
    done: list[Collected] = []
    encoded = {}

    def settle(slot: int, reply: Any) -> None:
        ep = live[slot]
        if reply.ending is not None:
            ep.ending = reply.ending
            done.append(live.pop(slot))
            free.append(slot)
        else:
            screens[slot] = reply.screen

    while queue or live:
        starts = {}
        while free and queue:
            slot, item = free.pop(0), queue.popleft()
            live[slot] = Collected(item, group_of(item))
            starts[slot] = ("reset", item.task.model_dump(mode="json"), item.seed, cfg.max_steps)
        for slot, reply in pool.run(starts).items():
            settle(slot, reply)
        if not live:
            continue
        commands = {}
        for group, model in models.items():
            slots = sorted(s for s, ep in live.items() if ep.group == group)
            if not slots:
                continue
            c = model.config
            for s in slots:
                task = live[s].item.task
                if task.task_id not in encoded:
                    encoded[task.task_id] = instruction_of(c, task.instruction)
            small = [screens[s] for s in slots]
            budget = [1.0 - len(live[s].picks) / cfg.max_steps for s in slots]
            inputs = (
                torch.stack([screen_tensor(x) for x in small]).to(device),
                torch.stack(
                    [token_ids(encoded[live[s].item.task.task_id], c.max_tokens) for s in slots]
                ).to(device),
                torch.tensor(budget, dtype=torch.float32, device=device),
            )
            with torch.no_grad():
                logits, values = model(*inputs)
                logits = {k: v.cpu() for k, v in logits.items()}
                picked = sample(logits, generator)
                logp = log_prob(c, logits, picked)
            for row, s in enumerate(slots):
                ep = live[s]
                index = {h: int(picked[h][row]) for h in HEADS}
                enc = encoded[ep.item.task.task_id]
                action = to_action(c, index, enc, cfg.width, cfg.height)
                ep.screens.append(small[row])
                ep.budget.append(budget[row])
                ep.picks.append(index)
                ep.logps.append(float(logp[row]))
                ep.values.append(float(values[row]))
                ep.actions.append(action)
                commands[s] = ("step", action)
        for slot, reply in pool.run(commands).items():
            settle(slot, reply)
    order = {id(item): i for i, item in enumerate(items)}
    return sorted(done, key=lambda ep: order[id(ep.item)])


# ------------------------------------------------------------------ records for the logs


def episode_records(ep: Collected, cfg: FinetuneConfig, run_id: str, env_id: str, update: int):
    end = ep.ending
    assert end is not None
    steps = [
        Step(
            episode_id=ep.item.episode_id,
            index=i,
            screenshot=end.step_pngs[i] if cfg.log_screenshots == "all" else None,
            action=ep.actions[i],
            raw_output=json.dumps(ep.picks[i], sort_keys=True),
            logprob=ep.logps[i],
            value=ep.values[i],
        )
        for i in range(end.steps)
    ]
    episode = Episode(
        episode_id=ep.item.episode_id,
        run_id=run_id,
        task=ep.item.task,
        env_id=env_id,
        env_config=end.env_config,
        policy_id="pixel",
        policy_config={"policy": cfg.policy, "update": update, "model": ep.group},
        seed=ep.item.seed,
        max_steps=cfg.max_steps,
        num_steps=end.steps,
        final_screenshot=end.final_png if cfg.log_screenshots != "none" else None,
        outcome=end.outcome,
        error=end.error,
        success=end.success if end.outcome != "error" else None,
        success_detail=end.success_detail,
        checks_passed=end.checks_passed,
        checks_total=end.checks_total,
        success_visible=end.success_visible,
        started_at=end.started_at,
        ended_at=end.ended_at,
    )
    return episode, steps


# ------------------------------------------------------------------ the run


def train(
    cfg: FinetuneConfig,
    *,
    resume: bool = False,
    on_start: Callable[[dict[str, Any]], None] | None = None,
    on_update: Callable[[dict[str, Any]], None] | None = None,
) -> TrainResult:
    """Train as ``cfg`` says (see the module docstring); ``resume`` continues the run
    in ``cfg.out`` from its last checkpoint."""
    from cua_bench.finetune.run_dir import RunDirectory

    device = _device(cfg)
    # 1. Tasks: the split, filtered to what the environment supports (counts reported).
    tasks, counts = select_tasks(cfg)
    stream = TaskStream(tasks, cfg.seed, cfg.seeds_per_task)
    # 2. Judge, calibration and the reward they give (refusing another judge's rates).
    judge, rewarder = make_judge_and_rewarder(cfg)
    # 3. Models: one, or one per OS, all from the same start; the frozen start is the
    #    KL reference when --kl-coef is set.
    groups = sorted({t.os for t in tasks}) if cfg.per_os else ["all"]
    models, source = start_models(cfg, groups)
    models = {g: m.to(device).train() for g, m in models.items()}
    reference = {g: copy.deepcopy(m).eval() for g, m in models.items()} if cfg.kl_coef else {}
    optimizers = {
        g: torch.optim.Adam(m.parameters(), lr=cfg.lr, eps=1e-5) for g, m in models.items()
    }
    # 4. The run directory: lock, manifest (refusing a resume with another config),
    #    recovery of a killed run's logs, the checkpoint to start from.
    run = RunDirectory(cfg, judge_id=judge.judge_id(), rewarder=rewarder, source=source)
    start = 0
    # --ray connects before anything is written, so a wrong address leaves no run behind
    on_ray = ray_session(cfg.ray, max(1, cfg.workers)) if cfg.ray else contextlib.nullcontext()
    with on_ray, run.open(resume=resume):
        if resume and (ckpt := latest_checkpoint(run.out)) is not None:
            start = load_state(ckpt, models, optimizers)["update"]
        rewarder = dataclasses.replace(rewarder, run_id=run.run_id)
        if on_start is not None:
            on_start({**counts, "run_id": run.run_id, "start_update": start, "groups": groups})
        judge_frames = getattr(judge, "frames", 1) if judge.needs_frames else 0
        keep = -1 if cfg.log_screenshots == "all" else max(0, judge_frames - 1)
        spec = SlotSpec(cfg.env, {"width": cfg.width, "height": cfg.height},
                        (models[groups[0]].config.width, models[groups[0]].config.height),
                        keep_frames=keep)  # fmt: skip
        restore = sigterm_interrupts()  # SIGTERM stops the run like Ctrl-C
        rows: list[dict[str, Any]] = []
        number = start
        pool = metrics_log = None
        try:
            # inside the try: a Ctrl-C while the workers start is an interrupted run too
            metrics_log = MetricsLog(run.out, start)
            pool = make_pool(
                spec, cfg.num_envs, cfg.workers, timeout=cfg.worker_timeout, ray=cfg.ray
            )
            # Updates are numbered from 1; checkpoint u<N> holds the weights after N.
            for number in range(start + 1, cfg.updates + 1):
                row = one_update(
                    number, cfg, stream, pool, models, reference, optimizers, judge,
                    rewarder, run, device, judge_frames,
                )  # fmt: skip
                metrics_log.write(row)
                rows.append(row)
                if number == cfg.updates or (
                    cfg.checkpoint_every and number % cfg.checkpoint_every == 0
                ):
                    save_state(
                        run.out, number, models, optimizers,
                        cursor=stream.cursor(number, cfg.episodes_per_update),
                        config=cfg.to_json(), meta=run.checkpoint_meta(), keep=cfg.keep_checkpoints,
                    )  # fmt: skip
                if on_update is not None:
                    on_update(row)
        except KeyboardInterrupt:
            ckpt = latest_checkpoint(run.out)
            where = ckpt.name if ckpt else "none yet"
            when = f"during update {number}" if number > start else f"before update {start + 1}"
            raise TrainInterrupted(
                f"interrupted {when}; last checkpoint: {where}; continue with --resume"
            ) from None
        except OSError as err:
            full = "No space left" in str(err) or "quota" in str(err)
            hint = (
                "free some space, then continue with --resume" if full else "continue with --resume"
            )
            raise CuaBenchError(f"{err}; {hint}") from None
        finally:
            restore()
            if pool is not None:
                pool.close()
            if metrics_log is not None:
                metrics_log.close()
            run.close_writer()
    return TrainResult(run.run_id, cfg.updates, latest_checkpoint(run.out), rows)


def make_judge_and_rewarder(cfg: FinetuneConfig) -> tuple[Any, Any]:
    from cua_bench.calibrate import Calibration
    from cua_bench.judges import make_judge
    from cua_bench.rewards import Rewarder

    judge = make_judge(cfg.judge, cfg.judge_arg, device=_judge_device(cfg))
    calibration = Calibration.load(cfg.calibration) if cfg.calibration else None
    rewarder = Rewarder.make(
        cfg.reward, judge_id=judge.judge_id(), calibration=calibration, rates_at=cfg.rates_at
    )
    return judge, rewarder


def _judge_device(cfg: FinetuneConfig) -> str | None:
    """The learner's device for a judge that runs a model (the hf judge); None for the
    others, which take no device."""
    from cua_bench.judges.registry import _JUDGES

    cls = _JUDGES.get(cfg.judge)
    names = {p.name for p in getattr(cls, "params", ())}
    return cfg.device if "device" in names and cfg.device != "cpu" else None


def one_update(
    number: int,
    cfg: FinetuneConfig,
    stream: Any,
    pool: Any,
    models: dict[str, PixelActorCritic],
    reference: dict[str, PixelActorCritic],
    optimizers: dict[str, torch.optim.Optimizer],
    judge: Any,
    rewarder: Any,
    run: Any,
    device: torch.device,
    judge_frames: int,
) -> dict[str, Any]:
    """Update ``number`` (from 1): collect, judge, reward, then PPO on every group's
    steps; returns the update's metrics."""
    from cua_bench.judges import JudgeInput, verdict_rows
    from cua_bench.tasks.generate import stable_seed

    t0 = time.perf_counter()
    # 5. Learning rate, linearly annealed over the run.
    lr = cfg.lr * (1.0 - (number - 1) / cfg.updates) if cfg.anneal_lr else cfg.lr
    for opt in optimizers.values():
        for pg in opt.param_groups:
            pg["lr"] = lr
    # 6. Collect this update's episodes (ids <run_id>/u<number>/<task_id>#<k>).
    items = stream.items(number, cfg.episodes_per_update, run.manifest)
    sampler = torch.Generator().manual_seed(stable_seed(cfg.seed, "sample", number) % 2**63)
    group_of = (lambda it: it.task.os) if cfg.per_os else (lambda it: "all")
    episodes = collect(pool, models, items, cfg, sampler, group_of, device)
    collect_s = time.perf_counter() - t0
    env_steps = sum(ep.ending.steps for ep in episodes)
    # 7. Environment errors leave the batch (counted); the rest are judged on their
    #    final frame (and the frames before it for a multi-frame judge).
    errors = [ep for ep in episodes if ep.ending.outcome == "error"]
    scored = [ep for ep in episodes if ep.ending.outcome != "error" and ep.ending.steps > 0]
    inputs = [
        JudgeInput(
            episode_id=ep.item.episode_id,
            instruction=ep.item.task.instruction,
            os=ep.item.task.os,
            frames=_frames(ep.ending, judge_frames),
            app=ep.item.task.app,
            success=ep.ending.success,
            checks_passed=ep.ending.checks_passed,
            checks_total=ep.ending.checks_total,
        )
        for ep in scored
    ]
    verdicts = verdict_rows(judge, inputs, judge.judge(inputs)) if inputs else []
    # 8. Terminal rewards from the verdicts (an abstention the judge drops: no reward).
    rewards = []
    for ep, verdict in zip(scored, verdicts, strict=True):
        t = ep.item.task
        fields = {
            "episode_id": ep.item.episode_id, "os": t.os, "app": t.app,
            "category": t.category, "template_id": t.template_id,
            "success_visible": ep.ending.success_visible, "success": ep.ending.success,
        }  # fmt: skip
        rewards.append(rewarder.reward(fields, verdict))
    run.log_update(
        [episode_records(ep, cfg, run.run_id, run.env_id, number) for ep in episodes],
        verdicts,
        [r for r in rewards if r is not None],
    )
    batch = [(ep, r) for ep, r in zip(scored, rewards, strict=True) if r is not None]
    row: dict[str, Any] = {
        "update": number,
        "lr": lr,
        "episodes": len(episodes),
        "env_steps": env_steps,
        "env_steps_per_s": env_steps / max(collect_s, 1e-9),
        "dropped_errors": len(errors),
        "dropped_abstentions": len(scored) - len(batch),
    }
    summary = [
        {
            "success": ep.ending.success, "verdict": v.verdict, "outcome": ep.ending.outcome,
            "steps": ep.ending.steps, "reward": r.reward if r else None,
            "raw_reward": r.raw_reward if r else None, "os": ep.item.task.os,
        }
        for ep, v, r in zip(scored, verdicts, rewards, strict=True)
    ]  # fmt: skip
    row.update(episode_metrics([s for s in summary if s["reward"] is not None]))
    for os_name in sorted({s["os"] for s in summary}):
        part = [s for s in summary if s["os"] == os_name and s["reward"] is not None]
        row[f"true_success.{os_name}"] = episode_metrics(part)["true_success"]
    # 9. PPO, per model, on its own episodes.
    losses: list[dict[str, float]] = []
    for group, model in models.items():
        mine = [(ep, r) for ep, r in batch if ep.group == group]
        row[f"steps.{group}"] = sum(len(ep.picks) for ep, _ in mine)
        if mine:
            losses.append(
                ppo_update(
                    number, cfg, model, reference.get(group), optimizers[group], mine, device
                )
            )
    for key in ("policy_loss", "value_loss", "entropy", "kl_ref", "approx_kl",
                "clip_fraction", "explained_variance", "epochs_run"):  # fmt: skip
        vals = [lo[key] for lo in losses if key in lo]
        row[key] = sum(vals) / len(vals) if vals else float("nan")
    row["update_s"] = time.perf_counter() - t0
    return row


def _frames(end: Ending, judge_frames: int) -> list[bytes]:
    if judge_frames == 0 or end.final_png is None:
        return []
    before = [f for f in end.step_pngs[-(judge_frames - 1) :] if f] if judge_frames > 1 else []
    return [*before, end.final_png]


def ppo_update(
    number: int,
    cfg: FinetuneConfig,
    model: PixelActorCritic,
    ref: PixelActorCritic | None,
    opt: torch.optim.Optimizer,
    batch: list[tuple[Collected, Any]],
    device: torch.device,
) -> dict[str, float]:
    """GAE over environment steps, normalization, then the PPO epochs on one model."""
    from cua_bench.tasks.generate import stable_seed

    c = model.config
    eps = [ep for ep, _ in batch]
    lengths = [len(ep.picks) for ep in eps]
    # 10. Terminal rewards, scaled by --return-norm (per OS stratum or over the batch),
    #     on each episode's last transition: the return from s_0 is gamma^(T-1) r.
    per_episode = torch.tensor([r.reward for _, r in batch], dtype=torch.float32)
    strata_ep = [ep.item.task.os for ep in eps]
    scaled = normalize(per_episode, cfg.return_norm, strata_ep, center=False, min_steps=2)
    rewards = terminal_rewards(scaled.tolist(), lengths)
    old_values = torch.tensor([v for ep in eps for v in ep.values])
    old_logp = torch.tensor([lp for ep in eps for lp in ep.logps])
    advantages, returns = gae(rewards, old_values, lengths, gamma=cfg.gamma, lam=cfg.gae_lambda)
    strata = [s for s, n in zip(strata_ep, lengths, strict=True) for _ in range(n)]
    # 11. Advantages normalized over the whole batch (or per OS stratum), once.
    advantages = normalize(advantages, cfg.adv_norm, strata)
    screens, tokens, budget, picks = training_inputs(c, eps)
    n = len(old_logp)
    shuffle = torch.Generator().manual_seed(stable_seed(cfg.seed, "minibatch", number) % 2**63)
    stats: dict[str, list[float]] = {}
    epochs_run = 0
    for _epoch in range(cfg.epochs):
        epochs_run += 1
        order = torch.randperm(n, generator=shuffle)
        epoch_kl = []
        for lo in range(0, n, cfg.minibatch_size):
            idx = order[lo : lo + cfg.minibatch_size]
            x = screens[idx].permute(0, 3, 1, 2).float().div_(255.0).to(device)
            logits, values = model(x, tokens[idx].to(device), budget[idx].to(device))
            mb_picks = {h: v[idx].to(device) for h, v in picks.items()}
            new_logp = log_prob(c, logits, mb_picks)
            ref_logp = None
            if ref is not None:
                with torch.no_grad():
                    ref_logits, _ = ref(x, tokens[idx].to(device), budget[idx].to(device))
                    ref_logp = log_prob(c, ref_logits, mb_picks)
            terms = ppo_loss(
                new_logp, old_logp[idx].to(device), advantages[idx].to(device), values,
                old_values[idx].to(device), returns[idx].to(device), entropy(c, logits),
                clip=cfg.clip, value_clip=cfg.value_clip or None, value_coef=cfg.value_coef,
                entropy_coef=cfg.entropy_coef, ref_logp=ref_logp, kl_coef=cfg.kl_coef,
            )  # fmt: skip
            opt.zero_grad()
            terms.loss.backward()
            if cfg.max_grad_norm:
                torch.nn.utils.clip_grad_norm_(model.parameters(), cfg.max_grad_norm)
            opt.step()
            epoch_kl.append(terms.approx_kl)
            for key in ("policy_loss", "value_loss", "entropy", "kl_ref", "approx_kl",
                        "clip_fraction"):  # fmt: skip
                stats.setdefault(key, []).append(getattr(terms, key))
        # 12. Optional early stop of the epochs once the policy moved too far.
        if cfg.target_kl and sum(epoch_kl) / len(epoch_kl) > cfg.target_kl:
            break
    out = {k: sum(v) / len(v) for k, v in stats.items()}
    out["explained_variance"] = explained_variance(old_values, returns)
    out["epochs_run"] = float(epochs_run)
    return out


def training_inputs(c: PixelConfig, eps: list[Collected]) -> tuple[torch.Tensor, ...]:
    """The flat batch of every step of ``eps``: screens (N, h, w, 3) uint8, token ids,
    budget left and the picked head indices, as the rollout saw them."""
    lengths = torch.tensor([len(ep.picks) for ep in eps])
    screens = torch.from_numpy(np.stack([x for ep in eps for x in ep.screens]))
    tokens = torch.stack(
        [token_ids(instruction_of(c, ep.item.task.instruction), c.max_tokens) for ep in eps]
    ).repeat_interleave(lengths, dim=0)
    budget = torch.tensor([b for ep in eps for b in ep.budget])
    picks = {h: torch.tensor([p[h] for ep in eps for p in ep.picks]) for h in HEADS}
    return screens, tokens, budget, picks


__all__ = [
    "Collected",
    "TrainInterrupted",
    "TrainResult",
    "collect",
    "train",
    "training_inputs",
]
