"""Wrong values for a task: the same task with one visible slot set to another value.

A near miss of the "wrong value" kind does everything right with one slot's value
swapped for another value the template could have drawn (derived slots follow). The
instruction and setup stay the task's own: only the parameters an oracle acts on
change. Which of these values exist in a desktop's seeded state is the environment's
question (see ``cua_bench/envs/sim/near_miss.py``): here they are only enumerated.
"""

from __future__ import annotations

import functools
import random
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any

from cua_bench.schema import Task
from cua_bench.tasks.catalog import Catalog, Template, load_catalog
from cua_bench.tasks.generate import resolve_values, slot_domain, values_valid
from cua_bench.tasks.render import resolve_os


@dataclass(frozen=True)
class WrongValue:
    """One candidate: ``slot`` set to ``value`` (as the task's OS resolves it)."""

    slot: str
    value: Any
    task: Task


def wrong_values(
    task: Task, rng: random.Random, catalog: Catalog | None = None
) -> Iterator[WrongValue]:
    """Every valid one-slot change of ``task`` in a seeded order, slots taken in turn
    (the first candidate of each slot, then the second of each, ...), so a caller that
    tries only a few still sees every slot. Nothing for tasks without a template."""
    if task.template_id is None or task.source != "cua-bench":
        return
    cat = catalog or _default_catalog()
    app = cat.app(task.app)
    template = app.template(task.template_id)
    names = [
        n
        for n, s in template.slots.items()
        if s.sampled and not s.hidden and len(slot_domain(s, app.pools)) > 1
    ]
    rng.shuffle(names)
    original = {
        n: _original_value(template, app.pools, n, task)
        for n, s in template.slots.items()
        if s.sampled
    }
    queues: dict[str, list[Any]] = {}
    for name in names:
        current = task.params.get(name)
        choices = [
            v
            for v in slot_domain(template.slots[name], app.pools)
            if resolve_os(v, task.os) != current
        ]
        rng.shuffle(choices)
        queues[name] = choices
    while any(queues.values()):
        for name in names:
            if not queues[name]:
                continue
            value = queues[name].pop(0)
            values = {**original, name: value}
            if not values_valid(template, values):
                continue
            params = resolve_values(template, values, task.os)
            yield WrongValue(name, params[name], task.model_copy(update={"params": params}))


def perturb_task(task: Task, rng: random.Random, catalog: Catalog | None = None) -> Task | None:
    """The first of :func:`wrong_values`, or None when there is none."""
    for candidate in wrong_values(task, rng, catalog):
        return candidate.task
    return None


def _original_value(template: Template, pools: dict[str, list[Any]], name: str, task: Task) -> Any:
    """The unresolved (per-OS) pool value whose resolution is the task's param."""
    for value in slot_domain(template.slots[name], pools):
        if resolve_os(value, task.os) == task.params.get(name):
            return value
    return task.params.get(name)


@functools.lru_cache(maxsize=1)
def _default_catalog() -> Catalog:
    from cua_bench.resources import default_catalog_dir

    return load_catalog(default_catalog_dir())
