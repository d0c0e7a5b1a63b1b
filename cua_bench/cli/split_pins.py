"""``cua-bench tasks pin-splits`` and ``tasks snapshot``: keep splits stable across
generator versions (see :mod:`cua_bench.splits.pins`)."""

from __future__ import annotations

from collections import Counter, defaultdict
from collections.abc import Callable
from pathlib import Path
from typing import Any

import click

from cua_bench.cli.options import catalog_option, load_catalog_from
from cua_bench.errors import CuaBenchError


def pins_options(fn: Callable[..., Any]) -> Callable[..., Any]:
    """``--pins PATH`` / ``--no-pins``: which split pin table to honour."""
    fn = click.option(
        "--no-pins",
        is_flag=True,
        help="Honour no split pin table: every task is assigned under its own id.",
    )(fn)
    return click.option(
        "--pins",
        "pins_path",
        type=click.Path(path_type=Path, dir_okay=False),
        default=None,
        help="Split pin table to honour (default: the catalog's split_pins.yaml, if any).",
    )(fn)


def resolve_pins_option(pins_path: Path | None, no_pins: bool) -> Any:
    """The ``pins=`` argument of build_splits for ``--pins`` / ``--no-pins``."""
    from cua_bench.splits.build import CATALOG_PINS

    if pins_path is not None and no_pins:
        raise click.UsageError("give --pins PATH or --no-pins, not both")
    if no_pins:
        return None
    return pins_path if pins_path is not None else CATALOG_PINS


def _name(path: Path) -> str:
    try:
        return path.resolve().relative_to(Path.cwd().resolve()).as_posix()
    except ValueError:
        return str(path)


@click.command("pin-splits")
@catalog_option
@click.option(
    "--base",
    type=click.Path(path_type=Path, dir_okay=False),
    default=None,
    help="Snapshot of the previous generator version (default: the newest one under "
    "the catalog's history/ older than this generator).",
)
@click.option(
    "--out",
    type=click.Path(path_type=Path, dir_okay=False),
    default=None,
    help="Pin table to write (default: the catalog's split_pins.yaml).",
)
@click.option(
    "--check",
    is_flag=True,
    help="Write nothing; exit 2 if the table at --out differs from the one this catalog needs.",
)
def pin_splits_cmd(catalog: Path | None, base: Path | None, out: Path | None, check: bool) -> None:
    """Pin every changed task to the split of the task it replaces.

    Compares the catalog's tasks (the base's task seed, every app and OS) with the base
    snapshot: a task whose id is in the base is unchanged and keeps its split; a new
    id (a template bumped to a new revision, new slot values) is pinned to the base
    task at the same app, template and draw position, or, when that one is still there
    or missing, to another replaced task of its app. build-splits honours the table, so
    unchanged tasks keep their split and changed ones take their predecessor's. Writes
    atomically; warns about tasks that kept their id although their text, setup or
    checker changed (bump that template's revision).

    \b
    Examples:
      cua-bench tasks pin-splits
      cua-bench tasks pin-splits --check
    """
    from cua_bench.io import atomic_write_text
    from cua_bench.splits.assign import assign_splits
    from cua_bench.splits.history import (
        content_digest,
        draw_positions,
        latest_snapshot,
        read_snapshot,
    )
    from cua_bench.splits.pins import PINS_FILE, SplitPins, pins_text, plan_pins, relative_name
    from cua_bench.tasks import GENERATOR_VERSION, generate_tasks

    cat = load_catalog_from(catalog)
    out = out or cat.root / PINS_FILE
    base_path = base or latest_snapshot(cat.root, before=GENERATOR_VERSION)
    snap = read_snapshot(base_path)
    seed = snap.header["task_seed"]
    current = generate_tasks(cat, seed=seed)
    positions = draw_positions(cat, seed=seed)
    plan = plan_pins(snap, positions, {t.task_id: content_digest(t) for t in current})
    table = SplitPins(
        pins=plan.pins,
        generator_version=GENERATOR_VERSION,
        base=relative_name(base_path, out.parent),
        base_generator_version=snap.generator_version,
    )
    assignment = assign_splits(
        current, seed=snap.header["split_seed"], holdout=snap.header["holdout"], pins=plan.pins
    )
    base_logical = snap.by_logical
    base_split = {r.split_key: r.split for r in base_logical.values()}
    moved = sorted(
        lid
        for lid, split in assignment.items()
        if plan.pins.get(lid, lid) in base_split and base_split[plan.pins.get(lid, lid)] != split
    )
    click.echo(
        f"base: generator {snap.generator_version}, {_name(base_path)} "
        f"({len(base_logical)} logical tasks)"
    )
    click.echo(
        f"this catalog: generator {GENERATOR_VERSION}, {len(positions)} logical tasks "
        f"({len(current)} tasks) in {len({a for a, _, _ in positions.values()})} apps"
    )
    click.echo(f"  unchanged: {len(plan.unchanged)} (same id: they keep their split)")
    click.echo(
        f"  pinned: {len(plan.by_position) + len(plan.by_app)} (take the split of the task they "
        f"replace: {len(plan.by_position)} at the same template and draw position, "
        f"{len(plan.by_app)} elsewhere in their app)"
    )
    click.echo(f"  new without predecessor: {len(plan.new)}")
    revisions = {(a, t.id): t.revision for a in cat.app_ids() for t in cat.app(a).templates}
    for (app, template), n in sorted(plan.per_template().items()):
        rev = revisions.get((app, template), 1)
        click.echo(f"  {app}/{template} (revision {rev}): {n} pinned")
    _warn(plan, moved, cat)
    text = pins_text(table)
    if check:
        have = out.read_text(encoding="utf-8") if out.exists() else None
        if have != text:
            raise CuaBenchError(
                f"{out} is out of date ({len(plan.pins)} pins needed); "
                "regenerate it with cua-bench tasks pin-splits"
            )
        click.echo(f"{_name(out)} is up to date ({len(plan.pins)} pins)")
        return
    atomic_write_text(out, text)
    click.echo(f"wrote {len(plan.pins)} pins to {_name(out)}")


def _warn(plan: Any, moved: list[str], cat: Any) -> None:
    stale: dict[tuple[str, str], list[str]] = defaultdict(list)
    for task_id, app, template in plan.changed_content:
        stale[app, template].append(task_id)
    for (app, template), ids in sorted(stale.items()):
        file = cat.app(app).file if app in cat.app_catalogs else app
        click.echo(
            f"warning: {len(ids)} task(s) of {app}/{template} kept their id but their text, "
            f"setup or checker changed (e.g. {ids[0]}): bump the template's revision in {file}",
            err=True,
        )
    if plan.new:
        apps = Counter(lid.split(".")[0] for lid in plan.new)
        click.echo(
            f"warning: {len(plan.new)} new task(s) have no task to replace, so the splits of "
            f"{', '.join(sorted(apps))} are drawn afresh",
            err=True,
        )
    if moved:
        click.echo(
            f"warning: {len(moved)} task(s) do not keep their base split (e.g. {moved[0]})",
            err=True,
        )


@click.command("snapshot")
@catalog_option
@pins_options
@click.option(
    "--out",
    type=click.Path(path_type=Path, dir_okay=False),
    default=None,
    help="Snapshot file (default: the catalog's history/generator-<version>.jsonl.gz).",
)
@click.option("--overwrite", is_flag=True, help="Replace --out if it exists.")
def snapshot_cmd(
    catalog: Path | None, pins_path: Path | None, no_pins: bool, out: Path | None, overwrite: bool
) -> None:
    """Write the history snapshot of this generator version (task seed 0, split seed 0).

    Every generated task's ids, template, draw position, split (with the pin table)
    and content digest: the base the next generator version's pin-splits compares
    against. Run it when a generator version is released.

    \b
    Example:
      cua-bench tasks snapshot
    """
    from cua_bench.splits.assign import assign_splits
    from cua_bench.splits.build import catalog_digest, resolve_pins
    from cua_bench.splits.history import (
        HISTORY_DIR,
        draw_positions,
        snapshot_records,
        write_snapshot,
    )
    from cua_bench.tasks import GENERATOR_VERSION, generate_tasks

    cat = load_catalog_from(catalog)
    out = out or cat.root / HISTORY_DIR / f"generator-{GENERATOR_VERSION}.jsonl.gz"
    if out.exists() and not overwrite:
        raise CuaBenchError(f"{out} already exists; pass --overwrite to replace it")
    table = resolve_pins(resolve_pins_option(pins_path, no_pins), cat.root)
    tasks = generate_tasks(cat, seed=0)
    pins = table.applied(t.logical_task_id for t in tasks) if table else {}
    assignment = assign_splits(tasks, seed=0, holdout="tasks", pins=pins)
    records = snapshot_records(tasks, assignment, draw_positions(cat, seed=0), pins)
    header = {
        "generator_version": GENERATOR_VERSION,
        "task_seed": 0,
        "split_seed": 0,
        "holdout": "tasks",
        "catalog_sha256": catalog_digest(cat),
    }
    write_snapshot(out, records, header)
    click.echo(f"wrote {len(records)} tasks of generator {GENERATOR_VERSION} to {_name(out)}")
