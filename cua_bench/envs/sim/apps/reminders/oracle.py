"""The Reminders oracle: every template of ``tasks/templates/reminders.yaml`` solved through
the GUI (sidebar, item rows, info dialog or detail pane, context menus, drag), with its
near misses: 'skip_commit' leaves out Return / Done / Save / the confirmation; 'wrong_place'
puts the right value in the wrong place (another list, field, item or control)."""

from __future__ import annotations

import datetime as dt
from collections.abc import Iterator
from typing import Any, ClassVar

from cua_bench.envs.sim.apps.base import AppOracle
from cua_bench.envs.sim.apps.reminders import views
from cua_bench.envs.sim.apps.reminders.app import RemindersApp
from cua_bench.envs.sim.apps.reminders.data import FLAG_WORDS, NO_DATE, PICK_DATE
from cua_bench.envs.sim.apps.reminders.widgets import ItemRows
from cua_bench.envs.sim.dates import field_text
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.oracle import OracleError
from cua_bench.envs.sim.widgets import ListView
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action

Steps = Iterator[Action]


class RemindersOracle(AppOracle[RemindersApp]):
    """RemindersApp's oracle: every template solved through the GUI, with its near misses."""

    near_misses: ClassVar[tuple[str, ...]] = ("skip_commit", "wrong_place")

    # ---------------------------------------------------------------- templates

    def solve_add_reminder(self, p: dict[str, Any]) -> Steps:
        # wrong place: a list named like the reminder, and the other way round
        if self.wrong_place:
            yield from self._o_new_list(p["title"], False)
        else:
            yield from self._o_add([p["title"]], None)

    def solve_add_to_list(self, p: dict[str, Any]) -> Steps:
        home = self.app.default_list
        yield from self._o_add(
            [p["entry"]["title"]], home if self.wrong_place else p["entry"]["list"]
        )

    def solve_shopping_items(self, p: dict[str, Any]) -> Steps:
        home = self.app.default_list
        yield from self._o_add(list(p["items"]), home if self.wrong_place else p["list"])

    def solve_due_date(self, p: dict[str, Any]) -> Steps:
        yield from self._o_add_dated(p["title"], p["date"], None, self.wrong_place)

    def solve_call_person(self, p: dict[str, Any]) -> Steps:
        wrong = self.wrong_place
        yield from self._o_add_dated(
            f"Call {p['person']['first']} {p['person']['phone']}"
            if wrong
            else f"Call {p['person']['first']}",
            p["date"],
            None if wrong else p["person"]["phone"],
            False,
        )

    def solve_new_list(self, p: dict[str, Any]) -> Steps:
        if self.wrong_place:
            yield from self._o_add([p["list"]], None)
        else:
            yield from self._o_new_list(p["list"], self.skip_commit)

    def solve_rename_list(self, p: dict[str, Any]) -> Steps:
        # wrong place: the new name given to the list's reminder instead
        if self.wrong_place:
            yield from self._o_edit(p["title"], title=p["pair"]["new"])
        else:
            yield from self._o_rename_list(p["pair"]["old"], p["pair"]["new"])

    def solve_delete_list(self, p: dict[str, Any]) -> Steps:
        yield from self._o_delete_list(p["list"], self.wrong_place)

    def solve_complete_reminder(self, p: dict[str, Any]) -> Steps:
        yield from self._o_complete([p["title"]], neighbour=self.wrong_place)

    def solve_complete_whole_list(self, p: dict[str, Any]) -> Steps:
        # wrong place: the flag / star next to each circle instead of the circle
        yield from self._o_complete(list(p["items"]), p["list"], flag=self.wrong_place)

    def solve_delete_reminder(self, p: dict[str, Any]) -> Steps:
        yield from self._o_delete(p["other"] if self.wrong_place else p["title"])

    def solve_rename_reminder(self, p: dict[str, Any]) -> Steps:
        wrong = self.wrong_place
        yield from self._o_edit(
            p["pair"]["old"],
            **({"notes": p["pair"]["new"]} if wrong else {"title": p["pair"]["new"]}),
        )

    def solve_add_note(self, p: dict[str, Any]) -> Steps:
        wrong = self.wrong_place
        yield from self._o_edit(
            p["title"],
            **({"title": f"{p['title']} {p['note']}"} if wrong else {"notes": p["note"]}),
        )

    def solve_flag_reminder(self, p: dict[str, Any]) -> Steps:
        yield from self._o_flag(p["title"], self.wrong_place)

    def solve_change_due_date(self, p: dict[str, Any]) -> Steps:
        wrong = self.wrong_place
        yield from self._o_edit(
            p["title"],
            **({"notes": p["new_date"]["text"]} if wrong else {"due": self._day(p["new_date"])}),
        )

    def solve_remove_due_date(self, p: dict[str, Any]) -> Steps:
        # wrong place: the reminder deleted instead of its date
        if self.wrong_place:
            yield from self._o_delete(p["title"])
        else:
            yield from self._o_edit(p["title"], due=None)

    def solve_move_to_list(self, p: dict[str, Any]) -> Steps:
        home = self.app.default_list
        yield from self._o_move(
            p["entry"]["title"], p["from_list"], home if self.wrong_place else p["entry"]["list"]
        )

    def solve_items_from_file(self, p: dict[str, Any]) -> Steps:
        yield from self._o_from_file(p["file"], p["list"], list(p["items"]), self.wrong_place)

    # ---------------------------------------------------------------- pieces

    @staticmethod
    def _day(slot: dict[str, Any]) -> dt.date:
        return dt.date.fromisoformat(slot["iso"])

    # -- pieces

    def _main(self) -> Iterator[Action]:
        """Focus the main window with nothing in front of it; returns the window."""
        d = self.d
        yield from d.open_app(self.app.app_id)
        win = d.window(self.app.app_id)
        for _ in range(6):  # close what an earlier attempt left open
            if d.desk.dialog_of(win) is None:
                break
            yield d.keys("escape")
        yield from d.focus(win)
        return win

    def _find(self, title: str, list_name: str | None = None) -> dict[str, Any]:
        wanted = title.casefold()
        for it in self.app.items:
            if str(it.get("title", "")).casefold() == wanted and (
                list_name is None or it.get("list") == list_name
            ):
                return it
        raise OracleError(f"no item {title!r}")

    def _show(self, win: Window, key: str) -> Iterator[Action]:
        d = self.d
        if win.data["current"] != key:
            yield from d.select_row(win, "rem.lists", key)

    def _at(self, win: Window, item: dict[str, Any], part: str = "row") -> Iterator[Action]:
        """Scroll the item into view; returns a screen point on its row, circle or star."""
        d = self.d
        for _ in range(30):
            rows = win.widget("rem.items")
            if not isinstance(rows, ItemRows):
                raise OracleError("no item list")
            index = rows.index_of(item)
            if index is None:
                raise OracleError(f"{item.get('title')!r} is not in this list")
            r = rows.item_rect(item, win)
            if r is not None:
                break
            x, y = d.visible_point(win, rows.rect, "rem.items")
            down = index >= rows.scroll(win)
            yield Action(
                kind="scroll", x=float(x), y=float(y), direction="down" if down else "up", amount=2
            )
        else:
            raise OracleError(f"{item.get('title')!r} is not in view")
        area = {"circle": ItemRows.circle_rect(r), "star": ItemRows.star_rect(r)}.get(
            part, Rect(r.x + 40, r.y + 4, max(40, r.w // 2), r.h - 8)
        )
        return d.visible_point(win, area, "rem.items")

    def _reveal(self, win: Window, item: dict[str, Any]) -> Iterator[Action]:
        """Show the item's list."""
        yield from self._show(win, item["list"])

    def _add(self, win: Window, title: str, commit: bool) -> Iterator[Action]:
        d = self.d
        if self.app.theme_name == "macos" and not win.data.get("adding"):
            yield d.click(win, "rem.add")
        yield from d.set_field(win, "rem.new_item", title)
        if commit:
            yield d.keys("enter")

    def _o_add(self, titles: list[str], list_name: str | None) -> Iterator[Action]:
        win = yield from self._main()
        if list_name is not None:
            yield from self._show(win, list_name)
        elif win.data["current"].startswith("smart:"):
            yield from self._show(win, self.app.default_list)
        for i, title in enumerate(titles):
            last = i == len(titles) - 1
            yield from self._add(win, title, commit=not (last and self.skip_commit))

    def _o_add_dated(
        self, title: str, date: dict[str, Any], notes: str | None, wrong: bool
    ) -> Iterator[Action]:
        win = yield from self._main()
        if win.data["current"].startswith("smart:"):
            yield from self._show(win, self.app.default_list)
        yield from self._add(win, title, commit=True)
        fields: dict[str, Any] = {"notes": date["text"]} if wrong else {"due": self._day(date)}
        if notes is not None:
            fields["notes"] = notes
        yield from self._o_edit(title, **fields)

    def _o_edit(self, which: str, **fields: Any) -> Iterator[Action]:
        """Change an item's title / notes / due date through the info dialog or the pane."""
        d = self.d
        item = self._find(which)
        win = yield from self._main()
        yield from self._reveal(win, item)
        skip = self.skip_commit
        if self.app.theme_name == "macos":
            point = yield from self._at(win, item)
            yield d.click_at(*point, "double_click")
            dlg = d.dialog(win)
            if fields.get("title") is not None:
                yield from d.set_field(dlg, "info.title", fields["title"])
            if fields.get("notes") is not None:
                yield from d.set_field(dlg, "info.notes", fields["notes"])
            if "due" in fields:
                want = fields["due"] is not None
                if dlg.data["has_date"] != want:
                    yield d.click(dlg, "info.has_date")
                if want:
                    yield from d.set_field(dlg, "info.date", field_text(fields["due"], "macos"))
            yield d.click(dlg, "info.cancel" if skip else "info.done")
            return
        if win.data.get("selected") is not item:
            point = yield from self._at(win, item)
            yield d.click_at(*point)
        if fields.get("title") is not None:
            yield from d.set_field(win, "pane.title", fields["title"])
            if not skip:
                yield d.keys("enter")
        if fields.get("notes") is not None:
            yield from d.set_field(win, "pane.notes", fields["notes"])
            if not skip:  # the note is kept when the caret leaves it
                yield d.click(win, "pane.footer")
        if "due" in fields:
            yield from self._pane_due(win, fields["due"], skip)

    def _pane_due(self, win: Window, day: dt.date | None, skip: bool) -> Iterator[Action]:
        d = self.d
        look = self.app.theme_name
        yield d.click(win, "pane.due")
        if day is None:
            if skip:
                yield d.keys("escape")
                return
            yield from self._popup_choose(NO_DATE[look])
            return
        yield from self._popup_choose(PICK_DATE[look])
        dlg = d.dialog(win)
        yield from d.set_field(dlg, "due.date", field_text(day, look))
        yield d.click(dlg, "due.cancel" if skip else "due.ok")

    def _popup_choose(self, key: str) -> Iterator[Action]:
        d = self.d
        popup = d.desk.popup
        if popup is None:
            raise OracleError("no menu is open")
        for item, r in popup.item_rects():
            if item.key == key or item.label == key:
                yield d.click_at(*r.center)
                return
        raise OracleError(f"the menu has no {key!r}")

    def _o_new_list(self, name: str, skip: bool) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        if self.app.theme_name == "windows":
            yield d.click(win, "rem.new_list")
            yield d.type(name)
            if not skip:
                yield d.keys("enter")
            return
        yield d.click(win, "rem.add_list")
        dlg = d.dialog(win)
        yield from d.set_field(dlg, "listname.name", name)
        yield d.click(dlg, "listname.cancel" if skip else "listname.ok")

    def _list_command(self, win: Window, name: str, which: int) -> Iterator[Action]:
        """Rename (0) or Delete (1) from the list's context menu (Endeavour: its list menu)."""
        d = self.d
        labels = views.list_menu(self.app, win, name)
        if self.app.theme_name == "linux":
            yield from self._show(win, name)
            yield d.click(win, "rem.list_menu")
            yield from self._popup_choose(labels[which].label)
        else:
            yield from d.context(win, "rem.lists", name, labels[which].label)

    def _o_rename_list(self, old: str, new: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        yield from self._list_command(win, old, 0)
        dlg = d.dialog(win)
        yield from d.set_field(dlg, "listname.name", new)
        yield d.click(dlg, "listname.cancel" if self.skip_commit else "listname.ok")

    def _o_delete_list(self, name: str, wrong: bool = False) -> Iterator[Action]:
        d = self.d
        skip = self.skip_commit
        if wrong:  # the neighbouring list in the sidebar (none: the list is kept)
            names = self.app.list_names()
            i = names.index(name)
            others = [n for n in names[i + 1 :] + names[:i][::-1] if self.app.editable_list(n)]
            name, skip = (others[0], skip) if others else (name, True)
        win = yield from self._main()
        yield from self._list_command(win, name, 1)
        yield d.click(d.dialog(win), "confirm.cancel" if skip else "confirm.delete")

    def _o_complete(
        self,
        titles: list[str],
        list_name: str | None = None,
        *,
        neighbour: bool = False,
        flag: bool = False,
    ) -> Iterator[Action]:
        d = self.d
        items = [self._find(t, list_name) for t in titles]
        if neighbour:  # the item next to the right one
            first = items[0]
            others = [
                it
                for it in self.app.items
                if it.get("list") == first.get("list")
                and it is not first
                and not it.get("completed")
            ]
            items = others[:1] or items
            flag = flag or not others
        win = yield from self._main()
        yield from self._reveal(win, items[0])
        for i, item in enumerate(items):
            last = i == len(items) - 1
            if flag and self.app.theme_name == "macos":
                point = yield from self._at(win, item)
                yield d.click_at(*point, "right_click")
                yield from self._popup_choose(FLAG_WORDS["macos"][0])
                continue
            part = "star" if flag else "row" if last and self.skip_commit else "circle"
            point = yield from self._at(win, item, part)
            yield d.click_at(*point)

    def _o_delete(self, title: str) -> Iterator[Action]:
        d = self.d
        item = self._find(title)
        win = yield from self._main()
        yield from self._reveal(win, item)
        skip = self.skip_commit
        look = self.app.theme_name
        if look == "windows":  # right-click, Delete task, confirm
            point = yield from self._at(win, item)
            yield d.click_at(*point, "right_click")
            yield from self._popup_choose("Delete task")
            yield d.click(d.dialog(win), "confirm.cancel" if skip else "confirm.delete")
            return
        point = yield from self._at(win, item)
        yield d.click_at(*point)
        if skip:
            return
        if look == "macos":
            yield d.keys("delete")
        else:
            yield d.click(win, "pane.delete")

    def _o_flag(self, title: str, wrong: bool) -> Iterator[Action]:
        d = self.d
        item = self._find(title)
        if wrong:  # the neighbouring item of the same list
            others = [
                it
                for it in self.app.items
                if it.get("list") == item.get("list") and it is not item and not it.get("completed")
            ]
            if others:
                item = others[0]
        # no neighbour: the right item left unflagged
        skip = self.skip_commit or (wrong and not others)
        win = yield from self._main()
        yield from self._reveal(win, item)
        if self.app.theme_name == "macos":
            point = yield from self._at(win, item)
            yield d.click_at(*point, "double_click")
            dlg = d.dialog(win)
            yield d.click(dlg, "info.flagged")
            yield d.click(dlg, "info.cancel" if skip else "info.done")
            return
        point = yield from self._at(win, item, "row" if skip else "star")
        yield d.click_at(*point)

    def _o_move(self, title: str, source: str, target: str) -> Iterator[Action]:
        d = self.d
        item = self._find(title, source)
        win = yield from self._main()
        yield from self._show(win, source)
        skip = self.skip_commit
        look = self.app.theme_name
        if look == "macos":  # the info panel's List
            point = yield from self._at(win, item)
            yield d.click_at(*point, "double_click")
            dlg = d.dialog(win)
            yield from d.choose(dlg, "info.list", target)
            yield d.click(dlg, "info.cancel" if skip else "info.done")
        elif look == "windows":  # right-click, Move task to …
            point = yield from self._at(win, item)
            yield d.click_at(*point, "right_click")
            if skip:
                yield d.keys("escape")
                return
            yield from self._popup_choose(f"move:{target}")
        else:  # drag the task onto the list in the sidebar
            x0, y0 = yield from self._at(win, item)
            if skip:
                yield d.click_at(x0, y0)
                return
            lists = win.widget("rem.lists")
            r = lists.row_rect(target, win) if isinstance(lists, ListView) else None
            if r is None:
                raise OracleError(f"list {target!r} is not in view")
            x1, y1 = d.visible_point(win, r, "rem.lists")
            yield Action(kind="drag", x=float(x0), y=float(y0), end_x=float(x1), end_y=float(y1))

    def _o_from_file(self, file: str, name: str, lines: list[str], wrong: bool) -> Iterator[Action]:
        d = self.d
        yield from self._o_new_list(name, False)
        win = yield from self._main()
        if wrong:  # the new list is made, the items land in the default list
            yield from self._show(win, self.app.default_list)
        if self.skip_commit:  # typed, the last line never committed
            yield from self._add(win, "\n".join(lines), commit=False)
            return
        if "text_editor" not in self.app.desktop.apps:
            yield from self._add(win, "\n".join(lines) + "\n", commit=False)
            return
        yield from self._copy_file(f"~/Documents/{file}")
        win = yield from self._main()
        if self.app.theme_name == "macos":
            yield d.click(win, "rem.add")
        else:
            yield d.click(win, "rem.new_item")
        yield d.keys("mod", "v")  # one item per pasted line

    def _copy_file(self, path: str) -> Iterator[Action]:
        """Open the file in the text editor and copy all of it."""
        d = self.d
        yield from d.open_app("text_editor")
        editor = d.front("text_editor")
        yield d.keys("mod", "o")
        dlg = d.dialog(editor)
        folder = path[2:].rsplit("/", 1)[0]
        if dlg.data.get("folder") != folder:
            yield from d.choose(dlg, "open.folder", folder)
        yield from d.select_row(dlg, "open.files", path.rsplit("/", 1)[1], kind="double_click")
        doc = d.front("text_editor")
        yield d.click(doc, "editor.text")
        yield d.keys("mod", "a")
        yield d.keys("mod", "c")
