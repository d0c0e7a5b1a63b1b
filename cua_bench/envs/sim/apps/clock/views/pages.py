"""What the Clock window draws: its pages (alarms, timers, world clocks, stopwatch,
Windows' focus sessions) as cards built from state, the tabs or navigation list, and the
menus."""

from __future__ import annotations

from collections.abc import Callable

from cua_bench.envs.sim.apps.clock.data import (
    CITY_INFO,
    TABS,
    city_time,
    duration_text,
    repeat_text,
    stopwatch_text,
    time_text,
)
from cua_bench.envs.sim.apps.clock.views.commands import ClockCommands
from cua_bench.envs.sim.apps.clock.widgets import Card, CardList
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import (
    Button,
    Label,
    ListView,
    Menu,
    MenuItem,
    Panel,
    Row,
    Tabs,
    Toggle,
    Widget,
)
from cua_bench.envs.sim.window import Window


def menus(cmd: ClockCommands, win: Window) -> list[Menu]:
    """macOS's File and View menus, GNOME Clocks' app menu; Windows Clock has none."""
    if win.is_dialog or cmd.theme_name == "windows":
        return []  # Windows Clock has no menus: its pages are in the navigation list
    tabs = [k for k in TABS[cmd.theme_name] if k != "focus"]
    if cmd.theme_name == "macos":
        view = [
            MenuItem(
                TABS["macos"][k],
                action=lambda k=k: cmd.set_tab(win, k),
                shortcut=("mod", str(i + 1)),
                checked=win.data.get("tab") == k,
            )
            for i, k in enumerate(tabs)
        ]
        file = [
            MenuItem(
                "New Alarm",
                action=lambda: cmd.new_from_menu(win, "alarms"),
                shortcut=("mod", "n"),
            ),
            MenuItem("New Timer", action=lambda: cmd.new_from_menu(win, "timers")),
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


def main_window(cmd: ClockCommands, win: Window) -> Widget:
    """The window: tabs (macOS, GNOME) or the navigation list (Windows), + and the page."""
    c = win.content()
    look = cmd.theme_name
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
                on_select=lambda k: cmd.set_tab(win, k),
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
                    lambda: cmd.add_pressed(win),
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
                lambda lbl: cmd.set_tab(win, next(k for k, v in labels.items() if v == lbl)),
            )
        )
        if tab in ("alarms", "timers", "world"):
            x = c.x + 12 if look == "linux" else c.right - 48
            children.append(
                Button("clock.add", Rect(x, c.y + 8, 36, 30), "+", lambda: cmd.add_pressed(win))
            )
        body = Rect(c.x + 24, c.y + 54, c.w - 48, c.h - 66)
    page = {
        "alarms": _alarms_page,
        "timers": _timers_page,
        "world": _world_page,
        "stopwatch": _stopwatch_page,
        "focus": _focus_page,
    }[tab]
    children += page(cmd, win, body)
    return Panel("clock", c, children)


def _card_text(i: int, r: Rect, title: str, subtitle: str, prefix: str) -> list[Widget]:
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


def _alarms_page(cmd: ClockCommands, win: Window, body: Rect) -> list[Widget]:
    order = sorted(range(len(cmd.alarms)), key=lambda i: cmd.alarms[i]["time"])
    look = cmd.theme_name

    def card(pos: int, r: Rect) -> Widget:
        i = order[pos]
        alarm = cmd.alarms[i]
        label = alarm.get("label") or "Alarm"
        subtitle = f"{label}, {repeat_text(alarm.get('repeat', []), look)}"
        kids = _card_text(i, r, time_text(alarm["time"]), subtitle, "alarm")
        kids.append(
            Toggle(
                f"alarm.{i}.switch",
                Rect(r.right - 70, r.y + 18, 50, 28),
                "",
                bool(alarm.get("enabled", True)),
                lambda on, i=i: cmd.toggle_alarm(i),
            )
        )
        if look == "linux":
            kids.append(
                Button(
                    f"alarm.{i}.delete",
                    Rect(r.right - 120, r.y + 18, 36, 28),
                    "×",
                    lambda i=i: cmd.delete(cmd.alarms, i),
                )
            )
        return Card(
            f"alarm.{i}",
            r,
            kids,
            color=(255, 255, 255),
            border=(220, 220, 224),
            radius=8,
            on_click=lambda i=i: cmd.alarm_dialog(win, i),
            context=lambda i=i: [
                MenuItem("Edit", action=lambda: cmd.alarm_dialog(win, i)),
                MenuItem("Delete", action=lambda: cmd.delete(cmd.alarms, i)),
            ],
        )

    return [CardList("alarm.list", body, len(order), card, win, empty_text="No alarms")]


def _timers_page(cmd: ClockCommands, win: Window, body: Rect) -> list[Widget]:
    w, look = cmd.words, cmd.theme_name

    def card(i: int, r: Rect) -> Widget:
        timer = cmd.timers[i]
        left = cmd.remaining(timer)
        running = bool(timer.get("running"))
        label = timer.get("label") or "Timer"
        minutes = timer["duration_s"] / 60
        subtitle = (
            f"{label} · {minutes:g} min"
            if minutes < 60
            else (f"{label} · {duration_text(timer['duration_s'])}")
        )
        kids = _card_text(i, r, duration_text(left), subtitle, "timer")
        paused = not running and left < timer["duration_s"]
        toggle = w["pause"] if running else w["resume"] if paused else w["start"]
        kids.append(
            Button(
                f"timer.{i}.toggle",
                Rect(r.right - 190, r.y + 16, 80, 32),
                toggle,
                lambda i=i: cmd.toggle_timer(i),
                primary=not running,
            )
        )
        kids.append(
            Button(
                f"timer.{i}.reset",
                Rect(r.right - 102, r.y + 16, 44, 32),
                "↺",
                lambda i=i: cmd.reset_timer(i),
            )
        )
        if look != "windows":  # macOS's cancel and GNOME's delete buttons
            kids.append(
                Button(
                    f"timer.{i}.delete",
                    Rect(r.right - 50, r.y + 16, 36, 32),
                    "×",
                    lambda i=i: cmd.delete(cmd.timers, i),
                )
            )
        return Card(
            f"timer.{i}",
            r,
            kids,
            color=(255, 255, 255),
            border=(220, 220, 224),
            radius=8,
            context=lambda i=i: [MenuItem("Delete", action=lambda: cmd.delete(cmd.timers, i))],
        )

    return [CardList("timer.list", body, len(cmd.timers), card, win, empty_text="No timers")]


def _world_page(cmd: ClockCommands, win: Window, body: Rect) -> list[Widget]:
    look = cmd.theme_name

    def card(i: int, r: Rect) -> Widget:
        city = cmd.world_clocks[i]["city"]
        shown, offset = city_time(city, cmd.clock_s)
        country = CITY_INFO.get(city, ("",))[0]
        title = city if look != "linux" else f"{city}, {country}"
        kids = _card_text(i, r, title, offset, "world")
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
                    lambda i=i: cmd.delete(cmd.world_clocks, i),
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
                MenuItem("Delete", action=lambda: cmd.delete(cmd.world_clocks, i))
            ],
        )

    return [
        CardList("world.list", body, len(cmd.world_clocks), card, win, empty_text="No world clocks")
    ]


def _stopwatch_page(cmd: ClockCommands, win: Window, body: Rect) -> list[Widget]:
    sw, w, look = cmd.stopwatch, cmd.words, cmd.theme_name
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
            button("stopwatch.lap", "Lap", cmd.stopwatch_lap, cx - 120, enabled=running)
        else:
            button("stopwatch.reset", w["reset"], cmd.stopwatch_reset, cx - 120)
        if running:
            button("stopwatch.stop", w["stop"], cmd.stopwatch_stop, cx + 10)
        else:
            button("stopwatch.start", w["start"], cmd.stopwatch_start, cx + 10, primary=True)
    elif look == "windows":
        if running:
            button("stopwatch.stop", w["stop"], cmd.stopwatch_stop, cx - 175)
        else:
            button("stopwatch.start", w["start"], cmd.stopwatch_start, cx - 175, primary=True)
        button("stopwatch.lap", "Lap", cmd.stopwatch_lap, cx - 55, enabled=running)
        button("stopwatch.reset", w["reset"], cmd.stopwatch_reset, cx + 65, enabled=elapsed > 0)
    else:
        if running:
            button("stopwatch.stop", w["stop"], cmd.stopwatch_stop, cx - 120)
            button("stopwatch.lap", "Lap", cmd.stopwatch_lap, cx + 10)
        elif elapsed == 0:
            button("stopwatch.start", w["start"], cmd.stopwatch_start, cx - 55, primary=True)
        else:
            button("stopwatch.start", w["resume"], cmd.stopwatch_start, cx - 120, primary=True)
            button("stopwatch.reset", w["reset"], cmd.stopwatch_reset, cx + 10)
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


def _focus_page(cmd: ClockCommands, win: Window, body: Rect) -> list[Widget]:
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
