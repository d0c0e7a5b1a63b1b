"""``cua-bench rollout``: run a policy on a task split and write trajectory logs."""

from __future__ import annotations

import time
import warnings
from pathlib import Path
from typing import Any

import click
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

from cua_bench.cli.options import apps_option, os_option, screenshot_format_option, seed_option
from cua_bench.errors import CuaBenchError


@click.command("rollout")
@click.option(
    "--tasks",
    "tasks_dir",
    type=click.Path(path_type=Path),
    required=True,
    help="Task dataset written by build-splits.",
)
@click.option(
    "--split",
    type=click.Choice(["rl_train", "rl_test", "calibration"]),
    default="calibration",
    show_default=True,
)
@click.option(
    "--env",
    "env_name",
    default="sim",
    show_default=True,
    help="Environment: sim (the embedded simulated desktop, also cua-bench/sim-v0).",
)
@click.option(
    "--policy",
    default="oracle",
    show_default=True,
    help="oracle, random, near-miss, pixel:CHECKPOINT (a `cua-bench pretrain` or finetune "
    "checkpoint), openai:MODEL@BASE_URL (a UI-TARS model behind vLLM) or module:callable "
    "(any Python agent).",
)
@click.option(
    "--epsilon",
    type=click.FloatRange(0, 1),
    default=0.0,
    show_default=True,
    help="oracle: probability of a random action at each step.",
)
@click.option("--episodes-per-task", type=click.IntRange(1), default=1, show_default=True)
@click.option("--max-steps", type=click.IntRange(1), default=15, show_default=True)
@click.option(
    "--workers",
    type=click.IntRange(1),
    default=1,
    show_default=True,
    help="Worker processes (or Ray actors with --ray).",
)
@click.option(
    "--ray",
    "ray_address",
    default=None,
    help="Run workers as Ray actors: a cluster address, 'auto', or 'local' to start one here.",
)
@click.option(
    "--resume",
    is_flag=True,
    help="Continue the run in OUT: skip its complete episodes (same options required).",
)
@click.option(
    "--retry-errors", is_flag=True, help="With --resume: run episodes that ended in an error again."
)
@click.option(
    "--worker-timeout",
    type=click.FloatRange(min=1),
    default=600,
    show_default=True,
    help="Seconds a worker may go without starting a step before the run stops as hung.",
)
@click.option(
    "--limit",
    type=click.IntRange(1),
    default=None,
    help="Use only the first N tasks (after filters).",
)
@click.option(
    "--judgeability",
    "judgeability_path",
    type=click.Path(path_type=Path, dir_okay=False),
    default=None,
    help="Table written by `cua-bench tasks judgeability`: episodes take success_visible "
    "from it (by task and look); tasks it lacks are computed by the environment.",
)
@click.option("--width", type=click.IntRange(640, 7680), default=1280, show_default=True)
@click.option("--height", type=click.IntRange(400, 4320), default=800, show_default=True)
@screenshot_format_option
@os_option
@apps_option
@seed_option("Run seed: episode seeds derive from it, the task and the episode index.")
@click.option("--out", type=click.Path(path_type=Path), required=True, help="Log directory.")
def rollout(
    tasks_dir: Path,
    split: str,
    env_name: str,
    policy: str,
    epsilon: float,
    episodes_per_task: int,
    max_steps: int,
    workers: int,
    ray_address: str | None,
    resume: bool,
    retry_errors: bool,
    worker_timeout: float,
    limit: int | None,
    judgeability_path: Path | None,
    width: int,
    height: int,
    screenshot_format: str | None,
    oses: tuple[str, ...],
    apps: tuple[str, ...] | None,
    seed: int,
    out: Path,
) -> None:
    """Run episodes of a policy on a task split and log every step.

    Tasks of apps the environment does not support are skipped (and counted);
    `cua-bench tasks list --env sim` shows which apps sim-v0 supports. Every episode
    records success_visible (whether its task's success shows on the final frame),
    from --judgeability or computed once per task and look.

    \b
    Examples:
      cua-bench rollout --tasks out/tasks --split calibration --env sim --policy oracle \\
        --epsilon 0.3 --episodes-per-task 1 --max-steps 15 --workers 2 --out logs/calib
      cua-bench rollout --tasks out/tasks --policy near-miss --apps text_editor --out logs/nm
      cua-bench rollout --tasks out/tasks --judgeability out/judgeability.parquet --out logs/o
    """
    from cua_bench.envs.registry import env_id, resolve_env
    from cua_bench.logs import UnverifiedLogWarning
    from cua_bench.rollout import RolloutConfig
    from cua_bench.rollout.judgeability import read_judgeability

    # the run's notices report an unverified (pre-checksum) log once, as a warning line
    warnings.simplefilter("ignore", UnverifiedLogWarning)
    from cua_bench.policies import check_policy_spec

    env_name = resolve_env(env_name)
    policy = check_policy_spec(policy)
    runnable, skipped = runnable_tasks(tasks_dir, split, env_name, oses, apps, limit)
    if skipped:
        click.echo(f"skipping {skipped} task(s) of apps {env_name} does not support", err=True)
    judgeability = {}
    if judgeability_path is not None:
        judgeability = read_judgeability(judgeability_path, env_id(env_name))
        known = {task_id for task_id, _look in judgeability}
        found = sum(t.task_id in known for t in runnable)
        click.echo(
            f"--judgeability {judgeability_path}: {found} of {len(runnable)} task(s) in the "
            "table; the others are computed",
            err=True,
        )
    config = RolloutConfig(
        out=str(out),
        env=env_name,
        env_kwargs={"width": width, "height": height},
        policy=policy,
        epsilon=epsilon,
        max_steps=max_steps,
        screenshot_format=screenshot_format,
        judgeability=judgeability,
    )
    result = run_with_progress(
        "rollout",
        runnable,
        config,
        episodes_per_task=episodes_per_task,
        seed=seed,
        workers=workers,
        ray_address=ray_address,
        resume=resume,
        retry_errors=retry_errors,
        heartbeat_timeout=worker_timeout,
    )
    for line in result.notices:
        click.echo(f"warning: {line}", err=True)
    n, totals = len(result.episodes), result.totals
    click.echo(
        f"{n} episode(s) run in {result.seconds:.1f} s ({n / max(result.seconds, 1e-9):.2f} ep/s), "
        f"{result.skipped} already done; run {result.run_id}: {totals.episodes} episode(s) logged, "
        f"success {totals.successes}/{totals.episodes}, errors {totals.errors}; logs in {out}"
    )
    if totals.errors:
        for eid, first in totals.error_examples:
            click.echo(f"  error episode {eid}: {first}", err=True)
        click.echo(
            f"  (every error: LogReader({str(out)!r}).episodes() -> .error; "
            "rerun them with --resume --retry-errors)",
            err=True,
        )


def run_with_progress(label: str, tasks: list, config: Any, **run_kwargs: Any) -> Any:
    """:func:`~cua_bench.rollout.run_rollout` under a progress bar (episodes, ep/s,
    successes so far)."""
    from cua_bench.rollout import EpisodeSummary, run_rollout

    counts = {"done": 0, "success": 0}
    with Progress(
        TextColumn(f"[bold]{label}"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[rate]} ep/s  success {task.fields[success]}"),
        TimeElapsedColumn(),
        transient=False,
    ) as progress:
        bar = progress.add_task(label, total=None, rate="0.0", success="-")
        start = time.perf_counter()

        def on_plan(total: int, already: int) -> None:
            progress.update(bar, total=total, completed=already)

        def on_done(summary: EpisodeSummary) -> None:
            counts["done"] += 1
            counts["success"] += summary.success is True
            elapsed = time.perf_counter() - start
            progress.update(
                bar,
                advance=1,
                rate=f"{counts['done'] / max(elapsed, 1e-9):.2f}",
                success=f"{counts['success']}/{counts['done']}",
            )

        return run_rollout(tasks, config, on_done=on_done, on_plan=on_plan, **run_kwargs)


def runnable_tasks(
    tasks_dir: Path,
    split: str,
    env_name: str,
    oses: tuple[str, ...],
    apps: tuple[str, ...] | None,
    limit: int | None,
) -> tuple[list, int]:
    """The split's tasks after --os, --apps and --limit that ``env_name`` can run, and
    how many it cannot (a clear error when it can run none)."""
    from cua_bench.envs.registry import supported_apps
    from cua_bench.splits import read_tasks

    in_split = [t for t in read_tasks(tasks_dir, split) if t.os in oses]
    _check_apps(apps, {t.app for t in in_split}, split, tasks_dir)
    tasks = [t for t in in_split if apps is None or t.app in apps]
    can_run = set(supported_apps(env_name))
    runnable = [t for t in tasks if t.app in can_run]
    skipped = len(tasks) - len(runnable)
    if limit is not None:
        runnable = runnable[:limit]
    if not runnable:
        wanted = sorted({t.app for t in tasks})
        raise CuaBenchError(
            f"{env_name} supports none of the apps asked for ({', '.join(wanted) or 'none'}); "
            f"it supports: {', '.join(sorted(can_run))}"
        )
    return runnable, skipped


def _check_apps(
    apps: tuple[str, ...] | None, present: set[str], split: str, tasks_dir: Path
) -> None:
    """Name an --apps value that no task of the split has, with the close matches."""
    import difflib

    for app in apps or ():
        if app not in present:
            close = difflib.get_close_matches(app, sorted(present), n=3)
            hint = f"; did you mean {' or '.join(close)}?" if close else ""
            raise CuaBenchError(
                f"--apps: no task of app {app!r} in split {split} of {tasks_dir}{hint} "
                f"(apps there: {', '.join(sorted(present))})"
            )
