"""Dates and times as people type and read them, shared by Calendar and Reminders.

The simulated "today" is Monday 4 January 2027 (the catalog's calendar year). Fields
accept what a person would type (``1/28/2027``, ``Thu 1/28/2027``, ``January 28``,
``2027-01-28``; ``9:00 AM``, ``9am``, ``14:30``) and show dates in each look's format.
"""

from __future__ import annotations

import datetime as dt
import re

TODAY = dt.date(2027, 1, 4)
MONTHS = [dt.date(2000, m, 1).strftime("%B") for m in range(1, 13)]
WEEKDAYS = [dt.date(2001, 1, d).strftime("%A") for d in range(1, 8)]  # Monday first
_MONTH_PREFIX = {m[:3].lower(): i + 1 for i, m in enumerate(MONTHS)}
_WEEKDAY_RE = re.compile(
    r"^(" + "|".join(w[:3] for w in WEEKDAYS) + r")[a-z]*\.?,?\s*", re.IGNORECASE
)


def iso(d: dt.date) -> str:
    return d.isoformat()


def from_iso(text: str | None) -> dt.date | None:
    try:
        return dt.date.fromisoformat(text) if text else None
    except ValueError:
        return None


def parse_date(text: str, default_year: int = TODAY.year) -> dt.date | None:
    """The date a person typed, or None when it is not one."""
    s = _WEEKDAY_RE.sub("", text.strip()).strip().rstrip(".")
    s = re.sub(r"(\d)(st|nd|rd|th)\b", r"\1", s, flags=re.IGNORECASE)  # January 28th
    if not s:
        return None
    try:
        if re.fullmatch(r"\d{4}-\d{1,2}-\d{1,2}", s):
            y, m, d = (int(p) for p in s.split("-"))
            return dt.date(y, m, d)
        m = re.fullmatch(r"(\d{1,2})[/.](\d{1,2})(?:[/.](\d{2}|\d{4}))?", s)
        if m:
            year = int(m.group(3)) if m.group(3) else default_year
            year = year + 2000 if year < 100 else year
            return dt.date(year, int(m.group(1)), int(m.group(2)))
        words = s.replace(",", " ").split()
        if len(words) in (2, 3):
            if words[0][:3].lower() in _MONTH_PREFIX and words[1].isdigit():  # January 28 2027
                month, day = _MONTH_PREFIX[words[0][:3].lower()], int(words[1])
            elif words[1][:3].lower() in _MONTH_PREFIX and words[0].isdigit():  # 28 January 2027
                month, day = _MONTH_PREFIX[words[1][:3].lower()], int(words[0])
            else:
                return None
            year = int(words[2]) if len(words) == 3 and words[2].isdigit() else default_year
            if len(words) == 3 and not words[2].isdigit():
                return None
            return dt.date(year, month, day)
    except ValueError:
        return None
    return None


def parse_time(text: str) -> str | None:
    """'HH:MM' (24 h) of a typed time ('9:00 AM', '9am', '14:30', 'noon'), or None."""
    s = text.strip().lower().replace("a.m.", "am").replace("p.m.", "pm").replace(".", ":")
    if s == "noon":
        return "12:00"
    if s == "midnight":
        return "00:00"
    m = re.fullmatch(r"(\d{1,2})(?::(\d{2}))?\s*([ap])?\s*m?", s)
    if not m or (m.group(3) is None and s.endswith("m")):
        return None
    hour, minute = int(m.group(1)), int(m.group(2) or 0)
    if m.group(3):
        if not 1 <= hour <= 12:
            return None
        hour = hour % 12 + (12 if m.group(3) == "p" else 0)
    elif m.group(2) is None:
        return None  # a bare number is not a time
    if hour > 23 or minute > 59:
        return None
    return f"{hour:02d}:{minute:02d}"


def time_label(hhmm: str | None) -> str:
    """'09:00' -> '9:00 AM'."""
    if not hhmm:
        return ""
    hour, minute = (int(p) for p in hhmm.split(":"))
    suffix = "AM" if hour < 12 else "PM"
    return f"{hour % 12 or 12}:{minute:02d} {suffix}"


def minutes(hhmm: str) -> int:
    hour, minute = (int(p) for p in hhmm.split(":"))
    return hour * 60 + minute


def field_text(d: dt.date | None, look: str) -> str:
    """A date as each look's date field shows it."""
    if d is None:
        return ""
    if look == "windows":
        return f"{d.strftime('%a')} {d.month}/{d.day}/{d.year}"
    if look == "linux":
        return f"{MONTHS[d.month - 1]} {d.day}, {d.year}"
    return f"{d.month}/{d.day}/{d.year}"


def short_text(d: dt.date) -> str:
    """'Thu, Jan 28' (the year when it is not this year)."""
    text = f"{d.strftime('%a')}, {d.strftime('%b')} {d.day}"
    return text if d.year == TODAY.year else f"{text}, {d.year}"


def add_months(year: int, month: int, delta: int) -> tuple[int, int]:
    n = year * 12 + (month - 1) + delta
    return n // 12, n % 12 + 1
