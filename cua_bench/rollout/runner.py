"""Run many episodes into one log directory: in-process, on worker processes, or on Ray.

A run is fixed by its manifest (:mod:`cua_bench.rollout.manifest`): episode ids are
``<run_id>/<task_id>#<k>`` and seeds derive from (run seed, task, k), so a resumed run
skips exactly the episodes already logged and re-runs the rest with the same seeds.
One run writes a log directory at a time (its run lock); before a resume, recovery
finishes the shards of dead writers and sets damaged ones aside. Every worker writes
its own log shards; readers see them all. A log written at an older schema version
resumes into shards of the current one (readers upgrade each shard); a newer one is
refused.
"""

from __future__ import annotations

import contextlib
import signal
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np
import pyarrow.compute as pc

from cua_bench import __version__
from cua_bench.envs.registry import env_id, make_env
from cua_bench.errors import CuaBenchError
from cua_bench.logs import LOG_FORMAT_VERSION, TABLES, LogReader, shard_paths
from cua_bench.logs.lock import LOCK_NAME, RunLock
from cua_bench.logs.recovery import recover
from cua_bench.policies import make_policy
from cua_bench.rollout.episode import EpisodeInterrupted
from cua_bench.rollout.manifest import MANIFEST_NAME, RunManifest, read_manifest, write_manifest
from cua_bench.rollout.ray_pool import ray_session, run_ray
from cua_bench.rollout.supervisor import (
    HEARTBEAT_TIMEOUT_S,
    RolloutInterrupted,
    WorkerFailed,
    run_processes,
)
from cua_bench.rollout.worker import (
    EpisodeSummary,
    EpisodeWorker,
    RolloutConfig,
    StopFlag,
    WorkItem,
    describe,
    stop_on_signals,
)
from cua_bench.schema import SCHEMA_VERSION, Task
from cua_bench.screenshots import DEFAULT_SCREENSHOT_FORMAT
from cua_bench.tasks.generate import stable_seed


@dataclass
class RunTotals:
    """The whole run as its log holds it (earlier sessions included)."""

    episodes: int = 0
    successes: int = 0
    errors: int = 0
    error_examples: list[tuple[str, str]] = field(default_factory=list)
    """(episode id, first line of its error) for the first few error episodes."""


@dataclass
class RolloutSummary:
    planned: int
    skipped: int
    episodes: list[EpisodeSummary]
    seconds: float
    run_id: str = ""
    totals: RunTotals = field(default_factory=RunTotals)
    notices: list[str] = field(default_factory=list)
    """Things a user should know (recovered shards, an adopted legacy log, ...)."""

    @property
    def successes(self) -> int:
        return sum(e.success is True for e in self.episodes)

    @property
    def errors(self) -> int:
        return sum(e.outcome == "error" for e in self.episodes)


def make_manifest(config: RolloutConfig, seed: int) -> RunManifest:
    """The manifest of a run of ``config`` with ``seed`` (builds the env and policy
    once to record their real configurations)."""
    env = make_env(config.env, **config.env_kwargs)
    policy = make_policy(config.policy, epsilon=config.epsilon, max_steps=config.max_steps)
    return RunManifest(
        env=config.env,
        env_id=env_id(config.env),
        env_config=dict(getattr(env, "config", config.env_kwargs)),
        policy=config.policy,
        policy_config=dict(policy.config),
        max_steps=config.max_steps,
        seed=seed,
        screenshot_format=config.screenshot_format or DEFAULT_SCREENSHOT_FORMAT,
        toolkit_version=__version__,
        schema_version=SCHEMA_VERSION,
        log_format=LOG_FORMAT_VERSION,
    )


def plan(
    tasks: Sequence[Task], *, episodes_per_task: int, seed: int, manifest: RunManifest | None = None
) -> list[WorkItem]:
    """The run's episodes, in task order (ids ``<task_id>#<k>`` without a manifest)."""
    items = []
    for task in tasks:
        row = task.model_dump(mode="json")
        for k in range(episodes_per_task):
            eid = manifest.episode_id(task.task_id, k) if manifest else f"{task.task_id}#{k}"
            items.append(WorkItem(row, eid, stable_seed(seed, task.task_id, k) % 2**31))
    return items


def _check_out(out: Path) -> bool:
    """Whether ``out`` already holds episodes (or other log rows); refuse a file and a
    directory that holds anything but a log."""
    if out.exists() and not out.is_dir():
        raise CuaBenchError(f"--out {out} is a file, not a log directory")
    if not out.exists():
        return False
    names = {p.name for p in out.iterdir()} - {LOCK_NAME}
    if names and not names & {*TABLES, MANIFEST_NAME}:
        raise CuaBenchError(
            f"--out {out} is not empty and holds no cua-bench log; choose a new or empty directory"
        )
    return any(shard_paths(out / table) for table in TABLES)


def completed_episodes(reader: LogReader, *, retry_errors: bool = False) -> set[str]:
    """Episodes whose row and every step are in the log (error ones too, unless
    ``retry_errors``): the ones a resume skips."""
    episodes = reader.episodes_table(["episode_id", "num_steps", "outcome"])
    steps = reader.steps_table(["episode_id"])
    ids = episodes.column("episode_id").combine_chunks()
    pos = pc.index_in(steps.column("episode_id"), value_set=ids)
    pos = pos.filter(pc.is_valid(pos)).to_numpy(zero_copy_only=False)
    counts = np.bincount(pos.astype(np.int64), minlength=len(ids))
    whole = counts == episodes.column("num_steps").to_numpy()
    if retry_errors:
        whole &= episodes.column("outcome").to_numpy(zero_copy_only=False) != "error"
    return {eid for eid, ok in zip(ids.to_pylist(), whole, strict=True) if ok}


def run_totals(reader: LogReader, examples: int = 3) -> RunTotals:
    table = reader.episodes_table(["episode_id", "outcome", "success", "error"])
    outcome = table.column("outcome").to_pylist()
    errors = [
        (eid, (err or "").splitlines()[0] if err else "")
        for eid, out, err in zip(
            table.column("episode_id").to_pylist(),
            outcome,
            table.column("error").to_pylist(),
            strict=True,
        )
        if out == "error"
    ]
    return RunTotals(
        episodes=table.num_rows,
        successes=sum(v is True for v in table.column("success").to_pylist()),
        errors=len(errors),
        error_examples=errors[:examples],
    )


def _resolve_manifest(
    out: Path,
    manifest: RunManifest,
    has_log: bool,
    resume: bool,
    notices: list[str],
    *,
    keep_format: bool = False,
) -> RunManifest:
    """The run's manifest: the one in ``out`` when resuming (refusing another
    configuration), a new one otherwise (a manifest with no episode yet is replaced).
    ``keep_format``: no screenshot format was asked for, so a resume keeps the run's."""
    if not has_log:
        return manifest
    if not resume:
        raise CuaBenchError(
            f"{out} already holds logs; pass --resume to continue that run or choose another --out"
        )
    existing = read_manifest(out)
    if existing is None:
        notices.append(
            f"{out} was written before run manifests: its configuration cannot be checked; "
            "this run's manifest is recorded now and its episode ids keep the <task_id>#<k> form"
        )
        legacy = replace(manifest, legacy_episode_ids=True)
        return replace(legacy, screenshot_format=None) if keep_format else legacy
    if existing.schema_version > SCHEMA_VERSION:
        raise CuaBenchError(
            f"--resume: {out} was written with schema_version {existing.schema_version}, "
            f"newer than the {SCHEMA_VERSION} this cua-bench writes; upgrade cua-bench to "
            "resume it"
        )
    if existing.schema_version < SCHEMA_VERSION:
        # Shards carry their own version and readers upgrade each one, so a log may mix
        # versions; the manifest keeps the version the run started with (and its run id).
        notices.append(
            f"{out} was written with schema_version {existing.schema_version}: this session "
            f"appends version {SCHEMA_VERSION} shards; the older ones are upgraded when read"
            + (" (their episodes have success_visible null)" if existing.schema_version < 2 else "")
        )
    candidate = replace(
        manifest,
        legacy_episode_ids=existing.legacy_episode_ids,
        schema_version=existing.schema_version,
    )
    if keep_format:
        candidate = replace(candidate, screenshot_format=existing.screenshot_format)
    if existing != candidate:
        diff = "; ".join(candidate.differences(existing))
        raise CuaBenchError(
            f"--resume: {out} holds run {existing.run_id} with another configuration ({diff}); "
            "resume with the same options or choose another --out"
        )
    return existing


def run_rollout(
    tasks: Iterable[Task],
    config: RolloutConfig,
    *,
    episodes_per_task: int = 1,
    seed: int = 0,
    workers: int = 1,
    ray_address: str | None = None,
    resume: bool = False,
    retry_errors: bool = False,
    heartbeat_timeout: float = HEARTBEAT_TIMEOUT_S,
    on_done: Callable[[EpisodeSummary], None] | None = None,
    on_plan: Callable[[int, int], None] | None = None,
) -> RolloutSummary:
    """Run every planned episode that is not already complete in ``config.out``.

    ``on_plan(total, already_done)`` is called once the work is known. Raises
    :class:`RolloutInterrupted` on Ctrl-C and :class:`WorkerFailed` when a worker dies,
    fails or hangs; in both cases what was written stays and a resume completes it.
    """
    out = Path(config.out)
    if retry_errors and not resume:
        raise CuaBenchError("--retry-errors needs --resume")
    has_log = _check_out(out)
    manifest = make_manifest(config, seed)
    with contextlib.ExitStack() as stack:
        if ray_address:  # connect before anything is written
            stack.enter_context(ray_session(ray_address, max(1, workers)))
        try:
            out.mkdir(parents=True, exist_ok=True)
            stack.enter_context(RunLock(out))
        except OSError as err:
            raise CuaBenchError(f"cannot write logs to {out}: {describe(err)}") from None
        notices: list[str] = []
        manifest = _resolve_manifest(
            out, manifest, has_log, resume, notices, keep_format=config.screenshot_format is None
        )
        done: set[str] = set()
        if has_log:
            notices += recover(out).lines()
            done = completed_episodes(LogReader(out), retry_errors=retry_errors)
        write_manifest(out, manifest)
        config = replace(config, run_id=manifest.run_id, screenshot_format=manifest.frames_format)
        items = plan(list(tasks), episodes_per_task=episodes_per_task, seed=seed, manifest=manifest)
        todo = [i for i in items if i.episode_id not in done]
        if on_plan:
            on_plan(len(items), len(items) - len(todo))
        results: list[EpisodeSummary] = []

        def record(summary: EpisodeSummary) -> None:
            results.append(summary)
            if on_done:
                on_done(summary)

        t0 = time.perf_counter()
        try:
            if ray_address:
                run_ray(config, todo, max(1, workers), record)
            elif workers > 1 and len(todo) > 1:
                n = min(workers, len(todo))
                run_processes(config, todo, n, record, heartbeat_timeout=heartbeat_timeout)
            else:
                _run_here(config, todo, record)
        except (RolloutInterrupted, WorkerFailed) as err:
            full = "No space left" in str(err) or "quota exceeded" in str(err)
            hint = "free some space, then resume with --resume" if full else "resume with --resume"
            err.args = (f"{err}; {len(results)} episode(s) written this session; {hint}",)
            raise
        except OSError as err:
            raise CuaBenchError(
                f"{describe(err)}; {len(results)} episode(s) written this session; "
                "resume with --resume"
            ) from None
        return RolloutSummary(
            planned=len(items),
            skipped=len(items) - len(todo),
            episodes=results,
            seconds=time.perf_counter() - t0,
            run_id=manifest.run_id,
            totals=run_totals(LogReader(out)),
            notices=notices,
        )


def _run_here(
    config: RolloutConfig, items: list[WorkItem], record: Callable[[EpisodeSummary], None]
) -> None:
    """In this process: Ctrl-C or SIGTERM stops at the next step, never mid-write."""
    stop = StopFlag()
    restore = stop_on_signals(stop, (signal.SIGINT, signal.SIGTERM))
    worker = EpisodeWorker(config)
    try:
        for item in items:
            if stop():
                break
            try:
                record(worker.run(item, should_stop=stop))
            except EpisodeInterrupted:
                break
    finally:
        try:
            worker.close()
        finally:
            restore()
    if stop():
        raise RolloutInterrupted(f"interrupted ({stop.reason})")


__all__ = [
    "EpisodeSummary",
    "RolloutConfig",
    "RolloutSummary",
    "RunTotals",
    "WorkItem",
    "completed_episodes",
    "make_manifest",
    "plan",
    "run_rollout",
]
