"""Contacts / People / GNOME Contacts (row 5).

State (``tasks/templates/contacts.yaml``): ``people`` (one card per person: first, last,
email, phone, company, title, birthday as YYYY-MM-DD, address as one line 'street, city',
notes, website, nickname; a missing field is '' or absent) and ``settings`` (``sort_by``:
'first' or 'last'; ``name_order``: 'first' or 'last', how names are shown, the setting
next to Sort By that a near miss changes instead).

One main window: a searchable list on the left, the selected card on the right. A card
changes only through its Edit mode, and only when Done (Save in People) commits the
draft; until then the typed values live in the window, so an uncommitted edit looks
almost done. Merging: Command-click two cards and Card > Merge Selected Cards (macOS),
Link on the card (People), selection mode and Link (GNOME Contacts).
"""

from __future__ import annotations

import datetime
import random
import re
from collections.abc import Callable, Iterator, Sequence
from typing import Any

from PIL import Image, ImageDraw

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.oracle import Driver, OracleError, first_of
from cua_bench.envs.sim.text import draw_text, fit_text, line_height
from cua_bench.envs.sim.widgets import (
    Button,
    Dropdown,
    Label,
    ListView,
    Menu,
    MenuItem,
    Panel,
    Row,
    Tabs,
    TextField,
    Widget,
)
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action, Task

FIELDS = (
    "first",
    "last",
    "email",
    "phone",
    "company",
    "title",
    "birthday",
    "address",
    "notes",
    "website",
    "nickname",
)
OPTIONAL = ("title", "birthday", "nickname", "website")  # shown in Edit once set or added
MONTHS = [datetime.date(2000, m, 1).strftime("%B") for m in range(1, 13)]
LABELS = {
    "macos": {
        "first": "First",
        "last": "Last",
        "company": "Company",
        "title": "Job Title",
        "phone": "mobile",
        "email": "email",
        "address": "address",
        "birthday": "birthday",
        "nickname": "nickname",
        "website": "URL",
        "notes": "note",
    },
    "windows": {
        "first": "First name",
        "last": "Last name",
        "company": "Company",
        "title": "Job title",
        "phone": "Mobile phone",
        "email": "Personal email",
        "address": "Address",
        "birthday": "Birthday",
        "nickname": "Nickname",
        "website": "Website",
        "notes": "Notes",
    },
    "linux": {
        "first": "First name",
        "last": "Last name",
        "company": "Company",
        "title": "Job title",
        "phone": "Phone",
        "email": "Email",
        "address": "Address",
        "birthday": "Birthday",
        "nickname": "Nickname",
        "website": "Website",
        "notes": "Note",
    },
}
ADD_FIELD = {  # the control that adds an optional field in Edit mode, per look
    "macos": "Add Field",  # Card > Add Field
    "windows": "+ Other",
    "linux": "New Detail",
}
ADD_LABELS = {  # the optional fields as the Add Field menu names them
    "macos": {
        "title": "Job Title",
        "birthday": "Birthday",
        "nickname": "Nickname",
        "website": "URL",
    },
    "windows": {
        "title": "Job title",
        "birthday": "Birthday",
        "nickname": "Nickname",
        "website": "Website",
    },
    "linux": {
        "title": "Job title",
        "birthday": "Birthday",
        "nickname": "Nickname",
        "website": "Website",
    },
}
COMMIT = {"macos": "Done", "windows": "Save", "linux": "Done"}
SORT_LABELS = {  # settings value -> option label
    "macos": {"first": "First Name", "last": "Last Name"},
    "windows": {"first": "First name", "last": "Last name"},
    "linux": {"first": "Sort by First Name", "last": "Sort by Surname"},
}
ORDER_LABELS = {
    "macos": {"first": "Before last name", "last": "Following last name"},
    "windows": {"first": "First, last", "last": "Last, first"},
}
# Where a 'wrong_place' near miss types a value: the neighbouring field of the card.
WRONG_FIELD = {
    "phone": "notes",
    "email": "website",
    "company": "title",
    "title": "company",
    "birthday": "notes",
    "address": "notes",
    "notes": "address",
    "website": "notes",
    "nickname": "notes",
    "last": "first",
}
# Seeded people: none shares a name, phone, email or company with the catalog's pools.
DISTRACTORS = [
    ("Anna", "Berg", "anna.berg@example.net", "(555) 622-1904", "Berg Architects"),
    ("Ben", "Okoro", "ben.okoro@example.net", "(555) 348-2210", ""),
    ("Carla", "Mendes", "carla.mendes@example.net", "(555) 771-0452", "Mendes Bakery"),
    ("David", "Levy", "david.levy@example.net", "(555) 259-8130", "Levy & Park LLP"),
    ("Elena", "Petrova", "elena.p@example.net", "(555) 480-3317", ""),
    ("Felix", "Wagner", "felix.wagner@example.net", "(555) 935-6621", "Wagner Auto Repair"),
    ("Gina", "Russo", "gina.russo@example.net", "(555) 164-7709", ""),
    ("Hugo", "Laurent", "hugo.laurent@example.net", "(555) 817-2046", "Laurent Studio"),
    ("Iris", "Novak", "iris.novak@example.net", "(555) 302-9985", ""),
    ("Jonas", "Eriksen", "jonas.eriksen@example.net", "(555) 546-1173", "Nordic Freight"),
    ("Kara", "Singh", "kara.singh@example.net", "(555) 689-4402", ""),
    ("Leo", "Marino", "leo.marino@example.net", "(555) 213-5568", "Marino Dental"),
    ("Nadia", "Hassan", "nadia.hassan@example.net", "(555) 871-3390", ""),
    ("Oscar", "Lindqvist", "oscar.l@example.net", "(555) 427-6615", "Lindqvist Design"),
    ("Mom", "", "", "(555) 390-1122", ""),
]


# ---------------------------------------------------------------- field values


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


# ---------------------------------------------------------------- widgets


class ContactList(ListView):
    """The contact list: a click selects, a Command / Ctrl / Shift-click adds the card to
    the selection (``on_pick``), Delete asks to delete the selected card."""

    def __init__(
        self,
        *args: Any,
        picked: Sequence[str] = (),
        on_pick: Callable[[str], None] | None = None,
        on_delete: Callable[[], None] | None = None,
        **kw: Any,
    ) -> None:
        super().__init__(*args, **kw)
        self.picked = list(picked)
        self.on_pick, self.on_delete = on_pick, on_delete

    def on_click(self, x: float, y: float, win: Window) -> bool:
        key = self.key_at(x, y, win)
        if key is not None and self.on_pick and win.desktop.held & {"cmd", "ctrl", "shift"}:
            self.on_pick(key)
            return True
        return super().on_click(x, y, win)

    def on_key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        if key in ("backspace", "delete") and not mods and self.on_delete and self.selected:
            self.on_delete()
            return True
        return super().on_key(key, mods, win)

    def draw_self(self, img: Image.Image, win: Window) -> None:
        super().draw_self(img, win)
        t = win.theme
        size = t.font_size
        for key in self.picked:  # the rest of a multiple selection
            r = self.row_rect(key, win)
            row = next((row for row in self.rows if row.key == key), None)
            if r is None or row is None or key == self.selected:
                continue
            ImageDraw.Draw(img).rectangle(r.box(), fill=t.color("list_selected"))
            draw_text(
                img,
                (r.x + 8, r.y + (r.h - line_height(size)) // 2),
                fit_text(str(row.cells[0]), r.w - 16, size, row.bold),
                t.color("list_selected_text"),
                size,
                row.bold,
            )


# ---------------------------------------------------------------- the app


class ContactsApp(App):
    app_id = "contacts"
    icon_color = (196, 140, 84)
    icon_glyph = "@"
    default_size = (900, 600)
    near_misses = ("skip_commit", "wrong_place")

    def initial_state(self) -> dict[str, Any]:
        # macOS sorts by last name out of the box, People and GNOME Contacts by first name.
        sort_by = "last" if self.desktop.theme.name == "macos" else "first"
        return {"people": [], "settings": {"sort_by": sort_by, "name_order": "first"}}

    def seed(self, rng: random.Random) -> None:
        cities = ["Madison", "Tucson", "Raleigh", "Spokane", "Tampa", "Omaha"]
        for first, last, email, phone, company in rng.sample(DISTRACTORS, k=rng.randint(5, 9)):
            card = {f: "" for f in FIELDS}
            card.update(first=first, last=last, email=email, phone=phone, company=company)
            if rng.random() < 0.4:
                card["address"] = f"{rng.randint(2, 990)} Pine Street, {rng.choice(cities)}"
            self.people.append(card)

    # ---------------------------------------------------------------- state helpers

    @property
    def people(self) -> list[dict[str, Any]]:
        return self.state.setdefault("people", [])

    @property
    def settings(self) -> dict[str, Any]:
        return self.state.setdefault("settings", {})

    def has(self, person: dict[str, Any]) -> bool:
        return any(p is person for p in self.people)

    def key_of(self, person: dict[str, Any]) -> str:
        for i, p in enumerate(self.people):
            if p is person:
                return str(i)
        raise KeyError("the card is no longer in the contacts")

    def person_at(self, key: str) -> dict[str, Any] | None:
        i = int(key)
        return self.people[i] if 0 <= i < len(self.people) else None

    def display_name(self, p: dict[str, Any]) -> str:
        first, last = val(p, "first").strip(), val(p, "last").strip()
        if first and last:
            if self.settings.get("name_order") == "last":
                return f"{last}, {first}" if self.theme_name != "windows" else f"{last} {first}"
            return f"{first} {last}"
        return first or last or val(p, "company") or "No Name"

    def sorted_people(self) -> list[dict[str, Any]]:
        by_last = self.settings.get("sort_by") == "last"

        def key(p: dict[str, Any]) -> tuple[str, str]:
            first, last = val(p, "first").casefold(), val(p, "last").casefold()
            return (last or first, first) if by_last else (first or last, last)

        return sorted(self.people, key=key)

    @staticmethod
    def matches(p: dict[str, Any], query: str) -> bool:
        q = query.strip().casefold()
        if not q:
            return True
        text = " ".join(val(p, f) for f in FIELDS).casefold()
        if q in text or q in f"{val(p, 'first')} {val(p, 'last')}".casefold():
            return True
        return len(digits(q)) >= 3 and digits(q) in digits(val(p, "phone"))

    # ---------------------------------------------------------------- windows

    def main_window(self) -> Window | None:
        return next((w for w in self.main_windows() if w.data.get("kind") == "main"), None)

    def open_main(self, rng: random.Random | None = None) -> Window:
        title = {"macos": "Contacts", "windows": "People", "linux": "Contacts"}[self.theme_name]
        return self.open_window(title, rng=rng, data=self._fresh_data())

    @staticmethod
    def _fresh_data() -> dict[str, Any]:
        return {
            "kind": "main",
            "selected": [],  # cards, the shown one first
            "query": "",
            "draft": None,  # the Edit mode's values, or None when not editing
            "target": None,  # the card being edited (None: a new card)
            "shown": [],  # optional fields added to the Edit form
            "pane": "card",  # People: 'card' or 'settings'
            "select_mode": False,  # GNOME Contacts' selection mode
            "checked": [],
        }

    def activate(self) -> None:
        win = self.main_window()
        if win is None:
            self.open_main()
        else:
            self.desktop.raise_window(win)

    def sync(self) -> None:
        for win in self.main_windows():
            data = win.data
            if data.get("kind") != "main":
                continue
            data["selected"] = [p for p in data["selected"] if self.has(p)]
            data["checked"] = [p for p in data["checked"] if self.has(p)]
            target = data.get("target")
            if data.get("draft") is not None and target is not None and not self.has(target):
                data.update(draft=None, target=None, shown=[])

    def app_menu_items(self, win: Window) -> list[MenuItem]:
        return [MenuItem("Settings…", action=self.open_settings_window, shortcut=("mod", ","))]

    # ---------------------------------------------------------------- actions

    def select(self, win: Window, person: dict[str, Any]) -> None:
        if win.data.get("draft") is not None:
            return  # the list is locked while a card is being edited
        win.data.update(selected=[person], pane="card")
        self.touch()

    def pick(self, win: Window, person: dict[str, Any]) -> None:
        """Command-click: add to (or take out of) a multiple selection."""
        if win.data.get("draft") is not None:
            return
        sel = win.data["selected"]
        if any(p is person for p in sel):
            if len(sel) > 1:
                sel[:] = [p for p in sel if p is not person]
        else:
            sel.append(person)
        self.touch()

    def shown_person(self, win: Window) -> dict[str, Any] | None:
        sel = win.data.get("selected") or []
        return sel[0] if len(sel) == 1 else None

    def new_contact(self, win: Window) -> None:
        if win.data.get("draft") is not None:
            return
        win.data.update(draft=self._draft({}), target=None, shown=[], pane="card")
        win.data["select_mode"] = False
        win.focus("edit.first")
        self.touch()

    def start_edit(self, win: Window) -> None:
        person = self.shown_person(win)
        if person is None or win.data.get("draft") is not None:
            return
        shown = [f for f in OPTIONAL if person.get(f)]
        win.data.update(draft=self._draft(person), target=person, shown=shown, pane="card")
        self.touch()

    def add_field(self, win: Window, field: str) -> None:
        if win.data.get("draft") is None:
            self.start_edit(win)
        if win.data.get("draft") is None:
            return
        if field not in win.data["shown"]:
            win.data["shown"].append(field)
        win.focus(
            "edit.bmonth" if field == "birthday" and self.theme_name != "macos" else f"edit.{field}"
        )
        self.touch()

    def _draft(self, person: dict[str, Any]) -> dict[str, str]:
        draft = {f: val(person, f) for f in FIELDS}
        draft["street"], draft["city"] = split_address(draft.pop("address"))
        iso = draft["birthday"]
        draft["birthday"] = show_date(iso)
        try:
            day = datetime.date.fromisoformat(iso)
            draft.update(bmonth=MONTHS[day.month - 1], bday=str(day.day), byear=str(day.year))
        except ValueError:
            draft.update(bmonth="", bday="", byear="")
        return draft

    def _values(self, win: Window) -> dict[str, str]:
        """The card fields a draft commits to."""
        draft = win.data["draft"]
        values = {f: draft.get(f, "").strip() for f in FIELDS if f not in ("address", "birthday")}
        values["address"] = join_address(draft["street"], draft["city"])
        if self.theme_name == "macos":
            iso = parse_date(draft["birthday"])
        else:
            month = month_number(draft["bmonth"]) if draft["bmonth"] else None
            typed = (draft["bmonth"], draft["bday"].strip(), draft["byear"].strip())
            iso = "" if not any(typed) else None
            if month and typed[1].isdigit() and typed[2].isdigit():
                iso = parse_date(f"{typed[2]}-{month}-{typed[1]}")
        target = win.data.get("target")
        old = str(target.get("birthday", "") or "") if target else ""
        values["birthday"] = old if iso is None else iso  # a date that is no date is dropped
        return values

    def commit_edit(self, win: Window) -> None:
        if win.data.get("draft") is None:
            return
        values = self._values(win)
        target = win.data.get("target")
        if target is None:
            if any(values.values()):  # an empty new card is discarded, as on every OS
                card = {f: values.get(f, "") for f in FIELDS}
                self.people.append(card)
                win.data["selected"] = [card]
        else:
            target.update(values)
        win.data.update(draft=None, target=None, shown=[])
        win.focus(None)
        self.touch()

    def cancel_edit(self, win: Window) -> None:
        win.data.update(draft=None, target=None, shown=[])
        win.focus(None)
        self.touch()

    def ask_delete(self, win: Window, cards: list[dict[str, Any]] | None = None) -> None:
        cards = cards if cards is not None else list(win.data.get("selected") or [])
        if not cards or win.data.get("draft") is not None:
            return
        name = self.display_name(cards[0])
        theme = self.theme_name
        message = {
            "macos": f"Are you sure you want to delete the card “{name}”?"
            if len(cards) == 1
            else f"Are you sure you want to delete these {len(cards)} cards?",
            "windows": f"Delete {name}? This contact will be removed from People.",
            "linux": f"Delete {name}?",
        }[theme]
        dialogs.confirm_dialog(
            win,
            message,
            [
                ("cancel", "Cancel", None, False),
                ("delete", "Delete", lambda: self.delete(win, cards), True),
            ],
        )

    def delete(self, win: Window, cards: list[dict[str, Any]]) -> None:
        self.state["people"] = [p for p in self.people if not any(p is c for c in cards)]
        win.data.update(selected=[], checked=[])
        self.sync()
        self.touch()

    def merge(self, win: Window, cards: list[dict[str, Any]]) -> None:
        """Fold the other cards into the first: a field keeps the first value it has on
        any card; notes are joined."""
        cards = [c for c in cards if self.has(c)]
        if len(cards) < 2:
            return
        keep = cards[0]
        for other in cards[1:]:
            for f in FIELDS:
                mine, theirs = val(keep, f), val(other, f)
                if f == "notes" and mine and theirs and theirs not in mine:
                    keep[f] = f"{mine}\n{theirs}"
                elif not mine and theirs:
                    keep[f] = theirs
        self.state["people"] = [p for p in self.people if not any(p is c for c in cards[1:])]
        win.data.update(selected=[keep], checked=[], select_mode=False)
        self.sync()
        self.touch()

    def set_setting(self, key: str, value: str) -> None:
        self.settings[key] = value
        self.touch()

    def open_settings_window(self) -> None:
        existing = next((w for w in self.main_windows() if w.data.get("kind") == "settings"), None)
        if existing is not None:
            self.desktop.raise_window(existing)
            return
        self.open_window("General", size=(520, 250), data={"kind": "settings", "tab": "General"})

    def link_dialog(self, win: Window) -> None:
        """People's Link: pick the card to join to the shown one."""
        person = self.shown_person(win)
        if person is None:
            return

        def build(dlg: Window, c: Rect) -> list[Widget]:
            v = dlg.data["values"]
            rows = [  # the cards there are now (the list is built again on every change)
                Row(self.key_of(p), [self.display_name(p), val(p, "email") or val(p, "phone")])
                for p in self.sorted_people()
                if p is not person
            ]
            return [
                Label(
                    "link.prompt",
                    Rect(20, c.y + 12, c.w - 40, 24),
                    f"Choose a contact to link with {self.display_name(person)}",
                ),
                ListView(
                    "link.list",
                    Rect(20, c.y + 44, c.w - 40, c.h - 110),
                    rows,
                    selected=v.get("key"),
                    on_select=lambda k: v.__setitem__("key", k),
                    columns=[("Name", 200), ("Details", 240)],
                ),
            ]

        def ok(values: dict[str, Any]) -> None:
            other = self.person_at(values["key"]) if values.get("key") else None
            if other is not None:
                self.merge(win, [person, other])

        dialogs.form_dialog(
            win, "Link contacts", (500, 400), build, ok, {"key": None}, ok_label="Link"
        )

    def popup_below(self, win: Window, r: Rect, items: list[MenuItem], name: str) -> None:
        win.desktop.open_popup(
            items, win.to_screen(Rect(r.x, r.bottom, r.w, 0)), owner=win, popup_id=f"menu:{name}"
        )

    def add_field_items(self, win: Window) -> list[MenuItem]:
        shown = win.data.get("shown") or []
        labels = ADD_LABELS[self.theme_name]
        return [
            MenuItem(
                labels[f],
                action=lambda f=f: self.add_field(win, f),
                enabled=f not in shown,
                id=f"add:{f}",
            )
            for f in OPTIONAL
        ]

    def add_field_submenu(self, win: Window) -> None:
        """Card > Add Field: the submenu opens beside the item that was chosen."""
        x, y = win.desktop.pointer
        win.desktop.open_popup(
            self.add_field_items(win),
            Rect(int(x) + 90, int(y) - 14, 0, 0),
            owner=win,
            popup_id="menu:Add Field",
        )

    # ---------------------------------------------------------------- menus

    def menus(self, win: Window) -> list[Menu]:
        if win.is_dialog or win.data.get("kind") != "main":
            return []
        theme = self.theme_name
        editing = win.data.get("draft") is not None
        if theme == "macos":
            sel = win.data.get("selected") or []
            return [
                Menu(
                    "File",
                    [
                        MenuItem(
                            "New Card", action=lambda: self.new_contact(win), shortcut=("mod", "n")
                        ),
                    ],
                ),
                Menu(
                    "Edit",
                    [
                        MenuItem(
                            "Delete Card",
                            action=lambda: self.ask_delete(win),
                            enabled=bool(sel) and not editing,
                        ),
                    ],
                ),
                Menu(
                    "Card",
                    [
                        MenuItem(
                            "Edit Card",
                            action=lambda: self.start_edit(win),
                            shortcut=("mod", "l"),
                            enabled=len(sel) == 1 and not editing,
                        ),
                        MenuItem(
                            "Add Field",
                            action=lambda: self.add_field_submenu(win),
                            enabled=editing or len(sel) == 1,
                        ),
                        MenuItem(
                            "Merge Selected Cards",
                            action=lambda: self.merge(win, list(sel)),
                            shortcut=("mod", "shift", "l"),
                            enabled=len(sel) >= 2 and not editing,
                            separator_before=True,
                        ),
                    ],
                ),
            ]
        if theme == "linux":
            sort_by = self.settings.get("sort_by")
            labels = SORT_LABELS["linux"]
            return [
                Menu(
                    "Contacts",
                    [
                        MenuItem(
                            "New Contact",
                            action=lambda: self.new_contact(win),
                            shortcut=("mod", "n"),
                        ),
                        MenuItem(
                            labels["first"],
                            action=lambda: self.set_setting("sort_by", "first"),
                            checked=sort_by == "first",
                            separator_before=True,
                        ),
                        MenuItem(
                            labels["last"],
                            action=lambda: self.set_setting("sort_by", "last"),
                            checked=sort_by == "last",
                        ),
                        MenuItem("About Contacts", separator_before=True),
                    ],
                )
            ]
        return []  # People has no menu bar: its commands are buttons in the window

    # ---------------------------------------------------------------- view

    def build(self, win: Window) -> Widget:
        c = win.content()
        if win.data.get("kind") == "settings":
            return self._settings_window(win, c)
        list_w = 270
        left = Rect(c.x, c.y, list_w, c.h)
        right = Rect(c.x + list_w + 1, c.y, c.w - list_w - 1, c.h)
        children: list[Widget] = [
            Panel(
                "contacts.sidebar",
                left,
                self._list_column(win, left),
                color=win.theme.color("sidebar"),
            ),
            Panel(
                "contacts.divider",
                Rect(left.right, c.y, 1, c.h),
                color=win.theme.color("field_border"),
            ),
        ]
        if self.theme_name == "windows" and win.data.get("pane") == "settings":
            children.append(Panel("contacts.settings", right, self._settings_pane(win, right)))
        elif win.data.get("draft") is not None:
            children.append(Panel("contacts.editor", right, self._edit_pane(win, right)))
        else:
            children.append(Panel("contacts.card", right, self._card_pane(win, right)))
        return Panel("contacts", c, children)

    # -- the list column

    def _list_column(self, win: Window, r: Rect) -> list[Widget]:
        theme = self.theme_name
        data = win.data
        out: list[Widget] = []
        y = r.y + 8
        if theme == "windows":
            out.append(
                Label(
                    "contacts.heading", Rect(r.x + 12, y, 120, 28), "Contacts", bold=True, size=16
                )
            )
            out.append(
                Button(
                    "contacts.new",
                    Rect(r.right - 84, y, 34, 28),
                    "+",
                    lambda: self.new_contact(win),
                )
            )
            more = Rect(r.right - 44, y, 34, 28)
            out.append(
                Button(
                    "contacts.more",
                    more,
                    "…",
                    lambda: self.popup_below(
                        win,
                        more,
                        [MenuItem("Settings", action=lambda: self._show_pane(win, "settings"))],
                        "more",
                    ),
                )
            )
            y += 36
        elif theme == "linux":
            out.append(
                Button("contacts.new", Rect(r.x + 8, y, 34, 28), "+", lambda: self.new_contact(win))
            )
            label = "Cancel" if data.get("select_mode") else "Select"
            out.append(
                Button(
                    "contacts.select",
                    Rect(r.right - 78, y, 70, 28),
                    label,
                    lambda: self._toggle_select_mode(win),
                )
            )
            y += 36

        def search(text: str) -> None:
            data["query"] = text

        placeholder = "Search" if theme != "linux" else "Search contacts"
        out.append(
            TextField(
                "contacts.search",
                Rect(r.x + 8, y, r.w - 16, 28),
                data.get("query", ""),
                search,
                placeholder=placeholder,
            )
        )
        y += 36
        bottom = r.bottom - (44 if theme == "linux" and data.get("select_mode") else 0)
        out.append(self._contact_list(win, Rect(r.x, y, r.w, bottom - y)))
        if theme == "linux" and data.get("select_mode"):
            checked = data.get("checked") or []
            bar = Rect(r.x, bottom, r.w, 44)
            out.append(
                Panel(
                    "contacts.action_bar",
                    bar,
                    [
                        Button(
                            "contacts.link",
                            Rect(bar.x + 8, bar.y + 8, 80, 28),
                            "Link",
                            lambda: self.merge(win, list(checked)),
                            enabled=len(checked) >= 2,
                        ),
                        Button(
                            "contacts.delete_selected",
                            Rect(bar.right - 88, bar.y + 8, 80, 28),
                            "Delete",
                            lambda: self.ask_delete(win, list(checked)),
                            enabled=bool(checked),
                        ),
                    ],
                    color=win.theme.color("sidebar"),
                )
            )
        return out

    def _contact_list(self, win: Window, r: Rect) -> Widget:
        data = win.data
        query = data.get("query", "")
        shown = [p for p in self.sorted_people() if self.matches(p, query)]
        select_mode = self.theme_name == "linux" and data.get("select_mode")
        checked = data.get("checked") or []
        rows = [
            Row(
                self.key_of(p),
                [self.display_name(p)],
                icon=("☑" if any(p is q for q in checked) else "☐") if select_mode else None,
            )
            for p in shown
        ]
        sel = data.get("selected") or []

        def on_select(key: str) -> None:
            person = self.person_at(key)
            if person is None:
                return
            if select_mode:
                self._toggle_checked(win, person)
            else:
                self.select(win, person)

        def on_pick(key: str) -> None:
            person = self.person_at(key)
            if person is not None:
                self.pick(win, person)

        return ContactList(
            "contacts.list",
            r,
            rows,
            selected=self.key_of(sel[0]) if sel and not select_mode else None,
            on_select=on_select,
            picked=[self.key_of(p) for p in sel[1:]],
            on_pick=on_pick if self.theme_name == "macos" else None,
            on_delete=(lambda: self.ask_delete(win)) if self.theme_name != "linux" else None,
            row_height=28,
            empty_text="No Results" if query else "No Contacts",
        )

    def _toggle_select_mode(self, win: Window) -> None:
        if win.data.get("draft") is not None:
            return
        win.data["select_mode"] = not win.data.get("select_mode")
        win.data["checked"] = []
        self.touch()

    def _toggle_checked(self, win: Window, person: dict[str, Any]) -> None:
        checked = win.data["checked"]
        if any(p is person for p in checked):
            checked[:] = [p for p in checked if p is not person]
        else:
            checked.append(person)
        self.touch()

    def _show_pane(self, win: Window, pane: str) -> None:
        if win.data.get("draft") is None:
            win.data["pane"] = pane
            self.touch()

    # -- the card

    def _card_pane(self, win: Window, r: Rect) -> list[Widget]:
        theme = self.theme_name
        sel = win.data.get("selected") or []
        person = self.shown_person(win)
        out: list[Widget] = []
        muted = win.theme.color("muted")
        if person is None:
            checked = win.data.get("checked") or []
            if self.theme_name == "linux" and win.data.get("select_mode"):
                text = f"{len(checked)} selected"
            elif len(sel) > 1:
                text = f"{len(sel)} cards selected"
            else:
                text = "No Contact Selected"
            out.append(
                Label(
                    "card.empty",
                    Rect(r.x, r.y + r.h // 2 - 20, r.w, 28),
                    text,
                    color=muted,
                    size=16,
                    align="center",
                )
            )
        else:
            out += self._card_header(win, person, r)
            y = r.y + 110
            labels = LABELS[theme]
            for f in ("phone", "email", "address", "birthday", "nickname", "website", "notes"):
                value = val(person, f)
                if not value:
                    continue
                shown = show_date(value) if f == "birthday" else value.replace("\n", " · ")
                out.append(
                    Label(
                        f"card.{f}_label",
                        Rect(r.x + 20, y, 110, 26),
                        labels[f],
                        color=muted,
                        align="right" if theme == "macos" else "left",
                    )
                )
                out.append(Label(f"card.{f}", Rect(r.x + 140, y, r.w - 160, 26), shown))
                y += 30
        out += self._card_buttons(win, r, person)
        return out

    def _card_header(self, win: Window, person: dict[str, Any], r: Rect) -> list[Widget]:
        initials = "".join(val(person, f)[:1] for f in ("first", "last")).upper() or "?"
        work = " · ".join(val(person, f) for f in ("title", "company") if val(person, f))
        nick = f"“{person['nickname']}”" if person.get("nickname") else ""
        return [
            Panel(
                "card.avatar",
                Rect(r.x + 24, r.y + 22, 64, 64),
                [
                    Label(
                        "card.initials",
                        Rect(r.x + 24, r.y + 22, 64, 64),
                        initials,
                        color=(255, 255, 255),
                        size=22,
                        bold=True,
                        align="center",
                    ),
                ],
                color=(150, 156, 170),
                radius=32,
            ),
            Label(
                "card.name",
                Rect(r.x + 104, r.y + 28, r.w - 130, 30),
                self.display_name(person),
                size=20,
                bold=True,
            ),
            Label(
                "card.work",
                Rect(r.x + 104, r.y + 60, r.w - 130, 22),
                " ".join(x for x in (nick, work) if x),
                color=win.theme.color("muted"),
            ),
        ]

    def _card_buttons(self, win: Window, r: Rect, person: dict[str, Any] | None) -> list[Widget]:
        theme = self.theme_name
        if theme == "macos":
            bar = Rect(r.x, r.bottom - 44, r.w, 44)
            return [
                Button(
                    "contacts.new",
                    Rect(bar.x + 12, bar.y + 8, 34, 28),
                    "+",
                    lambda: self.new_contact(win),
                ),
                Button(
                    "contacts.edit",
                    Rect(bar.x + 56, bar.y + 8, 70, 28),
                    "Edit",
                    lambda: self.start_edit(win),
                    enabled=person is not None,
                ),
            ]
        if person is None:
            return []
        if theme == "windows":
            more = Rect(r.right - 48, r.y + 12, 36, 28)
            return [
                Button(
                    "contacts.edit",
                    Rect(r.right - 186, r.y + 12, 64, 28),
                    "Edit",
                    lambda: self.start_edit(win),
                ),
                Button(
                    "contacts.link",
                    Rect(r.right - 116, r.y + 12, 62, 28),
                    "Link",
                    lambda: self.link_dialog(win),
                ),
                Button(
                    "contacts.card_more",
                    more,
                    "…",
                    lambda: self.popup_below(
                        win, more, [MenuItem("Delete", action=lambda: self.ask_delete(win))], "card"
                    ),
                ),
            ]
        more = Rect(r.right - 48, r.y + 12, 36, 28)
        return [
            Button(
                "contacts.edit",
                Rect(r.right - 120, r.y + 12, 64, 28),
                "Edit",
                lambda: self.start_edit(win),
            ),
            Button(
                "contacts.card_more",
                more,
                "⋮",
                lambda: self.popup_below(
                    win,
                    more,
                    [MenuItem("Delete Contact", action=lambda: self.ask_delete(win))],
                    "card",
                ),
            ),
        ]

    # -- the Edit form

    def _edit_pane(self, win: Window, r: Rect) -> list[Widget]:
        theme = self.theme_name
        draft = win.data["draft"]
        labels = LABELS[theme]
        shown = win.data.get("shown") or []
        muted = win.theme.color("muted")
        out: list[Widget] = []
        top = r.y + (56 if theme == "linux" else 16)
        lx, fx = r.x + 16, r.x + 140
        fw = r.w - 160
        y = top

        def setter(key: str) -> Callable[[str], None]:
            return lambda text: draft.__setitem__(key, text)

        def field(key: str, label: str, rect: Rect, placeholder: str = "", **kw: Any) -> None:
            out.append(
                TextField(
                    f"edit.{key}",
                    rect,
                    draft.get(key, ""),
                    setter(key),
                    placeholder=placeholder,
                    **kw,
                )
            )

        def row_label(key: str, label: str) -> None:
            out.append(
                Label(
                    f"edit.{key}_label",
                    Rect(lx, y, 114, 26),
                    label,
                    color=muted,
                    align="right" if theme == "macos" else "left",
                )
            )

        order = [
            "first",
            "last",
            "company",
            "title",
            "phone",
            "email",
            "address",
            "birthday",
            "nickname",
            "website",
            "notes",
        ]
        for f in order:
            if f in OPTIONAL and f not in shown:
                continue
            row_label(f, labels[f])
            if f == "address":
                sw = int(fw * 0.6)
                field("street", "Street", Rect(fx, y, sw - 6, 26), "Street")
                field("city", "City", Rect(fx + sw, y, fw - sw, 26), "City")
            elif f == "birthday" and theme != "macos":
                out.append(
                    Dropdown(
                        "edit.bmonth",
                        Rect(fx, y, 130, 26),
                        MONTHS,
                        draft.get("bmonth") or None,
                        setter("bmonth"),
                    )
                )
                field("bday", "Day", Rect(fx + 138, y, 56, 26), "Day")
                field("byear", "Year", Rect(fx + 202, y, 80, 26), "Year")
            elif f == "notes":
                field("notes", labels[f], Rect(fx, y, fw, 58), multiline=True)
                y += 32
            else:
                field(f, labels[f], Rect(fx, y, fw, 26), labels[f] if theme == "macos" else "")
            y += 32
        if theme != "macos":
            add = Rect(fx, y + 4, 130, 28)
            out.append(
                Button(
                    "edit.add_field",
                    add,
                    ADD_FIELD[theme],
                    lambda: self.popup_below(win, add, self.add_field_items(win), "add_field"),
                )
            )
        out += self._edit_buttons(win, r)
        if win.focus_id is None:
            win.focus_id = "edit.first"
        return out

    def _edit_buttons(self, win: Window, r: Rect) -> list[Widget]:
        theme = self.theme_name
        commit = COMMIT[theme]
        if theme == "macos":
            bar = Rect(r.x, r.bottom - 44, r.w, 44)
            return [
                Button(
                    "contacts.cancel",
                    Rect(bar.x + 12, bar.y + 8, 80, 28),
                    "Cancel",
                    lambda: self.cancel_edit(win),
                ),
                Button(
                    "contacts.done",
                    Rect(bar.x + 100, bar.y + 8, 70, 28),
                    commit,
                    lambda: self.commit_edit(win),
                    primary=True,
                ),
            ]
        if theme == "windows":
            return [
                Button(
                    "contacts.done",
                    Rect(r.right - 196, r.bottom - 44, 88, 30),
                    commit,
                    lambda: self.commit_edit(win),
                    primary=True,
                ),
                Button(
                    "contacts.cancel",
                    Rect(r.right - 100, r.bottom - 44, 88, 30),
                    "Cancel",
                    lambda: self.cancel_edit(win),
                ),
            ]
        return [
            Button(
                "contacts.cancel",
                Rect(r.x + 12, r.y + 12, 80, 30),
                "Cancel",
                lambda: self.cancel_edit(win),
            ),
            Button(
                "contacts.done",
                Rect(r.right - 92, r.y + 12, 80, 30),
                commit,
                lambda: self.commit_edit(win),
                primary=True,
            ),
        ]

    # -- settings

    def _settings_rows(self, win: Window, x: int, y: int, width: int) -> list[Widget]:
        theme = self.theme_name
        sort_labels, order_labels = SORT_LABELS[theme], ORDER_LABELS[theme]
        by_label = {v: k for k, v in sort_labels.items()}
        by_order = {v: k for k, v in order_labels.items()}
        first_label = "Show first name:" if theme == "macos" else "Show names by"
        sort_label = "Sort By:" if theme == "macos" else "Sort contact list by"
        return [
            Label(
                "settings.name_order_label",
                Rect(x, y, 170, 28),
                first_label,
                align="right" if theme == "macos" else "left",
            ),
            Dropdown(
                "settings.name_order",
                Rect(x + 180, y, width - 180, 28),
                list(order_labels.values()),
                order_labels.get(self.settings.get("name_order", "first")),
                lambda v: self.set_setting("name_order", by_order[v]),
            ),
            Label(
                "settings.sort_by_label",
                Rect(x, y + 44, 170, 28),
                sort_label,
                align="right" if theme == "macos" else "left",
            ),
            Dropdown(
                "settings.sort_by",
                Rect(x + 180, y + 44, width - 180, 28),
                list(sort_labels.values()),
                sort_labels.get(self.settings.get("sort_by", "first")),
                lambda v: self.set_setting("sort_by", by_label[v]),
            ),
        ]

    def _settings_window(self, win: Window, c: Rect) -> Widget:
        tabs = ["General", "Accounts", "Template", "Phone", "vCard"]
        tab = win.data.get("tab", "General")

        def choose(t: str) -> None:
            win.data["tab"] = t
            win.title = t
            self.touch()

        children: list[Widget] = [
            Tabs("settings.tabs", Rect(c.x + 10, c.y + 10, c.w - 20, 30), tabs, tab, choose)
        ]
        if tab == "General":
            children += self._settings_rows(win, c.x + 40, c.y + 70, c.w - 100)
        else:
            children.append(
                Label(
                    "settings.placeholder",
                    Rect(c.x, c.y + 100, c.w, 28),
                    f"No {tab.lower()} settings to change.",
                    color=win.theme.color("muted"),
                    align="center",
                )
            )
        return Panel("settings", c, children)

    def _settings_pane(self, win: Window, r: Rect) -> list[Widget]:
        return [
            Button(
                "settings.back",
                Rect(r.x + 12, r.y + 12, 64, 28),
                "‹ Back",
                lambda: self._show_pane(win, "card"),
            ),
            Label(
                "settings.title", Rect(r.x + 90, r.y + 12, 200, 28), "Settings", bold=True, size=18
            ),
            *self._settings_rows(win, r.x + 24, r.y + 70, min(460, r.w - 48)),
        ]

    # ---------------------------------------------------------------- oracle

    def oracle(self, task: Task, d: Driver) -> Iterator[Action]:
        p = task.params
        tid = task.template_id
        person = p.get("person") or {}

        def named(first: str, last: str) -> Callable[[dict[str, Any]], bool]:
            return lambda c: c.get("first") == first and c.get("last") == last

        who = named(person.get("first"), person.get("last"))
        steps: dict[str, Callable[[], Iterator[Action]]] = {
            "add_contact_phone": lambda: self._create(
                d, {"first": person["first"], "last": person["last"], "phone": person["phone"]}
            ),
            "add_contact_work": lambda: self._create(
                d,
                {
                    "first": person["first"],
                    "last": person["last"],
                    "company": person["company"],
                    "email": person["email"],
                },
            ),
            "change_phone": lambda: self._edit(d, who, {"phone": p["phone"]}),
            "add_email": lambda: self._edit(d, who, {"email": person["email"]}),
            "add_birthday": lambda: self._edit(d, who, {"birthday": p["day"]["text"]}),
            "set_company_title": lambda: self._edit(
                d, who, {"company": person["company"], "title": person["title"]}
            ),
            "add_address": lambda: self._edit(
                d, who, {"address": (p["addr"]["street"], p["addr"]["city"])}
            ),
            "fix_name_typo": lambda: self._edit(
                d, named(p["t"]["first"], p["t"]["wrong"]), {"last": p["t"]["right"]}
            ),
            "add_note": lambda: self._edit(d, who, {"notes": p["note"]}),
            "add_website": lambda: self._edit(d, who, {"website": p["url"]}),
            "add_nickname": lambda: self._edit(
                d, named(p["n"]["first"], p["n"]["last"]), {"nickname": p["n"]["nickname"]}
            ),
            "change_email": lambda: self._edit(d, who, {"email": p["email"]}),
            "email_for_phone_number": lambda: self._email_for_phone(d, p),
            "delete_contact": lambda: self._delete(
                d,
                named(p["keep"]["first"], p["keep"]["last"]) if d.mistake == "wrong_place" else who,
            ),
            "delete_by_company": lambda: self._delete_by_company(d, p),
            "merge_duplicates": lambda: self._merge(d, who),
            "sort_order": lambda: self._sort(d, p["s"]["key"]),
        }
        if tid not in steps:
            raise OracleError(f"contacts has no oracle for template {tid!r}")
        yield from steps[tid]()
        yield d.finish()

    # -- pieces

    def _main(self, d: Driver) -> Iterator[Action]:
        """Focus the main window (launching the app), with no dialog or edit pending: one
        left by an earlier plan (cut short by actions in between, such as an epsilon
        policy's random ones) is cancelled, and the plan starts from the card list."""
        yield from d.open_app(self.app_id)
        win = self.main_window()
        if win is None:
            raise OracleError("Contacts has no main window")
        yield from d.focus(win)
        for _ in range(3):
            if d.desk.dialog_of(d.live(win)) is None:
                break
            yield from d.focus(win)  # brings the dialog to the front
            yield d.keys("escape")
        else:
            raise OracleError("a dialog of Contacts does not close")
        if win.data.get("draft") is not None:
            yield from d.focus(win)
            yield d.click(win, "contacts.cancel")
        return win

    def _show(self, d: Driver, win: Window, person: dict[str, Any]) -> Iterator[Action]:
        """Select ``person`` in the list, clearing a search that hides it."""
        if not self.matches(person, win.data.get("query", "")):
            yield from d.set_field(win, "contacts.search", "")
        yield from d.select_row(win, "contacts.list", self.key_of(person))

    def _find(self, pred: Callable[[dict[str, Any]], bool]) -> dict[str, Any]:
        found = [c for c in self.people if pred(c)]
        if not found:
            raise OracleError("no such contact")
        return found[0]

    def _add_field(self, d: Driver, win: Window, field: str) -> Iterator[Action]:
        label = ADD_LABELS[self.theme_name][field]
        if self.theme_name == "macos":
            yield from d.menu(win, "Card", "Add Field")
        else:
            yield d.click(win, "edit.add_field")
        yield from self._popup_pick(d, label)

    def _popup_pick(self, d: Driver, label: str) -> Iterator[Action]:
        popup = d.desk.popup
        if popup is None:
            raise OracleError("no menu open")
        for item, r in popup.item_rects():
            if item.label == label:
                yield d.click_at(*r.center)
                return
        raise OracleError(f"no item {label!r} in the open menu")

    def _fill(
        self, d: Driver, win: Window, changes: dict[str, Any], *, misplace: bool = True
    ) -> Iterator[Action]:
        """Type each change into its field of the Edit form (adding optional fields);
        a 'wrong_place' near miss types it into the neighbouring field."""
        for field, value in changes.items():
            if d.mistake == "wrong_place" and misplace:
                field = WRONG_FIELD.get(field, field)
                if isinstance(value, tuple):
                    value = ", ".join(value)
            if field in OPTIONAL and field not in win.data.get("shown", []):
                yield from self._add_field(d, win, field)
            if field == "address":
                street, city = value if isinstance(value, tuple) else (value, "")
                yield from d.set_field(win, "edit.street", street)
                yield from d.set_field(win, "edit.city", city)
            elif field == "birthday" and self.theme_name != "macos":
                iso = parse_date(value)
                day = datetime.date.fromisoformat(iso)
                yield from d.choose(win, "edit.bmonth", MONTHS[day.month - 1])
                yield from d.set_field(win, "edit.bday", str(day.day))
                yield from d.set_field(win, "edit.byear", str(day.year))
            else:
                yield from d.set_field(win, f"edit.{field}", str(value))

    def _commit(self, d: Driver, win: Window) -> Iterator[Action]:
        if d.mistake != "skip_commit":
            yield d.click(win, "contacts.done")

    def _create(self, d: Driver, values: dict[str, str]) -> Iterator[Action]:
        win = yield from self._main(d)
        yield d.click(win, "contacts.new")
        names = {k: values.pop(k) for k in ("first", "last")}
        yield from self._fill(d, win, names, misplace=False)
        yield from self._fill(d, win, values)
        yield from self._commit(d, win)

    def _edit(
        self, d: Driver, pred: Callable[[dict[str, Any]], bool], changes: dict[str, Any]
    ) -> Iterator[Action]:
        win = yield from self._main(d)
        yield from self._show(d, win, self._find(pred))
        yield d.click(win, "contacts.edit")
        yield from self._fill(d, win, changes)
        yield from self._commit(d, win)

    def _email_for_phone(self, d: Driver, p: dict[str, Any]) -> Iterator[Action]:
        win = yield from self._main(d)
        phone = p["person"]["phone"] if d.mistake != "wrong_place" else p["other"]["phone"]
        yield from d.set_field(win, "contacts.search", phone)
        match = self._find(lambda c: c.get("phone") == phone)
        yield from d.select_row(win, "contacts.list", self.key_of(match))
        yield d.click(win, "contacts.edit")
        yield from d.set_field(win, "edit.email", p["person"]["email"])
        yield from self._commit(d, win)

    def _delete(self, d: Driver, pred: Callable[[dict[str, Any]], bool]) -> Iterator[Action]:
        win = yield from self._main(d)
        yield from self._show(d, win, self._find(pred))
        theme = self.theme_name
        if theme == "macos":
            yield from d.menu(win, "Edit", "Delete Card")
        else:
            yield d.click(win, "contacts.card_more")
            yield from self._popup_pick(d, "Delete" if theme == "windows" else "Delete Contact")
        dlg = d.dialog(win)
        yield d.click(dlg, "confirm.cancel" if d.mistake == "skip_commit" else "confirm.delete")

    def _delete_by_company(self, d: Driver, p: dict[str, Any]) -> Iterator[Action]:
        company = p["person"]["company"] if d.mistake != "wrong_place" else p["other"]["company"]
        win = yield from self._main(d)
        yield from d.set_field(win, "contacts.search", company)  # find them by company
        target = self._find(lambda c: c.get("company") == company)
        yield from d.select_row(win, "contacts.list", self.key_of(target))
        yield from self._delete(d, lambda c: c is target)

    def _merge(self, d: Driver, pred: Callable[[dict[str, Any]], bool]) -> Iterator[Action]:
        win = yield from self._main(d)
        cards = [c for c in self.people if pred(c)]
        if len(cards) < 2:
            raise OracleError("no duplicates to merge")
        first, second = cards[0], cards[1]
        if d.mistake == "wrong_place":  # the duplicate merged into somebody else's card
            second = first_of((c for c in self.sorted_people() if not pred(c)), "other card")
        theme = self.theme_name
        if theme == "macos":
            yield from self._show(d, win, first)
            yield from d.show_row(win, "contacts.list", self.key_of(second))
            yield Action(kind="key_down", keys=["cmd"])
            yield d.click_row(win, "contacts.list", self.key_of(second))
            yield Action(kind="key_up", keys=["cmd"])
            if d.mistake != "skip_commit":
                yield from d.menu(win, "Card", "Merge Selected Cards")
        elif theme == "windows":
            yield from self._show(d, win, first)
            yield d.click(win, "contacts.link")
            dlg = d.dialog(win)
            yield from d.select_row(dlg, "link.list", self.key_of(second))
            yield d.click(dlg, "form.cancel" if d.mistake == "skip_commit" else "form.ok")
        else:
            if win.data.get("query") and not self.matches(first, win.data["query"]):
                yield from d.set_field(win, "contacts.search", "")
            yield d.click(win, "contacts.select")
            for card in (first, second):
                yield from d.select_row(win, "contacts.list", self.key_of(card))
            if d.mistake != "skip_commit":
                yield d.click(win, "contacts.link")

    def _sort(self, d: Driver, key: str) -> Iterator[Action]:
        win = yield from self._main(d)
        theme = self.theme_name
        setting = "name_order" if d.mistake in ("skip_commit", "wrong_place") else "sort_by"
        if theme == "linux":
            if setting == "sort_by":
                yield from d.menu(win, "Contacts", SORT_LABELS["linux"][key])
            else:  # the menu opened and closed again: nothing changed
                yield from d.menu(win, "Contacts", SORT_LABELS["linux"][self.settings["sort_by"]])
            return
        labels = SORT_LABELS[theme] if setting == "sort_by" else ORDER_LABELS[theme]
        if theme == "macos":
            yield from d.menu(win, "Contacts", "Settings…")
            target = first_of(
                (w for w in self.main_windows() if w.data.get("kind") == "settings"),
                "settings window",
            )
            if target.data.get("tab") != "General":
                tabs = d.widget(target, "settings.tabs")
                tab = first_of((r for label, r in tabs.tab_rects() if label == "General"), "tab")
                yield d.click_at(*d.visible_point(target, tab, "settings.tabs"))
        else:
            yield d.click(win, "contacts.more")
            yield from self._popup_pick(d, "Settings")
            target = win
        yield from d.choose(target, f"settings.{setting}", labels[key])
