"""How the file manager words what it shows, in each look: the names of places (Home,
Recents, the Trash), file kinds, sizes, dates and locations ('C:\\Users\\alex\\…',
'Macintosh HD ▸ Users ▸ alex ▸ …'), and back from a typed location to a folder.
Functions of the look alone."""

from __future__ import annotations

import zlib
from datetime import timedelta

from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.file_manager.data import (
    FOLDER_KIND,
    KINDS,
    LOOKS,
    NOW,
    TRASH,
    USER,
    ext_of,
)
from cua_bench.envs.sim.theme import Theme


def display_name(place: str, theme: Theme) -> str:
    look = theme.name
    if place == "~":
        return "Home" if look == "linux" else USER
    if place == TRASH:
        return theme.labels.get("trash", "Trash")
    special = {
        "recents": "Recent" if look == "linux" else "Recents",
        "home": "Home",
        "starred": "Starred",
    }
    if place in special:
        return special[place]
    if place.startswith("tag:"):
        return place[4:]
    return paths.name(place)


def kind_of(name: str, is_dir: bool, look: str) -> str:
    if is_dir:
        return FOLDER_KIND[look]
    ext = ext_of(name)
    if ext in KINDS:
        return KINDS[ext][LOOKS.index(look)]
    if look == "windows":
        return f"{ext.upper()} File" if ext else "File"
    return "Document"


def size_of(name: str, text: str) -> int:
    """A plausible size: text files are their text, others a typical size for the kind."""
    per_kb = KINDS.get(ext_of(name), ("", "", "", 20))[3]
    if not per_kb:
        return len(text.encode())
    spread = zlib.crc32(text.encode()) % 1000  # a copy is as big as its original
    return int(per_kb * 1000 * (0.5 + spread / 1000)) + len(text)


def format_size(n: int, look: str) -> str:
    if look == "windows":
        kb = max(1, -(-n // 1024))
        return f"{kb:,} KB"
    if n < 1000:
        return f"{n} bytes"
    if n < 1_000_000:
        return f"{n / 1000:.0f} KB" if look == "macos" else f"{n / 1000:.1f} kB"
    return f"{n / 1_000_000:.1f} MB"


def date_label(minutes: int, look: str) -> str:
    when = NOW + timedelta(minutes=minutes)
    clock = when.strftime("%I:%M %p").lstrip("0")
    days = (NOW.date() - when.date()).days
    if look == "macos":
        if days == 0:
            return f"Today at {clock}"
        if days == 1:
            return f"Yesterday at {clock}"
        return f"{when.strftime('%b')} {when.day}, {when.year} at {clock}"
    if look == "windows":
        return f"{when.month}/{when.day}/{when.year} {clock}"
    if days == 0:
        return when.strftime("%H:%M")
    return f"{when.day} {when.strftime('%b')} {when.year}"


def location_label(folder: str, look: str) -> str:
    rest = folder[2:] if folder.startswith("~/") else ""
    if look == "windows":
        return "C:\\Users\\" + USER + ("\\" + rest.replace("/", "\\") if rest else "")
    if look == "macos":
        return " ▸ ".join(["Macintosh HD", "Users", USER] + (rest.split("/") if rest else []))
    return "/home/" + USER + ("/" + rest if rest else "")


def parse_location(text: str, folders: set[str], cwd: str | None) -> str | None:
    """The folder a typed location names (any look's spelling, or relative to ``cwd``)."""
    t = text.strip().strip('"').replace("\\", "/").rstrip("/")
    if not t:
        return None
    low = t.lower()
    for prefix in (f"c:/users/{USER}", f"/users/{USER}", f"/home/{USER}", "%userprofile%"):
        if low == prefix or low.startswith(prefix + "/"):
            t = "~" + t[len(prefix) :]
            break
    if t.lower() in ("trash:", "trash:///", "shell:recyclebinfolder"):
        return TRASH
    if not t.startswith("~"):
        if t.startswith("/"):
            return None
        t = paths.join(cwd or "~", t)
    wanted = paths.norm(t)
    for folder in sorted(folders):  # case-insensitive, as on macOS and Windows
        if folder.lower() == wanted.lower():
            return folder
    return None
