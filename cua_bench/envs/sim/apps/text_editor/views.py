"""What the text editor draws: the document window, its menus, and the forms of the Font
and Find and Replace dialogs, each built from state alone.

Views see the app through :class:`EditorCommands`, the few things a menu item or a key
does, so this module imports nothing of ``app.py``.
"""

from __future__ import annotations

from typing import Any, Protocol

from cua_bench.envs.sim.apps.text_editor.data import FONT_ITEMS, FONTS, SIZES, TOGGLES
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Dropdown, Label, Menu, MenuItem, Panel, TextField, Widget
from cua_bench.envs.sim.window import Window


class EditorCommands(Protocol):
    """What the menus do (``TextEditorApp`` is the one implementation)."""

    def new_document(self) -> Any: ...
    def open_dialog(self, win: Window) -> None: ...
    def save(self, win: Window) -> None: ...
    def save_as(self, win: Window) -> None: ...
    def request_close(self, win: Window) -> None: ...
    def replace_dialog(self, win: Window) -> None: ...
    def font_dialog(self, win: Window) -> None: ...
    def toggle(self, key: str) -> None: ...


def menus(cmd: EditorCommands, win: Window, prefs: dict[str, Any]) -> list[Menu]:
    """File, Edit and the look's View / Format menu of a document window."""
    theme = win.theme.name
    file_items = [
        MenuItem("New", action=cmd.new_document, shortcut=("mod", "n")),
        MenuItem("Open…", action=lambda: cmd.open_dialog(win), shortcut=("mod", "o")),
        MenuItem(
            "Save", action=lambda: cmd.save(win), shortcut=("mod", "s"), separator_before=True
        ),
        MenuItem("Save As…", action=lambda: cmd.save_as(win), shortcut=("mod", "shift", "s")),
        MenuItem(
            "Close",
            action=lambda: cmd.request_close(win),
            shortcut=("mod", "w"),
            separator_before=True,
        ),
    ]
    edit_items = [
        MenuItem(
            "Find and Replace…",
            action=lambda: cmd.replace_dialog(win),
            shortcut=("mod", "h") if theme != "macos" else ("mod", "alt", "f"),
        ),
    ]
    top: dict[str, list[MenuItem]] = {}

    def place(path: tuple[str, ...], item: MenuItem) -> None:
        """``item`` at ``path`` (menu, [submenu,] label), keeping first-use order."""
        items = top.setdefault(path[0], [])
        if len(path) == 3:
            sub = next((i for i in items if i.label == path[1] and i.submenu is not None), None)
            if sub is None:
                sub = MenuItem(path[1], submenu=[])
                items.append(sub)
            assert sub.submenu is not None
            sub.submenu.append(item)
        else:
            items.append(item)

    def toggle(name: str) -> None:
        key, path = TOGGLES[(name, theme)]
        place(path, MenuItem(path[-1], action=lambda: cmd.toggle(key), checked=prefs.get(key)))

    font_path = FONT_ITEMS[theme]
    if theme == "macos":  # TextEdit's Format menu: Font ▸, Text ▸, Wrap to Window
        font_item = MenuItem(
            font_path[-1], action=lambda: cmd.font_dialog(win), shortcut=("mod", "t")
        )
        place(font_path, font_item)
        toggle("status_bar")
        toggle("word_wrap")
    else:  # Notepad: Format (Word Wrap, Font…), View (Status Bar); GNOME: View
        toggle("word_wrap")
        place(font_path, MenuItem(font_path[-1], action=lambda: cmd.font_dialog(win)))
        toggle("status_bar")
    return [Menu("File", file_items), Menu("Edit", edit_items)] + [
        Menu(title, items) for title, items in top.items()
    ]


def document(win: Window, doc: dict[str, Any], prefs: dict[str, Any]) -> Widget:
    """The editor area of ``doc``'s window, with the look's ruler (TextEdit), status bar
    (Notepad) or line numbers row (GNOME Text Editor) when that look's preference is on.
    Typing edits ``doc`` and marks it modified."""
    c = win.content()
    bar = 24 if prefs.get(TOGGLES[("status_bar", win.theme.name)][0]) else 0

    def changed(text: str) -> None:
        doc["text"] = text
        doc["modified"] = True

    editor = TextField(
        "editor.text",
        Rect(c.x, c.y, c.w, c.h - bar),
        doc["text"],
        changed,
        multiline=True,
        wrap=bool(prefs.get("word_wrap")),
        size=int(prefs.get("font_size", 13)),
        font_family=prefs.get("font_family"),
    )
    children: list[Widget] = [editor]
    if bar:
        caret = win.ui.get("editor.text", {}).get("caret", 0)
        line = doc["text"][:caret].count("\n") + 1
        col = caret - (doc["text"][:caret].rfind("\n") + 1) + 1
        label = {"macos": "Ruler", "windows": f"Ln {line}, Col {col}", "linux": f"Line {line}"}[
            win.theme.name
        ]
        children.append(
            Panel(
                "editor.status",
                Rect(c.x, c.bottom - bar, c.w, bar),
                [
                    Label(
                        "editor.status_text",
                        Rect(c.x + 10, c.bottom - bar, c.w - 20, bar),
                        label,
                        color=win.theme.color("muted"),
                        size=12,
                    ),
                ],
                color=win.theme.color("sidebar"),
            )
        )
    if win.focus_id is None:
        win.focus_id = "editor.text"
    return Panel("editor", c, children)


def font_form(dlg: Window, c: Rect) -> list[Widget]:
    """The Font dialog's family and size pickers, editing ``dlg.data["values"]``."""
    v = dlg.data["values"]
    return [
        Label("font.family_label", Rect(20, c.y + 16, 80, 28), "Font:"),
        Dropdown(
            "font.family",
            Rect(110, c.y + 16, 220, 28),
            FONTS,
            v["family"],
            lambda f: v.__setitem__("family", f),
        ),
        Label("font.size_label", Rect(20, c.y + 56, 80, 28), "Size:"),
        Dropdown(
            "font.size",
            Rect(110, c.y + 56, 120, 28),
            SIZES,
            str(v["size"]),
            lambda s: v.__setitem__("size", int(s)),
        ),
    ]


def replace_form(dlg: Window, c: Rect) -> list[Widget]:
    """The Find and Replace dialog's two fields, editing ``dlg.data["values"]``."""
    v = dlg.data["values"]
    return [
        Label("replace.find_label", Rect(20, c.y + 16, 90, 28), "Find:"),
        TextField(
            "replace.find",
            Rect(110, c.y + 16, c.w - 130, 28),
            v["find"],
            lambda t: v.__setitem__("find", t),
        ),
        Label("replace.with_label", Rect(20, c.y + 56, 90, 28), "Replace with:"),
        TextField(
            "replace.with",
            Rect(110, c.y + 56, c.w - 130, 28),
            v["with"],
            lambda t: v.__setitem__("with", t),
        ),
    ]
