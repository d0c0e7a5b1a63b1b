"""Benchmark: the screenshot formats side by side, on the same frames and the same rollout.

1. Per format, on sim frames at 1280x800 from oracle episodes of every supported app:
   milliseconds to encode a frame and to decode it (with plain Pillow, as
   ``datasets.Image`` does, and with ``decode_screenshot``, as the toolkit does).
2. Per format, a logged rollout in this process (oracle, epsilon 0.3, 15 steps, every
   step's frame written): env steps per CPU second of this process (per core) and KiB
   per frame as the log stores it on disk (the shards' zstd included), beside the same episodes stepped with nothing encoded or written
   (the ceiling). ``success_visible`` comes from a judgeability table computed first,
   so the figure is the stepping and logging alone (without a table, each new task and
   look pays one oracle solve; ``benchmarks/bench_sim.py`` times the README's rollout,
   which does).

Goals (issue 20): at least 100 env steps/s per core in the fastest format; a log at
least 2x smaller than PNG in the smallest.

    python benchmarks/bench_screenshots.py [--episodes 60] [--frames 200]
"""

from __future__ import annotations

import argparse
import io
import tempfile
import time
from pathlib import Path

import numpy as np
from PIL import Image
from rich.console import Console
from rich.table import Table

from cua_bench.envs.sim import SUPPORTED_APPS, SimDesktopEnv
from cua_bench.logs import LogReader
from cua_bench.policies import make_policy
from cua_bench.resources import default_catalog_dir
from cua_bench.rollout import RolloutConfig, run_rollout
from cua_bench.rollout.judgeability import JudgeabilityTable
from cua_bench.screenshots import SCREENSHOT_FORMATS, decode_screenshot, encode_screenshot
from cua_bench.tasks import generate_tasks, load_catalog

TARGET_STEPS = 100


def sample_frames(tasks, count: int) -> list[np.ndarray]:
    env = SimDesktopEnv(width=1280, height=800)
    frames: list[np.ndarray] = []
    for i, task in enumerate(tasks):
        obs, _ = env.reset(seed=i, options={"task": task})
        policy = make_policy("oracle")
        policy.reset(task, env, i)
        for _ in range(15):
            frames.append(obs["screenshot"])
            obs, _, terminated, truncated, _ = env.step(policy.act(obs).action)
            if terminated or truncated or len(frames) >= count:
                break
        if len(frames) >= count:
            break
    return frames


def codec_row(fmt: str, frames: list[np.ndarray]) -> tuple[float, float, float]:
    """Milliseconds per frame to encode, to decode with plain Pillow, and to decode with
    :func:`decode_screenshot` (the ``qoi`` package for QOI)."""
    t0 = time.perf_counter()
    blobs = [encode_screenshot(f, fmt) for f in frames]
    encode = (time.perf_counter() - t0) / len(frames) * 1000
    t0 = time.perf_counter()
    for blob in blobs:
        with Image.open(io.BytesIO(blob)) as img:
            img.load()
    pillow = (time.perf_counter() - t0) / len(blobs) * 1000
    t0 = time.perf_counter()
    for blob in blobs:
        decode_screenshot(blob)
    ours = (time.perf_counter() - t0) / len(blobs) * 1000
    return encode, pillow, ours


def disk_bytes(root: Path) -> int:
    return sum(p.stat().st_size for p in root.rglob("*.arrow") if p.is_file())


def rollout_row(
    tasks, fmt: str, table: JudgeabilityTable | None, tmp: str
) -> tuple[float, float, int]:
    """(env steps per CPU second, KiB per logged frame, logged frames)."""
    out = Path(tmp) / f"logs-{fmt}"
    cfg = RolloutConfig(
        out=str(out), policy="oracle", epsilon=0.3, max_steps=15, screenshot_format=fmt,
        judgeability=table or {},
    )  # fmt: skip
    c0 = time.process_time()
    summary = run_rollout(tasks, cfg, seed=1)
    cpu = time.process_time() - c0
    steps = sum(e.steps for e in summary.episodes)
    frames = LogReader(out).steps_table(["episode_id"]).num_rows + len(summary.episodes)
    return steps / cpu, disk_bytes(out) / frames / 1024, frames


def bare_rate(tasks) -> float:
    """Env steps per CPU second of the same kind of episodes, nothing encoded or logged."""
    env = SimDesktopEnv(width=1280, height=800)
    policy = make_policy("oracle", epsilon=0.3, max_steps=15)
    steps, c0 = 0, time.process_time()
    for i, task in enumerate(tasks):
        obs, _ = env.reset(seed=i, options={"task": task})
        policy.reset(task, env, i)
        for _ in range(15):
            obs, _, terminated, truncated, _ = env.step(policy.act(obs).action)
            steps += 1
            if terminated or truncated:
                break
    return steps / (time.process_time() - c0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=60)
    parser.add_argument("--frames", type=int, default=200)
    args = parser.parse_args()
    catalog = load_catalog(default_catalog_dir())
    pool = [t for app in sorted(SUPPORTED_APPS) for t in generate_tasks(catalog, apps=[app])]
    tasks = pool[:: max(1, len(pool) // args.episodes)][: args.episodes]
    frames = sample_frames(pool[::37], args.frames)
    env = SimDesktopEnv(width=1280, height=800)
    table = {(t.task_id, t.os): env.success_visible(t) for t in tasks}

    console = Console()
    codecs = Table(title=f"{len(frames)} sim frames at 1280x800, one core")
    for col in ("format", "encode ms", "decode ms, plain Pillow", "decode ms, decode_screenshot"):
        codecs.add_column(col, justify="right")
    roll = Table(
        title=f"logged rollout: {len(tasks)} episodes, oracle eps 0.3, max 15 steps, 1 process"
    )
    for col in ("format", "env steps/s per core", "KiB per frame on disk", "log vs png"):
        roll.add_column(col, justify="right")
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for fmt in SCREENSHOT_FORMATS:
            enc, pillow, ours = codec_row(fmt, frames)
            codecs.add_row(fmt, f"{enc:.1f}", f"{pillow:.1f}", f"{ours:.1f}")
            rate, kib, _ = rollout_row(tasks, fmt, table, tmp)
            results[fmt] = (rate, kib)
    png_kib = results["png"][1]
    for fmt, (rate, kib) in results.items():
        roll.add_row(fmt, f"{rate:.0f}", f"{kib:.1f}", f"{png_kib / kib:.2f}x smaller")
    roll.add_row("(nothing logged)", f"{bare_rate(tasks):.0f}", "-", "-")
    console.print(codecs)
    console.print(roll)
    fastest = max(results, key=lambda f: results[f][0])
    smallest = min(results, key=lambda f: results[f][1])
    rate, ratio = results[fastest][0], png_kib / results[smallest][1]
    print(
        f"fastest {fastest}: {rate:.0f} env steps/s per core (target >= {TARGET_STEPS}: "
        f"{'met' if rate >= TARGET_STEPS else 'MISSED'}); smallest {smallest}: {ratio:.2f}x "
        f"smaller than png (target >= 2: {'met' if ratio >= 2 else 'MISSED'})"
    )


if __name__ == "__main__":
    main()
