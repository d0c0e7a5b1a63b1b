"""Ctrl-C and kill -9 of the real commands that write directories or append to logs:
calibrate-judge, import-logs and label import. A signal at any moment leaves the old
output or the new one (never half of either, never none with --overwrite), a killed
run's temporary is removed by the next run, and a rerun completes."""

from __future__ import annotations

import csv
import json
import os
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pytest

from cua_bench.io import atomic_directory, remove_stale_temporaries
from cua_bench.logs import LogReader

import rolloutproc as rp
from calibfixtures import judge_logs, write_calibration_logs

FIXTURE = Path(__file__).parent / "fixtures" / "session_log"


def temporaries(parent: Path, name: str) -> list[Path]:
    return [
        p for p in parent.iterdir() if p.name.startswith(f".{name}.") and p.name.endswith(".tmp")
    ]


def signal_when_writing(proc: subprocess.Popen[str], parent: Path, name: str, sig: int) -> None:
    """Send ``sig`` once the command's temporary for ``name`` exists (it is writing)."""
    deadline = time.monotonic() + 90
    while not temporaries(parent, name):
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() < deadline, "the command never started writing"
        time.sleep(0.005)
    os.killpg(proc.pid, sig)


def interrupted(proc: subprocess.Popen[str], sig: int) -> str:
    code, _out, err = rp.finish(proc)
    if sig == signal.SIGINT:
        assert code == 130, err
        assert err.strip().splitlines()[-1] == "error: interrupted"
    else:
        assert code == -signal.SIGKILL, err
    return err


# ---------------------------------------------------------------- the mechanism


def test_ctrl_c_while_the_command_starts_is_one_line_and_exit_130():
    proc = rp.start("tasks", "list")
    try:
        time.sleep(0.3)  # importing pyarrow, datasets and pandas (about a second)
        os.killpg(proc.pid, signal.SIGINT)
        code, _out, err = rp.finish(proc)
    finally:
        rp.kill_all(proc.pid)
    assert code == 130 and "Traceback" not in err, err
    assert err.strip().splitlines() == ["error: interrupted"]


def test_a_dead_runs_temporary_is_removed_and_a_live_ones_is_kept(tmp_path):
    out = tmp_path / "report"
    dead = tmp_path / ".report.999999999.ab12.tmp"  # above any pid_max: no such process
    live = tmp_path / f".report.{os.getpid()}.cd34.tmp"
    other = tmp_path / ".reports.999999999.ef56.tmp"  # another output's
    for d in (dead, live, other):
        d.mkdir()
    assert remove_stale_temporaries(out) == [dead]
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted([live.name, other.name])


def test_overwrite_swaps_in_one_step_and_a_failure_keeps_the_old_output(tmp_path):
    out = tmp_path / "o"
    with atomic_directory(out) as tmp:
        (tmp / "a").write_text("old")
    with pytest.raises(RuntimeError), atomic_directory(out, overwrite=True) as tmp:
        (tmp / "a").write_text("half")
        raise RuntimeError("disk full")
    assert (out / "a").read_text() == "old"
    with atomic_directory(out, overwrite=True) as tmp:
        (tmp / "a").write_text("new")
    assert (out / "a").read_text() == "new"
    assert [p.name for p in tmp_path.iterdir()] == ["o"]


# ---------------------------------------------------------------- calibrate-judge


@pytest.fixture(scope="module")
def judged(tmp_path_factory):
    logs = tmp_path_factory.mktemp("interrupt-calib") / "logs"
    write_calibration_logs(logs, tasks_per_app=60, episodes_per_task=2)
    judge_logs(logs, ["e_plus=0.1", "e_minus=0.2"])
    return logs


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGKILL])
def test_calibrate_judge_interrupted_while_writing_keeps_the_old_report(judged, tmp_path, sig):
    out = tmp_path / "report"
    cmd = ["calibrate-judge", "--logs", str(judged), "--by", "os,app", "--out", str(out)]
    assert rp.finish(rp.start(*cmd))[0] == 0
    before = {p.name: p.read_bytes() for p in out.iterdir()}
    proc = rp.start(*cmd, "--overwrite", "--seed", "7")
    try:
        signal_when_writing(proc, tmp_path, "report", sig)
        interrupted(proc, sig)
    finally:
        rp.kill_all(proc.pid)
    after = {p.name: p.read_bytes() for p in out.iterdir()}
    assert after == before  # the old report, whole (never a mix, never none)
    if sig == signal.SIGINT:
        assert temporaries(tmp_path, "report") == []
    rerun = rp.finish(rp.start(*cmd, "--overwrite", "--seed", "7"))
    assert rerun[0] == 0, rerun[2]
    assert temporaries(tmp_path, "report") == []  # the killed run's is gone too
    doc = json.loads((out / "calibration.json").read_text())
    assert doc["strata"] and (out / "report.md").is_file()


# ---------------------------------------------------------------- import-logs


@pytest.fixture(scope="module")
def many_sessions(tmp_path_factory) -> Path:
    """120 session folders (copies of the two fixture runs): a few seconds to import."""
    root = tmp_path_factory.mktemp("sessions") / "runs"
    root.mkdir()
    for i in range(60):
        for run in sorted(FIXTURE.iterdir()):
            copy = Path(shutil.copytree(run, root / f"{run.name}-{i:03d}"))
            log = copy / "session_log.json"  # the agent's paths name its own folder
            log.write_text(log.read_text().replace(run.name, copy.name))
    return root


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGKILL])
def test_import_logs_interrupted_leaves_no_log_and_a_rerun_imports_all(
    many_sessions, tmp_path, sig
):
    out = tmp_path / "imported"
    cmd = ["import-logs", "--format", "session-log", str(many_sessions), "--out", str(out)]
    cmd += ["--os", "macos"]
    proc = rp.start(*cmd)
    try:
        signal_when_writing(proc, tmp_path, "imported", sig)
        interrupted(proc, sig)
    finally:
        rp.kill_all(proc.pid)
    assert not out.exists()
    rerun = rp.finish(rp.start(*cmd), timeout=180)
    assert rerun[0] == 0, rerun[2]
    assert len(LogReader(out).episode_ids()) == 120
    assert [p.name for p in tmp_path.iterdir()] == ["imported"]


# ---------------------------------------------------------------- label import


@pytest.fixture(scope="module")
def labelled(tmp_path_factory):
    root = tmp_path_factory.mktemp("interrupt-labels")
    logs = root / "logs"
    write_calibration_logs(logs, tasks_per_app=20, episodes_per_task=1)
    ids = sorted(LogReader(logs).episode_ids())
    rows = root / "labels.csv"
    with rows.open("w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["episode_id", "done", "labeller", "basis", "note"])
        for k in range(400):  # 400 labellers x 120 episodes: seconds to check and write
            for i, eid in enumerate(ids):
                w.writerow([eid, (i + k) % 2, f"labeller{k}", "final_only", ""])
    return logs, rows, len(ids) * 400


# About 1.5 s of start-up, then about 1 s of checking and writing 48,000 labels here.
@pytest.mark.parametrize(
    ("sig", "delay"),
    [(signal.SIGINT, 2.0), (signal.SIGKILL, 2.0), (signal.SIGKILL, 2.4), (signal.SIGINT, 2.4)],
)
def test_label_import_interrupted_at_any_moment_imports_all_or_nothing(
    labelled, tmp_path, sig, delay
):
    src, rows, n = labelled
    logs = tmp_path / "logs"
    shutil.copytree(src, logs)
    proc = rp.start("label", "import", "--logs", str(logs), "--csv", str(rows))
    try:
        time.sleep(delay)
        os.killpg(proc.pid, sig)
        code, _, err = rp.finish(proc)
    finally:
        rp.kill_all(proc.pid)
    assert code in (0, 130, -signal.SIGKILL), err
    got = len(LogReader(logs).labels())
    assert got in (0, n), f"a signal after {delay} s left {got} of {n} labels"
    rerun = rp.finish(rp.start("label", "import", "--logs", str(logs), "--csv", str(rows)))
    assert rerun[0] == 0, rerun[2]
    latest = {(lab.episode_id, lab.labeller): lab.done for lab in LogReader(logs).labels()}
    assert len(latest) == n
