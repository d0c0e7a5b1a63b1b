"""What the browser draws, built from its state on every rebuild, and what its controls
do to the views themselves (flyouts, drafts, inline renames, dialogs). Every function
gets the app as a :class:`~.commands.BrowserCommands`.

``window`` (the browser window: tab strip, toolbar, bookmarks bar, flyouts), ``pages``
(what a tab shows), ``history``, ``bookmarks``, ``library`` (Firefox's Library window),
``browser_dialogs``, ``menus``, ``navigation`` (which of the browser's own views shows),
and the settings: ``settings_page`` (what they share), ``edge_settings``,
``firefox_settings`` and ``safari_settings``.
"""
