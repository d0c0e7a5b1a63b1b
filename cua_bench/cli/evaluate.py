"""``cua-bench evaluate``: score any agent's true success, with intervals over tasks."""

from __future__ import annotations

import warnings
from pathlib import Path

import click

from cua_bench.cli.options import apps_option, os_option, screenshot_format_option, seed_option
from cua_bench.errors import CuaBenchError


@click.command("evaluate")
@click.option(
    "--policy",
    default=None,
    help="The agent: oracle, random, near-miss, pixel:CHECKPOINT, openai:MODEL@BASE_URL "
    "or module:callable.",
)
@click.option(
    "--tasks", "tasks_dir", type=click.Path(path_type=Path), help="Task dataset (build-splits)."
)
@click.option(
    "--split",
    type=click.Choice(["rl_train", "rl_test", "calibration"]),
    default="rl_test",
    show_default=True,
)
@click.option("--env", "env_name", default="sim", show_default=True, help="Environment.")
@click.option("--episodes-per-task", type=click.IntRange(1), default=1, show_default=True)
@click.option("--max-steps", type=click.IntRange(1), default=15, show_default=True)
@click.option("--workers", type=click.IntRange(1), default=1, show_default=True)
@click.option("--limit", type=click.IntRange(1), default=None, help="Only the first N tasks.")
@click.option("--width", type=click.IntRange(640, 7680), default=1280, show_default=True)
@click.option("--height", type=click.IntRange(400, 4320), default=800, show_default=True)
@click.option("--resume", is_flag=True, help="Continue an evaluation run in --out.")
@screenshot_format_option
@os_option
@apps_option
@seed_option("Run seed (episodes) and bootstrap seed.")
@click.option("--out", type=click.Path(path_type=Path), default=None, help="Log directory.")
@click.option(
    "--logs",
    type=click.Path(path_type=Path),
    default=None,
    help="Report on the episodes of this log instead of running any.",
)
@click.option(
    "--json",
    "json_path",
    type=click.Path(path_type=Path, dir_okay=False),
    default=None,
    help="Write the table as JSON here (default: evaluation.json in the log directory).",
)
def evaluate(
    policy: str | None,
    tasks_dir: Path | None,
    split: str,
    env_name: str,
    episodes_per_task: int,
    max_steps: int,
    workers: int,
    limit: int | None,
    width: int,
    height: int,
    resume: bool,
    screenshot_format: str | None,
    oses: tuple[str, ...],
    apps: tuple[str, ...] | None,
    seed: int,
    out: Path | None,
    logs: Path | None,
    json_path: Path | None,
) -> None:
    """True success of an agent (the environment's checker, never a judge), overall,
    per OS and per app, with 95% intervals from a bootstrap over tasks.

    \b
    Examples:
      cua-bench evaluate --policy pixel:runs/ppo/checkpoints/u000050/policy \\
        --tasks out/tasks --split rl_test --env sim --episodes-per-task 3 --out logs/eval
      cua-bench evaluate --logs logs/eval
    """
    from cua_bench.evaluation import EVALUATION_FILE, evaluate_logs, write_evaluation
    from cua_bench.logs import UnverifiedLogWarning

    warnings.simplefilter("ignore", UnverifiedLogWarning)
    if logs is None:
        if not (policy and tasks_dir and out):
            raise CuaBenchError("evaluate needs --policy, --tasks and --out (or --logs LOGS)")
        _run(policy, tasks_dir, split, env_name, episodes_per_task, max_steps, workers,
             limit, width, height, resume, screenshot_format, oses, apps, seed, out)  # fmt: skip
        logs = out
    elif policy or out:
        raise CuaBenchError("--logs reports on logged episodes: it takes no --policy or --out")
    result = evaluate_logs(logs, seed=seed)
    target = json_path or logs / EVALUATION_FILE
    write_evaluation(target, result)
    click.echo(result.table())
    click.echo(
        f"{result.episodes} episode(s) of {', '.join(result.policies)}; left out: "
        f"{result.errors} environment error(s), {result.no_checker} without a checker; "
        f"JSON in {target}"
    )


def _run(policy, tasks_dir, split, env_name, episodes_per_task, max_steps, workers, limit,
         width, height, resume, screenshot_format, oses, apps, seed, out) -> None:  # fmt: skip
    from cua_bench.cli.rollout import run_with_progress, runnable_tasks
    from cua_bench.envs.registry import resolve_env
    from cua_bench.policies import check_policy_spec
    from cua_bench.rollout import RolloutConfig

    env_name = resolve_env(env_name)
    policy = check_policy_spec(policy)
    runnable, skipped = runnable_tasks(tasks_dir, split, env_name, oses, apps, limit)
    if skipped:
        click.echo(f"skipping {skipped} task(s) of apps {env_name} does not support", err=True)
    config = RolloutConfig(
        out=str(out),
        env=env_name,
        env_kwargs={"width": width, "height": height},
        policy=policy,
        max_steps=max_steps,
        screenshot_format=screenshot_format,
    )
    result = run_with_progress(
        "evaluate",
        runnable,
        config,
        episodes_per_task=episodes_per_task,
        seed=seed,
        workers=workers,
        resume=resume,
    )
    for line in result.notices:
        click.echo(f"warning: {line}", err=True)
