"""Episode.success_visible: recorded by real rollouts from the sim's judgeability (or a
precomputed --judgeability table), null in logs of schema version 1, which still read
and resume (schema version 2 shards appended beside version 1 ones)."""

from __future__ import annotations

import shutil
from dataclasses import replace
from pathlib import Path

import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from cua_bench.envs.sim import SimDesktopEnv
from cua_bench.envs.sim.env import ENV_ID
from cua_bench.envs.sim.judgeability import judge_task
from cua_bench.errors import CuaBenchError
from cua_bench.logs import LogReader, read_batches, shard_paths
from cua_bench.logs.tables import read_shard
from cua_bench.policies import make_policy
from cua_bench.rollout import (
    RolloutConfig,
    read_manifest,
    run_episode,
    run_rollout,
    write_manifest,
)
from cua_bench.rollout.judgeability import read_judgeability
from cua_bench.schema import (
    SCHEMA_VERSION,
    UPGRADES,
    VERSION_KEY,
    Episode,
    Task,
    TaskJudgeability,
    file_version,
    from_table,
    to_table,
    upgrade_table,
)
from cua_bench.splits import build_splits, read_tasks
from cua_bench.tasks import generate_tasks

from conftest import run_cli

V1_LOG = Path(__file__).parent / "fixtures" / "log_schema_v1"
SMALL = {"width": 640, "height": 400}
APP, OS, LIMIT = "file_manager", "macos", 6


def expected(task: Task, **env_kwargs) -> bool | None:
    """What the environment should record: judge_task at seed 0 in the episode's screen
    size (None when the oracle cannot solve the task, or fails on it)."""
    try:
        return judge_task(task, 0, env=SimDesktopEnv(**env_kwargs)).success_visible
    except Exception:
        return None


def v1_episode_shard() -> Path:
    (path,) = shard_paths(V1_LOG / "episodes")
    return path


# ---------------------------------------------------------------- schema and reading


def test_episodes_upgrade_from_1_with_an_explicit_step():
    assert SCHEMA_VERSION >= 2
    v1 = pa.Table.from_batches(list(read_batches(v1_episode_shard())))
    assert file_version(v1.schema) == ("episode", 1) and "success_visible" not in v1.column_names
    step = UPGRADES[("episode", 1)]
    stepped = step(v1)
    assert stepped.column("success_visible").type == pa.bool_()
    assert stepped.column("success_visible").null_count == v1.num_rows == 2
    assert step(stepped).equals(stepped)  # a column already there is left alone
    upgraded = upgrade_table(v1, Episode, file="v1.arrow")
    assert upgraded.schema.metadata[VERSION_KEY] == str(SCHEMA_VERSION).encode()
    assert [e.success_visible for e in from_table(upgraded, Episode)] == [None, None]


@pytest.fixture(scope="module")
def task_dir(tmp_path_factory, catalog) -> Path:
    out = tmp_path_factory.mktemp("tasks") / "tasks"
    build_splits(out, catalog, apps=[APP])
    return out


def test_other_records_need_no_step_from_1(task_dir):
    assert ("task", 1) not in UPGRADES
    task = read_tasks(task_dir, "calibration")[0]
    table = to_table([task], Task)
    meta = {**table.schema.metadata, VERSION_KEY: b"1"}
    assert from_table(upgrade_table(table.replace_schema_metadata(meta), Task), Task) == [task]


def test_a_v1_log_reads_with_success_visible_null():
    reader = LogReader(V1_LOG)
    episodes = reader.episodes()
    assert len(episodes) == 2 and {e.success_visible for e in episodes} == {None}
    assert reader.summaries(with_screenshot=False).column("success_visible").to_pylist() == [
        None,
        None,
    ]
    only = read_shard(v1_episode_shard(), Episode, ["episode_id", "success_visible"])
    assert only.column_names == ["episode_id", "success_visible"]
    assert only.column("success_visible").null_count == 2
    assert all(len(s) == e.num_steps for e, s in reader.iter_episodes())


# ---------------------------------------------------------------- resuming a v1 log


def v1_config(out: Path) -> RolloutConfig:
    return RolloutConfig(out=str(out), env_kwargs=dict(SMALL), max_steps=2)  # as the fixture


def test_a_v1_log_resumes_into_current_shards_and_mixed_shards_read(tmp_path):
    root = shutil.copytree(V1_LOG, tmp_path / "log")
    before = read_manifest(root)
    assert before.schema_version == 1
    tasks = [e.task for e in LogReader(root).episodes()]
    result = run_rollout(tasks, v1_config(root), resume=True, episodes_per_task=2)
    assert result.skipped == 2 and len(result.episodes) == 2
    assert result.run_id == before.run_id  # ids and seeds of the run are kept
    assert any(
        "written with schema_version 1" in n and f"version {SCHEMA_VERSION} shards" in n
        for n in result.notices
    )
    assert read_manifest(root) == before
    versions = sorted(
        file_version(pa.ipc.open_stream(pa.memory_map(str(p))).schema)[1]
        for p in shard_paths(root / "episodes")
    )
    assert versions == [1, SCHEMA_VERSION]
    reader = LogReader(root)
    by_id = {e.episode_id: e for e in reader.episodes()}
    assert len(by_id) == 4
    for task in tasks:
        old, new = (
            by_id[f"{before.run_id}/{task.task_id}#0"],
            by_id[f"{before.run_id}/{task.task_id}#1"],
        )
        assert old.success_visible is None
        assert new.success_visible == expected(task, **SMALL)
    assert any(e.success_visible is True for e in by_id.values())
    assert all(len(s) == e.num_steps for e, s in reader.iter_episodes())
    again = run_rollout(tasks, v1_config(root), resume=True, episodes_per_task=2)
    assert again.skipped == 4 and again.episodes == [] and again.totals.episodes == 4


def test_a_log_from_a_newer_schema_is_refused_on_resume(tmp_path):
    root = shutil.copytree(V1_LOG, tmp_path / "log")
    write_manifest(root, replace(read_manifest(root), schema_version=SCHEMA_VERSION + 1))
    tasks = [e.task for e in LogReader(root).episodes()]
    with pytest.raises(
        CuaBenchError,
        match=rf"schema_version {SCHEMA_VERSION + 1}, newer than the {SCHEMA_VERSION}",
    ):
        run_rollout(tasks, v1_config(root), resume=True)


# ---------------------------------------------------------------- rollouts record it


def test_a_success_that_leaves_no_trace_is_recorded_false(catalog):
    task = next(
        t
        for t in generate_tasks(catalog, apps=["file_manager"])
        if t.task_id == "macos.file_manager.show_hidden_files.6ddfc273e2"
    )
    episode, _ = run_episode(
        SimDesktopEnv(),
        make_policy("oracle"),
        task,
        seed=7,
        max_steps=15,
        episode_id="e",
        env_id=ENV_ID,
    )
    assert episode.success is True and episode.success_visible is False


def test_an_env_without_the_hook_records_null(catalog):
    class NoHook(SimDesktopEnv):
        success_visible = None  # type: ignore[assignment]

    task = next(t for t in generate_tasks(catalog, apps=["calculator"]) if t.os == "linux")
    episode, _ = run_episode(
        NoHook(), make_policy("oracle"), task, seed=1, max_steps=15, episode_id="e", env_id=ENV_ID
    )
    assert episode.success is True and episode.success_visible is None


def rollout_cli(task_dir: Path, out: Path, *extra: str):
    return run_cli(
        "rollout",
        "--tasks",
        str(task_dir),
        "--apps",
        APP,
        "--os",
        OS,
        "--limit",
        str(LIMIT),
        "--width",
        "640",
        "--height",
        "400",
        "--out",
        str(out),
        *extra,
    )


def by_task(out: Path) -> dict[str, Episode]:
    return {e.task.task_id: e for e in LogReader(out).episodes()}


def test_cli_rollout_records_what_judge_task_says(task_dir, tmp_path):
    res = rollout_cli(task_dir, tmp_path / "logs")
    assert res.returncode == 0, res.stderr
    episodes = by_task(tmp_path / "logs")
    assert len(episodes) == LIMIT
    values = {tid: e.success_visible for tid, e in episodes.items()}
    assert values == {tid: expected(e.task, **SMALL) for tid, e in episodes.items()}
    assert True in values.values()


def write_table(path: Path, rows: list[TaskJudgeability]) -> None:
    pq.write_table(to_table(rows, TaskJudgeability), path)


def row(task: Task, visible: bool | None, **kw) -> TaskJudgeability:
    return TaskJudgeability(
        task_id=task.task_id,
        app=task.app,
        template_id=task.template_id,
        os=task.os,
        look=kw.pop("look", task.os),
        env=kw.pop("env", ENV_ID),
        seed=0,
        success_visible=visible,
        **kw,
    )


def test_cli_takes_success_visible_from_a_judgeability_table(task_dir, tmp_path):
    """The table is believed (here deliberately flipped); a task it lacks is computed."""
    tasks = [t for t in read_tasks(task_dir, "calibration") if t.app == APP and t.os == OS][:LIMIT]
    truth = {t.task_id: expected(t, **SMALL) for t in tasks}
    flipped = {t.task_id: truth[t.task_id] is not True for t in tasks[:-1]}
    table = tmp_path / "judgeability.parquet"
    write_table(table, [row(t, flipped[t.task_id]) for t in tasks[:-1]])
    res = rollout_cli(task_dir, tmp_path / "logs", "--judgeability", str(table))
    assert res.returncode == 0, res.stderr
    assert f"{LIMIT - 1} of {LIMIT} task(s) in the table" in res.stderr
    got = {tid: e.success_visible for tid, e in by_task(tmp_path / "logs").items()}
    assert got == {**flipped, tasks[-1].task_id: truth[tasks[-1].task_id]}

    other_look = tmp_path / "windows.parquet"  # rows of another look do not apply
    write_table(other_look, [row(t, flipped[t.task_id], look="windows") for t in tasks[:-1]])
    res = rollout_cli(task_dir, tmp_path / "logs2", "--judgeability", str(other_look))
    assert res.returncode == 0, res.stderr
    assert {tid: e.success_visible for tid, e in by_task(tmp_path / "logs2").items()} == truth


def one_error_line(res) -> str:
    assert res.returncode == 2, (res.returncode, res.stderr)
    assert "Traceback" not in res.stderr
    lines = [ln for ln in res.stderr.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1, res.stderr
    return lines[0]


def test_a_corrupt_judgeability_table_exits_2_naming_the_file(task_dir, tmp_path):
    corrupt = tmp_path / "corrupt.parquet"
    corrupt.write_bytes(b"PAR1 this is not a parquet file")
    out = tmp_path / "logs"
    line = one_error_line(rollout_cli(task_dir, out, "--judgeability", str(corrupt)))
    assert str(corrupt) in line and "not a readable Parquet file" in line, line
    assert not out.exists()  # refused before anything is written


def test_other_bad_tables_name_the_file_and_the_problem(task_dir, tmp_path):
    task = read_tasks(task_dir, "calibration")[0]
    tasks_file = tmp_path / "tasks.parquet"
    pq.write_table(to_table([task], Task), tasks_file)
    elsewhere = tmp_path / "elsewhere.parquet"
    write_table(elsewhere, [row(task, True, env="cua-bench/osworld-v0")])
    bad_value = tmp_path / "bad_value.parquet"
    table = to_table([row(task, True)], TaskJudgeability)
    col = table.schema.get_field_index("os")
    pq.write_table(table.set_column(col, "os", pa.array(["beos"])), bad_value)
    cases = {
        tasks_file: "holds task records, expected task_judgeability",
        elsewhere: "computed by cua-bench/osworld-v0, not by cua-bench/sim-v0",
        bad_value: "not valid TaskJudgeability rows (os:",
        tmp_path / "missing.parquet": "no such file",
    }
    for path, problem in cases.items():
        with pytest.raises(CuaBenchError) as err:
            read_judgeability(path, ENV_ID)
        assert str(path) in str(err.value) and problem in str(err.value), str(err.value)
    good = tmp_path / "good.parquet"
    write_table(good, [row(task, False), row(task, None, look="windows")])
    assert read_judgeability(good, ENV_ID) == {
        (task.task_id, task.os): False,
        (task.task_id, "windows"): None,
    }
