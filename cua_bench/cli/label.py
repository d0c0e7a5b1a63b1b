"""``cua-bench label``: import human done / not-done labels from CSV, export them back."""

from __future__ import annotations

import warnings
from pathlib import Path

import click

_LOGS = click.option(
    "--logs",
    type=click.Path(path_type=Path),
    required=True,
    help="Log directory written by `cua-bench rollout`.",
)


@click.group("label")
def label() -> None:
    """Human labels of episodes: done (1), not done (0) or can't tell (empty).

    \b
    CSV columns (with a header): episode_id,done,labeller,basis,note
      basis: trajectory (looked at every step) or final_only (the final frame only)
      note: optional; labeller: optional when --labeller is given
    """


@label.command("import")
@_LOGS
@click.option(
    "--csv",
    "csv_path",
    type=click.Path(path_type=Path, dir_okay=False),
    required=True,
    help="Label CSV (UTF-8): episode_id,done,labeller,basis,note.",
)
@click.option(
    "--labeller",
    default=None,
    help="Labeller for rows whose labeller column is absent or empty.",
)
def import_cmd(logs: Path, csv_path: Path, labeller: str | None) -> None:
    """Check a label CSV against the log and append it whole, or refuse it whole.

    Refused, naming the line, with nothing written: an episode id not in the log, a
    done other than 1, 0 or empty, a basis other than trajectory or final_only, a
    missing column, non-UTF-8 text, and one labeller's differing rows for one episode.
    Exact duplicate rows count once. A later import relabelling an episode wins.

    \b
    Example:
      cua-bench label import --logs logs/calib --csv labels.csv --labeller alice
    """
    from cua_bench.labels import import_labels
    from cua_bench.logs import UnverifiedLogWarning

    warnings.simplefilter("ignore", UnverifiedLogWarning)
    result = import_labels(logs, csv_path, labeller=labeller)
    dup = f"; {result.duplicates} duplicate row(s) counted once" if result.duplicates else ""
    click.echo(
        f"imported {len(result.labels)} label(s) by {len(result.labellers)} labeller(s) "
        f"on {result.episodes} episode(s) from {csv_path} into {logs}{dup}"
    )


@label.command("export")
@_LOGS
@click.option(
    "--out",
    type=click.Path(path_type=Path, dir_okay=False),
    required=True,
    help="CSV file to write (replaced atomically).",
)
@click.option(
    "--all",
    "all_rows",
    is_flag=True,
    help="Every label ever written, superseded ones too (a history: it does not "
    "re-import where a label changed).",
)
def export_cmd(logs: Path, out: Path, all_rows: bool) -> None:
    """Write the latest label per episode and labeller as CSV, sorted by episode id then
    labeller; the file re-imports with `cua-bench label import`.

    \b
    Example:
      cua-bench label export --logs logs/calib --out labels.csv
    """
    from cua_bench.labels import export_labels
    from cua_bench.logs import UnverifiedLogWarning

    warnings.simplefilter("ignore", UnverifiedLogWarning)
    labels = export_labels(logs, out, all_rows=all_rows)
    labellers = len({lab.labeller for lab in labels})
    episodes = len({lab.episode_id for lab in labels})
    which = "label row(s) (all written)" if all_rows else "latest label(s)"
    click.echo(
        f"exported {len(labels)} {which} by {labellers} labeller(s) on {episodes} "
        f"episode(s) from {logs} to {out}"
    )
