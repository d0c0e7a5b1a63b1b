"""Benchmark: does PPO teach the pixel policy the must-learn tasks, and how fast?

The sim's ``calculator/switch_mode`` and ``reminders/complete_reminder`` rl_train tasks
(distractors on, the looks given by ``--os``), from an imperfect start cloned from a few
oracle episodes (``cua-bench pretrain``), trained twice side by side on the same
episodes' seeds: with the ``ground-truth`` reward, and with the ``simulated`` judge at
the paper's macOS rates (e+ 0.174, e- 0.125) and the ``corrected`` reward from a
calibration of those rates. It prints true success per update for both, the first
update to reach ``--target``, and the seconds each run took.

``--seeds-per-task`` 0 gives every episode a new seed (a new arrangement of windows,
notifications and list contents); N > 0 draws each task's episodes from N fixed start
states, as benchmarks with one snapshot per task do.

    python benchmarks/bench_pixel_learning.py                      # the issue's setting
    python benchmarks/bench_pixel_learning.py --os macos --seeds-per-task 1 --tasks-per-template 1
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
    ap.add_argument("--os", default="macos,windows,linux")
    ap.add_argument("--updates", type=int, default=40)
    ap.add_argument("--seeds-per-task", type=int, default=0)
    ap.add_argument("--tasks-per-template", type=int, default=0)
    ap.add_argument("--demos-per-task", type=int, default=15)
    ap.add_argument("--pretrain-epochs", type=int, default=10)
    ap.add_argument("--lr", type=float, default=5e-4)
    ap.add_argument("--target", type=float, default=0.9)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()
    import torch

    from cua_bench.finetune import train

    torch.set_num_threads(2)
    oses = args.os.split(",")
    console = Console()
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        t0 = time.perf_counter()
        tasks = learning.build_tasks(root)
        start = learning.weak_start(
            root, tasks, oses, demos_per_task=args.demos_per_task,
            epochs=args.pretrain_epochs, seed=args.seed,
        )  # fmt: skip
        calibration = learning.typed_calibration(root)
        console.print(f"setup (splits, oracle demos, pretrain): {time.perf_counter() - t0:.1f} s")
        runs = {
            "ground-truth": {"reward": "ground-truth"},
            "simulated judge, corrected": {
                "reward": "corrected",
                "judge": "simulated",
                "judge_arg": list(learning.MACOS_RATES),
                "calibration": str(calibration),
            },
        }
        curves, seconds, last = {}, {}, {}
        for name, kw in runs.items():
            cfg = learning.config(
                tasks, start, root / name.replace(" ", "_").replace(",", ""), os=oses,
                updates=args.updates, seeds_per_task=args.seeds_per_task,
                tasks_per_template=args.tasks_per_template, seed=args.seed, lr=args.lr, **kw,
            )  # fmt: skip
            t1 = time.perf_counter()
            result = train(cfg)
            seconds[name] = time.perf_counter() - t1
            curves[name] = [row["true_success"] for row in result.metrics]
            last[name] = per_template(Path(cfg.out) / "logs", args.updates - 9)
            console.print(f"{name}: {seconds[name]:.1f} s")
    table = Table(title=f"true success per update ({args.os}; seeds/task {args.seeds_per_task})")
    table.add_column("update", justify="right")
    for name in curves:
        table.add_column(name, justify="right")
    for i in range(args.updates):
        if i < 3 or (i + 1) % 5 == 0 or i == args.updates - 1:
            table.add_row(str(i + 1), *(f"{curves[n][i]:.3f}" for n in curves))
    console.print(table)
    for name, rates in last.items():
        text = ", ".join(f"{t} {v:.2f}" for t, v in sorted(rates.items()))
        console.print(f"{name}: true success per template over the last 10 updates: {text}")
    for name, curve in curves.items():
        reached = next((i + 1 for i, v in enumerate(curve) if v >= args.target), None)
        best = max(curve)
        console.print(
            f"{name}: start {curve[0]:.3f}, best {best:.3f}, last 5 mean "
            f"{sum(curve[-5:]) / len(curve[-5:]):.3f}, first update >= {args.target}: "
            f"{reached or 'never'}, {seconds[name]:.0f} s"
        )


def per_template(logs: Path, first_update: int) -> dict[str, float]:
    """True success per template of the episodes of updates >= ``first_update``."""
    from cua_bench.logs import LogReader

    rows = LogReader(logs).episodes_table(["episode_id", "task", "success"]).to_pylist()
    hits: dict[str, list[bool]] = {}
    for row in rows:
        update = int(row["episode_id"].split("/u")[1].split("/")[0])
        if update >= first_update:
            hits.setdefault(row["task"]["template_id"], []).append(bool(row["success"]))
    return {t: sum(v) / len(v) for t, v in hits.items()}


if __name__ == "__main__":
    main()
