"""Calendar / Outlook Calendar / GNOME Calendar: ``app`` (events, calendars, what the UI
does to them, the dialogs it opens), ``views`` (the main window, menus, the event editor
and the calendar dialogs), ``widgets`` (the month grid, colour dots), ``oracle`` (every
template of ``tasks/templates/calendar.yaml``), ``data`` (colours, wording per look, seeded
content, repetitions and .ics parsing)."""

from cua_bench.envs.sim.apps.calendar.app import CalendarApp
from cua_bench.envs.sim.apps.calendar.data import parse_ics
from cua_bench.envs.sim.apps.calendar.oracle import CalendarOracle
from cua_bench.envs.sim.apps.calendar.widgets import MonthGrid

__all__ = ["CalendarApp", "CalendarOracle", "MonthGrid", "parse_ics"]
