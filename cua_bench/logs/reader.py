"""Reading trajectory logs: summaries without step screenshots, episodes with steps.

The reader works on a log directory that may still be growing: it sees every episode
whose row has been written, and ignores the steps of an episode still in progress.
Files from older schema versions are upgraded as they are read; newer ones are refused.
Every column read is verified against its checksum; shards written before checksums
(log format 1) are read unverified and reported once per reader.
"""

from __future__ import annotations

import sys
import warnings
from collections import defaultdict
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

import datasets
import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from cua_bench.errors import CuaBenchError
from cua_bench.logs.tables import ShardInfo, read_batches, read_table_ordered, shard_paths
from cua_bench.logs.writer import TABLES
from cua_bench.schema import Episode, Label, Step, Verdict, from_table, upgrade_table

SUMMARY_TASK_FIELDS = (
    "task_id",
    "logical_task_id",
    "os",
    "app",
    "category",
    "template_id",
    "source",
    "split",
    "instruction",
)
SUMMARY_EPISODE_FIELDS = (
    "episode_id",
    "env_id",
    "policy_id",
    "seed",
    "num_steps",
    "policy_config",
    "outcome",
    "error",
    "success",
    "success_visible",
    "checks_passed",
    "checks_total",
)

EPISODE_KEY = ("episode_id",)
VERDICT_KEY = ("episode_id", "judge_id", "judged_frame")
LABEL_KEY = ("episode_id", "labeller")
REWARD_KEY = ("episode_id", "judge_id", "calibration_hash", "mode", "rates_at")

_VERDICT_ITEM = pa.struct(
    [
        ("judge_id", pa.string()),
        ("verdict", pa.string()),
        ("probability", pa.float64()),
        ("judged_frame", pa.string()),
    ]
)
_LABEL_ITEM = pa.struct([("labeller", pa.string()), ("done", pa.bool_()), ("basis", pa.string())])


def latest(table: pa.Table, keys: Sequence[str], written: np.ndarray | None = None) -> pa.Table:
    """Keep the last row of each key (append-only tables: a later row supersedes).

    "Last" is the row written last by ``written`` (ns per row, from
    :func:`~cua_bench.logs.tables.read_table_ordered`), ties in table order; without
    ``written``, table order."""
    if table.num_rows == 0:
        return table
    if written is not None and len(written) > 1 and (np.diff(written) < 0).any():
        table = table.take(np.argsort(written, kind="stable"))
    key = table.column(keys[0])
    if len(keys) > 1:
        key = pc.binary_join_element_wise(
            *(table.column(k).cast(pa.string()) for k in keys), "\x1f"
        )
    if pc.count_distinct(key).as_py() == table.num_rows:
        return table  # the common case: nothing superseded
    keyed = pa.table({"key": key, "row": pa.array(np.arange(table.num_rows))})
    last = keyed.group_by("key", use_threads=False).aggregate([("row", "max")])
    return table.take(np.sort(last.column("row_max").to_numpy()))


def _grouped(table: pa.Table, ids: pa.ChunkedArray, item: pa.StructType) -> pa.ListArray:
    """Rows of ``table`` gathered into one list per id of ``ids`` (vectorized)."""
    names = [item.field(i).name for i in range(item.num_fields)]
    n = len(ids)
    if table.num_rows == 0:
        empty = pa.StructArray.from_arrays(
            [pa.array([], type=f.type) for f in item], fields=list(item)
        )
        return pa.ListArray.from_arrays(
            pa.array(np.zeros(n + 1, dtype=np.int32)), empty, type=pa.list_(item)
        )
    table = table.select(["episode_id", *names])
    pos = pc.index_in(table.column("episode_id"), value_set=ids.combine_chunks())
    if pos.null_count:  # rows about episodes not in this view
        keep = pc.is_valid(pos)
        table, pos = table.filter(keep), pos.filter(keep)
    order = pc.sort_indices(pos)
    table = table.take(order)
    counts = np.bincount(pos.take(order).to_numpy(zero_copy_only=False), minlength=n)
    offsets = pa.array(np.concatenate([[0], np.cumsum(counts)]).astype(np.int32))
    values = pa.StructArray.from_arrays(
        [table.column(c).combine_chunks().cast(item.field(c).type) for c in names],
        fields=list(item),
    )
    return pa.ListArray.from_arrays(offsets, values, type=pa.list_(item))


_LOGS_DIR = str(Path(__file__).resolve().parent)


def _caller_level() -> int:
    """The ``stacklevel`` that points a warning at the first frame outside
    ``cua_bench.logs``: the user's call, however deep the public method went."""
    frame, level = sys._getframe(1), 1
    while frame is not None and str(Path(frame.f_code.co_filename).resolve().parent) == _LOGS_DIR:
        frame, level = frame.f_back, level + 1
    return level


class UnverifiedLogWarning(UserWarning):
    """A log holds shards written before checksums: they cannot be verified."""


class LogReader:
    """Read a log directory written by :class:`~cua_bench.logs.LogWriter`."""

    def __init__(self, root: str | Path) -> None:
        self.root = Path(root)
        if not self.root.is_dir():
            raise CuaBenchError(f"{self.root}: no such log directory")
        self.unverified_shards: set[Path] = set()
        """Shards read so far that carry no checksums (log format 1)."""

    # ---------------------------------------------------------------- tables

    def _note(self, infos: dict[Path, ShardInfo]) -> None:
        new = {p for p, info in infos.items() if info.format == 1} - self.unverified_shards
        if new and not self.unverified_shards:
            warnings.warn(
                f"{self.root}: shards written before log format 2 carry no checksums and "
                f"are read unverified (first: {sorted(new)[0]})",
                UnverifiedLogWarning,
                stacklevel=_caller_level(),
            )
        self.unverified_shards |= new

    def table(self, name: str, columns: Sequence[str] | None = None) -> pa.Table:
        """A whole table (episodes, steps, verdicts, labels, rewards) at the current schema."""
        return self.table_ordered(name, columns)[0]

    def table_ordered(
        self, name: str, columns: Sequence[str] | None = None
    ) -> tuple[pa.Table, np.ndarray]:
        """:meth:`table` and, per row, when it was written (ns), for :func:`latest`."""
        if name not in TABLES:
            raise CuaBenchError(f"unknown log table {name!r}; choose from {sorted(TABLES)}")
        infos: dict[Path, ShardInfo] = {}
        table, written = read_table_ordered(self.root / name, TABLES[name], columns, infos=infos)
        self._note(infos)
        return table, written

    def _latest(self, name: str, keys: Sequence[str], columns: Sequence[str] | None) -> pa.Table:
        cols = list(columns) if columns else None
        if cols:
            cols += [k for k in keys if k not in cols]
        table, written = self.table_ordered(name, cols)
        table = latest(table, keys, written)
        return table.select(list(columns)) if columns else table

    def steps_table(self, columns: Sequence[str] | None = None) -> pa.Table:
        """Step rows of every complete episode, from the write of its latest episode
        row (an episode re-run on resume reads as its last run, as episodes do)."""
        cols = list(columns) if columns else None
        if cols and "episode_id" not in cols:
            cols = ["episode_id", *cols]
        parts, batch_ids = [], []
        infos: dict[Path, ShardInfo] = {}
        n_batches = 0
        for path in shard_paths(self.root / "steps"):
            infos[path] = info = ShardInfo()
            batches = list(read_batches(path, cols, info=info))
            if not batches:
                continue
            for batch in batches:  # each write is one batch: its number orders the writes
                batch_ids.append(np.full(batch.num_rows, n_batches, dtype=np.int64))
                n_batches += 1
            parts.append(upgrade_table(pa.Table.from_batches(batches), Step, file=path))
        self._note(infos)
        if not parts:
            empty = Step.arrow_schema().empty_table()
            return empty.select(list(columns)) if columns else empty
        table = pa.concat_tables(parts)
        if cols:
            table = table.select(cols)
        seq = np.concatenate(batch_ids)
        ids = self.episodes_table(["episode_id"]).column("episode_id").combine_chunks()
        pos = pc.index_in(table.column("episode_id"), value_set=ids)
        # the last batch that holds each episode wins; steps of episodes with no row are dropped
        last = np.full(len(ids), -1, dtype=np.int64)
        valid = pc.is_valid(pos).to_numpy(zero_copy_only=False)
        pos_np = pos.fill_null(0).to_numpy(zero_copy_only=False)
        np.maximum.at(last, pos_np[valid], seq[valid])
        table = table.filter(pa.array(valid & (last[pos_np] == seq)))
        return table.select(list(columns)) if columns else table

    def episodes_table(self, columns: Sequence[str] | None = None) -> pa.Table:
        """Episode rows, one per episode id (the last written wins, e.g. after a resume)."""
        return self._latest("episodes", EPISODE_KEY, columns)

    def verdicts_table(self, columns: Sequence[str] | None = None) -> pa.Table:
        """The verdict written last per (episode_id, judge_id, judged_frame)."""
        return self._latest("verdicts", VERDICT_KEY, columns)

    def labels_table(self, columns: Sequence[str] | None = None) -> pa.Table:
        """The label written last per (episode_id, labeller)."""
        return self._latest("labels", LABEL_KEY, columns)

    def rewards_table(self, columns: Sequence[str] | None = None) -> pa.Table:
        """The reward written last per (episode_id, judge_id, calibration_hash, mode,
        rates_at)."""
        return self._latest("rewards", REWARD_KEY, columns)

    def episode_ids(self) -> list[str]:
        """Ids of every complete episode."""
        return self.episodes_table(["episode_id"]).column("episode_id").to_pylist()

    # ---------------------------------------------------------------- summaries

    def summaries(self, *, with_screenshot: bool = True, with_verdicts: bool = True) -> pa.Table:
        """One row per episode: task and outcome fields, ground truth (and whether it
        can show on the final frame: success_visible), the final screenshot (PNG bytes) and the episode's verdicts and labels as lists.

        Reads only the episodes, verdicts and labels tables: never a step.
        """
        columns = ["episode_id", "task", *SUMMARY_EPISODE_FIELDS[1:]]
        if with_screenshot:
            columns.append("final_screenshot")
        episodes = self.episodes_table(columns)
        task = episodes.column("task")
        out: dict[str, Any] = {"episode_id": episodes.column("episode_id")}
        for name in SUMMARY_TASK_FIELDS:
            out[name] = pc.struct_field(task, name)
        for name in SUMMARY_EPISODE_FIELDS[1:]:
            out[name] = episodes.column(name)
        if with_screenshot:
            out["final_screenshot"] = pc.struct_field(episodes.column("final_screenshot"), "bytes")
        ids = episodes.column("episode_id")
        if with_verdicts:  # calibration reads one judge's verdicts itself, without lists
            out["verdicts"] = _grouped(self.verdicts_table(), ids, _VERDICT_ITEM)
        out["labels"] = _grouped(self.labels_table(), ids, _LABEL_ITEM)
        return pa.table(out)

    # ---------------------------------------------------------------- records

    def episodes(self) -> list[Episode]:
        """Every complete episode as a record (with its final screenshot)."""
        return from_table(self.episodes_table(), Episode)  # type: ignore[return-value]

    def verdicts(self) -> list[Verdict]:
        return from_table(self.verdicts_table(), Verdict)  # type: ignore[return-value]

    def labels(self) -> list[Label]:
        return from_table(self.labels_table(), Label)  # type: ignore[return-value]

    def _step_locations(self) -> dict[str, tuple[Path, int]]:
        """episode id -> (steps shard, batch index); each episode's steps are one batch."""
        where: dict[str, tuple[Path, int]] = {}
        infos: dict[Path, ShardInfo] = {}
        for path in shard_paths(self.root / "steps"):
            infos[path] = info = ShardInfo()
            for i, batch in enumerate(read_batches(path, ["episode_id"], info=info)):
                ids = pc.unique(batch.column("episode_id")).to_pylist()
                for eid in ids:
                    where[eid] = (path, i)
        self._note(infos)
        return where

    def steps(self, episode_id: str) -> list[Step]:
        """The steps of one episode, in order."""
        location = self._step_locations().get(episode_id)
        return self._read_steps(episode_id, location)

    def _read_steps(self, episode_id: str, location: tuple[Path, int] | None) -> list[Step]:
        if location is None:
            return []
        path, index = location
        for batch in read_batches(path, only_batch=index):
            table = upgrade_table(pa.Table.from_batches([batch]), Step, file=path)
            table = table.filter(pc.equal(table.column("episode_id"), episode_id))
            return sorted(from_table(table, Step), key=lambda s: s.index)  # type: ignore[attr-defined]
        return []

    def iter_episodes(self) -> Iterator[tuple[Episode, list[Step]]]:
        """Every complete episode with its steps, shard by shard, in writing order."""
        episodes = {e.episode_id: e for e in self.episodes()}
        locations = self._step_locations()
        yielded: set[str] = set()
        for path in shard_paths(self.root / "steps"):
            for i, batch in enumerate(read_batches(path)):
                table = upgrade_table(pa.Table.from_batches([batch]), Step, file=path)
                by_episode: dict[str, list[Step]] = defaultdict(list)
                for step in from_table(table, Step):
                    by_episode[step.episode_id].append(step)  # type: ignore[attr-defined]
                for eid, steps in by_episode.items():
                    if eid in episodes and locations.get(eid) == (path, i):
                        yielded.add(eid)
                        yield episodes[eid], sorted(steps, key=lambda s: s.index)
        for eid, episode in episodes.items():
            if eid not in yielded and episode.num_steps == 0:
                yield episode, []

    # ---------------------------------------------------------------- datasets

    def dataset(self, name: str = "episodes") -> datasets.Dataset:
        """A table as a ``datasets.Dataset`` (screenshots decode as images), with the
        latest row of each key, as the ``*_table`` methods give it."""
        latest_rows = {
            "episodes": self.episodes_table,
            "steps": self.steps_table,
            "verdicts": self.verdicts_table,
            "labels": self.labels_table,
            "rewards": self.rewards_table,
        }
        if name not in latest_rows:
            raise CuaBenchError(f"unknown log table {name!r}; choose from {sorted(latest_rows)}")
        return datasets.Dataset(latest_rows[name]())
