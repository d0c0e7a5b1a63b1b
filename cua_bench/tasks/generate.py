"""Generate tasks from a catalog: 60 logical tasks per app, each worded for each OS.

Determinism and stable ids: every random choice is drawn from a generator seeded by
(seed, app, template) through SHA-256, never by Python's salted ``hash``, so the same
seed gives the same tasks, and an app's tasks do not move when another app changes.
A logical task id is a hash of (app, template, slot values); the per-OS task id adds
the OS in front.
"""

from __future__ import annotations

import hashlib
import math
import random
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Any

from pydantic import ValidationError

from cua_bench.checkers import parse_checker, parse_setup, setup_state_paths, state_paths
from cua_bench.errors import CatalogError
from cua_bench.schema import GENERATED_OSES, Task, canonical_json
from cua_bench.tasks.catalog import AppCatalog, Catalog, Template
from cua_bench.tasks.render import (
    RenderError,
    evaluate_expression,
    parse_expression,
    render_text,
    render_value,
    resolve_os,
)

GENERATOR_VERSION = "1.1"
"""Bump when the same catalog and seed would give different tasks."""

TASKS_PER_APP = 60
GENERATED_LICENSE = "MIT"
SOURCE = "cua-bench"
_ENUMERATE_LIMIT = 20_000


def stable_seed(*parts: Any) -> int:
    """A 64-bit seed from any parts, identical across processes and Python versions."""
    blob = "\x1f".join(str(p) for p in parts).encode()
    return int.from_bytes(hashlib.sha256(blob).digest()[:8], "big")


@dataclass(frozen=True)
class LogicalTask:
    """One template filled with one set of values; it has a sibling per OS."""

    app: str
    template_id: str
    values: dict[str, Any]
    phrasing: int
    logical_task_id: str


@dataclass(frozen=True)
class GeneratedTask:
    """A task with the instruction's masked form (slot values as ``<slot>``)."""

    task: Task
    masked_instruction: str


def slot_domain(slot: Any, pools: dict[str, list[Any]]) -> list[Any]:
    """The values a sampled slot can take."""
    if slot.values is not None:
        return slot.values
    if slot.pool is not None:
        return pools[slot.pool]
    r = slot.range
    return list(range(r.min, r.max + 1, r.step))


def resolve_values(template: Template, values: dict[str, Any], os_name: str) -> dict[str, Any]:
    """Slot values resolved for one OS, with derived slots computed in order."""
    scope = {k: resolve_os(v, os_name) for k, v in values.items()}
    for name, slot in template.slots.items():
        if slot.derive is not None:
            scope[name] = evaluate_expression(parse_expression(slot.derive), scope)
    return scope


def values_valid(template: Template, values: dict[str, Any]) -> bool:
    """Whether sampled values meet the template's ``distinct`` and ``require`` rules."""
    for group in template.distinct:
        keys = [canonical_json(values[s]) if s in values else None for s in group]
        if len(set(keys)) != len(keys):
            return False
    if template.require:
        trees = [parse_expression(e) for e in template.require]
        for os_name in GENERATED_OSES:
            scope = resolve_values(template, values, os_name)
            if not all(evaluate_expression(tree, scope) for tree in trees):
                return False
    return True


def _sample_values(
    template: Template, pools: dict[str, list[Any]], k: int, rng: random.Random
) -> list[dict[str, Any]]:
    """Up to ``k`` valid value combinations with distinct visible values, seeded order.

    Visible slots are enumerated (or drawn, for large spaces) so that tasks differ in
    what their instruction says; hidden slots get a fresh draw for each combination.
    """
    names = [n for n, s in template.slots.items() if s.sampled and not s.hidden]
    hidden = [n for n, s in template.slots.items() if s.sampled and s.hidden]
    domains = [slot_domain(template.slots[n], pools) for n in names]

    def with_hidden(combo: dict[str, Any]) -> dict[str, Any] | None:
        for _ in range(50):
            full = dict(combo)
            for n in hidden:
                options = slot_domain(template.slots[n], pools)
                full[n] = options[rng.randrange(len(options))]
            if values_valid(template, full):
                return {n: full[n] for n in template.slots if n in full}
        return None

    size = math.prod(len(d) for d in domains)
    found: list[dict[str, Any]] = []
    if size <= _ENUMERATE_LIMIT:
        # Shuffle indices into the product space (same permutation as shuffling the
        # combinations themselves) and decode only as many as needed.
        order = list(range(size))
        rng.shuffle(order)
        for index in order:
            combo = {}
            for n, d in zip(reversed(names), reversed(domains), strict=True):
                index, i = divmod(index, len(d))
                combo[n] = d[i]
            combo = {n: combo[n] for n in names}
            full = with_hidden(combo)
            if full is not None:
                found.append(full)
                if len(found) == k:
                    break
        return found
    seen: set[str] = set()
    for _ in range(500 * k):
        combo = {n: d[rng.randrange(len(d))] for n, d in zip(names, domains, strict=True)}
        key = canonical_json(combo)
        if key in seen:
            continue
        seen.add(key)
        full = with_hidden(combo)
        if full is not None:
            found.append(full)
            if len(found) == k:
                break
    return found


def _allocate(caps: dict[str, int], total: int, rng: random.Random) -> dict[str, int]:
    """Spread ``total`` tasks over templates as evenly as their caps allow."""
    order = list(caps)
    rng.shuffle(order)
    alloc = dict.fromkeys(caps, 0)
    remaining = total
    while remaining:
        progressed = False
        for tid in order:
            if remaining and alloc[tid] < caps[tid]:
                alloc[tid] += 1
                remaining -= 1
                progressed = True
        if not progressed:
            break
    return alloc


def logical_task_id(app: str, template_id: str, values: dict[str, Any], revision: int = 1) -> str:
    key: dict[str, Any] = {"app": app, "template": template_id, "values": values}
    if revision > 1:  # revision 1 hashes as before, so unrevised templates keep their ids
        key["revision"] = revision
    digest = hashlib.sha256(canonical_json(key).encode())
    return f"{app}.{template_id}.{digest.hexdigest()[:10]}"


def generate_logical(
    cat: AppCatalog, *, seed: int = 0, total: int = TASKS_PER_APP
) -> list[LogicalTask]:
    """The ``total`` logical tasks of one app for ``seed``."""
    app = cat.row.id
    candidates: dict[str, list[dict[str, Any]]] = {}
    for t in cat.templates:
        rng = random.Random(stable_seed(seed, app, t.id, "values"))
        try:
            candidates[t.id] = _sample_values(t, cat.pools, t.max_tasks, rng)
        except RenderError as err:
            raise CatalogError(str(err), file=cat.file, app=app, template=t.id) from None
    caps = {tid: len(c) for tid, c in candidates.items()}
    if sum(caps.values()) < total:
        raise CatalogError(
            f"only {sum(caps.values())} distinct tasks are possible with at most "
            f"{max(t.max_tasks for t in cat.templates)} per template; {total} are needed",
            file=cat.file,
            app=app,
        )
    alloc = _allocate(caps, total, random.Random(stable_seed(seed, app, "allocation")))
    out: list[LogicalTask] = []
    for t in cat.templates:
        offset = random.Random(stable_seed(seed, app, t.id, "phrasing")).randrange(len(t.text))
        for i, values in enumerate(candidates[t.id][: alloc[t.id]]):
            out.append(
                LogicalTask(
                    app=app,
                    template_id=t.id,
                    values=values,
                    phrasing=(offset + i) % len(t.text),
                    logical_task_id=logical_task_id(app, t.id, values, t.revision),
                )
            )
    return out


def tidy(text: str) -> str:
    """Collapse runs of whitespace (YAML folding leaves some) and trim."""
    return re.sub(r"\s+", " ", text).strip()


def _os_scope(catalog: Catalog, os_name: str) -> dict[str, Any]:
    """App names and OS terms for one OS (the same for every task of that OS)."""
    key = (id(catalog), os_name)
    if key not in _OS_SCOPES:
        _OS_SCOPES[key] = {
            "apps": {a: getattr(row.names, os_name) for a, row in catalog.apps.items()},
            "os": {k: getattr(v, os_name) for k, v in catalog.os_terms.items()},
        }
    return _OS_SCOPES[key]


_OS_SCOPES: dict[tuple[int, str], dict[str, Any]] = {}


def render_task(catalog: Catalog, logical: LogicalTask, os_name: str) -> GeneratedTask:
    """The sibling of ``logical`` on ``os_name``."""
    cat = catalog.app(logical.app)
    t = cat.template(logical.template_id)
    try:
        values = resolve_values(t, logical.values, os_name)
        scope = dict(values)
        scope["app"] = getattr(cat.row.names, os_name)
        scope.update(_os_scope(catalog, os_name))
        text = resolve_os(t.text[logical.phrasing], os_name)
        instruction, masked = render_text(text, scope, masked_slots=frozenset(t.slots))
        checker = setup = None
        paths: list[str] = []
        if t.checker is not None:
            checker = render_value(resolve_os(t.checker, os_name), scope)
            parse_checker(checker)
            paths += state_paths(checker)
        if t.setup is not None:
            setup = render_value(resolve_os(t.setup, os_name), scope)
            parse_setup(setup)
            paths += setup_state_paths(setup)
        for path in paths:
            namespace = path.split(".")[0]
            if namespace != "system" and namespace not in catalog.apps:
                raise RenderError(f"state path {path!r}: namespace must be 'system' or an app id")
    except RenderError as err:
        raise CatalogError(
            f"{os_name}: {err}", file=cat.file, app=cat.row.id, template=t.id
        ) from None
    except ValidationError as err:
        first = err.errors()[0]
        loc = ".".join(str(p) for p in first["loc"])
        raise CatalogError(
            f"{os_name}: checker or setup does not validate: {loc}: {first['msg']}",
            file=cat.file,
            app=cat.row.id,
            template=t.id,
        ) from None
    task = Task(
        task_id=f"{os_name}.{logical.logical_task_id}",
        logical_task_id=logical.logical_task_id,
        os=os_name,
        app=cat.row.id,
        app_name=getattr(cat.row.names, os_name),
        category=cat.row.category,
        instruction=tidy(instruction),
        source=SOURCE,
        source_id=logical.logical_task_id,
        template_id=t.id,
        phrasing=logical.phrasing,
        params=values,
        checker=checker,
        setup=setup,
        generator_version=GENERATOR_VERSION,
        license=GENERATED_LICENSE,
    )
    return GeneratedTask(task=task, masked_instruction=tidy(masked))


def generate_detailed(
    catalog: Catalog,
    *,
    seed: int = 0,
    oses: Sequence[str] = GENERATED_OSES,
    apps: Iterable[str] | None = None,
) -> list[GeneratedTask]:
    """Tasks with their masked instructions, app by app in row order, OS by OS."""
    app_ids = [catalog.app(a).row.id for a in apps] if apps is not None else catalog.app_ids()
    out: list[GeneratedTask] = []
    for app in app_ids:
        for logical in generate_logical(catalog.app(app), seed=seed):
            for os_name in oses:
                out.append(render_task(catalog, logical, os_name))
    return out


def generate_tasks(
    catalog: Catalog,
    *,
    seed: int = 0,
    oses: Sequence[str] = GENERATED_OSES,
    apps: Iterable[str] | None = None,
) -> list[Task]:
    """Every generated task of ``apps`` (default: all) on ``oses`` for ``seed``."""
    return [g.task for g in generate_detailed(catalog, seed=seed, oses=oses, apps=apps)]
