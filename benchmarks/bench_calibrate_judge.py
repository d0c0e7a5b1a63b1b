"""Benchmark: `calibrate-judge` on the summaries of 100,000 episodes, and the bias of
corrections made with re-estimated rates.

1. Writes a log of N episodes (3 OSes x 42 apps, 3 episodes per task, no screenshots)
   judged by the `simulated` judge at the paper's Linux rates, then times
   ``calibrate_logs(--by os,app)`` (reading summaries and verdicts, truth, every
   stratum's rates, intervals, task bootstraps and shrinkage) and writing the report.
   Target: under 2 s for 100,000 episodes. Side by side, the task bootstrap of the
   `all` stratum as it landed (resampling task indices) and as it is now (a multinomial
   over distinct per-task count rows: the same distribution).
2. Bias: with rates re-estimated from a calibration of n episodes per class, the
   plug-in corrected reward is biased (E[1/D^] > 1/D). For the paper's rates and n in
   {30, 50, 100, 300} it prints 1/D, E[1/D^], and the mean corrected reward of a true
   success and a true failure over many calibrations (true values 1 and 0), over the
   calibrations calibrate-judge accepts (D^ >= 0.15; the refused share is shown: at the
   paper's Linux rates, D = 0.226, D^ reaches 0 and E[1/D^] would not exist); the same
   for soft correction with m0, m1 re-estimated.

    python benchmarks/bench_calibrate_judge.py [--episodes 100000] [--calibrations 20000]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.table import Table

from cua_bench.calibrate import calibrate_logs, write_report
from cua_bench.calibration import task_counts
from cua_bench.judges import JudgeInput, make_judge
from cua_bench.logs import LogReader, append_verdicts
from cua_bench.logs.tables import ShardWriter
from cua_bench.schema import Episode, Task, Verdict

PAPER = {"macos": (0.174, 0.125), "windows": (0.150, 0.190), "linux": (0.520, 0.254)}


def write_log(root: Path, n: int, seed: int = 0) -> str:
    rng = np.random.default_rng(seed)
    episodes = []
    per_task = 3
    for i in range(0, n, per_task):
        os_name = ("macos", "windows", "linux")[i // per_task % 3]
        app = f"app{i // (per_task * 3) % 42:02d}"
        task = Task(
            task_id=f"{os_name}.{app}.t{i}",
            logical_task_id=f"{app}.t{i}",
            os=os_name,
            app=app,
            app_name=app,
            category="office",
            instruction="Do the thing",
            source="cua-bench",
            source_id=f"{app}.t{i}",
            template_id="t",
            split="calibration",
            generator_version="1.1",
            license="MIT",
        )
        p = rng.beta(2, 2)
        for k in range(min(per_task, n - i)):
            ok = bool(rng.random() < p)
            episodes.append(
                Episode(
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
            )
    writer = ShardWriter(root / "episodes", Episode, compact=True)
    for lo in range(0, len(episodes), 10_000):
        writer.append(episodes[lo : lo + 10_000])
    writer.close()
    args = [f"e_plus.{o}={r[0]}" for o, r in PAPER.items()]
    args += [f"e_minus.{o}={r[1]}" for o, r in PAPER.items()]
    judge = make_judge("simulated", args, seed=1)
    inputs = [
        JudgeInput(e.episode_id, e.task.instruction, e.task.os, app=e.task.app, success=e.success)
        for e in episodes
    ]
    identity = judge.identity()
    verdicts = [
        Verdict(
            episode_id=i.episode_id,
            judge_id=identity.judge_id(),
            judge=identity,
            verdict=o.verdict,
            probability=o.probability,
        )
        for i, o in zip(inputs, judge.judge(inputs), strict=True)
    ]
    append_verdicts(root, verdicts)
    return identity.judge_id()


def landed_task_bootstrap(counts: np.ndarray, n_boot: int, seed: int) -> float:
    """The task bootstrap as it landed (index resampling); returns seconds."""
    start = time.perf_counter()
    rng = np.random.default_rng(seed)
    for lo in range(0, n_boot, 100):  # in chunks: all at once needs n_boot x tasks ints
        idx = rng.integers(0, counts.shape[0], size=(min(100, n_boot - lo), counts.shape[0]))
        counts[idx].sum(axis=1)
    return time.perf_counter() - start


def timing(console: Console, n: int) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        logs = Path(tmp) / "logs"
        t0 = time.perf_counter()
        write_log(logs, n)
        console.print(f"wrote {n:,} judged episodes in {time.perf_counter() - t0:.1f} s")
        doc, strata, _ = calibrate_logs(logs, by=("os", "app"))  # warm the imports
        write_report(Path(tmp) / "report", doc, strata)
        runs = []
        for _ in range(3):
            start = time.perf_counter()
            doc, strata, data = calibrate_logs(logs, by=("os", "app"))
            mid = time.perf_counter()
            write_report(Path(tmp) / "report", doc, strata, overwrite=True)
            runs.append((mid - start, time.perf_counter() - mid))
        best = min(runs, key=sum)
        start = time.perf_counter()
        LogReader(logs).summaries(with_screenshot=False)
        read = time.perf_counter() - start
        tc = task_counts(data.columns["task_id"], data.done, (data.verdict == "yes").astype(int))
        from cua_bench.calibration import bootstrap_tasks

        start = time.perf_counter()
        bootstrap_tasks(tc, n_boot=2000)
        now = time.perf_counter() - start
        landed = landed_task_bootstrap(tc, 2000, 0)
    table = Table(title=f"calibrate-judge --by os,app on {n:,} episodes ({len(strata)} strata)")
    for col in ("step", "seconds"):
        table.add_column(col, justify="right" if col == "seconds" else "left")
    table.add_row("of which: summaries read", f"{read:.3f}")
    table.add_row("calibrate (read, truth, all strata, bootstraps, shrinkage)", f"{best[0]:.3f}")
    table.add_row("write calibration.json, report.md, heatmap", f"{best[1]:.3f}")
    table.add_row("[bold]total (target < 2 s)", f"[bold]{sum(best):.3f}")
    table.add_row(f"task bootstrap of `all` ({len(tc):,} tasks), as landed", f"{landed:.3f}")
    table.add_row("task bootstrap of `all`, now (multinomial over distinct rows)", f"{now:.4f}")
    console.print(table)


def bias(console: Console, calibrations: int, min_separability: float = 0.15) -> None:
    """Plug-in bias. A calibration whose D^ is below the minimum separability is refused
    by calibrate-judge (E[1/D^] does not even exist when D^ can reach 0), so the means
    are over the calibrations it would accept, and the refused share is shown."""
    rng = np.random.default_rng(0)
    table = Table(
        title=f"Plug-in correction bias over {calibrations:,} calibrations per row "
        f"(means over calibrations with D^ >= {min_separability})"
    )
    for col in (
        "OS",
        "n/class",
        "1/D",
        "E\\[1/D^]",
        "E\\[r^|r*=1]",
        "E\\[r^|r*=0]",
        "soft E\\[r^|1]",
        "soft E\\[r^|0]",
        "refused",
    ):
        table.add_column(col, justify="right")
    for os_name, (e_plus, e_minus) in PAPER.items():
        d = 1 - e_plus - e_minus
        for n in (30, 50, 100, 300):
            ep = rng.binomial(n, e_plus, calibrations) / n
            em = rng.binomial(n, e_minus, calibrations) / n
            dh = 1 - ep - em
            ok = dh >= min_separability
            # r^ of a success: E over its verdict (yes w.p. 1 - e+) of (r~ - e-^) / D^
            r1 = ((1 - e_plus) - em[ok]) / dh[ok]
            r0 = (e_minus - em[ok]) / dh[ok]
            # soft: p around m1 = 0.8, m0 = 0.3 (sd 0.15), m's re-estimated from n each
            m1h = rng.normal(0.8, 0.15 / np.sqrt(n), calibrations)
            m0h = rng.normal(0.3, 0.15 / np.sqrt(n), calibrations)
            s1 = (0.8 - m0h) / (m1h - m0h)
            s0 = (0.3 - m0h) / (m1h - m0h)
            table.add_row(
                os_name,
                str(n),
                f"{1 / d:.3f}",
                f"{np.mean(1 / dh[ok]):.3f}",
                f"{r1.mean():.3f}",
                f"{r0.mean():.3f}",
                f"{s1.mean():.3f}",
                f"{s0.mean():.3f}",
                f"{(~ok).mean():.4f}",
            )
    console.print(table)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--episodes", type=int, default=100_000)
    ap.add_argument("--calibrations", type=int, default=20_000)
    args = ap.parse_args()
    console = Console(width=140)
    timing(console, args.episodes)
    bias(console, args.calibrations)


if __name__ == "__main__":
    main()
