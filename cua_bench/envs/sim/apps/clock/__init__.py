"""Clock / Clock / GNOME Clocks: ``app`` (alarms, timers, world clocks, the stopwatch,
simulated time, the dialogs and what their OK does), ``views`` (the pages, menus and
dialog forms), ``widgets`` (cards, the card list, day buttons), ``oracle`` (every template
of ``tasks/templates/clock.yaml``), ``data`` (cities, wording per look, seeded content,
time text)."""

from cua_bench.envs.sim.apps.clock.app import ClockApp
from cua_bench.envs.sim.apps.clock.oracle import ClockOracle

__all__ = ["ClockApp", "ClockOracle"]
