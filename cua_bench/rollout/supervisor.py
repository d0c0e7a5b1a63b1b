"""Worker processes under supervision.

The parent hands out one work item at a time over a pipe per worker and waits on the
pipes and on the processes' exit sentinels together, so it notices at once when a
worker dies (any exit code, ``kill -9`` included) or reports a fatal error (a full
disk), and a per-step heartbeat in shared memory tells it when a live worker stopped
answering. Any of these stops the whole run: the other workers are asked to stop, the
episode each had in progress is abandoned, every shard is closed, and the parent raises
:class:`WorkerFailed` naming the worker and its last episode. ``--resume`` completes
the run. Workers ignore nothing: Ctrl-C reaches the whole process group, every worker
abandons its episode and closes its shards, and the parent raises
:class:`RolloutInterrupted`. A worker whose parent is gone stops by itself.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import multiprocessing.connection
import os
import signal
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import asdict
from typing import Any

from cua_bench.errors import CuaBenchError
from cua_bench.rollout.episode import EpisodeInterrupted
from cua_bench.rollout.worker import (
    EpisodeSummary,
    EpisodeWorker,
    RolloutConfig,
    StopFlag,
    WorkItem,
    describe,
    stop_on_signals,
    watch_parent,
)

HEARTBEAT_TIMEOUT_S = 600.0
"""Default: a busy worker that has not started a step for this long is hung."""
GRACE_S = 10.0
"""How long stopping workers get to close their shards before they are killed."""


class WorkerFailed(CuaBenchError):
    """A worker died, reported a fatal error or stopped answering: the run stopped."""


class RolloutInterrupted(CuaBenchError):
    """The user interrupted the run (Ctrl-C or SIGTERM); what was written is kept."""

    exit_code = 130


def _child_main(config: RolloutConfig, conn: Any, index: int, beats: Any, parent_pid: int) -> None:
    stop = StopFlag()
    stop_on_signals(stop, (signal.SIGINT, signal.SIGTERM))
    watch_parent(parent_pid, stop)

    def beat() -> None:
        beats[index] = time.time()

    worker: EpisodeWorker | None = None
    try:
        worker = EpisodeWorker(config)
        conn.send(("ready", None))
        while not stop():
            if not conn.poll(0.2):
                continue
            item = conn.recv()
            if item is None:
                break
            beat()
            conn.send(("started", item.episode_id))
            try:
                summary = worker.run(item, should_stop=stop, heartbeat=beat)
            except EpisodeInterrupted:
                break
            conn.send(("done", asdict(summary)))
        worker.close()
        if stop():
            conn.send(("stopped", stop.reason))
    except (EOFError, BrokenPipeError, ConnectionResetError):
        _close_quietly(worker)  # the parent is gone: nobody to tell
    except BaseException as err:
        _close_quietly(worker)
        with contextlib.suppress(OSError):
            conn.send(("fatal", describe(err)))
        os._exit(3)


def _close_quietly(worker: EpisodeWorker | None) -> None:
    if worker is None:
        return
    with contextlib.suppress(Exception):  # a full disk again: the shards stay partial
        worker.close()


def exit_text(code: int | None) -> str:
    """How a process ended, for a message: 'was killed by SIGKILL', 'exited with code 3'."""
    if code is None:
        return "is still running"
    if code < 0:
        try:
            return f"was killed by {signal.Signals(-code).name}"
        except ValueError:
            return f"was killed by signal {-code}"
    return f"exited with code {code}"


class _Pool:
    """The parent's view of its workers."""

    def __init__(self, config: RolloutConfig, workers: int) -> None:
        ctx = mp.get_context("spawn")  # no fork: pyarrow and PIL threads do not survive it
        self.beats = ctx.Array("d", workers, lock=False)
        self.procs: list[Any] = []
        self.conns: list[Any] = []
        self.current: list[str | None] = [None] * workers
        self.last: list[str | None] = [None] * workers
        self.finished = [False] * workers
        for i in range(workers):
            parent_end, child_end = ctx.Pipe()
            proc = ctx.Process(
                target=_child_main,
                args=(config, child_end, i, self.beats, os.getpid()),
                name=f"cua-bench-rollout-{i}",
                daemon=True,
            )
            proc.start()
            child_end.close()
            self.procs.append(proc)
            self.conns.append(parent_end)

    def describe(self, i: int, what: str, detail: str | None = None) -> str:
        """'worker I (pid P) WHAT during episode E[: DETAIL]' (or after its last episode,
        or before its first)."""
        if self.current[i]:
            where = f"during episode {self.current[i]}"
        elif self.last[i]:
            where = f"after episode {self.last[i]}"
        else:
            where = "before its first episode"
        text = f"worker {i} (pid {self.procs[i].pid}) {what} {where}"
        return f"{text}: {detail}" if detail else text

    def stop(self, grace: float = GRACE_S) -> None:
        """Ask every live worker to stop; kill those still alive after ``grace``.
        A second Ctrl-C meanwhile skips the wait."""
        hurry = StopFlag()
        restore = stop_on_signals(hurry, (signal.SIGINT,))
        try:
            for p in self.procs:
                if p.is_alive():
                    p.terminate()  # SIGTERM: the worker's stop flag
            deadline = time.monotonic() + grace
            while any(p.is_alive() for p in self.procs) and not hurry():
                if time.monotonic() > deadline:
                    break
                time.sleep(0.05)
            for p in self.procs:
                if p.is_alive():
                    p.kill()
            for p in self.procs:
                p.join(5)
            for c in self.conns:
                c.close()
        finally:
            restore()


def run_processes(
    config: RolloutConfig,
    items: list[WorkItem],
    workers: int,
    on_done: Callable[[EpisodeSummary], None],
    *,
    heartbeat_timeout: float = HEARTBEAT_TIMEOUT_S,
) -> None:
    """Run ``items`` on ``workers`` supervised processes (see the module docstring)."""
    queue = deque(items)
    pool = _Pool(config, workers)
    restore = sigterm_interrupts()
    try:
        _supervise(pool, queue, on_done, heartbeat_timeout)
    except KeyboardInterrupt:
        pool.stop()
        raise RolloutInterrupted("interrupted") from None
    except BaseException:
        pool.stop()
        raise
    finally:
        restore()
    pool.stop()


def sigterm_interrupts() -> Callable[[], None]:
    """SIGTERM to the parent stops the run like Ctrl-C (the parent only waits)."""
    if threading.current_thread() is not threading.main_thread():
        return lambda: None

    def handler(_signum: int, _frame: Any) -> None:
        raise KeyboardInterrupt

    old = signal.signal(signal.SIGTERM, handler)
    return lambda: signal.signal(signal.SIGTERM, old)


def _supervise(
    pool: _Pool,
    queue: deque[WorkItem],
    on_done: Callable[[EpisodeSummary], None],
    heartbeat_timeout: float,
) -> None:
    n = len(pool.procs)
    exited = [False] * n

    def hand_out(i: int) -> None:
        item = queue.popleft() if queue else None
        pool.beats[i] = time.time()  # its clock starts now: it must start or exit in time
        pool.conns[i].send(item)
        if item is None:
            pool.finished[i] = True
        else:
            pool.current[i] = item.episode_id

    def drain(i: int) -> None:
        conn = pool.conns[i]
        while conn.poll():
            try:
                kind, payload = conn.recv()
            except (EOFError, OSError):
                return  # the worker closed its end (it exited or died)
            if kind == "started":
                pool.current[i] = pool.last[i] = payload
            elif kind in ("ready", "done"):
                if kind == "done":
                    pool.current[i] = None
                    on_done(EpisodeSummary(**payload))
                hand_out(i)
            elif kind == "stopped":
                raise RolloutInterrupted(f"interrupted ({pool.describe(i, f'got {payload}')})")
            elif kind == "fatal":
                raise WorkerFailed(pool.describe(i, "failed", payload))

    while not all(exited):
        live = [i for i in range(n) if not exited[i]]
        waitables = [pool.conns[i] for i in live] + [pool.procs[i].sentinel for i in live]
        ready = set(multiprocessing.connection.wait(waitables, timeout=0.5))
        for i in live:
            drain(i)
        for i in live:
            proc = pool.procs[i]
            if proc.sentinel not in ready:
                continue
            drain(i)  # what it said before it exited
            proc.join(5)
            exited[i] = True
            if not (proc.exitcode == 0 and pool.finished[i] and pool.current[i] is None):
                raise WorkerFailed(pool.describe(i, exit_text(proc.exitcode)))
        now = time.time()
        for i in live:
            # busy (an item handed out) or told to finish: either way it must show progress
            busy = pool.current[i] is not None or pool.finished[i]
            if not exited[i] and busy and now - pool.beats[i] > heartbeat_timeout:
                pool.procs[i].kill()
                silent = now - pool.beats[i]
                raise WorkerFailed(
                    pool.describe(i, f"stopped answering (no step for {silent:.0f} s)")
                )
