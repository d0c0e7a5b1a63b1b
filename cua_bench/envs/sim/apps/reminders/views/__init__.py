"""What Reminders draws: ``main`` (the main window), ``menus`` (menu bar, context and due
date menus), ``forms`` (the dialogs' forms). None of them imports ``app.py``."""

from cua_bench.envs.sim.apps.reminders.views.forms import date_form, info_form, name_form
from cua_bench.envs.sim.apps.reminders.views.main import ReminderCommands, items_area, window
from cua_bench.envs.sim.apps.reminders.views.menus import (
    MenuCommands,
    due_items,
    item_menu,
    list_menu,
    menu_bar,
    sidebar_menu,
)

__all__ = [
    "MenuCommands",
    "ReminderCommands",
    "date_form",
    "due_items",
    "info_form",
    "item_menu",
    "items_area",
    "list_menu",
    "menu_bar",
    "name_form",
    "sidebar_menu",
    "window",
]
