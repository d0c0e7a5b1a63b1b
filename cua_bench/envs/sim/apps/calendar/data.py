"""Calendar data: colours, repeat and alert choices per look, seeded content, and the
event helpers (repetitions, .ics parsing) the app and its oracle share."""

from __future__ import annotations

import datetime as dt
import re
from typing import Any

from cua_bench.envs.sim.dates import from_iso

DEFAULT_CALENDAR = {"macos": "Home", "windows": "Calendar", "linux": "Personal"}
PALETTE = {
    "blue": (0, 122, 255),
    "green": (52, 170, 80),
    "purple": (160, 82, 222),
    "orange": (245, 140, 0),
    "red": (230, 60, 50),
    "yellow": (220, 180, 0),
    "teal": (40, 160, 180),
    "brown": (162, 122, 84),
    "pink": (235, 60, 120),
    "gray": (130, 130, 136),
}
COLOR_NAMES = list(PALETTE)
REPEATS = ["none", "daily", "weekly", "monthly", "yearly"]
REPEAT_LABELS = {
    "macos": ["None", "Every Day", "Every Week", "Every Month", "Every Year"],
    "windows": ["Don't repeat", "Daily", "Weekly", "Monthly", "Yearly"],
    "linux": ["No Repeat", "Daily", "Weekly", "Monthly", "Yearly"],
}
ALERTS: dict[str, list[tuple[int | None, str]]] = {
    "macos": [
        (None, "None"),
        (0, "At time of event"),
        (5, "5 minutes before"),
        (10, "10 minutes before"),
        (15, "15 minutes before"),
        (30, "30 minutes before"),
        (60, "1 hour before"),
        (120, "2 hours before"),
        (1440, "1 day before"),
        (2880, "2 days before"),
    ],
    "windows": [
        (None, "Don't remind me"),
        (0, "At time of event"),
        (5, "5 minutes before"),
        (15, "15 minutes before"),
        (30, "30 minutes before"),
        (60, "1 hour before"),
        (120, "2 hours before"),
        (720, "12 hours before"),
        (1440, "1 day before"),
        (10080, "1 week before"),
    ],
    "linux": [
        (None, "No reminder"),
        (5, "5 minutes before"),
        (10, "10 minutes before"),
        (15, "15 minutes before"),
        (30, "30 minutes before"),
        (60, "1 hour before"),
        (1440, "1 day before"),
        (2880, "2 days before"),
        (10080, "1 week before"),
    ],
}
FIELD_LABELS = {
    "macos": {
        "title": "Title",
        "location": "Location",
        "date": "Date",
        "all_day": "all-day",
        "start": "starts",
        "end": "ends",
        "repeat": "repeat",
        "calendar": "calendar",
        "alert": "alert",
        "invitees": "invitees",
    },
    "windows": {
        "title": "Title",
        "location": "Location",
        "date": "Date",
        "all_day": "All day",
        "start": "Start",
        "end": "End",
        "repeat": "Repeat",
        "calendar": "Calendar",
        "alert": "Reminder",
        "invitees": "Invite attendees",
    },
    "linux": {
        "title": "Title",
        "location": "Location",
        "date": "Date",
        "all_day": "All Day",
        "start": "Starts",
        "end": "Ends",
        "repeat": "Repeat",
        "calendar": "Calendar",
        "alert": "Reminders",
        "invitees": "",
    },
}
OK_LABEL = {"macos": "OK", "windows": "Save", "linux": "Done"}
ADD_CALENDAR_PAGES = ["Create blank calendar", "Upload from file"]  # Outlook's Add calendar
WEEKDAY_HEADERS = ["Sun", "Mon", "Tue", "Wed", "Thu", "Fri", "Sat"]
EXTRA_CALENDARS = [
    ("Holidays", "red"),
    ("Birthdays", "purple"),
    ("Errands", "yellow"),
    ("Reading Group", "teal"),
]
DISTRACTOR_EVENTS = [
    "Coffee with Alex",
    "Farmers market",
    "Dinner with the Parkers",
    "Library book due",
    "Recycling pickup",
    "Call with Grandma",
    "Guitar practice",
    "Sprint demo",
    "Neighborhood cleanup",
    "Movie night",
    "Tax prep session",
    "Open mic night",
    "Pottery workshop",
    "Board game night",
]
DISTRACTOR_PLACES = ["", "", "", "Home", "Cafe Luna", "Community Hall", "Online"]
DISTRACTOR_BLOCKS = [
    ("07:30", "08:15"),
    ("10:00", "10:30"),
    ("12:00", "13:00"),
    ("13:30", "14:30"),
    ("17:30", "18:30"),
    ("19:00", "21:00"),
]
MAC_MENUS = {  # (menu, item) of the macOS menu bar commands the oracle uses
    "new_event": ("File", "New Event"),
    "new_calendar": ("File", "New Calendar"),
    "import": ("File", "Import…"),
    "delete": ("Edit", "Delete"),
}


def occurs_on(ev: dict[str, Any], day: dt.date) -> bool:
    """Whether ``ev`` (or one of its repetitions) falls on ``day``."""
    start = from_iso(ev.get("date"))
    if start is None or day < start:
        return False
    repeat = ev.get("repeat") or "none"
    if repeat == "daily":
        return True
    if repeat == "weekly":
        return (day - start).days % 7 == 0
    if repeat == "monthly":
        return day.day == start.day
    if repeat == "yearly":
        return (day.month, day.day) == (start.month, start.day)
    return day == start


def occurrences(ev: dict[str, Any], first: dt.date, last: dt.date) -> list[dt.date]:
    """The days from ``first`` to ``last`` (inclusive) that ``ev`` falls on."""
    start = from_iso(ev.get("date"))
    if start is None or start > last:
        return []
    repeat = ev.get("repeat") or "none"
    if repeat == "none":
        return [start] if start >= first else []
    if repeat in ("daily", "weekly"):
        step = 1 if repeat == "daily" else 7
        skip = max(0, -(-(first - start).days // step))  # whole steps before ``first``
        day, out = start + dt.timedelta(days=skip * step), []
        while day <= last:
            out.append(day)
            day += dt.timedelta(days=step)
        return out
    span = (last - max(first, start)).days + 1
    return [
        d
        for d in (max(first, start) + dt.timedelta(days=i) for i in range(span))
        if occurs_on(ev, d)
    ]


def event_order(ev: dict[str, Any]) -> tuple[Any, ...]:
    return (not ev.get("all_day"), ev.get("start") or "", str(ev.get("title", "")).lower())


def tint(color: tuple[int, ...], amount: float) -> tuple[int, int, int]:
    return tuple(int(c + (255 - c) * amount) for c in color[:3])  # type: ignore[return-value]


def parse_ics(text: str) -> list[dict[str, Any]]:
    """The VEVENTs of an iCalendar file as event dicts (without a calendar)."""
    unfolded = re.sub(r"\r?\n[ \t]", "", text)
    events, cur = [], None
    for raw in unfolded.splitlines():
        line = raw.strip()
        if line == "BEGIN:VEVENT":
            cur = {}
        elif line == "END:VEVENT" and cur is not None:
            ev = _ics_event(cur)
            if ev:
                events.append(ev)
            cur = None
        elif cur is not None and ":" in line:
            key, value = line.split(":", 1)
            name, *params = key.split(";")
            cur[name.upper()] = (value, [p.upper() for p in params])
    return events


def _ics_event(props: dict[str, tuple[str, list[str]]]) -> dict[str, Any] | None:
    start = props.get("DTSTART", ("", []))[0]
    end = props.get("DTEND", ("", []))[0]
    m = re.match(r"(\d{4})(\d{2})(\d{2})(?:T(\d{2})(\d{2}))?", start)
    if not m:
        return None
    all_day = m.group(4) is None
    me = re.match(r"\d{8}T(\d{2})(\d{2})", end)
    rrule = props.get("RRULE", ("", []))[0].upper()
    freq = re.search(r"FREQ=(\w+)", rrule)
    repeat = (freq.group(1).lower() if freq else "none") if rrule else "none"
    title = props.get("SUMMARY", ("Untitled", []))[0].replace("\\,", ",").replace("\\;", ";")
    return {
        "title": title,
        "date": f"{m.group(1)}-{m.group(2)}-{m.group(3)}",
        "start": None if all_day else f"{m.group(4)}:{m.group(5)}",
        "end": None if all_day else (f"{me.group(1)}:{me.group(2)}" if me else None),
        "location": props.get("LOCATION", ("", []))[0].replace("\\,", ","),
        "all_day": all_day,
        "repeat": repeat if repeat in REPEATS else "none",
        "invitees": [],
        "alert_minutes": None,
    }
