"""How a person solves each template of ``tasks/templates/clock.yaml``: through the tabs or
navigation list, the cards' switches, buttons and context menus, and the alarm, timer and
world clock dialogs.

Near misses: 'skip_commit' cancels the editor or leaves out the last click (Stop, Start,
Delete); 'wrong_place' acts on the neighbouring alarm, timer or city, or adds a second
alarm instead of editing the first (templates without such a place get 'skip_commit').
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from cua_bench.envs.sim.apps.base import AppOracle
from cua_bench.envs.sim.apps.clock.app import ClockApp
from cua_bench.envs.sim.apps.clock.data import DAY_ORDER, DAYS, TABS, time_text
from cua_bench.envs.sim.oracle import OracleError
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action

Steps = Iterator[Action]


class ClockOracle(AppOracle[ClockApp]):
    """ClockApp's oracle: every template solved through the GUI, with its near misses."""

    near_misses = ("skip_commit", "wrong_place")

    WRONG_PLACE = frozenset(
        {
            "turn_off_alarm",
            "turn_alarm_back_on",
            "delete_alarm",
            "move_alarm_time",
            "rename_alarm",
            "alarm_every_day",
            "pause_timer",
            "delete_timer",
            "remove_world_clock",
        }
    )
    """Templates whose near miss 'wrong_place' acts on the neighbouring item (another
    alarm, timer or city) or adds a second alarm instead of editing the first."""

    instead_of_wrong_place = "skip_commit"  # no other place for this change: leave it unconfirmed

    def has_wrong_place(self) -> bool:
        return self.task.template_id in self.WRONG_PLACE

    # ---------------------------------------------------------------- templates

    def solve_one_time_alarm(self, p: dict[str, Any]) -> Steps:
        yield from self._new_alarm(p["alarm"]["text"], p["alarm"]["label"], [])

    def solve_repeating_alarm(self, p: dict[str, Any]) -> Steps:
        yield from self._new_alarm(p["t"]["text"], "", p["pattern"]["days"])

    def solve_weekly_reminder_alarm(self, p: dict[str, Any]) -> Steps:
        yield from self._new_alarm(p["chore"]["time"]["text"], p["chore"]["label"], [p["day"]])

    def solve_turn_off_alarm(self, p: dict[str, Any]) -> Steps:
        yield from self._switch_alarm(p["alarm"])

    def solve_turn_alarm_back_on(self, p: dict[str, Any]) -> Steps:
        yield from self._switch_alarm(p["alarm"])

    def solve_delete_alarm(self, p: dict[str, Any]) -> Steps:
        yield from self._delete_alarm_task(p["alarm"], p["keep"])

    def solve_move_alarm_time(self, p: dict[str, Any]) -> Steps:
        yield from self._edit_alarm(p["alarm"]["h24"], p["alarm"]["label"], time=p["new"]["text"])

    def solve_rename_alarm(self, p: dict[str, Any]) -> Steps:
        yield from self._edit_alarm(p["t"]["h24"], "Alarm", label=p["label"])

    def solve_alarm_every_day(self, p: dict[str, Any]) -> Steps:
        yield from self._edit_alarm(p["alarm"]["h24"], p["alarm"]["label"], days=list(DAYS))

    def solve_quick_timer(self, p: dict[str, Any]) -> Steps:
        yield from self._new_timer(p["minutes"], "")

    def solve_named_cooking_timer(self, p: dict[str, Any]) -> Steps:
        yield from self._new_timer(p["job"]["minutes"], p["job"]["label"])

    def solve_pause_timer(self, p: dict[str, Any]) -> Steps:
        yield from self._pause_timer(p["job"]["label"])

    def solve_delete_timer(self, p: dict[str, Any]) -> Steps:
        yield from self._delete_timer(p["job"]["label"], p["other"]["label"])

    def solve_add_world_clock(self, p: dict[str, Any]) -> Steps:
        yield from self._add_cities([p["city"]["name"]])

    def solve_add_two_world_clocks(self, p: dict[str, Any]) -> Steps:
        yield from self._add_cities([p["a"]["name"], p["b"]["name"]])

    def solve_remove_world_clock(self, p: dict[str, Any]) -> Steps:
        yield from self._remove_city(p["city"]["name"], p["keep"]["name"])

    def solve_stopwatch_laps(self, p: dict[str, Any]) -> Steps:
        yield from self._laps(int(p["laps"]))

    def solve_reset_stopwatch(self, p: dict[str, Any]) -> Steps:
        yield from self._reset_stopwatch()

    # -- navigation

    def _front(self, tab: str) -> Iterator[Action]:
        """The Clock window in front on ``tab``, with no dialog left open."""
        d = self.d
        for dlg in [w for w in self.app.desktop.windows_of(self.app.app_id) if w.is_dialog]:
            yield from d.focus(dlg)
            yield d.keys("escape")
        yield from d.open_app(self.app.app_id)
        win = self._win()
        if win.data.get("tab") != tab:
            if self.app.theme_name == "windows":
                yield from d.select_row(win, "clock.nav", tab)
            else:
                tabs = d.widget(win, "clock.tabs")
                label = TABS[self.app.theme_name][tab]
                rect = next((r for lbl, r in tabs.tab_rects() if lbl == label), None)
                if rect is None:
                    raise OracleError(f"no tab {label!r}")
                yield d.click_at(*d.visible_point(win, rect, "clock.tabs"))

    def _win(self) -> Window:
        wins = self.app.main_windows()
        if not wins:
            raise OracleError("the Clock window is not open")
        return wins[-1]

    def _reveal(self, list_id: str, card_id: str, pos: int) -> Iterator[Action]:
        """Scroll a card list until the card is in view."""
        d = self.d
        for _ in range(30):
            win = self._win()
            if win.widget(card_id) is not None:
                return
            lst = win.widget(list_id)
            if lst is None:
                raise OracleError(f"{list_id} is not on the page")
            top = win.ui.get(list_id, {}).get("scroll", 0)
            x, y = d.visible_point(win, lst.rect, list_id)
            yield Action(
                kind="scroll",
                x=float(x),
                y=float(y),
                direction="down" if pos >= top else "up",
                amount=3,
            )
        raise OracleError(f"{card_id} does not scroll into view")

    def _context(self, card_id: str, label: str) -> Iterator[Action]:
        d = self.d
        win = self._win()
        x, y = d.visible_point(win, d.local_rect(win, card_id).inset(20, 8), card_id)
        yield d.click_at(x, y, "right_click")
        popup = self.app.desktop.popup
        if popup is None:
            raise OracleError(f"no context menu on {card_id}")
        item = next((r for it, r in popup.item_rects() if it.label == label), None)
        if item is None:
            raise OracleError(f"no {label!r} in the context menu of {card_id}")
        yield d.click_at(*item.center)

    def _alarm_index(self, h24: str, label: str | None = None) -> int:
        for i, a in enumerate(self.app.alarms):
            if a["time"] == h24 and (label is None or a.get("label") == label):
                return i
        raise OracleError(f"no alarm at {h24} {label or ''}")

    def _show_alarm(self, i: int) -> Iterator[Action]:
        order = sorted(range(len(self.app.alarms)), key=lambda k: self.app.alarms[k]["time"])
        yield from self._reveal("alarm.list", f"alarm.{i}", order.index(i))

    def _neighbour(self, items: list[Any], i: int) -> int | None:
        """Another item for the 'wrong_place' near miss (None when there is none)."""
        return next((k for k in range(len(items)) if k != i), None)

    # -- alarms

    def _new_alarm(self, time: str, label: str, days: list[str]) -> Iterator[Action]:
        d = self.d
        yield from self._front("alarms")
        win = self._win()
        yield d.click(win, "clock.add")
        yield from self._fill_alarm(time=time, label=label, days=days, fresh=True)

    def _fill_alarm(
        self,
        *,
        time: str | None = None,
        label: str | None = None,
        days: list[str] | None = None,
        fresh: bool = False,
    ) -> Iterator[Action]:
        d = self.d
        dlg = d.dialog(self._win())
        v = dlg.data["values"]
        if time is not None:
            yield d.type(time)  # the time field opens focused, its text selected
        if label:
            if fresh or not v["label"]:
                yield d.click(dlg, "alarm.label")
                yield d.type(label)
            else:
                yield from d.set_field(dlg, "alarm.label", label)
        if days is not None:
            if self.app.theme_name == "windows" and bool(days) != v["repeat_on"]:
                yield d.click(dlg, "alarm.repeat_on")
            if days or self.app.theme_name != "windows":
                for day in DAY_ORDER[self.app.theme_name]:
                    if (day in days) != (day in v["repeat"]):
                        yield d.click(dlg, f"alarm.day.{day}")
        yield d.click(dlg, "alarm.cancel" if self.skip_commit else "alarm.save")

    def _edit_alarm(self, h24: str, current: str, **change: Any) -> Iterator[Action]:
        d = self.d
        yield from self._front("alarms")
        i = self._alarm_index(h24, current)
        if self.wrong_place:  # a second alarm instead of editing this one
            a = self.app.alarms[i]
            days = change.get("days", a.get("repeat", []))
            win = self._win()
            yield d.click(win, "clock.add")
            yield from self._fill_alarm(
                time=change.get("time", time_text(a["time"])),
                label=change.get("label", a.get("label")),
                days=days,
                fresh=True,
            )
            return
        yield from self._show_alarm(i)
        yield d.click(self._win(), f"alarm.{i}.title")
        yield from self._fill_alarm(**change)

    def _switch_alarm(self, alarm: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        yield from self._front("alarms")
        i = self._alarm_index(alarm["h24"], alarm["label"])
        if self.wrong_place:
            other = self._neighbour(self.app.alarms, i)
            i = i if other is None else other
            d.mistake = "skip_commit" if other is None else d.mistake
        yield from self._show_alarm(i)
        win = self._win()
        if self.skip_commit:  # opened the alarm, then cancelled its editor
            yield d.click(win, f"alarm.{i}.title")
            yield d.click(d.dialog(win), "alarm.cancel")
            return
        yield d.click(win, f"alarm.{i}.switch")

    def _delete_alarm_task(self, alarm: dict[str, Any], keep: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        yield from self._front("alarms")
        i = self._alarm_index(alarm["h24"], alarm["label"])
        if self.wrong_place:
            i = self._alarm_index(keep["h24"])
        yield from self._show_alarm(i)
        win = self._win()
        if self.app.theme_name == "linux" and not self.skip_commit:
            yield d.click(win, f"alarm.{i}.delete")
            return
        if self.app.theme_name == "windows" and not self.skip_commit:
            yield from self._context(f"alarm.{i}", "Delete")
            return
        yield d.click(win, f"alarm.{i}.title")  # macOS: Delete Alarm in the editor
        dlg = d.dialog(win)
        yield d.click(dlg, "alarm.cancel" if self.skip_commit else "alarm.delete")

    # -- timers

    def _timer_index(self, label: str) -> int:
        for i, t in enumerate(self.app.timers):
            if t.get("label") == label:
                return i
        raise OracleError(f"no timer {label!r}")

    def _new_timer(self, minutes: int, label: str) -> Iterator[Action]:
        d = self.d
        yield from self._front("timers")
        win = self._win()
        yield d.click(win, "clock.add")
        dlg = d.dialog(win)
        hours, mins = divmod(int(minutes), 60)
        yield d.type(str(mins))  # the minutes field opens focused and selected
        if hours:
            yield from d.set_field(dlg, "timer.hours", str(hours))
        if label:
            yield d.click(dlg, "timer.label")
            yield d.type(label)
        if self.skip_commit and self.app.theme_name == "macos":
            yield d.click(dlg, "timer.cancel")  # the sheet's Start is the commit
            return
        yield d.click(dlg, "timer.save")
        if self.app.theme_name == "macos" or self.skip_commit:
            return  # Windows / GNOME: added, but never started
        i = len(self.app.timers) - 1
        yield from self._reveal("timer.list", f"timer.{i}", i)
        yield d.click(self._win(), f"timer.{i}.toggle")

    def _pause_timer(self, label: str) -> Iterator[Action]:
        d = self.d
        yield from self._front("timers")
        i = self._timer_index(label)
        if self.wrong_place:  # the other timer's button (or none, if it is alone)
            other = self._neighbour(self.app.timers, i)
            i = i if other is None else other
            d.mistake = "skip_commit" if other is None else d.mistake
        yield from self._reveal("timer.list", f"timer.{i}", i)
        if not self.skip_commit:
            yield d.click(self._win(), f"timer.{i}.toggle")

    def _delete_timer(self, label: str, other: str) -> Iterator[Action]:
        d = self.d
        yield from self._front("timers")
        i = self._timer_index(other if self.wrong_place else label)
        yield from self._reveal("timer.list", f"timer.{i}", i)
        if self.skip_commit:
            return
        if self.app.theme_name == "windows":
            yield from self._context(f"timer.{i}", "Delete")
        else:
            yield d.click(self._win(), f"timer.{i}.delete")

    # -- world clocks

    def _add_cities(self, cities: list[str]) -> Iterator[Action]:
        d = self.d
        yield from self._front("world")
        for n, city in enumerate(cities):
            if any(c["city"] == city for c in self.app.world_clocks):
                continue
            win = self._win()
            yield d.click(win, "clock.add")
            dlg = d.dialog(win)
            yield d.type(city)
            yield from d.select_row(dlg, "city.results", city)
            last = n == len(cities) - 1
            skip = self.skip_commit and last
            yield d.click(dlg, "city.cancel" if skip else "city.add")

    def _remove_city(self, city: str, keep: str) -> Iterator[Action]:
        d = self.d
        yield from self._front("world")
        target = keep if self.wrong_place else city
        i = next((k for k, c in enumerate(self.app.world_clocks) if c["city"] == target), None)
        if i is None:
            raise OracleError(f"no world clock {target!r}")
        yield from self._reveal("world.list", f"world.{i}", i)
        if self.skip_commit:
            return
        if self.app.theme_name == "linux":
            yield d.click(self._win(), f"world.{i}.delete")
        else:
            yield from self._context(f"world.{i}", "Delete")

    # -- stopwatch

    def _laps(self, laps: int) -> Iterator[Action]:
        d = self.d
        yield from self._front("stopwatch")
        win = self._win()
        sw = self.app.stopwatch
        if sw["laps"] or (sw["elapsed_s"] and not sw["running"]):
            if sw["running"]:
                yield d.click(win, "stopwatch.stop")
            yield d.click(win, "stopwatch.reset")
        if not sw["running"]:
            yield d.click(win, "stopwatch.start")
        for _ in range(laps):  # each click takes a second of simulated time
            yield d.click(win, "stopwatch.lap")
        if not self.skip_commit:
            yield d.click(win, "stopwatch.stop")

    def _reset_stopwatch(self) -> Iterator[Action]:
        d = self.d
        yield from self._front("stopwatch")
        win = self._win()
        if self.app.stopwatch["running"]:
            yield d.click(win, "stopwatch.stop")
        if not self.skip_commit:
            yield d.click(win, "stopwatch.reset")
