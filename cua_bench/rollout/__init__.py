"""Rollouts: episodes of a policy in an environment, written to trajectory logs."""

from cua_bench.rollout.episode import EpisodeInterrupted, run_episode
from cua_bench.rollout.judgeability import read_judgeability, success_visible_of
from cua_bench.rollout.manifest import RunManifest, read_manifest, write_manifest
from cua_bench.rollout.runner import (
    RolloutSummary,
    RunTotals,
    completed_episodes,
    make_manifest,
    plan,
    run_rollout,
)
from cua_bench.rollout.supervisor import RolloutInterrupted, WorkerFailed
from cua_bench.rollout.worker import EpisodeSummary, RolloutConfig, WorkItem
from cua_bench.screenshots import png_bytes

__all__ = [
    "EpisodeInterrupted",
    "EpisodeSummary",
    "RolloutConfig",
    "RolloutInterrupted",
    "RolloutSummary",
    "RunManifest",
    "RunTotals",
    "WorkItem",
    "WorkerFailed",
    "completed_episodes",
    "make_manifest",
    "plan",
    "png_bytes",
    "read_judgeability",
    "read_manifest",
    "run_episode",
    "run_rollout",
    "success_visible_of",
    "write_manifest",
]
