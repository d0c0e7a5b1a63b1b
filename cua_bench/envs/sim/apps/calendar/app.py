"""Calendar / Outlook Calendar / GNOME Calendar (row 4).

State (``tasks/templates/calendar.yaml``): ``events`` (title, date, start, end, location,
calendar, all_day, repeat, invitees, alert_minutes) and ``calendars`` (name, color). The
default calendar is Home (macOS), Calendar (Outlook) or Personal (GNOME).

One main window: the calendar list in a sidebar, a month grid of January-October 2027
(today is Monday 4 January 2027) with prev / Today / next, and events as chips in their
day cells (repeating events on every day they occur). An event changes only through the
event editor (a dialog that commits on OK / Save / Done), its context menu, the keyboard
(Delete, Copy, Paste, Duplicate) or a drag onto another day. Calendars are added and
removed with File > New Calendar and Edit > Delete (macOS), Add calendar and the list's
context menu (Outlook), and the Manage Calendars dialog (GNOME); .ics files come in
through File > Import (macOS), Add calendar > Upload from file (Outlook) and Manage
Calendars > Add Calendar > Import a Calendar (GNOME).

This module holds the state and what the UI does to it, and opens the dialogs; what is
drawn lives in ``views``.
"""

from __future__ import annotations

import datetime as dt
import random
import re
from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.apps.calendar.data import (
    ADD_CALENDAR_PAGES,
    DEFAULT_CALENDAR,
    DISTRACTOR_BLOCKS,
    DISTRACTOR_EVENTS,
    DISTRACTOR_PLACES,
    EXTRA_CALENDARS,
    PALETTE,
    event_order,
    occurrences,
    occurs_on,
    parse_ics,
)
from cua_bench.envs.sim.apps.calendar.views import calendars as calendar_views
from cua_bench.envs.sim.apps.calendar.views import event as event_views
from cua_bench.envs.sim.apps.calendar.views import main as main_views
from cua_bench.envs.sim.apps.calendar.widgets import MonthGrid
from cua_bench.envs.sim.dates import (
    TODAY,
    add_months,
    field_text,
    from_iso,
    iso,
    minutes,
    parse_date,
    parse_time,
    time_label,
)
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Menu, MenuItem, Panel, Widget
from cua_bench.envs.sim.window import Window


class CalendarApp(App):
    app_id = "calendar"
    icon_color = (235, 77, 61)
    icon_glyph = "4"
    default_size = (1040, 680)  # four event chips fit in a day cell in every look

    def __init__(self, desktop: Any, name: str) -> None:
        super().__init__(desktop, name)
        self.clip: dict[str, Any] | None = None  # the event Copy put on the pasteboard

    # ---------------------------------------------------------------- state

    def initial_state(self) -> dict[str, Any]:
        return {
            "events": [],
            "calendars": [{"name": DEFAULT_CALENDAR[self.desktop.theme.name], "color": "blue"}],
        }

    def seed(self, rng: random.Random) -> None:
        for name, color in rng.sample(EXTRA_CALENDARS, k=rng.randint(1, 2)):
            self.calendars.append({"name": name, "color": color})
        names = [c["name"] for c in self.calendars]
        span = (dt.date(2027, 10, 31) - TODAY).days
        days = sorted(rng.sample(range(span), k=rng.randint(8, 13)))  # one event a day at most
        titles = rng.sample(DISTRACTOR_EVENTS, k=len(days))
        for offset, title in zip(days, titles, strict=True):
            all_day = rng.random() < 0.2
            start, end = rng.choice(DISTRACTOR_BLOCKS)
            self.events.append(
                self._event(
                    title,
                    TODAY + dt.timedelta(days=offset),
                    None if all_day else start,
                    None if all_day else end,
                    location=rng.choice(DISTRACTOR_PLACES),
                    calendar=rng.choice(names),
                )
            )
        if rng.random() < 0.4:  # a weekly class, so repeating events show up on screen
            first = TODAY + dt.timedelta(days=rng.randint(1, 6))
            self.events.append(
                self._event("Swim practice", first, "18:00", "19:00", repeat="weekly")
            )

    def _event(
        self,
        title: str,
        day: dt.date,
        start: str | None,
        end: str | None,
        *,
        location: str = "",
        calendar: str | None = None,
        repeat: str = "none",
    ) -> dict[str, Any]:
        return {
            "title": title,
            "date": iso(day),
            "start": start,
            "end": end,
            "location": location,
            "calendar": calendar or self.default_calendar,
            "all_day": start is None,
            "repeat": repeat,
            "invitees": [],
            "alert_minutes": None,
        }

    @property
    def events(self) -> list[dict[str, Any]]:
        return self.state.setdefault("events", [])

    @property
    def calendars(self) -> list[dict[str, Any]]:
        return self.state.setdefault("calendars", [])

    @property
    def default_calendar(self) -> str:
        return DEFAULT_CALENDAR[self.theme_name]

    def calendar_names(self) -> list[str]:
        return [c["name"] for c in self.calendars]

    def calendar_rgb(self, name: str | None) -> tuple[int, ...]:
        cal = next((c for c in self.calendars if c["name"] == name), None)
        return PALETTE.get(cal["color"] if cal else "gray", PALETTE["gray"])

    def events_on(self, day: dt.date) -> list[dict[str, Any]]:
        return sorted((e for e in self.events if occurs_on(e, day)), key=event_order)

    def events_between(self, first: dt.date, last: dt.date) -> dict[dt.date, list[dict[str, Any]]]:
        """The events of each day from ``first`` to ``last``, in the order a day lists them."""
        days: dict[dt.date, list[dict[str, Any]]] = {}
        for ev in sorted(self.events, key=event_order):
            for day in occurrences(ev, first, last):
                days.setdefault(day, []).append(ev)
        return days

    # ---------------------------------------------------------------- windows

    def open_main(self, rng: random.Random | None = None) -> Window:
        data = {
            "month": [TODAY.year, TODAY.month],
            "day": iso(TODAY),
            "selected": None,
            "selected_cal": None,
        }
        return self.open_window(self.name, rng=rng, data=data)

    def sync(self) -> None:
        for win in self.main_windows():
            sel = win.data.get("selected")
            if sel is not None and not any(e is sel for e in self.events):
                win.data["selected"] = None
                win.invalidate()
            if win.data.get("selected_cal") not in (None, *self.calendar_names()):
                win.data["selected_cal"] = None
                win.invalidate()

    def shift_month(self, win: Window, delta: int) -> None:
        win.data["month"] = list(add_months(*win.data["month"], delta))
        self.touch()

    def show_date(self, win: Window, day: dt.date) -> None:
        win.data["month"] = [day.year, day.month]
        self.touch()

    def go_today(self, win: Window) -> None:
        win.data.update(month=[TODAY.year, TODAY.month], day=iso(TODAY))
        self.touch()

    # ---------------------------------------------------------------- actions

    def select(self, win: Window, ev: dict[str, Any] | None, day: dt.date | None = None) -> None:
        win.data.update(selected=ev, selected_cal=None)
        if day is not None:
            win.data["day"] = iso(day)
        self.touch()

    def chip_clicked(self, win: Window, ev: dict[str, Any], day: dt.date) -> None:
        self.select(win, ev, day)
        if self.theme_name == "linux":  # GNOME Calendar opens a summary popover on click
            self.popover(win, ev, day)

    def chip_opened(self, win: Window, ev: dict[str, Any], day: dt.date) -> None:
        self.select(win, ev, day)
        if self.theme_name == "linux":
            self.popover(win, ev, day)
        else:
            self.editor(win, ev)

    def day_clicked(self, win: Window, day: dt.date) -> None:
        win.data.update(day=iso(day), selected=None)
        self.touch()

    def day_opened(self, win: Window, day: dt.date) -> None:
        self.day_clicked(win, day)
        self.editor(win, None, day)

    def delete_event(self, ev: dict[str, Any]) -> None:
        self.state["events"] = [e for e in self.events if e is not ev]
        self.touch()

    def delete_selected(self, win: Window) -> None:
        sel = win.data.get("selected")
        if sel is not None:
            self.delete_event(sel)
        elif win.data.get("selected_cal"):
            self.confirm_delete_calendar(win, win.data["selected_cal"])

    def copy_selected(self, win: Window) -> None:
        sel = win.data.get("selected")
        if sel is not None:
            self.clip = {**sel, "invitees": list(sel.get("invitees") or [])}

    def paste(self, win: Window, day: dt.date | None = None) -> None:
        if self.clip is None:
            return
        day = day or from_iso(win.data.get("day")) or TODAY
        ev = {**self.clip, "invitees": list(self.clip.get("invitees") or []), "date": iso(day)}
        self.events.append(ev)
        self.select(win, ev, day)

    def duplicate(self, win: Window, ev: dict[str, Any] | None = None) -> None:
        ev = ev or win.data.get("selected")
        if ev is not None:
            copy = {**ev, "invitees": list(ev.get("invitees") or [])}
            self.events.append(copy)
            self.select(win, copy)

    def move_to_day(self, win: Window, ev: dict[str, Any], day: dt.date) -> None:
        if any(e is ev for e in self.events):
            ev["date"] = iso(day)
            self.select(win, ev, day)

    def move_to_calendar(self, ev: dict[str, Any], name: str) -> None:
        ev["calendar"] = name
        self.touch()

    def add_calendar(self, name: str, color: str) -> str | None:
        """Add a calendar; an error message when the name cannot be used."""
        name = name.strip()
        if not name:
            return "Enter a name for the calendar."
        if name.casefold() in (n.casefold() for n in self.calendar_names()):
            return f"A calendar named “{name}” already exists."
        self.calendars.append({"name": name, "color": color})
        self.touch()
        return None

    def deletable(self, name: str) -> bool:
        return (
            self.theme_name == "macos" and len(self.calendars) > 1 or name != self.default_calendar
        )

    def delete_calendar(self, name: str) -> None:
        """Remove a calendar with its events (what every one of these apps does)."""
        self.state["calendars"] = [c for c in self.calendars if c["name"] != name]
        self.state["events"] = [e for e in self.events if e.get("calendar") != name]
        self.touch()

    def confirm_delete_calendar(self, win: Window, name: str) -> None:
        if not self.deletable(name):
            return
        text = {
            "macos": f"Are you sure you want to delete the calendar “{name}”?",
            "windows": f"Delete “{name}”? Its events will be deleted too.",
            "linux": f"Remove the calendar “{name}” and its events?",
        }[self.theme_name]
        dialogs.confirm_dialog(
            win,
            text,
            [
                ("cancel", "Cancel", None, False),
                ("delete", "Delete", lambda: self.delete_calendar(name), True),
            ],
        )

    def grid_key(self, win: Window, key: str, mods: frozenset[str]) -> bool:
        if key in ("delete", "backspace") and not mods:
            self.delete_selected(win)
            return True
        if "mod" in mods and key in ("c", "v", "d"):
            {"c": self.copy_selected, "v": self.paste, "d": self.duplicate}[key](win)
            return True
        if key in ("left", "right") and "mod" in mods:
            self.shift_month(win, 1 if key == "right" else -1)
            return True
        return False

    # ---------------------------------------------------------------- menus

    def chip_menu(self, win: Window, ev: dict[str, Any], day: dt.date) -> list[MenuItem]:
        self.select(win, ev, day)
        return main_views.chip_menu(self, win, ev, day)

    def more_menu(
        self, win: Window, day: dt.date, hidden: list[dict[str, Any]], anchor: Rect
    ) -> None:
        """The events a full day cell could not show, as a menu that opens them."""
        items = main_views.more_items(self, win, day, hidden)
        self.desktop.open_popup(
            items, Rect(anchor.x, anchor.bottom, anchor.w, 0), owner=win, popup_id="ctx:cal.more"
        )

    def day_menu(self, win: Window, day: dt.date) -> list[MenuItem]:
        self.day_clicked(win, day)
        return main_views.day_menu(self, win, day)

    def calendar_menu(self, win: Window, name: str) -> list[MenuItem]:
        self.select_calendar(win, name)
        return main_views.calendar_menu(self, win, name)

    def select_calendar(self, win: Window, name: str) -> None:
        win.data.update(selected_cal=name, selected=None)
        self.touch()

    def menus(self, win: Window) -> list[Menu]:
        return main_views.menus(self, win)

    # ---------------------------------------------------------------- main view

    def build(self, win: Window) -> Widget:
        return main_views.main_window(self, win)

    # ---------------------------------------------------------------- event editor

    def new_event(self, win: Window) -> None:
        self.editor(win, None, from_iso(win.data.get("day")) or TODAY)

    def editor(self, win: Window, ev: dict[str, Any] | None, day: dt.date | None = None) -> Window:
        """The event editor: every field of an event, committed by OK / Save / Done."""
        look = self.theme_name
        if ev is not None:
            values = {
                "title": str(ev.get("title", "")),
                "location": str(ev.get("location") or ""),
                "date": field_text(from_iso(ev.get("date")), look),
                "all_day": bool(ev.get("all_day")),
                "start": time_label(ev.get("start")) or "9:00 AM",
                "end": time_label(ev.get("end")) or "10:00 AM",
                "calendar": ev.get("calendar") or self.default_calendar,
                "repeat": ev.get("repeat") or "none",
                "alert": ev.get("alert_minutes"),
                "invitees": ", ".join(ev.get("invitees") or []),
            }
        else:
            values = {
                "title": "",
                "location": "",
                "date": field_text(day or TODAY, look),
                "all_day": False,
                "start": "9:00 AM",
                "end": "10:00 AM",
                "calendar": self.default_calendar,
                "repeat": "none",
                "alert": None,
                "invitees": "",
            }
        new_title = {"macos": "New Event", "windows": "New event", "linux": "New Event"}[look]
        title = (
            new_title
            if ev is None
            else {"macos": values["title"], "windows": "Edit event", "linux": "Edit Event"}[look]
        )
        dlg = dialogs.open_dialog(
            win,
            title,
            (540, 530),
            lambda dlg: event_views.editor(self, dlg),
            {"values": values, "event": ev, "error": "", "main": win},
        )
        dlg.focus_id = "event.title"
        dlg.ui["event.title"] = {"caret": len(values["title"]), "anchor": 0}
        return dlg

    def commit_editor(self, dlg: Window) -> str | None:
        """Apply the editor's values; an error message (and nothing applied) when invalid."""
        v = dlg.data["values"]
        day = parse_date(v["date"])
        if day is None:
            return "Enter a date such as " + field_text(TODAY, self.theme_name) + "."
        start = end = None
        if not v["all_day"]:
            start, end = parse_time(v["start"]), parse_time(v["end"])
            if start is None or end is None:
                return "Enter times such as 9:00 AM."
            if minutes(end) <= minutes(start):
                return "The event ends before it starts."
        fields = {
            "title": v["title"].strip() or "New Event",
            "date": iso(day),
            "start": start,
            "end": end,
            "location": v["location"].strip(),
            "calendar": v["calendar"],
            "all_day": bool(v["all_day"]),
            "repeat": v["repeat"],
            "invitees": [p.strip() for p in re.split(r"[,;]", v["invitees"]) if p.strip()],
            "alert_minutes": v["alert"],
        }
        ev = dlg.data["event"]
        if ev is None or not any(e is ev for e in self.events):
            ev = dict(fields)
            self.events.append(ev)
        else:
            ev.update(fields)
        dialogs.close_dialog(dlg)
        main = dlg.data["main"]
        main.data["month"] = [day.year, day.month]  # the calendar shows the event it saved
        self.select(main, ev, day)
        return None

    def editor_delete(self, dlg: Window) -> None:
        ev = dlg.data["event"]
        dialogs.close_dialog(dlg)
        if ev is not None:
            self.delete_event(ev)

    def popover(self, win: Window, ev: dict[str, Any], day: dt.date) -> Window:
        """GNOME Calendar's event summary: what, when, where, and Edit…."""
        dlg = dialogs.open_dialog(
            win, "", (320, 190), lambda dlg: event_views.popover(self, win, ev, dlg), {}
        )
        grid = win.widget("cal.grid")
        chip = grid.chip_rect(ev, day) if isinstance(grid, MonthGrid) else None
        if chip is not None:  # next to the chip, like a popover
            r = win.to_screen(chip)
            area = self.desktop.work_area
            x = r.right + 6 if r.right + 6 + dlg.rect.w <= area.right else r.x - dlg.rect.w - 6
            y = min(max(area.y, r.y - 20), area.bottom - dlg.rect.h)
            dlg.rect = Rect(max(area.x, x), y, dlg.rect.w, dlg.rect.h)
        return dlg

    # ---------------------------------------------------------------- calendars

    def _small_dialog(
        self,
        parent: Window,
        title: str,
        size: tuple[int, int],
        build: Callable[[Window, Rect], list[Widget]],
        data: dict[str, Any],
    ) -> Window:
        """A dialog whose ``build`` lays out everything (buttons included)."""

        def view(dlg: Window) -> Widget:
            dlg.data.setdefault("cancel", lambda: dialogs.close_dialog(dlg))
            return Panel("small", dlg.content(), build(dlg, dlg.content()))

        return dialogs.open_dialog(parent, title, size, view, data)

    def calendar_form(self, parent: Window, then: Callable[[], None] | None = None) -> Window:
        """New Calendar (macOS) / Add Calendar (GNOME): a name and a colour."""
        look = self.theme_name
        title = "New Calendar" if look == "macos" else "Add Calendar"
        dlg = self._small_dialog(
            parent,
            title,
            (460, 300 if look == "linux" else 200),
            lambda dlg, c: calendar_views.calendar_form(self, dlg, c, then),
            {"name": "Untitled" if look == "macos" else "", "color": "green", "error": ""},
        )
        dlg.focus_id = "calform.name"
        dlg.ui["calform.name"] = {"caret": len(dlg.data["name"]), "anchor": 0}
        return dlg

    def add_calendar_dialog(self, win: Window) -> Window:
        """Outlook's Add calendar: Create blank calendar, or Upload from file."""
        data = {
            "page": ADD_CALENDAR_PAGES[0],
            "name": "",
            "color": "green",
            "file": None,
            "target": self.default_calendar,
            "error": "",
        }
        return self._small_dialog(
            win,
            "Add calendar",
            (640, 340),
            lambda dlg, c: calendar_views.add_calendar(self, dlg, c),
            data,
        )

    def manage_dialog(self, win: Window) -> Window:
        """GNOME Calendar's Manage Calendars: the list, Add Calendar…, Remove Calendar."""
        return self._small_dialog(
            win,
            "Manage Calendars",
            (520, 420),
            lambda dlg, c: calendar_views.manage(self, dlg, c),
            {"selected": None},
        )

    # ---------------------------------------------------------------- import

    def import_dialog(self, win: Window) -> None:
        """macOS File > Import…: pick an .ics file, then the calendar to add it to."""
        dialogs.open_file_dialog(
            win,
            folder="Downloads",
            on_open=lambda p: self.pick_target(win, p),
            extensions=(".ics",),
        )

    def pick_ics(self, parent: Window) -> None:
        dialogs.open_file_dialog(
            parent,
            folder="Downloads",
            on_open=lambda p: self.pick_target(parent, p),
            extensions=(".ics",),
        )

    def pick_target(self, parent: Window, path: str) -> None:
        events = parse_ics(self.desktop.fs.read(path) or "")
        if not events:
            dialogs.confirm_dialog(
                parent,
                f"“{paths.name(path)}” doesn’t contain any events.",
                [("ok", "OK", None, True)],
            )
            return
        look = self.theme_name
        title = "Import" if look == "macos" else "Import Files…"
        self._small_dialog(
            parent,
            title,
            (480, 170),
            lambda dlg, c: calendar_views.import_target(self, parent, events, dlg, c),
            {"target": self.default_calendar},
        )

    def import_events(
        self, events: list[dict[str, Any]], calendar: str, win: Window | None
    ) -> None:
        for ev in events:
            self.events.append({**ev, "calendar": calendar})
        if win is not None and events and not win.is_dialog:
            day = from_iso(events[0]["date"]) or TODAY
            win.data["month"] = [day.year, day.month]
            self.select(win, self.events[-len(events)], day)
        self.touch()
