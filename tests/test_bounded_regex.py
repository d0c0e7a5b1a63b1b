"""Patterns from catalogs and task datasets cannot hang a command: a checker's
``matches`` and a wording-lint rule run with a time limit (issue 19's attacks)."""

from __future__ import annotations

import time

import pytest

from cua_bench.bounded_regex import REGEX_TIMEOUT_S, RegexTimeout, bounded_search, compile_pattern
from cua_bench.checkers.evaluate import compare, evaluate

from conftest import copy_shipped, run_cli

EVIL = "^(a|a)*$"
"""Exponential backtracking: x4 time per two more characters of ``a`` and a ``!``."""


class TextState:
    """A CheckState whose one state value, ``notes.body``, is ``text``."""

    def __init__(self, text: str) -> None:
        self.text = text

    def file_text(self, path: str) -> str | None:
        return None

    def file_exists(self, path: str) -> bool:
        return False

    def get(self, path: str):
        if path == "notes.body":
            return self.text
        raise KeyError(path)

    def archive_entries(self, path: str):
        return None


def test_a_checker_pattern_that_backtracks_is_an_error_not_a_hang():
    t0 = time.monotonic()
    with pytest.raises(RegexTimeout, match=r"checker 'matches' '\^\(a\|a\)\*\$' ran past"):
        compare("a" * 34 + "!", "matches", EVIL)
    assert time.monotonic() - t0 < 10 * REGEX_TIMEOUT_S
    spec = {"kind": "state", "path": "notes.body", "op": "matches", "value": EVIL}
    with pytest.raises(RegexTimeout):  # from evaluate: the episode ends as an error, named
        evaluate(spec, TextState("a" * 40 + "!"))


def test_patterns_keep_their_meaning():
    assert compare("Quarterly REPORT.txt", "matches", r"report\.txt$")  # normalized: any case
    assert not compare("Quarterly REPORT.txt", "matches", r"report\.txt$", match="exact")
    assert compare("a" * 34, "matches", EVIL)  # a text it matches is found at once
    assert bounded_search(r"(?<!System )Settings", "open Settings").group(0) == "Settings"
    with pytest.raises(ValueError, match=r"pattern '\(' is not a valid regex"):
        compile_pattern("(")


def test_a_wording_rule_that_backtracks_is_one_named_problem(tmp_path):
    root = copy_shipped(tmp_path / "catalog")
    lint = root / "wording_lint.yaml"
    # the issue's ^(\w+\s?)*$ is fast in the regex package; this one still backtracks
    rule = "  - {id: evil, os: macos, pattern: '^([\\w '']|[\\w ''])*$', message: slow}\n"
    lint.write_text(lint.read_text() + rule)
    t0 = time.monotonic()
    res = run_cli("tasks", "validate", "--catalog", str(root), "--apps", "notes")
    assert res.returncode == 2, res.stdout + res.stderr
    out = res.stdout + res.stderr
    assert "wording rule 'evil'" in out and "ran past" in out
    assert out.count("wording rule 'evil'") == 1  # timed out once, then skipped
    assert time.monotonic() - t0 < 60
