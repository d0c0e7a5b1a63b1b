"""The calculator's menus and dialog forms: macOS's Edit and View menus, GNOME's Mode and
Calculator menus, Windows' ☰ navigation pane, and GNOME's Preferences and Variables."""

from __future__ import annotations

from collections.abc import Callable

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.calculator.data import MODE_KEYS, MODE_NAMES, MODES
from cua_bench.envs.sim.apps.calculator.views.commands import CalculatorCommands
from cua_bench.envs.sim.apps.calculator.widgets import passive_button
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import (
    Dropdown,
    Label,
    ListView,
    Menu,
    MenuItem,
    Panel,
    Row,
    TextField,
    Toggle,
    Widget,
)
from cua_bench.envs.sim.window import Window


def menus(cmd: CalculatorCommands, win: Window) -> list[Menu]:
    """The menu bar of a calculator window (none on Windows)."""
    names = MODE_NAMES[cmd.theme_name]
    if cmd.theme_name == "windows":
        return []  # Windows Calculator has no menu bar: its modes are in the ☰ pane
    modes = [
        MenuItem(
            names[m],
            action=(lambda m=m: cmd.set_mode(m)),
            shortcut=MODE_KEYS[cmd.theme_name][m],
            checked=cmd.mode == m,
        )
        for m in MODES
    ]
    if cmd.theme_name == "macos":
        view = Menu(
            "View",
            [
                *modes,
                MenuItem(
                    "Show Thousands Separators",
                    action=cmd.toggle_separators,
                    checked=cmd.separators,
                    separator_before=True,
                ),
                MenuItem(
                    "Hide History" if cmd.show_history else "Show History",
                    action=cmd.toggle_history,
                    shortcut=("mod", "shift", "h"),
                ),
            ],
        )
        edit = Menu(
            "Edit",
            [
                MenuItem("Copy", action=lambda: cmd.key("c", frozenset({"mod"}), win)),
                MenuItem("Paste", action=lambda: cmd.key("v", frozenset({"mod"}), win)),
            ],
        )
        return [edit, view]
    modes.insert(2, MenuItem("Financial", enabled=False, shortcut=("mod", "f")))
    modes.append(MenuItem("Keyboard", enabled=False, shortcut=("mod", "k")))
    app = [
        MenuItem("Preferences", action=lambda: cmd.preferences_dialog(win)),
        MenuItem("Keyboard Shortcuts", enabled=False),
        MenuItem("About Calculator", enabled=False),
    ]
    return [Menu("Mode", modes), Menu("Calculator", app)]


def nav_menu(cmd: CalculatorCommands, win: Window) -> None:
    """Windows: the ☰ navigation pane (as a menu of calculators and converters)."""
    names = MODE_NAMES["windows"]
    items = [
        MenuItem(names[m], action=(lambda m=m: cmd.set_mode(m)), checked=cmd.mode == m)
        for m in ("basic", "scientific")
    ]
    items += [
        MenuItem("Graphing", enabled=False),
        MenuItem(
            names["programmer"],
            action=lambda: cmd.set_mode("programmer"),
            checked=cmd.mode == "programmer",
        ),
        MenuItem("Date calculation", enabled=False),
        MenuItem("Currency", enabled=False, separator_before=True),
        MenuItem("Volume", enabled=False),
        MenuItem("Length", enabled=False),
        MenuItem("Temperature", enabled=False),
    ]
    nav = win.widget("calc.nav")
    anchor = win.to_screen(Rect(nav.rect.x, nav.rect.bottom, 0, 0)) if nav else Rect(0, 0, 0, 0)
    win.desktop.open_popup(items, anchor, owner=win, popup_id="menu:nav")


def preferences_view(cmd: CalculatorCommands, dlg: Window) -> Widget:
    """GNOME's Preferences: the angle unit and thousands separators, applied at once."""
    names = {"degrees": "Degrees", "radians": "Radians", "gradians": "Gradians"}
    c = dlg.content()
    dlg.data["cancel"] = lambda: dialogs.close_dialog(dlg)
    return Panel(
        "prefs",
        c,
        [
            Label("prefs.angle_label", Rect(24, c.y + 20, 140, 28), "Angle units"),
            Dropdown(
                "prefs.angle",
                Rect(180, c.y + 20, 200, 28),
                list(names.values()),
                names.get(cmd.unit, "Degrees"),
                lambda v: cmd.set_unit(next(k for k, n in names.items() if n == v)),
            ),
            Toggle(
                "prefs.separators",
                Rect(24, c.y + 64, 356, 28),
                "Show thousands separators",
                cmd.separators,
                lambda on: cmd.toggle_separators(),
            ),
            Label(
                "prefs.hint",
                Rect(24, c.y + 108, 356, 24),
                "Changes apply at once; close this window when done.",
                color=(120, 120, 128),
                size=12,
            ),
        ],
    )


def variables_view(
    cmd: CalculatorCommands,
    dlg: Window,
    store: Callable[[Window], None],
    insert: Callable[[Window, str], None],
) -> Widget:
    """GNOME's Variables: a name to store the value under, and the variables so far
    (activating one inserts it into the equation)."""
    c = dlg.content()
    dlg.data["cancel"] = lambda: dialogs.close_dialog(dlg)
    rows = [Row(k, [k, cmd.format(v)]) for k, v in sorted(cmd.all_variables().items())]
    return Panel(
        "vars",
        c,
        [
            TextField(
                "vars.name",
                Rect(16, c.y + 14, c.w - 132, 28),
                dlg.data["name"],
                lambda t: dlg.data.__setitem__("name", t),
                on_submit=lambda: store(dlg),
                placeholder="Variable name",
            ),
            passive_button(
                "vars.store", Rect(c.w - 108, c.y + 14, 92, 28), "Store", lambda: store(dlg)
            ),
            ListView(
                "vars.list",
                Rect(16, c.y + 56, c.w - 32, c.h - 72),
                rows,
                columns=[("Variable", 120), ("Value", 180)],
                on_activate=lambda k: insert(dlg, k),
            ),
        ],
    )
