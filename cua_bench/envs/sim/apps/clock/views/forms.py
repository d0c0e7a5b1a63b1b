"""The Clock's dialog forms: the frame every dialog shares (fields, an error line, extra
buttons, Cancel and the primary button) and the fields of the alarm editor, the new
timer and the world clock search, each laid out from ``dlg.data["values"]``."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.clock.data import (
    CITIES,
    CITY_INFO,
    DAY_ORDER,
    DAY_SHORT,
    fold,
    repeat_text,
)
from cua_bench.envs.sim.apps.clock.views.commands import FormCommands
from cua_bench.envs.sim.apps.clock.widgets import DayChip
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import (
    Button,
    Checkbox,
    Label,
    ListView,
    Panel,
    Row,
    TextField,
    Widget,
)
from cua_bench.envs.sim.window import Window


def form(
    cmd: FormCommands,
    dlg: Window,
    fields: Callable[[Window, Rect], list[Widget]],
    ok: tuple[str, str, Callable[[dict[str, Any]], str | None]],
    extra: Sequence[tuple[str, str, Callable[[], None]]],
) -> Widget:
    """A dialog with fields, Cancel and a primary button; ``ok``'s callback returns an
    error text to keep the dialog open, or None when it is done."""
    ok_id, ok_label, ok_fn = ok
    c = dlg.content()
    v = dlg.data["values"]

    def submit() -> None:
        error = ok_fn(v)
        if error:
            dlg.data["error"] = error
            dlg.invalidate()
        else:
            dialogs.close_dialog(dlg)
            cmd.touch()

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
            cmd.touch()

        widgets.append(Button(bid, Rect(x, c.bottom - 46, 130, 30), label, press))
        x += 140
    labels = cmd.desktop.theme.labels
    widgets.append(
        Button(
            ok_id.replace("save", "cancel").replace("add", "cancel"),
            Rect(c.w - 224, c.bottom - 46, 98, 30),
            labels["cancel"],
            cancel,
        )
    )
    widgets.append(
        Button(ok_id, Rect(c.w - 118, c.bottom - 46, 98, 30), ok_label, submit, primary=True)
    )
    return Panel("form", c, widgets)


def alarm_fields(w: dict[str, str], look: str, dlg: Window, c: Rect) -> list[Widget]:
    """The alarm editor: time, label and the days it repeats on."""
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
                lambda on: _repeat_on(dlg, on),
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
                    lambda day=day: _toggle_day(dlg, day),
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


def _repeat_on(dlg: Window, on: bool) -> None:
    dlg.data["values"]["repeat_on"] = on
    dlg.invalidate()


def _toggle_day(dlg: Window, day: str) -> None:
    days = dlg.data["values"]["repeat"]
    if day in days:
        days.remove(day)
    else:
        days.append(day)
    dlg.invalidate()


def timer_fields(w: dict[str, str], dlg: Window, c: Rect) -> list[Widget]:
    """The new timer's hours, minutes, seconds and label."""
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


def city_matches(world_clocks: list[dict[str, Any]], query: str) -> list[str]:
    """The cities a search finds (not yet shown), those starting with it first."""
    q = fold(query.strip())
    taken = {c["city"] for c in world_clocks}
    names = [c for c, _, _ in CITIES if c not in taken]
    if not q:
        return names
    first = [c for c in names if fold(c).startswith(q)]
    rest = [c for c in names if c not in first and q in fold(f"{c} {CITY_INFO[c][0]}")]
    return first + rest


def city_fields(
    w: dict[str, str], world_clocks: list[dict[str, Any]], dlg: Window, c: Rect
) -> list[Widget]:
    """Add a world clock: a search field and the cities it finds."""
    v = dlg.data["values"]
    found = city_matches(world_clocks, v["query"])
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
