"""Benchmark: what the final frames of near misses and oracle runs let a judge see.

On the calibration split of every app the simulated desktop supports, per app: of the
near-miss policy's failures, the share whose final frame is pixel-identical to the
oracle's success frame (a judge cannot tell them apart) and the share that end on their
own start frame (a trivially easy negative); the share of near misses that in fact
succeed; the share of tasks left with no honest near-miss mode (target at most 10%);
and the share of tasks whose success is visible (``success_visible``, see
``cua_bench/envs/sim/judgeability.py``). Frames are compared with the clock and the
notifications masked. The issue's targets: at most 3% identical, at most 3% on the
start frame.

    python benchmarks/bench_near_misses.py [--apps mail,notes] [--max-steps 40]
        [--compare-with OLD_CHECKOUT]

``--compare-with`` runs the same measurement with another checkout's ``cua_bench`` on
PYTHONPATH (e.g. a ``git worktree`` of an older commit), in the same run.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from collections import defaultdict
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.table import Table

COLUMNS = ("tasks", "no_mode", "nm_fail", "nm_identical", "nm_start", "nm_success", "visible")


def calibration_tasks(apps: list[str] | None) -> list[Any]:
    from cua_bench.envs.sim import SUPPORTED_APPS
    from cua_bench.resources import default_catalog_dir
    from cua_bench.splits import assign_splits, with_splits
    from cua_bench.tasks import generate_tasks, load_catalog

    cat = load_catalog(default_catalog_dir())
    tasks = generate_tasks(cat, apps=apps or sorted(SUPPORTED_APPS))
    return [t for t in with_splits(tasks, assign_splits(tasks)) if t.split == "calibration"]


def final_frame(env: Any, policy: Any, task: Any, seed: int, max_steps: int) -> tuple[Any, Any]:
    """Run ``policy`` as a rollout does; ((final frame, its masks), success)."""
    from cua_bench.envs.sim.judgeability import frame_and_masks

    obs, _info = env.reset(seed=seed, options={"task": task})
    policy.reset(task, env, seed)
    for _ in range(max_steps):
        obs, _r, terminated, truncated, _info = env.step(policy.act(obs).action)
        if terminated or truncated:
            break
    frame, masks = frame_and_masks(env)
    return (frame, masks), env.check()[0]


def measure(apps: list[str] | None, seed: int, max_steps: int) -> dict[str, dict[str, int]]:
    from cua_bench.envs.sim import SimDesktopEnv
    from cua_bench.envs.sim.judgeability import frame_and_masks, frames_match, judge_task
    from cua_bench.policies.scripted import NearMissPolicy, OraclePolicy

    env = SimDesktopEnv()
    try:
        near_miss = NearMissPolicy(max_steps=max_steps)
    except TypeError:  # an older checkout's policy, for --compare-with
        near_miss = NearMissPolicy()
    out: dict[str, dict[str, int]] = defaultdict(lambda: dict.fromkeys(COLUMNS, 0))
    for task in calibration_tasks(apps):
        row = out[task.app]
        row["tasks"] += 1
        env.reset(seed=seed, options={"task": task})
        start = frame_and_masks(env)
        solved, ok = final_frame(env, OraclePolicy(), task, seed, max_steps)
        missed, nm_ok = final_frame(env, near_miss, task, seed, max_steps)
        row[f"mode:{near_miss.chosen}"] = row.get(f"mode:{near_miss.chosen}", 0) + 1
        if near_miss.chosen is None:  # no honest near miss for this task: not one
            row["no_mode"] += 1
        elif nm_ok:
            row["nm_success"] += 1
        else:
            row["nm_fail"] += 1
            if ok and frames_match(missed[0], solved[0], missed[1] + solved[1]):
                row["nm_identical"] += 1
            if frames_match(missed[0], start[0], missed[1] + start[1]):
                row["nm_start"] += 1
        row["visible"] += bool(judge_task(task, seed, env=env).success_visible)
    return dict(out)


def pct(n: int, d: int) -> str:
    return f"{100 * n / d:.1f}%" if d else "-"


def table(title: str, results: dict[str, dict[str, dict[str, int]]]) -> Table:
    tab = Table(title=title)
    tab.add_column("app")
    for name in results:
        for col in ("identical/fail", "start/fail", "nm success", "no mode", "visible"):
            tab.add_column(f"{col} ({name})" if len(results) > 1 else col, justify="right")
    apps = sorted({a for r in results.values() for a in r})
    totals = {name: dict.fromkeys(COLUMNS, 0) for name in results}
    for app in [*apps, "all"]:
        cells = [app]
        for name, res in results.items():
            if app == "all":
                r = totals[name]
            else:
                r = res.get(app, dict.fromkeys(COLUMNS, 0))
                for k in COLUMNS:
                    totals[name][k] += r[k]
            cells += [
                pct(r["nm_identical"], r["nm_fail"]),
                pct(r["nm_start"], r["nm_fail"]),
                pct(r["nm_success"], r["tasks"]),
                pct(r["no_mode"], r["tasks"]),
                pct(r["visible"], r["tasks"]),
            ]
        tab.add_row(*cells)
    return tab


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--apps", default=None, help="comma-separated app ids (default: all)")
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--max-steps", type=int, default=40)
    ap.add_argument("--compare-with", type=Path, default=None, help="another checkout")
    ap.add_argument("--json", action="store_true", help=argparse.SUPPRESS)  # for --compare-with
    args = ap.parse_args()
    apps = args.apps.split(",") if args.apps else None
    if args.json:
        print(json.dumps(measure(apps, args.seed, args.max_steps)))
        return
    results = {"this checkout": measure(apps, args.seed, args.max_steps)}
    if args.compare_with is not None:
        cmd = [sys.executable, str(Path(__file__).resolve()), "--json", "--seed", str(args.seed)]
        cmd += ["--max-steps", str(args.max_steps)] + (["--apps", args.apps] if args.apps else [])
        env = {**os.environ, "PYTHONPATH": str(args.compare_with.resolve())}
        done = subprocess.run(
            cmd, env=env, cwd=tempfile.gettempdir(), capture_output=True, text=True, check=True
        )
        results = {str(args.compare_with): json.loads(done.stdout), **results}
    console = Console(width=200)
    console.print(
        table(
            f"near misses on the sim calibration split (seed {args.seed}, "
            f"--max-steps {args.max_steps})",
            results,
        )
    )
    for name, res in results.items():
        modes: dict[str, int] = defaultdict(int)
        for row in res.values():
            for key, n in row.items():
                if key.startswith("mode:"):
                    modes[key[5:]] += n
        total = sum(modes.values())
        shares = ", ".join(f"{m} {pct(n, total)}" for m, n in sorted(modes.items()))
        console.print(f"near-miss modes played ({name}): {shares}")


if __name__ == "__main__":
    main()
