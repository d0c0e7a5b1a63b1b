"""Write a task ``DatasetDict`` in the Hugging Face Hub's layout.

::

    OUT/
      README.md                              data card (YAML configs, features, counts)
      data/<split>-00000-of-00001.parquet    one file per split, rows sorted by task id
      metadata/split_assignment.parquet      task id, OS, app, template, split
      build_info.json                        seeds, versions, catalog hash, counts

``datasets.load_dataset(OUT)`` loads it with its splits. The same inputs and seeds give
byte-identical files.
"""

from __future__ import annotations

import hashlib
import json
from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq

from cua_bench.errors import CuaBenchError
from cua_bench.importers import (
    IMPORTER_VERSION,
    AppIndex,
    ImportResult,
    import_source,
    merge_imported,
    source_name,
)
from cua_bench.io import atomic_directory, atomic_write_text, check_output_dir
from cua_bench.schema import SCHEMA_VERSION, SPLIT_NAMES, SplitAssignment, Task, to_table
from cua_bench.splits.assign import assign_splits, assignment_table, with_splits
from cua_bench.splits.card import render_task_card
from cua_bench.splits.pins import PINS_FILE, SplitPins, read_pins, relative_name
from cua_bench.tasks import GENERATOR_VERSION, Catalog, check_generated, generate_detailed

PARQUET_OPTIONS: dict[str, Any] = {"compression": "zstd", "write_statistics": True}
CATALOG_PINS = "catalog"
"""``pins=`` default of :func:`build_splits`: the catalog's ``split_pins.yaml`` if it has one."""


@dataclass
class BuildResult:
    """What a build wrote."""

    out_dir: Path
    tasks: list[Task]
    counts: dict[str, int]
    info: dict[str, Any] = field(default_factory=dict)


def catalog_digest(catalog: Catalog) -> str:
    """SHA-256 over every catalog file, so a dataset names the exact catalog it came from.

    The split pin table is not part of it (a build names its own, see ``split_pins`` in
    the build info), so the digest stays that of the templates, pools and terms."""
    h = hashlib.sha256()
    skip = catalog.root / PINS_FILE
    for path in sorted(p for p in catalog.root.rglob("*.yaml") if p.is_file() and p != skip):
        h.update(path.relative_to(catalog.root).as_posix().encode() + b"\0")
        h.update(path.read_bytes() + b"\0")
    return h.hexdigest()


def _write_parquet(table: pa.Table, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    pq.write_table(table, path, **PARQUET_OPTIONS)


def write_task_dataset(
    out: Path,
    tasks: Sequence[Task],
    *,
    info: dict[str, Any],
    overwrite: bool = False,
) -> BuildResult:
    """Write split ``tasks`` (each with ``split`` set) as a Hub-layout dataset at ``out``."""
    unsplit = [t.task_id for t in tasks if t.split is None]
    if unsplit:
        raise ValueError(f"{len(unsplit)} tasks have no split, e.g. {unsplit[0]}")
    ordered = sorted(tasks, key=lambda t: t.task_id)
    counts = {s: sum(t.split == s for t in ordered) for s in SPLIT_NAMES}
    with atomic_directory(out, overwrite=overwrite) as tmp:
        for split in SPLIT_NAMES:
            rows = [t for t in ordered if t.split == split]
            if rows:
                _write_parquet(
                    to_table(rows, Task), tmp / "data" / f"{split}-00000-of-00001.parquet"
                )
        _write_parquet(
            to_table(assignment_table(ordered), SplitAssignment),
            tmp / "metadata" / "split_assignment.parquet",
        )
        full_info = {**info, "schema_version": SCHEMA_VERSION, "counts": counts}
        atomic_write_text(
            tmp / "build_info.json", json.dumps(full_info, indent=2, sort_keys=True) + "\n"
        )
        atomic_write_text(tmp / "README.md", render_task_card(ordered, full_info))
    return BuildResult(out_dir=Path(out), tasks=ordered, counts=counts, info=full_info)


def build_splits(
    out: str | Path,
    catalog: Catalog,
    *,
    seed: int = 0,
    task_seed: int = 0,
    oses: Sequence[str] | None = None,
    apps: Sequence[str] | None = None,
    holdout: str = "tasks",
    overwrite: bool = False,
    strict: bool = True,
    imports: Sequence[tuple[str, str | Path]] = (),
    import_split: str = "rl_train",
    skip_bad: bool = False,
    pins: SplitPins | str | Path | None = CATALOG_PINS,
) -> BuildResult:
    """Generate, lint, split and write the task dataset.

    ``seed`` drives the split assignment and ``task_seed`` the slot values; the split of
    an app depends only on (seed, app), never on the OS or app filters. With ``strict``
    any quality problem (see :mod:`cua_bench.tasks.lint`) stops the build before
    anything is written.

    ``imports`` lists (source, path) pairs read by :mod:`cua_bench.importers`; their
    tasks join ``import_split`` (an RL split) after deduplication by normalized
    instruction against the generated tasks and each other. ``skip_bad`` leaves bad
    records out (counted in the card) instead of failing.

    ``pins`` is the split pin table (:mod:`cua_bench.splits.pins`): by default the
    catalog's ``split_pins.yaml`` when it has one, else a path, a read table, or None for
    none. Pinned tasks take the split of the task they replace.
    """
    from cua_bench.schema import GENERATED_OSES, RL_SPLITS

    check_output_dir(out, overwrite=overwrite)  # before minutes of generating
    oses = tuple(oses or GENERATED_OSES)
    if import_split not in RL_SPLITS:
        raise CuaBenchError(
            f"imported tasks join the RL pool: --import-split must be one of "
            f"{', '.join(RL_SPLITS)}, not {import_split!r}"
        )
    results = _run_imports(imports, skip_bad=skip_bad, catalog_dir=catalog.root)
    # Splits are assigned on every OS's siblings, then filtered: the assignment is the
    # same whichever OSes are written.
    generated = generate_detailed(catalog, seed=task_seed, apps=apps)
    if strict:
        problems = check_generated(catalog, generated, full=apps is None)
        if problems:
            shown = "; ".join(str(p) for p in problems[:3])
            raise CuaBenchError(f"{len(problems)} catalog problem(s): {shown}")
    all_tasks = [g.task for g in generated]
    table = resolve_pins(pins, catalog.root)
    applied = table.applied(t.logical_task_id for t in all_tasks) if table else {}
    assignment = assign_splits(all_tasks, seed=seed, holdout=holdout, pins=applied)
    tasks = with_splits([t for t in all_tasks if t.os in oses], assignment)
    imported, import_stats = merge_imported(tasks, results, split=import_split)
    tasks += imported
    info = {
        "generator_version": GENERATOR_VERSION,
        "seed": seed,
        "task_seed": task_seed,
        "holdout": holdout,
        "oses": list(oses),
        "apps": sorted({t.app for t in tasks}),
        "catalog_sha256": catalog_digest(catalog),
        "sources": dict(sorted(Counter(t.source for t in tasks).items())),
        "split_pins": _pins_info(table, applied, catalog.root),
        "changed_templates": changed_templates(catalog, all_tasks, applied),
    }
    if results:
        info["imports"] = import_stats
        info["import_split"] = import_split
        info["importer_version"] = IMPORTER_VERSION
    return write_task_dataset(Path(out), tasks, info=info, overwrite=overwrite)


def resolve_pins(pins: SplitPins | str | Path | None, catalog_dir: Path) -> SplitPins | None:
    """The pin table a build uses (see :func:`build_splits`)."""
    if pins is None or isinstance(pins, SplitPins):
        return pins
    if pins == CATALOG_PINS:
        default = catalog_dir / PINS_FILE
        return read_pins(default) if default.exists() else None
    return read_pins(pins)


def _pins_info(
    table: SplitPins | None, applied: dict[str, str], catalog_dir: Path
) -> dict[str, Any] | None:
    if table is None:
        return None
    return {
        "file": relative_name(table.path, catalog_dir) if table.path else None,
        "sha256": table.sha256,
        "generator_version": table.generator_version,
        "base_generator_version": table.base_generator_version,
        "pins": len(table.pins),
        "pinned": len(applied),
    }


def changed_templates(
    catalog: Catalog, tasks: Sequence[Task], applied: dict[str, str]
) -> list[dict[str, Any]]:
    """Templates of the built apps that were revised or have pinned (changed) tasks."""
    logical = {t.logical_task_id: t for t in tasks if t.logical_task_id in applied}
    pinned = Counter((t.app, t.template_id) for t in logical.values())
    present = {t.app for t in tasks}
    rows = []
    for app in catalog.app_ids():
        if app not in present:
            continue
        for t in catalog.app(app).templates:
            if t.revision > 1 or pinned[app, t.id]:
                rows.append(
                    {
                        "app": app,
                        "template": t.id,
                        "revision": t.revision,
                        "pinned": pinned[app, t.id],
                    }
                )
    return rows


def _run_imports(
    imports: Sequence[tuple[str, str | Path]], *, skip_bad: bool, catalog_dir: Path
) -> list[ImportResult]:
    """Each (source, path) read once; a source given twice is a usage error."""
    if not imports:
        return []
    seen: dict[str, str | Path] = {}
    for name, path in imports:
        source = source_name(name)
        if source in seen:
            raise CuaBenchError(f"--import {name} given twice ({seen[source]} and {path})")
        seen[source] = path
    apps = AppIndex.load(catalog_dir)
    return [import_source(s, p, skip_bad=skip_bad, apps=apps) for s, p in seen.items()]
