"""The data card (README.md) of a task dataset, rendered from ``data_cards/tasks.md``.

The YAML header is built with ``huggingface_hub.DatasetCardData`` and
``datasets.DatasetInfosDict`` so the Hub reads its configs, features and split sizes the
way it reads any dataset's.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml
from datasets.info import DatasetInfo, DatasetInfosDict
from datasets.splits import SplitDict, SplitInfo
from huggingface_hub import DatasetCard, DatasetCardData

from cua_bench.errors import CuaBenchError
from cua_bench.resources import data_cards_dir
from cua_bench.schema import (
    GENERATED_OSES,
    SPLIT_NAMES,
    SplitAssignment,
    Task,
    field_docs,
    to_table,
)
from cua_bench.tasks.generate import SOURCE as GENERATED_SOURCE

CHANGELOG_FILE = "changelog.yaml"

AUTHOR_SPLIT_NAMES = {"rl_train": "learning", "rl_test": "learning", "calibration": "evaluation"}
"""Our split names -> the names in the authors' data sheet (Sumyk & Kosovan 2026)."""


def _size_category(n: int) -> str:
    for bound, label in (
        (1_000, "n<1K"),
        (10_000, "1K<n<10K"),
        (100_000, "10K<n<100K"),
        (1_000_000, "100K<n<1M"),
    ):
        if n < bound:
            return label
    return "n>1M"


def card_data(tasks: Sequence[Task]) -> DatasetCardData:
    """YAML metadata: licences, configs (tasks by split, the assignment table), features."""
    splits = [s for s in SPLIT_NAMES if any(t.split == s for t in tasks)]
    licenses = sorted({t.license.lower() for t in tasks if t.license.lower() != "unknown"})
    data = DatasetCardData(
        license=licenses if len(licenses) != 1 else licenses[0],
        pretty_name="cua-bench tasks",
        language=["en"],
        task_categories=["reinforcement-learning"],
        tags=["computer-use", "gui-agents", "benchmark", "judge-calibration"],
        size_categories=[_size_category(len(tasks))],
        configs=[
            {
                "config_name": "default",
                "default": True,
                "data_files": [{"split": s, "path": f"data/{s}-*.parquet"} for s in splits],
            },
            {
                "config_name": "split_assignment",
                "data_files": [{"split": "train", "path": "metadata/split_assignment.parquet"}],
            },
        ],
    )
    task_splits = SplitDict()
    for s in splits:
        rows = [t for t in tasks if t.split == s]
        task_splits.add(
            SplitInfo(name=s, num_examples=len(rows), num_bytes=to_table(rows, Task).nbytes)
        )
    assign_splits = SplitDict()
    assign_splits.add(SplitInfo(name="train", num_examples=len(tasks), num_bytes=0))
    DatasetInfosDict(
        {
            "default": DatasetInfo(features=Task.features(), splits=task_splits),
            "split_assignment": DatasetInfo(
                features=SplitAssignment.features(), splits=assign_splits
            ),
        }
    ).to_dataset_card_data(data)
    return data


def _tables(tasks: Sequence[Task]) -> dict[str, Any]:
    by_os_split: dict[str, Counter[str]] = defaultdict(Counter)
    by_app: dict[str, dict[str, Any]] = {}
    by_source: dict[str, dict[str, Any]] = {}
    for t in tasks:
        by_os_split[t.os][t.split] += 1
        src = by_source.setdefault(t.source, {"count": 0, "licenses": set()})
        src["count"] += 1
        src["licenses"].add(t.license)
        if t.source != GENERATED_SOURCE:
            continue  # imported apps are summarized per source, not listed one by one
        app = by_app.setdefault(t.app, {"names": {}, "category": t.category, "splits": Counter()})
        app["names"][t.os] = t.app_name
        app["splits"][t.split] += 1
    os_order = [o for o in GENERATED_OSES if o in by_os_split] + sorted(
        set(by_os_split) - set(GENERATED_OSES)
    )
    return {
        "os_rows": [
            (o, [by_os_split[o][s] for s in SPLIT_NAMES], sum(by_os_split[o].values()))
            for o in os_order
        ],
        "split_rows": [(s, sum(t.split == s for t in tasks)) for s in SPLIT_NAMES],
        "app_rows": [
            (
                a,
                v["category"],
                " / ".join(v["names"].get(o, "-") for o in GENERATED_OSES),
                [v["splits"][s] for s in SPLIT_NAMES],
            )
            for a, v in by_app.items()
        ],
        "source_rows": [
            (s, v["count"], ", ".join(sorted(v["licenses"]))) for s, v in sorted(by_source.items())
        ],
    }


def _import_rows(info: dict[str, Any]) -> list[dict[str, Any]]:
    """One row per imported source: counts, skip warnings by kind, licence, field notes."""
    from cua_bench.importers import IMPORTERS

    rows = []
    for source, stats in (info.get("imports") or {}).items():
        kinds = stats.get("skipped_by_kind") or {}
        notes = stats.get("notes") or {}
        rows.append(
            {
                "source": source,
                **stats,
                "skipped_text": ", ".join(f"{k}: {n}" for k, n in kinds.items()) or "-",
                "notes_text": ", ".join(f"{k}: {n}" for k, n in notes.items()) or "-",
                "license": IMPORTERS[source].license if source in IMPORTERS else "unknown",
                "note": IMPORTERS[source].card_note if source in IMPORTERS else "",
            }
        )
    return rows


def read_changelog(path: Path | None = None) -> dict[str, dict[str, Any]]:
    """``data_cards/changelog.yaml``: generator version -> {summary: [...], templates: {...}}."""
    path = path or data_cards_dir() / CHANGELOG_FILE
    if not path.exists():
        return {}
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8")) or {}
    except yaml.YAMLError as err:
        raise CuaBenchError(f"{path}: invalid YAML: {err}") from None
    if not isinstance(data, dict):
        raise CuaBenchError(f"{path}: expected a mapping of generator version -> entry")
    out: dict[str, dict[str, Any]] = {}
    for version, entry in data.items():
        where = f"{path}: version {version!r}"
        if not isinstance(entry, dict) or set(entry) - {"summary", "templates"}:
            raise CuaBenchError(f"{where}: expected a mapping with summary and templates")
        summary = entry.get("summary") or []
        templates = entry.get("templates") or {}
        if not isinstance(summary, list) or not all(isinstance(x, str) for x in summary):
            raise CuaBenchError(f"{where}: summary must be a list of lines")
        if not isinstance(templates, dict) or not all(
            isinstance(k, str) and isinstance(v, str) for k, v in templates.items()
        ):
            raise CuaBenchError(f"{where}: templates must map '<app>.<template>' to a line")
        out[str(version)] = {"summary": summary, "templates": templates}
    return out


def _changes(info: dict[str, Any]) -> dict[str, Any] | None:
    """The card's "What changed" section: the changelog entry and the changed templates."""
    entry = read_changelog().get(str(info.get("generator_version")))
    rows = info.get("changed_templates") or []
    if entry is None and not rows:
        return None
    entry = entry or {"summary": [], "templates": {}}
    notes = entry["templates"]
    return {
        "summary": entry["summary"],
        "templates": [{**r, "note": notes.get(f"{r['app']}.{r['template']}", "-")} for r in rows],
        "total": sum(r["pinned"] for r in rows),
    }


def render_task_card(tasks: Sequence[Task], info: dict[str, Any]) -> str:
    """The README.md of a task dataset."""
    generated = [t for t in tasks if t.source == GENERATED_SOURCE]
    card = DatasetCard.from_template(
        card_data(tasks),
        template_path=str(data_cards_dir() / "tasks.md"),
        total=len(tasks),
        n_generated=len(generated),
        n_imported=len(tasks) - len(generated),
        splits=SPLIT_NAMES,
        author_names=AUTHOR_SPLIT_NAMES,
        fields=field_docs(Task),
        info=info,
        n_apps=len({t.app for t in generated}),
        n_checkable=sum(t.checker is not None for t in tasks),
        import_rows=_import_rows(info),
        changes=_changes(info),
        **_tables(tasks),
    )
    return str(card)
