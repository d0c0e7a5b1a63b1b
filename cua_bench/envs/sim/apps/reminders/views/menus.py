"""The Reminders menus, built from state: the menu bar, a list's and an item's context
menus and the detail pane's due date menu.

Menus see the app through :class:`MenuCommands`, what their items do, so this module
imports nothing of ``app.py``.
"""

from __future__ import annotations

import datetime as dt
from typing import Any, Protocol

from cua_bench.envs.sim.apps.reminders.data import DONE_WORDS, FLAG_WORDS, NO_DATE, PICK_DATE
from cua_bench.envs.sim.dates import TODAY
from cua_bench.envs.sim.widgets import Menu, MenuItem
from cua_bench.envs.sim.window import Window


class MenuCommands(Protocol):
    """What the menu items do (``RemindersApp`` is the one implementation)."""

    @property
    def theme_name(self) -> str: ...
    def list_names(self) -> list[str]: ...
    def editable_list(self, name: str) -> bool: ...
    def show(self, win: Window, key: str) -> None: ...
    def select_item(self, win: Window, item: dict[str, Any] | None) -> None: ...
    def toggle_flag(self, item: dict[str, Any]) -> None: ...
    def toggle_complete(self, win: Window, item: dict[str, Any]) -> None: ...
    def set_due(self, item: dict[str, Any], day: dt.date | None) -> None: ...
    def move_item(self, item: dict[str, Any], list_name: str) -> None: ...
    def delete_item(self, item: dict[str, Any]) -> None: ...
    def confirm_delete_item(self, win: Window, item: dict[str, Any]) -> None: ...
    def start_adding(self, win: Window) -> None: ...
    def new_list_dialog(self, win: Window) -> None: ...
    def rename_dialog(self, win: Window, name: str) -> None: ...
    def confirm_delete_list(self, win: Window, name: str) -> None: ...
    def info_dialog(self, win: Window, item: dict[str, Any]) -> Window: ...
    def date_dialog(self, win: Window, item: dict[str, Any]) -> Window: ...
    def touch(self) -> None: ...


def list_menu(app: MenuCommands, win: Window, name: str) -> list[MenuItem]:
    """Rename and Delete of a list (its context menu; Endeavour's list menu too)."""
    look = app.theme_name
    rename, delete = {
        "macos": ("Rename", "Delete"),
        "windows": ("Rename list", "Delete list"),
        "linux": ("Rename", "Delete"),
    }[look]
    ok = app.editable_list(name)
    return [
        MenuItem(rename, action=lambda: app.rename_dialog(win, name), enabled=ok),
        MenuItem(
            delete,
            action=lambda: app.confirm_delete_list(win, name),
            enabled=ok,
            separator_before=True,
        ),
    ]


def sidebar_menu(app: MenuCommands, win: Window, name: str) -> list[MenuItem]:
    """A list's context menu in the sidebar: the list is shown first."""
    app.show(win, name)
    return list_menu(app, win, name)


def item_menu(app: MenuCommands, win: Window, item: dict[str, Any]) -> list[MenuItem]:
    """An item's context menu (the item is selected first)."""
    app.select_item(win, item)
    look = app.theme_name
    flag = FLAG_WORDS[look][1 if item.get("flagged") else 0]
    done = DONE_WORDS[look][1 if item.get("completed") else 0]
    items = []
    if look == "macos":
        items.append(MenuItem("Show Info", action=lambda: app.info_dialog(win, item)))
    items += [
        MenuItem(flag, action=lambda: app.toggle_flag(item)),
        MenuItem(done, action=lambda: app.toggle_complete(win, item)),
    ]
    if look == "windows":
        items += [
            MenuItem("Due today", action=lambda: app.set_due(item, TODAY), separator_before=True),
            MenuItem(
                "Due tomorrow", action=lambda: app.set_due(item, TODAY + dt.timedelta(days=1))
            ),
        ]
        if item.get("due_date"):
            items.append(MenuItem("Remove due date", action=lambda: app.set_due(item, None)))
    if look != "macos":
        word = "Move task to" if look == "windows" else "Move to"
        others = [n for n in app.list_names() if n != item.get("list")]
        for i, name in enumerate(others):
            items.append(
                MenuItem(
                    f"{word} {name}",
                    action=lambda n=name: app.move_item(item, n),
                    separator_before=i == 0,
                    id=f"move:{name}",
                )
            )
    delete = {"macos": "Delete", "windows": "Delete task", "linux": "Delete"}[look]
    action = (
        (lambda: app.confirm_delete_item(win, item))
        if look == "windows"
        else (lambda: app.delete_item(item))
    )
    items.append(MenuItem(delete, action=action, separator_before=True))
    return items


def menu_bar(app: MenuCommands, win: Window) -> list[Menu]:
    """File / Edit / View (macOS), Endeavour's app menu; To Do has no menu bar."""
    if win.is_dialog:
        return []
    look = app.theme_name
    sel = win.data.get("selected")
    if look == "macos":
        return [
            Menu(
                "File",
                [
                    MenuItem(
                        "New Reminder",
                        action=lambda: app.start_adding(win),
                        shortcut=("mod", "n"),
                    ),
                    MenuItem(
                        "New List",
                        action=lambda: app.new_list_dialog(win),
                        shortcut=("mod", "shift", "n"),
                    ),
                ],
            ),
            Menu(
                "Edit",
                [
                    MenuItem(
                        "Delete",
                        action=lambda: sel and app.delete_item(sel),
                        enabled=sel is not None,
                    ),
                    MenuItem(
                        "Show Info",
                        action=lambda: sel and app.info_dialog(win, sel),
                        shortcut=("mod", "i"),
                        enabled=sel is not None,
                    ),
                ],
            ),
            Menu(
                "View",
                [
                    MenuItem(
                        "Show Completed",
                        action=lambda: (
                            win.data.__setitem__(
                                "show_completed", not win.data.get("show_completed")
                            ),
                            app.touch(),
                        ),
                        checked=bool(win.data.get("show_completed")),
                    )
                ],
            ),
        ]
    if look == "linux":
        return [Menu("Endeavour", [MenuItem("New List…", action=lambda: app.new_list_dialog(win))])]
    return []  # Microsoft To Do has no menu bar


def due_items(app: MenuCommands, win: Window, item: dict[str, Any]) -> list[MenuItem]:
    """The detail pane's due date menu: Today, Tomorrow, (Next week,) Pick a date, None."""
    look = app.theme_name
    tomorrow = TODAY + dt.timedelta(days=1)
    items = [
        MenuItem("Today", action=lambda: app.set_due(item, TODAY)),
        MenuItem("Tomorrow", action=lambda: app.set_due(item, tomorrow)),
    ]
    if look == "windows":
        items.append(
            MenuItem("Next week", action=lambda: app.set_due(item, TODAY + dt.timedelta(days=7)))
        )
    items.append(
        MenuItem(PICK_DATE[look], action=lambda: app.date_dialog(win, item), separator_before=True)
    )
    if item.get("due_date"):
        items.append(
            MenuItem(NO_DATE[look], action=lambda: app.set_due(item, None), separator_before=True)
        )
    return items
