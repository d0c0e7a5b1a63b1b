"""Task history: a committed snapshot of one generator version's tasks and splits.

A snapshot (``tasks/history/generator-<version>.jsonl.gz``) lists every generated task
of one generator version (default task seed, all apps, all OSes) with what later
versions need to keep their splits stable: the logical task id, app, template, draw
position (the task's index among its template's tasks), the split ``build-splits`` gave
it (split seed 0, ``holdout=tasks``), the key the split assignment shuffled it under
(``split_key``, written only where it is not the logical id: a task pinned to an older
one) and a content digest of its instruction, setup and checker.

The file is gzip'd JSON lines: a header line, then one record per task sorted by task
id. Gzip is written with no name and no time stamp, so the same tasks give the same
bytes.
"""

from __future__ import annotations

import gzip
import hashlib
import io
import json
import re
import zlib
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cua_bench.errors import CuaBenchError, SchemaError
from cua_bench.io import atomic_write_bytes
from cua_bench.schema import SCHEMA_VERSION, SPLIT_NAMES, Task, canonical_json

HISTORY_FORMAT = "cua-bench/task-history"
HISTORY_FORMAT_VERSION = 1
HISTORY_DIR = "history"
_HEADER_KEYS = {
    "format": str,
    "format_version": int,
    "generator_version": str,
    "schema_version": int,
    "task_seed": int,
    "split_seed": int,
    "holdout": str,
    "tasks": int,
}
_RECORD_KEYS = {
    "task_id": str,
    "logical_task_id": str,
    "app": str,
    "template_id": str,
    "position": int,
    "split": str,
    "digest": str,
}
_OPTIONAL_RECORD_KEYS = {"split_key": str}
_HEX64 = re.compile(r"^[0-9a-f]{64}$")


def content_digest(task: Task) -> str:
    """SHA-256 of the canonical JSON of what a task means: instruction, setup, checker."""
    blob = canonical_json(
        {"instruction": task.instruction, "setup": task.setup, "checker": task.checker}
    )
    return hashlib.sha256(blob.encode()).hexdigest()


def draw_positions(catalog: Any, *, seed: int = 0) -> dict[str, tuple[str, str, int]]:
    """Each logical task id -> (app, template, index among its template's tasks)."""
    from cua_bench.tasks.generate import generate_logical

    out: dict[str, tuple[str, str, int]] = {}
    for app in catalog.app_ids():
        seen: dict[str, int] = {}
        for logical in generate_logical(catalog.app(app), seed=seed):
            position = seen.get(logical.template_id, 0)
            seen[logical.template_id] = position + 1
            out[logical.logical_task_id] = (logical.app, logical.template_id, position)
    return out


@dataclass(frozen=True)
class HistoryRecord:
    """One task of a snapshot."""

    task_id: str
    logical_task_id: str
    app: str
    template_id: str
    position: int
    split: str
    digest: str
    split_key: str

    def to_json(self) -> dict[str, Any]:
        row = {k: getattr(self, k) for k in _RECORD_KEYS}
        if self.split_key != self.logical_task_id:
            row["split_key"] = self.split_key
        return row


@dataclass(frozen=True)
class Snapshot:
    """A read snapshot: its header and its records, by task id and by logical id."""

    path: Path | None
    header: dict[str, Any]
    records: tuple[HistoryRecord, ...]

    @property
    def generator_version(self) -> str:
        return str(self.header["generator_version"])

    @property
    def by_task_id(self) -> dict[str, HistoryRecord]:
        return {r.task_id: r for r in self.records}

    @property
    def by_logical(self) -> dict[str, HistoryRecord]:
        """One record (the first OS sibling) per logical task id."""
        out: dict[str, HistoryRecord] = {}
        for r in self.records:
            out.setdefault(r.logical_task_id, r)
        return out


def snapshot_records(
    tasks: Iterable[Task],
    assignment: Mapping[str, str],
    positions: Mapping[str, tuple[str, str, int]],
    pins: Mapping[str, str] | None = None,
) -> list[HistoryRecord]:
    """Records of generated ``tasks`` with their split and draw position, by task id."""
    pins = pins or {}
    out = []
    for t in tasks:
        app, template, position = positions[t.logical_task_id]
        out.append(
            HistoryRecord(
                task_id=t.task_id,
                logical_task_id=t.logical_task_id,
                app=app,
                template_id=template,
                position=position,
                split=assignment[t.logical_task_id],
                digest=content_digest(t),
                split_key=pins.get(t.logical_task_id, t.logical_task_id),
            )
        )
    return sorted(out, key=lambda r: r.task_id)


def snapshot_bytes(records: Iterable[HistoryRecord], header: Mapping[str, Any]) -> bytes:
    """The gzip'd JSON lines of a snapshot; ``header`` gets the format fields added."""
    records = list(records)
    full = {
        **header,
        "format": HISTORY_FORMAT,
        "format_version": HISTORY_FORMAT_VERSION,
        "schema_version": header.get("schema_version", SCHEMA_VERSION),
        "tasks": len(records),
    }
    lines = [canonical_json(full)] + [canonical_json(r.to_json()) for r in records]
    buffer = io.BytesIO()
    with gzip.GzipFile(filename="", mode="wb", fileobj=buffer, mtime=0, compresslevel=9) as gz:
        gz.write(("\n".join(lines) + "\n").encode("utf-8"))
    return buffer.getvalue()


def write_snapshot(
    path: str | Path, records: Iterable[HistoryRecord], header: Mapping[str, Any]
) -> None:
    """Write a snapshot atomically."""
    atomic_write_bytes(path, snapshot_bytes(records, header))


def _check_fields(
    row: Any, required: dict[str, type], optional: dict[str, type], *, file: Path, record: str
) -> dict[str, Any]:
    if not isinstance(row, dict):
        raise SchemaError("expected a JSON object", file=file, record=record)
    missing = [k for k in required if k not in row]
    if missing:
        raise SchemaError(f"missing field(s) {', '.join(missing)}", file=file, record=record)
    unknown = sorted(set(row) - set(required) - set(optional))
    if unknown:
        raise SchemaError(f"unknown field(s) {', '.join(unknown)}", file=file, record=record)
    for key, kind in {**required, **optional}.items():
        if key in row and (not isinstance(row[key], kind) or isinstance(row[key], bool)):
            raise SchemaError(
                f"{key} must be a{'n' if kind is int else ''} {kind.__name__}, not {row[key]!r}",
                file=file,
                record=record,
            )
    return row


def _record(row: Any, *, file: Path, line: int) -> HistoryRecord:
    where = f"line {line}"
    row = _check_fields(row, _RECORD_KEYS, _OPTIONAL_RECORD_KEYS, file=file, record=where)
    lid = row["logical_task_id"]
    if not lid.startswith(f"{row['app']}.{row['template_id']}."):
        raise SchemaError(
            f"logical_task_id {lid!r} does not start with '<app>.<template_id>.' "
            f"({row['app']}.{row['template_id']}.)",
            file=file,
            record=where,
        )
    if not row["task_id"].endswith(f".{lid}"):
        raise SchemaError(
            f"task_id {row['task_id']!r} is not '<os>.{lid}'", file=file, record=where
        )
    if row["position"] < 0:
        raise SchemaError(f"position must be >= 0, not {row['position']}", file=file, record=where)
    if row["split"] not in SPLIT_NAMES:
        raise SchemaError(
            f"split {row['split']!r} is not one of {', '.join(SPLIT_NAMES)}",
            file=file,
            record=where,
        )
    if not _HEX64.match(row["digest"]):
        raise SchemaError("digest must be 64 lowercase hex digits", file=file, record=where)
    return HistoryRecord(**{**row, "split_key": row.get("split_key", lid)})


def _lines(path: Path) -> list[str]:
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise CuaBenchError(
            f"{path}: no task history snapshot there (write one with cua-bench tasks snapshot)"
        ) from None
    try:
        text = gzip.decompress(raw).decode("utf-8")
    except (OSError, EOFError, zlib.error) as err:
        raise SchemaError(f"not a readable gzip file: {err}", file=path) from None
    except UnicodeDecodeError as err:
        raise SchemaError(f"not UTF-8 text: {err}", file=path) from None
    return text.splitlines()


def _header(line: str | None, path: Path) -> dict[str, Any]:
    if line is None:
        raise SchemaError("empty file (no header line)", file=path)
    try:
        header = json.loads(line)
    except json.JSONDecodeError as err:
        raise SchemaError(f"header is not JSON: {err.msg}", file=path, record="line 1") from None
    if not isinstance(header, dict) or header.get("format") != HISTORY_FORMAT:
        raise SchemaError(
            f"not a task history snapshot (the header's format must be {HISTORY_FORMAT!r})",
            file=path,
            record="line 1",
        )
    extra = {k: type(v) for k, v in header.items() if k not in _HEADER_KEYS}
    _check_fields(header, _HEADER_KEYS, extra, file=path, record="line 1")
    if header["format_version"] > HISTORY_FORMAT_VERSION:
        raise SchemaError(
            f"format_version {header['format_version']} was written by a newer cua-bench "
            f"(this one reads up to {HISTORY_FORMAT_VERSION}); upgrade cua-bench",
            file=path,
            record="line 1",
        )
    return header


def read_snapshot_header(path: str | Path) -> dict[str, Any]:
    """Only the header of a snapshot (cheap: the first line)."""
    path = Path(path)
    lines = _lines(path)
    return _header(lines[0] if lines else None, path)


def read_snapshot(path: str | Path) -> Snapshot:
    """Read and check a snapshot; every problem names the file, the line and the field."""
    path = Path(path)
    lines = _lines(path)
    header = _header(lines[0] if lines else None, path)
    records: list[HistoryRecord] = []
    seen: dict[str, int] = {}
    siblings: dict[str, tuple[HistoryRecord, int]] = {}
    for number, line in enumerate(lines[1:], start=2):
        if not line.strip():
            continue
        try:
            row = json.loads(line)
        except json.JSONDecodeError as err:
            raise SchemaError(f"not JSON: {err.msg}", file=path, record=f"line {number}") from None
        rec = _record(row, file=path, line=number)
        if rec.task_id in seen:
            raise SchemaError(
                f"task {rec.task_id} is listed twice (also on line {seen[rec.task_id]})",
                file=path,
                record=f"line {number}",
            )
        seen[rec.task_id] = number
        first = siblings.setdefault(rec.logical_task_id, (rec, number))
        for key in ("app", "template_id", "position", "split", "split_key"):
            if getattr(first[0], key) != getattr(rec, key):
                raise SchemaError(
                    f"{key} of {rec.task_id} ({getattr(rec, key)!r}) differs from its sibling's "
                    f"on line {first[1]} ({getattr(first[0], key)!r})",
                    file=path,
                    record=f"line {number}",
                )
        records.append(rec)
    if len(records) != header["tasks"]:
        raise SchemaError(
            f"the header says {header['tasks']} tasks but the file has {len(records)} (truncated?)",
            file=path,
        )
    return Snapshot(path=path, header=header, records=tuple(records))


def version_key(version: str) -> tuple[int, ...]:
    """'1.10' -> (1, 10), for ordering generator versions."""
    try:
        return tuple(int(p) for p in version.split("."))
    except ValueError:
        raise CuaBenchError(f"generator version {version!r} is not dotted numbers") from None


def latest_snapshot(catalog_dir: str | Path, *, before: str) -> Path:
    """The snapshot under ``<catalog>/history/`` with the newest version before ``before``."""
    folder = Path(catalog_dir) / HISTORY_DIR
    found = []
    for path in sorted(folder.glob("*.jsonl.gz")):
        version = read_snapshot_header(path)["generator_version"]
        if version_key(version) < version_key(before):
            found.append((version_key(version), path))
    if not found:
        raise CuaBenchError(
            f"{folder}: no task history snapshot of a generator version before {before} "
            "(give one with --base)"
        )
    return max(found)[1]
