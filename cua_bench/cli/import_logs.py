"""``cua-bench import-logs``: convert other agents' run folders into trajectory logs."""

from __future__ import annotations

from pathlib import Path

import click

from cua_bench.vocabulary import OS_NAMES, SPLIT_NAMES

FORMATS = ("session-log",)
_SHOWN_SKIPS = 5


@click.command("import-logs")
@click.argument("path", type=click.Path(path_type=Path), metavar="DIR")
@click.option(
    "--format",
    "fmt",
    type=click.Choice(FORMATS),
    required=True,
    help="Layout of DIR: session-log (the paper's UI-TARS runs: session_log.json + "
    "step_NNN.png per session folder).",
)
@click.option("--out", type=click.Path(path_type=Path), required=True, help="Log directory.")
@click.option(
    "--os", "os_name", type=click.Choice(OS_NAMES), required=True, help="OS the runs were on."
)
@click.option("--app", default=None, help="App the tasks are in (default: unknown).")
@click.option(
    "--split",
    type=click.Choice(SPLIT_NAMES),
    default="calibration",
    show_default=True,
    help="Split the episodes' tasks are put in.",
)
@click.option(
    "--skip-bad",
    is_flag=True,
    help="Leave out bad sessions (a warning line each, counted) instead of failing.",
)
@click.option("--overwrite", is_flag=True, help="Replace OUT if it exists.")
def import_logs(
    path: Path,
    fmt: str,
    out: Path,
    os_name: str,
    app: str | None,
    split: str,
    skip_bad: bool,
    overwrite: bool,
) -> None:
    """Convert the run folder(s) at DIR into a trajectory log in OUT.

    DIR is one session folder (it holds session_log.json) or a folder of them. One
    episode per session, one step per logged step with its screenshot; the final frame
    is the last step's screenshot (the logs have none after the last action), success
    is null (labels supply it). Importing the same folders with the same options gives
    the same episode ids. The log is written whole or not at all.

    \b
    Examples:
      cua-bench import-logs --format session-log runs/sessions --os macos \\
        --app "System Settings" --out logs/authors
      cua-bench label import --logs logs/authors --csv labels.csv
    """
    from cua_bench.importers.session_log import ImportOptions, import_session_logs

    options = ImportOptions(os=os_name, app=app, split=split)
    result = import_session_logs(path, out, options, skip_bad=skip_bad, overwrite=overwrite)
    for issue in result.skipped[:_SHOWN_SKIPS]:
        click.echo(f"warning: skipped {issue}", err=True)
    if len(result.skipped) > _SHOWN_SKIPS:
        more = len(result.skipped) - _SHOWN_SKIPS
        click.echo(f"warning: {more} more bad session(s) skipped", err=True)
    outcomes = ", ".join(f"{n} {k}" for k, n in result.outcomes.items())
    click.echo(
        f"wrote {result.episodes} episode(s) ({outcomes}) with {result.steps} step(s) to "
        f"{out} (run {result.run_id}, {fmt}; {len(result.skipped)} bad session(s) skipped)"
    )
