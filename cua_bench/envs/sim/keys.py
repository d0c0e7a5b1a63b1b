"""Key names as the schema writes them ('cmd', 'ctrl', 'enter', 'a'), normalized per look.

The theme decides which modifier is the shortcut modifier, written 'mod' once
normalized, so one menu shortcut (``("mod", "s")``) binds Command-S on macOS and
Ctrl+S elsewhere.
"""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim.theme import Theme

KEY_ALIASES = {
    "command": "cmd",
    "meta": "cmd",
    "win": "super",
    "windows": "super",
    "control": "ctrl",
    "option": "alt",
    "return": "enter",
    "esc": "escape",
    "del": "delete",
    "pgup": "pageup",
    "pgdn": "pagedown",
    "arrowleft": "left",
    "arrowright": "right",
    "arrowup": "up",
    "arrowdown": "down",
    " ": "space",
}
MODIFIERS = {"cmd", "ctrl", "alt", "shift", "super", "fn"}


def normalize_keys(keys: list[str], theme: Theme) -> tuple[str, frozenset[str]]:
    """(key, modifiers) with the theme's shortcut modifier written as 'mod'."""
    names = [KEY_ALIASES.get(k.lower(), k.lower()) for k in keys if k]
    mods = {k for k in names if k in MODIFIERS}
    rest = [k for k in names if k not in MODIFIERS]
    key = rest[-1] if rest else (names[-1] if names else "")
    out = set()
    for m in mods:
        out.add("mod" if m == theme.modifier else m)
    return key, frozenset(out)


def shortcut_matches(shortcut: tuple[str, ...], key: str, mods: frozenset[str]) -> bool:
    """Whether a menu item's ``shortcut`` is the normalized (key, mods) just pressed."""
    return normalize_keys(list(shortcut), _MOD_THEME)[0] == key and _shortcut_mods(shortcut) == mods


class _ModTheme:
    modifier = "mod"


_MOD_THEME: Any = _ModTheme()


def _shortcut_mods(shortcut: tuple[str, ...]) -> frozenset[str]:
    return frozenset(
        KEY_ALIASES.get(k, k) for k in shortcut if KEY_ALIASES.get(k, k) in MODIFIERS | {"mod"}
    )
