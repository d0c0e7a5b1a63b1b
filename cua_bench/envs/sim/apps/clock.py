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
"""

from __future__ import annotations

import random
from collections.abc import Callable, Iterator
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps._clock_data import (
    CITIES,
    CITY_INFO,
    DAY_ORDER,
    DAY_SHORT,
    DAYS,
    SEED_ALARMS,
    SEED_CITIES,
    SEED_REPEATS,
    SEED_TIMERS,
    TABS,
    WORDS,
    city_time,
    duration_text,
    fold,
    parse_time,
    repeat_text,
    stopwatch_text,
    time_text,
)
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.oracle import Driver, OracleError
from cua_bench.envs.sim.paint import rounded
from cua_bench.envs.sim.text import draw_text, line_height, text_width
from cua_bench.envs.sim.widgets import (
    Button,
    Checkbox,
    Label,
    ListView,
    Menu,
    MenuItem,
    Panel,
    Row,
    Tabs,
    TextField,
    Toggle,
    Widget,
)
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action, Task

CARD_H = 64


# ---------------------------------------------------------------- widgets


class Card(Panel):
    """One alarm, timer or city: a click and a right-click menu of its own."""

    def __init__(
        self,
        id: str,
        rect: Rect,
        children: list[Widget],
        *,
        on_click: Callable[[], None] | None = None,
        context: Callable[[], list[MenuItem]] | None = None,
        **kw: Any,
    ) -> None:
        super().__init__(id, rect, children, **kw)
        self.action, self.context = on_click, context

    def on_click(self, x: float, y: float, win: Window) -> bool:
        if self.action:
            self.action()
            return True
        return False

    def context_items(self, x: float, y: float, win: Window) -> list[MenuItem] | None:
        return self.context() if self.context else None


class CardList(Panel):
    """A column of cards that scrolls with the wheel (only the cards in view exist)."""

    def __init__(
        self,
        id: str,
        rect: Rect,
        count: int,
        make: Callable[[int, Rect], Widget],
        win: Window,
        *,
        empty_text: str = "",
    ) -> None:
        self.count, self.per_page = count, max(1, rect.h // (CARD_H + 8))
        top = min(win.ui.get(id, {}).get("scroll", 0), max(0, count - self.per_page))
        cards = [
            make(i, Rect(rect.x, rect.y + (i - top) * (CARD_H + 8), rect.w, CARD_H))
            for i in range(top, min(count, top + self.per_page))
        ]
        if not count and empty_text:
            cards.append(
                Label(
                    f"{id}.empty",
                    Rect(rect.x, rect.y + 40, rect.w, 30),
                    empty_text,
                    color=(120, 120, 128),
                    align="center",
                )
            )
        super().__init__(id, rect, cards)

    def on_scroll(self, direction: str, amount: int, win: Window) -> bool:
        st = win.ui.setdefault(self.id, {})
        limit = max(0, self.count - self.per_page)
        step = 1 if direction == "down" else -1 if direction == "up" else 0
        st["scroll"] = min(limit, max(0, st.get("scroll", 0) + step * max(1, amount // 3)))
        return True


class DayChip(Widget):
    """A weekday button of the alarm editor; highlighted when the alarm repeats that day."""

    def __init__(self, id: str, rect: Rect, label: str, on: bool, action: Callable[[], None]):
        super().__init__(id, rect)
        self.label, self.on, self.action = label, on, action

    def draw_self(self, img: Any, win: Window) -> None:
        from PIL import ImageDraw

        t = win.theme
        fill = t.color("accent") if self.on else t.color("button")
        fg = t.color("accent_text") if self.on else t.color("text")
        rounded(
            ImageDraw.Draw(img),
            self.rect.inset(2).box(),
            radius=self.rect.h // 2,
            fill=fill,
            outline=t.color("button_border"),
        )
        size = 12
        x = self.rect.x + (self.rect.w - text_width(self.label, size)) // 2
        draw_text(
            img, (x, self.rect.y + (self.rect.h - line_height(size)) // 2), self.label, fg, size
        )

    def on_click(self, x: float, y: float, win: Window) -> bool:
        self.action()
        return True


# ---------------------------------------------------------------- the app


class ClockApp(App):
    app_id = "clock"
    icon_color = (40, 40, 46)
    icon_glyph = "◷"
    default_size = (780, 540)
    near_misses = ("skip_commit", "wrong_place")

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
        extra: list[tuple[str, str, Callable[[], None]]] = (),
    ) -> Window:
        """A dialog with fields, Cancel and a primary button; ``ok``'s callback returns an
        error text to keep the dialog open, or None when it is done."""
        ok_id, ok_label, ok_fn = ok

        def view(dlg: Window) -> Widget:
            c = dlg.content()
            v = dlg.data["values"]

            def submit() -> None:
                error = ok_fn(v)
                if error:
                    dlg.data["error"] = error
                    dlg.invalidate()
                else:
                    dialogs.close_dialog(dlg)
                    self.touch()

            def cancel() -> None:
                dialogs.close_dialog(dlg)

            dlg.data["submit"], dlg.data["cancel"] = submit, cancel
            widgets = fields(dlg, c)
            for w in widgets:
                if isinstance(w, TextField):
                    w.on_submit = submit
            if dlg.data.get("error"):
                widgets.append(
                    Label(
                        "form.error",
                        Rect(20, c.bottom - 78, c.w - 40, 22),
                        dlg.data["error"],
                        color=(200, 40, 40),
                        size=12,
                    )
                )
            x = 20
            for bid, label, fn in extra:

                def press(fn: Callable[[], None] = fn) -> None:
                    dialogs.close_dialog(dlg)
                    fn()
                    self.touch()

                widgets.append(Button(bid, Rect(x, c.bottom - 46, 130, 30), label, press))
                x += 140
            labels = self.desktop.theme.labels
            widgets.append(
                Button(
                    ok_id.replace("save", "cancel").replace("add", "cancel"),
                    Rect(c.w - 224, c.bottom - 46, 98, 30),
                    labels["cancel"],
                    cancel,
                )
            )
            widgets.append(
                Button(
                    ok_id, Rect(c.w - 118, c.bottom - 46, 98, 30), ok_label, submit, primary=True
                )
            )
            return Panel("form", c, widgets)

        return dialogs.open_dialog(win, title, size, view, {"values": values})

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

        def fields(dlg: Window, c: Rect) -> list[Widget]:
            v = dlg.data["values"]
            out: list[Widget] = [
                Label("alarm.time_label", Rect(20, c.y + 16, 110, 28), "Time"),
                TextField(
                    "alarm.time",
                    Rect(140, c.y + 16, 160, 28),
                    v["time"],
                    lambda t: v.__setitem__("time", t),
                ),
                Label("alarm.label_label", Rect(20, c.y + 56, 110, 28), w["label"]),
                TextField(
                    "alarm.label",
                    Rect(140, c.y + 56, c.w - 160, 28),
                    v["label"],
                    lambda t: v.__setitem__("label", t),
                    placeholder="Alarm",
                ),
            ]
            y = c.y + 100
            if look == "windows":
                out.append(
                    Checkbox(
                        "alarm.repeat_on",
                        Rect(20, y, 200, 28),
                        w["repeat"],
                        v["repeat_on"],
                        lambda on: self._repeat_on(dlg, on),
                    )
                )
                y += 36
            else:
                out.append(Label("alarm.repeat_label", Rect(20, y, 110, 28), w["repeat"]))
            if look != "windows" or v["repeat_on"]:
                x0 = 20 if look == "windows" else 140
                for i, day in enumerate(DAY_ORDER[look]):
                    out.append(
                        DayChip(
                            f"alarm.day.{day}",
                            Rect(x0 + i * 50, y, 46, 28),
                            day[: DAY_SHORT[look]],
                            day in v["repeat"],
                            lambda day=day: self._toggle_day(dlg, day),
                        )
                    )
            if look != "windows":  # the summary macOS shows on its Repeat row ("Never")
                summary = repeat_text(v["repeat"], look)
                out.append(
                    Label(
                        "alarm.repeat_summary",
                        Rect(140, y + 32, 300, 22),
                        summary,
                        color=(110, 110, 118),
                        size=12,
                    )
                )
            return out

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
            win, title, (520, 270), values, fields, ("alarm.save", ok_label, save), extra
        )
        dlg.focus_id = "alarm.time"
        dlg.ui["alarm.time"] = {"caret": len(values["time"]), "anchor": 0}  # selected

    def _repeat_on(self, dlg: Window, on: bool) -> None:
        dlg.data["values"]["repeat_on"] = on
        dlg.invalidate()

    def _toggle_day(self, dlg: Window, day: str) -> None:
        days = dlg.data["values"]["repeat"]
        if day in days:
            days.remove(day)
        else:
            days.append(day)
        dlg.invalidate()

    def _delete_alarm(self, alarm: dict[str, Any] | None) -> None:
        if alarm in self.alarms:
            self.alarms.remove(alarm)

    def timer_dialog(self, win: Window) -> None:
        w, look = self.words, self.theme_name
        values = {"hours": "0", "minutes": "5", "seconds": "0", "label": ""}

        def fields(dlg: Window, c: Rect) -> list[Widget]:
            v = dlg.data["values"]
            out: list[Widget] = []
            for i, (key, name) in enumerate(
                (("hours", "Hours"), ("minutes", "Minutes"), ("seconds", "Seconds"))
            ):
                x = 20 + i * 120
                out.append(Label(f"timer.{key}_label", Rect(x, c.y + 12, 100, 22), name, size=12))
                out.append(
                    TextField(
                        f"timer.{key}",
                        Rect(x, c.y + 36, 100, 30),
                        v[key],
                        lambda t, key=key: v.__setitem__(key, t),
                    )
                )
            out.append(Label("timer.label_label", Rect(20, c.y + 82, 110, 28), w["timer_label"]))
            out.append(
                TextField(
                    "timer.label",
                    Rect(140, c.y + 82, c.w - 160, 28),
                    v["label"],
                    lambda t: v.__setitem__("label", t),
                    placeholder="Timer",
                )
            )
            return out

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
            win, w["new_timer"], (420, 230), values, fields, ("timer.save", w["save_timer"], save)
        )
        dlg.focus_id = "timer.minutes"
        dlg.ui["timer.minutes"] = {"caret": 1, "anchor": 0}

    def city_dialog(self, win: Window) -> None:
        w = self.words

        def matches(query: str) -> list[str]:
            q = fold(query.strip())
            taken = {c["city"] for c in self.world_clocks}
            names = [c for c, _, _ in CITIES if c not in taken]
            if not q:
                return names
            first = [c for c in names if fold(c).startswith(q)]
            rest = [c for c in names if c not in first and q in fold(f"{c} {CITY_INFO[c][0]}")]
            return first + rest

        def fields(dlg: Window, c: Rect) -> list[Widget]:
            v = dlg.data["values"]
            found = matches(v["query"])
            if v.get("selected") not in found:
                v["selected"] = None

            def search(t: str) -> None:
                v["query"] = t
                dlg.invalidate()

            def activate(key: str) -> None:
                v["selected"] = key
                dlg.data["submit"]()

            rows = [Row(city, [f"{city}, {CITY_INFO[city][0]}"]) for city in found]
            return [
                TextField(
                    "city.search",
                    Rect(20, c.y + 14, c.w - 40, 28),
                    v["query"],
                    search,
                    placeholder=w["search"],
                ),
                ListView(
                    "city.results",
                    Rect(20, c.y + 52, c.w - 40, c.h - 140),
                    rows,
                    selected=v.get("selected"),
                    on_select=lambda k: v.__setitem__("selected", k),
                    on_activate=activate,
                    empty_text="No matching city",
                ),
            ]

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
            fields,
            ("city.add", w["add"], add),
        )
        dlg.focus_id = "city.search"

    # ---------------------------------------------------------------- menus

    def menus(self, win: Window) -> list[Menu]:
        if win.is_dialog or self.theme_name == "windows":
            return []  # Windows Clock has no menus: its pages are in the navigation list
        tabs = [k for k in TABS[self.theme_name] if k != "focus"]
        if self.theme_name == "macos":
            view = [
                MenuItem(
                    TABS["macos"][k],
                    action=lambda k=k: self.set_tab(win, k),
                    shortcut=("mod", str(i + 1)),
                    checked=win.data.get("tab") == k,
                )
                for i, k in enumerate(tabs)
            ]
            file = [
                MenuItem(
                    "New Alarm",
                    action=lambda: self._new_from_menu(win, "alarms"),
                    shortcut=("mod", "n"),
                ),
                MenuItem("New Timer", action=lambda: self._new_from_menu(win, "timers")),
            ]
            return [Menu("File", file), Menu("View", view)]
        return [
            Menu(
                "Clocks",
                [
                    MenuItem("Keyboard Shortcuts", enabled=False),
                    MenuItem("About Clocks", enabled=False),
                ],
            )
        ]

    def _new_from_menu(self, win: Window, tab: str) -> None:
        self.set_tab(win, tab)
        (self.alarm_dialog if tab == "alarms" else self.timer_dialog)(win)

    def _add_pressed(self, win: Window) -> None:
        tab = win.data.get("tab")
        if tab == "alarms":
            self.alarm_dialog(win)
        elif tab == "timers":
            self.timer_dialog(win)
        elif tab == "world":
            self.city_dialog(win)

    # ---------------------------------------------------------------- view

    def build(self, win: Window) -> Widget:
        c = win.content()
        look = self.theme_name
        tab = win.data.get("tab", "alarms")
        children: list[Widget] = []
        if look == "windows":
            nav = [Row(k, [label]) for k, label in TABS["windows"].items()]
            children.append(
                ListView(
                    "clock.nav",
                    Rect(c.x, c.y, 190, c.h),
                    nav,
                    selected=tab,
                    on_select=lambda k: self.set_tab(win, k),
                    row_height=40,
                )
            )
            body = Rect(c.x + 198, c.y + 8, c.w - 210, c.h - 16)
            children.append(
                Label(
                    "clock.page_title",
                    Rect(body.x, body.y, 300, 32),
                    TABS["windows"][tab],
                    bold=True,
                    size=20,
                )
            )
            if tab in ("alarms", "timers", "world"):
                children.append(
                    Button(
                        "clock.add",
                        Rect(c.right - 60, c.bottom - 56, 44, 40),
                        "+",
                        lambda: self._add_pressed(win),
                        primary=True,
                    )
                )
            body = Rect(body.x, body.y + 44, body.w, body.h - 104)
        else:
            labels = TABS[look]
            children.append(
                Tabs(
                    "clock.tabs",
                    Rect(c.x + 60, c.y + 8, c.w - 120, 30),
                    list(labels.values()),
                    labels[tab],
                    lambda lbl: self.set_tab(win, next(k for k, v in labels.items() if v == lbl)),
                )
            )
            if tab in ("alarms", "timers", "world"):
                x = c.x + 12 if look == "linux" else c.right - 48
                children.append(
                    Button(
                        "clock.add", Rect(x, c.y + 8, 36, 30), "+", lambda: self._add_pressed(win)
                    )
                )
            body = Rect(c.x + 24, c.y + 54, c.w - 48, c.h - 66)
        page = {
            "alarms": self._alarms_page,
            "timers": self._timers_page,
            "world": self._world_page,
            "stopwatch": self._stopwatch_page,
            "focus": self._focus_page,
        }[tab]
        children += page(win, body)
        return Panel("clock", c, children)

    def _card_text(self, i: int, r: Rect, title: str, subtitle: str, prefix: str) -> list[Widget]:
        return [
            Label(f"{prefix}.{i}.title", Rect(r.x + 16, r.y + 6, r.w - 200, 32), title, size=22),
            Label(
                f"{prefix}.{i}.subtitle",
                Rect(r.x + 16, r.y + 38, r.w - 200, 20),
                subtitle,
                color=(110, 110, 118),
                size=12,
            ),
        ]

    def _alarms_page(self, win: Window, body: Rect) -> list[Widget]:
        order = sorted(range(len(self.alarms)), key=lambda i: self.alarms[i]["time"])
        look = self.theme_name

        def card(pos: int, r: Rect) -> Widget:
            i = order[pos]
            alarm = self.alarms[i]
            label = alarm.get("label") or "Alarm"
            subtitle = f"{label}, {repeat_text(alarm.get('repeat', []), look)}"
            kids = self._card_text(i, r, time_text(alarm["time"]), subtitle, "alarm")
            kids.append(
                Toggle(
                    f"alarm.{i}.switch",
                    Rect(r.right - 70, r.y + 18, 50, 28),
                    "",
                    bool(alarm.get("enabled", True)),
                    lambda on, i=i: self.toggle_alarm(i),
                )
            )
            if look == "linux":
                kids.append(
                    Button(
                        f"alarm.{i}.delete",
                        Rect(r.right - 120, r.y + 18, 36, 28),
                        "×",
                        lambda i=i: self.delete(self.alarms, i),
                    )
                )
            return Card(
                f"alarm.{i}",
                r,
                kids,
                color=(255, 255, 255),
                border=(220, 220, 224),
                radius=8,
                on_click=lambda i=i: self.alarm_dialog(win, i),
                context=lambda i=i: [
                    MenuItem("Edit", action=lambda: self.alarm_dialog(win, i)),
                    MenuItem("Delete", action=lambda: self.delete(self.alarms, i)),
                ],
            )

        return [CardList("alarm.list", body, len(order), card, win, empty_text="No alarms")]

    def _timers_page(self, win: Window, body: Rect) -> list[Widget]:
        w, look = self.words, self.theme_name

        def card(i: int, r: Rect) -> Widget:
            timer = self.timers[i]
            left = self.remaining(timer)
            running = bool(timer.get("running"))
            label = timer.get("label") or "Timer"
            minutes = timer["duration_s"] / 60
            subtitle = (
                f"{label} · {minutes:g} min"
                if minutes < 60
                else (f"{label} · {duration_text(timer['duration_s'])}")
            )
            kids = self._card_text(i, r, duration_text(left), subtitle, "timer")
            paused = not running and left < timer["duration_s"]
            toggle = w["pause"] if running else w["resume"] if paused else w["start"]
            kids.append(
                Button(
                    f"timer.{i}.toggle",
                    Rect(r.right - 190, r.y + 16, 80, 32),
                    toggle,
                    lambda i=i: self.toggle_timer(i),
                    primary=not running,
                )
            )
            kids.append(
                Button(
                    f"timer.{i}.reset",
                    Rect(r.right - 102, r.y + 16, 44, 32),
                    "↺",
                    lambda i=i: self.reset_timer(i),
                )
            )
            if look != "windows":  # macOS's cancel and GNOME's delete buttons
                kids.append(
                    Button(
                        f"timer.{i}.delete",
                        Rect(r.right - 50, r.y + 16, 36, 32),
                        "×",
                        lambda i=i: self.delete(self.timers, i),
                    )
                )
            return Card(
                f"timer.{i}",
                r,
                kids,
                color=(255, 255, 255),
                border=(220, 220, 224),
                radius=8,
                context=lambda i=i: [
                    MenuItem("Delete", action=lambda: self.delete(self.timers, i))
                ],
            )

        return [CardList("timer.list", body, len(self.timers), card, win, empty_text="No timers")]

    def _world_page(self, win: Window, body: Rect) -> list[Widget]:
        look = self.theme_name

        def card(i: int, r: Rect) -> Widget:
            city = self.world_clocks[i]["city"]
            shown, offset = city_time(city, self.clock_s)
            country = CITY_INFO.get(city, ("",))[0]
            title = city if look != "linux" else f"{city}, {country}"
            kids = self._card_text(i, r, title, offset, "world")
            kids.append(
                Label(
                    f"world.{i}.time",
                    Rect(r.right - 250, r.y + 16, 130, 32),
                    shown,
                    size=20,
                    align="right",
                )
            )
            if look == "linux":
                kids.append(
                    Button(
                        f"world.{i}.delete",
                        Rect(r.right - 60, r.y + 18, 36, 28),
                        "×",
                        lambda i=i: self.delete(self.world_clocks, i),
                    )
                )
            return Card(
                f"world.{i}",
                r,
                kids,
                color=(255, 255, 255),
                border=(220, 220, 224),
                radius=8,
                context=lambda i=i: [
                    MenuItem("Delete", action=lambda: self.delete(self.world_clocks, i))
                ],
            )

        return [
            CardList(
                "world.list", body, len(self.world_clocks), card, win, empty_text="No world clocks"
            )
        ]

    def _stopwatch_page(self, win: Window, body: Rect) -> list[Widget]:
        sw, w, look = self.stopwatch, self.words, self.theme_name
        running, elapsed = sw["running"], sw["elapsed_s"]
        out: list[Widget] = [
            Label(
                "stopwatch.time",
                Rect(body.x, body.y + 10, body.w, 70),
                stopwatch_text(elapsed),
                size=48,
                align="center",
            ),
        ]
        y, cx = body.y + 96, body.x + body.w // 2

        def button(
            id: str, label: str, fn: Callable[[], None], x: int, *, primary=False, enabled=True
        ) -> None:
            out.append(Button(id, Rect(x, y, 110, 36), label, fn, primary=primary, enabled=enabled))

        if look == "macos":
            if running or elapsed == 0:
                button("stopwatch.lap", "Lap", self.stopwatch_lap, cx - 120, enabled=running)
            else:
                button("stopwatch.reset", w["reset"], self.stopwatch_reset, cx - 120)
            if running:
                button("stopwatch.stop", w["stop"], self.stopwatch_stop, cx + 10)
            else:
                button("stopwatch.start", w["start"], self.stopwatch_start, cx + 10, primary=True)
        elif look == "windows":
            if running:
                button("stopwatch.stop", w["stop"], self.stopwatch_stop, cx - 175)
            else:
                button("stopwatch.start", w["start"], self.stopwatch_start, cx - 175, primary=True)
            button("stopwatch.lap", "Lap", self.stopwatch_lap, cx - 55, enabled=running)
            button(
                "stopwatch.reset", w["reset"], self.stopwatch_reset, cx + 65, enabled=elapsed > 0
            )
        else:
            if running:
                button("stopwatch.stop", w["stop"], self.stopwatch_stop, cx - 120)
                button("stopwatch.lap", "Lap", self.stopwatch_lap, cx + 10)
            elif elapsed == 0:
                button("stopwatch.start", w["start"], self.stopwatch_start, cx - 55, primary=True)
            else:
                button("stopwatch.start", w["resume"], self.stopwatch_start, cx - 120, primary=True)
                button("stopwatch.reset", w["reset"], self.stopwatch_reset, cx + 10)
        rows = [
            Row(str(lap["number"]), [f"Lap {lap['number']}", stopwatch_text(lap["elapsed_s"])])
            for lap in reversed(sw["laps"])
        ]
        out.append(
            ListView(
                "stopwatch.laps",
                Rect(body.x + 40, y + 56, body.w - 80, body.bottom - y - 60),
                rows,
                columns=[("Lap", 200), ("Time", 200)],
            )
        )
        return out

    def _focus_page(self, win: Window, body: Rect) -> list[Widget]:
        return [
            Label(
                "focus.title",
                Rect(body.x, body.y + 20, body.w, 30),
                "Get ready to focus",
                size=18,
                align="center",
            ),
            Label(
                "focus.hint",
                Rect(body.x, body.y + 56, body.w, 24),
                "Focus sessions block distractions for a set time.",
                align="center",
                color=(110, 110, 118),
            ),
            Button(
                "focus.start",
                Rect(body.x + body.w // 2 - 90, body.y + 100, 180, 36),
                "Start focus session",
                lambda: None,
                enabled=False,
            ),
        ]

    # ---------------------------------------------------------------- oracle

    def oracle(self, task: Task, d: Driver) -> Iterator[Action]:
        p, tid = task.params, task.template_id
        wrong = d.mistake == "wrong_place"
        steps: dict[str, Callable[[], Iterator[Action]]] = {
            "one_time_alarm": lambda: self._new_alarm(
                d, p["alarm"]["text"], p["alarm"]["label"], []
            ),
            "repeating_alarm": lambda: self._new_alarm(d, p["t"]["text"], "", p["pattern"]["days"]),
            "weekly_reminder_alarm": lambda: self._new_alarm(
                d, p["chore"]["time"]["text"], p["chore"]["label"], [p["day"]]
            ),
            "turn_off_alarm": lambda: self._switch_alarm(d, p["alarm"]),
            "turn_alarm_back_on": lambda: self._switch_alarm(d, p["alarm"]),
            "delete_alarm": lambda: self._delete_alarm_task(d, p["alarm"], p["keep"]),
            "move_alarm_time": lambda: self._edit_alarm(
                d, p["alarm"]["h24"], p["alarm"]["label"], time=p["new"]["text"]
            ),
            "rename_alarm": lambda: self._edit_alarm(d, p["t"]["h24"], "Alarm", label=p["label"]),
            "alarm_every_day": lambda: self._edit_alarm(
                d, p["alarm"]["h24"], p["alarm"]["label"], days=list(DAYS)
            ),
            "quick_timer": lambda: self._new_timer(d, p["minutes"], ""),
            "named_cooking_timer": lambda: self._new_timer(
                d, p["job"]["minutes"], p["job"]["label"]
            ),
            "pause_timer": lambda: self._pause_timer(d, p["job"]["label"]),
            "delete_timer": lambda: self._delete_timer(d, p["job"]["label"], p["other"]["label"]),
            "add_world_clock": lambda: self._add_cities(d, [p["city"]["name"]]),
            "add_two_world_clocks": lambda: self._add_cities(d, [p["a"]["name"], p["b"]["name"]]),
            "remove_world_clock": lambda: self._remove_city(
                d, p["city"]["name"], p["keep"]["name"]
            ),
            "stopwatch_laps": lambda: self._laps(d, int(p["laps"])),
            "reset_stopwatch": lambda: self._reset_stopwatch(d),
        }
        if tid not in steps:
            raise OracleError(f"clock has no oracle for template {tid!r}")
        if wrong and tid not in self.WRONG_PLACE:
            d.mistake = "skip_commit"  # no other place for this change: leave it unconfirmed
        yield from steps[tid]()
        yield d.finish()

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

    # -- navigation

    def _front(self, d: Driver, tab: str) -> Iterator[Action]:
        """The Clock window in front on ``tab``, with no dialog left open."""
        for dlg in [w for w in self.desktop.windows_of(self.app_id) if w.is_dialog]:
            yield from d.focus(dlg)
            yield d.keys("escape")
        yield from d.open_app(self.app_id)
        win = self._win()
        if win.data.get("tab") != tab:
            if self.theme_name == "windows":
                yield from d.select_row(win, "clock.nav", tab)
            else:
                tabs = d.widget(win, "clock.tabs")
                label = TABS[self.theme_name][tab]
                rect = next((r for lbl, r in tabs.tab_rects() if lbl == label), None)
                if rect is None:
                    raise OracleError(f"no tab {label!r}")
                yield d.click_at(*d.visible_point(win, rect, "clock.tabs"))

    def _win(self) -> Window:
        wins = self.main_windows()
        if not wins:
            raise OracleError("the Clock window is not open")
        return wins[-1]

    def _reveal(self, d: Driver, list_id: str, card_id: str, pos: int) -> Iterator[Action]:
        """Scroll a card list until the card is in view."""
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

    def _context(self, d: Driver, card_id: str, label: str) -> Iterator[Action]:
        win = self._win()
        x, y = d.visible_point(win, d.local_rect(win, card_id).inset(20, 8), card_id)
        yield d.click_at(x, y, "right_click")
        popup = self.desktop.popup
        if popup is None:
            raise OracleError(f"no context menu on {card_id}")
        item = next((r for it, r in popup.item_rects() if it.label == label), None)
        if item is None:
            raise OracleError(f"no {label!r} in the context menu of {card_id}")
        yield d.click_at(*item.center)

    def _alarm_index(self, h24: str, label: str | None = None) -> int:
        for i, a in enumerate(self.alarms):
            if a["time"] == h24 and (label is None or a.get("label") == label):
                return i
        raise OracleError(f"no alarm at {h24} {label or ''}")

    def _show_alarm(self, d: Driver, i: int) -> Iterator[Action]:
        order = sorted(range(len(self.alarms)), key=lambda k: self.alarms[k]["time"])
        yield from self._reveal(d, "alarm.list", f"alarm.{i}", order.index(i))

    def _neighbour(self, items: list[Any], i: int) -> int | None:
        """Another item for the 'wrong_place' near miss (None when there is none)."""
        return next((k for k in range(len(items)) if k != i), None)

    # -- alarms

    def _new_alarm(self, d: Driver, time: str, label: str, days: list[str]) -> Iterator[Action]:
        yield from self._front(d, "alarms")
        win = self._win()
        yield d.click(win, "clock.add")
        yield from self._fill_alarm(d, time=time, label=label, days=days, fresh=True)

    def _fill_alarm(
        self,
        d: Driver,
        *,
        time: str | None = None,
        label: str | None = None,
        days: list[str] | None = None,
        fresh: bool = False,
    ) -> Iterator[Action]:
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
            if self.theme_name == "windows" and bool(days) != v["repeat_on"]:
                yield d.click(dlg, "alarm.repeat_on")
            if days or self.theme_name != "windows":
                for day in DAY_ORDER[self.theme_name]:
                    if (day in days) != (day in v["repeat"]):
                        yield d.click(dlg, f"alarm.day.{day}")
        yield d.click(dlg, "alarm.cancel" if d.mistake == "skip_commit" else "alarm.save")

    def _edit_alarm(self, d: Driver, h24: str, current: str, **change: Any) -> Iterator[Action]:
        yield from self._front(d, "alarms")
        i = self._alarm_index(h24, current)
        if d.mistake == "wrong_place":  # a second alarm instead of editing this one
            a = self.alarms[i]
            days = change.get("days", a.get("repeat", []))
            win = self._win()
            yield d.click(win, "clock.add")
            yield from self._fill_alarm(
                d,
                time=change.get("time", time_text(a["time"])),
                label=change.get("label", a.get("label")),
                days=days,
                fresh=True,
            )
            return
        yield from self._show_alarm(d, i)
        yield d.click(self._win(), f"alarm.{i}.title")
        yield from self._fill_alarm(d, **change)

    def _switch_alarm(self, d: Driver, alarm: dict[str, Any]) -> Iterator[Action]:
        yield from self._front(d, "alarms")
        i = self._alarm_index(alarm["h24"], alarm["label"])
        if d.mistake == "wrong_place":
            other = self._neighbour(self.alarms, i)
            i = i if other is None else other
            d.mistake = "skip_commit" if other is None else d.mistake
        yield from self._show_alarm(d, i)
        win = self._win()
        if d.mistake == "skip_commit":  # opened the alarm, then cancelled its editor
            yield d.click(win, f"alarm.{i}.title")
            yield d.click(d.dialog(win), "alarm.cancel")
            return
        yield d.click(win, f"alarm.{i}.switch")

    def _delete_alarm_task(
        self, d: Driver, alarm: dict[str, Any], keep: dict[str, Any]
    ) -> Iterator[Action]:
        yield from self._front(d, "alarms")
        i = self._alarm_index(alarm["h24"], alarm["label"])
        if d.mistake == "wrong_place":
            i = self._alarm_index(keep["h24"])
        yield from self._show_alarm(d, i)
        win = self._win()
        if self.theme_name == "linux" and d.mistake != "skip_commit":
            yield d.click(win, f"alarm.{i}.delete")
            return
        if self.theme_name == "windows" and d.mistake != "skip_commit":
            yield from self._context(d, f"alarm.{i}", "Delete")
            return
        yield d.click(win, f"alarm.{i}.title")  # macOS: Delete Alarm in the editor
        dlg = d.dialog(win)
        yield d.click(dlg, "alarm.cancel" if d.mistake == "skip_commit" else "alarm.delete")

    # -- timers

    def _timer_index(self, label: str) -> int:
        for i, t in enumerate(self.timers):
            if t.get("label") == label:
                return i
        raise OracleError(f"no timer {label!r}")

    def _new_timer(self, d: Driver, minutes: int, label: str) -> Iterator[Action]:
        yield from self._front(d, "timers")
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
        if d.mistake == "skip_commit" and self.theme_name == "macos":
            yield d.click(dlg, "timer.cancel")  # the sheet's Start is the commit
            return
        yield d.click(dlg, "timer.save")
        if self.theme_name == "macos" or d.mistake == "skip_commit":
            return  # Windows / GNOME: added, but never started
        i = len(self.timers) - 1
        yield from self._reveal(d, "timer.list", f"timer.{i}", i)
        yield d.click(self._win(), f"timer.{i}.toggle")

    def _pause_timer(self, d: Driver, label: str) -> Iterator[Action]:
        yield from self._front(d, "timers")
        i = self._timer_index(label)
        if d.mistake == "wrong_place":  # the other timer's button (or none, if it is alone)
            other = self._neighbour(self.timers, i)
            i = i if other is None else other
            d.mistake = "skip_commit" if other is None else d.mistake
        yield from self._reveal(d, "timer.list", f"timer.{i}", i)
        if d.mistake != "skip_commit":
            yield d.click(self._win(), f"timer.{i}.toggle")

    def _delete_timer(self, d: Driver, label: str, other: str) -> Iterator[Action]:
        yield from self._front(d, "timers")
        i = self._timer_index(other if d.mistake == "wrong_place" else label)
        yield from self._reveal(d, "timer.list", f"timer.{i}", i)
        if d.mistake == "skip_commit":
            return
        if self.theme_name == "windows":
            yield from self._context(d, f"timer.{i}", "Delete")
        else:
            yield d.click(self._win(), f"timer.{i}.delete")

    # -- world clocks

    def _add_cities(self, d: Driver, cities: list[str]) -> Iterator[Action]:
        yield from self._front(d, "world")
        for n, city in enumerate(cities):
            if any(c["city"] == city for c in self.world_clocks):
                continue
            win = self._win()
            yield d.click(win, "clock.add")
            dlg = d.dialog(win)
            yield d.type(city)
            yield from d.select_row(dlg, "city.results", city)
            last = n == len(cities) - 1
            skip = d.mistake == "skip_commit" and last
            yield d.click(dlg, "city.cancel" if skip else "city.add")

    def _remove_city(self, d: Driver, city: str, keep: str) -> Iterator[Action]:
        yield from self._front(d, "world")
        target = keep if d.mistake == "wrong_place" else city
        i = next((k for k, c in enumerate(self.world_clocks) if c["city"] == target), None)
        if i is None:
            raise OracleError(f"no world clock {target!r}")
        yield from self._reveal(d, "world.list", f"world.{i}", i)
        if d.mistake == "skip_commit":
            return
        if self.theme_name == "linux":
            yield d.click(self._win(), f"world.{i}.delete")
        else:
            yield from self._context(d, f"world.{i}", "Delete")

    # -- stopwatch

    def _laps(self, d: Driver, laps: int) -> Iterator[Action]:
        yield from self._front(d, "stopwatch")
        win = self._win()
        sw = self.stopwatch
        if sw["laps"] or (sw["elapsed_s"] and not sw["running"]):
            if sw["running"]:
                yield d.click(win, "stopwatch.stop")
            yield d.click(win, "stopwatch.reset")
        if not sw["running"]:
            yield d.click(win, "stopwatch.start")
        for _ in range(laps):  # each click takes a second of simulated time
            yield d.click(win, "stopwatch.lap")
        if d.mistake != "skip_commit":
            yield d.click(win, "stopwatch.stop")

    def _reset_stopwatch(self, d: Driver) -> Iterator[Action]:
        yield from self._front(d, "stopwatch")
        win = self._win()
        if self.stopwatch["running"]:
            yield d.click(win, "stopwatch.stop")
        if d.mistake != "skip_commit":
            yield d.click(win, "stopwatch.reset")
