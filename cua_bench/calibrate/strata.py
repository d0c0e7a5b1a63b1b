"""Strata: the groups whose error rates are estimated (``--by os,app`` and the like).

A stratum is named by its path of values: ``all`` (every episode), ``macos``, then
``macos/notes``. Each level's strata are shrunk toward their parent (app toward OS, OS
toward all), and a stratum unusable for correction falls back to its parent.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from cua_bench.errors import CuaBenchError

BY_KEYS = ("os", "app", "category", "template", "visible")
"""What ``--by`` may name, in any order of up to two levels."""
_COLUMN = {
    "os": "os",
    "app": "app",
    "category": "category",
    "template": "template_id",
    "visible": "success_visible",
}
ROOT = "all"


def parse_by(text: str) -> tuple[str, ...]:
    """``os,app`` -> ('os', 'app'); refuses unknown or repeated keys and more than two."""
    keys = tuple(k.strip() for k in text.split(",") if k.strip())
    if not keys:
        raise CuaBenchError(f"--by {text!r}: name at least one of {', '.join(BY_KEYS)}")
    bad = [k for k in keys if k not in BY_KEYS]
    if bad:
        raise CuaBenchError(
            f"--by {text!r}: unknown key {bad[0]!r}; choose from {', '.join(BY_KEYS)}"
        )
    if len(set(keys)) != len(keys) or len(keys) > 2:
        raise CuaBenchError(f"--by {text!r}: give one or two different keys, e.g. os or os,app")
    return keys


def parent_of(name: str) -> str | None:
    """``macos/notes`` -> ``macos`` -> ``all`` -> None."""
    if name == ROOT:
        return None
    return name.rsplit("/", 1)[0] if "/" in name else ROOT


def stratum_codes(
    columns: dict[str, np.ndarray], by: Sequence[str]
) -> list[tuple[list[str], np.ndarray]]:
    """Per level (0: all, then one per key), the stratum names and each row's index into
    them (integer codes: grouping strings once, not per level)."""
    n = len(next(iter(columns.values())))
    levels: list[tuple[list[str], np.ndarray]] = [([ROOT], np.zeros(n, dtype=np.int64))]
    names: list[str] = [""]
    code = np.zeros(n, dtype=np.int64)
    for depth, key in enumerate(by):
        values, inverse = np.unique(columns[_COLUMN[key]].astype(str), return_inverse=True)
        values = ["none" if v == "" else str(v) for v in values]
        combined, code = np.unique(code * len(values) + inverse.ravel(), return_inverse=True)
        parent, child = np.divmod(combined, len(values))
        names = [
            values[c] if depth == 0 else f"{names[p]}/{values[c]}"
            for p, c in zip(parent, child, strict=True)
        ]
        code = code.ravel()
        levels.append((names, code))
    return levels


def stratum_name(by: Sequence[str], values: dict[str, str | None], depth: int) -> str:
    """The stratum name of one episode at ``depth`` (0: all) from its field values."""
    if depth == 0:
        return ROOT
    parts = []
    for key in by[:depth]:
        value = values.get(key)
        if key == "visible":
            value = {True: "visible", False: "hidden", None: "unknown"}.get(value, value)  # type: ignore[call-overload]
        parts.append("none" if value in (None, "") else str(value))
    return "/".join(parts)
