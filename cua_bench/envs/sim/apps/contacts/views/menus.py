"""Contacts' menus: File / Edit / Card on macOS, GNOME Contacts' main menu with its sort
options, and the Add Field menu of the Edit form."""

from __future__ import annotations

from cua_bench.envs.sim.apps.contacts.data import ADD_LABELS, OPTIONAL, SORT_LABELS
from cua_bench.envs.sim.apps.contacts.views.commands import ContactsCommands
from cua_bench.envs.sim.widgets import Menu, MenuItem
from cua_bench.envs.sim.window import Window


def menus(cmd: ContactsCommands, win: Window) -> list[Menu]:
    """The menu bar of the main window (People has none)."""
    if win.is_dialog or win.data.get("kind") != "main":
        return []
    theme = cmd.theme_name
    editing = win.data.get("draft") is not None
    if theme == "macos":
        sel = win.data.get("selected") or []
        return [
            Menu(
                "File",
                [
                    MenuItem(
                        "New Card", action=lambda: cmd.new_contact(win), shortcut=("mod", "n")
                    ),
                ],
            ),
            Menu(
                "Edit",
                [
                    MenuItem(
                        "Delete Card",
                        action=lambda: cmd.ask_delete(win),
                        enabled=bool(sel) and not editing,
                    ),
                ],
            ),
            Menu(
                "Card",
                [
                    MenuItem(
                        "Edit Card",
                        action=lambda: cmd.start_edit(win),
                        shortcut=("mod", "l"),
                        enabled=len(sel) == 1 and not editing,
                    ),
                    MenuItem(
                        "Add Field",
                        action=lambda: cmd.add_field_submenu(win),
                        enabled=editing or len(sel) == 1,
                    ),
                    MenuItem(
                        "Merge Selected Cards",
                        action=lambda: cmd.merge(win, list(sel)),
                        shortcut=("mod", "shift", "l"),
                        enabled=len(sel) >= 2 and not editing,
                        separator_before=True,
                    ),
                ],
            ),
        ]
    if theme == "linux":
        sort_by = cmd.settings.get("sort_by")
        labels = SORT_LABELS["linux"]
        return [
            Menu(
                "Contacts",
                [
                    MenuItem(
                        "New Contact",
                        action=lambda: cmd.new_contact(win),
                        shortcut=("mod", "n"),
                    ),
                    MenuItem(
                        labels["first"],
                        action=lambda: cmd.set_setting("sort_by", "first"),
                        checked=sort_by == "first",
                        separator_before=True,
                    ),
                    MenuItem(
                        labels["last"],
                        action=lambda: cmd.set_setting("sort_by", "last"),
                        checked=sort_by == "last",
                    ),
                    MenuItem("About Contacts", separator_before=True),
                ],
            )
        ]
    return []  # People has no menu bar: its commands are buttons in the window


def add_field_items(cmd: ContactsCommands, win: Window) -> list[MenuItem]:
    """The optional fields Add Field offers (those already on the form disabled)."""
    shown = win.data.get("shown") or []
    labels = ADD_LABELS[cmd.theme_name]
    return [
        MenuItem(
            labels[f],
            action=lambda f=f: cmd.add_field(win, f),
            enabled=f not in shown,
            id=f"add:{f}",
        )
        for f in OPTIONAL
    ]
