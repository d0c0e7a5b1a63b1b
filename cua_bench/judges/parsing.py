"""Turn a judge model's reply into yes / no / abstain, never evaluating any of it.

The prompt asks for strict JSON ``{"completed": 0 or 1, "reason": "..."}``. Models wrap
it in code fences or prose, so :func:`parse_verdict` tries, in order:

1. ``json``: the first balanced ``{...}`` in the text that ``json.loads`` reads as an
   object with a ``completed`` key holding 0/1, true/false, "0"/"1" or "yes"/"no"
   (also nested one level down, e.g. ``{"result": {"completed": 1}}``);
2. ``fallback``: a tolerant regex for ``completed`` followed by ``:`` or ``=`` and such
   a value (``completed: 1``, ``'completed': True``, ``**Completed**: yes``), but not
   the answer format echoed back (``"completed": 0 or 1``);
3. ``none``: an abstention (the paper counts unparseable output as not done; how an
   abstention counts is the judge identity's ``abstain_as``).
"""

from __future__ import annotations

import json
import re
from collections.abc import Iterator
from dataclasses import dataclass
from typing import Any, Literal

MAX_SCAN = 8_000
"""Characters of a reply that are searched (a judge reply is a few hundred)."""
MAX_STARTS = 64
"""Opening braces tried as the start of an object (bounds the work on garbage)."""

_TRUE = {"1", "true", "yes"}
_FALSE = {"0", "false", "no"}
_REASON_KEYS = ("reason", "justification", "explanation", "rationale")

_FALLBACK = re.compile(
    r"""(?<![a-z0-9_])["'*`]*completed["'*`]*\s*[:=]\s*["'*`]*"""
    r"""(1(?:\.0+)?|0(?:\.0+)?|true|false|yes|no)(?![a-z0-9_.])"""
    # "0 or 1", "0/1": the answer format echoed back, not an answer
    r"""(?!["'*`]*\s*(?:or\b|/|\|))""",
    re.IGNORECASE,
)
_FALLBACK_REASON = re.compile(
    r"""(?<![a-z0-9_])["']?(?:reason|justification)["']?\s*[:=]\s*"((?:[^"\\]|\\.)*)\"""",
    re.IGNORECASE,
)


@dataclass(frozen=True)
class ParsedVerdict:
    """A parsed reply: the verdict, the model's reason if found, and which rule read it."""

    verdict: Literal["yes", "no", "abstain"]
    reason: str | None
    how: Literal["json", "fallback", "none"]


def _as_verdict(value: Any) -> Literal["yes", "no"] | None:
    """yes / no for an accepted ``completed`` value, None for anything else."""
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, (int, float)):
        return "yes" if value == 1 else "no" if value == 0 else None
    if isinstance(value, str):
        low = value.strip().lower()
        return "yes" if low in _TRUE else "no" if low in _FALSE else None
    return None


def balanced_objects(text: str) -> Iterator[str]:
    """Every balanced ``{...}`` substring, by start position; braces inside JSON strings
    do not count."""
    start, tried = text.find("{"), 0
    while start != -1 and tried < MAX_STARTS:
        tried += 1
        depth, in_string, escaped = 0, False, False
        for end in range(start, len(text)):
            char = text[end]
            if in_string:
                if escaped:
                    escaped = False
                elif char == "\\":
                    escaped = True
                elif char == '"':
                    in_string = False
            elif char == '"':
                in_string = True
            elif char == "{":
                depth += 1
            elif char == "}":
                depth -= 1
                if depth == 0:
                    yield text[start : end + 1]
                    break
        start = text.find("{", start + 1)


def _completed_of(obj: dict[str, Any]) -> tuple[Any, dict[str, Any]] | None:
    """(the completed value, the object holding it), case-insensitive key, at the top
    level or one level down."""
    for holder in [obj, *(v for v in obj.values() if isinstance(v, dict))]:
        for key, value in holder.items():
            if isinstance(key, str) and key.strip().lower() == "completed":
                return value, holder
    return None


def _reason_of(holder: dict[str, Any]) -> str | None:
    for key, value in holder.items():
        if isinstance(key, str) and key.strip().lower() in _REASON_KEYS and isinstance(value, str):
            return value
    return None


def _from_json(text: str) -> ParsedVerdict | None:
    for candidate in balanced_objects(text):
        try:
            obj = json.loads(candidate)
        except (ValueError, RecursionError):  # not JSON, or absurdly deep
            continue
        if not isinstance(obj, dict):
            continue
        found = _completed_of(obj)
        if found is None:
            continue
        verdict = _as_verdict(found[0])
        if verdict is not None:
            return ParsedVerdict(verdict, _reason_of(found[1]), "json")
    return None


def _from_fallback(text: str) -> ParsedVerdict | None:
    match = _FALLBACK.search(text)
    if match is None:
        return None
    verdict = _as_verdict(float(match[1]) if match[1][0].isdigit() else match[1])
    if verdict is None:
        return None
    reason = _FALLBACK_REASON.search(text)
    return ParsedVerdict(verdict, reason[1] if reason else None, "fallback")


def parse_verdict(text: str | None) -> ParsedVerdict:
    """The verdict in a judge model's reply (see the module docstring); never raises."""
    if not text:
        return ParsedVerdict("abstain", None, "none")
    text = text[:MAX_SCAN]
    return _from_json(text) or _from_fallback(text) or ParsedVerdict("abstain", None, "none")
