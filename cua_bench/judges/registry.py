"""Judges registered by name, built from ``key=value`` arguments.

A judge class declares its arguments as :class:`Param` objects (a name, a type, a
default, a range); a name may hold one placeholder, ``<os>`` (an OS name) or ``<app>``
(an app id), for keys like ``e_plus.macos`` or ``e_minus.app.notes``. :func:`make_judge`
parses every ``key=value`` string against them: an unknown key, a key given twice or a
value of the wrong type or range is refused with a :class:`JudgeArgError` that names the
key (the CLI reports it in one line, exit 2). The class is then built as ``cls(values)``
with every parsed value (defaults filled in) in a dict.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from typing import Any, TypeVar

from cua_bench.errors import CuaBenchError
from cua_bench.judges.base import Judge
from cua_bench.schema import OS_NAMES


class JudgeArgError(CuaBenchError):
    """A judge name or argument is unknown, or a value is of the wrong type or range."""


@dataclass(frozen=True)
class Param:
    """One judge argument: ``type`` is float, int, bool or str; ``lo`` / ``hi`` bound
    numbers (inclusive)."""

    name: str
    type: type
    default: Any = None
    help: str = ""
    lo: float | None = None
    hi: float | None = None

    def pattern(self) -> re.Pattern[str]:
        """Regex of the keys this parameter accepts."""
        text = re.escape(self.name)
        text = text.replace(re.escape("<os>"), "(?:" + "|".join(OS_NAMES) + ")")
        text = text.replace(re.escape("<app>"), "[a-z0-9_]+")
        return re.compile(text + r"\Z")

    def parse(self, key: str, raw: str) -> Any:
        """The typed value of ``key=raw``, or a JudgeArgError naming the key."""
        raw = raw.strip()
        if self.type is bool:
            low = raw.lower()
            if low in ("true", "1", "yes", "on"):
                return True
            if low in ("false", "0", "no", "off"):
                return False
            raise JudgeArgError(f"judge argument {key}: {raw!r} is not true or false")
        if self.type in (int, float):
            try:
                value = self.type(raw)
            except ValueError:
                kind = "an integer" if self.type is int else "a number"
                raise JudgeArgError(f"judge argument {key}: {raw!r} is not {kind}") from None
            if value != value or (self.lo is not None and value < self.lo):  # NaN too
                raise JudgeArgError(f"judge argument {key}: {raw} is below {self.lo}")
            if self.hi is not None and value > self.hi:
                raise JudgeArgError(f"judge argument {key}: {raw} is above {self.hi}")
            return value
        return raw


_JUDGES: dict[str, type] = {}

J = TypeVar("J", bound=type)


def register_judge(name: str) -> Callable[[J], J]:
    """Class decorator: make a judge class buildable as ``--judge NAME``. The class has
    ``params: tuple[Param, ...]`` and ``__init__(self, args: dict[str, Any])``."""

    def wrap(cls: J) -> J:
        if name in _JUDGES and _JUDGES[name] is not cls:
            raise ValueError(f"judge {name!r} is registered twice")
        cls.name = name
        _JUDGES[name] = cls
        return cls

    return wrap


def judge_names() -> list[str]:
    """Names of the registered judges (the built-in ones register themselves when
    ``cua_bench.judges`` is imported, as it is before this module)."""
    return sorted(_JUDGES)


def split_args(pairs: Iterable[str]) -> dict[str, str]:
    """``['a=1', 'b=x']`` -> {'a': '1', 'b': 'x'}; a pair without '=' or a repeated key
    is refused."""
    out: dict[str, str] = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        key = key.strip()
        if not sep or not key:
            raise JudgeArgError(f"judge argument {pair!r}: expected KEY=VALUE")
        if key in out:
            raise JudgeArgError(f"judge argument {key}: given twice")
        out[key] = value
    return out


def parse_args(params: Iterable[Param], raw: Mapping[str, str]) -> dict[str, Any]:
    """Typed values of ``raw`` against ``params``, defaults of plain names filled in."""
    params = list(params)
    values = {p.name: p.default for p in params if "<" not in p.name}
    for key, text in raw.items():
        param = next((p for p in params if p.pattern().match(key)), None)
        if param is None:
            known = ", ".join(p.name for p in params)
            raise JudgeArgError(f"unknown judge argument {key!r}; known: {known}")
        values[key] = param.parse(key, text)
    return values


def make_judge(
    name: str,
    args: Iterable[str] | Mapping[str, str] = (),
    *,
    seed: int | None = None,
    device: str | None = None,
    dtype: str | None = None,
) -> Judge:
    """Build the judge registered as ``name`` from ``key=value`` strings (or a mapping).

    ``seed``, ``device`` and ``dtype`` (the CLI's ``--seed``, ``--device``, ``--dtype``)
    set the argument of that name of judges that have one; a judge without it refuses
    the option, and giving it both ways with different values is refused.
    """
    if name not in _JUDGES:
        raise JudgeArgError(f"unknown judge {name!r}; registered: {', '.join(sorted(_JUDGES))}")
    cls = _JUDGES[name]
    raw = dict(args) if isinstance(args, Mapping) else split_args(args)
    values = parse_args(cls.params, raw)
    for key, given in (("seed", seed), ("device", device), ("dtype", dtype)):
        if given is None:
            continue
        if key not in values:
            raise JudgeArgError(f"judge {name!r} takes no {key}")
        if key in raw and values[key] != given:
            raise JudgeArgError(f"judge argument {key}={raw[key]} conflicts with --{key} {given}")
        values[key] = given
    return cls(values)
