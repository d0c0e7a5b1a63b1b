"""The event dialogs of the calendar: the event editor (a form over ``dlg.data["values"]``
that commits through the app on OK / Save / Done) and GNOME Calendar's event popover."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.calendar.data import (
    ALERTS,
    FIELD_LABELS,
    OK_LABEL,
    REPEAT_LABELS,
    REPEATS,
)
from cua_bench.envs.sim.apps.calendar.views.commands import CalendarCommands
from cua_bench.envs.sim.dates import field_text, from_iso, time_label
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import (
    Button,
    Checkbox,
    Dropdown,
    Label,
    Panel,
    TextField,
    Toggle,
    Widget,
)
from cua_bench.envs.sim.window import Window


def editor(cmd: CalendarCommands, dlg: Window) -> Widget:
    """The event editor: every field of an event, committed by OK / Save / Done."""
    look = cmd.theme_name
    c = dlg.content()
    v = dlg.data["values"]
    labels = FIELD_LABELS[look]
    lx, fx, fw = 24, 150, c.w - 174

    def setter(key: str) -> Callable[[Any], None]:
        return lambda value: v.__setitem__(key, value)

    def save() -> None:
        error = cmd.commit_editor(dlg)
        if error:
            dlg.data["error"] = error
            dlg.invalidate()

    def cancel() -> None:
        dialogs.close_dialog(dlg)

    dlg.data["submit"], dlg.data["cancel"] = save, cancel
    widgets: list[Widget] = []
    y = c.y + 14

    def label(key: str, top: int) -> None:
        widgets.append(
            Label(
                f"event.{key}_label",
                Rect(lx, top, fx - lx - 10, 28),
                labels[key],
                align="right",
            )
        )

    def text(key: str, placeholder: str = "") -> None:
        nonlocal y
        label(key, y)
        widgets.append(
            TextField(
                f"event.{key}",
                Rect(fx, y, fw, 28),
                v[key],
                setter(key),
                on_submit=save,
                placeholder=placeholder,
            )
        )
        y += 40

    def choice(key: str, options: list[str], value: str, pick: Callable[[str], None]) -> None:
        nonlocal y
        label(key, y)
        widgets.append(
            Dropdown(f"event.{key}", Rect(fx, y, min(fw, 240), 28), options, value, pick)
        )
        y += 40

    placeholders = {
        "macos": ("New Event", "Add Location"),
        "windows": ("Add a title", "Add a location"),
        "linux": ("Unnamed event", "Add location"),
    }[look]
    text("title", placeholders[0])
    text("location", placeholders[1])
    text("date")
    toggle_cls = Checkbox if look == "macos" else Toggle
    widgets.append(
        toggle_cls(
            "event.all_day",
            Rect(fx, y, 140 if look != "macos" else 120, 28),
            labels["all_day"],
            v["all_day"],
            lambda on: (v.__setitem__("all_day", on), dlg.invalidate()),
        )
    )
    y += 40
    for key in ("start", "end"):
        label(key, y)
        widgets[-1].visible = not v["all_day"]
        widgets.append(
            TextField(
                f"event.{key}",
                Rect(fx, y, 140, 28),
                v[key],
                setter(key),
                on_submit=save,
                visible=not v["all_day"],
            )
        )
        y += 40
    repeat_labels = REPEAT_LABELS[look]
    choice(
        "repeat",
        repeat_labels,
        repeat_labels[REPEATS.index(v["repeat"])] if v["repeat"] in REPEATS else repeat_labels[0],
        lambda lbl: v.__setitem__("repeat", REPEATS[repeat_labels.index(lbl)]),
    )
    choice("calendar", cmd.calendar_names(), v["calendar"], setter("calendar"))
    alerts = ALERTS[look]
    current = next((lbl for m, lbl in alerts if m == v["alert"]), alerts[0][1])
    choice(
        "alert",
        [lbl for _, lbl in alerts],
        current,
        lambda lbl: v.__setitem__("alert", dict((b, a) for a, b in alerts)[lbl]),
    )
    if labels["invitees"]:
        text("invitees", "name@example.com")
    widgets.append(
        Label(
            "event.error",
            Rect(lx, c.bottom - 80, c.w - 48, 24),
            dlg.data.get("error", ""),
            color=(200, 40, 30),
        )
    )
    widgets.append(Button("event.cancel", Rect(c.w - 220, c.bottom - 44, 96, 30), "Cancel", cancel))
    widgets.append(
        Button(
            "event.ok",
            Rect(c.w - 116, c.bottom - 44, 96, 30),
            OK_LABEL[look] if dlg.data["event"] or look != "linux" else "Add",
            save,
            primary=True,
        )
    )
    if dlg.data["event"] is not None and look != "macos":
        widgets.append(
            Button(
                "event.delete",
                Rect(20, c.bottom - 44, 120, 30),
                "Delete" if look == "windows" else "Delete Event",
                lambda: cmd.editor_delete(dlg),
            )
        )
    return Panel("event", c, widgets)


def popover(cmd: CalendarCommands, win: Window, ev: dict[str, Any], dlg: Window) -> Widget:
    """GNOME Calendar's event summary: what, when, where, and Edit…."""
    c = dlg.content()
    when = field_text(from_iso(ev.get("date")), "linux")
    if not ev.get("all_day"):
        when += f", {time_label(ev.get('start'))} – {time_label(ev.get('end'))}"
    lines = [when, ev.get("location") or "", f"Calendar: {ev.get('calendar')}"]
    lines = [line for line in lines if line]

    def edit() -> None:
        dialogs.close_dialog(dlg)
        cmd.editor(win, ev)

    dlg.data["cancel"] = lambda: dialogs.close_dialog(dlg)
    widgets: list[Widget] = [
        Label(
            "popover.title",
            Rect(16, c.y + 10, c.w - 32, 24),
            str(ev.get("title")),
            bold=True,
        )
    ]
    for i, text in enumerate(lines):
        widgets.append(
            Label(
                f"popover.line{i}",
                Rect(16, c.y + 38 + 22 * i, c.w - 32, 22),
                text,
                color=dlg.theme.color("muted"),
            )
        )
    widgets.append(
        Button(
            "popover.edit",
            Rect(c.w - 106, c.bottom - 40, 90, 28),
            "Edit…",
            edit,
            primary=True,
        )
    )
    return Panel("popover", c, widgets)
