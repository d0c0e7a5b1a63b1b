"""Human labels as CSV: parse and check a file, import it into a log, export a log's labels.

The format, one label a row, with a header::

    episode_id,done,labeller,basis,note
    ep-00001,1,alice,trajectory,
    ep-00002,0,alice,final_only,stuck on the dialog
    ep-00003,,bob,trajectory,can't tell from the frames

``done`` is ``1`` (done), ``0`` (not done) or empty (can't tell); ``basis`` is
``trajectory`` or ``final_only``; ``labeller`` may be left out when the importer
supplies one; ``note`` is optional. An import is checked whole before anything is
written, and lands as one shard: all of the file or none of it.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Collection, Sequence
from dataclasses import dataclass
from pathlib import Path

from cua_bench.errors import CuaBenchError
from cua_bench.io import atomic_write_text
from cua_bench.schema import Label, utc_now

LABEL_COLUMNS = ("episode_id", "done", "labeller", "basis", "note")
"""Columns of a label CSV, in the order export writes them."""

BASES = ("trajectory", "final_only")
_DONE = {"1": True, "0": False, "": None}
_REQUIRED = ("episode_id", "done", "basis")


def _done_text(done: bool | None) -> str:
    return "" if done is None else ("1" if done else "0")


@dataclass(frozen=True)
class LabelImport:
    """What an import wrote (or, for a parse alone, would write)."""

    labels: list[Label]
    duplicates: int
    """Exact duplicate rows folded into one label."""

    @property
    def labellers(self) -> list[str]:
        return sorted({lab.labeller for lab in self.labels})

    @property
    def episodes(self) -> int:
        return len({lab.episode_id for lab in self.labels})


def _decode(path: Path, data: bytes) -> str:
    """The file's text (a UTF-8 byte-order mark dropped); non-UTF-8 is refused with the
    line of the first bad byte, since a mis-decoded id would silently not match."""
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as err:
        line = data[: err.start].count(b"\n") + 1
        raise CuaBenchError(
            f"{path}, line {line}: not UTF-8 text (byte 0x{data[err.start]:02x}); "
            "save the file as UTF-8"
        ) from None


def _header(path: Path, row: list[str], *, have_labeller: bool) -> list[str]:
    names = [c.strip().lower() for c in row]
    where = f"{path}, line 1"
    dup = sorted({c for c in names if names.count(c) > 1})
    if dup:
        raise CuaBenchError(f"{where}: column(s) {', '.join(dup)} given twice")
    unknown = [c for c in names if c not in LABEL_COLUMNS]
    if unknown:
        raise CuaBenchError(
            f"{where}: unknown column(s) {', '.join(repr(c) for c in unknown)}; "
            f"the columns are {','.join(LABEL_COLUMNS)}"
        )
    required = _REQUIRED if have_labeller else (*_REQUIRED, "labeller")
    missing = [c for c in required if c not in names]
    if missing:
        hint = "" if have_labeller or "labeller" not in missing else " (or pass --labeller)"
        raise CuaBenchError(
            f"{where}: missing column(s) {', '.join(missing)}{hint}; "
            f"the header must name {','.join(LABEL_COLUMNS)} (note optional)"
        )
    return names


def _rows(path: Path, text: str) -> list[tuple[int, list[str]]]:
    """(first line number, fields) of each non-blank CSV record; a quoted field may
    span lines, so the record's first line is the one a user looks for."""
    reader = csv.reader(io.StringIO(text, newline=""))
    out: list[tuple[int, list[str]]] = []
    start = 1
    try:
        for row in reader:
            if row and any(cell.strip() for cell in row):
                out.append((start, row))
            start = reader.line_num + 1
    except csv.Error as err:
        raise CuaBenchError(f"{path}, line {reader.line_num}: bad CSV ({err})") from None
    return out


def parse_labels_csv(
    path: str | Path,
    *,
    known_ids: Collection[str] | None = None,
    labeller: str | None = None,
    created_at: str | None = None,
) -> LabelImport:
    """Read and check a label CSV; refuse (one line naming the file and line) the first
    problem found: an unknown episode id (when ``known_ids`` is given), a bad ``done``
    or ``basis``, a missing column or labeller, or one labeller's differing rows for one
    episode. Exact duplicate rows become one label.

    ``labeller`` fills the labeller column where it is absent or empty; ``created_at``
    (default: now) stamps every label.
    """
    path = Path(path)
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise CuaBenchError(f"{path}: no such label file") from None
    rows = _rows(path, _decode(path, data))
    if not rows:
        raise CuaBenchError(
            f"{path}, line 1: empty file; the header must name {','.join(LABEL_COLUMNS)}"
        )
    fallback = (labeller or "").strip() or None
    names = _header(path, rows[0][1], have_labeller=fallback is not None)
    stamp = created_at or utc_now()
    known = set(known_ids) if known_ids is not None else None
    seen: dict[tuple[str, str], tuple[int, Label]] = {}
    duplicates = 0
    for line, row in rows[1:]:
        where = f"{path}, line {line}"
        if len(row) != len(names):
            raise CuaBenchError(f"{where}: {len(row)} field(s), the header has {len(names)}")
        cell = {n: v.strip() for n, v in zip(names, row, strict=True)}
        eid = cell["episode_id"]
        if not eid:
            raise CuaBenchError(f"{where}: empty episode_id")
        if known is not None and eid not in known:
            raise CuaBenchError(f"{where}: episode {eid!r} is not in the log")
        if cell["done"] not in _DONE:
            raise CuaBenchError(
                f"{where}: done is {cell['done']!r}; use 1 (done), 0 (not done) or "
                "empty (can't tell)"
            )
        if cell["basis"] not in BASES:
            raise CuaBenchError(f"{where}: basis is {cell['basis']!r}; use {' or '.join(BASES)}")
        who = cell.get("labeller") or fallback
        if not who:
            raise CuaBenchError(f"{where}: empty labeller (fill the column or pass --labeller)")
        label = Label(
            episode_id=eid,
            labeller=who,
            done=_DONE[cell["done"]],
            basis=cell["basis"],  # type: ignore[arg-type]
            note=cell.get("note") or None,
            created_at=stamp,
        )
        key = (eid, who)
        if key in seen:
            first_line, first = seen[key]
            if first != label:
                # which label would win is up to the labeller, not to row order
                raise CuaBenchError(
                    f"{where}: labeller {who!r} labels episode {eid!r} differently on "
                    f"line {first_line} (done {_done_text(first.done) or 'empty'}, basis "
                    f"{first.basis}) and here (done {_done_text(label.done) or 'empty'}, "
                    f"basis {label.basis}); keep one row"
                )
            duplicates += 1
            continue
        seen[key] = (line, label)
    return LabelImport(labels=[lab for _, lab in seen.values()], duplicates=duplicates)


def import_labels(
    logs: str | Path, csv_path: str | Path, *, labeller: str | None = None
) -> LabelImport:
    """Check ``csv_path`` against the log's episodes and append its labels as one shard
    (all or nothing). A later import of the same (episode, labeller) supersedes this one."""
    from cua_bench.logs import LogReader, append_labels

    reader = LogReader(logs)
    parsed = parse_labels_csv(csv_path, known_ids=reader.episode_ids(), labeller=labeller)
    if parsed.labels:
        append_labels(logs, parsed.labels)
    return parsed


def labels_csv_text(labels: Sequence[Label]) -> str:
    """``labels`` in the CSV format :func:`parse_labels_csv` reads, in the given order."""
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator="\n")
    writer.writerow(LABEL_COLUMNS)
    for lab in labels:
        writer.writerow(
            [lab.episode_id, _done_text(lab.done), lab.labeller, lab.basis or "", lab.note or ""]
        )
    return buf.getvalue()


def export_labels(logs: str | Path, out: str | Path, *, all_rows: bool = False) -> list[Label]:
    """Write the log's labels to ``out`` as CSV (through a temporary file and a rename),
    sorted by episode id then labeller; return them.

    By default the latest label per (episode, labeller): the file re-imports as is.
    With ``all_rows`` every label ever written, superseded ones too, oldest first within
    an (episode, labeller): a history, which does not re-import where a label changed.
    Labels written before schema version 3 have no basis and export it empty.
    """
    import numpy as np

    from cua_bench.logs import LogReader
    from cua_bench.schema import from_table

    reader = LogReader(logs)
    if all_rows:
        table, written = reader.table_ordered("labels")
        table = table.take(np.argsort(written, kind="stable"))
    else:
        table = reader.labels_table()
    labels: list[Label] = from_table(table, Label)  # type: ignore[assignment]
    # sorted() is stable: write order survives within one (episode, labeller)
    labels = sorted(labels, key=lambda lab: (lab.episode_id, lab.labeller))
    atomic_write_text(out, labels_csv_text(labels))
    return labels
