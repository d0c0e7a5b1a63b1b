"""What Notes draws: ``main`` (the main window), ``menus`` (menu bar and context menus),
``forms`` (the dialogs' forms). None of them imports ``app.py``."""

from cua_bench.envs.sim.apps.notes.views.forms import (
    export_form,
    move_form,
    name_form,
    replace_form,
)
from cua_bench.envs.sim.apps.notes.views.main import NotesCommands, window
from cua_bench.envs.sim.apps.notes.views.menus import (
    MenuCommands,
    folder_context,
    folder_items,
    menu_bar,
    note_context,
)

__all__ = [
    "MenuCommands",
    "NotesCommands",
    "export_form",
    "folder_context",
    "folder_items",
    "menu_bar",
    "move_form",
    "name_form",
    "note_context",
    "replace_form",
    "window",
]
