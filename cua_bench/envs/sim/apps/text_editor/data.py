"""Text editor content and wording: fonts and sizes offered, where each look keeps its
toggles and font dialog, and the distractor files seeded into the file system."""

from __future__ import annotations

FONTS = [
    "Helvetica",
    "Arial",
    "Courier New",
    "Menlo",
    "Monaco",
    "Consolas",
    "Georgia",
    "Verdana",
    "Times New Roman",
]
SIZES = [str(s) for s in (9, 10, 11, 12, 13, 14, 16, 18, 20, 24, 28, 36, 48)]
TOGGLES = {  # (preference, look) -> (menu, item)
    ("word_wrap", "macos"): ("Format", "Wrap to Window"),
    ("word_wrap", "windows"): ("Format", "Word Wrap"),
    ("word_wrap", "linux"): ("View", "Text Wrapping"),
    ("status_bar", "macos"): ("Format", "Show Ruler"),
    ("status_bar", "windows"): ("Format", "Status Bar"),
    ("status_bar", "linux"): ("View", "Show Line Numbers"),
}
FONT_ITEMS = {
    "macos": ("Format", "Show Fonts"),
    "windows": ("Format", "Font…"),
    "linux": ("View", "Font…"),
}
DISTRACTOR_FILES = {
    "~/Documents/old-notes.txt": "Old notes from last year.\n",
    "~/Documents/wishlist.txt": "Headphones\nA new backpack\n",
    "~/Desktop/scratch.txt": "phone: 555-0100\n",
    "~/Downloads/readme.txt": "Thanks for downloading.\n",
}
