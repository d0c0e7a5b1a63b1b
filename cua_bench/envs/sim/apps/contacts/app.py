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

The app keeps the cards, the main window's ``data`` and what the UI does to them;
``views`` draws the window, ``fields`` reads and writes field values.
"""

from __future__ import annotations

import datetime
import random
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.apps.contacts.data import DISTRACTORS, FIELDS, MONTHS, OPTIONAL
from cua_bench.envs.sim.apps.contacts.fields import (
    join_address,
    month_number,
    parse_date,
    show_date,
    split_address,
    val,
)
from cua_bench.envs.sim.apps.contacts.views import card as card_views
from cua_bench.envs.sim.apps.contacts.views import menus as menu_views
from cua_bench.envs.sim.apps.contacts.views import window as window_views
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Menu, MenuItem, Widget
from cua_bench.envs.sim.window import Window


class ContactsApp(App):
    app_id = "contacts"
    icon_color = (196, 140, 84)
    icon_glyph = "@"
    default_size = (900, 600)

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
            return card_views.link_form(self, dlg, c, person)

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

    def add_field_submenu(self, win: Window) -> None:
        """Card > Add Field: the submenu opens beside the item that was chosen."""
        x, y = win.desktop.pointer
        win.desktop.open_popup(
            menu_views.add_field_items(self, win),
            Rect(int(x) + 90, int(y) - 14, 0, 0),
            owner=win,
            popup_id="menu:Add Field",
        )

    # -- GNOME Contacts' selection mode, People's panes

    def toggle_select_mode(self, win: Window) -> None:
        if win.data.get("draft") is not None:
            return
        win.data["select_mode"] = not win.data.get("select_mode")
        win.data["checked"] = []
        self.touch()

    def toggle_checked(self, win: Window, person: dict[str, Any]) -> None:
        checked = win.data["checked"]
        if any(p is person for p in checked):
            checked[:] = [p for p in checked if p is not person]
        else:
            checked.append(person)
        self.touch()

    def show_pane(self, win: Window, pane: str) -> None:
        if win.data.get("draft") is None:
            win.data["pane"] = pane
            self.touch()

    # ---------------------------------------------------------------- menus and view

    def menus(self, win: Window) -> list[Menu]:
        return menu_views.menus(self, win)

    def build(self, win: Window) -> Widget:
        return window_views.build(self, win)
