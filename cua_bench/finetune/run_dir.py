"""A training run's directory and its bookkeeping.

``<out>/`` holds ``logs/`` (a trajectory log: every training episode with its steps,
the verdicts and the rewards, under the run manifest), ``checkpoints/``,
``metrics.jsonl`` and ``tensorboard/``. One process trains into it at a time (the run
lock on ``<out>``). The manifest fixes the run id from everything that decides what
is learned, so ``--resume`` refuses another configuration with the fields that
differ. On a resume, recovery first makes the logs of a killed run whole; the update
being trained when it died is then run again from the last checkpoint, and its
episodes, verdicts and rewards already in the log are not written twice (they are the
same: everything derives from the seed and the update).
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path
from typing import Any

from cua_bench import __version__
from cua_bench.envs.registry import env_id, make_env, resolve_env
from cua_bench.errors import CuaBenchError
from cua_bench.logs import LOG_FORMAT_VERSION, LogReader, LogWriter, append_rewards, append_verdicts
from cua_bench.logs.lock import RunLock
from cua_bench.logs.recovery import recover
from cua_bench.rollout.manifest import RunManifest, read_manifest, write_manifest
from cua_bench.rollout.runner import completed_episodes
from cua_bench.schema import SCHEMA_VERSION

LOGS = "logs"


class RunDirectory:
    def __init__(self, cfg: Any, *, judge_id: str, rewarder: Any, source: str) -> None:
        if not cfg.out:
            raise CuaBenchError("--out: a run directory is required")
        self.cfg = cfg
        self.out = Path(cfg.out)
        self.logs = self.out / LOGS
        name = resolve_env(cfg.env)
        self.env_id = env_id(name)
        probe = make_env(name, width=cfg.width, height=cfg.height)
        calibration = rewarder.calibration
        self.manifest = RunManifest(
            env=name,
            env_id=self.env_id,
            env_config=dict(getattr(probe, "config", {})),
            policy=cfg.policy,
            policy_config={"start": source, "per_os": cfg.per_os},
            max_steps=cfg.max_steps,
            seed=cfg.seed,
            toolkit_version=__version__,
            schema_version=SCHEMA_VERSION,
            log_format=LOG_FORMAT_VERSION,
            extra={
                "trainer": "cua-bench finetune",
                "config": cfg.training_fields(),
                "judge_id": judge_id,
                "calibration_hash": calibration.calibration_hash if calibration else None,
            },
        )
        self.judge_id = judge_id
        self.writer: LogWriter | None = None
        self.logged: set[str] = set()
        self.verdicts_logged: set[str] = set()
        self.rewards_logged: set[str] = set()
        self.notices: list[str] = []

    @property
    def run_id(self) -> str:
        return self.manifest.run_id

    @contextlib.contextmanager
    def open(self, *, resume: bool) -> Iterator[RunDirectory]:
        if self.out.exists() and not self.out.is_dir():
            raise CuaBenchError(f"--out {self.out} is a file, not a run directory")
        existing = read_manifest(self.logs) if self.logs.is_dir() else None
        if self.out.exists() and any(self.out.iterdir()) and not resume:
            what = f"run {existing.run_id}" if existing else "files"
            raise CuaBenchError(
                f"--out {self.out} already holds {what}; pass --resume to continue it "
                "or choose another --out"
            )
        if existing is not None:
            candidate = replace(self.manifest, schema_version=existing.schema_version)
            if existing != candidate:
                diff = "; ".join(candidate.differences(existing))
                raise CuaBenchError(
                    f"--resume: {self.out} holds run {existing.run_id} with another "
                    f"configuration ({diff}); resume with the same options or choose another --out"
                )
            self.manifest = existing
        try:
            self.logs.mkdir(parents=True, exist_ok=True)
            lock = RunLock(self.out)
            lock.acquire()
        except OSError as err:
            raise CuaBenchError(f"cannot write the run to {self.out}: {err}") from None
        try:
            if existing is not None:
                self.notices += recover(self.logs).lines()
                reader = LogReader(self.logs)
                self.logged = completed_episodes(reader)
                self.verdicts_logged = self._ids(reader, "verdicts", "judge_id", self.judge_id)
                self.rewards_logged = self._ids(reader, "rewards", "run_id", self.run_id)
            write_manifest(self.logs, self.manifest)
            self.writer = LogWriter(self.logs)
            yield self
        finally:
            self.close_writer()
            lock.release()

    @staticmethod
    def _ids(reader: LogReader, table: str, key: str, value: str) -> set[str]:
        rows = reader.table(table, ["episode_id", key])
        return {
            e
            for e, k in zip(
                rows.column("episode_id").to_pylist(), rows.column(key).to_pylist(), strict=True
            )
            if k == value
        }

    def log_update(self, episodes: list[tuple[Any, list]], verdicts: list, rewards: list) -> None:
        """Append an update's episodes, verdicts and rewards (skipping what a killed
        run of the same update already wrote)."""
        assert self.writer is not None
        for episode, steps in episodes:
            if episode.episode_id not in self.logged:
                self.writer.write_episode(episode, steps)
        new_verdicts = [v for v in verdicts if v.episode_id not in self.verdicts_logged]
        if new_verdicts:
            append_verdicts(self.logs, new_verdicts)
        new_rewards = [r for r in rewards if r.episode_id not in self.rewards_logged]
        if new_rewards:
            append_rewards(self.logs, new_rewards)

    def checkpoint_meta(self) -> dict[str, Any]:
        return {
            "trained_by": "cua-bench finetune",
            "run_id": self.run_id,
            "policy": self.cfg.policy,
            "judge_id": self.judge_id,
            "reward": self.cfg.reward,
        }

    def close_writer(self) -> None:
        if self.writer is not None:
            writer, self.writer = self.writer, None
            writer.close()
