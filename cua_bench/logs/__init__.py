"""Trajectory logs: one Arrow schema, appended episode by episode, read cheaply."""

from cua_bench.logs.frames import FinalFrames
from cua_bench.logs.integrity import LOG_FORMAT_VERSION, CorruptShardError
from cua_bench.logs.reader import LogReader, UnverifiedLogWarning, latest
from cua_bench.logs.tables import (
    ShardInfo,
    ShardWriter,
    finalize_partial,
    read_batches,
    read_table,
    shard_paths,
    writer_alive,
)
from cua_bench.logs.writer import TABLES, LogWriter, append_labels, append_rewards, append_verdicts

__all__ = [
    "LOG_FORMAT_VERSION",
    "TABLES",
    "CorruptShardError",
    "FinalFrames",
    "LogReader",
    "LogWriter",
    "ShardInfo",
    "ShardWriter",
    "UnverifiedLogWarning",
    "append_labels",
    "append_rewards",
    "append_verdicts",
    "finalize_partial",
    "latest",
    "read_batches",
    "read_table",
    "shard_paths",
    "writer_alive",
]
