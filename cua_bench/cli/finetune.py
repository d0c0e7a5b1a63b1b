"""``cua-bench finetune``: its options are the fields of
:class:`~cua_bench.finetune.FinetuneConfig`, generated here so the two never drift."""

from __future__ import annotations

import dataclasses
import time
import warnings
from collections.abc import Callable
from typing import Any

import click

from cua_bench.finetune.config import FinetuneConfig, config_fields, option_name

HEADLINE = ("true_success", "judged_success", "reward_mean", "entropy", "approx_kl")


def _split_csv(values: tuple[str, ...]) -> list[str]:
    return [v.strip() for chunk in values for v in chunk.split(",") if v.strip()]


def _option(f: dataclasses.Field) -> Callable[[Any], Any]:
    meta = f.metadata
    extra = dict(meta.get("click", {}))
    help_text = meta.get("help", "")
    default = f.default if f.default is not dataclasses.MISSING else f.default_factory()
    name = option_name(f.name)
    if f.type in ("bool", bool):
        flag = f"{name}/--no-{name[2:]}"
        return click.option(flag, f.name, default=default, show_default=True, help=help_text)
    if f.type in ("list[str]",) or isinstance(default, list):
        repeat = " (repeatable)" if "repeatable" not in help_text else ""
        return click.option(name, f.name, multiple=True, help=help_text + repeat, **extra)
    if "choices" in extra:
        kind: Any = click.Choice(extra.pop("choices"))
    elif isinstance(default, bool):
        kind = bool
    elif isinstance(default, int):
        bounded = "min" in extra or "max" in extra
        kind = click.IntRange(extra.pop("min", None), extra.pop("max", None)) if bounded else int
    elif isinstance(default, float):
        bounded = "min" in extra or "max" in extra
        kind = (
            click.FloatRange(extra.pop("min", None), extra.pop("max", None)) if bounded else float
        )
    else:
        kind = str
    required = extra.pop("required", False)
    return click.option(
        name,
        f.name,
        type=kind,
        default=None if required else default,
        required=required,
        show_default=not required and default != "",
        help=help_text,
    )


def _with_config_options(fn: Callable[..., Any]) -> Callable[..., Any]:
    for f in reversed(config_fields()):
        fn = _option(f)(fn)
    return fn


@click.command("finetune")
@_with_config_options
@click.option("--resume", is_flag=True, help="Continue the run in --out from its last checkpoint.")
def finetune(resume: bool, **values: Any) -> None:
    """PPO of a pixel policy on judged rewards, corrected for the judge's errors.

    Every update collects --episodes-per-update episodes on --num-envs environments,
    judges each final frame, turns the verdict into a reward (--reward with the rates
    of --calibration), and runs --epochs PPO epochs. Episodes, verdicts and rewards go
    to OUT/logs, metrics to OUT/metrics.jsonl and OUT/tensorboard, checkpoints to
    OUT/checkpoints (each one's policy/ runs in `rollout --policy pixel:DIR`).

    \b
    Examples:
      cua-bench finetune --tasks out/tasks --apps calculator --policy pixel:ckpt/bc \\
        --judge simulated --judge-arg e_plus=0.174 --judge-arg e_minus=0.125 \\
        --calibration calib/calibration.json --reward corrected --updates 50 --out runs/ppo
      cua-bench finetune ... --out runs/ppo --resume      # after Ctrl-C or a kill
    """
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from cua_bench.finetune import train
    from cua_bench.logs import UnverifiedLogWarning

    warnings.simplefilter("ignore", UnverifiedLogWarning)
    for f in config_fields():
        if isinstance(values[f.name], tuple):
            values[f.name] = _split_csv(values[f.name])
    if not values["os"]:
        values["os"] = FinetuneConfig().os
    cfg = FinetuneConfig(**values)

    def started(info: dict[str, Any]) -> None:
        dropped = ", ".join(f"{k} {v}" for k, v in info["tasks_dropped"].items()) or "none"
        click.echo(
            f"finetune: run {info['run_id']}: {info['tasks_kept']} task(s) kept, dropped: "
            f"{dropped}; models: {', '.join(info['groups'])}"
            + (f"; resuming after update {info['start_update']}" if info["start_update"] else ""),
            err=True,
        )
        progress.update(bar, total=cfg.updates, completed=info["start_update"])

    def updated(row: dict[str, Any]) -> None:
        head = "  ".join(f"{k} {row[k]:.3f}" for k in HEADLINE if row.get(k) == row.get(k))
        progress.update(bar, completed=row["update"], fields=head)
        progress.console.print(f"update {row['update']}: {head}", highlight=False)

    t0 = time.perf_counter()
    with Progress(
        TextColumn("[bold]finetune"),
        BarColumn(),
        MofNCompleteColumn(),
        TextColumn("{task.fields[fields]}"),
        TimeElapsedColumn(),
    ) as progress:
        bar = progress.add_task("finetune", total=cfg.updates, fields="")
        result = train(cfg, resume=resume, on_start=started, on_update=updated)
    last = result.metrics[-1] if result.metrics else {}
    click.echo(
        f"finetune: run {result.run_id}: {result.updates} update(s) in "
        f"{time.perf_counter() - t0:.1f} s; last true success "
        f"{last.get('true_success', float('nan')):.3f}; checkpoint {result.checkpoint}; "
        f"metrics {cfg.out}/metrics.jsonl"
    )
