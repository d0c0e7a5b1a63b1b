"""Checksums for log shards: one per column of every record batch.

Log format 2 stores, in each record batch's IPC custom metadata, the row count and an
xxh3-64 digest of every column's buffers (children included). A reader verifies exactly
the columns it reads, so reading episode summaries never hashes a screenshot, and it
verifies before any value is used: a flipped bit is an error naming the file and the
byte offset, never a wrong value and never a crash of the interpreter.

The digest is taken over the batch as a reader will see it (the writer normalizes each
batch through one IPC round trip), so slicing, padding and buffer truncation by the IPC
writer cannot make a healthy batch look damaged.

Log format 1 (before checksums) is still read; its batches are reported as unverified.
"""

from __future__ import annotations

import json
import time
from collections.abc import Sequence
from pathlib import Path

import pyarrow as pa
import xxhash

from cua_bench.errors import SchemaError

LOG_FORMAT_VERSION = 2
"""Version of the shard layout (not of the records inside it: see ``SCHEMA_VERSION``)."""

LOG_FORMAT_KEY = b"cua_bench.log_format"
CHECKSUM_KEY = b"cua_bench.xxh3_64"
EOS = b"\xff\xff\xff\xff\x00\x00\x00\x00"  # the IPC stream's end-of-stream marker


class CorruptShardError(SchemaError):
    """A shard holds bytes that are not what its writer wrote (or cannot be parsed)."""

    def __init__(self, problem: str, *, file: str | Path, offset: int, batch: int) -> None:
        self.offset = offset
        self.batch = batch
        super().__init__(f"batch {batch} at byte offset {offset}: {problem}", file=file)


def stream_schema(schema: pa.Schema) -> pa.Schema:
    """A record schema with the log format version added to its metadata."""
    meta = dict(schema.metadata or {})
    meta[LOG_FORMAT_KEY] = str(LOG_FORMAT_VERSION).encode()
    return schema.with_metadata(meta)


LOG_FORMATS = {1: False, 2: True}
"""Log format versions this cua-bench reads -> whether their batches carry checksums.
Format 1 (before checksums) has the same layout and is read as is, unverified; add an
entry (and a conversion in ``tables.read_batches``) when the layout changes."""


def log_format(schema: pa.Schema, *, file: str | Path) -> int:
    """The log format version of a shard (1 when absent: written before checksums)."""
    raw = (schema.metadata or {}).get(LOG_FORMAT_KEY)
    if raw is None:
        return 1
    try:
        version = int(raw.decode())
    except (UnicodeDecodeError, ValueError):
        raise CorruptShardError(
            f"log format {raw!r} is not an integer", file=file, offset=0, batch=0
        ) from None
    if version > LOG_FORMAT_VERSION:
        raise SchemaError(
            f"written with log format {version}, newer than the {LOG_FORMAT_VERSION} this "
            "cua-bench reads; upgrade cua-bench to read it",
            file=file,
        )
    if version < 1:
        raise SchemaError(f"log format {version} is not a valid version", file=file)
    return version


def checksummed(version: int) -> bool:
    """Whether batches of this log format carry checksums."""
    return LOG_FORMATS[version]


_STRUCT = pa.struct([]).id
_LISTS = (pa.list_(pa.int8()).id, pa.large_list(pa.int8()).id)


def _nodes(array: pa.Array, out: list[int]) -> list[int]:
    """Length, null count and offset of an array and of every child array: the IPC
    field nodes, which a flipped bit can change without touching any buffer (types are
    covered by the schema digest)."""
    out += (len(array), array.null_count, array.offset)
    kind = array.type
    if kind.id == _STRUCT:
        for i in range(kind.num_fields):
            _nodes(array.field(i), out)
    elif kind.id in _LISTS:
        _nodes(array.values, out)
    return out


def column_digest(array: pa.Array) -> str:
    """xxh3-64 (hex) of an array's structure (every child's length and null count)
    and of every buffer."""
    h = xxhash.xxh3_64()
    h.update(str(_nodes(array, [])).encode())
    for buf in array.buffers():
        if buf is None:
            h.update(b"\x00-")
        else:
            h.update(len(buf).to_bytes(8, "little"))
            h.update(memoryview(buf))
    return h.hexdigest()


def schema_digest(schema: pa.Schema) -> str:
    """xxh3-64 (hex) of the field names, types and nullability (not the metadata)."""
    text = "|".join(f"{f.name}:{f.type}:{f.nullable}" for f in schema)
    return xxhash.xxh3_64_hexdigest(text.encode())


def seal(
    batch: pa.RecordBatch, schema_sum: str | None = None, written_ns: int | None = None
) -> tuple[pa.RecordBatch, dict[bytes, bytes]]:
    """The batch as readers will see it, and the custom metadata that checks it
    (``schema_sum``: the batch schema's :func:`schema_digest`, if known).

    The metadata also carries ``written_ns``, when the rows were written (now unless
    given: a rewrite keeps the original time). Readers order rows by it, so "the row
    written last wins" holds across shards whatever their writers' ages."""
    normalized = pa.ipc.read_record_batch(batch.serialize(), batch.schema)
    digests = {
        name: column_digest(col)
        for name, col in zip(normalized.schema.names, normalized.columns, strict=True)
    }
    meta = json.dumps(
        {
            "rows": normalized.num_rows,
            "schema": schema_sum or schema_digest(normalized.schema),
            "columns": digests,
            "written_ns": time.time_ns() if written_ns is None else int(written_ns),
        },
        sort_keys=True,
    )
    return normalized, {CHECKSUM_KEY: meta.encode()}


def written_ns(metadata: pa.KeyValueMetadata | None) -> int | None:
    """When a verified batch was written (``None``: before write stamps, or format 1)."""
    raw = None if metadata is None else metadata.get(CHECKSUM_KEY)
    if raw is None:
        return None
    try:
        value = json.loads(raw).get("written_ns")
    except (ValueError, AttributeError):
        return None
    return int(value) if isinstance(value, int) else None


def verify(
    batch: pa.RecordBatch,
    metadata: pa.KeyValueMetadata | None,
    columns: Sequence[str] | None,
    *,
    file: str | Path,
    offset: int,
    index: int,
    schema_sum: str | None = None,
) -> None:
    """Check ``columns`` (all when None) of a format-2 batch against its checksums
    (``schema_sum``: the shard schema's :func:`schema_digest`, if known)."""

    def bad(problem: str) -> CorruptShardError:
        return CorruptShardError(problem, file=file, offset=offset, batch=index)

    raw = None if metadata is None else metadata.get(CHECKSUM_KEY)
    if raw is None:
        raise bad("no checksums (expected in log format 2)")
    try:
        sums = json.loads(raw)
        rows, digests, schema = int(sums["rows"]), dict(sums["columns"]), str(sums["schema"])
    except (ValueError, KeyError, TypeError) as err:
        raise bad(f"unreadable checksums ({err})") from None
    if rows != batch.num_rows:
        raise bad(f"{batch.num_rows} rows where {rows} were written")
    try:
        if schema != (schema_sum or schema_digest(batch.schema)):
            raise bad("the shard's schema does not match its checksum")
        names = batch.schema.names
    except UnicodeDecodeError:
        raise bad("the shard's schema has a field name that is not UTF-8") from None
    for name in names if columns is None else columns:
        if name not in names:
            continue  # a column an older schema lacks: the upgrade fills it
        column = batch.column(name)
        try:
            # first lengths against buffer sizes (cheap, reads no value): walking the
            # children of an array with a damaged length could abort the interpreter
            column.validate()
        except pa.ArrowInvalid as err:
            raise bad(f"column {name!r} is invalid: {err}") from None
        if digests.get(name) != column_digest(column):
            raise bad(f"column {name!r} does not match its checksum")
