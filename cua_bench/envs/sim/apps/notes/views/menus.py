"""The Notes menus, built from state: the menu bar, a note's and a folder's context menus
and the folder list that moves a note.

Menus see the app through :class:`MenuCommands`, what their items do, so this module
imports nothing of ``app.py``.
"""

from __future__ import annotations

from typing import Any, Protocol

from cua_bench.envs.sim.apps.notes.data import ALL, DELETED
from cua_bench.envs.sim.widgets import Menu, MenuItem
from cua_bench.envs.sim.window import Window


class MenuCommands(Protocol):
    """What the menu items do (``NotesApp`` is the one implementation)."""

    @property
    def theme_name(self) -> str: ...
    @property
    def default_folder(self) -> str: ...
    def folder_names(self) -> list[str]: ...
    def has(self, note: dict[str, Any] | None) -> bool: ...
    def note_at(self, key: str) -> dict[str, Any] | None: ...
    def new_note(self, win: Window) -> None: ...
    def delete_note(
        self, win: Window, note: dict[str, Any] | None, *, confirm: bool = True
    ) -> None: ...
    def move_note(
        self, win: Window, note: dict[str, Any] | None, folder: str, *, copy: bool = False
    ) -> None: ...
    def toggle_pin(self, note: dict[str, Any]) -> None: ...
    def new_folder_dialog(self, win: Window) -> None: ...
    def rename_folder_dialog(self, win: Window, name: str) -> None: ...
    def delete_folder_dialog(self, win: Window, name: str) -> None: ...
    def move_dialog(self, win: Window, note: dict[str, Any]) -> None: ...
    def replace_dialog(self, win: Window) -> None: ...
    def export_dialog(self, win: Window) -> None: ...
    def import_dialog(self, win: Window) -> None: ...
    def submenu(self, win: Window, items: list[MenuItem], name: str) -> None: ...


def folder_items(app: MenuCommands, win: Window, note: dict[str, Any]) -> list[MenuItem]:
    """One item per folder, moving ``note`` there (Move To ▸, Gnote's Notebook button)."""
    return [
        MenuItem(
            name,
            action=lambda name=name: app.move_note(win, note, name),
            checked=note.get("folder") == name,
            id=f"to:{name}",
        )
        for name in app.folder_names()
    ]


def menu_bar(app: MenuCommands, win: Window) -> list[Menu]:
    """File / Edit (Notes), File / Home (OneNote), Gnote's app menu."""
    if win.is_dialog:
        return []
    note = win.data.get("selected")
    has_note = app.has(note)
    theme = app.theme_name
    if theme == "macos":
        return [
            Menu(
                "File",
                [
                    MenuItem("New Note", action=lambda: app.new_note(win), shortcut=("mod", "n")),
                    MenuItem(
                        "New Folder",
                        action=lambda: app.new_folder_dialog(win),
                        shortcut=("mod", "shift", "n"),
                    ),
                    MenuItem(
                        "Import to Notes…",
                        action=lambda: app.import_dialog(win),
                        separator_before=True,
                    ),
                    MenuItem(
                        "Export as PDF…",
                        action=lambda: app.export_dialog(win),
                        enabled=has_note,
                    ),
                ],
            ),
            Menu(
                "Edit",
                [
                    MenuItem("Delete", action=lambda: app.delete_note(win, note), enabled=has_note),
                    MenuItem(
                        "Find and Replace…",
                        action=lambda: app.replace_dialog(win),
                        shortcut=("mod", "alt", "f"),
                        enabled=has_note,
                        separator_before=True,
                    ),
                ],
            ),
        ]
    if theme == "windows":
        return [
            Menu(
                "File",
                [
                    MenuItem("New Page", action=lambda: app.new_note(win), shortcut=("mod", "n")),
                    MenuItem(
                        "New Section",
                        action=lambda: app.new_folder_dialog(win),
                        shortcut=("mod", "t"),
                    ),
                    MenuItem(
                        "Export…",
                        action=lambda: app.export_dialog(win),
                        enabled=has_note,
                        separator_before=True,
                    ),
                ],
            ),
            Menu(
                "Home",
                [
                    MenuItem(
                        "Move or Copy Page…",
                        action=lambda: app.move_dialog(win, note),
                        shortcut=("mod", "alt", "m"),
                        enabled=has_note,
                    ),
                    MenuItem(
                        "Delete Page",
                        action=lambda: app.delete_note(win, note),
                        enabled=has_note,
                    ),
                ],
            ),
        ]
    return [
        Menu(
            "Gnote",
            [
                MenuItem("New Note", action=lambda: app.new_note(win), shortcut=("mod", "n")),
                MenuItem("New Notebook…", action=lambda: app.new_folder_dialog(win)),
                MenuItem(
                    "Export to HTML…",
                    action=lambda: app.export_dialog(win),
                    enabled=has_note,
                    separator_before=True,
                ),
                MenuItem(
                    "Delete Note", action=lambda: app.delete_note(win, note), enabled=has_note
                ),
            ],
        )
    ]


def note_context(app: MenuCommands, win: Window, key: str) -> list[MenuItem]:
    """A note's context menu in the notes column."""
    note = app.note_at(key)
    if note is None:
        return []
    theme = app.theme_name
    if theme == "macos":
        return [
            MenuItem(
                "Pin Note" if not note.get("pinned") else "Unpin Note",
                action=lambda: app.toggle_pin(note),
            ),
            MenuItem(
                "Move To",
                action=lambda: app.submenu(win, folder_items(app, win, note), "Move To"),
            ),
            MenuItem("Delete", action=lambda: app.delete_note(win, note), separator_before=True),
        ]
    if theme == "windows":
        return [
            MenuItem("Move or Copy…", action=lambda: app.move_dialog(win, note)),
            MenuItem("Delete", action=lambda: app.delete_note(win, note), separator_before=True),
        ]
    return [
        MenuItem(
            "Move to Notebook",
            action=lambda: app.submenu(win, folder_items(app, win, note), "Move to Notebook"),
        ),
        MenuItem("Delete", action=lambda: app.delete_note(win, note), separator_before=True),
    ]


def folder_context(app: MenuCommands, win: Window, key: str) -> list[MenuItem]:
    """A folder's context menu: Rename, Delete (not the default folder), New."""
    if key in (ALL, DELETED):
        return []
    theme = app.theme_name
    fixed = key == app.default_folder  # the default folder cannot go
    rename = {"macos": "Rename Folder", "windows": "Rename", "linux": "Rename Notebook…"}[theme]
    delete = {"macos": "Delete Folder", "windows": "Delete", "linux": "Delete Notebook"}[theme]
    new = {"macos": "New Folder", "windows": "New Section", "linux": "New Notebook…"}[theme]
    return [
        MenuItem(rename, action=lambda: app.rename_folder_dialog(win, key), enabled=not fixed),
        MenuItem(delete, action=lambda: app.delete_folder_dialog(win, key), enabled=not fixed),
        MenuItem(new, action=lambda: app.new_folder_dialog(win), separator_before=True),
    ]
