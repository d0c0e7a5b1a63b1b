"""Split assignment: per app, three disjoint splits of logical tasks.

The paper splits each app's 60 tasks at random into two RL splits and one judge
calibration split of 20 each. Assignment is per *logical* task, so a task's OS siblings
always share a split (a unified model must never train on the sibling of a test or
calibration task). ``holdout="templates"`` keeps whole templates together instead, for a
harder generalization split; it hits 20/20/20 exactly when the template sizes allow.
"""

from __future__ import annotations

import random
from collections import defaultdict
from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from cua_bench.errors import CuaBenchError
from cua_bench.schema import SPLIT_NAMES, SplitAssignment, Task
from cua_bench.tasks.generate import stable_seed

HOLDOUTS = ("tasks", "templates")


@dataclass(frozen=True)
class _Unit:
    """What gets assigned: one logical task, or (template holdout) one template."""

    app: str
    key: str
    logical_ids: tuple[str, ...]


def _targets(n: int) -> list[int]:
    """Split sizes for n items: equal thirds, any remainder to the first splits."""
    base, extra = divmod(n, len(SPLIT_NAMES))
    return [base + (1 if i < extra else 0) for i in range(len(SPLIT_NAMES))]


def _assign_random(units: list[_Unit], rng: random.Random) -> dict[str, str]:
    order = sorted(units, key=lambda u: u.key)
    rng.shuffle(order)
    out: dict[str, str] = {}
    bounds = _targets(sum(len(u.logical_ids) for u in order))
    split_idx, filled = 0, 0
    for unit in order:
        while filled >= bounds[split_idx] and split_idx < len(bounds) - 1:
            split_idx, filled = split_idx + 1, 0
        for lid in unit.logical_ids:
            out[lid] = SPLIT_NAMES[split_idx]
        filled += len(unit.logical_ids)
    return out


def _assign_groups(units: list[_Unit], rng: random.Random) -> dict[str, str]:
    """Partition whole groups into three splits as close to equal thirds as possible.

    A dynamic programme over (group, size of split 0, size of split 1) finds every
    reachable size pair; the one nearest the targets wins, ties broken by the seeded
    group order, so the result is exact whenever an exact partition exists.
    """
    order = sorted(units, key=lambda u: u.key)
    rng.shuffle(order)
    sizes = [len(u.logical_ids) for u in order]
    targets = _targets(sum(sizes))
    # reach[i] maps (a, b) -> (previous (a, b), split chosen for group i-1)
    reach: list[dict[tuple[int, int], tuple[tuple[int, int], int]]] = [{(0, 0): ((0, 0), -1)}]
    for size in sizes:
        nxt: dict[tuple[int, int], tuple[tuple[int, int], int]] = {}
        for a, b in reach[-1]:
            for split, key in enumerate(((a + size, b), (a, b + size), (a, b))):
                nxt.setdefault(key, ((a, b), split))
        reach.append(nxt)
    total = sum(sizes)

    def cost(ab: tuple[int, int]) -> int:
        a, b = ab
        return abs(a - targets[0]) + abs(b - targets[1]) + abs(total - a - b - targets[2])

    best = min(reach[-1], key=cost)
    out: dict[str, str] = {}
    state = best
    for i in range(len(order), 0, -1):
        prev, split = reach[i][state]
        for lid in order[i - 1].logical_ids:
            out[lid] = SPLIT_NAMES[split]
        state = prev
    return out


def assign_splits(
    tasks: Iterable[Task],
    *,
    seed: int = 0,
    holdout: str = "tasks",
    pins: Mapping[str, str] | None = None,
) -> dict[str, str]:
    """Map each logical task id of generated ``tasks`` to its split.

    Per app, independently seeded from (seed, app): the split of an app does not move
    when other apps are added, removed or filtered out, nor with the OS filter.

    ``pins`` (new logical id -> the id it replaces, see :mod:`cua_bench.splits.pins`)
    puts each pinned id in its predecessor's place before the shuffle and maps it back
    after, so the assignment runs on the same ids as before the change: unchanged tasks
    keep their split and a changed one takes its predecessor's. Pins whose new id is not
    among ``tasks`` are ignored; a pin onto an id that is still a task is an error.
    """
    if holdout not in HOLDOUTS:
        raise ValueError(f"holdout must be one of {HOLDOUTS}, not {holdout!r}")
    tasks = list(tasks)
    keys = _pin_keys({t.logical_task_id for t in tasks}, pins or {})
    by_app: dict[str, dict[str, set[str]]] = defaultdict(lambda: defaultdict(set))
    for t in tasks:
        key = t.template_id if holdout == "templates" else keys[t.logical_task_id]
        by_app[t.app][key or keys[t.logical_task_id]].add(keys[t.logical_task_id])
    back = {key: lid for lid, key in keys.items()}
    out: dict[str, str] = {}
    for app in sorted(by_app):
        units = [_Unit(app, key, tuple(sorted(ids))) for key, ids in by_app[app].items()]
        rng = random.Random(stable_seed(seed, "split", holdout, app))
        got = _assign_groups(units, rng) if holdout == "templates" else _assign_random(units, rng)
        out.update((back[key], split) for key, split in got.items())
    return out


def _pin_keys(logical_ids: set[str], pins: Mapping[str, str]) -> dict[str, str]:
    """Each logical id -> the key it is assigned under (its pin's target, or itself)."""
    keys = {lid: pins.get(lid, lid) for lid in logical_ids}
    owner: dict[str, str] = {}
    for lid in sorted(logical_ids):
        key = keys[lid]
        if key in owner:
            a, b = sorted((owner[key], lid))
            if key in (a, b):
                pinned = b if key == a else a
                what = f"{pinned} is pinned to {key}, which is still a task of this catalog"
            else:
                what = f"{a} and {b} are both pinned to {key}"
            raise CuaBenchError(
                f"split pins: {what} (a pin must replace a task that is gone, one new task "
                "each; regenerate the table with cua-bench tasks pin-splits)"
            )
        owner[key] = lid
    return keys


def with_splits(tasks: Iterable[Task], assignment: dict[str, str]) -> list[Task]:
    """Copies of ``tasks`` with their ``split`` set from a logical-id assignment."""
    return [t.model_copy(update={"split": assignment[t.logical_task_id]}) for t in tasks]


def assignment_table(tasks: Iterable[Task]) -> list[SplitAssignment]:
    """The split metadata rows (task id, OS, app, template, split) of split tasks."""
    return [
        SplitAssignment(
            task_id=t.task_id,
            logical_task_id=t.logical_task_id,
            os=t.os,
            app=t.app,
            template_id=t.template_id,
            source=t.source,
            split=t.split,
        )
        for t in sorted(tasks, key=lambda t: t.task_id)
    ]
