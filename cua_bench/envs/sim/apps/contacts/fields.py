"""A card's field values as people type and read them: dates in several spellings, the
one-line address split into street and city, phone digits, and the search match."""

from __future__ import annotations

import datetime
import re
from typing import Any

from cua_bench.envs.sim.apps.contacts.data import FIELDS, MONTHS


def parse_date(text: str) -> str | None:
    """ISO date from what a person types ('March 9, 1988', '3/9/1988', '1988-03-09');
    '' for an empty field, None when it is not a date."""
    t = text.strip()
    if not t:
        return ""
    y = m = d = None
    if hit := re.fullmatch(r"(\d{4})-(\d{1,2})-(\d{1,2})", t):
        y, m, d = (int(g) for g in hit.groups())
    elif hit := re.fullmatch(r"(\d{1,2})/(\d{1,2})/(\d{4})", t):
        m, d, y = (int(g) for g in hit.groups())
    elif hit := re.fullmatch(r"([A-Za-z]{3,})\.?\s+(\d{1,2}),?\s+(\d{4})", t):
        m, d, y = month_number(hit.group(1)), int(hit.group(2)), int(hit.group(3))
    elif hit := re.fullmatch(r"(\d{1,2})\s+([A-Za-z]{3,})\.?,?\s+(\d{4})", t):
        d, m, y = int(hit.group(1)), month_number(hit.group(2)), int(hit.group(3))
    if not (y and m and d):
        return None
    try:
        return datetime.date(y, m, d).isoformat()
    except ValueError:
        return None


def month_number(name: str) -> int | None:
    name = name.casefold()
    return next((i + 1 for i, m in enumerate(MONTHS) if m.casefold().startswith(name)), None)


def show_date(iso: str) -> str:
    try:
        day = datetime.date.fromisoformat(iso)
    except (TypeError, ValueError):
        return iso or ""
    return f"{MONTHS[day.month - 1]} {day.day}, {day.year}"


def split_address(address: str) -> tuple[str, str]:
    street, _, city = (address or "").rpartition(", ")
    return (street, city) if street else (city, "")


def join_address(street: str, city: str) -> str:
    return ", ".join(p.strip() for p in (street, city) if p.strip())


def digits(text: str) -> str:
    return re.sub(r"\D", "", text)


def val(card: dict[str, Any], field: str) -> str:
    """A card's field as text ('' when the card does not have it)."""
    value = card.get(field)
    return "" if value is None else str(value)


def matches(p: dict[str, Any], query: str) -> bool:
    """Whether card ``p`` is shown for the search ``query`` (any field, the full name, or
    three or more digits of the phone number)."""
    q = query.strip().casefold()
    if not q:
        return True
    text = " ".join(val(p, f) for f in FIELDS).casefold()
    if q in text or q in f"{val(p, 'first')} {val(p, 'last')}".casefold():
        return True
    return len(digits(q)) >= 3 and digits(q) in digits(val(p, "phone"))
