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
"""

from __future__ import annotations

import datetime as dt
import random
import re
from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps._calendar_data import (
    ALERTS,
    COLOR_NAMES,
    DEFAULT_CALENDAR,
    DISTRACTOR_BLOCKS,
    DISTRACTOR_EVENTS,
    DISTRACTOR_PLACES,
    EXTRA_CALENDARS,
    FIELD_LABELS,
    OK_LABEL,
    PALETTE,
    REPEAT_LABELS,
    REPEATS,
    event_order,
    occurrences,
    occurs_on,
    parse_ics,
)
from cua_bench.envs.sim.apps._calendar_oracle import CalendarOracle
from cua_bench.envs.sim.apps._calendar_widgets import ColorDots, MonthGrid
from cua_bench.envs.sim.widgets.context import ContextListView
from cua_bench.envs.sim.dates import (
    MONTHS,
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
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.text import fit_text
from cua_bench.envs.sim.widgets import (
    Button,
    Checkbox,
    Dropdown,
    Label,
    ListView,
    Menu,
    MenuItem,
    Panel,
    Row,
    TextField,
    Toggle,
    Widget,
)
from cua_bench.envs.sim.window import Window


class CalendarApp(CalendarOracle, App):
    app_id = "calendar"
    icon_color = (235, 77, 61)
    icon_glyph = "4"
    default_size = (1040, 680)  # four event chips fit in a day cell in every look
    near_misses = ("skip_commit", "wrong_place")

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
        open_label = {"macos": "Get Info", "windows": "Open", "linux": "Open"}[self.theme_name]
        items = [
            MenuItem(open_label, action=lambda: self.chip_opened(win, ev, day)),
            MenuItem("Copy", action=lambda: self.copy_selected(win), separator_before=True),
            MenuItem(
                "Duplicate event" if self.theme_name == "windows" else "Duplicate",
                action=lambda: self.duplicate(win, ev),
            ),
            MenuItem("Delete", action=lambda: self.delete_event(ev)),
        ]
        if self.theme_name == "macos":  # Calendar lists the calendars to move the event to
            for i, name in enumerate(self.calendar_names()):
                items.append(
                    MenuItem(
                        name,
                        action=lambda n=name: self.move_to_calendar(ev, n),
                        checked=ev.get("calendar") == name,
                        separator_before=i == 0,
                        id=f"calendar:{name}",
                    )
                )
        return items

    def more_menu(
        self, win: Window, day: dt.date, hidden: list[dict[str, Any]], anchor: Rect
    ) -> None:
        """The events a full day cell could not show, as a menu that opens them."""
        items = [
            MenuItem(
                f"{'' if ev.get('all_day') else time_label(ev.get('start')) + ' '}{ev['title']}",
                action=lambda ev=ev: self.chip_opened(win, ev, day),
            )
            for ev in hidden
        ]
        self.desktop.open_popup(
            items, Rect(anchor.x, anchor.bottom, anchor.w, 0), owner=win, popup_id="ctx:cal.more"
        )

    def day_menu(self, win: Window, day: dt.date) -> list[MenuItem]:
        self.day_clicked(win, day)
        new = {"macos": "New Event", "windows": "New event", "linux": "New Event…"}[self.theme_name]
        return [
            MenuItem(new, action=lambda: self.day_opened(win, day)),
            MenuItem("Paste", action=lambda: self.paste(win, day), enabled=self.clip is not None),
        ]

    def calendar_menu(self, win: Window, name: str) -> list[MenuItem]:
        self.select_calendar(win, name)
        if self.theme_name == "linux":
            return [MenuItem("Manage Calendars…", action=lambda: self.manage_dialog(win))]
        label = "Delete" if self.theme_name == "macos" else "Delete calendar"
        return [
            MenuItem(
                label,
                action=lambda: self.confirm_delete_calendar(win, name),
                enabled=self.deletable(name),
            )
        ]

    def select_calendar(self, win: Window, name: str) -> None:
        win.data.update(selected_cal=name, selected=None)
        self.touch()

    def menus(self, win: Window) -> list[Menu]:
        if win.is_dialog:
            return []
        sel = win.data.get("selected") is not None
        look = self.theme_name
        nav = [
            MenuItem(
                "Go to Today" if look != "windows" else "Go to today",
                action=lambda: self.go_today(win),
                shortcut=("mod", "t"),
            ),
            MenuItem(
                "Next Month" if look != "windows" else "Next month",
                action=lambda: self.shift_month(win, 1),
            ),
            MenuItem(
                "Previous Month" if look != "windows" else "Previous month",
                action=lambda: self.shift_month(win, -1),
            ),
        ]
        if look == "macos":
            return [
                Menu(
                    "File",
                    [
                        MenuItem(
                            "New Event", action=lambda: self.new_event(win), shortcut=("mod", "n")
                        ),
                        MenuItem(
                            "New Calendar",
                            action=lambda: self.calendar_form(win),
                            shortcut=("mod", "alt", "n"),
                        ),
                        MenuItem(
                            "Import…", action=lambda: self.import_dialog(win), separator_before=True
                        ),
                    ],
                ),
                Menu(
                    "Edit",
                    [
                        MenuItem(
                            "Copy",
                            action=lambda: self.copy_selected(win),
                            shortcut=("mod", "c"),
                            enabled=sel,
                        ),
                        MenuItem(
                            "Paste",
                            action=lambda: self.paste(win),
                            shortcut=("mod", "v"),
                            enabled=self.clip is not None,
                        ),
                        MenuItem(
                            "Duplicate",
                            action=lambda: self.duplicate(win),
                            shortcut=("mod", "d"),
                            enabled=sel,
                        ),
                        MenuItem(
                            "Delete",
                            action=lambda: self.delete_selected(win),
                            enabled=sel or bool(win.data.get("selected_cal")),
                        ),
                        MenuItem(
                            "Get Info",
                            action=lambda: self.editor(win, win.data["selected"]),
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
                        MenuItem(
                            "New event", action=lambda: self.new_event(win), shortcut=("mod", "n")
                        ),
                        MenuItem("Add calendar…", action=lambda: self.add_calendar_dialog(win)),
                        MenuItem(
                            "Delete",
                            action=lambda: self.delete_selected(win),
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
                    MenuItem(
                        "New Event…", action=lambda: self.new_event(win), shortcut=("mod", "n")
                    ),
                    MenuItem("Manage Calendars…", action=lambda: self.manage_dialog(win)),
                    nav[0],
                ],
            )
        ]

    # ---------------------------------------------------------------- main view

    def build(self, win: Window) -> Widget:
        c = win.content()
        side = 200
        children: list[Widget] = [self._sidebar(win, Rect(c.x, c.y, side, c.h))]
        children.append(self._toolbar(win, Rect(c.x + side, c.y, c.w - side, 44)))
        year, month = win.data["month"]
        children.append(
            MonthGrid(
                "cal.grid",
                Rect(c.x + side, c.y + 44, c.w - side, c.h - 44),
                self,
                year,
                month,
                selected=win.data.get("selected"),
                day=from_iso(win.data.get("day")),
            )
        )
        return Panel("cal", c, children)

    def _sidebar(self, win: Window, r: Rect) -> Widget:
        t = win.theme
        look = self.theme_name
        widgets: list[Widget] = []
        y = r.y + 12
        if look == "windows":
            widgets.append(
                Button(
                    "cal.new_event",
                    Rect(r.x + 12, y, r.w - 24, 32),
                    "New event",
                    lambda: self.new_event(win),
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
        rows = [Row(c["name"], [f"     {c['name']}"]) for c in self.calendars]
        lv = ContextListView(
            "cal.calendars",
            Rect(r.x + 6, y, r.w - 12, min(26 * max(1, len(rows)), r.bottom - y - 60)),
            rows,
            selected=win.data.get("selected_cal"),
            on_select=lambda n: self.select_calendar(win, n),
            context=lambda n: self.calendar_menu(win, n),
            row_height=26,
        )
        widgets += [
            lv,
            ColorDots(
                lv, {c["name"]: PALETTE.get(c["color"], PALETTE["gray"]) for c in self.calendars}
            ),
        ]
        if look == "windows":
            widgets.append(
                Button(
                    "cal.add_calendar",
                    Rect(r.x + 12, lv.rect.bottom + 10, r.w - 24, 28),
                    "Add calendar",
                    lambda: self.add_calendar_dialog(win),
                )
            )
        return Panel("cal.sidebar", r, widgets, color=t.color("sidebar"))

    def _toolbar(self, win: Window, r: Rect) -> Widget:
        look = self.theme_name
        year, month = win.data["month"]
        widgets: list[Widget] = []
        x = r.x + 14
        if look == "linux":
            widgets.append(
                Button("cal.add", Rect(x, r.y + 8, 32, 28), "+", lambda: self.new_event(win))
            )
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
                Button("cal.add", Rect(right, r.y + 8, 32, 28), "+", lambda: self.new_event(win))
            )
            right -= 12
        for wid, text, width, action in (
            ("cal.next", "›", 32, lambda: self.shift_month(win, 1)),
            ("cal.today", "Today", 64, lambda: self.go_today(win)),
            ("cal.prev", "‹", 32, lambda: self.shift_month(win, -1)),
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
            self._editor_view,
            {"values": values, "event": ev, "error": "", "main": win},
        )
        dlg.focus_id = "event.title"
        dlg.ui["event.title"] = {"caret": len(values["title"]), "anchor": 0}
        return dlg

    def _editor_view(self, dlg: Window) -> Widget:
        look = self.theme_name
        c = dlg.content()
        v = dlg.data["values"]
        labels = FIELD_LABELS[look]
        lx, fx, fw = 24, 150, c.w - 174

        def setter(key: str) -> Callable[[Any], None]:
            return lambda value: v.__setitem__(key, value)

        def save() -> None:
            error = self._commit_editor(dlg)
            if error:
                dlg.data["error"] = error
                dlg.invalidate()

        def cancel() -> None:
            dialogs.close_dialog(dlg)

        dlg.data["submit"], dlg.data["cancel"] = save, cancel
        widgets: list[Widget] = []
        y = c.y + 14

        def label(key: str, top: int) -> None:
            widgets.append(
                Label(
                    f"event.{key}_label",
                    Rect(lx, top, fx - lx - 10, 28),
                    labels[key],
                    align="right",
                )
            )

        def text(key: str, placeholder: str = "") -> None:
            nonlocal y
            label(key, y)
            widgets.append(
                TextField(
                    f"event.{key}",
                    Rect(fx, y, fw, 28),
                    v[key],
                    setter(key),
                    on_submit=save,
                    placeholder=placeholder,
                )
            )
            y += 40

        def choice(key: str, options: list[str], value: str, pick: Callable[[str], None]) -> None:
            nonlocal y
            label(key, y)
            widgets.append(
                Dropdown(f"event.{key}", Rect(fx, y, min(fw, 240), 28), options, value, pick)
            )
            y += 40

        placeholders = {
            "macos": ("New Event", "Add Location"),
            "windows": ("Add a title", "Add a location"),
            "linux": ("Unnamed event", "Add location"),
        }[look]
        text("title", placeholders[0])
        text("location", placeholders[1])
        text("date")
        toggle_cls = Checkbox if look == "macos" else Toggle
        widgets.append(
            toggle_cls(
                "event.all_day",
                Rect(fx, y, 140 if look != "macos" else 120, 28),
                labels["all_day"],
                v["all_day"],
                lambda on: (v.__setitem__("all_day", on), dlg.invalidate()),
            )
        )
        y += 40
        for key in ("start", "end"):
            label(key, y)
            widgets[-1].visible = not v["all_day"]
            widgets.append(
                TextField(
                    f"event.{key}",
                    Rect(fx, y, 140, 28),
                    v[key],
                    setter(key),
                    on_submit=save,
                    visible=not v["all_day"],
                )
            )
            y += 40
        repeat_labels = REPEAT_LABELS[look]
        choice(
            "repeat",
            repeat_labels,
            repeat_labels[REPEATS.index(v["repeat"])]
            if v["repeat"] in REPEATS
            else repeat_labels[0],
            lambda lbl: v.__setitem__("repeat", REPEATS[repeat_labels.index(lbl)]),
        )
        choice("calendar", self.calendar_names(), v["calendar"], setter("calendar"))
        alerts = ALERTS[look]
        current = next((lbl for m, lbl in alerts if m == v["alert"]), alerts[0][1])
        choice(
            "alert",
            [lbl for _, lbl in alerts],
            current,
            lambda lbl: v.__setitem__("alert", dict((b, a) for a, b in alerts)[lbl]),
        )
        if labels["invitees"]:
            text("invitees", "name@example.com")
        widgets.append(
            Label(
                "event.error",
                Rect(lx, c.bottom - 80, c.w - 48, 24),
                dlg.data.get("error", ""),
                color=(200, 40, 30),
            )
        )
        widgets.append(
            Button("event.cancel", Rect(c.w - 220, c.bottom - 44, 96, 30), "Cancel", cancel)
        )
        widgets.append(
            Button(
                "event.ok",
                Rect(c.w - 116, c.bottom - 44, 96, 30),
                OK_LABEL[look] if dlg.data["event"] or look != "linux" else "Add",
                save,
                primary=True,
            )
        )
        if dlg.data["event"] is not None and look != "macos":
            widgets.append(
                Button(
                    "event.delete",
                    Rect(20, c.bottom - 44, 120, 30),
                    "Delete" if look == "windows" else "Delete Event",
                    lambda: self._editor_delete(dlg),
                )
            )
        return Panel("event", c, widgets)

    def _commit_editor(self, dlg: Window) -> str | None:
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

    def _editor_delete(self, dlg: Window) -> None:
        ev = dlg.data["event"]
        dialogs.close_dialog(dlg)
        if ev is not None:
            self.delete_event(ev)

    def popover(self, win: Window, ev: dict[str, Any], day: dt.date) -> Window:
        """GNOME Calendar's event summary: what, when, where, and Edit…."""

        def view(dlg: Window) -> Widget:
            c = dlg.content()
            when = field_text(from_iso(ev.get("date")), "linux")
            if not ev.get("all_day"):
                when += f", {time_label(ev.get('start'))} – {time_label(ev.get('end'))}"
            lines = [when, ev.get("location") or "", f"Calendar: {ev.get('calendar')}"]
            lines = [line for line in lines if line]

            def edit() -> None:
                dialogs.close_dialog(dlg)
                self.editor(win, ev)

            dlg.data["cancel"] = lambda: dialogs.close_dialog(dlg)
            widgets: list[Widget] = [
                Label(
                    "popover.title",
                    Rect(16, c.y + 10, c.w - 32, 24),
                    str(ev.get("title")),
                    bold=True,
                )
            ]
            for i, text in enumerate(lines):
                widgets.append(
                    Label(
                        f"popover.line{i}",
                        Rect(16, c.y + 38 + 22 * i, c.w - 32, 22),
                        text,
                        color=dlg.theme.color("muted"),
                    )
                )
            widgets.append(
                Button(
                    "popover.edit",
                    Rect(c.w - 106, c.bottom - 40, 90, 28),
                    "Edit…",
                    edit,
                    primary=True,
                )
            )
            return Panel("popover", c, widgets)

        dlg = dialogs.open_dialog(win, "", (320, 190), view, {})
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

        def build(dlg: Window, c: Rect) -> list[Widget]:
            v = dlg.data

            def ok() -> None:
                error = self.add_calendar(v["name"], v["color"])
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
                        lambda: self.pick_ics(dlg),
                    ),
                ]
            return widgets

        title = "New Calendar" if look == "macos" else "Add Calendar"
        dlg = self._small_dialog(
            parent,
            title,
            (460, 300 if look == "linux" else 200),
            build,
            {"name": "Untitled" if look == "macos" else "", "color": "green", "error": ""},
        )
        dlg.focus_id = "calform.name"
        dlg.ui["calform.name"] = {"caret": len(dlg.data["name"]), "anchor": 0}
        return dlg

    def add_calendar_dialog(self, win: Window) -> Window:
        """Outlook's Add calendar: Create blank calendar, or Upload from file."""
        pages = ["Create blank calendar", "Upload from file"]

        def build(dlg: Window, c: Rect) -> list[Widget]:
            v = dlg.data
            nav = ListView(
                "addcal.nav",
                Rect(c.x + 10, c.y + 10, 190, c.h - 20),
                [Row(p, [p]) for p in pages],
                selected=v["page"],
                on_select=lambda p: v.__setitem__("page", p),
                row_height=30,
            )
            x, w = c.x + 216, c.w - 232
            widgets: list[Widget] = [nav]
            if v["page"] == pages[0]:
                widgets += self._blank_page(dlg, x, w, c)
            else:
                widgets += self._upload_page(dlg, x, w, c)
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

        data = {
            "page": pages[0],
            "name": "",
            "color": "green",
            "file": None,
            "target": self.default_calendar,
            "error": "",
        }
        return self._small_dialog(win, "Add calendar", (640, 340), build, data)

    def _blank_page(self, dlg: Window, x: int, w: int, c: Rect) -> list[Widget]:
        v = dlg.data

        def save() -> None:
            error = self.add_calendar(v["name"], v["color"])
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
            Button(
                "addcal.save", Rect(c.w - 128, c.bottom - 44, 96, 30), "Save", save, primary=True
            ),
        ]

    def _upload_page(self, dlg: Window, x: int, w: int, c: Rect) -> list[Widget]:
        v = dlg.data

        def browse() -> None:
            dialogs.open_file_dialog(
                dlg,
                folder="Downloads",
                on_open=lambda p: (v.__setitem__("file", p), dlg.invalidate()),
                extensions=(".ics",),
            )

        def do_import() -> None:
            events = parse_ics(self.desktop.fs.read(v["file"]) or "") if v["file"] else []
            if not events:
                v["error"] = "Choose an .ics file that contains events."
                dlg.invalidate()
                return
            dialogs.close_dialog(dlg)
            self.import_events(events, v["target"], dlg.modal_for)

        return [
            Label(
                "addcal.heading", Rect(x, c.y + 14, w, 26), "Upload from file", bold=True, size=15
            ),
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
                self.calendar_names(),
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

    def manage_dialog(self, win: Window) -> Window:
        """GNOME Calendar's Manage Calendars: the list, Add Calendar…, Remove Calendar."""

        def build(dlg: Window, c: Rect) -> list[Widget]:
            v = dlg.data
            if v["selected"] not in self.calendar_names():
                v["selected"] = None
            lv = ListView(
                "manage.calendars",
                Rect(c.x + 16, c.y + 14, c.w - 32, c.h - 80),
                [Row(n, [f"     {n}"]) for n in self.calendar_names()],
                selected=v["selected"],
                on_select=lambda n: v.__setitem__("selected", n),
                row_height=30,
            )

            def remove() -> None:
                if v["selected"] and self.deletable(v["selected"]):
                    self.delete_calendar(v["selected"])
                    v["selected"] = None

            return [
                lv,
                ColorDots(
                    lv,
                    {
                        cal["name"]: PALETTE.get(cal["color"], PALETTE["gray"])
                        for cal in self.calendars
                    },
                ),
                Button(
                    "manage.add",
                    Rect(c.x + 16, c.bottom - 50, 130, 30),
                    "Add Calendar…",
                    lambda: self.calendar_form(dlg),
                ),
                Button(
                    "manage.remove",
                    Rect(c.x + 156, c.bottom - 50, 140, 30),
                    "Remove Calendar",
                    remove,
                    enabled=bool(v["selected"]) and self.deletable(v["selected"] or ""),
                ),
                Button(
                    "manage.done",
                    Rect(c.w - 112, c.bottom - 50, 96, 30),
                    "Done",
                    lambda: dialogs.close_dialog(dlg),
                    primary=True,
                ),
            ]

        return self._small_dialog(win, "Manage Calendars", (520, 420), build, {"selected": None})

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

        def build(dlg: Window, c: Rect) -> list[Widget]:
            v = dlg.data

            def ok() -> None:
                dialogs.close_dialog(dlg)
                top = parent
                while top.modal_for is not None:  # GNOME: back to the main window
                    dialogs.close_dialog(top)
                    top = top.modal_for
                self.import_events(events, v["target"], top)

            names = ", ".join(e["title"] for e in events)
            message = (
                "Add events to calendar:"
                if look == "macos"
                else f"Import {len(events)} event(s) into:"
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
                    self.calendar_names(),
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

        title = "Import" if look == "macos" else "Import Files…"
        self._small_dialog(parent, title, (480, 170), build, {"target": self.default_calendar})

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
