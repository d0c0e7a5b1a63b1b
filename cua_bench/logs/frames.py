"""Final screenshots of chosen episodes, read a record batch at a time.

A judge needs the final frame of every episode it judges, but holding every frame of a
large log at once does not fit in memory (100,000 episodes of 50 KB PNGs are 5 GB).
:class:`FinalFrames` first finds where each episode's winning row (the one written last)
lives, reading only the ``episode_id`` column, then reads the screenshot column of one
shard batch at a time when asked, keeping the last few batches: a judge walks the
episodes in log order, so consecutive requests hit the same batch.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import pyarrow.compute as pc

from cua_bench.errors import CuaBenchError
from cua_bench.logs.tables import ShardInfo, read_batches, shard_created_ns, shard_paths

CACHED_BATCHES = 2


class FinalFrames:
    """``frames.get(ids)``: episode id -> final screenshot (PNG bytes, or None)."""

    def __init__(self, root: str | Path, *, cached_batches: int = CACHED_BATCHES) -> None:
        self.root = Path(root)
        self.cached_batches = cached_batches
        self._where: dict[str, tuple[Path, int, int]] = {}
        self._cache: OrderedDict[tuple[Path, int], dict[str, bytes | None]] = OrderedDict()
        best: dict[str, tuple[int, int]] = {}  # id -> (written, position): the last wins
        position = 0
        for path in shard_paths(self.root / "episodes"):
            info = ShardInfo()
            for index, batch in enumerate(read_batches(path, ["episode_id"], info=info)):
                written = info.written[-1]
                stamp = shard_created_ns(path) if written is None else written
                for row, eid in enumerate(batch.column("episode_id").to_pylist()):
                    position += 1
                    if eid not in best or (stamp, position) >= best[eid]:
                        best[eid] = (stamp, position)
                        self._where[eid] = (path, index, row)

    def __contains__(self, episode_id: str) -> bool:
        return episode_id in self._where

    def _batch(self, path: Path, index: int) -> dict[str, bytes | None]:
        key = (path, index)
        if key in self._cache:
            self._cache.move_to_end(key)
            return self._cache[key]
        rows: dict[str, bytes | None] = {}
        for batch in read_batches(path, ["episode_id", "final_screenshot"], only_batch=index):
            ids = batch.column("episode_id").to_pylist()
            shots = pc.struct_field(batch.column("final_screenshot"), "bytes").to_pylist()
            rows = dict(zip(ids, shots, strict=True))
        self._cache[key] = rows
        while len(self._cache) > self.cached_batches:
            self._cache.popitem(last=False)
        return rows

    def get(self, episode_ids: Iterable[str]) -> dict[str, bytes | None]:
        """The final screenshots of ``episode_ids`` (ids not in the log are left out)."""
        out: dict[str, bytes | None] = {}
        for eid in episode_ids:
            where = self._where.get(eid)
            if where is not None:
                path, index, _row = where
                out[eid] = self._batch(path, index).get(eid)
        return out


class StepFrames:
    """The step screenshots a judge of the last K frames sees before the final one.

    Refuses, naming the run, a log whose episodes have steps without screenshots (or no
    step rows at all): a last-K judge would silently see only the final frame there.
    """

    def __init__(self, reader: Any, frames: int, rows: Sequence[dict[str, Any]]) -> None:
        self.reader = reader
        self.k = frames
        self._where = reader._step_locations()
        for row in rows:  # check one episode up front: an error before any verdict
            if row.get("num_steps"):
                self.before_final(row["episode_id"])
                break

    def _refuse(self, episode_id: str, why: str) -> CuaBenchError:
        run = episode_id.split("/", 1)[0] if "/" in episode_id else "(no run id)"
        return CuaBenchError(
            f"run {run} in {self.reader.root}: {why} (episode {episode_id}); judging the "
            f"last {self.k} frames needs the step screenshots; use frames=1"
        )

    def before_final(self, episode_id: str) -> list[bytes]:
        """Screenshots of the last K - 1 steps, oldest first (fewer when the episode had
        fewer steps)."""
        location = self._where.get(episode_id)
        if location is None:
            raise self._refuse(episode_id, "no step rows are logged")
        steps = self.reader._read_steps(episode_id, location)[-(self.k - 1) :]
        shots = [s.screenshot for s in steps]
        if any(shot is None for shot in shots):
            raise self._refuse(episode_id, "its steps were logged without screenshots")
        return shots  # type: ignore[return-value]
