"""How a person solves each template of ``tasks/templates/contacts.yaml``: through the
card list and search field, each card's Edit mode (Add Field for the optional fields),
the delete confirmation, each look's merge (Command-click and Merge Selected Cards,
People's Link, GNOME Contacts' selection mode) and Sort By.

Near misses: 'skip_commit' leaves the edit uncommitted (no Done / Save), cancels the
deletion or the Link, or does not merge; 'wrong_place' types the value into the
neighbouring field, deletes or edits the other person, or merges into somebody else's
card. For Sort By both change the name order setting beside it instead.
"""

from __future__ import annotations

import datetime
from collections.abc import Callable, Iterator
from typing import Any

from cua_bench.envs.sim.apps.base import AppOracle
from cua_bench.envs.sim.apps.contacts.app import ContactsApp
from cua_bench.envs.sim.apps.contacts.data import (
    ADD_LABELS,
    MONTHS,
    OPTIONAL,
    ORDER_LABELS,
    SORT_LABELS,
    WRONG_FIELD,
)
from cua_bench.envs.sim.apps.contacts.fields import matches, parse_date
from cua_bench.envs.sim.oracle import OracleError, first_of
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action

Steps = Iterator[Action]
Pred = Callable[[dict[str, Any]], bool]


def named(first: str | None, last: str | None) -> Pred:
    return lambda c: c.get("first") == first and c.get("last") == last


def who(p: dict[str, Any]) -> Pred:
    """The card of the task's ``person``."""
    person = p.get("person") or {}
    return named(person.get("first"), person.get("last"))


class ContactsOracle(AppOracle[ContactsApp]):
    near_misses = ("skip_commit", "wrong_place")

    # -- templates

    def solve_add_contact_phone(self, p: dict[str, Any]) -> Steps:
        person = p["person"]
        yield from self._create(
            {"first": person["first"], "last": person["last"], "phone": person["phone"]}
        )

    def solve_add_contact_work(self, p: dict[str, Any]) -> Steps:
        person = p["person"]
        yield from self._create(
            {
                "first": person["first"],
                "last": person["last"],
                "company": person["company"],
                "email": person["email"],
            }
        )

    def solve_change_phone(self, p: dict[str, Any]) -> Steps:
        yield from self._edit(who(p), {"phone": p["phone"]})

    def solve_add_email(self, p: dict[str, Any]) -> Steps:
        yield from self._edit(who(p), {"email": p["person"]["email"]})

    def solve_add_birthday(self, p: dict[str, Any]) -> Steps:
        yield from self._edit(who(p), {"birthday": p["day"]["text"]})

    def solve_set_company_title(self, p: dict[str, Any]) -> Steps:
        person = p["person"]
        yield from self._edit(who(p), {"company": person["company"], "title": person["title"]})

    def solve_add_address(self, p: dict[str, Any]) -> Steps:
        yield from self._edit(who(p), {"address": (p["addr"]["street"], p["addr"]["city"])})

    def solve_fix_name_typo(self, p: dict[str, Any]) -> Steps:
        yield from self._edit(named(p["t"]["first"], p["t"]["wrong"]), {"last": p["t"]["right"]})

    def solve_add_note(self, p: dict[str, Any]) -> Steps:
        yield from self._edit(who(p), {"notes": p["note"]})

    def solve_add_website(self, p: dict[str, Any]) -> Steps:
        yield from self._edit(who(p), {"website": p["url"]})

    def solve_add_nickname(self, p: dict[str, Any]) -> Steps:
        yield from self._edit(
            named(p["n"]["first"], p["n"]["last"]), {"nickname": p["n"]["nickname"]}
        )

    def solve_change_email(self, p: dict[str, Any]) -> Steps:
        yield from self._edit(who(p), {"email": p["email"]})

    def solve_email_for_phone_number(self, p: dict[str, Any]) -> Steps:
        yield from self._email_for_phone(p)

    def solve_delete_contact(self, p: dict[str, Any]) -> Steps:
        yield from self._delete(
            named(p["keep"]["first"], p["keep"]["last"]) if self.wrong_place else who(p)
        )

    def solve_delete_by_company(self, p: dict[str, Any]) -> Steps:
        yield from self._delete_by_company(p)

    def solve_merge_duplicates(self, p: dict[str, Any]) -> Steps:
        yield from self._merge(who(p))

    def solve_sort_order(self, p: dict[str, Any]) -> Steps:
        yield from self._sort(p["s"]["key"])

    # -- pieces

    def _main(self) -> Iterator[Action]:
        """Focus the main window (launching the app), with no dialog or edit pending: one
        left by an earlier plan (cut short by actions in between, such as an epsilon
        policy's random ones) is cancelled, and the plan starts from the card list."""
        d = self.d
        yield from d.open_app(self.app.app_id)
        win = self.app.main_window()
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

    def _show(self, win: Window, person: dict[str, Any]) -> Iterator[Action]:
        """Select ``person`` in the list, clearing a search that hides it."""
        d = self.d
        if not matches(person, win.data.get("query", "")):
            yield from d.set_field(win, "contacts.search", "")
        yield from d.select_row(win, "contacts.list", self.app.key_of(person))

    def _find(self, pred: Callable[[dict[str, Any]], bool]) -> dict[str, Any]:
        found = [c for c in self.app.people if pred(c)]
        if not found:
            raise OracleError("no such contact")
        return found[0]

    def _add_field(self, win: Window, field: str) -> Iterator[Action]:
        d = self.d
        label = ADD_LABELS[self.app.theme_name][field]
        if self.app.theme_name == "macos":
            yield from d.menu(win, "Card", "Add Field")
        else:
            yield d.click(win, "edit.add_field")
        yield from self._popup_pick(label)

    def _popup_pick(self, label: str) -> Iterator[Action]:
        d = self.d
        popup = d.desk.popup
        if popup is None:
            raise OracleError("no menu open")
        for item, r in popup.item_rects():
            if item.label == label:
                yield d.click_at(*r.center)
                return
        raise OracleError(f"no item {label!r} in the open menu")

    def _fill(
        self, win: Window, changes: dict[str, Any], *, misplace: bool = True
    ) -> Iterator[Action]:
        """Type each change into its field of the Edit form (adding optional fields);
        a 'wrong_place' near miss types it into the neighbouring field."""
        d = self.d
        for field, value in changes.items():
            if self.wrong_place and misplace:
                field = WRONG_FIELD.get(field, field)
                if isinstance(value, tuple):
                    value = ", ".join(value)
            if field in OPTIONAL and field not in win.data.get("shown", []):
                yield from self._add_field(win, field)
            if field == "address":
                street, city = value if isinstance(value, tuple) else (value, "")
                yield from d.set_field(win, "edit.street", street)
                yield from d.set_field(win, "edit.city", city)
            elif field == "birthday" and self.app.theme_name != "macos":
                iso = parse_date(value)
                day = datetime.date.fromisoformat(iso)
                yield from d.choose(win, "edit.bmonth", MONTHS[day.month - 1])
                yield from d.set_field(win, "edit.bday", str(day.day))
                yield from d.set_field(win, "edit.byear", str(day.year))
            else:
                yield from d.set_field(win, f"edit.{field}", str(value))

    def _commit(self, win: Window) -> Iterator[Action]:
        if not self.skip_commit:
            yield self.d.click(win, "contacts.done")

    def _create(self, values: dict[str, str]) -> Iterator[Action]:
        win = yield from self._main()
        yield self.d.click(win, "contacts.new")
        names = {k: values.pop(k) for k in ("first", "last")}
        yield from self._fill(win, names, misplace=False)
        yield from self._fill(win, values)
        yield from self._commit(win)

    def _edit(
        self, pred: Callable[[dict[str, Any]], bool], changes: dict[str, Any]
    ) -> Iterator[Action]:
        win = yield from self._main()
        yield from self._show(win, self._find(pred))
        yield self.d.click(win, "contacts.edit")
        yield from self._fill(win, changes)
        yield from self._commit(win)

    def _email_for_phone(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        phone = p["person"]["phone"] if not self.wrong_place else p["other"]["phone"]
        yield from d.set_field(win, "contacts.search", phone)
        match = self._find(lambda c: c.get("phone") == phone)
        yield from d.select_row(win, "contacts.list", self.app.key_of(match))
        yield d.click(win, "contacts.edit")
        yield from d.set_field(win, "edit.email", p["person"]["email"])
        yield from self._commit(win)

    def _delete(self, pred: Callable[[dict[str, Any]], bool]) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        yield from self._show(win, self._find(pred))
        theme = self.app.theme_name
        if theme == "macos":
            yield from d.menu(win, "Edit", "Delete Card")
        else:
            yield d.click(win, "contacts.card_more")
            yield from self._popup_pick("Delete" if theme == "windows" else "Delete Contact")
        dlg = d.dialog(win)
        yield d.click(dlg, "confirm.cancel" if self.skip_commit else "confirm.delete")

    def _delete_by_company(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        company = p["person"]["company"] if not self.wrong_place else p["other"]["company"]
        win = yield from self._main()
        yield from d.set_field(win, "contacts.search", company)  # find them by company
        target = self._find(lambda c: c.get("company") == company)
        yield from d.select_row(win, "contacts.list", self.app.key_of(target))
        yield from self._delete(lambda c: c is target)

    def _merge(self, pred: Callable[[dict[str, Any]], bool]) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        cards = [c for c in self.app.people if pred(c)]
        if len(cards) < 2:
            raise OracleError("no duplicates to merge")
        first, second = cards[0], cards[1]
        if self.wrong_place:  # the duplicate merged into somebody else's card
            second = first_of((c for c in self.app.sorted_people() if not pred(c)), "other card")
        theme = self.app.theme_name
        if theme == "macos":
            yield from self._show(win, first)
            yield from d.show_row(win, "contacts.list", self.app.key_of(second))
            yield Action(kind="key_down", keys=["cmd"])
            yield d.click_row(win, "contacts.list", self.app.key_of(second))
            yield Action(kind="key_up", keys=["cmd"])
            if not self.skip_commit:
                yield from d.menu(win, "Card", "Merge Selected Cards")
        elif theme == "windows":
            yield from self._show(win, first)
            yield d.click(win, "contacts.link")
            dlg = d.dialog(win)
            yield from d.select_row(dlg, "link.list", self.app.key_of(second))
            yield d.click(dlg, "form.cancel" if self.skip_commit else "form.ok")
        else:
            if win.data.get("query") and not matches(first, win.data["query"]):
                yield from d.set_field(win, "contacts.search", "")
            yield d.click(win, "contacts.select")
            for card in (first, second):
                yield from d.select_row(win, "contacts.list", self.app.key_of(card))
            if not self.skip_commit:
                yield d.click(win, "contacts.link")

    def _sort(self, key: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        theme = self.app.theme_name
        setting = "name_order" if self.skip_commit or self.wrong_place else "sort_by"
        if theme == "linux":
            if setting == "sort_by":
                yield from d.menu(win, "Contacts", SORT_LABELS["linux"][key])
            else:  # the menu opened and closed again: nothing changed
                yield from d.menu(
                    win, "Contacts", SORT_LABELS["linux"][self.app.settings["sort_by"]]
                )
            return
        labels = SORT_LABELS[theme] if setting == "sort_by" else ORDER_LABELS[theme]
        if theme == "macos":
            yield from d.menu(win, "Contacts", "Settings…")
            target = first_of(
                (w for w in self.app.main_windows() if w.data.get("kind") == "settings"),
                "settings window",
            )
            if target.data.get("tab") != "General":
                tabs = d.widget(target, "settings.tabs")
                tab = first_of((r for label, r in tabs.tab_rects() if label == "General"), "tab")
                yield d.click_at(*d.visible_point(target, tab, "settings.tabs"))
        else:
            yield d.click(win, "contacts.more")
            yield from self._popup_pick("Settings")
            target = win
        yield from d.choose(target, f"settings.{setting}", labels[key])
