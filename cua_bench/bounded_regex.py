"""Regular expressions from catalogs and task datasets, run with a time limit.

A checker's ``matches`` and a wording-lint rule are patterns someone else wrote; a
backtracking pattern such as ``^(a|a)*$`` takes time exponential in the text (on 34
``a`` and a ``!``, minutes). Patterns here compile with the ``regex`` package
(``re``-compatible, with a ``timeout`` on every search) and a search that runs past
:data:`REGEX_TIMEOUT_S` raises :class:`RegexTimeout` naming the pattern: a checker that
raises ends its episode as an error, a lint rule that does is a reported problem.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

import regex

from cua_bench.errors import CuaBenchError, first_line

REGEX_TIMEOUT_S = 0.5
"""Seconds one search may take; the shipped patterns take microseconds."""
SHOWN_CHARS = 80
"""How much of a pattern an error message quotes."""


class RegexTimeout(CuaBenchError):
    """A pattern from a catalog or a task ran past the time limit."""


def _shown(pattern: str) -> str:
    return repr(pattern if len(pattern) <= SHOWN_CHARS else pattern[:SHOWN_CHARS] + "...")


@lru_cache(maxsize=4096)
def compile_pattern(pattern: str, ignore_case: bool = False) -> Any:
    """``pattern`` compiled (cached); ``ValueError`` naming it when it is not a regex."""
    try:
        return regex.compile(pattern, regex.IGNORECASE if ignore_case else 0)
    except (regex.error, OverflowError, RecursionError, MemoryError) as err:
        raise ValueError(
            f"pattern {_shown(pattern)} is not a valid regex: {first_line(err)}"
        ) from None


def bounded_search(
    pattern: str, text: str, *, ignore_case: bool = False, what: str = "pattern"
) -> Any:
    """The first match of ``pattern`` in ``text`` (or None) within the time limit;
    :class:`RegexTimeout` naming ``what`` and the pattern when it runs past it."""
    compiled = compile_pattern(pattern, ignore_case)
    try:
        return compiled.search(text, timeout=REGEX_TIMEOUT_S)
    except TimeoutError:
        raise RegexTimeout(
            f"{what} {_shown(pattern)} ran past {REGEX_TIMEOUT_S} s on a text of "
            f"{len(text)} characters (a pattern that backtracks exponentially?)"
        ) from None
