"""System Settings / Settings / GNOME Settings: ``app`` (the system state, navigation and
what the controls do), ``views`` (the window and its pages, one module per group of
panes, and their dialogs), ``widgets`` (nav rows, swatches, cards, :class:`Form`),
``oracle`` (every template of ``tasks/templates/system_settings.yaml``) and ``data``
(the panes per OS, value tables, seeded content, defaults)."""

from cua_bench.envs.sim.apps.system_settings.app import SystemSettingsApp
from cua_bench.envs.sim.apps.system_settings.data import CHILDREN, EXTRA_LABELS, SIDEBAR
from cua_bench.envs.sim.apps.system_settings.oracle import SystemSettingsOracle

__all__ = ["CHILDREN", "EXTRA_LABELS", "SIDEBAR", "SystemSettingsApp", "SystemSettingsOracle"]
