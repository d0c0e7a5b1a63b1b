"""Notes data: the default folder and wording per look, OneNote's export formats, seeded
content, and how a note's text splits into title and body."""

from __future__ import annotations

from typing import Any

DEFAULT_FOLDER = {"macos": "Notes", "windows": "Quick Notes", "linux": "Unfiled Notes"}
CONTAINER = {"macos": "Folder", "windows": "Section", "linux": "Notebook"}
ALL, DELETED = "__all__", "__deleted__"  # Gnote's All Notes, macOS's Recently Deleted
GNOTE_PLACEHOLDER = "Describe your new note here."
EXPORT_FORMATS = {  # OneNote's File > Export formats: label -> extension
    "PDF (*.pdf)": "pdf",
    "Word Document (*.docx)": "docx",
    "Single File Web Page (*.mht)": "mht",
}
# Seeded content: no title, folder or word that a template of the catalog uses.
DISTRACTOR_FOLDERS = ["Reading", "Finance", "Hobbies", "Kids"]
DISTRACTOR_NOTES = [
    ("Movies to watch", "Arrival\nPaddington 2\nThe Station Agent"),
    ("Bike maintenance", "Oil the chain and check the tyre pressure."),
    ("Podcast recommendations", "Ask around for a good history podcast."),
    ("Parking spot", "Level 3, row F, near the elevators."),
    ("Piano practice", "Scales for ten minutes, then the Chopin waltz."),
    ("Dinner party menu", "Soup, roast vegetables, lemon tart."),
    ("Book quotes", "A reader lives a thousand lives before he dies."),
    ("Birthday party", "Balloons, candles and a playlist."),
]


def split_text(text: str) -> tuple[str, str]:
    """(title, body): the first line and the text below it."""
    title, _, body = text.partition("\n")
    return title, body


def compose(note: dict[str, Any]) -> str:
    body = str(note.get("body", "") or "")
    return str(note.get("title", "") or "") + ("\n" + body if body else "")
