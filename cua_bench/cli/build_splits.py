"""``cua-bench build-splits``: generate the tasks, split them, write a DatasetDict."""

from __future__ import annotations

from pathlib import Path

import click

from cua_bench.cli.options import (
    apps_option,
    catalog_option,
    load_catalog_from,
    os_option,
    seed_option,
    skip_bad_option,
)
from cua_bench.cli.split_pins import pins_options, resolve_pins_option


def _parse_imports(
    _ctx: click.Context, _param: click.Parameter, values: tuple[str, ...]
) -> tuple[tuple[str, Path], ...]:
    """``--import omniact=PATH`` -> (('omniact', Path(PATH)), ...)."""
    from cua_bench.importers import SOURCE_NAMES

    out = []
    for value in values:
        source, sep, path = value.partition("=")
        if not sep or not source.strip() or not path.strip():
            raise click.BadParameter(
                f"{value!r} is not SOURCE=PATH; SOURCE is one of {', '.join(SOURCE_NAMES)}"
            )
        out.append((source.strip(), Path(path.strip())))
    return tuple(out)


@click.command("build-splits")
@click.option(
    "--out", type=click.Path(path_type=Path), required=True, help="Output directory (Hub layout)."
)
@seed_option("Split seed: which tasks go to rl_train / rl_test / calibration.")
@click.option(
    "--task-seed",
    type=int,
    default=0,
    show_default=True,
    help="Generation seed: the slot values of each task.",
)
@os_option
@apps_option
@click.option(
    "--holdout",
    type=click.Choice(["tasks", "templates"]),
    default="tasks",
    show_default=True,
    help="Split unit: single logical tasks (the paper), or whole templates (harder generalization).",
)
@catalog_option
@click.option(
    "--import",
    "imports",
    multiple=True,
    metavar="SOURCE=PATH",
    callback=_parse_imports,
    help="Add a dataset's task descriptions to the RL pool, repeatable: omniact=PATH "
    "(folder, data.zip or split .json), gui-world=PATH (Annotation folder or .jsonl), "
    "guide=PATH (Parquet file or folder).",
)
@click.option(
    "--import-split",
    type=click.Choice(["rl_train", "rl_test"]),
    default="rl_train",
    show_default=True,
    help="RL split the imported tasks join.",
)
@skip_bad_option
@pins_options
@click.option("--overwrite", is_flag=True, help="Replace OUT if it exists.")
def build_splits(
    out: Path,
    seed: int,
    task_seed: int,
    oses: tuple[str, ...],
    apps: tuple[str, ...] | None,
    holdout: str,
    catalog: Path | None,
    imports: tuple[tuple[str, Path], ...],
    import_split: str,
    skip_bad: bool,
    pins_path: Path | None,
    no_pins: bool,
    overwrite: bool,
) -> None:
    """Generate every task, assign 20/20/20 splits per app, and write a DatasetDict.

    Writes OUT/data/<split>-*.parquet, OUT/metadata/split_assignment.parquet,
    OUT/build_info.json and a README.md data card; datasets.load_dataset(OUT) loads
    it. Nothing is written unless the whole build succeeds.

    With --import, task descriptions of OmniAct, GUI-World and GUIDE (as their authors
    release them, from a local path) join the RL pool, deduplicated by normalized
    instruction; the card gives per-source counts and licences.

    The catalog's split pin table (split_pins.yaml, written by cua-bench tasks
    pin-splits) gives each task of a revised template the split of the task it
    replaces, so unchanged tasks keep their split across generator versions; --pins
    names another table, --no-pins uses none.

    \b
    Examples:
      cua-bench build-splits --out out/tasks
      cua-bench build-splits --out out/mac --os macos --apps notes,calendar --seed 1
      cua-bench build-splits --out out/tpl --holdout templates --overwrite
      cua-bench build-splits --out out/raw --no-pins
      cua-bench build-splits --out out/rl --import omniact=~/data/omniact \\
          --import gui-world=~/data/GUI-World --import guide=~/data/GUIDE --skip-bad
    """
    from cua_bench.io import check_output_dir

    check_output_dir(out, overwrite=overwrite)  # before the catalog is even read
    from cua_bench.splits import build_splits as build

    pins = resolve_pins_option(pins_path, no_pins)
    cat = load_catalog_from(catalog)
    result = build(
        out,
        cat,
        seed=seed,
        task_seed=task_seed,
        oses=oses,
        apps=apps,
        holdout=holdout,
        overwrite=overwrite,
        imports=imports,
        import_split=import_split,
        skip_bad=skip_bad,
        pins=pins,
    )
    counts = ", ".join(f"{s}: {n}" for s, n in result.counts.items())
    click.echo(f"wrote {len(result.tasks)} tasks ({counts}) to {result.out_dir}")
    used = result.info.get("split_pins")
    if used:
        click.echo(
            f"  split pins: {used['pinned']} logical tasks take the split of the generator "
            f"{used['base_generator_version']} task they replace ({used['file']})"
        )
    for source, stats in (result.info.get("imports") or {}).items():
        click.echo(
            f"  {source}: {stats['kept']} imported of {stats['rows_read']} rows "
            f"({stats['duplicates_within'] + stats['duplicates_across']} duplicates, "
            f"{stats['skipped']} bad records skipped)"
        )
        if stats["skipped"]:
            kinds = ", ".join(f"{k}: {n}" for k, n in stats["skipped_by_kind"].items())
            click.echo(
                f"warning: {source}: skipped {stats['skipped']} bad records ({kinds})", err=True
            )
