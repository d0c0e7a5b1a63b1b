"""The ``cua-bench`` command group: one module per command, errors as exit code 2."""

from __future__ import annotations

import click

from cua_bench import __version__
from cua_bench.errors import CuaBenchError


class CuaBenchGroup(click.Group):
    """A group that reports :class:`CuaBenchError` as one line on stderr and its exit
    code (2; 130 for an interrupted run), an OS error (a full or read-only disk, a
    missing permission) as one line and exit 2, and Ctrl-C as one line and exit 130."""

    def invoke(self, ctx: click.Context) -> object:
        try:
            return super().invoke(ctx)
        except CuaBenchError as err:
            click.echo(f"error: {err}", err=True)
            ctx.exit(err.exit_code)
        except OSError as err:
            if not err.strerror:
                raise
            where = f"{err.filename}: " if err.filename else ""
            click.echo(f"error: {where}{err.strerror}", err=True)
            ctx.exit(2)
        except KeyboardInterrupt:
            click.echo("error: interrupted", err=True)
            ctx.exit(130)


@click.group(cls=CuaBenchGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="cua-bench")
def main() -> None:
    """cua-bench: tasks, environments, judges and PPO for computer-use agents.

    \b
    Example:
      cua-bench build-splits --out out/tasks
    """


def _register() -> None:
    from cua_bench.cli.build_splits import build_splits
    from cua_bench.cli.calibrate_judge import calibrate_judge
    from cua_bench.cli.evaluate import evaluate
    from cua_bench.cli.finetune import finetune
    from cua_bench.cli.import_cmd import import_cmd
    from cua_bench.cli.import_logs import import_logs
    from cua_bench.cli.judge import judge
    from cua_bench.cli.label import label
    from cua_bench.cli.pretrain import pretrain
    from cua_bench.cli.rollout import rollout
    from cua_bench.cli.tasks import tasks

    main.add_command(build_splits)
    main.add_command(calibrate_judge)
    main.add_command(evaluate)
    main.add_command(finetune)
    main.add_command(import_cmd)
    main.add_command(import_logs)
    main.add_command(judge)
    main.add_command(label)
    main.add_command(pretrain)
    main.add_command(rollout)
    main.add_command(tasks)


_register()
