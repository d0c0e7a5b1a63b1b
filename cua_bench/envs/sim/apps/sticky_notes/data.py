"""Sticky notes content: each colour's body and header strip, the order each look lists
the colours in, note sizes, and the distractor notes seeded into the list."""

from __future__ import annotations

# colour -> (note body, Sticky Notes header strip)
COLORS = {
    "yellow": ((255, 244, 168), (247, 226, 112)),
    "blue": ((205, 230, 255), (160, 202, 245)),
    "green": ((212, 242, 200), (168, 222, 150)),
    "pink": ((255, 214, 234), (245, 170, 205)),
    "purple": ((228, 214, 255), (196, 174, 245)),
    "gray": ((230, 230, 232), (200, 200, 204)),
}
MENU_ORDER = {  # the order each app lists its colours in
    "macos": ["yellow", "blue", "green", "pink", "purple", "gray"],
    "windows": ["yellow", "green", "pink", "purple", "blue", "gray"],
    "linux": ["yellow", "blue", "green", "pink", "purple", "gray"],
}
NOTE_SIZE = {"macos": (250, 200), "windows": (300, 230), "linux": (260, 210)}
# Distractor notes: texts outside every task pool (checkers match on text).
SEED_NOTES = [
    "Wi-Fi password is on the fridge",
    "Dinner with Lee at 7",
    "Ideas: garden bench, new lamp",
    "Parking spot B14",
    "Bring an umbrella tomorrow",
    "Recycling goes out on Tuesday",
    "Library card number 2291",
    "Try the new ramen place",
]
