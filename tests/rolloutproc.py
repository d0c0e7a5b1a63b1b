"""Real `cua-bench rollout` processes for reliability tests: start, watch, signal, wait."""

from __future__ import annotations

import contextlib
import os
import subprocess
import sys
import time
from pathlib import Path

from cua_bench.logs import LogReader

SMALL = ["--width", "640", "--height", "400", "--max-steps", "15"]


def cli_command() -> list[str]:
    script = Path(sys.executable).parent / "cua-bench"
    return [str(script)] if script.exists() else [sys.executable, "-m", "cua_bench.cli"]


def start(*args: str) -> subprocess.Popen[str]:
    """`cua-bench ARGS` in its own session (so a test can signal its process group)."""
    return subprocess.Popen(
        [*cli_command(), *args],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )


def logged(out: Path) -> int:
    try:
        return len(LogReader(out).episode_ids())
    except Exception:  # the directory is being created or a shard renamed: ask again
        return 0


def wait_for_episodes(proc: subprocess.Popen[str], out: Path, n: int, timeout: float = 120) -> None:
    deadline = time.monotonic() + timeout
    while logged(out) < n:
        if proc.poll() is not None:
            raise AssertionError(f"rollout ended early ({proc.returncode}): {proc.stderr.read()}")
        if time.monotonic() > deadline:
            raise AssertionError(f"fewer than {n} episodes after {timeout} s")
        time.sleep(0.1)


def children(pid: int) -> list[int]:
    path = Path(f"/proc/{pid}/task/{pid}/children")
    try:
        return [int(p) for p in path.read_text().split()]
    except OSError:
        return []


def worker_pids(pid: int, expected: int, timeout: float = 60) -> list[int]:
    """The rollout worker processes of the rollout process ``pid``."""
    deadline = time.monotonic() + timeout
    while True:
        pids = []
        for child in children(pid):
            try:
                cmdline = Path(f"/proc/{child}/cmdline").read_bytes()
            except OSError:
                continue
            if b"spawn_main" in cmdline:
                pids.append(child)
        if len(pids) >= expected or time.monotonic() > deadline:
            return pids
        time.sleep(0.1)


def alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return False
    return state != "Z"


def wait_gone(pids: list[int], timeout: float = 20) -> bool:
    deadline = time.monotonic() + timeout
    while any(alive(p) for p in pids):
        if time.monotonic() > deadline:
            return False
        time.sleep(0.05)
    return True


def finish(proc: subprocess.Popen[str], timeout: float = 60) -> tuple[int, str, str]:
    out, err = proc.communicate(timeout=timeout)
    return proc.returncode, out, err


def kill_all(pid: int) -> None:
    """Clean up after a failed test: the process group and any orphaned worker."""
    for p in [pid, *children(pid)]:
        with contextlib.suppress(OSError):
            os.kill(p, 9)


def wait_for(proc: subprocess.Popen[str], path: Path, timeout: float = 120) -> None:
    """Until ``path`` exists, failing the test if ``proc`` exits first or time runs out."""
    deadline = time.monotonic() + timeout
    while not path.exists():
        assert proc.poll() is None, proc.stderr.read() if proc.stderr else proc.returncode
        assert time.monotonic() < deadline, f"{path} did not appear in {timeout:.0f} s"
        time.sleep(0.05)
