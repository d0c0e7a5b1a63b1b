"""Lints that a task's checker means what its instruction asks, and that a template's
phrasings agree. :func:`cua_bench.tasks.lint.check_generated` runs them all:

- ``archive_content``: in a task that zips, compresses, archives or packs, a checker
  that looks for an archive (a ``file_exists`` on a
  '.zip', '.7z', '.tar.gz', ... path, or an ``item`` of an '…archives' collection found
  by ``path``) also checks what is inside it: an ``archive`` check on that path, or the
  item's ``entries``;
- ``unchanged``: an instruction that promises other things stay as they are ("leave the
  other photos as they are", "keep the original folder", "without changing its time")
  has a checker that checks more than the change: an ``all`` of two or more checks, or
  one check that pins a whole collection or file (an ``item`` with ``count`` or a
  whole-list ``where`` value, an ``archive`` with ``only``, a
  ``file_content`` with ``equals``);
- ``contradiction``: when one phrasing of a template says an app "cannot edit" (modify,
  update, change) something, no phrasing of that template on that OS asks for that very
  verb ("update the archive with Archive Utility");
- ``unchecked_slot`` (per template, :func:`lint_slot_use`): every visible slot the
  instructions name with more than one value feeds the setup or the checker, directly
  or through a derived slot: a screen area, a date or a password the checker never
  reads makes tasks that differ only in words no environment checks. A slot that is
  only the story around the request (why the user asks, who the file is for) is listed
  in ``CONTEXT_SLOTS`` with the reason; an entry that no longer matches is reported.
"""

from __future__ import annotations

import re
from collections import defaultdict
from collections.abc import Sequence
from typing import Any

from cua_bench.tasks.generate import GeneratedTask, slot_domain
from cua_bench.tasks.problem import Problem
from cua_bench.tasks.render import expression_names, parse_expression, placeholders

ARCHIVE_EXTENSIONS = (".zip", ".7z", ".tar", ".tar.gz", ".tgz", ".tar.xz", ".tar.bz2", ".cpgz")
ARCHIVE_EXTENSIONS += (".cpio", ".rar")
LEAVE_AS_IS = re.compile(
    r"\b(leav(e|ing)|keep(ing)?)\b[^.;!?]*?\b(as (it|they) (is|are|was|were)|unchanged|alone"
    r"|untouched|in place|intact)\b"
    r"|\bwithout (changing|touching)\b|\bdo not change\b|\bdon't change\b"
    r"|\bkeep(ing)? the (original|existing|other)\b",
    re.IGNORECASE,
)
MAKES_ARCHIVE = re.compile(r"(?<![.\w-])(zip|compress|archive|pack|tar)\w*", re.I)
CANNOT = re.compile(
    r"\b(?:cannot|can't|can not|is unable to)\s+(edit|modify|update|change)\b", re.I
)
_FAMILY = {"edit": "edit|modify|update", "modify": "edit|modify|update"}
_FAMILY["update"] = _FAMILY["edit"]
_FAMILY["change"] = "change"
CONTEXT_SLOTS: dict[tuple[str, str, str], str] = {
    ("maps", "meet_friend_transit", "person"): "who waits there; the route asked for is checked",
    ("fonts", "install_from_colleague", "person"): "who sent the font file",
    ("word_processor", "track_changes_on", "person"): "the reviewer it goes to later",
    ("word_processor", "save_other_format", "person"): "why the other format is needed",
    ("system_information", "hardware_inventory", "helper"): "who the file is for",
    ("system_monitor", "end_top_cpu", "reason"): "why the user asks",
    ("system_monitor", "end_top_memory", "reason"): "why the user asks",
    ("system_logs", "errors_only", "reason"): "why the user asks",
    ("backup", "back_up_now", "reason"): "why the user asks",
    ("screenshot", "screen_to_clipboard", "paste_into"): "where the user pastes it later",
}
"""(app, template, slot) -> why a visible slot feeds neither setup nor checker."""


def _walk(spec: Any) -> list[dict[str, Any]]:
    if not isinstance(spec, dict):
        return []
    kind = spec.get("kind")
    if kind in ("all", "any"):
        return [spec] + [c for sub in spec.get("checks", []) for c in _walk(sub)]
    if kind == "not":
        return [spec] + _walk(spec.get("check"))
    return [spec]


def _is_archive_path(path: Any) -> bool:
    return (
        isinstance(path, str)
        and not path.startswith("trash:")
        and path.lower().endswith(ARCHIVE_EXTENSIONS)
    )


def archive_problems(checker: Any) -> list[str]:
    """Archives a checker looks for without looking inside them."""
    checks = _walk(checker)
    covered = {c.get("path") for c in checks if c.get("kind") == "archive"}
    out = []
    for c in checks:
        where = c.get("where") if isinstance(c.get("where"), dict) else {}
        if (
            c.get("kind") == "item"
            and str(c.get("collection", "")).endswith("archives")
            and "path" in where
            and c.get("present", True)
        ):
            if "entries" in where:
                covered.add(where["path"])
            else:
                out.append(
                    f"archive item {where['path']!r} is found by path, its entries unchecked"
                )
    for c in checks:
        path = c.get("path")
        if c.get("kind") == "file_exists" and _is_archive_path(path) and path not in covered:
            out.append(
                f"{path!r} is only checked to exist; check its members with an 'archive' check"
            )
    return out


def _pins_whole(c: dict[str, Any]) -> bool:
    kind = c.get("kind")
    if kind == "item":
        where = c.get("where") or {}
        return c.get("count") is not None or any(isinstance(v, list) for v in where.values())
    if kind == "archive":
        return bool(c.get("only") or c.get("not_contains"))
    if kind == "file_content":
        return c.get("equals") is not None
    return False


def checks_unchanged(checker: Any) -> bool:
    """Whether a checker checks more than one change (see the module's ``unchanged``)."""
    if not isinstance(checker, dict):
        return False
    if checker.get("kind") == "all" and len(checker.get("checks", [])) >= 2:
        return True
    return any(_pins_whole(c) for c in _walk(checker))


def lint_checkers(generated: Sequence[GeneratedTask]) -> list[tuple[str, GeneratedTask, str]]:
    """(rule, task, message) for every break of this module's rules."""
    out: list[tuple[str, GeneratedTask, str]] = []
    by_template: dict[tuple[str, str, str], list[GeneratedTask]] = defaultdict(list)
    for g in generated:
        t = g.task
        by_template[(t.app, t.template_id, t.os)].append(g)
        if t.checker is None:
            continue
        if MAKES_ARCHIVE.search(t.instruction):
            for msg in archive_problems(t.checker):
                out.append(("archive_content", g, msg))
        m = LEAVE_AS_IS.search(t.instruction)
        if m and not checks_unchanged(t.checker):
            out.append(
                (
                    "unchanged",
                    g,
                    f"the instruction says {m.group(0)!r} but the checker checks only the "
                    "change; add a check of what must stay as it is",
                )
            )
    for tasks in by_template.values():
        for g in tasks:
            for m in CANNOT.finditer(g.task.instruction):
                verbs = re.compile(rf"\b({_FAMILY[m.group(1).lower()]})(s|d|ed|ing)?\b", re.I)
                for other in tasks:
                    if v := verbs.search(CANNOT.sub(" ", other.task.instruction)):
                        out.append(
                            (
                                "contradiction",
                                other,
                                f"{v.group(0)!r} asks for what {m.group(0)!r} (phrasing "
                                f"{g.task.phrasing}) says the app cannot do",
                            )
                        )
    return out


def _spec_names(spec: Any) -> set[str]:
    if isinstance(spec, str):
        return {p.split(".")[0] for p in placeholders(spec)}
    if isinstance(spec, dict):
        return {n for v in spec.values() for n in _spec_names(v)}
    if isinstance(spec, list):
        return {n for v in spec for n in _spec_names(v)}
    return set()


def unchecked_slots(template: Any, pools: dict[str, list[Any]]) -> list[str]:
    """Visible sampled slots with more than one value that neither the setup nor the
    checker uses, directly or through a derived slot."""
    used = _spec_names(template.setup) | _spec_names(template.checker)
    for name in reversed(list(template.slots)):
        slot = template.slots[name]
        if slot.derive is not None and name in used:
            used |= expression_names(parse_expression(slot.derive))
    return [
        name
        for name, slot in template.slots.items()
        if slot.sampled
        and not slot.hidden
        and name not in used
        and len(slot_domain(slot, pools)) > 1
    ]


def lint_slot_use(catalog: Any) -> list[Problem]:
    """``unchecked_slot`` problems of every template (see the module's rule)."""
    out: list[Problem] = []
    for app in catalog.app_ids():
        cat = catalog.app(app)
        for t in cat.templates:
            hits = unchecked_slots(t, cat.pools)
            for name in hits:
                if (app, t.id, name) not in CONTEXT_SLOTS:
                    out.append(
                        Problem(
                            "unchecked_slot",
                            app,
                            f"the instruction names slot {name!r} but neither the setup nor "
                            "the checker uses it; check it, or list it in CONTEXT_SLOTS "
                            "if it is only the story around the request",
                            template=t.id,
                        )
                    )
            for a, tid, name in CONTEXT_SLOTS:
                if (a, tid) == (app, t.id) and name not in hits:
                    out.append(
                        Problem(
                            "unchecked_slot",
                            app,
                            f"CONTEXT_SLOTS lists slot {name!r}, which is now checked or gone",
                            template=t.id,
                        )
                    )
    return out
