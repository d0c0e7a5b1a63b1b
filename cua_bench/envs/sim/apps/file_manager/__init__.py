"""Finder / File Explorer / Files: ``app`` (the window's side: where it is, the selection,
copy and paste, rename, search, the dialogs it opens), ``files`` (what it knows and does
about items: dates, tags, the Trash, moves and copies), ``views`` (the window, toolbar,
sidebar, menus, dialog forms and keyboard shortcuts), ``oracle`` (every template of
``tasks/templates/file_manager.yaml``), ``labels`` (names, kinds, sizes, dates and
locations in each look's words), ``widgets`` (file table, icon grid, sidebar) and
``data`` (views, kinds, openers, seeded content)."""

from cua_bench.envs.sim.apps.file_manager.app import FileManagerApp
from cua_bench.envs.sim.apps.file_manager.oracle import FileManagerOracle

__all__ = ["FileManagerApp", "FileManagerOracle"]
