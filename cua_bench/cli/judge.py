"""``cua-bench judge``: append a judge's verdicts to trajectory logs, resumably."""

from __future__ import annotations

import time
import warnings
from pathlib import Path
from typing import Any

import click
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from cua_bench.errors import CuaBenchError


@click.command("judge")
@click.option(
    "--logs",
    type=click.Path(path_type=Path),
    required=True,
    help="Log directory written by `cua-bench rollout`.",
)
@click.option("--judge", "judge_name", required=True, help="Registered judge, e.g. simulated.")
@click.option(
    "--judge-arg",
    "judge_args",
    multiple=True,
    metavar="KEY=VALUE",
    help="Judge argument, repeatable (simulated: e_plus=0.174, e_minus.macos=0.125, "
    "e_minus.app.notes=0.3, near_miss_e_minus=0.5, soft=true, seed=N).",
)
@click.option("--seed", type=int, default=None, help="The judge's seed (its seed= argument).")
@click.option(
    "--device",
    default=None,
    help="Where a model judge runs (its device= argument): auto, cpu, cuda, cuda:N, mps.",
)
@click.option(
    "--dtype",
    type=click.Choice(["auto", "float32", "bfloat16", "float16"]),
    default=None,
    help="A model judge's weight dtype (its dtype= argument).",
)
@click.option(
    "--split",
    type=click.Choice(["calibration", "rl_train", "rl_test", "any"]),
    default="calibration",
    show_default=True,
    help="Judge only episodes of tasks in this split (any: every episode).",
)
@click.option(
    "--batch-size",
    type=click.IntRange(1),
    default=64,
    show_default=True,
    help="Episodes per judge call; each batch's verdicts are written as they come.",
)
def judge(
    logs: Path,
    judge_name: str,
    judge_args: tuple[str, ...],
    seed: int | None,
    device: str | None,
    dtype: str | None,
    split: str,
    batch_size: int,
) -> None:
    """Append verdicts for every episode that has none from this judge and frame.

    The verdict key is (episode id, judge id, judged frame); the judge id hashes the
    judge's whole identity (model, prompt, arguments). A second run appends nothing, and a
    run killed mid-way is completed by running it again. Error episodes are counted and
    skipped. The `simulated` judge is a simulation: it flips the environment's ground
    truth at the given rates and never looks at a frame.

    \b
    Examples:
      cua-bench judge --logs logs/calib --judge simulated \\
        --judge-arg e_plus=0.174 --judge-arg e_minus=0.125 --seed 1
      cua-bench judge --logs logs/calib --judge simulated --judge-arg e_plus.linux=0.52 \\
        --judge-arg near_miss_e_minus=0.5 --judge-arg soft=true --split any
      cua-bench judge --logs logs/calib --judge hf \\
        --judge-arg model=Qwen/Qwen2-VL-7B-Instruct --device cuda --dtype bfloat16
    """
    from cua_bench.judges import make_judge
    from cua_bench.logs import FinalFrames, LogReader, UnverifiedLogWarning
    from cua_bench.logs.frames import StepFrames

    warnings.simplefilter("ignore", UnverifiedLogWarning)
    if not logs.is_dir():
        raise CuaBenchError(f"--logs {logs}: no such log directory")
    judge_obj = make_judge(judge_name, judge_args, seed=seed, device=device, dtype=dtype)
    judge_id = judge_obj.judge_id()
    reader = LogReader(logs)
    k = getattr(judge_obj, "frames", 1)
    judged_frame = judge_obj.judged_frame() if hasattr(judge_obj, "judged_frame") else None
    plan = plan_episodes(reader, judge_id, split, judged_frame)
    ids = [r["episode_id"] for r in plan["todo"]]
    frames = FinalFrames(logs) if judge_obj.needs_frames and ids else None
    steps = StepFrames(reader, k, plan["todo"]) if frames is not None and k > 1 else None
    counts = {"judged": 0, "yes": 0, "abstain": 0}
    with Progress(
        TextColumn("[bold]judge"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[rate]} verdicts/s  yes-rate {task.fields[yes]}"),
        TimeElapsedColumn(),
        transient=False,
    ) as progress:
        bar = progress.add_task("judge", total=len(plan["todo"]), rate="0.0", yes="-")
        start = time.perf_counter()
        for lo in range(0, len(plan["todo"]), batch_size):
            rows = plan["todo"][lo : lo + batch_size]
            shots: dict[str, list[bytes]] = {}
            if frames is not None:
                finals = frames.get(r["episode_id"] for r in rows)
                for r in rows:
                    eid = r["episode_id"]
                    before = steps.before_final(eid) if steps is not None else []
                    shots[eid] = [*before, finals[eid]] if finals.get(eid) else []
            written = judge_batch(logs, judge_obj, judge_id, rows, shots)
            counts["judged"] += len(written)
            counts["yes"] += sum(v.verdict == "yes" for v in written)
            counts["abstain"] += sum(v.verdict == "abstain" for v in written)
            elapsed = time.perf_counter() - start
            progress.update(
                bar,
                advance=len(written),
                rate=f"{counts['judged'] / max(elapsed, 1e-9):.1f}",
                yes=_rate_text(counts),
            )
    click.echo(
        f"judge {judge_id} on {logs} (split {split}): {counts['judged']} judged, "
        f"{plan['already']} skipped as already judged, {plan['errors']} error episode(s) "
        f"skipped, {plan['other_split']} in other splits; yes-rate "
        f"{_rate_text(counts)} ({counts['yes']} yes, {counts['abstain']} abstain)"
    )
    if getattr(judge_obj, "name", "") == "simulated":
        click.echo("note: the simulated judge is a simulation (ground truth flipped at set rates)")


def _rate_text(counts: dict[str, int]) -> str:
    """Share of yes among the non-abstaining verdicts written ('-' when there are none)."""
    decided = counts["judged"] - counts["abstain"]
    return f"{counts['yes'] / decided:.3f}" if decided else "-"


def plan_episodes(
    reader: Any, judge_id: str, split: str, judged_frame: str | None = None
) -> dict[str, Any]:
    """Episodes left to judge (rows without screenshots), and what was skipped."""
    from cua_bench.judges import FINAL_FRAME

    judged_frame = judged_frame or FINAL_FRAME
    columns = [
        "episode_id",
        "task",
        "outcome",
        "success",
        "checks_passed",
        "checks_total",
        "num_steps",
    ]
    episodes = reader.episodes_table(columns).to_pylist()
    verdicts = reader.table("verdicts", ["episode_id", "judge_id", "judged_frame"])
    done = {
        (e, j, f)
        for e, j, f in zip(
            verdicts.column("episode_id").to_pylist(),
            verdicts.column("judge_id").to_pylist(),
            verdicts.column("judged_frame").to_pylist(),
            strict=True,
        )
    }
    plan: dict[str, Any] = {"todo": [], "already": 0, "errors": 0, "other_split": 0}
    for row in episodes:
        if split != "any" and row["task"]["split"] != split:
            plan["other_split"] += 1
        elif row["outcome"] == "error":
            plan["errors"] += 1
        elif (row["episode_id"], judge_id, judged_frame) in done:
            plan["already"] += 1
        else:
            plan["todo"].append(row)
    return plan


def judge_batch(
    logs: Path, judge_obj: Any, judge_id: str, rows: list[dict], frames: dict[str, Any]
) -> list:
    """Judge one batch of episode rows and append their verdicts (one shard, written
    through a partial file renamed when complete: a kill leaves earlier batches whole)."""
    from cua_bench.judges import JudgeInput, verdict_rows
    from cua_bench.logs import append_verdicts

    inputs = [
        JudgeInput(
            episode_id=r["episode_id"],
            instruction=r["task"]["instruction"],
            os=r["task"]["os"],
            frames=list(frames.get(r["episode_id"]) or []),
            app=r["task"]["app"],
            success=r["success"],
            checks_passed=r["checks_passed"],
            checks_total=r["checks_total"],
        )
        for r in rows
    ]
    verdicts = verdict_rows(judge_obj, inputs, judge_obj.judge(inputs))
    for v in verdicts:
        if v.judge_id != judge_id:
            raise CuaBenchError(
                f"verdict of episode {v.episode_id}: judge_id {v.judge_id} is not the "
                f"judge's id {judge_id} (its identity changed during the run)"
            )
    append_verdicts(logs, verdicts)
    return verdicts
