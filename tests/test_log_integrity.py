"""Log integrity: checksums per column, damaged bytes are errors (never wrong values,
never a crash), recovery sets damaged shards aside, exclusive temporary files, steps
deduplicated like episodes, and logs from before checksums still read."""

from __future__ import annotations

import json
import os
import random
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

import pyarrow as pa
import pytest

from cua_bench.errors import CuaBenchError, SchemaError
from cua_bench.io import atomic_directory
from cua_bench.logs import (
    CorruptShardError,
    LogReader,
    LogWriter,
    UnverifiedLogWarning,
    finalize_partial,
    shard_paths,
)
from cua_bench.logs.integrity import CHECKSUM_KEY, LOG_FORMAT_KEY
from cua_bench.logs.recovery import recover
from cua_bench.logs.tables import create_exclusive, read_batches

from logfixtures import episode, write

TESTS = Path(__file__).parent
LEGACY = TESTS / "fixtures" / "legacy_log_v1"


def flip(path: Path, offset: int, bit: int = 0) -> None:
    data = bytearray(path.read_bytes())
    data[offset] ^= 1 << bit
    path.write_bytes(bytes(data))


def test_every_batch_carries_column_checksums_and_the_format(tmp_path):
    write(tmp_path, 2)
    shard = shard_paths(tmp_path / "steps")[0]
    with pa.memory_map(str(shard)) as src:
        reader = pa.ipc.open_stream(src)
        assert reader.schema.metadata[LOG_FORMAT_KEY] == b"2"
        _batch, meta = reader.read_next_batch_with_custom_metadata()
    sums = json.loads(meta[CHECKSUM_KEY])
    assert sums["rows"] == 3 and set(sums["columns"]) == set(reader.schema.names)


def test_a_flipped_screenshot_byte_fails_only_readers_of_that_column(tmp_path):
    # Shards are zstd-compressed: noise is stored in zstd's raw blocks, so the frame's
    # bytes appear in the file as written and the flip lands inside it.
    with LogWriter(tmp_path) as writer:
        for i in range(3):
            ep, steps = episode(i)
            noise = random.Random(i).randbytes(40_000)
            writer.write_episode(ep.model_copy(update={"final_screenshot": noise}), steps)
    shard = shard_paths(tmp_path / "episodes")[0]
    good = LogReader(tmp_path).episodes()[1].final_screenshot
    data = shard.read_bytes()
    flip(shard, data.index(good) + len(good) // 2)  # inside episode 1's final screenshot
    reader = LogReader(tmp_path)
    # summaries without screenshots never decompress, read or hash that column
    assert reader.summaries(with_screenshot=False).num_rows == 3
    with pytest.raises(CorruptShardError, match=r"byte offset \d+: column 'final_screenshot'"):
        reader.summaries()
    with pytest.raises(SchemaError, match=shard.name):
        reader.episodes()


FUZZ = """
import sys, tempfile, warnings
from pathlib import Path
sys.path.insert(0, {tests!r})
from cua_bench.errors import SchemaError
from cua_bench.logs import LogReader, LogWriter, shard_paths
from logfixtures import episode, write

def snapshot(r):
    return (
        [e.model_dump() for e in r.episodes()],
        r.summaries(with_screenshot=False).to_pylist(),
        [(e.episode_id, [s.model_dump() for s in st]) for e, st in r.iter_episodes()],
        r.steps_table().to_pylist(),
    )

warnings.simplefilter("error")  # a damaged header must never read as an unverified log
root = Path(tempfile.mkdtemp())
with LogWriter(root) as w:
    for i in range(3):
        w.write_episode(*episode(i))
ref = snapshot(LogReader(root))
stats = {{"error": 0, "same": 0}}
for table in ("episodes", "steps"):
    shard = shard_paths(root / table)[0]
    data = shard.read_bytes()
    for pos in range(0, len(data), {stride}):
        bad = bytearray(data)
        bad[pos] ^= 1 << (pos % 8)
        shard.write_bytes(bytes(bad))
        try:
            got = snapshot(LogReader(root))
        except SchemaError:
            stats["error"] += 1
            continue
        if got != ref:
            print("WRONG", table, pos, flush=True)
            sys.exit(1)
        stats["same"] += 1
    shard.write_bytes(data)
print(stats["error"], stats["same"])
"""


def test_bit_flips_anywhere_are_errors_never_wrong_values_or_crashes(tmp_path):
    """Flip one bit at a time through both tables' shards, in a child process, so a
    crash of the interpreter (the landed reader segfaulted on one) fails the test."""
    script = tmp_path / "fuzz.py"
    script.write_text(FUZZ.format(tests=str(TESTS), stride=29))
    res = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=240)
    assert res.returncode == 0, (res.returncode, res.stdout[-2000:], res.stderr[-2000:])
    errors, same = map(int, res.stdout.split())
    # most flips hit checked bytes; the rest fall in padding and read back identical
    assert errors > same > 0


def test_finished_shard_cut_at_a_batch_boundary_is_an_error(tmp_path):
    write(tmp_path, 3, max_episodes_per_shard=10)
    shard = shard_paths(tmp_path / "steps")[0]
    data = shard.read_bytes()
    shard.write_bytes(data[:-8])  # only the end-of-stream marker gone: three whole batches
    with pytest.raises(CorruptShardError, match="without the end-of-stream marker"):
        LogReader(tmp_path).steps_table()


def test_recover_sets_a_damaged_partial_shard_aside_and_keeps_what_verifies(tmp_path):
    """The landed resume kept the readable prefix of a partial shard with damaged bytes
    in the middle and deleted the original: episodes then had num_steps > 0 and no steps."""
    w = write(tmp_path, 6, close=False)
    steps = w._steps.current_shard
    data = steps.read_bytes()
    w._steps.abandon()
    w._episodes.abandon()  # as if killed: both shards stay partial
    flip(steps, data.index(b"ep-00003") + 3)  # inside the fourth batch of the steps shard
    report = recover(tmp_path)
    assert len(report.set_aside) == 1 and report.set_aside[0].batches_kept == 5
    moved = report.set_aside[0].moved_to  # kept whole, never deleted
    assert moved.is_relative_to(tmp_path / "damaged") and len(moved.read_bytes()) == len(data)
    r = LogReader(tmp_path)
    assert len(r.episode_ids()) == 6
    from cua_bench.rollout import completed_episodes

    done = completed_episodes(r)
    assert "ep-00003" not in done and len(done) == 5  # its steps were lost: it runs again
    assert all(p.name.endswith(".arrow") for p in shard_paths(tmp_path / "steps"))


def test_recover_finishes_a_killed_writers_shards_and_drops_only_the_cut_tail(tmp_path):
    w = write(tmp_path, 4, close=False)
    steps = w._steps.current_shard
    w._steps.abandon()
    w._episodes.abandon()
    steps.write_bytes(steps.read_bytes()[:-50])  # killed inside the last batch
    report = recover(tmp_path)
    assert not report.set_aside and len(report.finalized) == 2
    r = LogReader(tmp_path)
    from cua_bench.rollout import completed_episodes

    assert sorted(completed_episodes(r)) == ["ep-00000", "ep-00001", "ep-00002"]


def test_a_partial_shard_renamed_while_read_ends_at_its_last_whole_batch(tmp_path):
    """CI failure of stop 24: a reader mapped a partial shard whose last batch was
    half written, the writer finished and renamed it, and the crash-tail check reopened
    the old name (FileNotFoundError). The check now reads the reader's own mapping."""
    w = write(tmp_path, 4, close=False)
    steps = w._steps.current_shard
    w._steps.abandon()
    w._episodes.abandon()
    steps.write_bytes(steps.read_bytes()[:-50])  # the last batch half written
    batches = read_batches(steps, ["episode_id"])
    first = next(batches)  # the shard is mapped now
    steps.rename(steps.with_name(steps.name.removesuffix(".partial")))
    rest = list(batches)
    ids = [i for b in [first, *rest] for i in b.column("episode_id").to_pylist()]
    assert sorted(set(ids)) == ["ep-00000", "ep-00001", "ep-00002"]


def test_a_live_writers_shard_is_never_finalized(tmp_path):
    w = write(tmp_path, 2, close=False)
    with pytest.raises(SchemaError, match="live writer"):
        finalize_partial(w._steps.current_shard)
    with pytest.raises(CuaBenchError, match="still being written"):
        recover(tmp_path)
    w.close()


def test_temporary_files_are_never_opened_through_a_symlink(tmp_path):
    victim = tmp_path / "victim.txt"
    victim.write_text("keep me")
    link = tmp_path / "planted"
    link.symlink_to(victim)
    with pytest.raises(FileExistsError):
        create_exclusive(link)
    # the landed rewrite used ".<name>.tmp": a link planted there is left alone
    w = write(tmp_path / "log", 2, close=False)
    final = w._episodes.current_shard.name.removesuffix(".partial")
    (tmp_path / "log" / "episodes" / f".{final}.tmp").symlink_to(victim)
    w.close()  # the episodes shard is compacted through a temporary file
    assert victim.read_text() == "keep me"
    assert LogReader(tmp_path / "log").episode_ids() == ["ep-00000", "ep-00001"]


def test_steps_dataset_keeps_only_each_episodes_latest_write(tmp_path):
    write(tmp_path, 3)
    with LogWriter(tmp_path) as w:  # episode 1 re-run (a resume) with 2 steps
        w.write_episode(*episode(1, n_steps=2))
        w._steps.append(episode(9)[1])  # steps of an episode whose row never came
    ds = LogReader(tmp_path).dataset("steps")
    keys = list(zip(ds["episode_id"], ds["index"], strict=True))
    assert len(keys) == len(set(keys)) == 3 + 2 + 3
    assert sorted(i for e, i in keys if e == "ep-00001") == [0, 1]
    assert "ep-00009" not in ds["episode_id"]


def test_a_log_from_before_checksums_reads_and_is_reported_once(tmp_path):
    root = shutil.copytree(LEGACY, tmp_path / "legacy")
    reader = LogReader(root)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        ids = reader.episode_ids()
        summaries = reader.summaries()
        steps = [len(s) for _, s in reader.iter_episodes()]
    assert len(ids) == 3 and steps == [2, 2, 2]
    assert summaries.column("verdicts").to_pylist()[0][0]["verdict"] == "yes"
    assert [type(w.message) for w in caught] == [UnverifiedLogWarning]
    assert caught[0].filename == __file__  # it points at the caller, not at the reader
    for read in (lambda r: r.summaries(), lambda r: r.table("episodes"), lambda r: r.verdicts()):
        with warnings.catch_warnings(record=True) as again:
            warnings.simplefilter("always")
            read(LogReader(root))
        assert [w.filename for w in again] == [__file__]
    assert len(reader.unverified_shards) == 4
    report = recover(root)
    assert len(report.unverified) == 4 and not report.set_aside


@pytest.mark.filterwarnings("ignore::cua_bench.logs.UnverifiedLogWarning")
def test_legacy_shards_with_invalid_structure_are_errors(tmp_path):
    root = shutil.copytree(LEGACY, tmp_path / "legacy")
    shard = shard_paths(root / "steps")[0]
    batches = list(read_batches(shard))
    assert batches and all(b.num_rows for b in batches)
    data = shard.read_bytes()
    seen = 0
    for pos in range(400, 3000, 7):  # metadata of the first batch: lengths and offsets
        bad = bytearray(data)
        bad[pos] ^= 0x10
        shard.write_bytes(bytes(bad))
        try:
            LogReader(root).steps_table(["episode_id", "index"])
        except SchemaError:
            seen += 1
    shard.write_bytes(data)
    assert seen > 0


def test_build_splits_never_replaces_a_directory_that_appeared_meanwhile(tmp_path):
    out = tmp_path / "tasks"
    with (
        pytest.raises(CuaBenchError, match="appeared while this command ran"),
        atomic_directory(out) as tmp,
    ):
        (tmp / "new.txt").write_text("mine")
        out.mkdir()
        (out / "theirs.txt").write_text("theirs")
    assert os.listdir(out) == ["theirs.txt"]
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # temp removed
    with pytest.raises(CuaBenchError, match="appeared while"), atomic_directory(tmp_path / "e"):
        (tmp_path / "e").mkdir()  # even an empty one is not replaced
    with atomic_directory(out, overwrite=True) as tmp:
        (tmp / "new.txt").write_text("mine")
    assert os.listdir(out) == ["new.txt"]
