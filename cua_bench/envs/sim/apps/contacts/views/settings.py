"""Sort By and the name order setting: the macOS settings window (General tab) and
People's settings pane, both setting ``settings`` at once."""

from __future__ import annotations

from cua_bench.envs.sim.apps.contacts.data import ORDER_LABELS, SORT_LABELS
from cua_bench.envs.sim.apps.contacts.views.commands import ContactsCommands
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Button, Dropdown, Label, Panel, Tabs, Widget
from cua_bench.envs.sim.window import Window


def settings_rows(cmd: ContactsCommands, win: Window, x: int, y: int, width: int) -> list[Widget]:
    theme = cmd.theme_name
    sort_labels, order_labels = SORT_LABELS[theme], ORDER_LABELS[theme]
    by_label = {v: k for k, v in sort_labels.items()}
    by_order = {v: k for k, v in order_labels.items()}
    first_label = "Show first name:" if theme == "macos" else "Show names by"
    sort_label = "Sort By:" if theme == "macos" else "Sort contact list by"
    return [
        Label(
            "settings.name_order_label",
            Rect(x, y, 170, 28),
            first_label,
            align="right" if theme == "macos" else "left",
        ),
        Dropdown(
            "settings.name_order",
            Rect(x + 180, y, width - 180, 28),
            list(order_labels.values()),
            order_labels.get(cmd.settings.get("name_order", "first")),
            lambda v: cmd.set_setting("name_order", by_order[v]),
        ),
        Label(
            "settings.sort_by_label",
            Rect(x, y + 44, 170, 28),
            sort_label,
            align="right" if theme == "macos" else "left",
        ),
        Dropdown(
            "settings.sort_by",
            Rect(x + 180, y + 44, width - 180, 28),
            list(sort_labels.values()),
            sort_labels.get(cmd.settings.get("sort_by", "first")),
            lambda v: cmd.set_setting("sort_by", by_label[v]),
        ),
    ]


def settings_window(cmd: ContactsCommands, win: Window, c: Rect) -> Widget:
    tabs = ["General", "Accounts", "Template", "Phone", "vCard"]
    tab = win.data.get("tab", "General")

    def choose(t: str) -> None:
        win.data["tab"] = t
        win.title = t
        cmd.touch()

    children: list[Widget] = [
        Tabs("settings.tabs", Rect(c.x + 10, c.y + 10, c.w - 20, 30), tabs, tab, choose)
    ]
    if tab == "General":
        children += settings_rows(cmd, win, c.x + 40, c.y + 70, c.w - 100)
    else:
        children.append(
            Label(
                "settings.placeholder",
                Rect(c.x, c.y + 100, c.w, 28),
                f"No {tab.lower()} settings to change.",
                color=win.theme.color("muted"),
                align="center",
            )
        )
    return Panel("settings", c, children)


def settings_pane(cmd: ContactsCommands, win: Window, r: Rect) -> list[Widget]:
    return [
        Button(
            "settings.back",
            Rect(r.x + 12, r.y + 12, 64, 28),
            "‹ Back",
            lambda: cmd.show_pane(win, "card"),
        ),
        Label("settings.title", Rect(r.x + 90, r.y + 12, 200, 28), "Settings", bold=True, size=18),
        *settings_rows(cmd, win, r.x + 24, r.y + 70, min(460, r.w - 48)),
    ]
