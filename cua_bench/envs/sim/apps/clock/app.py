"""Clock / Clock / GNOME Clocks (row 15).

State (``tasks/templates/clock.yaml``): ``alarms`` ({time, label, enabled, repeat}),
``timers`` ({duration_s, label, running, remaining_s}), ``world_clocks`` ({city}) and
``stopwatch`` ({running, elapsed_s, laps: [{number, elapsed_s}]}, a lap's elapsed_s is
the lap's own time).

One window with the app's four pages: macOS and GNOME switch them with tabs along the
top, Windows with its navigation list on the left. Alarms and timers are cards whose
switch or buttons act at once; a click on an alarm opens its editor. Time passes only
through actions (``App.advance``: one second per action, a wait its duration), so the
stopwatch and timers are deterministic.

This module holds the state, what the UI does to it and the dialogs it opens (with what
their OK does); what is drawn lives in ``views``.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Sequence
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.apps.clock.data import (
    DAYS,
    SEED_ALARMS,
    SEED_CITIES,
    SEED_REPEATS,
    SEED_TIMERS,
    TABS,
    WORDS,
    parse_time,
    time_text,
)
from cua_bench.envs.sim.apps.clock.views import forms, pages
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Menu, Widget
from cua_bench.envs.sim.window import Window


class ClockApp(App):
    app_id = "clock"
    icon_color = (40, 40, 46)
    icon_glyph = "◷"
    default_size = (780, 540)

    def __init__(self, desktop: Any, name: str) -> None:
        super().__init__(desktop, name)
        self.clock_s = 0.0  # simulated seconds since the episode began (world clock times)

    def initial_state(self) -> dict[str, Any]:
        return {
            "alarms": [],
            "timers": [],
            "world_clocks": [],
            "stopwatch": {"running": False, "elapsed_s": 0.0, "laps": []},
        }

    def seed(self, rng: random.Random) -> None:
        for t, label in rng.sample(SEED_ALARMS, k=rng.randint(1, 3)):
            self.alarms.append(
                {
                    "time": t,
                    "label": label,
                    "enabled": rng.random() < 0.7,
                    "repeat": list(rng.choice(SEED_REPEATS)),
                }
            )
        for label, seconds in rng.sample(SEED_TIMERS, k=rng.randint(0, 2)):
            self.timers.append(
                {"duration_s": seconds, "label": label, "running": False, "remaining_s": seconds}
            )
        for city in rng.sample(SEED_CITIES, k=rng.randint(1, 3)):
            self.world_clocks.append({"city": city})
        if rng.random() < 0.3:  # a stopwatch paused earlier (no laps)
            self.stopwatch["elapsed_s"] = rng.choice([47.3, 125.8, 12.45])

    # ---------------------------------------------------------------- state helpers

    @property
    def alarms(self) -> list[dict[str, Any]]:
        return self.state.setdefault("alarms", [])

    @property
    def timers(self) -> list[dict[str, Any]]:
        return self.state.setdefault("timers", [])

    @property
    def world_clocks(self) -> list[dict[str, Any]]:
        return self.state.setdefault("world_clocks", [])

    @property
    def stopwatch(self) -> dict[str, Any]:
        sw = self.state.setdefault("stopwatch", {})
        sw.setdefault("running", False)
        sw.setdefault("elapsed_s", 0.0)
        sw.setdefault("laps", [])
        return sw

    @property
    def words(self) -> dict[str, str]:
        return WORDS[self.theme_name]

    def remaining(self, timer: dict[str, Any]) -> float:
        return float(timer.get("remaining_s", timer.get("duration_s", 0)))

    def advance(self, seconds: float) -> None:
        before = int(self.clock_s // 60)
        self.clock_s += seconds
        moved = int(self.clock_s // 60) != before
        sw = self.stopwatch
        if sw["running"]:
            sw["elapsed_s"] = round(sw["elapsed_s"] + seconds, 2)
            moved = True
        for timer in self.timers:
            if timer.get("running"):
                left = self.remaining(timer) - seconds
                moved = True
                if left <= 0:  # it rings, then is ready to start again
                    timer.update(running=False, remaining_s=timer["duration_s"])
                    self.desktop.notify(self.name, f"{timer.get('label') or 'Timer'} is done.")
                else:
                    timer["remaining_s"] = round(left, 2)
        if moved:
            self.touch()

    def sync(self) -> None:
        for timer in self.timers:
            timer.setdefault("remaining_s", timer.get("duration_s", 0))

    def open_main(self, rng: random.Random | None = None) -> Window:
        tabs = [k for k in TABS[self.theme_name] if k != "focus"]
        tab = rng.choice(tabs) if rng else tabs[0]
        title = "Clocks" if self.theme_name == "linux" else self.name
        return self.open_window(title, rng=rng, data={"tab": tab})

    def set_tab(self, win: Window, tab: str) -> None:
        win.data["tab"] = tab
        win.invalidate()

    # ---------------------------------------------------------------- actions

    def toggle_alarm(self, i: int) -> None:
        self.alarms[i]["enabled"] = not self.alarms[i].get("enabled", True)
        self.touch()

    def delete(self, collection: list[dict[str, Any]], i: int) -> None:
        if 0 <= i < len(collection):
            del collection[i]
        self.touch()

    def toggle_timer(self, i: int) -> None:
        timer = self.timers[i]
        timer["running"] = not timer.get("running")
        self.touch()

    def reset_timer(self, i: int) -> None:
        timer = self.timers[i]
        timer.update(running=False, remaining_s=timer["duration_s"])
        self.touch()

    def stopwatch_start(self) -> None:
        self.stopwatch["running"] = True
        self.touch()

    def stopwatch_stop(self) -> None:
        self.stopwatch["running"] = False
        self.touch()

    def stopwatch_lap(self) -> None:
        sw = self.stopwatch
        if not sw["running"]:
            return
        done = sum(lap["elapsed_s"] for lap in sw["laps"])
        sw["laps"].append(
            {"number": len(sw["laps"]) + 1, "elapsed_s": round(sw["elapsed_s"] - done, 2)}
        )
        self.touch()

    def stopwatch_reset(self) -> None:
        self.stopwatch.update(running=False, elapsed_s=0.0, laps=[])
        self.touch()

    # ---------------------------------------------------------------- dialogs

    def _form(
        self,
        win: Window,
        title: str,
        size: tuple[int, int],
        values: dict[str, Any],
        fields: Callable[[Window, Rect], list[Widget]],
        ok: tuple[str, str, Callable[[dict[str, Any]], str | None]],
        extra: Sequence[tuple[str, str, Callable[[], None]]] = (),
    ) -> Window:
        """A dialog with fields, Cancel and a primary button; ``ok``'s callback returns an
        error text to keep the dialog open, or None when it is done."""
        return dialogs.open_dialog(
            win,
            title,
            size,
            lambda dlg: forms.form(self, dlg, fields, ok, extra),
            {"values": values},
        )

    def alarm_dialog(self, win: Window, index: int | None = None) -> None:
        """Add an alarm (index None) or edit alarms[index]."""
        w, look = self.words, self.theme_name
        alarm = self.alarms[index] if index is not None else None
        now = int(9 * 60 + 41 + self.clock_s // 60) % 1440
        start = alarm["time"] if alarm else f"{now // 60:02d}:{now % 60:02d}"
        values = {
            "time": time_text(start),
            "label": alarm["label"] if alarm and alarm.get("label") != "Alarm" else "",
            "repeat": list(alarm.get("repeat", [])) if alarm else [],
            "repeat_on": bool(alarm and alarm.get("repeat")),
        }

        def save(v: dict[str, Any]) -> str | None:
            t = parse_time(v["time"])
            if t is None:
                return "Enter a time such as 6:30 AM."
            repeat = (
                [d for d in DAYS if d in v["repeat"]]
                if (look != "windows" or v["repeat_on"])
                else []
            )
            fields = {"time": t, "label": v["label"].strip() or "Alarm", "repeat": repeat}
            if alarm is None:
                self.alarms.append({**fields, "enabled": True})
            elif alarm in self.alarms:
                alarm.update(fields)
            return None

        extra = []
        if index is not None:
            extra.append(("alarm.delete", w["delete_alarm"], lambda: self._delete_alarm(alarm)))
        title = w["edit_alarm"] if alarm else w["new_alarm"]
        ok_label = w["save_edit"] if alarm else w["save_alarm"]
        dlg = self._form(
            win,
            title,
            (520, 270),
            values,
            lambda dlg, c: forms.alarm_fields(w, look, dlg, c),
            ("alarm.save", ok_label, save),
            extra,
        )
        dlg.focus_id = "alarm.time"
        dlg.ui["alarm.time"] = {"caret": len(values["time"]), "anchor": 0}  # selected

    def _delete_alarm(self, alarm: dict[str, Any] | None) -> None:
        if alarm in self.alarms:
            self.alarms.remove(alarm)

    def timer_dialog(self, win: Window) -> None:
        w, look = self.words, self.theme_name
        values = {"hours": "0", "minutes": "5", "seconds": "0", "label": ""}

        def save(v: dict[str, Any]) -> str | None:
            try:
                total = (
                    int(v["hours"] or 0) * 3600
                    + int(v["minutes"] or 0) * 60
                    + int(v["seconds"] or 0)
                )
            except ValueError:
                return "Hours, minutes and seconds are whole numbers."
            if total <= 0:
                return "Set a duration longer than zero."
            self.timers.append(
                {
                    "duration_s": total,
                    "label": v["label"].strip() or "Timer",
                    "running": look == "macos",  # macOS starts the new timer; the others add it
                    "remaining_s": total,
                }
            )
            return None

        dlg = self._form(
            win,
            w["new_timer"],
            (420, 230),
            values,
            lambda dlg, c: forms.timer_fields(w, dlg, c),
            ("timer.save", w["save_timer"], save),
        )
        dlg.focus_id = "timer.minutes"
        dlg.ui["timer.minutes"] = {"caret": 1, "anchor": 0}

    def city_dialog(self, win: Window) -> None:
        w = self.words

        def add(v: dict[str, Any]) -> str | None:
            if not v.get("selected"):
                return "Choose a city from the list."
            self.world_clocks.append({"city": v["selected"]})
            return None

        dlg = self._form(
            win,
            w["add_city"],
            (460, 420),
            {"query": "", "selected": None},
            lambda dlg, c: forms.city_fields(w, self.world_clocks, dlg, c),
            ("city.add", w["add"], add),
        )
        dlg.focus_id = "city.search"

    # ---------------------------------------------------------------- menus

    def menus(self, win: Window) -> list[Menu]:
        return pages.menus(self, win)

    def new_from_menu(self, win: Window, tab: str) -> None:
        self.set_tab(win, tab)
        (self.alarm_dialog if tab == "alarms" else self.timer_dialog)(win)

    def add_pressed(self, win: Window) -> None:
        tab = win.data.get("tab")
        if tab == "alarms":
            self.alarm_dialog(win)
        elif tab == "timers":
            self.timer_dialog(win)
        elif tab == "world":
            self.city_dialog(win)

    # ---------------------------------------------------------------- view

    def build(self, win: Window) -> Widget:
        return pages.main_window(self, win)
