"""The Calendar oracle: every template of ``tasks/templates/calendar.yaml`` solved through
the GUI (menus, buttons, the month grid, the event editor), with its near misses:
'skip_commit' cancels or leaves out the final step; 'wrong_place' puts the right value
in the wrong place (the next day's cell, another field, another calendar or event)."""

from __future__ import annotations

import datetime as dt
from collections.abc import Iterator
from typing import Any

from cua_bench.envs.sim.apps.base import AppOracle
from cua_bench.envs.sim.apps.calendar.app import CalendarApp
from cua_bench.envs.sim.apps.calendar.data import ALERTS, MAC_MENUS, REPEAT_LABELS, REPEATS
from cua_bench.envs.sim.apps.calendar.widgets import MonthGrid
from cua_bench.envs.sim.dates import TODAY, field_text, from_iso
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.oracle import OracleError
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action

Steps = Iterator[Action]


class CalendarOracle(AppOracle[CalendarApp]):
    """CalendarApp's oracle: every template solved through the GUI, with its near misses."""

    near_misses = ("skip_commit", "wrong_place")

    # ---------------------------------------------------------------- templates

    def solve_create_event(self, p: dict[str, Any]) -> Steps:
        yield from self._o_new(p["title"], self._day(p["date"], self.wrong_place), p["block"])

    def solve_all_day_event(self, p: dict[str, Any]) -> Steps:
        yield from self._o_new(p["title"], self._day(p["date"], self.wrong_place), None)

    def solve_event_with_location(self, p: dict[str, Any]) -> Steps:
        wrong = self.wrong_place
        yield from self._o_new(
            f"{p['title']}, {p['venue']}" if wrong else p["title"],
            self._day(p["date"]),
            p["block"],
            location="" if wrong else p["venue"],
        )

    def solve_recurring_event(self, p: dict[str, Any]) -> Steps:
        yield from self._o_new(
            p["rec"]["title"],
            self._day(p["date"], self.wrong_place),
            p["block"],
            repeat=p["rec"]["id"],
        )

    def solve_yearly_birthday(self, p: dict[str, Any]) -> Steps:
        yield from self._o_new(
            f"{p['person']['first']}'s birthday",
            self._day(p["date"], self.wrong_place),
            None,
            repeat="yearly",
        )

    def solve_event_in_calendar(self, p: dict[str, Any]) -> Steps:
        yield from self._o_new(
            p["title"],
            self._day(p["date"]),
            p["block"],
            calendar=None if self.wrong_place else p["cal"],
        )

    def solve_event_alert(self, p: dict[str, Any]) -> Steps:
        yield from self._o_alert(p["title"], p["date"]["iso"], p["alert"]["minutes"])

    def solve_reschedule_event(self, p: dict[str, Any]) -> Steps:
        yield from self._o_edit(
            p["title"], p["old_date"]["iso"], date=self._day(p["new_date"], self.wrong_place)
        )

    def solve_change_event_time(self, p: dict[str, Any]) -> Steps:
        if self.wrong_place:  # a new event at the new time, the old one left as it was
            yield from self._o_new(p["title"], self._day(p["date"]), p["new_block"])
        else:
            yield from self._o_edit(
                p["title"],
                p["date"]["iso"],
                start=p["new_block"]["start_text"],
                end=p["new_block"]["end_text"],
            )

    def solve_rename_event(self, p: dict[str, Any]) -> Steps:
        yield from self._o_edit(
            p["pair"]["old"],
            p["date"]["iso"],
            **({"location": p["pair"]["new"]} if self.wrong_place else {"title": p["pair"]["new"]}),
        )

    def solve_change_location(self, p: dict[str, Any]) -> Steps:
        yield from self._o_edit(
            p["title"],
            p["date"]["iso"],
            **({"title": p["new_venue"]} if self.wrong_place else {"location": p["new_venue"]}),
        )

    def solve_stop_repeating(self, p: dict[str, Any]) -> Steps:
        if self.wrong_place:  # the whole series deleted, first occurrence included
            yield from self._o_delete(p["title"], p["date"]["iso"])
        else:
            yield from self._o_edit(p["title"], p["date"]["iso"], repeat="none")

    def solve_delete_event(self, p: dict[str, Any]) -> Steps:
        yield from self._o_delete(p["other"] if self.wrong_place else p["title"], p["date"]["iso"])

    def solve_move_event_to_calendar(self, p: dict[str, Any]) -> Steps:
        yield from self._o_move(p["title"], p["date"]["iso"], p["cal"], self.wrong_place)

    def solve_duplicate_event(self, p: dict[str, Any]) -> Steps:
        yield from self._o_duplicate(
            p["title"], p["date"]["iso"], self._day(p["copy_date"], self.wrong_place)
        )

    def solve_new_calendar(self, p: dict[str, Any]) -> Steps:
        if self.wrong_place:  # an event named like the calendar
            yield from self._o_new(
                p["name"], TODAY, {"start_text": "9:00 AM", "end_text": "10:00 AM"}
            )
        else:
            yield from self._o_new_calendar(p["name"])

    def solve_delete_calendar(self, p: dict[str, Any]) -> Steps:
        yield from self._o_delete_calendar(p["name"], self.wrong_place)

    def solve_import_ics(self, p: dict[str, Any]) -> Steps:
        # wrong place: the file opened in the text editor, never imported
        if self.wrong_place and "text_editor" in self.app.desktop.apps:
            yield from self._o_read_file(p["folder"], p["ics"]["file"])
        else:
            yield from self._o_import(p["folder"], p["ics"]["file"])

    # ---------------------------------------------------------------- pieces

    @staticmethod
    def _day(slot: dict[str, Any], shifted: bool = False) -> dt.date:
        """The slot's date; the next day for the wrong-place near miss (the wrong cell)."""
        day = dt.date.fromisoformat(slot["iso"])
        return day + dt.timedelta(days=1) if shifted else day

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

    def _find(self, title: str, day_iso: str) -> dict[str, Any]:
        wanted = title.casefold()
        for ev in self.app.events:
            if str(ev.get("title", "")).casefold() == wanted and ev.get("date") == day_iso:
                return ev
        raise OracleError(f"no event {title!r} on {day_iso}")

    def _goto(self, win: Window, day: dt.date) -> Iterator[Action]:
        d = self.d
        for _ in range(40):
            year, month = win.data["month"]
            delta = (day.year * 12 + day.month) - (year * 12 + month)
            if delta == 0:
                return
            yield d.click(win, "cal.next" if delta > 0 else "cal.prev")
        raise OracleError(f"could not show {day}")

    def _chip_point(self, win: Window, ev: dict[str, Any], day: dt.date) -> tuple[int, int]:
        d = self.d
        grid = win.widget("cal.grid")
        r = grid.chip_rect(ev, day) if isinstance(grid, MonthGrid) else None
        if r is None:
            raise OracleError(f"{ev.get('title')!r} is not shown on {day}")
        return d.visible_point(win, r, "cal.grid")

    def _day_point(self, win: Window, day: dt.date) -> tuple[int, int]:
        d = self.d
        grid = win.widget("cal.grid")
        cell = grid.cell_of(day) if isinstance(grid, MonthGrid) else None
        if cell is None:
            raise OracleError(f"{day} is not shown")
        chips, _ = grid.chips(day)
        top = chips[-1][1].bottom + 2 if chips else cell.y + MonthGrid.NUMBER
        free = Rect(cell.x + 4, top, cell.w - 8, max(4, cell.bottom - top - 2))
        return d.visible_point(win, free, "cal.grid")

    def _open_editor(self, ev: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        day = dt.date.fromisoformat(ev["date"])
        yield from self._goto(win, day)
        x, y = self._chip_point(win, ev, day)
        if self.app.theme_name == "linux":  # click, then Edit… in the popover
            yield d.click_at(x, y)
            yield d.click(d.dialog(win), "popover.edit")
        else:
            yield d.click_at(x, y, "double_click")
        return win, d.dialog(win)

    def _fill(self, dlg: Window, **fields: Any) -> Iterator[Action]:
        d = self.d
        v = dlg.data["values"]
        look = self.app.theme_name
        for key in ("title", "location"):
            if fields.get(key) is not None:
                yield from d.set_field(dlg, f"event.{key}", fields[key])
        if fields.get("date") is not None:
            yield from d.set_field(dlg, "event.date", field_text(fields["date"], look))
        if fields.get("all_day") is not None and v["all_day"] != fields["all_day"]:
            yield d.click(dlg, "event.all_day")
        for key in ("start", "end"):
            if fields.get(key) is not None:
                yield from d.set_field(dlg, f"event.{key}", fields[key])
        if fields.get("repeat") is not None and v["repeat"] != fields["repeat"]:
            yield from d.choose(
                dlg, "event.repeat", REPEAT_LABELS[look][REPEATS.index(fields["repeat"])]
            )
        if fields.get("calendar") is not None and v["calendar"] != fields["calendar"]:
            yield from d.choose(dlg, "event.calendar", fields["calendar"])
        if "alert" in fields:
            label = next((lbl for m, lbl in ALERTS[look] if m == fields["alert"]), None)
            if label is None:
                raise OracleError(f"no alert of {fields['alert']} minutes in {look}")
            yield from d.choose(dlg, "event.alert", label)

    def _o_new(
        self,
        title: str,
        day: dt.date,
        block: dict[str, Any] | None,
        *,
        location: str | None = None,
        repeat: str | None = None,
        calendar: str | None = None,
    ) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        look = self.app.theme_name
        if look == "macos":
            yield from d.menu(win, *MAC_MENUS["new_event"])
        else:
            yield d.click(win, "cal.new_event" if look == "windows" else "cal.add")
        dlg = d.dialog(win)
        yield from self._fill(
            dlg,
            title=title,
            date=day,
            all_day=block is None,
            start=block and block["start_text"],
            end=block and block["end_text"],
            location=location,
            repeat=repeat,
            calendar=calendar,
        )
        yield d.click(dlg, "event.cancel" if self.skip_commit else "event.ok")

    def _o_edit(
        self, which: str, day_iso: str, *, skip: bool = False, **fields: Any
    ) -> Iterator[Action]:
        d = self.d
        ev = self._find(which, day_iso)
        win, dlg = yield from self._open_editor(ev)
        yield from self._fill(dlg, **fields)
        skip = skip or self.skip_commit
        yield d.click(dlg, "event.cancel" if skip else "event.ok")

    def _o_alert(self, title: str, day_iso: str, alert: int) -> Iterator[Action]:
        ev = self._find(title, day_iso)
        if self.wrong_place:  # the alert on the event nearest in time instead
            others = [e for e in self.app.events if e is not ev and not e.get("all_day")]
            if others:
                ev = min(others, key=lambda e: abs((from_iso(e["date"]) - from_iso(day_iso)).days))
            else:  # no other event: the alert chosen but not saved
                yield from self._o_edit(ev["title"], ev["date"], alert=alert, skip=True)
                return
        yield from self._o_edit(ev["title"], ev["date"], alert=alert)

    def _o_read_file(self, folder: str, file: str) -> Iterator[Action]:
        d = self.d
        yield from d.open_app("text_editor")
        editor = d.front("text_editor")
        yield d.keys("mod", "o")
        yield from self._open_file(d.dialog(editor), folder, file)

    def _o_delete(self, title: str, day_iso: str) -> Iterator[Action]:
        d = self.d
        ev = self._find(title, day_iso)
        skip = self.skip_commit
        if self.app.theme_name == "macos":  # select the event and press Delete
            win = yield from self._main()
            day = dt.date.fromisoformat(day_iso)
            yield from self._goto(win, day)
            yield d.click_at(*self._chip_point(win, ev, day))
            if not skip:
                yield d.keys("delete")
            return
        win, dlg = yield from self._open_editor(ev)
        yield d.click(dlg, "event.cancel" if skip else "event.delete")

    def _o_move(self, title: str, day_iso: str, cal: str, wrong: bool) -> Iterator[Action]:
        d = self.d
        ev = self._find(title, day_iso)
        if wrong:  # the right event into another calendar than the one asked for
            others = [n for n in self.app.calendar_names() if n not in (cal, ev.get("calendar"))]
            cal = others[-1] if others else ev.get("calendar") or self.app.default_calendar
        if self.app.theme_name != "macos":
            yield from self._o_edit(title, day_iso, calendar=cal)
            return
        win = yield from self._main()  # macOS: Control-click the event, pick the calendar
        day = dt.date.fromisoformat(day_iso)
        yield from self._goto(win, day)
        yield d.click_at(*self._chip_point(win, ev, day), "right_click")
        if self.skip_commit:
            yield d.keys("escape")
            return
        yield from self._popup_choose(f"calendar:{cal}")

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

    def _o_duplicate(self, title: str, day_iso: str, target: dt.date) -> Iterator[Action]:
        d = self.d
        ev = self._find(title, day_iso)
        win = yield from self._main()
        day = dt.date.fromisoformat(day_iso)
        yield from self._goto(win, day)
        point = self._chip_point(win, ev, day)
        linux = self.app.theme_name == "linux"
        if linux:  # GNOME: the event's context menu (a click would open its popover)
            yield d.click_at(*point, "right_click")
            yield from self._popup_choose("Copy")
        else:
            yield d.click_at(*point)
            yield d.keys("mod", "c")
        yield from self._goto(win, target)
        if self.skip_commit:  # copied, never pasted
            return
        if linux:
            yield d.click_at(*self._day_point(win, target), "right_click")
            yield from self._popup_choose("Paste")
        else:
            yield d.click_at(*self._day_point(win, target))
            yield d.keys("mod", "v")

    def _o_new_calendar(self, name: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        look = self.app.theme_name
        skip = self.skip_commit
        if look == "macos":
            yield from d.menu(win, *MAC_MENUS["new_calendar"])
            dlg = d.dialog(win)
            yield from d.set_field(dlg, "calform.name", name)
            yield d.click(dlg, "calform.cancel" if skip else "calform.ok")
        elif look == "windows":
            yield d.click(win, "cal.add_calendar")
            dlg = d.dialog(win)
            yield from d.select_row(dlg, "addcal.nav", "Create blank calendar")
            yield from d.set_field(dlg, "addcal.name", name)
            yield d.click(dlg, "addcal.cancel" if skip else "addcal.save")
        else:
            yield from d.menu(win, "Calendar", "Manage Calendars…")
            manage = d.dialog(win)
            yield d.click(manage, "manage.add")
            form = d.dialog(manage)
            yield from d.set_field(form, "calform.name", name)
            yield d.click(form, "calform.cancel" if skip else "calform.ok")
            yield d.click(manage, "manage.done")

    def _o_delete_calendar(self, name: str, wrong: bool) -> Iterator[Action]:
        d = self.d
        skip = self.skip_commit
        if wrong:  # the neighbouring calendar in the list instead (none: left undeleted)
            names = self.app.calendar_names()
            i = names.index(name)
            others = [n for n in names[i + 1 :] + names[:i][::-1] if self.app.deletable(n)]
            name, skip = (others[0], skip) if others else (name, True)
        win = yield from self._main()
        look = self.app.theme_name
        if look == "linux":
            yield from d.menu(win, "Calendar", "Manage Calendars…")
            manage = d.dialog(win)
            yield from d.select_row(manage, "manage.calendars", name)
            if not skip:
                yield d.click(manage, "manage.remove")
            yield d.click(manage, "manage.done")
            return
        if look == "macos":
            yield from d.select_row(win, "cal.calendars", name)
            yield from d.menu(win, *MAC_MENUS["delete"])
        else:
            yield from d.context(win, "cal.calendars", name, "Delete calendar")
        yield d.click(d.dialog(win), "confirm.cancel" if skip else "confirm.delete")

    def _o_import(self, folder: str, file: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        look = self.app.theme_name
        skip = self.skip_commit
        if look == "macos":
            yield from d.menu(win, *MAC_MENUS["import"])
            yield from self._open_file(d.dialog(win), folder, file)
            last = d.dialog(win)
            yield d.click(last, "import.cancel" if skip else "import.ok")
        elif look == "windows":
            yield d.click(win, "cal.add_calendar")
            dlg = d.dialog(win)
            yield from d.select_row(dlg, "addcal.nav", "Upload from file")
            yield d.click(dlg, "addcal.browse")
            yield from self._open_file(d.dialog(dlg), folder, file)
            yield d.click(dlg, "addcal.cancel" if skip else "addcal.import")
        else:
            yield from d.menu(win, "Calendar", "Manage Calendars…")
            manage = d.dialog(win)
            yield d.click(manage, "manage.add")
            form = d.dialog(manage)
            yield d.click(form, "calform.file")
            yield from self._open_file(d.dialog(form), folder, file)
            last = d.dialog(form)
            if skip:
                yield d.click(last, "import.cancel")
                yield d.click(form, "calform.cancel")
                yield d.click(manage, "manage.done")
            else:
                yield d.click(last, "import.ok")

    def _open_file(self, dlg: Window, folder: str, file: str) -> Iterator[Action]:
        d = self.d
        if dlg.data.get("folder") != folder:
            yield from d.choose(dlg, "open.folder", folder)
        yield from d.select_row(dlg, "open.files", file, kind="double_click")
