"""``cua-bench pretrain``: behaviour-clone the pixel policy on oracle trajectories."""

from __future__ import annotations

import warnings
from pathlib import Path

import click


@click.command("pretrain")
@click.option(
    "--logs",
    type=click.Path(path_type=Path),
    required=True,
    help="Log of oracle rollouts on rl_train tasks (other splits are refused and counted).",
)
@click.option(
    "--out", type=click.Path(path_type=Path), required=True, help="Checkpoint directory to write."
)
@click.option("--epochs", type=click.IntRange(1), default=30, show_default=True)
@click.option("--batch-size", type=click.IntRange(1), default=16, show_default=True)
@click.option("--lr", type=click.FloatRange(min=0, min_open=True), default=1e-3, show_default=True)
@click.option("--seed", type=int, default=0, show_default=True)
@click.option(
    "--grid",
    default="64x40",
    show_default=True,
    help="Click grid of the new policy, COLUMNSxROWS (a click lands on a cell's centre).",
)
@click.option("--overwrite", is_flag=True, help="Replace an existing --out.")
def pretrain(
    logs: Path,
    out: Path,
    epochs: int,
    batch_size: int,
    lr: float,
    seed: int,
    grid: str,
    overwrite: bool,
) -> None:
    """Train a new pixel policy to imitate the successful rl_train episodes of LOGS.

    The result is an imperfect starting policy for `cua-bench finetune --policy
    pixel:CHECKPOINT`. Episodes of calibration or rl_test tasks never enter it: they
    are refused and counted by split. The same logs and seed give the same weights.

    \b
    Example:
      cua-bench rollout --tasks out/tasks --split rl_train --apps calculator \\
        --policy oracle --out logs/demos
      cua-bench pretrain --logs logs/demos --out ckpt/pixel-bc --epochs 30
    """
    from rich.progress import Progress

    from cua_bench.errors import CuaBenchError
    from cua_bench.logs import UnverifiedLogWarning
    from cua_bench.pretrain import pretrain as run

    warnings.simplefilter("ignore", UnverifiedLogWarning)
    from cua_bench.policies.pixel import PixelConfig

    cols, sep, rows = grid.lower().partition("x")
    if not (sep and cols.isdigit() and rows.isdigit() and int(cols) >= 2 and int(rows) >= 2):
        raise CuaBenchError(f"--grid {grid!r}: expected COLUMNSxROWS, e.g. 32x20")
    config = PixelConfig(grid_x=int(cols), grid_y=int(rows))
    if not logs.is_dir():
        raise CuaBenchError(f"--logs {logs}: no such log directory")
    with Progress(transient=True) as bar:
        task = bar.add_task("pretrain", total=epochs)
        result = run(
            logs, out, epochs=epochs, batch_size=batch_size, lr=lr, seed=seed,
            config=config, overwrite=overwrite, progress=lambda _loss: bar.advance(task),
        )  # fmt: skip
    d = result.demonstrations
    refused = ", ".join(f"{k} {v}" for k, v in d.refused_by_split.items()) or "none"
    click.echo(
        f"pretrain: {result.episodes} rl_train episode(s), {result.steps} step(s) cloned; "
        f"refused by split: {refused}; unsuccessful episodes skipped: {d.unsuccessful}; "
        f"steps the pixel policy cannot express: {d.inexpressible_steps}"
    )
    click.echo(
        f"loss {result.losses[0]:.3f} -> {result.losses[-1]:.3f} over {len(result.losses)} "
        f"epoch(s), action-kind accuracy {result.kind_accuracy:.3f}, {result.seconds:.1f} s; "
        f"wrote {out}"
    )
