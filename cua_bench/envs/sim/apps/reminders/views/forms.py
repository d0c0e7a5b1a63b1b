"""The Reminders dialogs' forms, built from the dialog's values: a list's name, a due date
(To Do, Endeavour) and macOS's info panel. What OK / Done does comes in as a callback."""

from __future__ import annotations

import datetime as dt
from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.reminders.data import PRIORITIES
from cua_bench.envs.sim.dates import TODAY, field_text, parse_date
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Button, Checkbox, Dropdown, Label, Panel, TextField, Widget
from cua_bench.envs.sim.window import Window


def name_form(dlg: Window, ok_label: str, apply: Callable[[str], str | None]) -> Widget:
    """A list name's dialog (New List, Rename): Return or OK applies it; an error stays."""
    c = dlg.content()
    v = dlg.data

    def ok() -> None:
        error = apply(v["name"])
        if error:
            v["error"] = error
            dlg.invalidate()
        else:
            dialogs.close_dialog(dlg)

    dlg.data["cancel"] = lambda: dialogs.close_dialog(dlg)
    return Panel(
        "listname",
        c,
        [
            Label("listname.label", Rect(20, c.y + 16, 80, 28), "Name:"),
            TextField(
                "listname.name",
                Rect(100, c.y + 16, c.w - 120, 28),
                v["name"],
                lambda s: v.__setitem__("name", s),
                on_submit=ok,
            ),
            Label(
                "listname.error",
                Rect(20, c.y + 52, c.w - 40, 22),
                v.get("error", ""),
                color=(200, 40, 30),
            ),
            Button(
                "listname.cancel",
                Rect(c.w - 220, c.bottom - 44, 96, 30),
                "Cancel",
                lambda: dialogs.close_dialog(dlg),
            ),
            Button(
                "listname.ok",
                Rect(c.w - 116, c.bottom - 44, 96, 30),
                ok_label,
                ok,
                primary=True,
            ),
        ],
    )


def date_form(dlg: Window, look: str, on_date: Callable[[dt.date], None]) -> Widget:
    """Pick a date (To Do) / the due date popover's calendar (Endeavour): Save / Set."""
    c = dlg.content()
    v = dlg.data

    def ok() -> None:
        day = parse_date(v["date"])
        if day is None:
            v["error"] = "Enter a date such as " + field_text(TODAY, look) + "."
            dlg.invalidate()
            return
        dialogs.close_dialog(dlg)
        on_date(day)

    dlg.data["cancel"] = lambda: dialogs.close_dialog(dlg)
    return Panel(
        "due",
        c,
        [
            Label("due.label", Rect(20, c.y + 16, 90, 28), "Due date:"),
            TextField(
                "due.date",
                Rect(110, c.y + 16, c.w - 130, 28),
                v["date"],
                lambda s: v.__setitem__("date", s),
                on_submit=ok,
            ),
            Label(
                "due.error",
                Rect(20, c.y + 52, c.w - 40, 22),
                v.get("error", ""),
                color=(200, 40, 30),
            ),
            Button(
                "due.cancel",
                Rect(c.w - 220, c.bottom - 44, 96, 30),
                "Cancel",
                lambda: dialogs.close_dialog(dlg),
            ),
            Button(
                "due.ok",
                Rect(c.w - 116, c.bottom - 44, 96, 30),
                "Save" if look == "windows" else "Set",
                ok,
                primary=True,
            ),
        ],
    )


def info_form(
    dlg: Window,
    commit: Callable[[dict[str, Any]], str | None],
    list_names: Callable[[], list[str]],
) -> Widget:
    """macOS Reminders' info panel: every field of a reminder, committed by Done."""
    c = dlg.content()
    v = dlg.data

    def done() -> None:
        error = commit(v)
        if error:
            v["error"] = error
            dlg.invalidate()
        else:
            dialogs.close_dialog(dlg)

    def tick(key: str) -> Callable[[bool], None]:
        return lambda on: (v.__setitem__(key, on), dlg.invalidate())

    dlg.data["cancel"] = lambda: dialogs.close_dialog(dlg)
    fx, fw = 120, c.w - 140
    widgets: list[Widget] = [
        Label("info.title_label", Rect(20, c.y + 14, 90, 28), "Title"),
        TextField(
            "info.title",
            Rect(fx, c.y + 14, fw, 28),
            v["title"],
            lambda s: v.__setitem__("title", s),
            on_submit=done,
        ),
        Label("info.notes_label", Rect(20, c.y + 52, 90, 28), "Notes"),
        TextField(
            "info.notes",
            Rect(fx, c.y + 52, fw, 64),
            v["notes"],
            lambda s: v.__setitem__("notes", s),
            multiline=True,
            wrap=True,
            placeholder="Add Note",
        ),
        Checkbox(
            "info.has_date",
            Rect(fx, c.y + 128, 200, 28),
            "Remind me on a day",
            v["has_date"],
            tick("has_date"),
        ),
        TextField(
            "info.date",
            Rect(fx + 24, c.y + 160, 160, 28),
            v["date"],
            lambda s: v.__setitem__("date", s),
            on_submit=done,
            visible=v["has_date"],
        ),
        Checkbox(
            "info.has_time",
            Rect(fx, c.y + 196, 200, 28),
            "At a time",
            v["has_time"],
            tick("has_time"),
            visible=v["has_date"],
        ),
        TextField(
            "info.time",
            Rect(fx + 24, c.y + 228, 160, 28),
            v["time"],
            lambda s: v.__setitem__("time", s),
            on_submit=done,
            visible=v["has_date"] and v["has_time"],
        ),
        Checkbox(
            "info.flagged",
            Rect(fx, c.y + 268, 200, 28),
            "Flagged",
            v["flagged"],
            tick("flagged"),
        ),
        Label("info.priority_label", Rect(20, c.y + 306, 90, 28), "Priority"),
        Dropdown(
            "info.priority",
            Rect(fx, c.y + 306, 160, 28),
            [p.title() for p in PRIORITIES],
            v["priority"].title(),
            lambda s: v.__setitem__("priority", s.lower()),
        ),
        Label("info.list_label", Rect(20, c.y + 344, 90, 28), "List"),
        Dropdown(
            "info.list",
            Rect(fx, c.y + 344, 200, 28),
            list_names(),
            v["list"],
            lambda s: v.__setitem__("list", s),
        ),
        Label(
            "info.error",
            Rect(20, c.bottom - 76, c.w - 40, 22),
            v.get("error", ""),
            color=(200, 40, 30),
        ),
        Button(
            "info.cancel",
            Rect(c.w - 220, c.bottom - 44, 96, 30),
            "Cancel",
            lambda: dialogs.close_dialog(dlg),
        ),
        Button("info.done", Rect(c.w - 116, c.bottom - 44, 96, 30), "Done", done, primary=True),
    ]
    return Panel("info", c, widgets)
