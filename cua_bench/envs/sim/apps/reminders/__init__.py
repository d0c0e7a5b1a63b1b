"""Reminders / Microsoft To Do / Endeavour: ``app`` (lists and items, what the UI does to
them), ``views`` (the main window, menus and dialog forms), ``widgets`` (item rows, smart
tiles, the multi-line new-item field), ``oracle`` (every template of
``tasks/templates/reminders.yaml``), ``data`` (wording per look, seeded content)."""

from cua_bench.envs.sim.apps.reminders.app import RemindersApp
from cua_bench.envs.sim.apps.reminders.oracle import RemindersOracle
from cua_bench.envs.sim.apps.reminders.widgets import ItemRows

__all__ = ["ItemRows", "RemindersApp", "RemindersOracle"]
