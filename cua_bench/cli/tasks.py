"""``cua-bench tasks``: browse and check the task catalogs."""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path

import click
from rich.console import Console
from rich.table import Table

from cua_bench.cli.options import (
    apps_option,
    catalog_option,
    catalog_root,
    load_catalog_from,
    os_option,
    seed_option,
)
from cua_bench.errors import CuaBenchError


@click.group()
def tasks() -> None:
    """Browse and check the task catalogs under tasks/.

    \b
    Examples:
      cua-bench tasks list
      cua-bench tasks list notes --os macos
      cua-bench tasks show text_editor
      cua-bench tasks validate
      cua-bench tasks judgeability --env sim --out out/judgeability.parquet
      cua-bench tasks pin-splits
    """


@tasks.command("list")
@click.argument("app", required=False)
@catalog_option
@os_option
@seed_option("Generation seed (which slot values each task gets).")
@click.option("--json", "as_json", is_flag=True, help="Print JSON lines instead of a table.")
@click.option(
    "--env", "env_name", default=None, help="Show which apps this environment supports (e.g. sim)."
)
def list_cmd(
    app: str | None,
    catalog: Path | None,
    oses: tuple[str, ...],
    seed: int,
    as_json: bool,
    env_name: str | None,
) -> None:
    """List the apps, or the generated tasks of one APP.

    \b
    Examples:
      cua-bench tasks list
      cua-bench tasks list --env sim
      cua-bench tasks list calculator --os windows
    """
    console = Console()
    if app is not None:
        from cua_bench.tasks import generate_tasks

        cat = load_catalog_from(catalog)
        generated = generate_tasks(cat, seed=seed, oses=oses, apps=[app])
        if as_json:
            for t in generated:
                click.echo(json.dumps(t.model_dump(mode="json")))
            return
        table = Table(title=f"{len(generated)} tasks of {generated[0].app if generated else app}")
        for col in ("task_id", "instruction"):
            table.add_column(col, overflow="fold")
        for t in generated:
            table.add_row(t.task_id, t.instruction)
        console.print(table)
        return
    from cua_bench.tasks import catalog_overview

    root = catalog_root(catalog)
    overview = catalog_overview(root)  # counted, not validated: `tasks validate` does that
    supported: dict[str, bool] | None = None
    if env_name is not None:
        from cua_bench.envs.registry import env_id, supports

        env_id(env_name)
        supported = {row.id: supports(env_name, row.id) for row, _n in overview}
    if as_json:
        for row, n in overview:
            extra = {"supported": supported[row.id]} if supported is not None else {}
            click.echo(json.dumps({**row.model_dump(), "templates": n, **extra}))
        return
    columns = ["row", "app", "category", "macOS", "Windows", "Linux", "templates"]
    table = Table(title=f"{len(overview)} apps in {root}")
    for col in columns + ([env_name] if supported is not None else []):
        table.add_column(col)
    for row, n in overview:
        names = row.names
        cells = [str(row.row), row.id, row.category, names.macos, names.windows, names.linux]
        cells.append(str(n))
        if supported is not None:
            cells.append("yes" if supported[row.id] else "-")
        table.add_row(*cells)
    console.print(table)
    if supported is not None:
        n = sum(supported.values())
        click.echo(
            f"{n} of {len(supported)} apps ({n * 180:,} of {len(supported) * 180:,} tasks) run on {env_name}"
        )


@tasks.command("show")
@click.argument("ident")
@catalog_option
@seed_option("Generation seed.")
def show_cmd(ident: str, catalog: Path | None, seed: int) -> None:
    """Show one task (by task id or logical id) as JSON, or an app's templates.

    \b
    Examples:
      cua-bench tasks show text_editor
      cua-bench tasks show linux.text_editor.font_size.0c1d2e3f4a
    """
    from cua_bench.tasks import generate_tasks
    from cua_bench.tasks.catalog import suggest

    cat = load_catalog_from(catalog)
    parts = ident.split(".")
    if len(parts) == 1:
        app = cat.app(ident)
        click.echo(
            f"{app.row.id} (row {app.row.row}, {app.row.category}): "
            f"{app.row.names.macos} / {app.row.names.windows} / {app.row.names.linux}"
        )
        click.echo(f"{len(app.templates)} templates in {app.file}:")
        for t in app.templates:
            first = t.text[0] if isinstance(t.text[0], str) else next(iter(t.text[0].values()))
            click.echo(f"  {t.id}: {first}")
        return
    app_id = parts[1] if parts[0] in ("macos", "windows", "linux") else parts[0]
    found = [
        t
        for t in generate_tasks(cat, seed=seed, apps=[app_id])
        if ident in (t.task_id, t.logical_task_id)
    ]
    if not found:
        known = [t.task_id for t in generate_tasks(cat, seed=seed, apps=[app_id])]
        raise CuaBenchError(
            f"no task {ident!r} in app {app_id!r} for seed {seed}{suggest(ident, known)}"
        )
    for t in found:
        click.echo(json.dumps(t.model_dump(mode="json"), indent=2))


@tasks.command("validate")
@catalog_option
@apps_option
@seed_option("Generation seed to validate.")
def validate_cmd(catalog: Path | None, apps: tuple[str, ...] | None, seed: int) -> None:
    """Load, generate and lint the catalog; exit 2 if any rule is broken.

    Checks every rule tasks must pass: 60 tasks per app and OS, at least 15 templates
    per app, at most 6 tasks per template, distinct instructions, no unfilled
    placeholder, valid checkers and setups, the OS wording lint, archive checkers that
    look inside the archive, "leave the rest as it is" instructions whose checker checks
    the rest, phrasings that do not contradict "cannot edit", and menu paths quoted by
    the simulated apps' instructions that exist in the simulated menus.

    \b
    Example:
      cua-bench tasks validate --apps notes,calendar
    """
    from cua_bench.tasks import check_generated, generate_detailed

    cat = load_catalog_from(catalog)
    generated = generate_detailed(cat, seed=seed, apps=apps)
    problems = check_generated(cat, generated, full=apps is None)
    from cua_bench.envs.sim.menu_lint import lint_menu_paths  # runs the simulated desktop

    problems += lint_menu_paths(g.task for g in generated)
    per_os = Counter(g.task.os for g in generated)
    checkable = sum(g.task.checker is not None for g in generated)
    click.echo(
        f"{len({g.task.app for g in generated})} apps, {len(generated)} tasks "
        f"({', '.join(f'{o}: {n}' for o, n in per_os.items())}), {checkable} with a checker"
    )
    for p in problems:
        click.echo(str(p), err=True)
    if problems:
        raise CuaBenchError(f"{len(problems)} problem(s) in {cat.root}")
    click.echo("catalog OK")


@tasks.command("judgeability")
@catalog_option
@apps_option
@os_option
@seed_option("Generation seed (which slot values each task gets).")
@click.option(
    "--env",
    "env_name",
    default="sim",
    show_default=True,
    help="Environment (only sim has oracles).",
)
@click.option("--episode-seed", default=0, show_default=True, help="Seed of the episodes compared.")
@click.option(
    "--out",
    type=click.Path(path_type=Path, dir_okay=False),
    required=True,
    help="Parquet file to write (TaskJudgeability rows).",
)
@click.option("--overwrite", is_flag=True, help="Replace --out if it exists.")
@click.option(
    "--near-misses/--no-near-misses",
    default=True,
    show_default=True,
    help="Also try every near-miss mode and list the honest and the dropped ones.",
)
@click.option(
    "--max-steps",
    default=40,
    show_default=True,
    type=click.IntRange(1, 500),
    help="Step budget of the near-miss episodes tried (as a rollout's --max-steps).",
)
def judgeability_cmd(
    catalog: Path | None,
    apps: tuple[str, ...] | None,
    oses: tuple[str, ...],
    seed: int,
    env_name: str,
    episode_seed: int,
    out: Path,
    overwrite: bool,
    near_misses: bool,
    max_steps: int,
) -> None:
    """Compute success_visible (and the honest near misses) for every task the
    environment supports.

    The oracle solves each task; the same seed is replayed without its committing
    action (the last one after which the checker turned true); success is visible when
    the two final frames differ outside the clock and notifications. With
    --near-misses (the default), every near-miss mode is tried too: a mode is kept when
    it fails the checker and ends neither on the success frame nor on the start frame,
    and dropped (with the reason) otherwise.

    \b
    Example:
      cua-bench tasks judgeability --env sim --apps mail,notes --out out/judgeability.parquet
    """
    import io

    import pyarrow.parquet as pq
    from rich.progress import Progress

    from cua_bench.envs.registry import resolve_env, supported_apps
    from cua_bench.io import atomic_write_bytes
    from cua_bench.schema import TaskJudgeability, to_table
    from cua_bench.splits.build import PARQUET_OPTIONS
    from cua_bench.tasks import generate_tasks

    if resolve_env(env_name) != "sim":
        raise CuaBenchError(f"--env {env_name}: only the simulated desktop (sim) has oracles")
    if out.exists() and not overwrite:
        raise CuaBenchError(f"{out} already exists; pass --overwrite to replace it")
    from cua_bench.envs.sim import SimDesktopEnv
    from cua_bench.envs.sim.judgeability import judge_task

    cat = load_catalog_from(catalog)
    sim_apps = supported_apps(env_name)
    if apps is not None:
        unsupported = [a for a in apps if a not in sim_apps]
        if unsupported:
            raise CuaBenchError(
                f"--apps {', '.join(unsupported)}: not supported by {env_name} "
                f"(supported: {', '.join(sorted(sim_apps))})"
            )
    todo = generate_tasks(cat, seed=seed, oses=oses, apps=apps or sorted(sim_apps))
    from cua_bench.envs.sim.near_miss import NearMissScreen

    env = SimDesktopEnv()
    screen = NearMissScreen(SimDesktopEnv(), max_steps=max_steps, catalog=cat)
    rows = []
    with Progress(transient=True) as progress:
        bar = progress.add_task("judgeability", total=len(todo))
        for task in todo:
            row = judge_task(task, episode_seed, env=env)
            if near_misses:
                screening = screen.screen(task, episode_seed, exhaustive=True)
                row.near_misses = screening.kept()
                row.near_misses_dropped = screening.dropped()
            rows.append(row)
            progress.advance(bar)
    buffer = io.BytesIO()
    pq.write_table(to_table(rows, TaskJudgeability), buffer, **PARQUET_OPTIONS)
    atomic_write_bytes(out, buffer.getvalue())
    counts = Counter((r.app, r.success_visible) for r in rows)
    without = Counter(r.app for r in rows if not r.near_misses)
    for app in sorted({r.app for r in rows}):
        vis, hidden, unsolved = (counts[app, v] for v in (True, False, None))
        line = (
            f"{app}: success visible on {vis} of {vis + hidden + unsolved} tasks"
            f" ({hidden} not visible, {unsolved} not solved by the oracle)"
        )
        if near_misses:
            line += f"; {without[app]} with no honest near miss"
        click.echo(line)
    click.echo(f"wrote {len(rows)} rows to {out}")


def _register() -> None:
    from cua_bench.cli.split_pins import pin_splits_cmd, snapshot_cmd

    tasks.add_command(pin_splits_cmd)
    tasks.add_command(snapshot_cmd)


_register()
