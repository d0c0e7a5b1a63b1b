"""success_visible: computed from two real runs of the sim, masked only where the clock
and notifications are, and written by ``cua-bench tasks judgeability`` (which a Ctrl-C
or a kill -9 leaves with the previous table and no temporary file)."""

from __future__ import annotations

import os
import signal
import time

import numpy as np
import pyarrow.parquet as pq
import pytest

from cua_bench.envs.sim import SimDesktopEnv
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.judgeability import frames_match, judge_task
from cua_bench.envs.sim.render import clock_rects
from cua_bench.schema import TaskJudgeability, from_table
from cua_bench.tasks import generate_tasks

import rolloutproc as rp
from conftest import copy_shipped, run_cli


def first_task(catalog, app, template, os="linux"):
    return next(
        t for t in generate_tasks(catalog, apps=[app]) if t.template_id == template and t.os == os
    )


def test_masks_hide_only_their_rectangles():
    a = np.zeros((40, 60, 3), np.uint8)
    b = a.copy()
    b[5:10, 5:10] = 255
    assert frames_match(a, b, [Rect(5, 5, 5, 5)])
    assert not frames_match(a, b, [Rect(5, 5, 4, 5)])
    assert not frames_match(a, b, [])


@pytest.mark.parametrize("look", ["macos", "windows", "linux"])
def test_clock_rects_cover_the_drawn_clock(look, catalog):
    """Painting the clock areas the bar colour leaves the rest of the frame as drawn, and
    the clock text is inside them (the frame changes where they are)."""
    env = SimDesktopEnv(look=look, distractors=False)
    env.reset(seed=0, options={"task": first_task(catalog, "clock", "one_time_alarm")})
    rects = clock_rects(env.desktop)
    assert rects
    frame = np.array(env.screenshot())
    for r in rects:
        patch = frame[r.y : r.bottom, r.x : r.right]
        assert len(np.unique(patch.reshape(-1, 3), axis=0)) > 1, f"{look}: no clock text in {r}"


def test_a_visible_success_and_its_committing_step(catalog):
    task = first_task(catalog, "text_editor", "font_size")
    row = judge_task(task, 0, env=SimDesktopEnv())
    assert row.success_visible is True
    assert row.detail is None
    assert 0 <= row.committing_step < row.steps - 1  # finish() comes after the commit
    assert judge_task(task, 0, env=SimDesktopEnv()) == row  # deterministic


def test_a_success_that_leaves_no_trace(catalog):
    """Showing hidden files in a folder that has none changes the setting and nothing on
    screen: the replay without the committing click ends on the same frame."""
    task = next(
        t
        for t in generate_tasks(catalog, apps=["file_manager"])
        if t.task_id == "macos.file_manager.show_hidden_files.6ddfc273e2"
    )
    row = judge_task(task, 0, env=SimDesktopEnv())
    assert row.success_visible is False
    assert row.committing_step == 3 and row.steps == 5


def test_unsolved_task_is_null_with_a_reason(catalog):
    task = first_task(catalog, "text_editor", "font_size")
    broken = task.model_copy(
        update={
            "checker": {"kind": "state", "path": "text_editor.preferences.font_size", "value": -1}
        }
    )
    row = judge_task(broken, 0, env=SimDesktopEnv())
    assert row.success_visible is None and row.committing_step is None
    assert "did not solve" in row.detail


def test_cli_writes_the_table(tmp_path):
    out = tmp_path / "j.parquet"
    res = run_cli(
        "tasks", "judgeability", "--apps", "text_editor", "--os", "macos", "--out", str(out)
    )
    assert res.returncode == 0, res.stderr
    rows = from_table(pq.read_table(out), TaskJudgeability)
    assert len(rows) == 60 and {r.app for r in rows} == {"text_editor"}
    assert all(r.success_visible is not None for r in rows)
    assert "text_editor: success visible on" in res.stdout
    # near misses: every mode tried is either kept or dropped with its reason
    from cua_bench.envs.sim.near_miss import OUTCOMES

    assert sum(bool(r.near_misses) for r in rows) >= 54  # at most 10% without one
    for r in rows:
        assert not set(r.near_misses) & set(r.near_misses_dropped)
        assert all(why.split(" ")[0] in OUTCOMES[1:] for why in r.near_misses_dropped.values())
    assert any(r.near_misses_dropped for r in rows)
    assert "with no honest near miss" in res.stdout
    again = run_cli("tasks", "judgeability", "--apps", "text_editor", "--out", str(out))
    assert again.returncode == 2 and "--overwrite" in again.stderr


def test_cli_refuses_apps_the_env_cannot_run(tmp_path):
    res = run_cli("tasks", "judgeability", "--apps", "finder", "--out", str(tmp_path / "x.parquet"))
    assert res.returncode == 2
    assert "not supported by sim" in res.stderr
    assert not (tmp_path / "x.parquet").exists()


def _busy(proc, seconds: float = 4.0) -> None:
    """Let the command get past start-up into the oracle runs (the whole set takes minutes)."""
    time.sleep(seconds)
    assert proc.poll() is None, proc.communicate()


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGKILL])
def test_interrupted_run_leaves_the_old_table_and_no_temporary(tmp_path, sig):
    out = tmp_path / "j.parquet"
    out.write_bytes(b"the previous table")
    proc = rp.start("tasks", "judgeability", "--out", str(out), "--overwrite")
    try:
        _busy(proc)
        os.killpg(proc.pid, sig)
        code, _, err = rp.finish(proc)
    finally:
        rp.kill_all(proc.pid)
    assert code == (130 if sig == signal.SIGINT else -signal.SIGKILL), err
    assert out.read_bytes() == b"the previous table"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["j.parquet"]


def test_hostile_inputs_exit_2_naming_the_problem(tmp_path):
    res = run_cli("tasks", "judgeability", "--apps", "notes", "--out", str(tmp_path))
    assert res.returncode == 2 and "is a directory" in res.stderr
    bad = tmp_path / "catalog"
    copy_shipped(bad)
    (bad / "templates" / "notes.yaml").write_text("templates: [\n")
    res = run_cli(
        "tasks", "judgeability", "--catalog", str(bad), "--out", str(tmp_path / "x.parquet")
    )
    assert res.returncode == 2 and "notes.yaml" in res.stderr
    res = run_cli("tasks", "judgeability", "--env", "osworld", "--out", str(tmp_path / "x.parquet"))
    assert res.returncode == 2 and "unknown environment" in res.stderr
    assert not (tmp_path / "x.parquet").exists()
