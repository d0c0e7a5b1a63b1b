"""Benchmark: the simulated desktop's speed.

1. Environment steps per second per core with rendering at 1280x800 (and 1920x1080):
   the oracle policy on tasks of every supported app, each step returning a fresh
   screenshot array, timed in CPU seconds of this process (and wall seconds beside).
   Target: at least 200 at 1280x800.
2. PNG encoding of those frames, measured separately (rollouts pay it per step).
3. The README's calibration rollout (``rollout --split calibration --policy oracle
   --epsilon 0.3 --max-steps 15``, every step logged, success_visible computed per
   task) on an even spread of ``--episodes`` of its tasks, with 1 and 2 worker
   processes, in PNG (the format before issue 20) and the default format, side by side.
   Target: 2 workers at least 1.7x one worker on 2 cores.

    python benchmarks/bench_sim.py [--tasks-per-app 12] [--episodes 240]
"""

from __future__ import annotations

import argparse
import multiprocessing as mp
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor

from rich.console import Console
from rich.table import Table

from cua_bench.envs.sim import SUPPORTED_APPS, SimDesktopEnv
from cua_bench.policies import make_policy
from cua_bench.resources import default_catalog_dir
from cua_bench.rollout import RolloutConfig, png_bytes, run_rollout
from cua_bench.screenshots import DEFAULT_SCREENSHOT_FORMAT
from cua_bench.splits import build_splits, read_tasks
from cua_bench.tasks import generate_tasks, load_catalog

TARGET_STEPS = 200
TARGET_SCALING = 1.7


def step_rate(tasks, width: int, height: int) -> tuple[float, float, int, list]:
    """(steps per CPU second, steps per wall second, steps, some frames).

    Per core means per CPU second of this process (``time.process_time``): on a shared
    machine, wall time also counts the time other tenants held the core.
    """
    env = SimDesktopEnv(width=width, height=height)
    frames, steps, cpu, wall = [], 0, 0.0, 0.0
    for i, task in enumerate(tasks):
        obs, _ = env.reset(seed=i, options={"task": task})
        policy = make_policy("oracle")
        policy.reset(task, env, i)
        for _ in range(60):
            action = policy.act(obs).action
            c0, w0 = time.process_time(), time.perf_counter()
            obs, _, terminated, truncated, _ = env.step(action)
            cpu += time.process_time() - c0
            wall += time.perf_counter() - w0
            steps += 1
            if len(frames) < 200:
                frames.append(obs["screenshot"])
            if terminated or truncated:
                break
    return steps / cpu, steps / wall, steps, frames


def png_rate(frames) -> tuple[float, float]:
    t0 = time.perf_counter()
    sizes = [len(png_bytes(f)) for f in frames]
    dt = time.perf_counter() - t0
    return len(frames) / dt, sum(sizes) / len(sizes) / 1024


def calibration_rollout(tmp: str, fmt: str, workers: int, episodes: int) -> tuple[int, int, float]:
    """(episodes, logged steps, seconds) of the README's calibration rollout on an even
    spread of ``episodes`` of its tasks."""
    calib = read_tasks(f"{tmp}/tasks", "calibration")
    tasks = calib[:: max(1, len(calib) // episodes)][:episodes]
    cfg = RolloutConfig(out=f"{tmp}/logs-{fmt}-{workers}", policy="oracle", epsilon=0.3,
                        max_steps=15, screenshot_format=fmt)  # fmt: skip
    summary = run_rollout(tasks, cfg, workers=workers)
    return len(summary.episodes), sum(e.steps for e in summary.episodes), summary.seconds


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks-per-app", type=int, default=12)
    parser.add_argument("--episodes", type=int, default=240)
    parser.add_argument(
        "--repeat", type=int, default=3, help="runs of the step measurement; the best is shown"
    )
    args = parser.parse_args()
    catalog = load_catalog(default_catalog_dir())
    tasks = []
    for app in sorted(SUPPORTED_APPS):
        tasks += generate_tasks(catalog, apps=[app])[:: max(1, 180 // args.tasks_per_app)][
            : args.tasks_per_app
        ]

    console = Console()
    table = Table(
        title=f"sim-v0 on one core, oracle on {len(tasks)} tasks of {len(SUPPORTED_APPS)} app(s)"
    )
    table.add_column("measure")
    table.add_column("1280x800", justify="right")
    table.add_column("1920x1080", justify="right")
    rates = {}
    for size in ((1280, 800), (1920, 1080)):
        runs = [step_rate(tasks, *size) for _ in range(args.repeat)]
        best = max(runs, key=lambda r: r[0])
        rates[size] = (best[0], best[1], best[2], png_rate(best[3]))
    table.add_row(
        "env steps/s per core (CPU time, best run)", *(f"{rates[s][0]:.0f}" for s in rates)
    )
    table.add_row("env steps/s wall clock (same run)", *(f"{rates[s][1]:.0f}" for s in rates))
    table.add_row("steps measured", *(f"{rates[s][2]}" for s in rates))
    table.add_row("PNG encodes/s (level 1)", *(f"{rates[s][3][0]:.0f}" for s in rates))
    table.add_row("PNG size, KiB", *(f"{rates[s][3][1]:.0f}" for s in rates))
    console.print(table)

    roll = Table(
        title=f"README calibration rollout: {args.episodes} episodes, oracle eps 0.3, "
        "max 15 steps, every step logged"
    )
    for col in ("format", "workers", "episodes/s", "logged steps/s", "speed-up"):
        roll.add_column(col, justify="right")
    scaling = {}
    with tempfile.TemporaryDirectory() as tmp:
        build_splits(f"{tmp}/tasks", catalog, apps=sorted(SUPPORTED_APPS))
        for fmt in ("png", DEFAULT_SCREENSHOT_FORMAT):
            one = None
            for workers in (1, 2):
                # a fresh process per run, as the CLI: nothing cached from the run before
                with ProcessPoolExecutor(1, mp_context=mp.get_context("spawn")) as pool:
                    job = pool.submit(calibration_rollout, tmp, fmt, workers, args.episodes)
                    episodes, steps, seconds = job.result()
                rate = episodes / seconds
                one = one or rate
                scaling[fmt] = rate / one
                roll.add_row(fmt, str(workers), f"{rate:.2f}", f"{steps / seconds:.0f}",
                             f"{rate / one:.2f}x")  # fmt: skip
    console.print(roll)
    s2 = scaling[DEFAULT_SCREENSHOT_FORMAT]
    print(
        f"2 workers vs 1 ({DEFAULT_SCREENSHOT_FORMAT}): {s2:.2f}x (target >= {TARGET_SCALING}: "
        f"{'met' if s2 >= TARGET_SCALING else 'MISSED'})"
    )
    r = rates[(1280, 800)][0]
    print(
        f"env steps/s per core at 1280x800: {r:.0f} (target >= {TARGET_STEPS}: {'met' if r >= TARGET_STEPS else 'MISSED'})"
    )


if __name__ == "__main__":
    main()
