"""What the calendar draws, each module built from state and acting through
:class:`~cua_bench.envs.sim.apps.calendar.views.commands.CalendarCommands`: ``main`` (the
main window, menu bar and context menus), ``event`` (the event editor and GNOME's
popover), ``calendars`` (the dialogs that add, remove and import calendars)."""
