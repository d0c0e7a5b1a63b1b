"""What the calculator draws from state: ``window`` (the display, keypads and side panes),
``menus`` (menu bars, Windows' ☰ pane, GNOME's Preferences and Variables forms);
``commands`` is what they read and call on the app."""

from cua_bench.envs.sim.apps.calculator.views.commands import CalculatorCommands
from cua_bench.envs.sim.apps.calculator.views.menus import (
    menus,
    nav_menu,
    preferences_view,
    variables_view,
)
from cua_bench.envs.sim.apps.calculator.views.window import build

__all__ = [
    "CalculatorCommands",
    "build",
    "menus",
    "nav_menu",
    "preferences_view",
    "variables_view",
]
