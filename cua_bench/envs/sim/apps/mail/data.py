"""The mail app's data: the words each look uses, the seeded distractor mail, the
address book behind display names and address fields, and the shape of a sent message
or a draft (``record``).

Distractor senders, subjects and folder names lie outside the catalog's pools, so no
distractor matches a checker or makes a task start done.
"""

from __future__ import annotations

import re
from functools import lru_cache
from typing import Any

import yaml

ME = "alex@example.com"
DRAFTS, SENT = "__drafts__", "__sent__"

# Words that differ between Mail, Outlook and Thunderbird.
LOOK: dict[str, dict[str, str]] = {
    "macos": {
        "trash": "Trash",
        "junk": "Junk",
        "sent": "Sent",
        "new": "New Message",
        "new_btn": "New",
        "reply_all": "Reply All",
        "flag": "Flag",
        "unflag": "Unflag",
        "flag_glyph": "⚑",
        "junk_btn": "Junk",
        "not_junk": "Not Junk",
        "move_btn": "Move",
        "move_to": "Move to",
        "unread": "Mark as Unread",
        "read": "Mark as Read",
        "all_read": "Mark All Messages as Read",
        "new_folder": "New Mailbox…",
        "new_folder_title": "New Mailbox",
        "delete_folder": "Delete Mailbox",
        "folders_header": "Mailboxes",
        "folder_word": "mailbox",
        "settings_title": "Settings",
        "rule_title": "Add Rule",
        "rule_name": "Description:",
        "rule_from": "If From contains:",
        "rule_folder": "Move Message to:",
        "rule_add": "Add Rule…",
        "rule_remove": "Remove",
        "rule_run": "Apply Rules",
        "signature": "Signature:",
        "re": "Re: ",
        "fwd": "Fwd: ",
        "attach": "Attach",
        "send": "Send",
    },
    "windows": {
        "trash": "Deleted Items",
        "junk": "Junk Email",
        "sent": "Sent Items",
        "new": "New Email",
        "new_btn": "New mail",
        "reply_all": "Reply all",
        "flag": "Flag",
        "unflag": "Clear Flag",
        "flag_glyph": "⚑",
        "junk_btn": "Report",
        "not_junk": "Not Junk",
        "move_btn": "Move to",
        "move_to": "Move to Folder",
        "unread": "Mark as unread",
        "read": "Mark as read",
        "all_read": "Mark all as read",
        "new_folder": "New Folder…",
        "new_folder_title": "Create New Folder",
        "delete_folder": "Delete Folder",
        "folders_header": "Folders",
        "folder_word": "folder",
        "settings_title": "Outlook Options",
        "rule_title": "Create Rule",
        "rule_name": "Rule name:",
        "rule_from": "From:",
        "rule_folder": "Move to folder:",
        "rule_add": "New Rule…",
        "rule_remove": "Delete",
        "rule_run": "Run Rules Now",
        "signature": "Signature for new messages:",
        "re": "RE: ",
        "fwd": "FW: ",
        "attach": "Attach File",
        "send": "Send",
    },
    "linux": {
        "trash": "Trash",
        "junk": "Junk",
        "sent": "Sent",
        "new": "New Message",
        "new_btn": "Write",
        "reply_all": "Reply All",
        "flag": "Add Star",
        "unflag": "Remove Star",
        "flag_glyph": "★",
        "junk_btn": "Junk",
        "not_junk": "Not Junk",
        "move_btn": "Move",
        "move_to": "Move To",
        "unread": "Mark as Unread",
        "read": "Mark as Read",
        "all_read": "Mark Folder Read",
        "new_folder": "New Folder…",
        "new_folder_title": "New Folder",
        "delete_folder": "Delete Folder",
        "folders_header": ME,
        "folder_word": "folder",
        "settings_title": "Account Settings",
        "rule_title": "Filter Rules",
        "rule_name": "Filter name:",
        "rule_from": "From contains:",
        "rule_folder": "Move Message to:",
        "rule_add": "New…",
        "rule_remove": "Delete",
        "rule_run": "Run Now",
        "signature": "Signature text:",
        "re": "Re: ",
        "fwd": "Fwd: ",
        "attach": "Attach",
        "send": "Send",
    },
}
# Settings tabs per look: (label, what it holds).
SETTINGS_TABS = {
    "macos": [("General", "general"), ("Rules", "rules"), ("Signatures", "signature")],
    "windows": [("General", "general"), ("Mail", "signature"), ("Rules", "rules")],
    "linux": [
        ("Server Settings", "general"),
        ("Account", "signature"),
        ("Message Filters", "rules"),
    ],
}
CHECK_OPTIONS = [
    "Every minute",
    "Every 5 minutes",
    "Every 15 minutes",
    "Every 30 minutes",
    "Manually",
]
TOOLBAR = {  # button ids in toolbar order; "move" is a dropdown
    "macos": ["new", "delete", "junk", "reply", "reply_all", "forward", "flag", "unread", "move"],
    "windows": ["new", "delete", "junk", "move", "reply", "reply_all", "forward", "unread", "flag"],
    "linux": ["new", "reply", "reply_all", "forward", "flag", "unread", "junk", "delete", "move"],
}
TIMES = ["10:42 AM", "9:58 AM", "9:15 AM", "8:31 AM", "8:03 AM", "Yesterday", "Yesterday"]
DAYS = ["Friday", "Thursday", "Wednesday", "Tuesday", "Monday"]

# Seeded distractor content: senders, subjects and folder names outside the catalog's
# pools, so that no distractor matches a checker or makes a task start done.
DISTRACTOR_NAMES = {
    "jordan.blake@example.net": "Jordan Blake",
    "mia.wong@example.net": "Mia Wong",
    "li.na@example.net": "Li Na",
    "carlos.diaz@example.net": "Carlos Diaz",
    "team@projecthub.example.com": "ProjectHub",
    "noreply@bank.example.com": "Example Bank",
    "support@cloudbox.example.com": "CloudBox Support",
    "orders@bookshop.example.com": "Corner Bookshop",
    "hr@contoso.example.com": "Contoso HR",
    "news@technews.example.com": "Tech News Daily",
}
DISTRACTOR_MESSAGES = [
    (
        "jordan.blake@example.net",
        "Weekend hike?",
        "Are you up for the ridge trail on Saturday? We could leave at 8.",
        [],
    ),
    (
        "team@projecthub.example.com",
        "Weekly project digest",
        "5 tasks were completed this week. 2 are due soon.",
        [],
    ),
    (
        "noreply@bank.example.com",
        "Your statement is ready",
        "Your monthly statement is now available online.",
        [],
    ),
    (
        "support@cloudbox.example.com",
        "Storage almost full",
        "You have used 92% of your storage. Upgrade to get more space.",
        [],
    ),
    (
        "orders@bookshop.example.com",
        "Your order has shipped",
        "Your order #5521 is on its way.",
        ["packing-slip.pdf"],
    ),
    (
        "mia.wong@example.net",
        "Book club this Thursday",
        "We are reading chapters 4 to 7. Snacks welcome!",
        [],
    ),
    (
        "hr@contoso.example.com",
        "Benefits enrollment opens Monday",
        "Please review the attached guide before you enroll.",
        ["benefits-guide.pdf"],
    ),
    (
        "li.na@example.net",
        "Dinner at our place?",
        "We are making dumplings on Sunday. Can you come?",
        [],
    ),
    (
        "carlos.diaz@example.net",
        "Minutes from the planning call",
        "Attached are the minutes. Action items are at the end.",
        ["minutes.pdf"],
    ),
    (
        "news@technews.example.com",
        "Top stories this morning",
        "Today's headlines in tech, science and gadgets.",
        [],
    ),
    ("jordan.blake@example.net", "Trail map", "Here is the map for Saturday.", ["trail-map.pdf"]),
    (
        "mia.wong@example.net",
        "Lemon cake recipe",
        "Here is the recipe you asked for. Use fresh lemons!",
        [],
    ),
]
DISTRACTOR_SPAM = [
    ("offers@cheapdeals.example.net", "Limited offer: a free phone today"),
    ("alerts@parcel-track.example.net", "Your parcel could not be delivered"),
]
DISTRACTOR_FOLDERS = ["Work", "Bills", "School", "Volunteering"]
DISTRACTOR_SENT = [
    (["jordan.blake@example.net"], "Re: Weekend hike?", "Count me in. See you at 8."),
    (["li.na@example.net"], "Re: Dinner at our place?", "I would love to. I'll bring dessert."),
    (["carlos.diaz@example.net"], "Agenda for next week", "Here is a first pass at the agenda."),
]
DISTRACTOR_DRAFTS = [
    (["mia.wong@example.net"], "Next book?", "How about we read something lighter next month"),
    (
        ["hr@contoso.example.com"],
        "Question about benefits",
        "Hi, I had a question about the dental plan",
    ),
]


@lru_cache(maxsize=1)
def address_book() -> dict[str, str]:
    """Display names of known addresses: the catalog's people and the distractor senders."""
    book = dict(DISTRACTOR_NAMES)
    try:
        from cua_bench.resources import default_catalog_dir

        data = yaml.safe_load((default_catalog_dir() / "pools" / "people.yaml").read_text())
        for person in data["pools"]["people"]:
            book[person["email"]] = person["name"]
    except (OSError, KeyError, TypeError, yaml.YAMLError):
        pass
    return book


def display_name(address: str) -> str:
    return address_book().get(address.lower(), address)


def parse_addresses(text: str) -> tuple[list[str], list[str]]:
    """(addresses, invalid tokens) of a To / Cc / Bcc field: comma or semicolon separated;
    'Name <a@b>' and known contact names resolve to the address."""
    names = {n.lower(): a for a, n in address_book().items()}
    good, bad = [], []
    for token in re.split(r"[,;]", text):
        token = token.strip()
        if not token:
            continue
        m = re.search(r"<([^>]+)>", token)
        if m:
            token = m.group(1).strip()
        if re.fullmatch(r"[^@\s]+@[^@\s]+\.[^@\s]+", token):
            good.append(token)
        elif token.lower() in names:
            good.append(names[token.lower()])
        else:
            bad.append(token)
    return good, bad


def record(
    to: list[str], cc: list[str], bcc: list[str], subject: str, body: str, files: list[str]
) -> dict[str, Any]:
    """A sent message or a draft as ``sent`` / ``drafts`` hold it."""
    return {
        "to": list(to),
        "cc": list(cc),
        "bcc": list(bcc),
        "subject": subject,
        "body": body,
        "attachments": list(files),
    }
