"""Quality checks on generated tasks: counts, caps, distinctness and OS wording.

These are the rules a catalog must pass (``cua-bench tasks validate`` and the tests run
them): 60 tasks per app per OS, at least 15 templates per app, at most 6 tasks of an
app from one template, 60 distinct instructions per app and OS (after normalizing case
and whitespace), masked instructions that only coincide within one template phrasing,
no unfilled placeholder, the OS-wording rules of ``tasks/wording_lint.yaml``, the
record-coherence rules of ``tasks/coherence_lint.yaml``
(:mod:`cua_bench.tasks.coherence_lint`), and the checker and phrasing rules of
:mod:`cua_bench.tasks.checker_lint` (archive contents, "leave the rest as it is",
"cannot edit", a slot the instruction names that nothing checks). The menu-path rule needs the simulated
desktop and lives in :mod:`cua_bench.envs.sim.menu_lint`.
"""

from __future__ import annotations

import re
from collections import Counter, defaultdict
from collections.abc import Sequence

from cua_bench.bounded_regex import RegexTimeout, bounded_search
from cua_bench.tasks.catalog import MAX_PER_TEMPLATE, Catalog
from cua_bench.tasks.checker_lint import lint_checkers, lint_slot_use
from cua_bench.tasks.coherence_lint import lint_coherence
from cua_bench.tasks.generate import TASKS_PER_APP, GeneratedTask
from cua_bench.tasks.problem import Problem

MIN_TEMPLATES = 15
PAPER_APPS = 42
_UNFILLED = re.compile(r"\{[^{}]*\}|[{}]")


def normalize_instruction(text: str) -> str:
    """Case-folded, whitespace-collapsed instruction, for distinctness checks."""
    return re.sub(r"\s+", " ", text).strip().casefold()


def lint_wording(catalog: Catalog, generated: Sequence[GeneratedTask]) -> list[Problem]:
    """Instructions that use another OS's wording (Ctrl on macOS, Trash on Windows, ...)."""
    problems = []
    timed_out: set[str] = set()
    for g in generated:
        t = g.task
        for rule in catalog.lint_rules:
            if t.os not in rule.os or rule.id in timed_out:
                continue
            try:  # the rule's pattern is time-limited: one that hangs is one problem
                m = bounded_search(rule.pattern, t.instruction, ignore_case=rule.ignore_case,
                                   what=f"wording rule {rule.id!r}")  # fmt: skip
            except RegexTimeout as err:
                timed_out.add(rule.id)  # once: not 0.5 s on each of thousands of tasks
                problems.append(Problem("wording", t.app, str(err), os=t.os,
                                        template=t.template_id, task_id=t.task_id))  # fmt: skip
                continue
            if m:
                problems.append(
                    Problem(
                        "wording",
                        t.app,
                        f"{rule.message} (rule {rule.id}: {m.group(0)!r} in {t.instruction!r})",
                        os=t.os,
                        template=t.template_id,
                        task_id=t.task_id,
                    )
                )
    return problems


def check_generated(
    catalog: Catalog, generated: Sequence[GeneratedTask], *, full: bool = True
) -> list[Problem]:
    """Every quality rule over ``generated``; ``full`` adds the paper's 42-app count."""
    problems: list[Problem] = []
    by_app_os: dict[tuple[str, str], list[GeneratedTask]] = defaultdict(list)
    for g in generated:
        by_app_os[(g.task.app, g.task.os)].append(g)

    for app in sorted({a for a, _ in by_app_os}):
        n_templates = len(catalog.app(app).templates)
        if n_templates < MIN_TEMPLATES:
            problems.append(
                Problem(
                    "templates",
                    app,
                    f"{n_templates} templates; at least {MIN_TEMPLATES} are needed",
                )
            )

    for (app, os_name), tasks in sorted(by_app_os.items()):
        if len(tasks) != TASKS_PER_APP:
            problems.append(
                Problem("count", app, f"{len(tasks)} tasks, expected {TASKS_PER_APP}", os=os_name)
            )
        per_template = Counter(g.task.template_id for g in tasks)
        for tid, n in per_template.items():
            if n > MAX_PER_TEMPLATE:
                problems.append(
                    Problem(
                        "cap",
                        app,
                        f"{n} tasks from one template (max {MAX_PER_TEMPLATE})",
                        os=os_name,
                        template=tid,
                    )
                )
        seen: dict[str, GeneratedTask] = {}
        masked_owner: dict[str, tuple[str | None, int | None]] = {}
        for g in tasks:
            t = g.task
            if _UNFILLED.search(t.instruction):
                problems.append(
                    Problem(
                        "placeholder",
                        app,
                        f"unfilled placeholder in {t.instruction!r}",
                        os=os_name,
                        template=t.template_id,
                        task_id=t.task_id,
                    )
                )
            key = normalize_instruction(t.instruction)
            if key in seen:
                problems.append(
                    Problem(
                        "distinct",
                        app,
                        f"same instruction as {seen[key].task.task_id}: {t.instruction!r}",
                        os=os_name,
                        template=t.template_id,
                        task_id=t.task_id,
                    )
                )
            seen.setdefault(key, g)
            mkey = normalize_instruction(g.masked_instruction)
            owner = (t.template_id, t.phrasing)
            if mkey in masked_owner and masked_owner[mkey] != owner:
                other = masked_owner[mkey]
                problems.append(
                    Problem(
                        "masked",
                        app,
                        f"with slot values masked, phrasing {t.phrasing} reads the same as template "
                        f"{other[0]!r} phrasing {other[1]}: {g.masked_instruction!r}",
                        os=os_name,
                        template=t.template_id,
                    )
                )
            masked_owner.setdefault(mkey, owner)
    problems.extend(lint_wording(catalog, generated))
    problems.extend(lint_coherence(catalog, check_names=full))
    problems.extend(lint_slot_use(catalog))
    for rule, g, message in lint_checkers(generated):
        t = g.task
        problems.append(
            Problem(rule, t.app, message, os=t.os, template=t.template_id, task_id=t.task_id)
        )
    if full and len(catalog.app_ids()) != PAPER_APPS:
        problems.append(
            Problem(
                "apps",
                "*",
                f"{len(catalog.app_ids())} apps with templates; the paper's dataset has {PAPER_APPS}",
            )
        )
    return problems
