"""Synthetic calibration logs: episodes over OSes, apps and tasks with known truth, judged
by the real `simulated` judge through the code `cua-bench judge` runs."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from cua_bench.logs import LogReader, LogWriter
from cua_bench.schema import Episode

from logfixtures import TASK

OSES = ("macos", "windows", "linux")
APPS = ("notes", "calculator")


def write_calibration_logs(
    root: Path,
    *,
    tasks_per_app: int = 40,
    episodes_per_task: int = 3,
    success_rate: float = 0.5,
    split: str = "calibration",
    seed: int = 0,
    oses: tuple[str, ...] = OSES,
    apps: tuple[str, ...] = APPS,
) -> int:
    """Episodes with ground truth (a per-task success probability); returns how many."""
    rng = np.random.default_rng(seed)
    n = 0
    with LogWriter(root) as w:
        for os_name in oses:
            for app in apps:
                for t in range(tasks_per_app):
                    p = rng.beta(2, 2) if success_rate is None else success_rate
                    task = TASK.model_copy(
                        update={
                            "task_id": f"{os_name}.{app}.t{t}",
                            "logical_task_id": f"{app}.t{t}",
                            "os": os_name,
                            "app": app,
                            "category": "office",
                            "split": split,
                        }
                    )
                    for k in range(episodes_per_task):
                        ok = bool(rng.random() < p)
                        ep = Episode(
                            episode_id=f"{task.task_id}#{k}",
                            task=task,
                            env_id="cua-bench/sim-v0",
                            policy_id="oracle",
                            seed=k,
                            num_steps=0,
                            outcome="finished",
                            success=ok,
                            success_visible=True,
                            checks_passed=2 if ok else 1,
                            checks_total=2,
                        )
                        w.write_episode(ep, [])
                        n += 1
    return n


def judge_logs(root: Path, args: list[str], *, seed: int = 1, split: str = "any") -> str:
    """Judge every episode with the simulated judge; returns its judge id."""
    from cua_bench.cli.judge import judge_batch, plan_episodes
    from cua_bench.judges import make_judge

    judge = make_judge("simulated", args, seed=seed)
    plan = plan_episodes(LogReader(root), judge.judge_id(), split)
    for lo in range(0, len(plan["todo"]), 500):
        judge_batch(root, judge, judge.judge_id(), plan["todo"][lo : lo + 500], {})
    return judge.judge_id()
