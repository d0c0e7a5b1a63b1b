"""What users do to a long rollout, done with real processes and signals: Ctrl-C (once
and twice), kill -9 of a worker and of the parent, a hung worker, a full disk. Each time
the run stops promptly with one line and a known exit code, no process is left behind,
and --resume completes the log with every episode once and all its steps."""

from __future__ import annotations

import os
import signal
import subprocess
import time
from pathlib import Path

import pytest

from cua_bench.logs import LogReader
from cua_bench.logs.lock import RunLock
from cua_bench.splits import build_splits

import rolloutproc as rp

N = 8  # episodes per run: small, but enough that every signal lands mid-run


@pytest.fixture(scope="module")
def task_dir(tmp_path_factory, catalog):
    out = tmp_path_factory.mktemp("tasks") / "tasks"
    build_splits(out, catalog, apps=["text_editor", "calculator"])
    return out


def rollout_args(task_dir: Path, out: Path, *extra: str) -> list[str]:
    return [
        "rollout",
        "--tasks",
        str(task_dir),
        "--split",
        "calibration",
        "--apps",
        "text_editor",
        "--os",
        "linux",
        "--limit",
        str(N),
        *rp.SMALL,
        "--out",
        str(out),
        *extra,
    ]


def one_error_line(stderr: str) -> str:
    assert "Traceback" not in stderr, stderr
    lines = [ln for ln in stderr.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1, stderr
    return lines[0]


def assert_complete(out: Path) -> None:
    """Every planned episode once, with all its steps, and nothing duplicated."""
    reader = LogReader(out)
    episodes = reader.episodes_table(["episode_id", "num_steps", "outcome"])
    assert episodes.num_rows == N
    assert set(episodes.column("outcome").to_pylist()) <= {"finished", "truncated"}
    steps = reader.steps_table(["episode_id", "index"])
    keys = list(zip(*(steps.column(c).to_pylist() for c in ("episode_id", "index")), strict=True))
    assert len(keys) == len(set(keys)) == sum(episodes.column("num_steps").to_pylist())
    assert not list(out.glob("*/*.partial"))


def resume(task_dir: Path, out: Path) -> None:
    proc = rp.start(*rollout_args(task_dir, out, "--resume"))
    code, stdout, stderr = rp.finish(proc, timeout=240)
    assert code == 0, stderr
    assert f"{N} episode(s) logged" in stdout
    assert_complete(out)


@pytest.mark.parametrize("workers", [1, 2])
def test_ctrl_c_stops_every_worker_promptly_and_resume_completes(tmp_path, task_dir, workers):
    out = tmp_path / "logs"
    proc = rp.start(*rollout_args(task_dir, out, "--workers", str(workers)))
    try:
        workers = rp.worker_pids(proc.pid, workers) if workers > 1 else []
        rp.wait_for_episodes(proc, out, 2)
        t0 = time.monotonic()
        os.killpg(proc.pid, signal.SIGINT)  # what a terminal's Ctrl-C does
        code, _, stderr = rp.finish(proc)
        assert code == 130 and time.monotonic() - t0 < 15
        assert "interrupted" in one_error_line(stderr)
        assert rp.wait_gone(workers, timeout=5)
        assert not list(out.glob("*/*.partial"))  # every worker closed its shards
    finally:
        rp.kill_all(proc.pid)
    resume(task_dir, out)


def test_a_second_ctrl_c_stops_at_once_without_a_traceback(tmp_path, task_dir):
    out = tmp_path / "logs"
    proc = rp.start(*rollout_args(task_dir, out, "--workers", "2"))
    try:
        workers = rp.worker_pids(proc.pid, 2)
        rp.wait_for_episodes(proc, out, 1)
        os.kill(proc.pid, signal.SIGINT)
        time.sleep(0.05)
        os.kill(proc.pid, signal.SIGINT)
        code, _, stderr = rp.finish(proc)
        assert code == 130 and "interrupted" in one_error_line(stderr)
        assert rp.wait_gone(workers, timeout=15)
    finally:
        rp.kill_all(proc.pid)
    resume(task_dir, out)


@pytest.mark.parametrize("signum", [signal.SIGKILL, signal.SIGSTOP])
def test_a_dead_or_hung_worker_stops_the_run_naming_it(tmp_path, task_dir, signum):
    """The landed parent waited forever for a killed worker's end marker."""
    out = tmp_path / "logs"
    proc = rp.start(*rollout_args(task_dir, out, "--workers", "2", "--worker-timeout", "2"))
    try:
        workers = rp.worker_pids(proc.pid, 2)
        rp.wait_for_episodes(proc, out, 1)
        os.kill(workers[0], signum)
        code, _, stderr = rp.finish(proc, timeout=60)
        line = one_error_line(stderr)
        assert code == 2 and f"(pid {workers[0]})" in line and "resume with --resume" in line
        assert ("killed by SIGKILL" if signum == signal.SIGKILL else "stopped answering") in line
        assert "episode" in line
        assert rp.wait_gone(workers)
    finally:
        rp.kill_all(proc.pid)
    resume(task_dir, out)


def test_kill_9_of_the_parent_stops_its_workers_and_resume_completes(tmp_path, task_dir):
    out = tmp_path / "logs"
    proc = rp.start(*rollout_args(task_dir, out, "--workers", "2"))
    try:
        workers = rp.worker_pids(proc.pid, 2)
        rp.wait_for_episodes(proc, out, 2)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
        assert rp.wait_gone(workers, timeout=10)  # orphans notice and stop by themselves
    finally:
        rp.kill_all(proc.pid)
    resume(task_dir, out)


def test_two_runs_on_one_log_never_race(tmp_path, task_dir):
    """The landed --resume had no lock: two at once both ran the missing episodes."""
    out = tmp_path / "logs"
    out.mkdir()
    with RunLock(out):  # another run holds the log
        proc = rp.start(*rollout_args(task_dir, out, "--resume"))
        code, _, stderr = rp.finish(proc)
    line = one_error_line(stderr)
    assert code == 2 and f"being written by another run (pid {os.getpid()})" in line
    assert sorted(p.name for p in out.iterdir()) == [".lock"]  # nothing written
    resume(task_dir, out)  # the lock went with its holder


@pytest.fixture
def small_disk(tmp_path):
    """A 128 KiB tmpfs (root only; a log of the N episodes takes about 270 KiB); the
    test grows it afterwards to resume."""
    mount = tmp_path / "disk"
    mount.mkdir()
    res = subprocess.run(
        ["mount", "-t", "tmpfs", "-o", "size=128k", "tmpfs", str(mount)], capture_output=True
    )
    if res.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {res.stderr.decode().strip()}")
    yield mount
    subprocess.run(["umount", "-l", str(mount)], check=False)


def test_a_full_disk_stops_the_run_with_one_line_and_resume_completes(task_dir, small_disk):
    """The landed run hung when both workers hit ENOSPC."""
    out = small_disk / "logs"
    proc = rp.start(*rollout_args(task_dir, out, "--workers", "2"))
    try:
        workers = rp.worker_pids(proc.pid, 2)
        code, _, stderr = rp.finish(proc, timeout=120)
        line = one_error_line(stderr)
        assert code == 2 and "No space left on device" in line and "free some space" in line
        assert rp.wait_gone(workers)
    finally:
        rp.kill_all(proc.pid)
    subprocess.run(["mount", "-o", "remount,size=64m", str(small_disk)], check=True)
    resume(task_dir, out)


def test_a_read_only_disk_is_one_line(task_dir, small_disk):
    subprocess.run(["mount", "-o", "remount,ro", str(small_disk)], check=True)
    proc = rp.start(*rollout_args(task_dir, small_disk / "logs"))
    code, _, stderr = rp.finish(proc)
    assert code == 2 and "Read-only file system" in one_error_line(stderr)
