"""The menu-path lint: every menu path an instruction of a simulated app quotes
('View > Status Bar', 'Format > Text > Show Ruler', 'File > Export as PDF') exists in
the simulated app's menus on that task's OS.

It runs the simulated desktop (to build each app's menus from its state), so it lives
here and not in :mod:`cua_bench.tasks.lint`, which never imports the simulator;
``cua-bench tasks validate`` and the tests call it.

A quoted path is ``A > B [> C ...]`` where ``A`` is a title of one of the app's menus
on that OS, a word that names a menu in the apps' menu bars (:data:`MENU_WORDS`), or
the app's own name on macOS (its app-name menu). ``B`` must be an item of that menu
(compared without case, trailing '…' and straight / curly quotes); when the item opens
a cascading submenu, ``C`` must be in it. Whatever follows an item that opens a window
('Mail > Settings > Rules': a tab of the Settings window) is not a menu and is not
checked. System Settings' instructions quote panes ('System Settings > Wi-Fi'), not
menus, so its app name is not taken for a menu.
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Sequence
from typing import Any

from cua_bench.envs.sim.env import SimDesktopEnv
from cua_bench.envs.sim.widgets import Menu, MenuItem
from cua_bench.schema import Task
from cua_bench.tasks.lint import Problem

MENU_WORDS = frozenset(
    {
        "file", "edit", "view", "format", "insert", "go", "window", "help", "tools",
        "message", "mailbox", "card", "bookmarks", "history", "mode", "text", "font",
    }
)  # fmt: skip
_ARROW = re.compile(r"\s+>\s+")
_WORD = re.compile(r"[A-Za-z][\w&'’.…-]*$")
_NO_APP_MENU = {"system_settings"}


def _norm(text: str) -> str:
    text = text.replace("’", "'").replace("“", '"').replace("”", '"').replace("...", "…")
    return re.sub(r"\s+", " ", text.replace("…", "")).strip().casefold()


def app_menus(task: Task, env: SimDesktopEnv | None = None) -> dict[str, list[MenuItem]]:
    """The menus (normalized title -> items) of ``task``'s app after reset, on every one of
    its windows, with the macOS app-name menu under the app's name."""
    env = env or SimDesktopEnv(distractors=False)
    env.reset(seed=0, options={"task": task})
    desk = env.desktop
    assert desk is not None
    app = desk.apps[task.app]
    if not app.main_windows():
        app.open_main(None)
    out: dict[str, list[MenuItem]] = {}
    for win in desk.windows_of(task.app):
        menus: list[Menu] = list(win.menus())
        if desk.theme.global_menu_bar and not win.is_dialog and task.app not in _NO_APP_MENU:
            menus.append(Menu(app.name, app.app_menu_items(win)))
        menus += _button_menus(win)
        for menu in menus:
            out.setdefault(_norm(menu.title), []).extend(menu.items)
    return out


def _button_menus(win: Any) -> list[Menu]:
    """Toolbar buttons that open a menu (File Explorer's 'View ▾'), as menus."""
    win.widget("")  # builds the window's widgets
    out = []
    for w in win.root.walk() if win.root is not None else []:
        items, text = getattr(w, "items", None), getattr(w, "text", None)
        if callable(items) and isinstance(text, str) and text.strip():
            got = items()
            if isinstance(got, list) and all(isinstance(i, MenuItem) for i in got):
                out.append(Menu(text.replace("▾", "").strip(), got))
    return out


def _match_item(items: Sequence[MenuItem], rest: str) -> MenuItem | None:
    """The item whose label ``rest`` starts with (the longest such label)."""
    best: MenuItem | None = None
    for item in items:
        label = _norm(item.label)
        if label and _norm(rest).startswith(label):
            after = _norm(rest)[len(label) :]
            if (not after or not after[0].isalnum()) and (
                best is None or len(label) > len(_norm(best.label))
            ):
                best = item
    return best


def quoted_paths(instruction: str) -> list[tuple[str, list[str]]]:
    """(text before the first '>', the segments after it) of each 'A > B > ...' run."""
    out = []
    parts = _ARROW.split(instruction)
    i = 0
    while i < len(parts) - 1:
        head = parts[i]
        j = i + 1
        while j < len(parts) - 1 and not re.search(r"[,;:()\"]|\s(and|or|then|to)\s", parts[j]):
            j += 1  # the segments of one run: no clause break between them
        out.append((head, parts[i + 1 : j + 1]))
        i = j
    return out


def _menu_title(head: str, menus: dict[str, list[MenuItem]], app_name: str) -> str | None:
    """The menu the text before '>' ends with: its last one, two or three words."""
    words = head.split()
    for n in (3, 2, 1):
        if len(words) < n:
            continue
        cand = _norm(" ".join(words[-n:]).strip("\"'“”‘’("))
        if cand in menus or cand in MENU_WORDS or (app_name and cand == _norm(app_name)):
            return cand
    return None


def check_task(task: Task, menus: dict[str, list[MenuItem]]) -> list[str]:
    """What is wrong with the menu paths ``task``'s instruction quotes."""
    problems = []
    for head, segments in quoted_paths(task.instruction):
        own_menu = task.os == "macos" and task.app not in _NO_APP_MENU
        title = _menu_title(head, menus, task.app_name if own_menu else "")
        if title is None:
            continue
        shown = f"{title} > {' > '.join(segments)}"
        if title not in menus:
            problems.append(f"no {title!r} menu in the sim (quoted {shown!r})")
            continue
        items: Sequence[MenuItem] | None = menus[title]
        for seg in segments:
            if items is None:
                break  # past an item that opens a window: tabs and panes, not menus
            item = _match_item(items, seg)
            if item is None:
                labels = ", ".join(repr(i.label) for i in items)
                problems.append(f"{seg!r} is not an item of {title!r} (has {labels})")
                break
            items = item.submenu
            title = f"{title} > {_norm(item.label)}"
    return problems


def lint_menu_paths(tasks: Iterable[Task], supported: Any = None) -> list[Problem]:
    """Menu paths quoted by the instructions of simulated apps that the sim lacks."""
    from cua_bench.envs.sim.env import SUPPORTED_APPS

    supported = SUPPORTED_APPS if supported is None else supported
    env = SimDesktopEnv(distractors=False)
    problems = []
    for t in tasks:
        if t.app not in supported or not _ARROW.search(t.instruction):
            continue
        for msg in check_task(t, app_menus(t, env)):
            problems.append(
                Problem("menu_path", t.app, msg, os=t.os, template=t.template_id, task_id=t.task_id)
            )
    return problems
