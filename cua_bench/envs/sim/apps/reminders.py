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
"""

from __future__ import annotations

import datetime as dt
import random
from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.widgets.context import ContextListView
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
from cua_bench.envs.sim.apps._reminders_data import (
    DEFAULT_LIST,
    DISTRACTOR_ITEMS,
    DISTRACTOR_NOTES,
    DONE_WORDS,
    EXTRA_LISTS,
    FLAG_WORDS,
    LIST_COLORS,
    NO_DATE,
    PICK_DATE,
    PRIORITIES,
    SMART,
    SMART_ICONS,
    new_item,
)
from cua_bench.envs.sim.apps._reminders_oracle import RemindersOracle
from cua_bench.envs.sim.apps._reminders_widgets import (
    EntryField,
    ItemRows,
    ListOverlay,
    PaneBackground,
    SmartTile,
)
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import (
    Button,
    Checkbox,
    Dropdown,
    Label,
    ListView,
    Menu,
    MenuItem,
    Panel,
    Row,
    TextField,
    Widget,
)
from cua_bench.envs.sim.window import Window


class RemindersApp(RemindersOracle, App):
    app_id = "reminders"
    icon_color = (255, 149, 0)
    icon_glyph = "✓"
    default_size = (960, 600)
    near_misses = ("skip_commit", "wrong_place")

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
        visible = max(1, (self._items_rect(win).h - ItemRows.ROW) // ItemRows.ROW)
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

    def list_menu(self, win: Window, name: str) -> list[MenuItem]:
        look = self.theme_name
        rename, delete = {
            "macos": ("Rename", "Delete"),
            "windows": ("Rename list", "Delete list"),
            "linux": ("Rename", "Delete"),
        }[look]
        ok = self.editable_list(name)
        return [
            MenuItem(rename, action=lambda: self.rename_dialog(win, name), enabled=ok),
            MenuItem(
                delete,
                action=lambda: self.confirm_delete_list(win, name),
                enabled=ok,
                separator_before=True,
            ),
        ]

    def sidebar_menu(self, win: Window, name: str) -> list[MenuItem]:
        self.show(win, name)
        return self.list_menu(win, name)

    def list_menu_button(self, win: Window, button: Rect) -> None:
        current = win.data["current"]
        if current.startswith("smart:"):
            return
        r = win.to_screen(button)
        self.desktop.open_popup(
            self.list_menu(win, current),
            Rect(r.right - 180, r.bottom, 180, 0),
            owner=win,
            popup_id="ctx:rem.list_menu",
        )

    def name_dialog(
        self, win: Window, title: str, name: str, ok_label: str, apply: Callable[[str], str | None]
    ) -> Window:
        """A list name: New List (macOS, Endeavour) and Rename (all three)."""

        def view(dlg: Window) -> Widget:
            c = dlg.content()
            v = dlg.data

            def ok() -> None:
                error = apply(v["name"])
                if error:
                    v["error"] = error
                    dlg.invalidate()
                else:
                    dialogs.close_dialog(dlg)

            dlg.data["cancel"] = lambda: dialogs.close_dialog(dlg)
            return Panel(
                "listname",
                c,
                [
                    Label("listname.label", Rect(20, c.y + 16, 80, 28), "Name:"),
                    TextField(
                        "listname.name",
                        Rect(100, c.y + 16, c.w - 120, 28),
                        v["name"],
                        lambda s: v.__setitem__("name", s),
                        on_submit=ok,
                    ),
                    Label(
                        "listname.error",
                        Rect(20, c.y + 52, c.w - 40, 22),
                        v.get("error", ""),
                        color=(200, 40, 30),
                    ),
                    Button(
                        "listname.cancel",
                        Rect(c.w - 220, c.bottom - 44, 96, 30),
                        "Cancel",
                        lambda: dialogs.close_dialog(dlg),
                    ),
                    Button(
                        "listname.ok",
                        Rect(c.w - 116, c.bottom - 44, 96, 30),
                        ok_label,
                        ok,
                        primary=True,
                    ),
                ],
            )

        dlg = dialogs.open_dialog(win, title, (440, 160), view, {"name": name, "error": ""})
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

    # ---------------------------------------------------------------- menus

    def item_menu(self, win: Window, item: dict[str, Any]) -> list[MenuItem]:
        self.select_item(win, item)
        look = self.theme_name
        flag = FLAG_WORDS[look][1 if item.get("flagged") else 0]
        done = DONE_WORDS[look][1 if item.get("completed") else 0]
        items = []
        if look == "macos":
            items.append(MenuItem("Show Info", action=lambda: self.info_dialog(win, item)))
        items += [
            MenuItem(flag, action=lambda: self.toggle_flag(item)),
            MenuItem(done, action=lambda: self.toggle_complete(win, item)),
        ]
        if look == "windows":
            items += [
                MenuItem(
                    "Due today", action=lambda: self.set_due(item, TODAY), separator_before=True
                ),
                MenuItem(
                    "Due tomorrow", action=lambda: self.set_due(item, TODAY + dt.timedelta(days=1))
                ),
            ]
            if item.get("due_date"):
                items.append(MenuItem("Remove due date", action=lambda: self.set_due(item, None)))
        if look != "macos":
            word = "Move task to" if look == "windows" else "Move to"
            others = [n for n in self.list_names() if n != item.get("list")]
            for i, name in enumerate(others):
                items.append(
                    MenuItem(
                        f"{word} {name}",
                        action=lambda n=name: self.move_item(item, n),
                        separator_before=i == 0,
                        id=f"move:{name}",
                    )
                )
        delete = {"macos": "Delete", "windows": "Delete task", "linux": "Delete"}[look]
        action = (
            (lambda: self.confirm_delete_item(win, item))
            if look == "windows"
            else (lambda: self.delete_item(item))
        )
        items.append(MenuItem(delete, action=action, separator_before=True))
        return items

    def menus(self, win: Window) -> list[Menu]:
        if win.is_dialog:
            return []
        look = self.theme_name
        sel = win.data.get("selected")
        if look == "macos":
            return [
                Menu(
                    "File",
                    [
                        MenuItem(
                            "New Reminder",
                            action=lambda: self.start_adding(win),
                            shortcut=("mod", "n"),
                        ),
                        MenuItem(
                            "New List",
                            action=lambda: self.new_list_dialog(win),
                            shortcut=("mod", "shift", "n"),
                        ),
                    ],
                ),
                Menu(
                    "Edit",
                    [
                        MenuItem(
                            "Delete",
                            action=lambda: sel and self.delete_item(sel),
                            enabled=sel is not None,
                        ),
                        MenuItem(
                            "Show Info",
                            action=lambda: sel and self.info_dialog(win, sel),
                            shortcut=("mod", "i"),
                            enabled=sel is not None,
                        ),
                    ],
                ),
                Menu(
                    "View",
                    [
                        MenuItem(
                            "Show Completed",
                            action=lambda: (
                                win.data.__setitem__(
                                    "show_completed", not win.data.get("show_completed")
                                ),
                                self.touch(),
                            ),
                            checked=bool(win.data.get("show_completed")),
                        )
                    ],
                ),
            ]
        if look == "linux":
            return [
                Menu("Endeavour", [MenuItem("New List…", action=lambda: self.new_list_dialog(win))])
            ]
        return []  # Microsoft To Do has no menu bar

    # ---------------------------------------------------------------- view

    def _items_rect(self, win: Window) -> Rect:
        c = win.content()
        side = 230
        pane = 300 if self._pane_item(win) is not None else 0
        top = c.y + (64 if self.theme_name == "macos" else 108)
        return Rect(c.x + side, top, c.w - side - pane, c.bottom - top)

    def _pane_item(self, win: Window) -> dict[str, Any] | None:
        sel = win.data.get("selected")
        return sel if self.theme_name != "macos" and sel is not None and self.has(sel) else None

    def build(self, win: Window) -> Widget:
        c = win.content()
        side = 230
        children: list[Widget] = [self._sidebar(win, Rect(c.x, c.y, side, c.h))]
        items_rect = self._items_rect(win)
        children += self._list_area(win, Rect(c.x + side, c.y, items_rect.w, c.h), items_rect)
        item = self._pane_item(win)
        if item is not None:
            children.append(
                self._pane(win, item, Rect(items_rect.right, c.y, c.right - items_rect.right, c.h))
            )
        return Panel("rem", c, children)

    def _sidebar(self, win: Window, r: Rect) -> Widget:
        t = win.theme
        look = self.theme_name
        current = win.data["current"]
        widgets: list[Widget] = []
        y = r.y + 12
        if look == "macos":
            tiles = SMART["macos"]
            colors = [(0, 122, 255), (255, 59, 48), (90, 90, 96), (255, 149, 0), (120, 120, 128)]
            tw = (r.w - 30) // 2
            for i, ((key, label), color) in enumerate(zip(tiles, colors, strict=True)):
                row, col = divmod(i, 2)
                rect = Rect(r.x + 10 + col * (tw + 10), y + row * 58, tw, 50)
                widgets.append(
                    SmartTile(
                        f"rem.tile.{key[6:]}",
                        rect,
                        label,
                        self.count_of(key),
                        lambda k=key: self.show(win, k),
                        selected=current == key,
                        color=color,
                    )
                )
            y += 3 * 58 + 6
        else:
            smart = SMART[look]
            lv = ListView(
                "rem.smart",
                Rect(r.x + 6, y, r.w - 12, 30 * len(smart)),
                [Row(k, [label], icon=SMART_ICONS.get(k)) for k, label in smart],
                selected=current if current.startswith("smart:") else None,
                on_select=lambda k: self.show(win, k),
                row_height=30,
            )
            widgets += [lv, ListOverlay(lv, {}, {k: self.count_of(k) for k, _ in smart})]
            y = lv.rect.bottom + 10
        heading = {"macos": "My Lists", "windows": "", "linux": "On This Computer"}[look]
        if heading:
            widgets.append(
                Label(
                    "rem.lists_heading",
                    Rect(r.x + 14, y, r.w - 28, 22),
                    heading,
                    color=t.color("muted"),
                    size=12,
                    bold=True,
                )
            )
            y += 26
        names = self.list_names()
        bottom_space = 50
        lv = ContextListView(
            "rem.lists",
            Rect(r.x + 6, y, r.w - 12, max(30, min(30 * len(names), r.bottom - y - bottom_space))),
            [Row(n, [f"      {n}"]) for n in names],
            selected=current if current in names else None,
            on_select=lambda n: self.show(win, n),
            context=lambda n: self.sidebar_menu(win, n),
            row_height=30,
            on_drop=self.drop_on_list,
        )
        widgets += [
            lv,
            ListOverlay(
                lv, {n: self.list_color(n) for n in names}, {n: self.count_of(n) for n in names}
            ),
        ]
        bottom = Rect(r.x + 10, r.bottom - 42, r.w - 20, 30)
        if look == "windows":
            widgets.append(
                TextField(
                    "rem.new_list",
                    bottom,
                    win.data.get("new_list", ""),
                    lambda s: win.data.__setitem__("new_list", s),
                    on_submit=lambda: self.submit_new_list(win),
                    placeholder="+ New list",
                )
            )
        else:
            widgets.append(
                Button(
                    "rem.add_list",
                    bottom,
                    "⊕ Add List" if look == "macos" else "+ New List",
                    lambda: self.new_list_dialog(win),
                )
            )
        return Panel("rem.sidebar", r, widgets, color=t.color("sidebar"))

    def _list_area(self, win: Window, area: Rect, items_rect: Rect) -> list[Widget]:
        look = self.theme_name
        current = win.data["current"]
        title = self.title_of(current)
        color = (
            self.list_color(current)
            if not current.startswith("smart:")
            else win.theme.color("accent")
        )
        widgets: list[Widget] = [
            Label(
                "rem.heading",
                Rect(area.x + 20, area.y + 12, area.w - 120, 36),
                title,
                color=color,
                size=22,
                bold=True,
            )
        ]
        if look == "macos":
            widgets.append(
                Label(
                    "rem.heading_count",
                    Rect(area.right - 110, area.y + 12, 40, 36),
                    str(self.count_of(current)),
                    color=color,
                    size=22,
                    bold=True,
                    align="right",
                )
            )
            widgets.append(
                Button(
                    "rem.add",
                    Rect(area.right - 52, area.y + 14, 36, 30),
                    "+",
                    lambda: self.start_adding(win),
                )
            )
        elif not current.startswith("smart:"):
            button = Rect(area.right - 52, area.y + 14, 36, 30)
            widgets.append(
                Button(
                    "rem.list_menu",
                    button,
                    "⋮" if look == "linux" else "…",
                    lambda: self.list_menu_button(win, button),
                )
            )
        if look != "macos":
            widgets.append(
                EntryField(
                    "rem.new_item",
                    Rect(area.x + 16, area.y + 60, area.w - 32, 34),
                    win.data.get("add_text", ""),
                    lambda s: win.data.__setitem__("add_text", s),
                    on_submit=lambda: self.submit_add(win),
                    on_lines=lambda lines, rest: self.add_lines(win, lines, rest),
                    placeholder="Add a task" if look == "windows" else "New task…",
                )
            )
        rows = self.rows_of(win)
        lv = ItemRows(
            "rem.items",
            items_rect,
            self,
            rows,
            selected=win.data.get("selected"),
            show_list=current.startswith("smart:"),
        )
        widgets.append(lv)
        if look == "macos" and win.data.get("adding"):
            pos = len(rows) - lv.scroll(win)
            y = items_rect.y + pos * ItemRows.ROW + 6
            if items_rect.y <= y <= items_rect.bottom - 34:
                circle = Rect(items_rect.x + 8, y, 24, 30)  # the new reminder's empty circle
                widgets.append(
                    Label("rem.new_item_circle", circle, "○", color=(150, 150, 156), size=20)
                )
                widgets.append(
                    EntryField(
                        "rem.new_item",
                        Rect(items_rect.x + 34, y, items_rect.w - 60, 30),
                        win.data.get("add_text", ""),
                        lambda s: win.data.__setitem__("add_text", s),
                        on_submit=lambda: self.submit_add(win),
                        on_lines=lambda lines, rest: self.add_lines(win, lines, rest),
                        placeholder="New Reminder",
                    )
                )
        return widgets

    def _pane(self, win: Window, item: dict[str, Any], r: Rect) -> Widget:
        """To Do's detail pane / Endeavour's task details."""
        t = win.theme
        look = self.theme_name
        x, w = r.x + 14, r.w - 28
        flag_set, _ = FLAG_WORDS[look]
        due = from_iso(item.get("due_date"))
        if look == "windows":
            due_text = f"Due {short_text(due)}" if due else "Add due date"
            star_text = "★ Important" if item.get("flagged") else "☆ " + flag_set
        else:
            due_text = f"Due Date: {short_text(due)}" if due else "Due Date: None"
            star_text = "★ Starred" if item.get("flagged") else "☆ Star"
        due_button = Rect(x, r.y + 108, w, 32)
        widgets: list[Widget] = [
            TextField(
                "pane.title",
                Rect(x, r.y + 16, w, 32),
                self.draft_value(win, "pane.title", item, "title"),
                lambda s: self.edit_draft(win, "pane.title", item, "title", s),
                on_submit=lambda: self.commit_draft(win),
            ),
            Button(
                "pane.star", Rect(x, r.y + 62, w, 32), star_text, lambda: self.toggle_flag(item)
            ),
            Button("pane.due", due_button, due_text, lambda: self.due_menu(win, item, due_button)),
            Label("pane.list_label", Rect(x, r.y + 152, 50, 28), "List", color=t.color("muted")),
            Dropdown(
                "pane.list",
                Rect(x + 56, r.y + 152, w - 56, 28),
                self.list_names(),
                item.get("list"),
                lambda name: self.move_item(item, name),
            ),
            Label(
                "pane.notes_label",
                Rect(x, r.y + 192, w, 22),
                "Note" if look == "windows" else "Notes",
                color=t.color("muted"),
            ),
            TextField(
                "pane.notes",
                Rect(x, r.y + 216, w, 140),
                self.draft_value(win, "pane.notes", item, "notes"),
                lambda s: self.edit_draft(win, "pane.notes", item, "notes", s),
                multiline=True,
                wrap=True,
                placeholder="Add note" if look == "windows" else "",
            ),
            Label(
                "pane.footer",
                Rect(x, r.y + 368, w, 22),
                "Created today" if look == "windows" else "",
                color=t.color("muted"),
                size=12,
            ),
            Button(
                "pane.close",
                Rect(x, r.bottom - 44, 80, 30),
                "Close",
                lambda: self.select_item(win, None),
            ),
        ]
        delete = (
            (lambda: self.confirm_delete_item(win, item))
            if look == "windows"
            else (lambda: self.delete_item(item))
        )
        widgets.append(
            Button(
                "pane.delete",
                Rect(r.right - 14 - 110, r.bottom - 44, 110, 30),
                "Delete task" if look == "windows" else "Delete",
                delete,
            )
        )
        return PaneBackground("pane", r, widgets, color=t.color("sidebar"))

    def due_menu(self, win: Window, item: dict[str, Any], button: Rect) -> None:
        look = self.theme_name
        tomorrow = TODAY + dt.timedelta(days=1)
        items = [
            MenuItem("Today", action=lambda: self.set_due(item, TODAY)),
            MenuItem("Tomorrow", action=lambda: self.set_due(item, tomorrow)),
        ]
        if look == "windows":
            items.append(
                MenuItem(
                    "Next week", action=lambda: self.set_due(item, TODAY + dt.timedelta(days=7))
                )
            )
        items.append(
            MenuItem(
                PICK_DATE[look], action=lambda: self.date_dialog(win, item), separator_before=True
            )
        )
        if item.get("due_date"):
            items.append(
                MenuItem(
                    NO_DATE[look], action=lambda: self.set_due(item, None), separator_before=True
                )
            )
        r = win.to_screen(button)
        self.desktop.open_popup(
            items, Rect(r.x, r.bottom, r.w, 0), owner=win, popup_id="ctx:pane.due"
        )

    # ---------------------------------------------------------------- dialogs

    def date_dialog(self, win: Window, item: dict[str, Any]) -> Window:
        """Pick a date (To Do) / the due date popover's calendar (Endeavour)."""
        look = self.theme_name

        def view(dlg: Window) -> Widget:
            c = dlg.content()
            v = dlg.data

            def ok() -> None:
                day = parse_date(v["date"])
                if day is None:
                    v["error"] = "Enter a date such as " + field_text(TODAY, look) + "."
                    dlg.invalidate()
                    return
                dialogs.close_dialog(dlg)
                self.set_due(item, day)

            dlg.data["cancel"] = lambda: dialogs.close_dialog(dlg)
            return Panel(
                "due",
                c,
                [
                    Label("due.label", Rect(20, c.y + 16, 90, 28), "Due date:"),
                    TextField(
                        "due.date",
                        Rect(110, c.y + 16, c.w - 130, 28),
                        v["date"],
                        lambda s: v.__setitem__("date", s),
                        on_submit=ok,
                    ),
                    Label(
                        "due.error",
                        Rect(20, c.y + 52, c.w - 40, 22),
                        v.get("error", ""),
                        color=(200, 40, 30),
                    ),
                    Button(
                        "due.cancel",
                        Rect(c.w - 220, c.bottom - 44, 96, 30),
                        "Cancel",
                        lambda: dialogs.close_dialog(dlg),
                    ),
                    Button(
                        "due.ok",
                        Rect(c.w - 116, c.bottom - 44, 96, 30),
                        "Save" if look == "windows" else "Set",
                        ok,
                        primary=True,
                    ),
                ],
            )

        current = from_iso(item.get("due_date")) or TODAY
        dlg = dialogs.open_dialog(
            win,
            PICK_DATE[look].rstrip("…"),
            (420, 160),
            view,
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
            c = dlg.content()
            v = dlg.data

            def done() -> None:
                error = self._commit_info(item, v)
                if error:
                    v["error"] = error
                    dlg.invalidate()
                else:
                    dialogs.close_dialog(dlg)

            def tick(key: str) -> Callable[[bool], None]:
                return lambda on: (v.__setitem__(key, on), dlg.invalidate())

            dlg.data["cancel"] = lambda: dialogs.close_dialog(dlg)
            fx, fw = 120, c.w - 140
            widgets: list[Widget] = [
                Label("info.title_label", Rect(20, c.y + 14, 90, 28), "Title"),
                TextField(
                    "info.title",
                    Rect(fx, c.y + 14, fw, 28),
                    v["title"],
                    lambda s: v.__setitem__("title", s),
                    on_submit=done,
                ),
                Label("info.notes_label", Rect(20, c.y + 52, 90, 28), "Notes"),
                TextField(
                    "info.notes",
                    Rect(fx, c.y + 52, fw, 64),
                    v["notes"],
                    lambda s: v.__setitem__("notes", s),
                    multiline=True,
                    wrap=True,
                    placeholder="Add Note",
                ),
                Checkbox(
                    "info.has_date",
                    Rect(fx, c.y + 128, 200, 28),
                    "Remind me on a day",
                    v["has_date"],
                    tick("has_date"),
                ),
                TextField(
                    "info.date",
                    Rect(fx + 24, c.y + 160, 160, 28),
                    v["date"],
                    lambda s: v.__setitem__("date", s),
                    on_submit=done,
                    visible=v["has_date"],
                ),
                Checkbox(
                    "info.has_time",
                    Rect(fx, c.y + 196, 200, 28),
                    "At a time",
                    v["has_time"],
                    tick("has_time"),
                    visible=v["has_date"],
                ),
                TextField(
                    "info.time",
                    Rect(fx + 24, c.y + 228, 160, 28),
                    v["time"],
                    lambda s: v.__setitem__("time", s),
                    on_submit=done,
                    visible=v["has_date"] and v["has_time"],
                ),
                Checkbox(
                    "info.flagged",
                    Rect(fx, c.y + 268, 200, 28),
                    "Flagged",
                    v["flagged"],
                    tick("flagged"),
                ),
                Label("info.priority_label", Rect(20, c.y + 306, 90, 28), "Priority"),
                Dropdown(
                    "info.priority",
                    Rect(fx, c.y + 306, 160, 28),
                    [p.title() for p in PRIORITIES],
                    v["priority"].title(),
                    lambda s: v.__setitem__("priority", s.lower()),
                ),
                Label("info.list_label", Rect(20, c.y + 344, 90, 28), "List"),
                Dropdown(
                    "info.list",
                    Rect(fx, c.y + 344, 200, 28),
                    self.list_names(),
                    v["list"],
                    lambda s: v.__setitem__("list", s),
                ),
                Label(
                    "info.error",
                    Rect(20, c.bottom - 76, c.w - 40, 22),
                    v.get("error", ""),
                    color=(200, 40, 30),
                ),
                Button(
                    "info.cancel",
                    Rect(c.w - 220, c.bottom - 44, 96, 30),
                    "Cancel",
                    lambda: dialogs.close_dialog(dlg),
                ),
                Button(
                    "info.done", Rect(c.w - 116, c.bottom - 44, 96, 30), "Done", done, primary=True
                ),
            ]
            return Panel("info", c, widgets)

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
