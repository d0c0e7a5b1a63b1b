"""Trajectory logs: round trips, cheap summaries, reading while writing, crash safety."""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import datasets
import pyarrow as pa
import pytest

from cua_bench import schema
from cua_bench.errors import SchemaError
from cua_bench.logs import (
    LogReader,
    LogWriter,
    append_labels,
    append_verdicts,
    finalize_partial,
    shard_paths,
)
from cua_bench.schema import JudgeIdentity, Label, Verdict

from logfixtures import episode, write

JUDGE = JudgeIdentity(model="Qwen/Qwen2-VL-7B-Instruct", prompt_version="paper-v1")


def test_round_trip_and_iteration(tmp_path):
    write(tmp_path, 5, max_episodes_per_shard=2)
    assert len(shard_paths(tmp_path / "episodes")) == 3
    r = LogReader(tmp_path)
    assert r.episode_ids() == [f"ep-{i:05d}" for i in range(5)]
    pairs = list(r.iter_episodes())
    assert [(e.episode_id, [s.index for s in st]) for e, st in pairs] == [
        (f"ep-{i:05d}", [0, 1, 2]) for i in range(5)
    ]
    ep, steps = episode(3)
    assert r.steps("ep-00003") == steps
    assert [e for e, _ in pairs][3] == ep


def test_summaries_never_touch_steps(tmp_path):
    write(tmp_path, 4)
    append_verdicts(
        tmp_path,
        [
            Verdict(
                episode_id="ep-00001",
                judge_id=JUDGE.judge_id(),
                judge=JUDGE,
                verdict="yes",
                probability=0.9,
            )
        ],
    )
    append_labels(
        tmp_path,
        [
            Label(episode_id="ep-00001", labeller="ann", done=False),
            Label(episode_id="ep-00002", labeller="ann", done=True),
        ],
    )
    shutil.rmtree(tmp_path / "steps")  # summaries must not need it
    s = LogReader(tmp_path).summaries()
    rows = {r["episode_id"]: r for r in s.to_pylist()}
    assert rows["ep-00001"]["verdicts"] == [
        {
            "judge_id": JUDGE.judge_id(),
            "verdict": "yes",
            "probability": 0.9,
            "judged_frame": "final_observation",
        }
    ]
    assert rows["ep-00001"]["labels"] == [{"labeller": "ann", "done": False, "basis": None}]
    assert rows["ep-00000"]["verdicts"] == [] and rows["ep-00000"]["success"] is True
    assert rows["ep-00003"]["final_screenshot"] == episode(3)[0].final_screenshot
    assert rows["ep-00002"]["instruction"] == "Add a note"
    assert (
        "final_screenshot" not in LogReader(tmp_path).summaries(with_screenshot=False).column_names
    )


def test_later_rows_supersede_earlier_ones(tmp_path):
    write(tmp_path, 2)
    append_labels(tmp_path, [Label(episode_id="ep-00000", labeller="ann", done=False)])
    append_labels(
        tmp_path,
        [
            Label(episode_id="ep-00000", labeller="ann", done=True),
            Label(episode_id="ep-00000", labeller="bob", done=False),
        ],
    )
    labels = LogReader(tmp_path).labels_table().to_pylist()
    assert sorted((r["labeller"], r["done"]) for r in labels) == [("ann", True), ("bob", False)]
    # an episode rewritten (e.g. re-run on resume) reads as its last version
    w = LogWriter(tmp_path)
    ep, steps = episode(1, n_steps=2)
    w.write_episode(ep, steps)
    w.close()
    r = LogReader(tmp_path)
    assert r.episode_ids() == ["ep-00000", "ep-00001"]
    assert [len(st) for _, st in r.iter_episodes()] == [3, 2]


def test_readable_while_writing(tmp_path):
    w = write(tmp_path, 3, close=False)
    assert all(p.name.endswith(".arrow.partial") for p in shard_paths(tmp_path / "episodes"))
    r = LogReader(tmp_path)
    assert len(r.episode_ids()) == 3 and len(r.steps("ep-00002")) == 3
    w.write_episode(*episode(3))
    assert len(r.episode_ids()) == 4
    w.close()
    assert all(p.name.endswith(".arrow") for p in shard_paths(tmp_path / "episodes"))


def test_datasets_view_decodes_screenshots(tmp_path):
    write(tmp_path, 2)
    steps = LogReader(tmp_path).dataset("steps")
    assert isinstance(steps.features["screenshot"], datasets.Image)
    assert steps[0]["screenshot"].size == (64, 40)
    eps = LogReader(tmp_path).dataset("episodes")
    assert eps.num_rows == 2 and eps[0]["task"]["app"] == "notes"


def test_write_episode_checks_its_steps(tmp_path):
    w = LogWriter(tmp_path)
    ep, steps = episode(0)
    with pytest.raises(ValueError, match="num_steps is 3 but 2 steps"):
        w.write_episode(ep, steps[:2])
    with pytest.raises(ValueError, match="step 1 has episode_id"):
        w.write_episode(
            ep, [steps[0], steps[1].model_copy(update={"episode_id": "other"}), steps[2]]
        )


def test_truncated_partial_shard_reads_a_prefix_at_every_offset(tmp_path):
    write(tmp_path / "src", 4, close=False)
    ep_partial = shard_paths(tmp_path / "src" / "episodes")[0]
    data = ep_partial.read_bytes()
    counts = []
    for cut in [*range(0, len(data), max(1, len(data) // 400)), len(data)]:
        root = tmp_path / "cut"
        shutil.rmtree(root, ignore_errors=True)
        shutil.copytree(tmp_path / "src", root)
        target = root / "episodes" / ep_partial.name
        target.write_bytes(data[:cut])
        ids = LogReader(root).episode_ids()
        assert ids == [f"ep-{i:05d}" for i in range(len(ids))]
        counts.append(len(ids))
    assert counts == sorted(counts) and counts[0] == 0 and counts[-1] == 4


def test_truncated_finished_shard_is_an_error_that_names_the_file(tmp_path):
    write(tmp_path, 3)
    shard = shard_paths(tmp_path / "episodes")[0]
    shard.write_bytes(shard.read_bytes()[:-100])
    with pytest.raises(
        SchemaError, match=rf"{shard.name}: batch 0 at byte offset \d+: truncated or corrupt shard"
    ):
        LogReader(tmp_path).episode_ids()


def test_stale_partial_shards_can_be_finalized(tmp_path):
    write(tmp_path, 3, close=False)
    for p in shard_paths(tmp_path / "episodes") + shard_paths(tmp_path / "steps"):
        p.write_bytes(p.read_bytes()[:-7])  # killed mid-batch
        finalize_partial(p)
    assert all(p.name.endswith(".arrow") for p in shard_paths(tmp_path / "episodes"))
    r = LogReader(tmp_path)
    assert r.episode_ids() == ["ep-00000", "ep-00001"]
    assert [len(s) for _, s in r.iter_episodes()] == [3, 3]


def test_shard_from_a_newer_version_is_refused(tmp_path, monkeypatch):
    monkeypatch.setattr(schema, "SCHEMA_VERSION", schema.SCHEMA_VERSION + 1)
    write(tmp_path, 1)
    monkeypatch.undo()
    with pytest.raises(
        SchemaError, match=f"newer than the {schema.SCHEMA_VERSION} this cua-bench reads"
    ):
        LogReader(tmp_path).episode_ids()


WRITER_SCRIPT = """
import sys
sys.path.insert(0, {tests!r})
from cua_bench.logs import LogWriter
from logfixtures import episode, write
w = LogWriter(sys.argv[1])
big = bytes(range(256)) * 2000  # ~0.5 MB per screenshot: writes take a while
i = 0
while True:
    w.write_episode(*episode(i, n_steps=4, screenshot=big))
    print(i, flush=True)
    i += 1
"""


@pytest.mark.parametrize("delay", [0.0, 0.003, 0.011, 0.027])
def test_killed_writer_loses_at_most_the_episode_in_progress(tmp_path, delay):
    script = tmp_path / "writer.py"
    script.write_text(WRITER_SCRIPT.format(tests=str(Path(__file__).parent)))
    logs = tmp_path / "logs"
    proc = subprocess.Popen(
        [sys.executable, str(script), str(logs)],
        stdout=subprocess.PIPE,
        text=True,
        env={**os.environ, "PYTHONUNBUFFERED": "1"},
    )
    reported = []
    assert proc.stdout is not None
    while len(reported) < 3:
        reported.append(int(proc.stdout.readline()))
    time.sleep(delay)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    reported += [int(line) for line in proc.stdout.read().split()]
    r = LogReader(logs)
    ids = r.episode_ids()
    assert ids[: len(reported)] == [f"ep-{i:05d}" for i in reported]
    assert len(ids) <= len(reported) + 1
    for ep, steps in r.iter_episodes():
        assert len(steps) == ep.num_steps == 4
    assert len(list(r.iter_episodes())) == len(ids)
    assert isinstance(r.summaries(), pa.Table)


def test_the_row_written_last_wins_whatever_its_writers_age(tmp_path):
    """Shard order is each writer's creation time: the landed reader let an older row in
    a newer shard beat a relabel appended later by a long-lived writer."""
    from cua_bench.logs.tables import ShardWriter

    write(tmp_path, 2)
    old_writer = ShardWriter(tmp_path / "labels", Label)  # created first: oldest name
    old_writer.append([Label(episode_id="ep-00000", labeller="ann", done=False)])
    append_labels(tmp_path, [Label(episode_id="ep-00000", labeller="ann", done=True)])
    old_writer.append([Label(episode_id="ep-00000", labeller="ann", done=None)])  # relabel
    r = LogReader(tmp_path)
    assert r.labels_table().to_pylist()[0]["done"] is None  # read while it is partial
    old_writer.close()
    assert LogReader(tmp_path).labels_table().to_pylist()[0]["done"] is None
    from cua_bench.logs.recovery import recover

    recover(tmp_path)  # rewriting shards keeps when each batch was written
    assert LogReader(tmp_path).labels_table().to_pylist()[0]["done"] is None


def test_verdicts_are_keyed_by_episode_judge_and_judged_frame(tmp_path):
    write(tmp_path, 1)

    def verdict(frame: str, answer: str) -> Verdict:
        return Verdict(
            episode_id="ep-00000",
            judge_id=JUDGE.judge_id(),
            judge=JUDGE,
            verdict=answer,
            judged_frame=frame,
        )

    append_verdicts(tmp_path, [verdict("final_observation", "no"), verdict("step:1", "yes")])
    append_verdicts(tmp_path, [verdict("final_observation", "yes")])
    rows = LogReader(tmp_path).verdicts_table(["judged_frame", "verdict"]).to_pylist()
    assert sorted((r["judged_frame"], r["verdict"]) for r in rows) == [
        ("final_observation", "yes"),
        ("step:1", "yes"),
    ]


def test_rewards_of_schema_2_read_as_corrected_rewards_at_the_estimate(tmp_path):
    from cua_bench.schema import Reward, upgrade_table

    v2 = pa.table(
        {
            "episode_id": ["ep-00000"],
            "judge_id": ["qwen@1"],
            "calibration_hash": ["abc"],
            "stratum": ["linux"],
            "raw_reward": [1.0],
            "corrected_reward": [1.25],
            "e_plus": [0.1],
            "e_minus": [0.1],
            "created_at": [None],
        },
        schema=pa.schema(
            [
                ("episode_id", pa.string()),
                ("judge_id", pa.string()),
                ("calibration_hash", pa.string()),
                ("stratum", pa.string()),
                ("raw_reward", pa.float64()),
                ("corrected_reward", pa.float64()),
                ("e_plus", pa.float64()),
                ("e_minus", pa.float64()),
                ("created_at", pa.string()),
            ],
            metadata={schema.VERSION_KEY: b"2", schema.RECORD_KEY: b"reward"},
        ),
    )
    (row,) = schema.from_table(upgrade_table(v2, Reward), Reward)
    assert (row.mode, row.rates_at, row.reward, row.raw_reward) == (
        "corrected",
        "estimate",
        1.25,
        1.0,
    )


def test_summaries_carry_what_calibration_groups_and_filters_by(tmp_path):
    write(tmp_path, 2)
    s = LogReader(tmp_path).summaries(with_screenshot=False)
    for name in (
        "category",
        "logical_task_id",
        "source",
        "policy_config",
        "error",
        "success_visible",
        "checks_passed",
        "checks_total",
    ):
        assert name in s.column_names
    ep, _ = episode(0)
    row = s.to_pylist()[0]
    assert (row["category"], row["logical_task_id"], row["source"]) == (
        ep.task.category,
        ep.task.logical_task_id,
        ep.task.source,
    )


def test_final_frames_come_a_batch_at_a_time_from_the_row_written_last(tmp_path):
    """The judge CLI held every final screenshot of a log in memory at once."""
    from cua_bench.logs import FinalFrames

    from logfixtures import png

    write(tmp_path, 5, max_episodes_per_shard=2)  # 3 episode shards
    with LogWriter(tmp_path) as w:  # episode 1 re-run (a resume): its new frame wins
        ep, steps = episode(1, screenshot=png(200))
        w.write_episode(ep.model_copy(update={"final_screenshot": png(250)}), steps)
    frames = FinalFrames(tmp_path, cached_batches=1)
    got = frames.get(["ep-00004", "ep-00001", "ep-00000", "nope"])
    reader = LogReader(tmp_path)
    expected = {e.episode_id: e.final_screenshot for e in reader.episodes()}
    assert got == {k: expected[k] for k in ("ep-00004", "ep-00001", "ep-00000")}
    assert got["ep-00001"] == png(250) and "nope" not in frames
    assert len(frames._cache) == 1  # only the batch read last is kept
