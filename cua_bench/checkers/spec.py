"""Declarative success specs ("checkers") that environments evaluate against their state.

A checker is plain JSON data stored on the task, so any environment (the simulated
desktop, a real X11 desktop, an adapter) can evaluate it without running task code.
Kinds:

- ``file_exists`` / ``file_absent``: ``path`` ('~/Documents/a.txt', '/tmp/x', or
  'trash:a.txt' for an item in the Trash / Recycle Bin);
- ``file_content``: ``path`` and any of ``equals``, ``starts_with``, ``ends_with``,
  ``contains``, ``not_contains`` (the last two take one text or a list);
- ``archive``: the archive (zip, 7z, tar...) at ``path`` holds every member path of
  ``contains`` ('Receipts/notes.txt'; relative to the archive root, '/' separated) and
  none of ``not_contains``; ``only: true`` allows no other file members (folder entries
  do not count);
- ``state``: a value in the app or system state at a dotted ``path``
  ('system.appearance.theme', 'calculator.display') compared with ``op`` to ``value``;
- ``item``: an item of a list in the state (``collection``, e.g. 'contacts.people')
  whose fields match ``where``; ``present: false`` asks that none match, ``count`` that
  exactly that many match;
- ``all`` / ``any`` / ``not``: combinations.

String comparisons are case- and whitespace-insensitive unless ``match: exact``.
"""

from __future__ import annotations

import re
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, TypeAdapter, field_validator

STATE_PATH = re.compile(r"^[a-z][a-z0-9_]*(\.[a-z0-9_]+)+$")
FILE_PATH = re.compile(r"^(~/|/|trash:).+")

Op = Literal[
    "eq", "ne", "contains", "not_contains", "in", "gt", "ge", "lt", "le", "approx", "matches"
]


class _Spec(BaseModel):
    model_config = ConfigDict(extra="forbid")


def _check_file_path(value: str) -> str:
    if not FILE_PATH.match(value):
        raise ValueError(f"path {value!r} must start with '~/', '/' or 'trash:'")
    return value


def _texts(value: Any) -> Any:
    """One text or a list of them, as a list of texts (None stays None)."""
    if value is None:
        return None
    return [_text(v) for v in (value if isinstance(value, list) else [value])]


def _check_state_path(value: str) -> str:
    if not STATE_PATH.match(value):
        raise ValueError(
            f"state path {value!r} must look like 'namespace.key[.key...]' in lower case"
        )
    return value


def _text(value: Any) -> Any:
    """File text is compared as text: a number filled in from a slot becomes its digits."""
    if isinstance(value, bool):
        return value
    if isinstance(value, int | float):
        return str(int(value)) if float(value).is_integer() else str(value)
    return value


class FileExists(_Spec):
    kind: Literal["file_exists"]
    path: str
    _path = field_validator("path")(_check_file_path)


class FileAbsent(_Spec):
    kind: Literal["file_absent"]
    path: str
    _path = field_validator("path")(_check_file_path)


class FileContent(_Spec):
    kind: Literal["file_content"]
    path: str
    equals: str | None = None
    starts_with: str | None = None
    ends_with: str | None = None
    contains: list[str] | None = None
    not_contains: list[str] | None = None
    match: Literal["normalized", "exact"] = "normalized"
    _path = field_validator("path")(_check_file_path)

    _one_or_many = field_validator("contains", "not_contains", mode="before")(_texts)

    @field_validator("equals", "starts_with", "ends_with", mode="before")
    @classmethod
    def _as_text(cls, value: Any) -> Any:
        return None if value is None else _text(value)

    def model_post_init(self, _ctx: Any) -> None:
        given = (self.equals, self.starts_with, self.ends_with, self.contains, self.not_contains)
        if all(v is None or v == [] for v in given):
            raise ValueError(
                "file_content needs equals, starts_with, ends_with, contains or not_contains"
            )


class ArchiveCheck(_Spec):
    kind: Literal["archive"]
    path: str
    contains: list[str] = Field(min_length=1)
    not_contains: list[str] | None = None
    only: bool = False
    match: Literal["normalized", "exact"] = "normalized"
    _path = field_validator("path")(_check_file_path)

    _one_or_many = field_validator("contains", "not_contains", mode="before")(_texts)


Scalar = str | int | float | bool | None


class Condition(_Spec):
    """A comparison: ``{op: gt, value: 3}``; a bare value in ``where`` means ``eq``."""

    op: Op = "eq"
    value: Any = None
    tolerance: float | None = None
    match: Literal["normalized", "exact"] = "normalized"


class StateCheck(_Spec):
    kind: Literal["state"]
    path: str
    op: Op = "eq"
    value: Any = None
    tolerance: float | None = None
    match: Literal["normalized", "exact"] = "normalized"
    _path = field_validator("path")(_check_state_path)


class ItemCheck(_Spec):
    kind: Literal["item"]
    collection: str
    where: dict[str, Condition | Scalar | list[Scalar]] = Field(default_factory=dict)
    present: bool = True
    count: int | None = None
    _collection = field_validator("collection")(_check_state_path)

    @field_validator("where", mode="before")
    @classmethod
    def _conditions(cls, value: Any) -> Any:
        if not isinstance(value, dict):
            return value
        return {k: Condition(**v) if isinstance(v, dict) else v for k, v in value.items()}


class AllOf(_Spec):
    kind: Literal["all"]
    checks: list[CheckerSpec] = Field(min_length=1)


class AnyOf(_Spec):
    kind: Literal["any"]
    checks: list[CheckerSpec] = Field(min_length=1)


class Not(_Spec):
    kind: Literal["not"]
    check: CheckerSpec


CheckerSpec = Annotated[
    FileExists
    | FileAbsent
    | FileContent
    | ArchiveCheck
    | StateCheck
    | ItemCheck
    | AllOf
    | AnyOf
    | Not,
    Field(discriminator="kind"),
]
for _model in (AllOf, AnyOf, Not):
    _model.model_rebuild()

CHECKER_KINDS = (
    "file_exists",
    "file_absent",
    "file_content",
    "archive",
    "state",
    "item",
    "all",
    "any",
    "not",
)
_ADAPTER: TypeAdapter[Any] = TypeAdapter(CheckerSpec)


def parse_checker(spec: Any) -> Any:
    """Validate a checker spec (a dict); raises ``pydantic.ValidationError`` when invalid."""
    return _ADAPTER.validate_python(spec)


def state_paths(spec: dict[str, Any]) -> list[str]:
    """Every state path and collection a checker reads (to document and check namespaces)."""
    kind = spec.get("kind")
    if kind == "state":
        return [spec["path"]]
    if kind == "item":
        return [spec["collection"]]
    if kind in ("all", "any"):
        return [p for c in spec["checks"] for p in state_paths(c)]
    if kind == "not":
        return state_paths(spec["check"])
    return []
