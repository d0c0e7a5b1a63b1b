"""What mail draws, each built from state through :class:`~.commands.MailCommands`:
``viewer`` (toolbar, folder sidebar, message list, reading pane), ``compose`` (the
compose window), ``menus`` (the viewer's and compose window's menus and the message
context menu) and ``settings`` (the settings dialog's tabs and the folder and rule
forms). ``commands`` holds the protocols the views call the app through."""
