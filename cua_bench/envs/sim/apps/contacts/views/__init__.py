"""What Contacts draws, each built from state through :class:`~.commands.ContactsCommands`:
``window`` (the main window: list column, and the card, Edit form or settings pane),
``card`` (the shown card, People's Link form), ``edit`` (the Edit form), ``settings``
(Sort By and name order), ``menus`` (the menu bar, Add Field). ``commands`` holds the
protocol the views call the app through."""
