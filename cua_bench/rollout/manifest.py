"""The run manifest: what produced a log directory's episodes, and the run id from it.

``manifest.json`` holds the environment and its configuration, the policy and its
configuration, the step budget, the seed and the toolkit, schema and log format
versions. ``run_id`` is the first 12 hex digits of the sha256 of its canonical JSON,
so the same configuration and seed always give the same episode ids and different
configurations never share one. A resume with a different manifest is refused with
the fields that differ (a resume that names no screenshot format keeps the run's).
Which tasks run, and how many episodes each, is not part of
it: a resume may add tasks or episodes to the same run.
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Any

from cua_bench.errors import CuaBenchError
from cua_bench.io import atomic_write_text

MANIFEST_NAME = "manifest.json"


@dataclass(frozen=True)
class RunManifest:
    """Everything that decides how a run's episodes are produced."""

    env: str
    """Environment short name (``sim``)."""
    env_id: str
    """Its versioned gymnasium id (``cua-bench/sim-v0``)."""
    env_config: dict[str, Any]
    """The environment's configuration (screen size, ...), as episodes record it."""
    policy: str
    """Policy name (``oracle``, ``near-miss``, ``random``, ...)."""
    policy_config: dict[str, Any]
    """The policy's configuration (epsilon, ...)."""
    max_steps: int
    """Step budget of every episode."""
    seed: int
    """Run seed: episode seeds derive from it, the task id and the episode index."""
    toolkit_version: str
    """cua-bench version that wrote the run."""
    schema_version: int
    """Record schema version the run started with (it fixes the run id). A resume by a
    newer cua-bench keeps it and appends shards of its own version: every shard carries
    its version and readers upgrade each one, so one log may hold several."""
    log_format: int
    """Shard layout version of its files."""
    legacy_episode_ids: bool = False
    """A log written before manifests (episode ids ``<task_id>#<k>``) adopted on resume."""
    extra: dict[str, Any] = field(default_factory=dict)
    """Anything else a producer (the trainer) fixes for the run."""
    screenshot_format: str | None = None
    """How the run's frames are encoded (``qoi``, ``tga``, ``webp``, ``png``); None: PNG, in a run
    written before the choice existed (left out of the canonical JSON, so such a run
    keeps its id)."""

    def canonical(self) -> str:
        body = asdict(self)
        if body["screenshot_format"] is None:
            del body["screenshot_format"]
        return json.dumps(body, sort_keys=True, separators=(",", ":"), default=str)

    @property
    def frames_format(self) -> str:
        """The format the run's frames are written in."""
        return self.screenshot_format or "png"

    @property
    def run_id(self) -> str:
        return hashlib.sha256(self.canonical().encode()).hexdigest()[:12]

    def differences(self, other: RunManifest) -> list[str]:
        """'field: ours vs theirs' for every field that differs."""
        mine, theirs = json.loads(self.canonical()), json.loads(other.canonical())
        out = []
        for name in mine:
            if mine[name] != theirs.get(name):
                out.append(f"{name} {json.dumps(theirs.get(name))} -> {json.dumps(mine[name])}")
        return out

    def episode_id(self, task_id: str, k: int, update: int | None = None) -> str:
        """``<run_id>/<task_id>#<k>`` (``<run_id>/u<update>/<task_id>#<k>`` for a trainer's
        update); a legacy log keeps its ``<task_id>#<k>`` ids."""
        if self.legacy_episode_ids:
            return f"{task_id}#{k}"
        middle = "" if update is None else f"u{update}/"
        return f"{self.run_id}/{middle}{task_id}#{k}"


def read_manifest(root: str | Path) -> RunManifest | None:
    """The manifest of a log directory, or None when it has none (an older log)."""
    path = Path(root) / MANIFEST_NAME
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        return None
    except (OSError, UnicodeDecodeError) as err:
        raise CuaBenchError(f"{path}: cannot read the run manifest: {err}") from None
    try:
        raw = json.loads(text)
        body = raw["manifest"]
        known = {f.name for f in fields(RunManifest)}
        unknown = sorted(set(body) - known)
        if unknown:
            raise CuaBenchError(
                f"{path}: unknown manifest fields {unknown} (written by a newer cua-bench?)"
            )
        manifest = RunManifest(**body)
    except CuaBenchError:
        raise
    except (ValueError, KeyError, TypeError) as err:
        raise CuaBenchError(f"{path}: not a valid run manifest ({err})") from None
    if raw.get("run_id") != manifest.run_id:
        raise CuaBenchError(
            f"{path}: run_id {raw.get('run_id')!r} does not match its fields "
            f"(expected {manifest.run_id}); the manifest was edited or damaged"
        )
    return manifest


def write_manifest(root: str | Path, manifest: RunManifest) -> None:
    body = {"run_id": manifest.run_id, "manifest": json.loads(manifest.canonical())}
    atomic_write_text(Path(root) / MANIFEST_NAME, json.dumps(body, indent=2, sort_keys=True) + "\n")
