"""Task catalogs: the data under ``tasks/`` and its validation on load.

Layout of a catalog directory::

    apps.yaml             the app rows (id, row, category, names per OS)
    os_terms.yaml         wording that differs by OS ({os.mod}, {os.trash}, ...)
    wording_lint.yaml     patterns that must not appear in an OS's instructions
    pools/*.yaml          shared value pools (people, file names, cities, ...)
    templates/<app>.yaml  the templates of one app (and its own pools)

Every problem is reported as a :class:`~cua_bench.errors.CatalogError` naming the file,
the app, the template and what is wrong.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from cua_bench.bounded_regex import compile_pattern
from cua_bench.errors import CatalogError
from cua_bench.tasks.render import (
    RenderError,
    expression_names,
    is_per_os,
    parse_expression,
    per_os_covers_all,
    placeholders,
)
from cua_bench.tasks.yaml_cache import load_cached
from cua_bench.vocabulary import GENERATED_OSES

ID_PATTERN = r"^[a-z][a-z0-9_]*$"
MAX_PER_TEMPLATE = 6
_SAFE_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class OsNames(_Strict):
    """A name on each of the three generated OSes."""

    macos: str
    windows: str
    linux: str


class AppRow(_Strict):
    """One app row: the same role on each OS (TextEdit / Notepad / GNOME Text Editor)."""

    id: str = Field(pattern=ID_PATTERN)
    row: int = Field(ge=1)
    category: str = Field(pattern=ID_PATTERN)
    names: OsNames
    linux_package: str | None = None
    aliases: list[str] = Field(default_factory=list)


class AppsFile(_Strict):
    apps: list[AppRow] = Field(min_length=1)


class IntRange(_Strict):
    min: int
    max: int
    step: int = Field(default=1, ge=1)

    @model_validator(mode="after")
    def _ordered(self) -> IntRange:
        if self.max < self.min:
            raise ValueError(f"range max {self.max} is below min {self.min}")
        return self


class Slot(_Strict):
    """Where a slot's values come from: exactly one of values, pool, range, derive."""

    values: list[Any] | None = None
    pool: str | None = None
    range: IntRange | None = None
    derive: str | None = None
    hidden: bool = False
    """A hidden slot fills only the setup or checker (the text of a file the task
    presupposes); the instruction need not mention it. Tasks differ by their visible
    slots; hidden values are drawn for each."""

    @model_validator(mode="before")
    @classmethod
    def _shorthand(cls, data: Any) -> Any:
        return {"values": data} if isinstance(data, list) else data

    @model_validator(mode="after")
    def _one_source(self) -> Slot:
        given = [k for k in ("values", "pool", "range", "derive") if getattr(self, k) is not None]
        if len(given) != 1:
            raise ValueError(
                f"a slot needs exactly one of values, pool, range, derive (got {given or 'none'})"
            )
        if self.values is not None and not self.values:
            raise ValueError("values must not be empty")
        if self.hidden and self.derive is not None:
            raise ValueError("a derived slot cannot be hidden (it is never sampled)")
        return self

    @property
    def sampled(self) -> bool:
        return self.derive is None


Phrasing = str | dict[str, str]


class Template(_Strict):
    """One task template: phrasings, slots, constraints and the success checker."""

    id: str = Field(pattern=ID_PATTERN)
    text: list[Phrasing] = Field(min_length=1)
    slots: dict[str, Slot] = Field(default_factory=dict)
    distinct: list[list[str]] = Field(default_factory=list)
    require: list[str] = Field(default_factory=list)
    checker: dict[str, Any] | None = None
    setup: list[dict[str, Any]] | None = None
    max_tasks: int = Field(default=MAX_PER_TEMPLATE, ge=1, le=MAX_PER_TEMPLATE)
    revision: int = Field(default=1, ge=1)
    """Bumped when the template's text, setup or checker changes in a way that changes
    what its tasks mean: the revision enters the logical task id (from 2 on), so a
    changed task gets a new id while every unchanged task keeps its own."""

    @field_validator("text", mode="before")
    @classmethod
    def _one_phrasing(cls, value: Any) -> Any:
        return [value] if isinstance(value, str | dict) else value


class TemplatesFile(_Strict):
    app: str = Field(pattern=ID_PATTERN)
    pools: dict[str, list[Any]] = Field(default_factory=dict)
    templates: list[Template] = Field(min_length=1)


class PoolsFile(_Strict):
    pools: dict[str, list[Any]]


class OsTermsFile(_Strict):
    terms: dict[str, OsNames]


class LintRule(_Strict):
    """A pattern that must not appear in instructions for the listed OSes."""

    id: str
    os: list[str]
    pattern: str
    message: str
    ignore_case: bool = False

    @field_validator("os", mode="before")
    @classmethod
    def _one_os(cls, value: Any) -> Any:
        return [value] if isinstance(value, str) else value

    @field_validator("os")
    @classmethod
    def _known_os(cls, value: list[str]) -> list[str]:
        bad = [o for o in value if o not in GENERATED_OSES]
        if bad:
            raise ValueError(f"unknown OS {bad}; use {list(GENERATED_OSES)}")
        return value

    @field_validator("pattern")
    @classmethod
    def _compiles(cls, value: str) -> str:
        compile_pattern(value)  # ValueError naming the pattern
        return value


class LintFile(_Strict):
    rules: list[LintRule]


@dataclass
class AppCatalog:
    """One app's row, its templates and the pools its templates can draw from."""

    row: AppRow
    file: Path
    templates: list[Template]
    pools: dict[str, list[Any]]

    def template(self, template_id: str) -> Template:
        for t in self.templates:
            if t.id == template_id:
                return t
        raise CatalogError(
            f"unknown template {template_id!r}{suggest(template_id, [t.id for t in self.templates])}",
            file=self.file,
            app=self.row.id,
        )


@dataclass
class Catalog:
    """A loaded, statically validated catalog directory."""

    root: Path
    apps: dict[str, AppRow]
    app_catalogs: dict[str, AppCatalog]
    os_terms: dict[str, OsNames]
    lint_rules: list[LintRule]
    shared_pools: dict[str, list[Any]] = field(default_factory=dict)

    def app(self, app_id: str) -> AppCatalog:
        """The catalog of one app; an unknown id gets a "did you mean" suggestion."""
        if app_id in self.app_catalogs:
            return self.app_catalogs[app_id]
        by_alias = {a: row.id for row in self.apps.values() for a in row.aliases}
        if app_id in by_alias and by_alias[app_id] in self.app_catalogs:
            return self.app_catalogs[by_alias[app_id]]
        if app_id in self.apps:
            raise CatalogError(
                f"app {app_id!r} has no templates file", file=self.root / "templates"
            )
        raise CatalogError(
            f"unknown app {app_id!r}{suggest(app_id, list(self.apps) + list(by_alias))}"
        )

    def app_ids(self) -> list[str]:
        """App ids with templates, in row order."""
        return [a for a in self.apps if a in self.app_catalogs]


def suggest(word: str, options: Iterable[str]) -> str:
    """'; did you mean 'x'?' when a close match exists, else ''."""
    close = difflib.get_close_matches(word, list(options), n=3, cutoff=0.5)
    if not close:
        return ""
    return "; did you mean " + " or ".join(repr(c) for c in close) + "?"


# ----------------------------------------------------------------------- loading


def _read_yaml(path: Path) -> Any:
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise CatalogError("file not found", file=path) from None
    except (OSError, UnicodeDecodeError) as err:
        raise CatalogError(f"cannot read: {err}", file=path) from None
    try:
        return load_cached(text, lambda t: yaml.load(t, Loader=_SAFE_LOADER))
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark
        where = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        raise CatalogError(f"invalid YAML: {where}{err.problem}", file=path) from None
    except yaml.YAMLError as err:
        raise CatalogError(f"invalid YAML: {err}", file=path) from None


def _validation_problem(err: ValidationError) -> str:
    first = err.errors()[0]
    loc = ".".join(str(p) for p in first["loc"] if not str(p).startswith("function-"))
    msg = first["msg"].removeprefix("Value error, ")
    more = f" (and {err.error_count() - 1} more)" if err.error_count() > 1 else ""
    return f"{loc}: {msg}{more}" if loc else f"{msg}{more}"


def _parse(model: type[BaseModel], data: Any, path: Path, *, app: str | None = None) -> Any:
    try:
        return model.model_validate(data)
    except ValidationError as err:
        template = _template_of(err, data)
        problem = _validation_problem(err)
        if template:
            problem = re.sub(r"^templates\.\d+\.?", "", problem).lstrip(": ") or problem
        raise CatalogError(problem, file=path, app=app, template=template) from None


def _template_of(err: ValidationError, data: Any) -> str | None:
    loc = err.errors()[0]["loc"]
    if len(loc) >= 2 and loc[0] == "templates" and isinstance(loc[1], int):
        try:
            return str(data["templates"][loc[1]].get("id") or f"#{loc[1] + 1}")
        except (KeyError, IndexError, TypeError, AttributeError):
            return f"#{loc[1] + 1}"
    return None


def load_apps(root: str | Path) -> dict[str, AppRow]:
    """Only the app rows of a catalog (``apps.yaml``), by id."""
    path = Path(root) / "apps.yaml"
    return {row.id: row for row in _parse(AppsFile, _read_yaml(path), path).apps}


def catalog_overview(root: str | Path) -> list[tuple[AppRow, int]]:
    """Each app row of the catalog at ``root`` with its templates file's number of
    templates, in row order: what ``tasks list`` shows. The templates are counted, not
    validated (:func:`load_catalog` and ``tasks validate`` do that), so it answers at
    once; an unreadable or malformed file is still a :class:`CatalogError`."""
    root = Path(root)
    if not root.is_dir():
        raise CatalogError("catalog directory not found", file=root)
    apps = load_apps(root)
    counts: dict[str, int] = {}
    for path in sorted((root / "templates").glob("*.yaml")):
        raw = _read_yaml(path)
        templates = raw.get("templates") if isinstance(raw, dict) else None
        if not isinstance(templates, list):
            raise CatalogError("expected a mapping with a 'templates' list", file=path)
        counts[path.stem] = len(templates)
    rows = sorted((row for row in apps.values() if row.id in counts), key=lambda r: r.row)
    return [(row, counts[row.id]) for row in rows]


def load_catalog(root: str | Path) -> Catalog:
    """Load and statically validate the catalog directory ``root``."""
    root = Path(root)
    if not root.is_dir():
        raise CatalogError("catalog directory not found", file=root)
    apps_file = _parse(AppsFile, _read_yaml(root / "apps.yaml"), root / "apps.yaml")
    apps: dict[str, AppRow] = {}
    for row in sorted(apps_file.apps, key=lambda r: r.row):
        if row.id in apps:
            raise CatalogError(f"app id {row.id!r} appears twice", file=root / "apps.yaml")
        apps[row.id] = row
    rows = [r.row for r in apps.values()]
    if len(set(rows)) != len(rows):
        raise CatalogError("two apps share a row number", file=root / "apps.yaml")

    terms = _parse(OsTermsFile, _read_yaml(root / "os_terms.yaml"), root / "os_terms.yaml").terms
    lint_path = root / "wording_lint.yaml"
    lint = _parse(LintFile, _read_yaml(lint_path), lint_path).rules if lint_path.exists() else []

    shared: dict[str, list[Any]] = {}
    for path in sorted((root / "pools").glob("*.yaml")):
        for name, values in _parse(PoolsFile, _read_yaml(path), path).pools.items():
            if name in shared:
                raise CatalogError(f"pool {name!r} is defined in two pool files", file=path)
            _check_pool(name, values, path)
            shared[name] = values

    app_catalogs: dict[str, AppCatalog] = {}
    for path in sorted((root / "templates").glob("*.yaml")):
        raw = _read_yaml(path)
        app_id = raw.get("app") if isinstance(raw, dict) else None
        parsed = _parse(TemplatesFile, raw, path, app=app_id if isinstance(app_id, str) else None)
        if parsed.app not in apps:
            raise CatalogError(
                f"app {parsed.app!r} is not in apps.yaml{suggest(parsed.app, apps)}", file=path
            )
        if parsed.app in app_catalogs:
            raise CatalogError(f"app {parsed.app!r} has two templates files", file=path)
        if path.stem != parsed.app:
            raise CatalogError(f"file name must be {parsed.app}.yaml", file=path, app=parsed.app)
        pools = dict(shared)
        for name, values in parsed.pools.items():
            if name in shared:
                raise CatalogError(
                    f"local pool {name!r} shadows a shared pool", file=path, app=parsed.app
                )
            _check_pool(name, values, path, app=parsed.app)
            pools[name] = values
        cat = AppCatalog(
            row=apps[parsed.app], file=path, templates=list(parsed.templates), pools=pools
        )
        _check_templates(cat, terms, set(apps))
        app_catalogs[parsed.app] = cat
    return Catalog(
        root=root,
        apps=apps,
        app_catalogs=app_catalogs,
        os_terms=terms,
        lint_rules=lint,
        shared_pools=shared,
    )


def _check_pool(name: str, values: list[Any], path: Path, app: str | None = None) -> None:
    if not re.match(ID_PATTERN, name):
        raise CatalogError(f"pool name {name!r} must match {ID_PATTERN}", file=path, app=app)
    if not values:
        raise CatalogError(f"pool {name!r} is empty", file=path, app=app)
    seen: set[str] = set()
    for value in values:
        key = repr(value)
        if key in seen:
            raise CatalogError(f"pool {name!r} lists {value!r} twice", file=path, app=app)
        seen.add(key)


def _check_templates(cat: AppCatalog, terms: dict[str, OsNames], app_ids: set[str]) -> None:
    seen: set[str] = set()
    for t in cat.templates:
        if t.id in seen:
            raise CatalogError(
                "template id appears twice", file=cat.file, app=cat.row.id, template=t.id
            )
        seen.add(t.id)
        try:
            _check_template(t, cat.pools, terms, app_ids)
        except (RenderError, ValueError) as err:
            raise CatalogError(str(err), file=cat.file, app=cat.row.id, template=t.id) from None


def _check_template(
    t: Template, pools: dict[str, list[Any]], terms: dict[str, OsNames], app_ids: set[str]
) -> None:
    known: list[str] = []
    for name, slot in t.slots.items():
        if not re.match(ID_PATTERN, name) or name in ("app", "apps", "os"):
            raise ValueError(f"slot name {name!r} is reserved or not lower_snake_case")
        if slot.pool is not None and slot.pool not in pools:
            raise ValueError(
                f"slot {name!r}: unknown pool {slot.pool!r}{suggest(slot.pool, pools)}"
            )
        if slot.derive is not None:
            missing = expression_names(parse_expression(slot.derive)) - set(known)
            if missing:
                raise ValueError(
                    f"slot {name!r}: derive refers to {sorted(missing)}, not slots defined above it"
                )
        known.append(name)
    # Slots every phrasing must mention: the sampled, visible ones with more than one
    # value. A one-value slot (often a per-OS noun) is a constant, like an OS term.
    sampled = {
        n for n, s in t.slots.items() if s.sampled and not s.hidden and _domain_size(s, pools) > 1
    }
    for group in t.distinct:
        unknown = set(group) - set(t.slots)
        if unknown or len(group) < 2:
            raise ValueError(
                f"distinct group {group} must name two or more slots ({sorted(unknown)} unknown)"
            )
    for expr in t.require:
        missing = expression_names(parse_expression(expr)) - set(t.slots)
        if missing:
            raise ValueError(f"require {expr!r} refers to unknown slots {sorted(missing)}")

    def check_names(text: str, where: str) -> set[str]:
        used = set()
        for name in placeholders(text):
            head, *rest = name.split(".")
            if head == "app" and not rest:
                continue
            if head == "apps":
                if len(rest) != 1 or rest[0] not in app_ids:
                    raise ValueError(
                        f"{where}: {{{name}}} names no app{suggest('.'.join(rest), app_ids)}"
                    )
                continue
            if head == "os":
                if len(rest) != 1 or rest[0] not in terms:
                    raise ValueError(
                        f"{where}: {{{name}}} is not an OS term{suggest('.'.join(rest), terms)}"
                    )
                continue
            if head not in t.slots:
                raise ValueError(
                    f"{where}: placeholder {{{name}}} matches no slot{suggest(head, t.slots)}"
                )
            used.add(head)
        return used

    for i, phrasing in enumerate(t.text):
        variants: dict[str, str]
        if isinstance(phrasing, dict):
            if not (
                set(phrasing) <= {"macos", "windows", "linux", "default"}
            ) or not per_os_covers_all(phrasing):
                raise ValueError(
                    f"text #{i + 1}: a per-OS phrasing needs macos, windows and linux (or default)"
                )
            variants = phrasing
        else:
            variants = {"default": phrasing}
        for os_key, text in variants.items():
            where = f"text #{i + 1}" + (f" ({os_key})" if os_key != "default" else "")
            used = _through_derived(t, check_names(text, where))
            unused = sampled - used
            if unused:
                raise ValueError(
                    f"{where} does not mention slot(s) {sorted(unused)}; every phrasing must"
                )
    used_in_specs: set[str] = set()
    if t.setup is not None:
        _walk_strings(t.setup, lambda s: used_in_specs.update(check_names(s, "setup")))
    if t.checker is not None:
        _walk_strings(t.checker, lambda s: used_in_specs.update(check_names(s, "checker")))
    # A slot feeds the specs directly or through a derived slot that does.
    for name in reversed(list(t.slots)):
        slot = t.slots[name]
        if slot.derive is not None and name in used_in_specs:
            used_in_specs |= expression_names(parse_expression(slot.derive))
    for name, slot in t.slots.items():
        if slot.hidden and name not in used_in_specs:
            raise ValueError(f"hidden slot {name!r} is used by neither the setup nor the checker")
    for name, slot in t.slots.items():
        for value in slot.values or []:
            if is_per_os(value) and not per_os_covers_all(value):
                raise ValueError(
                    f"slot {name!r}: per-OS value {value!r} needs macos, windows, linux or default"
                )


def _through_derived(t: Template, used: set[str]) -> set[str]:
    """``used`` plus the slots that used derived slots are computed from: a phrasing that
    says ``{subject}``, derived from a ``mail`` record, mentions that record."""
    used = set(used)
    for name in reversed(list(t.slots)):
        slot = t.slots[name]
        if slot.derive is not None and name in used:
            used |= expression_names(parse_expression(slot.derive))
    return used


def _domain_size(slot: Slot, pools: dict[str, list[Any]]) -> int:
    if slot.values is not None:
        return len(slot.values)
    if slot.pool is not None:
        return len(pools.get(slot.pool, []))
    if slot.range is not None:
        return len(range(slot.range.min, slot.range.max + 1, slot.range.step))
    return 0


def _walk_strings(value: Any, fn: Any) -> None:
    if isinstance(value, str):
        fn(value)
    elif isinstance(value, dict):
        for v in value.values():
            _walk_strings(v, fn)
    elif isinstance(value, list):
        for v in value:
            _walk_strings(v, fn)
