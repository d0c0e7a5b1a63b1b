"""Reminders data: smart lists and labels per look, seeded content, the item shape."""

from __future__ import annotations

from typing import Any

DEFAULT_LIST = {"macos": "Reminders", "windows": "Tasks", "linux": "Inbox"}
SMART = {
    "macos": [
        ("smart:today", "Today"),
        ("smart:scheduled", "Scheduled"),
        ("smart:all", "All"),
        ("smart:flagged", "Flagged"),
        ("smart:completed", "Completed"),
    ],
    "windows": [
        ("smart:myday", "My Day"),
        ("smart:important", "Important"),
        ("smart:planned", "Planned"),
    ],
    "linux": [("smart:today", "Today"), ("smart:next7", "Next 7 Days"), ("smart:all", "All")],
}
SMART_ICONS = {
    "smart:today": "☀",
    "smart:myday": "☀",
    "smart:important": "☆",
    "smart:planned": "▦",
    "smart:next7": "▦",
    "smart:all": "≡",
}
FLAG_WORDS = {  # (set, unset) in each app's words
    "macos": ("Flag", "Unflag"),
    "windows": ("Mark as important", "Remove importance"),
    "linux": ("Star", "Unstar"),
}
DONE_WORDS = {
    "macos": ("Mark as Completed", "Mark as Incomplete"),
    "windows": ("Mark as completed", "Mark as not completed"),
    "linux": ("Mark as Done", "Mark as Not Done"),
}
PICK_DATE = {"windows": "Pick a date", "linux": "Pick a Date…"}
NO_DATE = {"windows": "Remove due date", "linux": "None"}
PRIORITIES = ["none", "low", "medium", "high"]
LIST_COLORS = [
    (0, 122, 255),
    (255, 149, 0),
    (52, 170, 80),
    (175, 82, 222),
    (255, 59, 48),
    (90, 200, 250),
    (162, 122, 84),
]
EXTRA_LISTS = ["Family", "Car Maintenance", "Pharmacy", "Podcasts", "Birthday Party", "Side Hustle"]
DISTRACTOR_ITEMS = [
    "Water the ferns",
    "Call the plumber",
    "Buy stamps",
    "Schedule flu shot",
    "Pick up prescription",
    "Back up the laptop",
    "Cancel the gym trial",
    "Order a birthday cake",
    "Check tire pressure",
    "Download podcast episodes",
    "Renew library card",
    "Refill the bird feeder",
    "Book the vet checkup",
    "Charge the camera batteries",
]
DISTRACTOR_NOTES = ["", "", "", "Ask about the weekend hours", "Before 5 PM", "The blue folder"]


def new_item(title: str, list_name: str, **fields: Any) -> dict[str, Any]:
    item = {
        "title": title,
        "list": list_name,
        "due_date": None,
        "due_time": None,
        "priority": "none",
        "flagged": False,
        "completed": False,
        "notes": "",
    }
    item.update(fields)
    return item
