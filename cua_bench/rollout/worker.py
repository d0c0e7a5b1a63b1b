"""One rollout worker: one environment, one log writer, episodes one after another.

The same worker runs in the main process (``--workers 1``), in a supervised child
process, or as a Ray actor. Stopping is cooperative: a stop request (Ctrl-C, SIGTERM,
the parent gone) is a flag the episode checks before each step, so a log shard is never
cut by an exception in the middle of a write; the episode in progress is abandoned and
the writer closes its shards cleanly.
"""

from __future__ import annotations

import os
import signal
import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from cua_bench.envs.registry import env_id, make_env
from cua_bench.logs import LogWriter
from cua_bench.policies import make_policy
from cua_bench.rollout.episode import run_episode
from cua_bench.schema import Task
from cua_bench.screenshots import DEFAULT_SCREENSHOT_FORMAT


@dataclass(frozen=True)
class RolloutConfig:
    """Everything a worker needs to build its environment and policy."""

    out: str
    env: str = "sim"
    env_kwargs: dict[str, Any] = field(default_factory=dict)
    policy: str = "oracle"
    epsilon: float = 0.0
    max_steps: int = 15
    run_id: str | None = None
    screenshot_format: str | None = None
    """How frames are encoded (:data:`cua_bench.screenshots.SCREENSHOT_FORMATS`); None:
    the run manifest's on a resume, else the default."""
    judgeability: dict[tuple[str, str], bool | None] = field(default_factory=dict, repr=False)
    """Precomputed success_visible by (task id, look) (``--judgeability``); tasks missing
    from it are computed by the environment. Not in the manifest: it changes no step."""


@dataclass(frozen=True)
class WorkItem:
    task: dict[str, Any]
    episode_id: str
    seed: int


@dataclass
class EpisodeSummary:
    episode_id: str
    outcome: str
    success: bool | None
    steps: int
    error: str | None = None


class StopFlag:
    """A stop request, set from a signal handler or a watchdog thread."""

    def __init__(self) -> None:
        self.reason: str | None = None

    def set(self, reason: str) -> None:
        if self.reason is None:
            self.reason = reason

    def __call__(self) -> bool:
        return self.reason is not None


def describe(err: BaseException) -> str:
    """One line for a user: the file and the OS's reason for an OSError."""
    if isinstance(err, OSError) and err.strerror:
        where = f"{err.filename}: " if err.filename else ""
        return f"{where}{err.strerror}"
    return f"{type(err).__name__}: {err}"


class EpisodeWorker:
    """Runs work items into its own log shards. Its policy is built once (a model
    checkpoint is loaded once per worker, not per episode) and reset per episode."""

    def __init__(self, config: RolloutConfig) -> None:
        self.config = config
        self.env = make_env(config.env, **config.env_kwargs)
        self.writer = LogWriter(config.out)
        self._policy: Any = None

    def policy(self) -> Any:
        if self._policy is None:
            cfg = self.config
            self._policy = make_policy(cfg.policy, epsilon=cfg.epsilon, max_steps=cfg.max_steps)
        return self._policy

    def run(
        self,
        item: WorkItem,
        *,
        should_stop: Callable[[], bool] | None = None,
        heartbeat: Callable[[], None] | None = None,
    ) -> EpisodeSummary:
        cfg = self.config
        policy = self.policy()
        task = Task.model_validate(item.task)
        episode, steps = run_episode(
            self.env,
            policy,
            task,
            seed=item.seed,
            max_steps=cfg.max_steps,
            episode_id=item.episode_id,
            env_id=env_id(cfg.env),
            run_id=cfg.run_id,
            should_stop=should_stop,
            heartbeat=heartbeat,
            judgeability=cfg.judgeability,
            screenshot_format=cfg.screenshot_format or DEFAULT_SCREENSHOT_FORMAT,
        )
        try:
            self.writer.write_episode(episode, steps)
        except OSError as err:
            if err.filename:
                raise
            # pyarrow's writes name no file: name the log directory
            raise OSError(err.errno, err.strerror, cfg.out) from err
        first_line = episode.error.splitlines()[0] if episode.error else None
        return EpisodeSummary(
            episode.episode_id, episode.outcome, episode.success, episode.num_steps, first_line
        )

    def close(self) -> None:
        self.writer.close()


class RayEpisodeWorker(EpisodeWorker):
    """The same worker as a Ray actor (Ray needs a class it can wrap)."""


def stop_on_signals(stop: StopFlag, signals: tuple[int, ...]) -> Callable[[], None]:
    """Turn ``signals`` into stop requests; returns a function that restores the old
    handlers. Does nothing off the main thread (Python delivers signals only there)."""
    if threading.current_thread() is not threading.main_thread():
        return lambda: None
    old = {
        sig: signal.signal(sig, lambda signum, _frame: stop.set(signal.Signals(signum).name))
        for sig in signals
    }

    def restore() -> None:
        for sig, handler in old.items():
            signal.signal(sig, handler)

    return restore


def watch_parent(parent_pid: int, stop: StopFlag, period: float = 0.25) -> None:
    """Stop when the parent process is gone (a child is re-parented when it dies)."""

    def loop() -> None:
        event = threading.Event()
        while not stop():
            if os.getppid() != parent_pid:
                stop.set("the parent process is gone")
                return
            event.wait(period)

    threading.Thread(target=loop, name="parent-watchdog", daemon=True).start()
