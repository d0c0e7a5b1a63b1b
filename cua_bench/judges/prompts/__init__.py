"""Versioned judge prompts shipped as text files: ``<name>-v<N>.txt`` in this package.

A prompt file is never edited in place once verdicts exist: a new wording is a new file
(``paper-v2.txt``). Its identity string (``paper-v1@<sha256 prefix>``) still hashes the
text, so even an accidental edit changes every ``judge_id()`` that uses it.

A template holds two tokens, ``{{OS}}`` (the OS display name: macOS, Windows, Linux, ...)
and ``{{INSTRUCTION}}``; they are filled in one pass, so an instruction that itself
contains ``{{OS}}`` stays as written.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass
from importlib import resources

from cua_bench.errors import CuaBenchError

OS_DISPLAY = {
    "macos": "macOS",
    "windows": "Windows",
    "linux": "Linux",
    "web": "a web browser",
    "android": "Android",
    "ios": "iOS",
    "unknown": "an unknown operating system",
}
"""How each OS id of :data:`cua_bench.schema.OS_NAMES` reads in a prompt."""

_FILE = re.compile(r"(?P<name>[a-z0-9_]+(?:-[a-z0-9_]+)*)-v(?P<n>[0-9]+)\.txt\Z")
_TOKEN = re.compile(r"\{\{(OS|INSTRUCTION)\}\}")
_BOOLEAN_FLAG = re.compile(r'"completed"\s*:\s*(?:true|false)\b', re.IGNORECASE)


class PromptError(CuaBenchError):
    """An unknown prompt name, or an OS a prompt cannot name."""


@dataclass(frozen=True)
class Prompt:
    """One shipped prompt: ``name`` ('paper'), ``version`` ('paper-v1') and its text."""

    name: str
    version: str
    text: str

    @property
    def sha256(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()

    @property
    def identity(self) -> str:
        """Version plus a short hash of the text: what a judge's identity records."""
        return f"{self.version}@{self.sha256[:12]}"

    @property
    def flag_values(self) -> tuple[str, str]:
        """How the answer writes (done, not done) after ``"completed": ``: ``('true',
        'false')`` for a prompt whose answer format shows ``"completed": true`` or
        ``false``, else ``('1', '0')`` (the paper's format)."""
        return ("true", "false") if _BOOLEAN_FLAG.search(self.text) else ("1", "0")

    def render(self, instruction: str, os_name: str) -> str:
        """The prompt for one episode, the OS id (``macos``) shown as its display name."""
        if os_name not in OS_DISPLAY:
            known = ", ".join(OS_DISPLAY)
            raise PromptError(f"prompt {self.version}: unknown OS {os_name!r}; known: {known}")
        values = {"OS": OS_DISPLAY[os_name], "INSTRUCTION": instruction}
        return _TOKEN.sub(lambda m: values[m.group(1)], self.text)


def _shipped() -> dict[str, dict[int, str]]:
    """{name: {version number: file name}} of the prompt files in this package."""
    found: dict[str, dict[int, str]] = {}
    for entry in resources.files(__name__).iterdir():
        match = _FILE.match(entry.name)
        if match:
            found.setdefault(match["name"], {})[int(match["n"])] = entry.name
    return found


def prompt_versions() -> list[str]:
    """Every shipped prompt version, e.g. ['paper-v1']."""
    return sorted(f"{name}-v{n}" for name, files in _shipped().items() for n in files)


def load_prompt(name: str = "paper") -> Prompt:
    """The prompt ``name`` at its newest version (``paper``), or at one version
    (``paper-v1``). An unknown name is a :class:`PromptError` listing the shipped ones."""
    shipped = _shipped()
    base, n = name, None
    pinned = re.fullmatch(r"(.+)-v([0-9]+)", name)
    if pinned and pinned[1] in shipped:
        base, n = pinned[1], int(pinned[2])
    files = shipped.get(base, {})
    if n is None and files:
        n = max(files)
    if n not in files:
        known = ", ".join(sorted(shipped) + prompt_versions())
        raise PromptError(f"unknown prompt {name!r}; shipped: {known}")
    text = resources.files(__name__).joinpath(files[n]).read_text(encoding="utf-8")
    return Prompt(name=base, version=f"{base}-v{n}", text=text)
