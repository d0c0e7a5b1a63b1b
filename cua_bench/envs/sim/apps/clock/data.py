"""Data of the Clock app: its cities, tab names per look, seeded distractors, time text."""

from __future__ import annotations

import re
import unicodedata

DAYS = ["Monday", "Tuesday", "Wednesday", "Thursday", "Friday", "Saturday", "Sunday"]
DAY_ORDER = {  # the order of the day buttons in each app's alarm editor
    "macos": ["Sunday", *DAYS[:6]],
    "windows": ["Sunday", *DAYS[:6]],
    "linux": DAYS,
}
DAY_SHORT = {"macos": 3, "windows": 2, "linux": 3}  # letters of a day button's label

TABS = {  # tab key -> label, in each app's order
    "macos": {
        "world": "World Clock",
        "alarms": "Alarms",
        "stopwatch": "Stopwatch",
        "timers": "Timers",
    },
    "windows": {
        "focus": "Focus sessions",
        "timers": "Timer",
        "alarms": "Alarm",
        "stopwatch": "Stopwatch",
        "world": "World clock",
    },
    "linux": {"world": "World", "alarms": "Alarms", "stopwatch": "Stopwatch", "timers": "Timer"},
}
WORDS = {  # what each app calls things
    "macos": {
        "label": "Label",
        "save_alarm": "Save",
        "save_edit": "Save",
        "delete_alarm": "Delete Alarm",
        "new_alarm": "Add Alarm",
        "edit_alarm": "Edit Alarm",
        "repeat": "Repeat",
        "new_timer": "New Timer",
        "timer_label": "Label",
        "save_timer": "Start",
        "add_city": "Add City",
        "search": "Search",
        "add": "Add",
        "reset": "Reset",
        "start": "Start",
        "stop": "Stop",
        "resume": "Resume",
        "pause": "Pause",
    },
    "windows": {
        "label": "Alarm name",
        "save_alarm": "Save",
        "save_edit": "Save",
        "delete_alarm": "Delete",
        "new_alarm": "Add new alarm",
        "edit_alarm": "Edit alarm",
        "repeat": "Repeat alarm",
        "new_timer": "Add new timer",
        "timer_label": "Timer name",
        "save_timer": "Save",
        "add_city": "Add new city",
        "search": "Enter a location",
        "add": "Add",
        "reset": "Reset",
        "start": "Start",
        "stop": "Pause",
        "resume": "Start",
        "pause": "Pause",
    },
    "linux": {
        "label": "Name",
        "save_alarm": "Add",
        "save_edit": "Done",
        "delete_alarm": "Remove Alarm",
        "new_alarm": "New Alarm",
        "edit_alarm": "Edit Alarm",
        "repeat": "Repeat",
        "new_timer": "New Timer",
        "timer_label": "Name",
        "save_timer": "Add",
        "add_city": "Add a New World Clock",
        "search": "Search for a city",
        "add": "Add",
        "reset": "Clear",
        "start": "Start",
        "stop": "Pause",
        "resume": "Resume",
        "pause": "Pause",
    },
}

# (city, country, UTC offset in hours in early January)
CITIES = [
    ("Amsterdam", "Netherlands", 1),
    ("Anchorage", "United States", -9),
    ("Athens", "Greece", 2),
    ("Auckland", "New Zealand", 13),
    ("Bangkok", "Thailand", 7),
    ("Beijing", "China", 8),
    ("Berlin", "Germany", 1),
    ("Bogotá", "Colombia", -5),
    ("Boston", "United States", -5),
    ("Buenos Aires", "Argentina", -3),
    ("Cairo", "Egypt", 2),
    ("Chicago", "United States", -6),
    ("Denver", "United States", -7),
    ("Dubai", "United Arab Emirates", 4),
    ("Dublin", "Ireland", 0),
    ("Helsinki", "Finland", 2),
    ("Hong Kong", "China", 8),
    ("Honolulu", "United States", -10),
    ("Istanbul", "Türkiye", 3),
    ("Jakarta", "Indonesia", 7),
    ("Johannesburg", "South Africa", 2),
    ("Karachi", "Pakistan", 5),
    ("Kathmandu", "Nepal", 5.75),
    ("Lagos", "Nigeria", 1),
    ("Lima", "Peru", -5),
    ("Lisbon", "Portugal", 0),
    ("London", "United Kingdom", 0),
    ("Los Angeles", "United States", -8),
    ("Madrid", "Spain", 1),
    ("Manila", "Philippines", 8),
    ("Melbourne", "Australia", 11),
    ("Mexico City", "Mexico", -6),
    ("Miami", "United States", -5),
    ("Moscow", "Russia", 3),
    ("Mumbai", "India", 5.5),
    ("Nairobi", "Kenya", 3),
    ("New Delhi", "India", 5.5),
    ("New Orleans", "United States", -6),
    ("New York", "United States", -5),
    ("Newcastle", "United Kingdom", 0),
    ("Paris", "France", 1),
    ("Perth", "Australia", 8),
    ("Prague", "Czechia", 1),
    ("Reykjavík", "Iceland", 0),
    ("Rome", "Italy", 1),
    ("San Francisco", "United States", -8),
    ("Santiago", "Chile", -3),
    ("São Paulo", "Brazil", -3),
    ("Seattle", "United States", -8),
    ("Seoul", "South Korea", 9),
    ("Singapore", "Singapore", 8),
    ("Stockholm", "Sweden", 1),
    ("Sydney", "Australia", 11),
    ("Taipei", "Taiwan", 8),
    ("Tehran", "Iran", 3.5),
    ("Tokyo", "Japan", 9),
    ("Toronto", "Canada", -5),
    ("Vancouver", "Canada", -8),
    ("Vienna", "Austria", 1),
    ("Warsaw", "Poland", 1),
    ("Zurich", "Switzerland", 1),
]
CITY_INFO = {c: (country, off) for c, country, off in CITIES}
LOCAL_OFFSET = -8  # the desktop's own zone: its top bar says 9:41 AM
LOCAL_START_MIN = 9 * 60 + 41

# Seeded content: no label, time or city of any template's pool, so no task starts done.
SEED_ALARMS = [
    ("07:15", "Morning run"),
    ("12:30", "Lunch break"),
    ("08:05", "Bus"),
    ("20:45", "Read a chapter"),
    ("05:50", "Feed the cat"),
    ("13:10", "Stretch"),
]
SEED_REPEATS = [[], DAYS[:5], ["Saturday", "Sunday"], list(DAYS)]
SEED_TIMERS = [("Oven", 40 * 60), ("Plank", 60), ("Meditation", 8 * 60), ("Tea", 4 * 60)]
SEED_CITIES = ["Paris", "Toronto", "Chicago", "Cairo", "Seoul", "Madrid", "Vancouver", "Athens"]


def fold(text: str) -> str:
    """Lower case without accents, for search ('sao' finds São Paulo)."""
    return "".join(
        c for c in unicodedata.normalize("NFD", text.casefold()) if unicodedata.category(c) != "Mn"
    )


def parse_time(text: str) -> str | None:
    """'6:30 AM', '6:30am', '18:30', '630 pm' -> 'HH:MM' on a 24-hour clock."""
    t = fold(text).replace(".", "").strip()
    m = re.fullmatch(r"(\d{1,2})(?::?(\d{2}))?\s*(am|pm|a|p)?", t)
    if not m:
        return None
    hour, minute = int(m.group(1)), int(m.group(2) or 0)
    if minute > 59:
        return None
    if m.group(3):
        if not 1 <= hour <= 12:
            return None
        hour = hour % 12 + (12 if m.group(3).startswith("p") else 0)
    elif hour > 23:
        return None
    return f"{hour:02d}:{minute:02d}"


def time_text(h24: str) -> str:
    """'18:15' -> '6:15 PM'."""
    hour, minute = (int(x) for x in h24.split(":"))
    return f"{hour % 12 or 12}:{minute:02d} {'AM' if hour < 12 else 'PM'}"


def repeat_text(days: list[str], look: str) -> str:
    chosen = set(days)
    if not chosen:
        return {"macos": "Never", "windows": "Only once", "linux": "Not repeating"}[look]
    if chosen == set(DAYS):
        return "Every day"
    if chosen == set(DAYS[:5]):
        return "Weekdays"
    if chosen == {"Saturday", "Sunday"}:
        return "Weekends"
    return " ".join(d[: DAY_SHORT[look]] for d in DAY_ORDER[look] if d in chosen)


def duration_text(seconds: float) -> str:
    """A countdown as the apps show it: 10:00, 1:30:00."""
    s = max(0, int(round(seconds)))
    h, rest = divmod(s, 3600)
    m, s = divmod(rest, 60)
    return f"{h}:{m:02d}:{s:02d}" if h else f"{m:02d}:{s:02d}"


def stopwatch_text(seconds: float) -> str:
    cs = int(round(seconds * 100))
    h, rest = divmod(cs, 360_000)
    m, rest = divmod(rest, 6000)
    s, cs = divmod(rest, 100)
    return f"{h}:{m:02d}:{s:02d}.{cs:02d}" if h else f"{m:02d}:{s:02d}.{cs:02d}"


def city_time(city: str, elapsed_s: float) -> tuple[str, str]:
    """(local time text, 'Today, +3HRS') of a city, from the desktop's clock."""
    _, offset = CITY_INFO.get(city, ("", LOCAL_OFFSET))
    diff = offset - LOCAL_OFFSET
    minutes = LOCAL_START_MIN + int(elapsed_s // 60) + int(round(diff * 60))
    day = "Today" if 0 <= minutes < 1440 else "Tomorrow" if minutes >= 1440 else "Yesterday"
    minutes %= 1440
    shown = time_text(f"{minutes // 60:02d}:{minutes % 60:02d}")
    hours = f"{diff:+g}".replace(".5", ":30").replace(".75", ":45")
    return shown, f"{day}, {hours}HRS"
