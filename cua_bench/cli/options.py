"""Options shared by several commands, declared once."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

import click

from cua_bench.vocabulary import DEFAULT_SCREENSHOT_FORMAT, SCREENSHOT_FORMATS


def _split_csv(
    _ctx: click.Context, _param: click.Parameter, value: tuple[str, ...]
) -> tuple[str, ...] | None:
    """Accept ``--apps a,b --apps c`` as (a, b, c); ``None`` when not given."""
    items = tuple(v.strip() for chunk in value for v in chunk.split(",") if v.strip())
    return items or None


def _split_os(
    ctx: click.Context, param: click.Parameter, value: tuple[str, ...]
) -> tuple[str, ...]:
    from cua_bench.vocabulary import GENERATED_OSES

    items = _split_csv(ctx, param, value) or GENERATED_OSES
    bad = [o for o in items if o not in GENERATED_OSES]
    if bad:
        raise click.BadParameter(
            f"unknown OS {', '.join(bad)}; choose from {', '.join(GENERATED_OSES)}"
        )
    return tuple(o for o in GENERATED_OSES if o in items)


def catalog_option(fn: Callable[..., Any]) -> Callable[..., Any]:
    return click.option(
        "--catalog",
        type=click.Path(path_type=Path, file_okay=False),
        default=None,
        help="Task catalog directory (default: the shipped tasks/, or $CUA_BENCH_CATALOG).",
    )(fn)


def seed_option(
    help_text: str = "Seed; the same seed gives the same output.",
) -> Callable[..., Any]:
    return click.option("--seed", type=int, default=0, show_default=True, help=help_text)


def os_option(fn: Callable[..., Any]) -> Callable[..., Any]:
    return click.option(
        "--os",
        "oses",
        multiple=True,
        callback=_split_os,
        help="OS(es) to include, comma-separated or repeated: macos, windows, linux (default: all).",
    )(fn)


def apps_option(fn: Callable[..., Any]) -> Callable[..., Any]:
    return click.option(
        "--apps",
        multiple=True,
        callback=_split_csv,
        help="App ids to include, comma-separated or repeated (default: all).",
    )(fn)


def screenshot_format_option(fn: Callable[..., Any]) -> Callable[..., Any]:
    return click.option(
        "--screenshot-format",
        type=click.Choice(SCREENSHOT_FORMATS),
        default=None,
        help=f"How logged frames are encoded, all lossless and read by Pillow: qoi (fastest, "
        f"and smallest in a log), tga (fast, decoded fast by plain Pillow), webp (smallest "
        f"as a file), png (default: {DEFAULT_SCREENSHOT_FORMAT}; a resume keeps the run's).",
    )(fn)


def catalog_root(path: Path | None) -> Path:
    """``--catalog``, or the default catalog directory."""
    from cua_bench.resources import default_catalog_dir

    return path or default_catalog_dir()


def load_catalog_from(path: Path | None) -> Any:
    """The catalog at ``path``, or the default one."""
    from cua_bench.tasks import load_catalog

    return load_catalog(catalog_root(path))


def skip_bad_option(fn: Callable[..., Any]) -> Callable[..., Any]:
    return click.option(
        "--skip-bad",
        is_flag=True,
        help="Leave out bad records of imported datasets (counted, and listed on stderr) "
        "instead of failing; missing files and unknown layouts still fail.",
    )(fn)


def echo_skipped(results: Any, *, limit: int = 5) -> None:
    """One warning line per skipped record (the first few of each source) on stderr."""
    for res in results:
        for issue in res.skipped[:limit]:
            click.echo(f"warning: skipped {issue}", err=True)
        if len(res.skipped) > limit:
            click.echo(
                f"warning: {len(res.skipped) - limit} more bad {res.source} record(s) skipped",
                err=True,
            )
