"""Recovery before a resume: finish dead writers' shards, set damaged ones aside.

Every shard is read in full and verified. A partial shard whose writer is gone keeps its
complete batches and loses only the cut tail of the batch being written when it died.
A shard with damaged bytes (a checksum mismatch, a broken message) is moved, intact, to
``<log dir>/damaged/<table>/`` and the batches that still verify are written back in its
place: recovery never deletes data it could not read. Episodes that lost their row or
their steps are then simply missing from the log, and a resume runs them again.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path

from cua_bench.errors import CuaBenchError
from cua_bench.logs.integrity import CorruptShardError
from cua_bench.logs.tables import (
    FINAL,
    PARTIAL,
    ShardInfo,
    read_batches,
    shard_paths,
    write_back,
    writer_alive,
)
from cua_bench.logs.writer import TABLES

DAMAGED = "damaged"


@dataclass
class SetAside:
    """A damaged shard moved out of its table."""

    shard: Path
    moved_to: Path
    problem: str
    batches_kept: int


@dataclass
class RecoveryReport:
    finalized: list[Path] = field(default_factory=list)
    set_aside: list[SetAside] = field(default_factory=list)
    unverified: list[Path] = field(default_factory=list)

    def lines(self) -> list[str]:
        """One line per thing a user should know about."""
        out = [
            f"set aside damaged shard {s.shard} ({s.problem}); moved to {s.moved_to}, "
            f"{s.batches_kept} intact batch(es) kept; its lost episodes will run again"
            for s in self.set_aside
        ]
        if self.unverified:
            out.append(
                f"{len(self.unverified)} shard(s) written before log format 2 carry no "
                f"checksums and were read unverified (first: {self.unverified[0]})"
            )
        return out


def recover(root: str | Path) -> RecoveryReport:
    """Make a log directory whole before new writers start (hold its run lock)."""
    root = Path(root)
    report = RecoveryReport()
    for table in TABLES:
        for shard in shard_paths(root / table):
            partial = shard.name.endswith(PARTIAL)
            if partial and writer_alive(shard):
                raise CuaBenchError(
                    f"{shard} is still being written (a worker of an earlier run is alive?); "
                    "wait for it to exit, then resume"
                )
            problems: list[CorruptShardError] = []
            info = ShardInfo()
            batches = list(read_batches(shard, info=info, on_corrupt=problems.append))
            if info.format == 1:
                report.unverified.append(shard)
            final = shard.with_name(shard.name.removesuffix(PARTIAL).removesuffix(FINAL) + FINAL)
            if problems:
                moved = root / DAMAGED / table / shard.name
                moved.parent.mkdir(parents=True, exist_ok=True)
                os.rename(shard, moved)
                if batches:
                    write_back(final, batches, info.format, written=info.written)
                report.set_aside.append(SetAside(shard, moved, str(problems[0]), len(batches)))
            elif partial:
                if batches:
                    write_back(final, batches, info.format, written=info.written)
                shard.unlink()
                report.finalized.append(final)
    return report
