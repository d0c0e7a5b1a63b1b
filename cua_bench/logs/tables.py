"""Append-only tables stored as shards of Arrow IPC streams.

A table is a directory of shards. A shard being written is ``<name>.arrow.partial``; it
is renamed to ``<name>.arrow`` when finished. The IPC *stream* format (not the file
format, whose footer is only written at the end) makes a partial shard readable while
it grows: a reader takes every complete record batch and stops at a truncated tail.
Each batch is flushed to the OS as soon as it is written, so a killed writer loses at
most the batch it was writing.

Every batch carries checksums of its columns (:mod:`cua_bench.logs.integrity`); a reader
verifies the columns it reads. A writer holds an exclusive ``flock`` on its partial
shard, so recovery can tell a live writer's shard from a dead one's. A shard is renamed
to ``.arrow`` only when every append to it succeeded: after a failed write (a full disk)
it stays partial, and resuming keeps its complete batches.

Shard names start with the writer's creation time, so sorting names orders shards by
when they were started.

Batches are zstd-compressed (:data:`IPC_OPTIONS`; Arrow decompresses them on read, so
any reader of Arrow streams reads them): it packs the byte-aligned ``qoi`` and ``tga``
screenshots of an episode's batch to a fifth or a quarter of the size of PNGs, and
costs a fraction of a millisecond on already compressed ones.
"""

from __future__ import annotations

import contextlib
import fcntl
import os
import time
import uuid
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import IO

import numpy as np
import pyarrow as pa

from cua_bench.errors import SchemaError
from cua_bench.logs.integrity import (
    CHECKSUM_KEY,
    EOS,
    LOG_FORMAT_KEY,
    CorruptShardError,
    checksummed,
    log_format,
    schema_digest,
    seal,
    stream_schema,
    verify,
    written_ns,
)
from cua_bench.schema import Record, to_table, upgrade_table

IPC_OPTIONS = pa.ipc.IpcWriteOptions(compression=pa.Codec("zstd", compression_level=1))
"""How every shard is written: level 1 is as small as level 3 on frames, and faster."""
FINAL = ".arrow"
PARTIAL = ".arrow.partial"
_CREATE = os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | os.O_CLOEXEC


def new_writer_id() -> str:
    """Sortable, unique id: creation time, process id, random suffix."""
    return f"{time.time_ns():020d}-{os.getpid()}-{uuid.uuid4().hex[:6]}"


def create_exclusive(path: Path) -> IO[bytes]:
    """A new file opened for writing; never an existing file, never through a symlink."""
    fd = os.open(path, _CREATE, 0o666)
    return os.fdopen(fd, "wb")


class ShardWriter:
    """Appends records of one type to a table directory, one shard at a time."""

    def __init__(
        self,
        directory: str | Path,
        cls: type[Record],
        *,
        writer_id: str | None = None,
        fsync: bool = False,
        compact: bool = False,
    ) -> None:
        self.directory = Path(directory)
        self.cls = cls
        self.writer_id = writer_id or new_writer_id()
        self.fsync = fsync
        # Compacting rewrites a finished shard as a few large batches: one batch per
        # row costs a few KB of IPC metadata and slows reads of small-row tables.
        self.compact = compact
        self._seq = 0
        self._fh: IO[bytes] | None = None
        self._ipc: pa.ipc.RecordBatchStreamWriter | None = None
        self._path: Path | None = None
        self._rows = 0
        self._bytes = 0
        self._failed = False
        self._schema_sum = schema_digest(cls.arrow_schema())

    @property
    def current_shard(self) -> Path | None:
        """The partial shard being written, if any."""
        return self._path

    @property
    def rows(self) -> int:
        """Rows in the current shard."""
        return self._rows

    @property
    def nbytes(self) -> int:
        """Arrow bytes in the current shard."""
        return self._bytes

    def _open(self) -> None:
        self.directory.mkdir(parents=True, exist_ok=True)
        self._path = self.directory / f"{self.writer_id}-{self._seq:05d}{PARTIAL}"
        self._seq += 1
        self._fh = create_exclusive(self._path)
        fcntl.flock(self._fh.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)  # "a writer is alive"
        self._ipc = pa.ipc.new_stream(
            self._fh, stream_schema(self.cls.arrow_schema()), options=IPC_OPTIONS
        )
        self._flush()
        self._rows = self._bytes = 0

    def _flush(self) -> None:
        assert self._fh is not None
        self._fh.flush()
        if self.fsync:
            os.fsync(self._fh.fileno())

    def append(self, records: Sequence[Record]) -> None:
        """Write ``records`` as one record batch and flush it."""
        if not records:
            return
        if self._failed:
            raise OSError(f"{self._path}: an earlier write to this shard failed")
        try:
            if self._ipc is None:
                self._open()
            table = to_table(records, self.cls)
            assert self._ipc is not None
            for batch in table.combine_chunks().to_batches(max_chunksize=len(records)):
                sealed, meta = seal(batch, self._schema_sum)
                self._ipc.write_batch(sealed, custom_metadata=meta)
            self._flush()
        except BaseException:
            self._failed = True  # never finish a shard whose last batch may be half written
            raise
        self._rows += table.num_rows
        self._bytes += table.nbytes

    def finish_shard(self) -> None:
        """Finish the current shard (rename it to ``.arrow``); the next append starts a new one.

        After a failed append the shard is left partial (closed, not renamed): recovery
        keeps its complete batches.
        """
        if self._fh is None:
            return
        assert self._path is not None
        if self._failed:
            self.abandon()
            return
        assert self._ipc is not None
        try:
            self._ipc.close()
            self._flush()
        except BaseException:
            self._failed = True
            self.abandon()
            raise
        final = self._path.with_name(self._path.name.removesuffix(PARTIAL) + FINAL)
        if self.compact:
            _rewrite(self._path, final, fsync=self.fsync)
        else:
            self._path.rename(final)
        self._fh.close()  # releases the lock once the shard has its final name
        self._ipc = self._fh = self._path = None

    def abandon(self) -> None:
        """Close the current shard without finishing it: it stays partial."""
        if self._fh is not None:
            # the flush of a full disk may fail: the shard stays partial either way
            with contextlib.suppress(OSError):
                self._fh.close()
        self._ipc = self._fh = self._path = None
        self._failed = False

    def close(self) -> None:
        """Finish the current shard."""
        self.finish_shard()


def shard_paths(directory: str | Path) -> list[Path]:
    """Finished and partial shards of a table, oldest first."""
    directory = Path(directory)
    if not directory.is_dir():
        return []
    shards = [
        p
        for p in directory.iterdir()
        if p.name.endswith((FINAL, PARTIAL)) and not p.name.startswith(".")
    ]
    return sorted(shards, key=lambda p: p.name.removesuffix(PARTIAL).removesuffix(FINAL))


def writer_alive(path: Path) -> bool:
    """Whether a live writer holds ``path`` (a partial shard) open."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_CLOEXEC)
    except FileNotFoundError:
        return False
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        return True
    finally:
        os.close(fd)
    return False


# what pyarrow raises on bytes that are not a valid stream (a damaged header can give
# any of these: an invalid flatbuffer, an impossible type, a name that is not UTF-8)
_UNREADABLE = (pa.ArrowException, OSError, UnicodeDecodeError, ValueError)


MAX_TAIL_PROBES = 100_000


def is_crash_tail(source: pa.NativeFile, offset: int) -> bool:
    """Whether the bytes of ``source`` from ``offset`` on are what a writer killed
    mid-batch leaves: the start of one message and no complete message after it.

    A complete message further on means the bytes at ``offset`` were damaged, not cut.
    ``source`` is the mapping the batches were read from, not the file reopened by name:
    a writer may finish and rename a partial shard, or append to it, meanwhile.
    """
    size = source.size()
    if size - offset <= 8:
        return True
    data = source.read_at(size - offset, offset)
    if data[:4] != b"\xff\xff\xff\xff":
        return False  # every message starts with the continuation marker
    whole = pa.py_buffer(data)
    pos, probes = data.find(b"\xff\xff\xff\xff", 4), 0
    while pos != -1 and probes < MAX_TAIL_PROBES:
        probes += 1
        if data[pos : pos + 8] == EOS:
            return False  # a finished stream's end after the bad bytes
        try:
            pa.ipc.read_message(pa.BufferReader(whole.slice(pos)))
            return False
        except (*_UNREADABLE, EOFError):
            pass
        pos = data.find(b"\xff\xff\xff\xff", pos + 1)
    return probes < MAX_TAIL_PROBES


@dataclass
class ShardInfo:
    """What reading a shard found out about it."""

    format: int = 0
    """Log format version (1: before checksums, read unverified)."""
    written: list[int | None] = field(default_factory=list)
    """For each batch yielded, when it was written (ns; ``None`` before write stamps)."""
    rows: list[int] = field(default_factory=list)
    """For each batch yielded, its number of rows."""


def read_batches(
    path: Path,
    columns: Sequence[str] | None = None,
    *,
    info: ShardInfo | None = None,
    only_batch: int | None = None,
    on_corrupt: Callable[[CorruptShardError], None] | None = None,
) -> Iterator[pa.RecordBatch]:
    """Complete record batches of one shard, their ``columns`` (all when None) verified
    (with ``only_batch``, just that batch: the others are skipped unread).

    A partial shard may end mid-batch (a writer is writing it or was killed): that tail
    is skipped. Anything else unreadable or not matching its checksums raises
    :class:`CorruptShardError` with the file and the byte offset; with ``on_corrupt``
    (salvage) the error is passed to it instead, a damaged batch is skipped and reading
    goes on while the stream's framing allows.
    """

    def fail(err: CorruptShardError) -> None:
        if on_corrupt is None:
            raise err
        on_corrupt(err)

    info = info if info is not None else ShardInfo()
    partial = path.name.endswith(PARTIAL)
    try:
        source = pa.memory_map(str(path), "r")
    except FileNotFoundError:
        # A writer finished the shard between listing and opening: read the final name.
        if partial:
            final = path.with_name(path.name.removesuffix(PARTIAL) + FINAL)
            if final.exists():
                yield from read_batches(
                    final,
                    columns,
                    info=info,
                    only_batch=only_batch,
                )
            return  # finished (or emptied) meanwhile
        raise
    with source:
        try:
            reader = pa.ipc.open_stream(source)
            schema = reader.schema
            _ = schema.names  # a damaged name is not UTF-8: fail here, not in a caller
        except _UNREADABLE as err:
            if partial and is_crash_tail(source, 0):
                return  # created but its schema not yet flushed
            fail(
                CorruptShardError(
                    f"not a readable Arrow stream: {err}", file=path, offset=0, batch=0
                )
            )
            return
        info.format = log_format(schema, file=path)
        checked = checksummed(info.format)
        schema_sum = schema_digest(schema) if checked else None
        wanted = [i for i, name in enumerate(schema.names) if columns is None or name in columns]
        if columns is not None and 0 < len(wanted) < len(schema.names):
            # decode only the asked-for columns: the others (screenshots) are never
            # decompressed, so a damaged one fails only the readers that ask for it
            source.seek(0)
            reader = pa.ipc.open_stream(
                source, options=pa.ipc.IpcReadOptions(included_fields=wanted)
            )
        index = 0
        while True:
            offset = source.tell()
            try:
                batch, meta = reader.read_next_batch_with_custom_metadata()
            except StopIteration:
                if not partial and not _ends_with_eos(source, offset, source.tell()):
                    fail(
                        CorruptShardError(
                            "the shard ends without the end-of-stream marker (truncated)",
                            file=path,
                            offset=offset,
                            batch=index,
                        )
                    )
                return
            except _UNREADABLE as err:
                if partial and is_crash_tail(source, offset):
                    return  # the tail a writer had not finished (or was killed writing)
                fail(
                    CorruptShardError(
                        f"truncated or corrupt shard: {err}", file=path, offset=offset, batch=index
                    )
                )
                return
            if only_batch is not None and index != only_batch:
                index += 1
                continue
            try:
                if checked:
                    verify(
                        batch,
                        meta,
                        columns,
                        file=path,
                        offset=offset,
                        index=index,
                        schema_sum=schema_sum,
                    )
                else:
                    if meta is not None and CHECKSUM_KEY in meta:
                        # checksummed batches in a shard that says format 1: its header
                        # was damaged; never let that switch verification off
                        raise CorruptShardError(
                            "the shard's log format metadata is damaged",
                            file=path,
                            offset=offset,
                            batch=index,
                        )
                    _validate_unverified(batch, columns, path, offset, index)
            except CorruptShardError as err:
                fail(err)
                index += 1
                continue
            index += 1
            info.written.append(written_ns(meta) if checked else None)
            info.rows.append(batch.num_rows)
            yield batch if columns is None else _select(batch, columns)
            if only_batch is not None:
                return


def _ends_with_eos(source: pa.MemoryMappedFile, start: int, end: int) -> bool:
    """Whether the stream ended by reading the end-of-stream marker at ``start``."""
    size = source.size()
    return end == size == start + 8 and bytes(source.read_at(8, start)) == EOS


def _select(batch: pa.RecordBatch, columns: Sequence[str]) -> pa.RecordBatch:
    present = [c for c in columns if c in batch.schema.names]
    return batch.select(present)


def _validate_unverified(
    batch: pa.RecordBatch, columns: Sequence[str] | None, path: Path, offset: int, index: int
) -> None:
    """Without checksums, at least refuse a batch whose structure is invalid (so a bad
    offset is an error, not a crash of the interpreter)."""
    try:
        (batch if columns is None else _select(batch, columns)).validate(full=True)
    except pa.ArrowInvalid as err:
        raise CorruptShardError(
            f"invalid batch: {err}", file=path, offset=offset, batch=index
        ) from None


def read_shard(
    path: Path,
    cls: type[Record],
    columns: Sequence[str] | None = None,
    *,
    info: ShardInfo | None = None,
) -> pa.Table:
    """One shard as a table at the current schema version (upgraded if older)."""
    batches = list(read_batches(path, columns, info=info))
    if not batches:
        return upgrade_table(cls.arrow_schema().empty_table(), cls, file=path).select(
            columns or cls.arrow_schema().names
        )
    table = pa.Table.from_batches(batches).combine_chunks()
    table = upgrade_table(table, cls, file=path)  # fills the columns not read with nulls
    return table.select(list(columns)) if columns else table


def read_table(
    directory: str | Path,
    cls: type[Record],
    columns: Sequence[str] | None = None,
    *,
    infos: dict[Path, ShardInfo] | None = None,
) -> pa.Table:
    """Every complete row of a table directory, oldest shard first."""
    return read_table_ordered(directory, cls, columns, infos=infos)[0]


def shard_created_ns(path: Path) -> int:
    """When a shard's writer was created, from its name (0 when the name has no time)."""
    head = path.name.split("-", 1)[0]
    return int(head) if head.isdigit() else 0


def read_table_ordered(
    directory: str | Path,
    cls: type[Record],
    columns: Sequence[str] | None = None,
    *,
    infos: dict[Path, ShardInfo] | None = None,
) -> tuple[pa.Table, np.ndarray]:
    """:func:`read_table` and, per row, when it was written (ns): its batch's stamp, or
    for batches written before stamps, the shard's creation time (the old order)."""
    tables, stamps = [], []
    for p in shard_paths(directory):
        info = ShardInfo()
        table = read_shard(p, cls, columns, info=info)
        tables.append(table)
        if infos is not None:
            infos[p] = info
        fallback = shard_created_ns(p)
        marks = [fallback if t is None else t for t in info.written]
        stamps.append(np.repeat(np.array(marks, dtype=np.int64), info.rows))
    if not tables:
        schema = cls.arrow_schema()
        empty = schema.empty_table()
        empty = empty.select(list(columns)) if columns else empty
        return empty, np.zeros(0, dtype=np.int64)
    return pa.concat_tables(tables), np.concatenate(stamps)


COMPACT_BATCH_ROWS = 4096


def write_shard(
    final: Path,
    batches: Sequence[pa.RecordBatch],
    *,
    compact: bool = True,
    fsync: bool = False,
    checksums: bool = True,
    written: Sequence[int | None] | None = None,
) -> None:
    """Write ``batches`` as a finished shard at ``final`` through an exclusively created
    temporary file and a rename; checksummed unless they come from an unverified
    (format 1) shard, which stays format 1 so it is never passed off as verified.

    ``written`` are the batches' write stamps, kept as they were; compacted batches take
    the latest of theirs (compaction only runs on a shard its one writer finished, whose
    rows no other writer's rows interleave)."""
    tmp = final.with_name(f".{final.name}.{uuid.uuid4().hex[:8]}.tmp")
    schema = stream_schema(batches[0].schema) if checksums else batches[0].schema
    schema_sum = schema_digest(schema)
    try:
        with create_exclusive(tmp) as fh:
            with pa.ipc.new_stream(fh, schema, options=IPC_OPTIONS) as ipc:
                stamps = list(written) if written is not None else [None] * len(batches)
                if compact:
                    table = pa.Table.from_batches(batches).combine_chunks()
                    out = table.to_batches(max_chunksize=COMPACT_BATCH_ROWS)
                    known = [t for t in stamps if t is not None]
                    stamps = [max(known) if known else None] * len(out)
                else:
                    out = list(batches)
                for batch, stamp in zip(out, stamps, strict=True):
                    if checksums:
                        sealed, meta = seal(batch, schema_sum, stamp)
                        ipc.write_batch(sealed, custom_metadata=meta)
                    else:
                        ipc.write_batch(batch)
            fh.flush()
            if fsync:
                os.fsync(fh.fileno())
        os.replace(tmp, final)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_back(
    final: Path,
    batches: Sequence[pa.RecordBatch],
    source_format: int,
    *,
    compact: bool = False,
    fsync: bool = False,
    written: Sequence[int | None] | None = None,
) -> None:
    """Write batches read from a shard of ``source_format`` as a finished shard; a
    format 1 (unverified) shard stays format 1, so it is never passed off as verified.
    ``written``: the batches' write stamps (``ShardInfo.written``), kept."""
    checksums = checksummed(source_format)
    if not checksums:
        meta = dict(batches[0].schema.metadata or {})
        meta.pop(LOG_FORMAT_KEY, None)
        batches = [b.replace_schema_metadata(meta) for b in batches]
    write_shard(final, batches, compact=compact, fsync=fsync, checksums=checksums, written=written)


def _rewrite(partial: Path, final: Path, *, compact: bool = True, fsync: bool = False) -> None:
    """Write the complete batches of ``partial`` to ``final`` (as large batches when
    ``compact``), then remove ``partial``."""
    info = ShardInfo()
    batches = list(read_batches(partial, info=info))
    if batches:
        write_back(final, batches, info.format, compact=compact, fsync=fsync, written=info.written)
    partial.unlink()


def finalize_partial(path: Path, *, compact: bool = False) -> Path:
    """Rewrite a stale partial shard (its writer is gone) as a finished one.

    It keeps the complete batches, drops the cut tail a killed writer leaves and renames
    the result to ``.arrow``. A shard a live writer holds, or one with damaged bytes
    (:class:`CorruptShardError`), is refused and left as it is.
    """
    if writer_alive(path):
        raise SchemaError("a live writer is still writing this shard", file=path)
    final = path.with_name(path.name.removesuffix(PARTIAL) + FINAL)
    _rewrite(path, final, compact=compact)
    return final
