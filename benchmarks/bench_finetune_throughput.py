"""Benchmark: training throughput of `cua-bench finetune` (environment steps per second,
collection alone and whole updates with PPO) against `rollout` of the same pixel policy
on the same tasks, screen and step budget, in one run.

The trainer steps ``--num-envs`` environments together and runs one batched forward per
step; a rollout worker runs one episode at a time with a forward per step. Both log
every episode (the trainer also judges and rewards it).

    python benchmarks/bench_finetune_throughput.py [--updates 5] [--num-envs 16] [--workers 0]
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

from rich.console import Console
from rich.table import Table

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

import learning  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--updates", type=int, default=5)
    ap.add_argument("--num-envs", type=int, default=16)
    ap.add_argument("--episodes-per-update", type=int, default=32)
    ap.add_argument("--workers", type=int, default=0)
    ap.add_argument("--os", default="macos")
    args = ap.parse_args()
    import torch

    from cua_bench.finetune import train
    from cua_bench.policies.pixel import PixelActorCritic, PixelConfig, save_checkpoint
    from cua_bench.rollout import RolloutConfig, run_rollout
    from cua_bench.splits import read_tasks

    oses = args.os.split(",")
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        tasks_dir = learning.build_tasks(root)
        torch.manual_seed(0)
        save_checkpoint(root / "ckpt", PixelActorCritic(PixelConfig()))
        cfg = learning.config(
            tasks_dir, root / "ckpt", root / "run", os=oses, updates=args.updates,
            num_envs=args.num_envs, episodes_per_update=args.episodes_per_update,
            workers=args.workers, reward="ground-truth",
        )  # fmt: skip
        t0 = time.perf_counter()
        rows = train(cfg).metrics
        train_s = time.perf_counter() - t0
        steps = sum(r["env_steps"] for r in rows)
        collect_s = sum(r["env_steps"] / r["env_steps_per_s"] for r in rows)
        update_s = sum(r["update_s"] for r in rows)
        names = {t.split("/")[1] for t in learning.TEMPLATES}
        tasks = [
            t for t in read_tasks(tasks_dir, "rl_train")
            if t.os in oses and t.template_id in names
        ]  # fmt: skip
        per_task = max(1, steps // (8 * len(tasks)))
        rcfg = RolloutConfig(
            out=str(root / "rollout"), env="sim", env_kwargs=dict(learning.SCREEN),
            policy=f"pixel:{root / 'ckpt'}", max_steps=8,
        )  # fmt: skip
        t1 = time.perf_counter()
        result = run_rollout(tasks, rcfg, episodes_per_task=per_task, seed=0)
        roll_s = time.perf_counter() - t1
        roll_steps = sum(e.steps for e in result.episodes)
    table = Table(title=f"env steps/s, pixel policy, 640x400, {args.os}")
    table.add_column("what")
    table.add_column("steps", justify="right")
    table.add_column("seconds", justify="right")
    table.add_column("steps/s", justify="right")
    table.add_row(f"finetune: collection ({args.num_envs} envs, workers {args.workers})",
                  str(steps), f"{collect_s:.1f}", f"{steps / collect_s:.1f}")  # fmt: skip
    table.add_row("finetune: whole updates (collect, judge, log, PPO)",
                  str(steps), f"{update_s:.1f}", f"{steps / update_s:.1f}")  # fmt: skip
    table.add_row("finetune: the command (startup included)",
                  str(steps), f"{train_s:.1f}", f"{steps / train_s:.1f}")  # fmt: skip
    table.add_row("rollout --policy pixel:CKPT (1 worker)",
                  str(roll_steps), f"{roll_s:.1f}", f"{roll_steps / roll_s:.1f}")  # fmt: skip
    Console().print(table)


if __name__ == "__main__":
    main()
