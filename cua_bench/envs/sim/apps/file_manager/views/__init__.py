"""What the file manager draws, each built from state through
:class:`~.commands.FileManagerCommands`: ``window`` (the main window: the place shown in
its view, the inline rename field, the status / path bar), ``toolbar`` (each look's
toolbar), ``sidebar`` (places and their menu), ``menus`` (menu bar and context menus),
``dialogs`` (the dialogs' forms) and ``keys`` (the keyboard shortcuts). ``commands``
holds the protocol the views call the app through."""
