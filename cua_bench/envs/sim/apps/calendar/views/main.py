"""The main window of the calendar: the sidebar's calendar list, the toolbar, the month
grid, the menu bar and the context menus of events, days and calendars."""

from __future__ import annotations

import datetime as dt
from typing import Any

from cua_bench.envs.sim.apps.calendar.data import PALETTE
from cua_bench.envs.sim.apps.calendar.views.commands import CalendarCommands
from cua_bench.envs.sim.apps.calendar.widgets import ColorDots, MonthGrid
from cua_bench.envs.sim.dates import MONTHS, from_iso, time_label
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Button, Label, Menu, MenuItem, Panel, Row, Widget
from cua_bench.envs.sim.widgets.context import ContextListView
from cua_bench.envs.sim.window import Window


def menus(cmd: CalendarCommands, win: Window) -> list[Menu]:
    """The menu bar of the main window (File / Edit / View, Home / View, or Calendar)."""
    if win.is_dialog:
        return []
    sel = win.data.get("selected") is not None
    look = cmd.theme_name
    nav = [
        MenuItem(
            "Go to Today" if look != "windows" else "Go to today",
            action=lambda: cmd.go_today(win),
            shortcut=("mod", "t"),
        ),
        MenuItem(
            "Next Month" if look != "windows" else "Next month",
            action=lambda: cmd.shift_month(win, 1),
        ),
        MenuItem(
            "Previous Month" if look != "windows" else "Previous month",
            action=lambda: cmd.shift_month(win, -1),
        ),
    ]
    if look == "macos":
        return [
            Menu(
                "File",
                [
                    MenuItem("New Event", action=lambda: cmd.new_event(win), shortcut=("mod", "n")),
                    MenuItem(
                        "New Calendar",
                        action=lambda: cmd.calendar_form(win),
                        shortcut=("mod", "alt", "n"),
                    ),
                    MenuItem(
                        "Import…", action=lambda: cmd.import_dialog(win), separator_before=True
                    ),
                ],
            ),
            Menu(
                "Edit",
                [
                    MenuItem(
                        "Copy",
                        action=lambda: cmd.copy_selected(win),
                        shortcut=("mod", "c"),
                        enabled=sel,
                    ),
                    MenuItem(
                        "Paste",
                        action=lambda: cmd.paste(win),
                        shortcut=("mod", "v"),
                        enabled=cmd.clip is not None,
                    ),
                    MenuItem(
                        "Duplicate",
                        action=lambda: cmd.duplicate(win),
                        shortcut=("mod", "d"),
                        enabled=sel,
                    ),
                    MenuItem(
                        "Delete",
                        action=lambda: cmd.delete_selected(win),
                        enabled=sel or bool(win.data.get("selected_cal")),
                    ),
                    MenuItem(
                        "Get Info",
                        action=lambda: cmd.editor(win, win.data["selected"]),
                        shortcut=("mod", "i"),
                        enabled=sel,
                        separator_before=True,
                    ),
                ],
            ),
            Menu("View", nav),
        ]
    if look == "windows":
        return [
            Menu(
                "Home",
                [
                    MenuItem("New event", action=lambda: cmd.new_event(win), shortcut=("mod", "n")),
                    MenuItem("Add calendar…", action=lambda: cmd.add_calendar_dialog(win)),
                    MenuItem(
                        "Delete",
                        action=lambda: cmd.delete_selected(win),
                        enabled=sel,
                        separator_before=True,
                    ),
                ],
            ),
            Menu("View", nav),
        ]
    return [
        Menu(
            "Calendar",
            [
                MenuItem("New Event…", action=lambda: cmd.new_event(win), shortcut=("mod", "n")),
                MenuItem("Manage Calendars…", action=lambda: cmd.manage_dialog(win)),
                nav[0],
            ],
        )
    ]


def main_window(cmd: CalendarCommands, win: Window) -> Widget:
    """The main window: the calendar list, the toolbar and the month grid."""
    c = win.content()
    side = 200
    children: list[Widget] = [_sidebar(cmd, win, Rect(c.x, c.y, side, c.h))]
    children.append(_toolbar(cmd, win, Rect(c.x + side, c.y, c.w - side, 44)))
    year, month = win.data["month"]
    children.append(
        MonthGrid(
            "cal.grid",
            Rect(c.x + side, c.y + 44, c.w - side, c.h - 44),
            cmd,
            year,
            month,
            selected=win.data.get("selected"),
            day=from_iso(win.data.get("day")),
        )
    )
    return Panel("cal", c, children)


def _sidebar(cmd: CalendarCommands, win: Window, r: Rect) -> Widget:
    t = win.theme
    look = cmd.theme_name
    widgets: list[Widget] = []
    y = r.y + 12
    if look == "windows":
        widgets.append(
            Button(
                "cal.new_event",
                Rect(r.x + 12, y, r.w - 24, 32),
                "New event",
                lambda: cmd.new_event(win),
                primary=True,
            )
        )
        y += 46
    heading = {"macos": "On My Mac", "windows": "My calendars", "linux": "Calendars"}[look]
    widgets.append(
        Label(
            "cal.calendars_heading",
            Rect(r.x + 12, y, r.w - 24, 22),
            heading,
            color=t.color("muted"),
            size=12,
            bold=True,
        )
    )
    y += 26
    rows = [Row(c["name"], [f"     {c['name']}"]) for c in cmd.calendars]
    lv = ContextListView(
        "cal.calendars",
        Rect(r.x + 6, y, r.w - 12, min(26 * max(1, len(rows)), r.bottom - y - 60)),
        rows,
        selected=win.data.get("selected_cal"),
        on_select=lambda n: cmd.select_calendar(win, n),
        context=lambda n: cmd.calendar_menu(win, n),
        row_height=26,
    )
    widgets += [
        lv,
        ColorDots(lv, {c["name"]: PALETTE.get(c["color"], PALETTE["gray"]) for c in cmd.calendars}),
    ]
    if look == "windows":
        widgets.append(
            Button(
                "cal.add_calendar",
                Rect(r.x + 12, lv.rect.bottom + 10, r.w - 24, 28),
                "Add calendar",
                lambda: cmd.add_calendar_dialog(win),
            )
        )
    return Panel("cal.sidebar", r, widgets, color=t.color("sidebar"))


def _toolbar(cmd: CalendarCommands, win: Window, r: Rect) -> Widget:
    look = cmd.theme_name
    year, month = win.data["month"]
    widgets: list[Widget] = []
    x = r.x + 14
    if look == "linux":
        widgets.append(Button("cal.add", Rect(x, r.y + 8, 32, 28), "+", lambda: cmd.new_event(win)))
        x += 44
    widgets.append(
        Label(
            "cal.title",
            Rect(x, r.y + 6, 260, 32),
            f"{MONTHS[month - 1]} {year}",
            size=18,
            bold=True,
        )
    )
    right = r.right - 12
    if look == "macos":
        right -= 32
        widgets.append(
            Button("cal.add", Rect(right, r.y + 8, 32, 28), "+", lambda: cmd.new_event(win))
        )
        right -= 12
    for wid, text, width, action in (
        ("cal.next", "›", 32, lambda: cmd.shift_month(win, 1)),
        ("cal.today", "Today", 64, lambda: cmd.go_today(win)),
        ("cal.prev", "‹", 32, lambda: cmd.shift_month(win, -1)),
    ):
        right -= width
        widgets.append(Button(wid, Rect(right, r.y + 8, width, 28), text, action))
        right -= 4
    widgets.append(
        Label(
            "cal.view",
            Rect(right - 70, r.y + 8, 60, 28),
            "Month",
            color=win.theme.color("muted"),
            align="right",
        )
    )
    return Panel("cal.toolbar", r, widgets)


def chip_menu(
    cmd: CalendarCommands, win: Window, ev: dict[str, Any], day: dt.date
) -> list[MenuItem]:
    """An event's context menu: open, copy, duplicate, delete (macOS: its calendars)."""
    open_label = {"macos": "Get Info", "windows": "Open", "linux": "Open"}[cmd.theme_name]
    items = [
        MenuItem(open_label, action=lambda: cmd.chip_opened(win, ev, day)),
        MenuItem("Copy", action=lambda: cmd.copy_selected(win), separator_before=True),
        MenuItem(
            "Duplicate event" if cmd.theme_name == "windows" else "Duplicate",
            action=lambda: cmd.duplicate(win, ev),
        ),
        MenuItem("Delete", action=lambda: cmd.delete_event(ev)),
    ]
    if cmd.theme_name == "macos":  # Calendar lists the calendars to move the event to
        for i, name in enumerate(cmd.calendar_names()):
            items.append(
                MenuItem(
                    name,
                    action=lambda n=name: cmd.move_to_calendar(ev, n),
                    checked=ev.get("calendar") == name,
                    separator_before=i == 0,
                    id=f"calendar:{name}",
                )
            )
    return items


def more_items(
    cmd: CalendarCommands, win: Window, day: dt.date, hidden: list[dict[str, Any]]
) -> list[MenuItem]:
    """The events a full day cell could not show, as a menu that opens them."""
    return [
        MenuItem(
            f"{'' if ev.get('all_day') else time_label(ev.get('start')) + ' '}{ev['title']}",
            action=lambda ev=ev: cmd.chip_opened(win, ev, day),
        )
        for ev in hidden
    ]


def day_menu(cmd: CalendarCommands, win: Window, day: dt.date) -> list[MenuItem]:
    """A day cell's context menu: a new event there, or Paste."""
    new = {"macos": "New Event", "windows": "New event", "linux": "New Event…"}[cmd.theme_name]
    return [
        MenuItem(new, action=lambda: cmd.day_opened(win, day)),
        MenuItem("Paste", action=lambda: cmd.paste(win, day), enabled=cmd.clip is not None),
    ]


def calendar_menu(cmd: CalendarCommands, win: Window, name: str) -> list[MenuItem]:
    """A calendar's context menu in the sidebar."""
    if cmd.theme_name == "linux":
        return [MenuItem("Manage Calendars…", action=lambda: cmd.manage_dialog(win))]
    label = "Delete" if cmd.theme_name == "macos" else "Delete calendar"
    return [
        MenuItem(
            label,
            action=lambda: cmd.confirm_delete_calendar(win, name),
            enabled=cmd.deletable(name),
        )
    ]
