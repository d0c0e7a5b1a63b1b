"""The trainer's tasks and the stream of episodes drawn from them.

:func:`select_tasks` reads the split and keeps the tasks the environment supports
(with ``--os``, ``--apps``, ``--templates``, ``--tasks-per-template`` and
``--limit``), counting what it kept
and dropped. :class:`TaskStream` orders them into an endless sequence of passes, each
a fresh shuffle fixed by the run seed; update u takes the next
``episodes_per_update`` of it, so which episodes an update runs depends only on the
seed and u (a resumed run draws exactly what the killed one would have).
"""

from __future__ import annotations

import difflib
import random
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from cua_bench.errors import CuaBenchError
from cua_bench.schema import Task
from cua_bench.tasks.generate import stable_seed


@dataclass(frozen=True)
class WorkItem:
    """One training episode: its task, id and environment seed."""

    task: Task
    episode_id: str
    seed: int


def select_tasks(cfg: Any) -> tuple[list[Task], dict[str, Any]]:
    """The tasks a run trains on, and the counts kept and dropped (by reason)."""
    from cua_bench.envs.registry import resolve_env, supported_apps
    from cua_bench.splits import read_tasks

    env = resolve_env(cfg.env)
    in_split = read_tasks(Path(cfg.tasks), cfg.split)
    counts: Counter[str] = Counter()
    kept = []
    can_run = set(supported_apps(env))
    wanted_templates = set(cfg.templates)
    present = {f"{t.app}/{t.template_id}" for t in in_split}
    for name in sorted(wanted_templates - present):
        close = difflib.get_close_matches(name, sorted(present), n=3)
        hint = f"; did you mean {' or '.join(close)}?" if close else ""
        raise CuaBenchError(f"--templates: no task of {name!r} in split {cfg.split}{hint}")
    per_template: Counter[tuple[str, str, str | None]] = Counter()
    for t in in_split:
        key = (t.os, t.app, t.template_id)
        if t.os not in cfg.os:
            counts["other OS"] += 1
        elif cfg.apps and t.app not in cfg.apps:
            counts["other app"] += 1
        elif wanted_templates and f"{t.app}/{t.template_id}" not in wanted_templates:
            counts["other template"] += 1
        elif t.app not in can_run:
            counts[f"app not supported by {env}"] += 1
        elif cfg.tasks_per_template and per_template[key] >= cfg.tasks_per_template:
            counts["over --tasks-per-template"] += 1
        else:
            per_template[key] += 1
            kept.append(t)
    if cfg.limit and len(kept) > cfg.limit:
        counts["over --limit"] += len(kept) - cfg.limit
        kept = kept[: cfg.limit]
    if not kept:
        why = ", ".join(f"{k} {v}" for k, v in sorted(counts.items())) or "the split is empty"
        raise CuaBenchError(f"no task to train on in split {cfg.split} of {cfg.tasks} ({why})")
    return kept, {"tasks_kept": len(kept), "tasks_dropped": dict(sorted(counts.items()))}


class TaskStream:
    """Endless passes over the tasks, each pass shuffled by (seed, pass)."""

    def __init__(self, tasks: list[Task], seed: int, seeds_per_task: int = 0) -> None:
        self.tasks = sorted(tasks, key=lambda t: t.task_id)
        self.seed = seed
        self.seeds_per_task = seeds_per_task

    def episode_seed(self, number: int, task_id: str, k: int) -> int:
        """The environment seed of episode k of a task in update ``number``: a fresh one,
        or one of the task's ``seeds_per_task`` start states, picked at random."""
        if not self.seeds_per_task:
            return stable_seed(self.seed, "episode", number, task_id, k) % 2**31
        pick = stable_seed(self.seed, "start", number, task_id, k) % self.seeds_per_task
        return stable_seed(self.seed, "start-state", task_id, pick) % 2**31

    def _at(self, index: int) -> Task:
        n = len(self.tasks)
        order = list(range(n))
        random.Random(stable_seed(self.seed, "pass", index // n)).shuffle(order)
        return self.tasks[order[index % n]]

    def cursor(self, updates_done: int, per_update: int) -> int:
        """Episodes of the stream used by the first ``updates_done`` updates."""
        return updates_done * per_update

    def items(self, number: int, per_update: int, manifest: Any) -> list[WorkItem]:
        """Update ``number``'s episodes (from 1): ids ``<run_id>/u<number>/<task_id>#<k>``,
        k counting the task's episodes within the update."""
        start = self.cursor(number - 1, per_update)
        seen: Counter[str] = Counter()
        out = []
        for i in range(start, start + per_update):
            task = self._at(i)
            k = seen[task.task_id]
            seen[task.task_id] += 1
            eid = manifest.episode_id(task.task_id, k, update=number)
            out.append(WorkItem(task, eid, self.episode_seed(number, task.task_id, k)))
        return out
