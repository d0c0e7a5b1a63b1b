"""The main window of Reminders / To Do / Endeavour, built from state: the sidebar (smart
lists or tiles, the lists, Add List / New list), the chosen list's heading, new-item
field and item rows, and To Do's / Endeavour's detail pane.

Views see the app through :class:`ReminderCommands`, what they read of it and what a
click, a field or a drop does, so this module imports nothing of ``app.py``.
"""

from __future__ import annotations

from typing import Any, Protocol

from cua_bench.envs.sim.apps.reminders.data import FLAG_WORDS, SMART, SMART_ICONS
from cua_bench.envs.sim.apps.reminders.views.menus import MenuCommands, sidebar_menu
from cua_bench.envs.sim.apps.reminders.widgets import (
    EntryField,
    ItemCommands,
    ItemRows,
    ListOverlay,
    PaneBackground,
    SmartTile,
)
from cua_bench.envs.sim.dates import from_iso, short_text
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import (
    Button,
    Dropdown,
    Label,
    ListView,
    Panel,
    Row,
    TextField,
    Widget,
)
from cua_bench.envs.sim.widgets.context import ContextListView
from cua_bench.envs.sim.window import Window


class ReminderCommands(ItemCommands, MenuCommands, Protocol):
    """What the main window reads and does (``RemindersApp`` is the one implementation)."""

    def has(self, item: dict[str, Any]) -> bool: ...
    def count_of(self, key: str) -> int: ...
    def list_color(self, name: str) -> tuple[int, ...]: ...
    def title_of(self, key: str) -> str: ...
    def rows_of(self, win: Window) -> list[tuple[str, Any]]: ...
    def drop_on_list(self, payload: Any, key: str | None) -> bool: ...
    def submit_new_list(self, win: Window) -> None: ...
    def list_menu_button(self, win: Window, button: Rect) -> None: ...
    def submit_add(self, win: Window) -> None: ...
    def add_lines(self, win: Window, lines: list[str], rest: str) -> None: ...
    def draft_value(self, win: Window, field: str, item: dict[str, Any], key: str) -> str: ...
    def edit_draft(
        self, win: Window, field: str, item: dict[str, Any], key: str, value: str
    ) -> None: ...
    def commit_draft(self, win: Window) -> None: ...
    def due_menu(self, win: Window, item: dict[str, Any], button: Rect) -> None: ...


def items_area(app: ReminderCommands, win: Window) -> Rect:
    """Where the item rows go: right of the sidebar, left of the detail pane."""
    c = win.content()
    side = 230
    pane = 300 if _pane_item(app, win) is not None else 0
    top = c.y + (64 if app.theme_name == "macos" else 108)
    return Rect(c.x + side, top, c.w - side - pane, c.bottom - top)


def _pane_item(app: ReminderCommands, win: Window) -> dict[str, Any] | None:
    sel = win.data.get("selected")
    return sel if app.theme_name != "macos" and sel is not None and app.has(sel) else None


def window(app: ReminderCommands, win: Window) -> Widget:
    c = win.content()
    side = 230
    children: list[Widget] = [_sidebar(app, win, Rect(c.x, c.y, side, c.h))]
    items_rect = items_area(app, win)
    children += _list_area(app, win, Rect(c.x + side, c.y, items_rect.w, c.h), items_rect)
    item = _pane_item(app, win)
    if item is not None:
        children.append(
            _pane(app, win, item, Rect(items_rect.right, c.y, c.right - items_rect.right, c.h))
        )
    return Panel("rem", c, children)


def _sidebar(app: ReminderCommands, win: Window, r: Rect) -> Widget:
    t = win.theme
    look = app.theme_name
    current = win.data["current"]
    widgets: list[Widget] = []
    y = r.y + 12
    if look == "macos":
        tiles = SMART["macos"]
        colors = [(0, 122, 255), (255, 59, 48), (90, 90, 96), (255, 149, 0), (120, 120, 128)]
        tw = (r.w - 30) // 2
        for i, ((key, label), color) in enumerate(zip(tiles, colors, strict=True)):
            row, col = divmod(i, 2)
            rect = Rect(r.x + 10 + col * (tw + 10), y + row * 58, tw, 50)
            widgets.append(
                SmartTile(
                    f"rem.tile.{key[6:]}",
                    rect,
                    label,
                    app.count_of(key),
                    lambda k=key: app.show(win, k),
                    selected=current == key,
                    color=color,
                )
            )
        y += 3 * 58 + 6
    else:
        smart = SMART[look]
        lv = ListView(
            "rem.smart",
            Rect(r.x + 6, y, r.w - 12, 30 * len(smart)),
            [Row(k, [label], icon=SMART_ICONS.get(k)) for k, label in smart],
            selected=current if current.startswith("smart:") else None,
            on_select=lambda k: app.show(win, k),
            row_height=30,
        )
        widgets += [lv, ListOverlay(lv, {}, {k: app.count_of(k) for k, _ in smart})]
        y = lv.rect.bottom + 10
    heading = {"macos": "My Lists", "windows": "", "linux": "On This Computer"}[look]
    if heading:
        widgets.append(
            Label(
                "rem.lists_heading",
                Rect(r.x + 14, y, r.w - 28, 22),
                heading,
                color=t.color("muted"),
                size=12,
                bold=True,
            )
        )
        y += 26
    names = app.list_names()
    bottom_space = 50
    lv = ContextListView(
        "rem.lists",
        Rect(r.x + 6, y, r.w - 12, max(30, min(30 * len(names), r.bottom - y - bottom_space))),
        [Row(n, [f"      {n}"]) for n in names],
        selected=current if current in names else None,
        on_select=lambda n: app.show(win, n),
        context=lambda n: sidebar_menu(app, win, n),
        row_height=30,
        on_drop=app.drop_on_list,
    )
    widgets += [
        lv,
        ListOverlay(lv, {n: app.list_color(n) for n in names}, {n: app.count_of(n) for n in names}),
    ]
    bottom = Rect(r.x + 10, r.bottom - 42, r.w - 20, 30)
    if look == "windows":
        widgets.append(
            TextField(
                "rem.new_list",
                bottom,
                win.data.get("new_list", ""),
                lambda s: win.data.__setitem__("new_list", s),
                on_submit=lambda: app.submit_new_list(win),
                placeholder="+ New list",
            )
        )
    else:
        widgets.append(
            Button(
                "rem.add_list",
                bottom,
                "⊕ Add List" if look == "macos" else "+ New List",
                lambda: app.new_list_dialog(win),
            )
        )
    return Panel("rem.sidebar", r, widgets, color=t.color("sidebar"))


def _list_area(app: ReminderCommands, win: Window, area: Rect, items_rect: Rect) -> list[Widget]:
    look = app.theme_name
    current = win.data["current"]
    title = app.title_of(current)
    color = (
        app.list_color(current) if not current.startswith("smart:") else win.theme.color("accent")
    )
    widgets: list[Widget] = [
        Label(
            "rem.heading",
            Rect(area.x + 20, area.y + 12, area.w - 120, 36),
            title,
            color=color,
            size=22,
            bold=True,
        )
    ]
    if look == "macos":
        widgets.append(
            Label(
                "rem.heading_count",
                Rect(area.right - 110, area.y + 12, 40, 36),
                str(app.count_of(current)),
                color=color,
                size=22,
                bold=True,
                align="right",
            )
        )
        widgets.append(
            Button(
                "rem.add",
                Rect(area.right - 52, area.y + 14, 36, 30),
                "+",
                lambda: app.start_adding(win),
            )
        )
    elif not current.startswith("smart:"):
        button = Rect(area.right - 52, area.y + 14, 36, 30)
        widgets.append(
            Button(
                "rem.list_menu",
                button,
                "⋮" if look == "linux" else "…",
                lambda: app.list_menu_button(win, button),
            )
        )
    if look != "macos":
        widgets.append(
            EntryField(
                "rem.new_item",
                Rect(area.x + 16, area.y + 60, area.w - 32, 34),
                win.data.get("add_text", ""),
                lambda s: win.data.__setitem__("add_text", s),
                on_submit=lambda: app.submit_add(win),
                on_lines=lambda lines, rest: app.add_lines(win, lines, rest),
                placeholder="Add a task" if look == "windows" else "New task…",
            )
        )
    rows = app.rows_of(win)
    lv = ItemRows(
        "rem.items",
        items_rect,
        app,
        rows,
        selected=win.data.get("selected"),
        show_list=current.startswith("smart:"),
    )
    widgets.append(lv)
    if look == "macos" and win.data.get("adding"):
        pos = len(rows) - lv.scroll(win)
        y = items_rect.y + pos * ItemRows.ROW + 6
        if items_rect.y <= y <= items_rect.bottom - 34:
            circle = Rect(items_rect.x + 8, y, 24, 30)  # the new reminder's empty circle
            widgets.append(
                Label("rem.new_item_circle", circle, "○", color=(150, 150, 156), size=20)
            )
            widgets.append(
                EntryField(
                    "rem.new_item",
                    Rect(items_rect.x + 34, y, items_rect.w - 60, 30),
                    win.data.get("add_text", ""),
                    lambda s: win.data.__setitem__("add_text", s),
                    on_submit=lambda: app.submit_add(win),
                    on_lines=lambda lines, rest: app.add_lines(win, lines, rest),
                    placeholder="New Reminder",
                )
            )
    return widgets


def _pane(app: ReminderCommands, win: Window, item: dict[str, Any], r: Rect) -> Widget:
    """To Do's detail pane / Endeavour's task details."""
    t = win.theme
    look = app.theme_name
    x, w = r.x + 14, r.w - 28
    flag_set, _ = FLAG_WORDS[look]
    due = from_iso(item.get("due_date"))
    if look == "windows":
        due_text = f"Due {short_text(due)}" if due else "Add due date"
        star_text = "★ Important" if item.get("flagged") else "☆ " + flag_set
    else:
        due_text = f"Due Date: {short_text(due)}" if due else "Due Date: None"
        star_text = "★ Starred" if item.get("flagged") else "☆ Star"
    due_button = Rect(x, r.y + 108, w, 32)
    widgets: list[Widget] = [
        TextField(
            "pane.title",
            Rect(x, r.y + 16, w, 32),
            app.draft_value(win, "pane.title", item, "title"),
            lambda s: app.edit_draft(win, "pane.title", item, "title", s),
            on_submit=lambda: app.commit_draft(win),
        ),
        Button("pane.star", Rect(x, r.y + 62, w, 32), star_text, lambda: app.toggle_flag(item)),
        Button("pane.due", due_button, due_text, lambda: app.due_menu(win, item, due_button)),
        Label("pane.list_label", Rect(x, r.y + 152, 50, 28), "List", color=t.color("muted")),
        Dropdown(
            "pane.list",
            Rect(x + 56, r.y + 152, w - 56, 28),
            app.list_names(),
            item.get("list"),
            lambda name: app.move_item(item, name),
        ),
        Label(
            "pane.notes_label",
            Rect(x, r.y + 192, w, 22),
            "Note" if look == "windows" else "Notes",
            color=t.color("muted"),
        ),
        TextField(
            "pane.notes",
            Rect(x, r.y + 216, w, 140),
            app.draft_value(win, "pane.notes", item, "notes"),
            lambda s: app.edit_draft(win, "pane.notes", item, "notes", s),
            multiline=True,
            wrap=True,
            placeholder="Add note" if look == "windows" else "",
        ),
        Label(
            "pane.footer",
            Rect(x, r.y + 368, w, 22),
            "Created today" if look == "windows" else "",
            color=t.color("muted"),
            size=12,
        ),
        Button(
            "pane.close",
            Rect(x, r.bottom - 44, 80, 30),
            "Close",
            lambda: app.select_item(win, None),
        ),
    ]
    delete = (
        (lambda: app.confirm_delete_item(win, item))
        if look == "windows"
        else (lambda: app.delete_item(item))
    )
    widgets.append(
        Button(
            "pane.delete",
            Rect(r.right - 14 - 110, r.bottom - 44, 110, 30),
            "Delete task" if look == "windows" else "Delete",
            delete,
        )
    )
    return PaneBackground("pane", r, widgets, color=t.color("sidebar"))
