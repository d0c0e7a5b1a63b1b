"""Environment workers for the trainer: they step environments and send back what the
policy sees. The policy lives only in the learner, so no weights ever go to a worker
and every episode is on-policy.

A *slot* is one environment running one episode at a time. The learner talks to all
slots at once: :meth:`run` takes one command per slot (reset to a task, or take an
action) and returns one :class:`Reply` per slot. :class:`LocalPool` keeps its slots in
this process; :class:`ProcessPool` spreads them over worker processes, sends every
worker its commands before it waits for any (so workers step in parallel) and
supervises them: a worker that dies (``kill -9`` included) or stops answering stops
the run with :class:`~cua_bench.rollout.WorkerFailed`, naming it. Workers ignore
Ctrl-C (the learner stops them) and exit by themselves when the learner is gone.

An exception from an environment ends that slot's episode as ``error`` with its
message: the trainer drops such episodes from the batch and counts them.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import multiprocessing.connection
import signal
import time
import traceback
from collections import deque
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from cua_bench.envs.registry import make_env
from cua_bench.policies.pixel import downscale
from cua_bench.rollout.judgeability import success_visible_of
from cua_bench.rollout.supervisor import WorkerFailed, exit_text
from cua_bench.schema import Action, Task, utc_now
from cua_bench.screenshots import png_bytes


@dataclass(frozen=True)
class SlotSpec:
    """What every slot needs to build its environment and shape its replies."""

    env: str
    env_kwargs: dict[str, Any]
    screen: tuple[int, int]
    """(width, height) of the downscaled screen the policy sees."""
    keep_frames: int = 0
    """PNGs of the last K step observations to return with an episode's ending (for
    step screenshots in the logs, or a judge that sees several frames); -1: all."""
    judgeability: dict[tuple[str, str], bool | None] = field(default_factory=dict, repr=False)


@dataclass
class Ending:
    """How an episode ended, with everything the logs and the judge need."""

    outcome: str
    """finished, truncated or error."""
    steps: int
    final_png: bytes | None = None
    step_pngs: list[bytes | None] = field(default_factory=list)
    """PNGs of the step observations kept (``SlotSpec.keep_frames``), None for the others."""
    success: bool | None = None
    success_detail: str | None = None
    checks_passed: int | None = None
    checks_total: int | None = None
    success_visible: bool | None = None
    env_config: dict[str, Any] = field(default_factory=dict)
    error: str | None = None
    started_at: str | None = None
    ended_at: str | None = None


@dataclass
class Reply:
    """A slot's answer: its next screen (None when the episode ended) and, when this
    command ended the episode, its :class:`Ending`."""

    screen: np.ndarray | None
    ending: Ending | None = None


def _error_text(err: BaseException) -> str:
    return f"{type(err).__name__}: {err}\n{traceback.format_exc(limit=4)}"


class EnvSlot:
    """One environment and the episode it is running (see the module docstring)."""

    def __init__(self, spec: SlotSpec) -> None:
        self.spec = spec
        self.env = make_env(spec.env, **spec.env_kwargs)
        self.task: Task | None = None
        self.steps = 0
        self.max_steps = 0
        self.frames: deque[bytes] = deque()
        self.started: str | None = None
        self.obs: dict[str, Any] | None = None

    def reset(self, task_row: dict[str, Any], seed: int, max_steps: int) -> Reply:
        self.started, self.steps, self.max_steps = utc_now(), 0, max_steps
        self.frames = deque()
        try:
            self.task = Task.model_validate(task_row)
            self.obs, _info = self.env.reset(seed=seed, options={"task": self.task})
        except Exception as err:  # the environment failed: never scored
            return Reply(None, self._failed(err))
        return Reply(self._screen())

    def step(self, action: Action) -> Reply:
        assert self.obs is not None, "step before reset"
        keep = self.spec.keep_frames
        try:
            shot = png_bytes(self.obs["screenshot"]) if keep else None
            self.obs, _r, terminated, truncated, info = self.env.step(action)
        except Exception as err:
            return Reply(None, self._failed(err))
        self.steps += 1
        if shot is not None:
            self.frames.append(shot)
            if keep > 0 and len(self.frames) > keep:
                self.frames.popleft()
        if terminated or truncated or self.steps >= self.max_steps:
            return Reply(None, self._ended("finished" if terminated else "truncated", info))
        return Reply(self._screen())

    def _screen(self) -> np.ndarray:
        assert self.obs is not None
        width, height = self.spec.screen
        return downscale(self.obs["screenshot"], width, height)

    def _pngs(self) -> list[bytes | None]:
        missing = self.steps - len(self.frames)
        return [None] * missing + list(self.frames)

    def _ended(self, outcome: str, info: dict[str, Any]) -> Ending:
        assert self.obs is not None and self.task is not None
        config = dict(getattr(self.env, "config", {}))
        visible = success_visible_of(
            self.env, self.task, config.get("look"), self.spec.judgeability
        )
        return Ending(
            outcome=outcome,
            steps=self.steps,
            final_png=png_bytes(self.obs["screenshot"]),
            step_pngs=self._pngs(),
            success=info.get("success"),
            success_detail=info.get("success_detail"),
            checks_passed=info.get("checks_passed"),
            checks_total=info.get("checks_total"),
            success_visible=visible,
            env_config=config,
            started_at=self.started,
            ended_at=utc_now(),
        )

    def _failed(self, err: BaseException) -> Ending:
        config = dict(getattr(self.env, "config", {}))
        return Ending(
            outcome="error",
            steps=self.steps,
            step_pngs=self._pngs(),
            env_config=config,
            error=_error_text(err),
            started_at=self.started,
            ended_at=utc_now(),
        )

    def handle(self, command: tuple[Any, ...]) -> Reply:
        op, *args = command
        if op == "reset":
            return self.reset(*args)
        if op == "step":
            return self.step(*args)
        raise ValueError(f"unknown slot command {op!r}")


def by_owner(
    owner: list[int], commands: dict[int, tuple[Any, ...]]
) -> dict[int, dict[int, tuple[Any, ...]]]:
    """The commands of each worker, from one command per slot (slot i on ``owner[i]``)."""
    parts: dict[int, dict[int, tuple[Any, ...]]] = {}
    for i, cmd in commands.items():
        parts.setdefault(owner[i], {})[i] = cmd
    return parts


class LocalPool:
    """Every slot in this process (``--workers 0``)."""

    def __init__(self, spec: SlotSpec, slots: int) -> None:
        self.slots = [EnvSlot(spec) for _ in range(slots)]

    def __len__(self) -> int:
        return len(self.slots)

    def run(self, commands: dict[int, tuple[Any, ...]]) -> dict[int, Reply]:
        return {i: self.slots[i].handle(cmd) for i, cmd in commands.items()}

    def close(self) -> None:
        pass


def _worker_main(spec: SlotSpec, slots: list[int], conn: Any) -> None:
    # The learner stops its workers; a Ctrl-C to the process group is its business.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        envs = {i: EnvSlot(spec) for i in slots}
        conn.send(("ready", None))
        while True:
            commands = conn.recv()  # EOFError when the learner is gone: exit
            if commands is None:
                return
            conn.send(("ok", {i: envs[i].handle(cmd) for i, cmd in commands.items()}))
    except (EOFError, BrokenPipeError, ConnectionResetError, KeyboardInterrupt):
        return
    except BaseException as err:
        with contextlib.suppress(OSError):
            conn.send(("fatal", f"{type(err).__name__}: {err}"))


class ProcessPool:
    """Slots spread over ``workers`` supervised processes (slot i on worker i mod W)."""

    def __init__(self, spec: SlotSpec, slots: int, workers: int, *, timeout: float = 600.0):
        ctx = mp.get_context("spawn")  # no fork: torch and pyarrow threads do not survive it
        self.n, self.timeout = slots, timeout
        self.owner = [i % workers for i in range(slots)]
        self.procs: list[Any] = []
        self.conns: list[Any] = []
        for w in range(workers):
            mine = [i for i in range(slots) if self.owner[i] == w]
            parent_end, child_end = ctx.Pipe()
            proc = ctx.Process(
                target=_worker_main,
                args=(spec, mine, child_end),
                name=f"cua-bench-env-{w}",
                daemon=True,
            )
            proc.start()
            child_end.close()
            self.procs.append(proc)
            self.conns.append(parent_end)
        for w in range(workers):
            self._receive(w, "starting")

    def __len__(self) -> int:
        return self.n

    def _fail(self, w: int, what: str) -> WorkerFailed:
        self.close()
        return WorkerFailed(f"environment worker {w} (pid {self.procs[w].pid}) {what}")

    def _receive(self, w: int, doing: str) -> Any:
        conn, proc = self.conns[w], self.procs[w]
        deadline = time.monotonic() + self.timeout
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                proc.kill()
                raise self._fail(w, f"stopped answering ({self.timeout:.0f} s {doing})")
            ready = multiprocessing.connection.wait([conn, proc.sentinel], timeout=min(left, 1.0))
            if conn in ready:
                try:
                    kind, payload = conn.recv()
                except (EOFError, OSError):
                    kind, payload = "gone", None
                if kind == "fatal":
                    raise self._fail(w, f"failed {doing}: {payload}")
                if kind != "gone":
                    return payload
            if proc.sentinel in ready or not proc.is_alive():
                proc.join(1)
                raise self._fail(w, f"{exit_text(proc.exitcode)} {doing}")

    def run(self, commands: dict[int, tuple[Any, ...]]) -> dict[int, Reply]:
        parts = by_owner(self.owner, commands)
        for w, part in parts.items():
            try:
                self.conns[w].send(part)
            except (BrokenPipeError, OSError):
                raise self._fail(w, f"{exit_text(self.procs[w].exitcode)} (pipe closed)") from None
        out: dict[int, Reply] = {}
        for w, part in parts.items():
            out.update(self._receive(w, f"stepping slots {sorted(part)}"))
        return out

    def close(self) -> None:
        for conn in self.conns:
            with contextlib.suppress(OSError):
                conn.send(None)
        for proc in self.procs:
            proc.join(2)
            if proc.is_alive():
                proc.kill()
                proc.join(2)
        for conn in self.conns:
            conn.close()
        self.conns = [_Closed() for _ in self.conns]


class _Closed:
    """A closed pipe end (close() is idempotent)."""

    def send(self, _obj: Any) -> None:
        raise OSError("closed")

    def close(self) -> None:
        pass
