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
TOGGLES = {  # (toggle, look) -> (preference it flips, menu path to it)
    ("word_wrap", "macos"): ("word_wrap", ("Format", "Wrap to Window")),
    ("word_wrap", "windows"): ("word_wrap", ("Format", "Word Wrap")),
    ("word_wrap", "linux"): ("word_wrap", ("View", "Text Wrapping")),
    # The status_bar template's toggle: each editor's own option, each its own key.
    ("status_bar", "macos"): ("ruler", ("Format", "Text", "Show Ruler")),
    ("status_bar", "windows"): ("status_bar", ("View", "Status Bar")),
    ("status_bar", "linux"): ("line_numbers", ("View", "Show Line Numbers")),
}
FONT_ITEMS = {  # look -> menu path to the font dialog
    "macos": ("Format", "Font", "Show Fonts"),
    "windows": ("Format", "Font…"),
    "linux": ("View", "Font…"),
}
DISTRACTOR_FILES = {
    "~/Documents/old-notes.txt": "Old notes from last year.\n",
    "~/Documents/wishlist.txt": "Headphones\nA new backpack\n",
    "~/Desktop/scratch.txt": "phone: 555-0100\n",
    "~/Downloads/readme.txt": "Thanks for downloading.\n",
}
