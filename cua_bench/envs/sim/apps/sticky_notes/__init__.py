"""Stickies / Sticky Notes / Xpad: ``app`` (the notes, their windows, what menus and
dialogs do), ``views`` (note windows, menus, the notes list, the Properties form),
``widgets`` (the tinted note text), ``oracle`` (every template of
``tasks/templates/sticky_notes.yaml``), ``data`` (colours, sizes, seeded notes)."""

from cua_bench.envs.sim.apps.sticky_notes.app import StickyNotesApp
from cua_bench.envs.sim.apps.sticky_notes.oracle import StickyNotesOracle

__all__ = ["StickyNotesApp", "StickyNotesOracle"]
