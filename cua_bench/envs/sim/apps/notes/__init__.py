"""Notes / OneNote / Gnote: ``app`` (notes and folders, what the UI does to them),
``views`` (the main window, menus and dialog forms), ``oracle`` (every template of
``tasks/templates/notes.yaml``), ``data`` (wording per look, seeded content, a note's
title and body)."""

from cua_bench.envs.sim.apps.notes.app import NotesApp
from cua_bench.envs.sim.apps.notes.oracle import NotesOracle

__all__ = ["NotesApp", "NotesOracle"]
