"""What System Settings draws from state: ``frame`` (the window: sidebar, header, menus,
and :class:`SettingsView`, which picks the page), ``kit`` (the pieces pages are made
of), ``host`` (:class:`SettingsHost`, what views call on the app) and one module per
group of pages: ``connections``, ``sound``, ``power``, ``devices``, ``region``,
``accounts``, ``display``, ``appearance``."""

from cua_bench.envs.sim.apps.system_settings.views.frame import SettingsView
from cua_bench.envs.sim.apps.system_settings.views.host import SettingsHost

__all__ = ["SettingsHost", "SettingsView"]
