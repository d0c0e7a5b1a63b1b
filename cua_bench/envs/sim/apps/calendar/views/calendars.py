"""The calendar-list dialogs: New Calendar / Add Calendar (with GNOME's Import a
Calendar), Outlook's Add calendar pages, GNOME's Manage Calendars and the import sheet,
each laid out from ``dlg.data`` and acting through the app."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.calendar.data import (
    ADD_CALENDAR_PAGES,
    COLOR_NAMES,
    PALETTE,
    parse_ics,
)
from cua_bench.envs.sim.apps.calendar.views.commands import CalendarCommands
from cua_bench.envs.sim.apps.calendar.widgets import ColorDots
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.text import fit_text
from cua_bench.envs.sim.widgets import Button, Dropdown, Label, ListView, Row, TextField, Widget
from cua_bench.envs.sim.window import Window


def calendar_form(
    cmd: CalendarCommands, dlg: Window, c: Rect, then: Callable[[], None] | None
) -> list[Widget]:
    """New Calendar (macOS) / Add Calendar (GNOME): a name and a colour."""
    look = cmd.theme_name
    v = dlg.data

    def ok() -> None:
        error = cmd.add_calendar(v["name"], v["color"])
        if error:
            v["error"] = error
            dlg.invalidate()
            return
        dialogs.close_dialog(dlg)
        if then:
            then()

    widgets: list[Widget] = [
        Label(
            "calform.name_label",
            Rect(20, c.y + 16, 110, 28),
            "Name:" if look == "macos" else "Calendar Name",
        ),
        TextField(
            "calform.name",
            Rect(140, c.y + 16, c.w - 160, 28),
            v["name"],
            lambda s: v.__setitem__("name", s),
            on_submit=ok,
        ),
        Label(
            "calform.color_label",
            Rect(20, c.y + 56, 110, 28),
            "Color:" if look == "macos" else "Color",
        ),
        Dropdown(
            "calform.color",
            Rect(140, c.y + 56, 160, 28),
            COLOR_NAMES,
            v["color"],
            lambda s: v.__setitem__("color", s),
        ),
        Label(
            "calform.error",
            Rect(20, c.y + 92, c.w - 40, 22),
            v.get("error", ""),
            color=(200, 40, 30),
        ),
        Button(
            "calform.cancel",
            Rect(c.w - 220, c.bottom - 44, 96, 30),
            "Cancel",
            lambda: dialogs.close_dialog(dlg),
        ),
        Button(
            "calform.ok",
            Rect(c.w - 116, c.bottom - 44, 96, 30),
            "OK" if look == "macos" else "Create",
            ok,
            primary=True,
        ),
    ]
    if look == "linux":  # GNOME Calendar imports from the same page
        widgets += [
            Label(
                "calform.import_label",
                Rect(20, c.y + 120, c.w - 40, 24),
                "Import a Calendar",
                bold=True,
            ),
            Label(
                "calform.import_hint",
                Rect(20, c.y + 144, c.w - 40, 22),
                "Alternatively, import events from a calendar file.",
                color=dlg.theme.color("muted"),
            ),
            Button(
                "calform.file",
                Rect(20, c.y + 172, 150, 30),
                "Select a File…",
                lambda: cmd.pick_ics(dlg),
            ),
        ]
    return widgets


def add_calendar(cmd: CalendarCommands, dlg: Window, c: Rect) -> list[Widget]:
    """Outlook's Add calendar: Create blank calendar, or Upload from file."""
    v = dlg.data
    nav = ListView(
        "addcal.nav",
        Rect(c.x + 10, c.y + 10, 190, c.h - 20),
        [Row(p, [p]) for p in ADD_CALENDAR_PAGES],
        selected=v["page"],
        on_select=lambda p: v.__setitem__("page", p),
        row_height=30,
    )
    x, w = c.x + 216, c.w - 232
    widgets: list[Widget] = [nav]
    if v["page"] == ADD_CALENDAR_PAGES[0]:
        widgets += _blank_page(cmd, dlg, x, w, c)
    else:
        widgets += _upload_page(cmd, dlg, x, w, c)
    widgets.append(
        Label(
            "addcal.error",
            Rect(x, c.bottom - 76, w, 22),
            v.get("error", ""),
            color=(200, 40, 30),
        )
    )
    widgets.append(
        Button(
            "addcal.cancel",
            Rect(c.w - 232, c.bottom - 44, 96, 30),
            "Cancel",
            lambda: dialogs.close_dialog(dlg),
        )
    )
    return widgets


def _blank_page(cmd: CalendarCommands, dlg: Window, x: int, w: int, c: Rect) -> list[Widget]:
    v = dlg.data

    def save() -> None:
        error = cmd.add_calendar(v["name"], v["color"])
        if error:
            v["error"] = error
            dlg.invalidate()
        else:
            dialogs.close_dialog(dlg)

    return [
        Label(
            "addcal.heading",
            Rect(x, c.y + 14, w, 26),
            "Create blank calendar",
            bold=True,
            size=15,
        ),
        Label("addcal.name_label", Rect(x, c.y + 50, w, 22), "Calendar name"),
        TextField(
            "addcal.name",
            Rect(x, c.y + 74, w, 28),
            v["name"],
            lambda s: v.__setitem__("name", s),
            on_submit=save,
            placeholder="Calendar name",
        ),
        Label("addcal.color_label", Rect(x, c.y + 112, w, 22), "Color"),
        Dropdown(
            "addcal.color",
            Rect(x, c.y + 136, 160, 28),
            COLOR_NAMES,
            v["color"],
            lambda s: v.__setitem__("color", s),
        ),
        Button("addcal.save", Rect(c.w - 128, c.bottom - 44, 96, 30), "Save", save, primary=True),
    ]


def _upload_page(cmd: CalendarCommands, dlg: Window, x: int, w: int, c: Rect) -> list[Widget]:
    v = dlg.data

    def browse() -> None:
        dialogs.open_file_dialog(
            dlg,
            folder="Downloads",
            on_open=lambda p: (v.__setitem__("file", p), dlg.invalidate()),
            extensions=(".ics",),
        )

    def do_import() -> None:
        events = parse_ics(cmd.desktop.fs.read(v["file"]) or "") if v["file"] else []
        if not events:
            v["error"] = "Choose an .ics file that contains events."
            dlg.invalidate()
            return
        dialogs.close_dialog(dlg)
        cmd.import_events(events, v["target"], dlg.modal_for)

    return [
        Label("addcal.heading", Rect(x, c.y + 14, w, 26), "Upload from file", bold=True, size=15),
        Label(
            "addcal.hint",
            Rect(x, c.y + 46, w, 22),
            "Import events from an .ics file.",
            color=dlg.theme.color("muted"),
        ),
        Button("addcal.browse", Rect(x, c.y + 76, 100, 30), "Browse", browse),
        Label(
            "addcal.file",
            Rect(x + 112, c.y + 76, w - 112, 30),
            paths.name(v["file"]) if v["file"] else "No file chosen",
        ),
        Label("addcal.target_label", Rect(x, c.y + 118, w, 22), "Import into"),
        Dropdown(
            "addcal.target",
            Rect(x, c.y + 142, 200, 28),
            cmd.calendar_names(),
            v["target"],
            lambda s: v.__setitem__("target", s),
        ),
        Button(
            "addcal.import",
            Rect(c.w - 128, c.bottom - 44, 96, 30),
            "Import",
            do_import,
            primary=True,
            enabled=bool(v["file"]),
        ),
    ]


def manage(cmd: CalendarCommands, dlg: Window, c: Rect) -> list[Widget]:
    """GNOME Calendar's Manage Calendars: the list, Add Calendar…, Remove Calendar."""
    v = dlg.data
    if v["selected"] not in cmd.calendar_names():
        v["selected"] = None
    lv = ListView(
        "manage.calendars",
        Rect(c.x + 16, c.y + 14, c.w - 32, c.h - 80),
        [Row(n, [f"     {n}"]) for n in cmd.calendar_names()],
        selected=v["selected"],
        on_select=lambda n: v.__setitem__("selected", n),
        row_height=30,
    )

    def remove() -> None:
        if v["selected"] and cmd.deletable(v["selected"]):
            cmd.delete_calendar(v["selected"])
            v["selected"] = None

    return [
        lv,
        ColorDots(
            lv,
            {cal["name"]: PALETTE.get(cal["color"], PALETTE["gray"]) for cal in cmd.calendars},
        ),
        Button(
            "manage.add",
            Rect(c.x + 16, c.bottom - 50, 130, 30),
            "Add Calendar…",
            lambda: cmd.calendar_form(dlg),
        ),
        Button(
            "manage.remove",
            Rect(c.x + 156, c.bottom - 50, 140, 30),
            "Remove Calendar",
            remove,
            enabled=bool(v["selected"]) and cmd.deletable(v["selected"] or ""),
        ),
        Button(
            "manage.done",
            Rect(c.w - 112, c.bottom - 50, 96, 30),
            "Done",
            lambda: dialogs.close_dialog(dlg),
            primary=True,
        ),
    ]


def import_target(
    cmd: CalendarCommands,
    parent: Window,
    events: list[dict[str, Any]],
    dlg: Window,
    c: Rect,
) -> list[Widget]:
    """The import sheet: the events of an .ics file and the calendar to add them to."""
    look = cmd.theme_name
    v = dlg.data

    def ok() -> None:
        dialogs.close_dialog(dlg)
        top = parent
        while top.modal_for is not None:  # GNOME: back to the main window
            dialogs.close_dialog(top)
            top = top.modal_for
        cmd.import_events(events, v["target"], top)

    names = ", ".join(e["title"] for e in events)
    message = (
        "Add events to calendar:" if look == "macos" else f"Import {len(events)} event(s) into:"
    )
    return [
        Label(
            "import.events",
            Rect(20, c.y + 12, c.w - 40, 24),
            fit_text(names, c.w - 40, 13),
            bold=True,
        ),
        Label("import.message", Rect(20, c.y + 44, 190, 28), message),
        Dropdown(
            "import.calendar",
            Rect(220, c.y + 44, c.w - 240, 28),
            cmd.calendar_names(),
            v["target"],
            lambda s: v.__setitem__("target", s),
        ),
        Button(
            "import.cancel",
            Rect(c.w - 220, c.bottom - 44, 96, 30),
            "Cancel",
            lambda: dialogs.close_dialog(dlg),
        ),
        Button(
            "import.ok",
            Rect(c.w - 116, c.bottom - 44, 96, 30),
            "OK" if look == "macos" else "Import",
            ok,
            primary=True,
        ),
    ]
