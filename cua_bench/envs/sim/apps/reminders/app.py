"""Reminders / Microsoft To Do / Endeavour (row 7).

State (``tasks/templates/reminders.yaml``): ``lists`` (name) and ``items`` (title, list,
due_date, due_time, priority, flagged, completed, notes). The default list is Reminders
(macOS), Tasks (To Do) or Inbox (Endeavour); deleted items leave ``items``.

One main window: the lists in a sidebar (smart lists on top: Today / Scheduled / All /
Flagged / Completed, My Day / Important / Planned, Today / Next 7 Days / All), the items
of the chosen list with a circle to complete them and a flag / star, and the item's
details: an info dialog committed with Done (macOS), a detail pane on the right (To Do,
Endeavour) whose title commits on Enter and whose fields commit when the caret leaves
them, as in those apps. New items: the + button and Return (macOS; clicking away also
keeps it), "Add a task" / "New task…" and Return; pasting several lines adds one item per
line. Lists: Add List, New list, + New List; rename and delete from the list's context
menu (and Endeavour's list menu). Items move by drag onto a list, the info dialog's List
(macOS) or the context menu (To Do, Endeavour).

This module holds the state and what the UI does to it; ``views`` draws it, ``oracle``
solves the templates.
"""

from __future__ import annotations

import datetime as dt
import random
from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.apps.reminders import views
from cua_bench.envs.sim.apps.reminders.data import (
    DEFAULT_LIST,
    DISTRACTOR_ITEMS,
    DISTRACTOR_NOTES,
    EXTRA_LISTS,
    LIST_COLORS,
    PICK_DATE,
    SMART,
    new_item,
)
from cua_bench.envs.sim.apps.reminders.widgets import ItemRows
from cua_bench.envs.sim.dates import (
    TODAY,
    field_text,
    from_iso,
    iso,
    parse_date,
    parse_time,
    short_text,
    time_label,
)
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Menu, MenuItem, Widget
from cua_bench.envs.sim.window import Window


class RemindersApp(App):
    app_id = "reminders"
    icon_color = (255, 149, 0)
    icon_glyph = "✓"
    default_size = (960, 600)

    # ---------------------------------------------------------------- state

    def initial_state(self) -> dict[str, Any]:
        return {"lists": [{"name": DEFAULT_LIST[self.desktop.theme.name]}], "items": []}

    def seed(self, rng: random.Random) -> None:
        extra = rng.sample(EXTRA_LISTS, k=rng.randint(1, 3))
        self.lists.extend({"name": n} for n in extra)
        titles = rng.sample(DISTRACTOR_ITEMS, k=rng.randint(5, 8))
        homes = [self.default_list] * 2 + [
            rng.choice([self.default_list, *extra]) for _ in titles[2:]
        ]
        for title, home in zip(titles, homes, strict=True):
            due = TODAY + dt.timedelta(days=rng.randint(0, 120)) if rng.random() < 0.4 else None
            self.items.append(
                new_item(
                    title,
                    home,
                    due_date=iso(due) if due else None,
                    flagged=rng.random() < 0.2,
                    completed=rng.random() < 0.15,
                    notes=rng.choice(DISTRACTOR_NOTES),
                )
            )

    @property
    def lists(self) -> list[dict[str, Any]]:
        return self.state.setdefault("lists", [])

    @property
    def items(self) -> list[dict[str, Any]]:
        return self.state.setdefault("items", [])

    @property
    def default_list(self) -> str:
        return DEFAULT_LIST[self.theme_name]

    def list_names(self) -> list[str]:
        return [entry["name"] for entry in self.lists]

    def list_color(self, name: str) -> tuple[int, ...]:
        names = self.list_names()
        return (
            LIST_COLORS[names.index(name) % len(LIST_COLORS)] if name in names else LIST_COLORS[0]
        )

    def has(self, item: dict[str, Any]) -> bool:
        return any(it is item for it in self.items)

    # ---------------------------------------------------------------- what a view shows

    def smart_items(self, key: str) -> list[dict[str, Any]]:
        open_items = [it for it in self.items if not it.get("completed")]
        today = iso(TODAY)
        week = iso(TODAY + dt.timedelta(days=7))
        if key in ("smart:today", "smart:myday"):
            return [it for it in open_items if it.get("due_date") and it["due_date"] <= today]
        if key in ("smart:scheduled", "smart:planned"):
            return sorted(
                (it for it in open_items if it.get("due_date")), key=lambda it: it["due_date"]
            )
        if key == "smart:next7":
            return sorted(
                (it for it in open_items if it.get("due_date") and it["due_date"] <= week),
                key=lambda it: it["due_date"],
            )
        if key in ("smart:flagged", "smart:important"):
            return [it for it in open_items if it.get("flagged")]
        if key == "smart:completed":
            return [it for it in self.items if it.get("completed")]
        return open_items  # smart:all

    def rows_of(self, win: Window) -> list[tuple[str, Any]]:
        current = win.data["current"]
        if current.startswith("smart:"):
            return [("item", it) for it in self.smart_items(current)]
        mine = [it for it in self.items if it.get("list") == current]
        todo = [it for it in mine if not it.get("completed")]
        done = [it for it in mine if it.get("completed")]
        look = self.theme_name
        if look == "windows":
            todo = todo[::-1]  # To Do adds new tasks on top
        if look == "macos":  # completed reminders hide, except those ticked just now
            recent = win.data.get("recent", [])
            shown = [
                it
                for it in mine
                if not it.get("completed")
                or win.data.get("show_completed")
                or any(it is r for r in recent)
            ]
            return [("item", it) for it in shown]
        rows: list[tuple[str, Any]] = [("item", it) for it in todo]
        if done:
            rows.append(("header", f"{'Completed' if look == 'windows' else 'Done'}  {len(done)}"))
            rows += [("item", it) for it in done]
        return rows

    def count_of(self, key: str) -> int:
        if key.startswith("smart:"):
            return len(self.smart_items(key))
        return sum(1 for it in self.items if it.get("list") == key and not it.get("completed"))

    def detail_line(self, it: dict[str, Any], show_list: bool) -> str:
        parts = []
        due = from_iso(it.get("due_date"))
        if due is not None:
            when = (
                f"{due.month}/{due.day}/{due.year % 100:02d}"
                if self.theme_name == "macos"
                else short_text(due)
            )
            if it.get("due_time"):
                when += f", {time_label(it['due_time'])}"
            parts.append(when if self.theme_name != "windows" else f"Due {when}")
        if show_list:
            parts.append(str(it.get("list")))
        notes = str(it.get("notes") or "").strip().split("\n")[0]
        if notes:
            parts.append(notes)
        return "  ·  ".join(parts)

    def empty_text(self) -> str:
        return {"macos": "No Reminders", "windows": "No tasks yet", "linux": "No tasks"}[
            self.theme_name
        ]

    def title_of(self, key: str) -> str:
        return dict(SMART[self.theme_name]).get(key, key)

    # ---------------------------------------------------------------- windows

    def open_main(self, rng: random.Random | None = None) -> Window:
        data = {
            "current": self.default_list,
            "selected": None,
            "adding": False,
            "add_text": "",
            "draft": None,
            "recent": [],
            "show_completed": False,
        }
        return self.open_window(self.name, rng=rng, data=data)

    def sync(self) -> None:
        for win in self.main_windows():
            self._settle(win)

    def _settle(self, win: Window) -> None:
        """Keep the window's view valid and commit edits the caret has left."""
        data = win.data
        names = self.list_names()
        if not data["current"].startswith("smart:") and data["current"] not in names:
            data["current"] = (
                self.default_list
                if self.default_list in names
                else (names[0] if names else "smart:all")
            )
            win.invalidate()
        if data.get("selected") is not None and not self.has(data["selected"]):
            data["selected"] = None
            win.invalidate()
        focused = self.desktop.focused_window is win
        draft = data.get("draft")
        if draft is not None and (win.focus_id != draft["field"] or not focused):
            self.commit_draft(win)
        if (
            data.get("adding")
            and self.theme_name == "macos"
            and (win.focus_id != "rem.new_item" or not focused)
        ):
            self.finish_adding(win)

    def show(self, win: Window, key: str) -> None:
        self.commit_draft(win)
        win.data.update(current=key, selected=None, recent=[], adding=False)
        win.ui.pop("rem.items", None)
        self.touch()

    # ---------------------------------------------------------------- item actions

    def select_item(self, win: Window, item: dict[str, Any] | None) -> None:
        if item is not win.data.get("selected"):
            self.commit_draft(win)
        win.data["selected"] = item
        self.touch()

    def toggle_complete(self, win: Window, item: dict[str, Any]) -> None:
        item["completed"] = not item.get("completed")
        if item["completed"]:
            win.data.setdefault("recent", []).append(item)
        self.touch()

    def toggle_flag(self, item: dict[str, Any]) -> None:
        item["flagged"] = not item.get("flagged")
        self.touch()

    def delete_item(self, item: dict[str, Any]) -> None:
        self.state["items"] = [it for it in self.items if it is not item]
        self.touch()

    def delete_key(self, win: Window, item: dict[str, Any]) -> None:
        if self.theme_name == "windows":
            self.confirm_delete_item(win, item)
        else:
            self.delete_item(item)

    def confirm_delete_item(self, win: Window, item: dict[str, Any]) -> None:
        dialogs.confirm_dialog(
            win,
            f"“{item.get('title')}” will be permanently deleted.",
            [
                ("cancel", "Cancel", None, False),
                ("delete", "Delete task", lambda: self.delete_item(item), True),
            ],
        )

    def move_item(self, item: dict[str, Any], list_name: str) -> None:
        if self.has(item) and list_name in self.list_names():
            item["list"] = list_name
            self.touch()

    def set_due(self, item: dict[str, Any], day: dt.date | None) -> None:
        item["due_date"] = iso(day) if day else None
        if day is None:
            item["due_time"] = None
        self.touch()

    def add_items(self, win: Window, titles: list[str]) -> None:
        current = win.data["current"]
        home = current if not current.startswith("smart:") else self.default_list
        extra: dict[str, Any] = {}
        if current in ("smart:flagged", "smart:important"):
            extra["flagged"] = True
        if current in ("smart:today", "smart:myday"):
            extra["due_date"] = iso(TODAY)
        for title in titles:
            if title.strip():
                self.items.append(new_item(title.strip(), home, **extra))
        self.touch()

    def submit_add(self, win: Window) -> None:
        text = win.data.get("add_text", "")
        win.data["add_text"] = ""
        self.add_items(win, [text])
        if self.theme_name == "macos":
            win.data["adding"] = False

    def add_lines(self, win: Window, lines: list[str], rest: str) -> None:
        self.add_items(win, lines)
        win.data["add_text"] = rest

    def start_adding(self, win: Window) -> None:
        """macOS +: a new reminder row at the end of the list, ready for its title."""
        if win.data["current"] in ("smart:completed",):
            win.data["current"] = self.default_list
        win.data.update(adding=True, add_text="", selected=None)
        win.focus("rem.new_item")
        rows = self.rows_of(win)
        visible = max(1, (views.items_area(self, win).h - ItemRows.ROW) // ItemRows.ROW)
        win.ui.setdefault("rem.items", {})["scroll"] = max(0, len(rows) + 1 - visible)
        self.touch()

    def finish_adding(self, win: Window) -> None:
        win.data["adding"] = False
        if win.data.get("add_text", "").strip():
            self.submit_add(win)
        win.data["add_text"] = ""
        self.touch()

    # -- drafts of the detail pane: committed on Enter or when the caret leaves the field
    def draft_value(self, win: Window, field: str, item: dict[str, Any], key: str) -> str:
        draft = win.data.get("draft")
        if draft and draft["field"] == field and draft["item"] is item:
            return draft["value"]
        return str(item.get(key) or "")

    def edit_draft(
        self, win: Window, field: str, item: dict[str, Any], key: str, value: str
    ) -> None:
        draft = win.data.get("draft")
        if draft and (draft["field"] != field or draft["item"] is not item):
            self.commit_draft(win)
        win.data["draft"] = {"field": field, "item": item, "key": key, "value": value}

    def commit_draft(self, win: Window) -> None:
        draft = win.data.get("draft")
        win.data["draft"] = None
        if not draft or not self.has(draft["item"]):
            return
        value = draft["value"]
        if draft["key"] == "title":
            value = value.strip()
            if not value:
                self.touch()
                return  # an empty title is not kept
        draft["item"][draft["key"]] = value
        self.touch()

    # ---------------------------------------------------------------- lists

    def add_list(self, name: str) -> str | None:
        name = name.strip()
        if not name:
            return "Enter a name for the list."
        if name.casefold() in (n.casefold() for n in self.list_names()):
            return f"A list named “{name}” already exists."
        self.lists.append({"name": name})
        self.touch()
        return None

    def rename_list(self, old: str, new: str) -> str | None:
        new = new.strip()
        if not new:
            return "Enter a name for the list."
        if new.casefold() != old.casefold() and new.casefold() in (
            n.casefold() for n in self.list_names()
        ):
            return f"A list named “{new}” already exists."
        for entry in self.lists:
            if entry["name"] == old:
                entry["name"] = new
        for it in self.items:
            if it.get("list") == old:
                it["list"] = new
        for win in self.main_windows():
            if win.data["current"] == old:
                win.data["current"] = new
        self.touch()
        return None

    def delete_list(self, name: str) -> None:
        self.state["lists"] = [entry for entry in self.lists if entry["name"] != name]
        self.state["items"] = [it for it in self.items if it.get("list") != name]
        self.touch()

    def editable_list(self, name: str) -> bool:
        if name not in self.list_names():
            return False
        return name != self.default_list or (self.theme_name == "macos" and len(self.lists) > 1)

    def list_menu_button(self, win: Window, button: Rect) -> None:
        current = win.data["current"]
        if current.startswith("smart:"):
            return
        r = win.to_screen(button)
        self.desktop.open_popup(
            views.list_menu(self, win, current),
            Rect(r.right - 180, r.bottom, 180, 0),
            owner=win,
            popup_id="ctx:rem.list_menu",
        )

    def name_dialog(
        self, win: Window, title: str, name: str, ok_label: str, apply: Callable[[str], str | None]
    ) -> Window:
        """A list name: New List (macOS, Endeavour) and Rename (all three)."""
        dlg = dialogs.open_dialog(
            win,
            title,
            (440, 160),
            lambda dlg: views.name_form(dlg, ok_label, apply),
            {"name": name, "error": ""},
        )
        dlg.focus_id = "listname.name"
        dlg.ui["listname.name"] = {"caret": len(name), "anchor": 0}
        return dlg

    def new_list_dialog(self, win: Window) -> None:
        look = self.theme_name

        def apply(name: str) -> str | None:
            error = self.add_list(name)
            if error is None:
                self.show(win, name.strip())
            return error

        self.name_dialog(win, "New List", "", "OK" if look == "macos" else "Create List", apply)

    def submit_new_list(self, win: Window) -> None:
        """To Do's "New list" field: Return creates the list and opens it."""
        name = win.data.get("new_list", "").strip()
        if self.add_list(name) is None:
            win.data["new_list"] = ""
            self.show(win, name)

    def rename_dialog(self, win: Window, name: str) -> None:
        title = {"macos": "Rename List", "windows": "Rename list", "linux": "Rename List"}[
            self.theme_name
        ]
        ok = {"macos": "OK", "windows": "Save", "linux": "Rename"}[self.theme_name]
        self.name_dialog(win, title, name, ok, lambda new: self.rename_list(name, new))

    def confirm_delete_list(self, win: Window, name: str) -> None:
        text = {
            "macos": f"Are you sure you want to delete “{name}”? This will delete all reminders in this list.",
            "windows": f"“{name}” will be permanently deleted, with all its tasks.",
            "linux": f"Delete the list “{name}” and all its tasks?",
        }[self.theme_name]
        label = "Delete list" if self.theme_name == "windows" else "Delete"
        dialogs.confirm_dialog(
            win,
            text,
            [
                ("cancel", "Cancel", None, False),
                ("delete", label, lambda: self.delete_list(name), True),
            ],
        )

    def drop_on_list(self, payload: Any, key: str | None) -> bool:
        if payload[0] != "reminder" or key is None or key.startswith("smart:"):
            return False
        self.move_item(payload[1], key)
        return True

    # ---------------------------------------------------------------- view

    def item_menu(self, win: Window, item: dict[str, Any]) -> list[MenuItem]:
        return views.item_menu(self, win, item)

    def menus(self, win: Window) -> list[Menu]:
        return views.menu_bar(self, win)

    def build(self, win: Window) -> Widget:
        return views.window(self, win)

    def due_menu(self, win: Window, item: dict[str, Any], button: Rect) -> None:
        items = views.due_items(self, win, item)
        r = win.to_screen(button)
        self.desktop.open_popup(
            items, Rect(r.x, r.bottom, r.w, 0), owner=win, popup_id="ctx:pane.due"
        )

    # ---------------------------------------------------------------- dialogs

    def date_dialog(self, win: Window, item: dict[str, Any]) -> Window:
        """Pick a date (To Do) / the due date popover's calendar (Endeavour)."""
        look = self.theme_name
        current = from_iso(item.get("due_date")) or TODAY
        dlg = dialogs.open_dialog(
            win,
            PICK_DATE[look].rstrip("…"),
            (420, 160),
            lambda dlg: views.date_form(dlg, look, lambda day: self.set_due(item, day)),
            {"date": field_text(current, look), "error": ""},
        )
        dlg.focus_id = "due.date"
        return dlg

    def info_dialog(self, win: Window, item: dict[str, Any]) -> Window:
        """macOS Reminders' info panel: every field of a reminder, committed by Done."""
        due = from_iso(item.get("due_date"))
        values = {
            "title": str(item.get("title", "")),
            "notes": str(item.get("notes") or ""),
            "has_date": due is not None,
            "date": field_text(due or TODAY, "macos"),
            "has_time": bool(item.get("due_time")),
            "time": time_label(item.get("due_time")) or "9:00 AM",
            "flagged": bool(item.get("flagged")),
            "priority": item.get("priority") or "none",
            "list": item.get("list") or self.default_list,
            "error": "",
        }

        def view(dlg: Window) -> Widget:
            return views.info_form(dlg, lambda v: self._commit_info(item, v), self.list_names)

        dlg = dialogs.open_dialog(win, str(item.get("title", "")), (460, 500), view, values)
        dlg.focus_id = "info.title"
        return dlg

    def _commit_info(self, item: dict[str, Any], v: dict[str, Any]) -> str | None:
        day = parse_date(v["date"]) if v["has_date"] else None
        if v["has_date"] and day is None:
            return "Enter a date such as " + field_text(TODAY, "macos") + "."
        at = parse_time(v["time"]) if v["has_date"] and v["has_time"] else None
        if v["has_date"] and v["has_time"] and at is None:
            return "Enter a time such as 9:00 AM."
        if not self.has(item):
            return None
        item.update(
            title=v["title"].strip() or item.get("title", ""),
            notes=v["notes"],
            due_date=iso(day) if day else None,
            due_time=at,
            flagged=bool(v["flagged"]),
            priority=v["priority"],
            list=v["list"] if v["list"] in self.list_names() else item.get("list"),
        )
        self.touch()
        return None
