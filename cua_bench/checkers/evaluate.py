"""Evaluate a checker spec against an environment's state.

Environments expose their state through the small :class:`CheckState` protocol (files
and a dotted-path state tree); :class:`DictState` is the in-memory implementation used by
the simulated desktop and by tests.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Any, Protocol

from cua_bench.bounded_regex import bounded_search
from cua_bench.checkers.spec import parse_checker

_MISSING = object()


class CheckState(Protocol):
    """What a checker may read from an environment."""

    def file_text(self, path: str) -> str | None:
        """Text of the file at ``path`` ('~/...', '/...', 'trash:NAME'), ``None`` if absent."""

    def file_exists(self, path: str) -> bool:
        """Whether a file or folder exists at ``path``."""

    def get(self, path: str) -> Any:
        """The state value at a dotted path; raises ``KeyError`` when there is none."""

    def archive_entries(self, path: str) -> list[str] | None:
        """Member paths of the archive at ``path`` ('Receipts/notes.txt'), ``None`` when
        there is no archive there (a real desktop lists the zip / tar / 7z file)."""


@dataclass
class DictState:
    """State held in plain dicts: ``files`` maps paths to text (``None`` for folders);
    ``archives`` maps an archive file's path to its member paths."""

    files: dict[str, str | None] = field(default_factory=dict)
    state: dict[str, Any] = field(default_factory=dict)
    archives: dict[str, list[str]] = field(default_factory=dict)

    def archive_entries(self, path: str) -> list[str] | None:
        path = _norm_path(path)
        return list(self.archives[path]) if path in self.archives and path in self.files else None

    def file_text(self, path: str) -> str | None:
        return self.files.get(_norm_path(path))

    def file_exists(self, path: str) -> bool:
        path = _norm_path(path)
        return path in self.files or any(p.startswith(path + "/") for p in self.files)

    def get(self, path: str) -> Any:
        node: Any = self.state
        for part in path.split("."):
            if isinstance(node, dict) and part in node:
                node = node[part]
            elif isinstance(node, list) and part.isdigit() and int(part) < len(node):
                node = node[int(part)]
            else:
                raise KeyError(path)
        return node


def _norm_path(path: str) -> str:
    return path.rstrip("/") if len(path) > 1 else path


@dataclass(frozen=True)
class CheckResult:
    """Outcome of a checker: ``success`` and a one-line ``detail`` saying why.

    ``checks_passed`` / ``checks_total`` count the top-level checks: for a checker of
    kind ``all``, how many of its checks pass and how many there are; for any other
    checker (one check, ``any``, ``not``), 1 or 0 of 1. They tell a near miss (one check
    short of success) from a far miss. :func:`evaluate` always sets them; None only on
    the results of nested checks.
    """

    success: bool
    detail: str
    checks_passed: int | None = None
    checks_total: int | None = None


def normalize_text(value: Any) -> str:
    """Case-folded text with runs of whitespace collapsed, for lenient comparison."""
    return re.sub(r"\s+", " ", str(value)).strip().casefold()


def _as_number(value: Any) -> float | None:
    if isinstance(value, bool):
        return None
    if isinstance(value, int | float):
        return float(value)
    if isinstance(value, str):
        text = value.strip().replace(",", "").replace("\u2212", "-")
        try:
            return float(text)
        except ValueError:
            return None
    return None


def _equal(actual: Any, expected: Any, match: str) -> bool:
    if isinstance(expected, bool) or isinstance(actual, bool):
        return actual is expected or (
            isinstance(actual, str) and normalize_text(actual) == str(expected).lower()
        )
    a, e = _as_number(actual), _as_number(expected)
    if a is not None and e is not None:
        return math.isclose(a, e, rel_tol=1e-9, abs_tol=1e-9)
    if match == "exact":
        return actual == expected
    return normalize_text(actual) == normalize_text(expected)


def compare(
    actual: Any,
    op: str,
    expected: Any,
    *,
    tolerance: float | None = None,
    match: str = "normalized",
) -> bool:
    """Apply one comparison operator of the checker language."""
    if actual is _MISSING:
        return op in ("ne", "not_contains")
    if op == "eq":
        return _equal(actual, expected, match)
    if op == "ne":
        return not _equal(actual, expected, match)
    if op in ("contains", "not_contains"):
        if isinstance(actual, list):
            found = any(_equal(item, expected, match) for item in actual)
        elif match == "exact":
            found = str(expected) in str(actual)
        else:
            found = normalize_text(expected) in normalize_text(actual)
        return found if op == "contains" else not found
    if op == "in":
        return any(_equal(actual, option, match) for option in expected)
    if op == "matches":  # a pattern from a task: time-limited (RegexTimeout ends the episode)
        found = bounded_search(
            str(expected), str(actual), ignore_case=match != "exact", what="checker 'matches'"
        )
        return found is not None
    a, e = _as_number(actual), _as_number(expected)
    if a is None or e is None:
        return False
    if op == "approx":
        return abs(a - e) <= (tolerance if tolerance is not None else 1e-6)
    return {"gt": a > e, "ge": a >= e, "lt": a < e, "le": a <= e}[op]


def _lookup(state: CheckState, path: str) -> Any:
    try:
        return state.get(path)
    except KeyError:
        return _MISSING


def _item_matches(item: Any, where: dict[str, Any]) -> bool:
    if not isinstance(item, dict):
        return False
    for key, cond in where.items():
        actual = item.get(key, _MISSING)
        if isinstance(cond, dict):
            ok = compare(
                actual,
                cond.get("op", "eq"),
                cond.get("value"),
                tolerance=cond.get("tolerance"),
                match=cond.get("match", "normalized"),
            )
        elif isinstance(cond, list):
            ok = (
                actual is not _MISSING
                and isinstance(actual, list)
                and sorted(map(normalize_text, actual)) == sorted(map(normalize_text, cond))
            )
        else:
            ok = compare(actual, "eq", cond)
        if not ok:
            return False
    return True


def evaluate(spec: dict[str, Any], state: CheckState) -> CheckResult:
    """Validate a checker spec, then evaluate it against ``state``.

    Raises ``pydantic.ValidationError`` for an invalid spec.
    """
    normalized = parse_checker(spec).model_dump(exclude_none=True)
    if normalized["kind"] != "all":
        res = _evaluate(normalized, state)
        return CheckResult(res.success, res.detail, int(res.success), 1)
    # every check of an `all` is evaluated (not only up to the first failure) to count them
    results = [_evaluate(sub, state) for sub in normalized["checks"]]
    passed = sum(r.success for r in results)
    failed = [r for r in results if not r.success]
    detail = failed[0].detail if failed else "all checks pass"
    return CheckResult(not failed, detail, passed, len(results))


def _evaluate(spec: dict[str, Any], state: CheckState) -> CheckResult:
    kind = spec["kind"]
    if kind == "file_exists":
        ok = state.file_exists(spec["path"])
        return CheckResult(ok, f"{spec['path']} {'exists' if ok else 'does not exist'}")
    if kind == "file_absent":
        ok = not state.file_exists(spec["path"])
        return CheckResult(ok, f"{spec['path']} {'is absent' if ok else 'still exists'}")
    if kind == "file_content":
        text = state.file_text(spec["path"])
        if text is None:
            return CheckResult(False, f"{spec['path']} does not exist")
        match = spec.get("match", "normalized")
        if spec.get("equals") is not None and not _equal(text, spec["equals"], match):
            return CheckResult(False, f"{spec['path']} does not equal the expected text")
        norm = (lambda v: str(v)) if match == "exact" else normalize_text
        if spec.get("starts_with") is not None and not norm(text).startswith(
            norm(spec["starts_with"])
        ):
            return CheckResult(False, f"{spec['path']} does not start with {spec['starts_with']!r}")
        if spec.get("ends_with") is not None and not norm(text).endswith(norm(spec["ends_with"])):
            return CheckResult(False, f"{spec['path']} does not end with {spec['ends_with']!r}")
        for needle in spec.get("contains") or []:
            if not compare(text, "contains", needle, match=match):
                return CheckResult(False, f"{spec['path']} lacks {needle!r}")
        for needle in spec.get("not_contains") or []:
            if compare(text, "contains", needle, match=match):
                return CheckResult(False, f"{spec['path']} contains {needle!r}")
        return CheckResult(True, f"{spec['path']} has the expected content")
    if kind == "archive":
        return _archive(spec, state)
    if kind == "state":
        actual = _lookup(state, spec["path"])
        ok = compare(
            actual,
            spec.get("op", "eq"),
            spec.get("value"),
            tolerance=spec.get("tolerance"),
            match=spec.get("match", "normalized"),
        )
        shown = "missing" if actual is _MISSING else repr(actual)
        return CheckResult(
            ok, f"{spec['path']} is {shown} ({spec.get('op', 'eq')} {spec.get('value')!r})"
        )
    if kind == "item":
        items = _lookup(state, spec["collection"])
        items = items if isinstance(items, list) else []
        n = sum(_item_matches(item, spec.get("where", {})) for item in items)
        if spec.get("count") is not None:
            ok = n == spec["count"]
        else:
            ok = (n > 0) == spec.get("present", True)
        return CheckResult(ok, f"{n} item(s) of {spec['collection']} match")
    if kind == "all":
        for sub in spec["checks"]:
            res = _evaluate(sub, state)
            if not res.success:
                return res
        return CheckResult(True, "all checks pass")
    if kind == "any":
        results = [_evaluate(sub, state) for sub in spec["checks"]]
        good = [r for r in results if r.success]
        return good[0] if good else CheckResult(False, "; ".join(r.detail for r in results))
    if kind == "not":
        res = _evaluate(spec["check"], state)
        return CheckResult(not res.success, f"not ({res.detail})")
    raise ValueError(f"unknown checker kind {kind!r}")


def member_path(entry: str) -> str:
    """An archive member's path as checkers compare it: '/' separated, no leading './'
    or '/', no trailing '/' ('' for the root)."""
    entry = entry.replace("\\", "/")
    while entry.startswith("./"):
        entry = entry[2:]
    return entry.strip("/")


def _archive(spec: dict[str, Any], state: CheckState) -> CheckResult:
    path = spec["path"]
    reader = getattr(state, "archive_entries", None)
    raw = reader(path) if reader is not None else None
    if raw is None:
        return CheckResult(False, f"{path} is not an archive this environment can read")
    exact = spec.get("match", "normalized") == "exact"
    key = (lambda v: member_path(str(v))) if exact else (lambda v: member_path(str(v)).casefold())
    files = [e for e in raw if not str(e).replace("\\", "/").endswith("/")]
    members = {key(e) for e in files}
    # Folder entries are implied by the members inside them.
    folders = {m.rsplit("/", i)[0] for m in members for i in range(1, m.count("/") + 1)}
    for want in spec["contains"]:
        if key(want) not in members:
            return CheckResult(False, f"{path} lacks {want!r} (holds {sorted(members)})")
    for unwanted in spec.get("not_contains") or []:
        if key(unwanted) in members or key(unwanted) in folders:
            return CheckResult(False, f"{path} holds {unwanted!r}")
    if spec.get("only"):
        extra = sorted(members - {key(w) for w in spec["contains"]})
        if extra:
            return CheckResult(False, f"{path} also holds {extra}")
    return CheckResult(True, f"{path} holds the expected members")


def apply_setup(ops: list[dict[str, Any]], state: DictState) -> None:
    """Apply a task's setup operations to an in-memory state."""
    for op in ops:
        kind = op["op"]
        if kind == "file":
            state.files[_norm_path(op["path"])] = op.get("content", "")
        elif kind == "folder":
            state.files.setdefault(_norm_path(op["path"]), None)
        elif kind in ("state", "item"):
            *parents, leaf = (op["path"] if kind == "state" else op["collection"]).split(".")
            node = state.state
            for part in parents:
                node = node.setdefault(part, {})
            if kind == "state":
                node[leaf] = op["value"]
            else:
                node.setdefault(leaf, []).append(dict(op["value"]))
        else:
            raise ValueError(f"unknown setup op {kind!r}")
