"""The browser's menus: Safari's menu bar and app menu, Edge's '⋯' (Settings and more)
and Firefox's '≡' toolbar menus, and the shortcuts Edge and Firefox have without a menu
entry."""

from __future__ import annotations

from functools import partial
from typing import Any

from cua_bench.envs.sim.apps.web_browser.views import bookmarks, browser_dialogs, navigation
from cua_bench.envs.sim.apps.web_browser.views.commands import BrowserCommands
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Menu, MenuItem
from cua_bench.envs.sim.window import Window


def open_toolbar_menu(app: BrowserCommands, win: Window, button: str) -> None:
    r = win.widget(button).rect
    items = toolbar_menu_items(app, win)
    app.desktop.open_popup(
        items,
        win.to_screen(Rect(r.right - 260, r.bottom + 2, 0, 0)),
        owner=win,
        popup_id=f"menu:{button}",
    )


def app_menu_items(app: BrowserCommands, win: Window) -> list[MenuItem]:
    if win.is_dialog or app.theme_name != "macos":
        return []
    return [
        MenuItem("About Safari"),
        MenuItem(
            "Settings…",
            action=partial(navigation.open_settings, app),
            shortcut=("mod", ","),
            separator_before=True,
        ),
    ]


def menus(app: BrowserCommands, win: Window) -> list[Menu]:
    if win.is_dialog or win.data.get("kind") == "library":
        return []
    if app.theme_name == "macos":
        return _mac_menus(app, win)
    return [Menu(app.name, toolbar_menu_items(app, win) + _shortcut_items(app, win))]


def _mac_menus(app: BrowserCommands, win: Window) -> list[Menu]:
    def on(f: Any) -> Any:
        return lambda: f(app.target_browser(win))

    tab = app.active_of(app.target_browser(win)) if app.browser_windows() else None
    pin = "Unpin Tab" if tab and tab["pinned"] else "Pin Tab"
    recent = [h for h in reversed(app.state["history"])][:6]
    # In the Settings window, Command-W closes that window, not a tab behind it.
    browser = win.data.get("kind") == "browser"
    close_window = on(app.request_close) if browser else lambda: app.request_close(win)
    close_tab = on(app.close_tab) if browser else lambda: app.request_close(win)
    file_items = [
        MenuItem("New Window", action=lambda: app.new_window(), shortcut=("mod", "n")),
        MenuItem(
            "New Private Window",
            action=lambda: app.new_window(private=True),
            shortcut=("mod", "shift", "n"),
        ),
        MenuItem("New Tab", action=lambda: app.new_tab(win), shortcut=("mod", "t")),
        MenuItem("Open Location…", action=on(app.focus_urlbar), shortcut=("mod", "l")),
        MenuItem(
            "Close Window",
            action=close_window,
            shortcut=("mod", "shift", "w"),
            separator_before=True,
        ),
        MenuItem("Close Tab", action=close_tab, shortcut=("mod", "w")),
        MenuItem(
            "Export as PDF…",
            action=on(partial(browser_dialogs.export_pdf_dialog, app)),
            separator_before=True,
        ),
        MenuItem(
            "Print…",
            action=on(partial(browser_dialogs.print_dialog, app)),
            shortcut=("mod", "p"),
            separator_before=True,
        ),
    ]
    view_items = [
        MenuItem("Zoom In", action=on(lambda w: app.zoom_step(w, 1)), shortcut=("mod", "=")),
        MenuItem("Zoom Out", action=on(lambda w: app.zoom_step(w, -1)), shortcut=("mod", "-")),
        MenuItem("Actual Size", action=on(lambda w: app.zoom_step(w, 0)), shortcut=("mod", "0")),
        MenuItem("Reload Page", action=None, shortcut=("mod", "r"), separator_before=True),
    ]
    history_items = [
        MenuItem("Back", action=on(app.go_back), shortcut=("mod", "[")),
        MenuItem("Forward", action=on(app.go_forward), shortcut=("mod", "]")),
        MenuItem("Home", action=on(app.go_home), shortcut=("mod", "shift", "h")),
        MenuItem(
            "Show All History",
            action=on(partial(navigation.show_history, app)),
            shortcut=("mod", "y"),
            separator_before=True,
        ),
    ] + [
        MenuItem(
            h["title"],
            action=lambda u=h["url"]: app.open_url(win, u),
            separator_before=(i == 0),
            id=f"recent:{h['id']}",
        )
        for i, h in enumerate(recent)
    ]
    bookmark_items = [
        MenuItem(
            "Edit Bookmarks",
            action=on(partial(navigation.show_bookmarks, app)),
            shortcut=("mod", "alt", "b"),
        ),
        MenuItem(
            "Add Bookmark…",
            action=on(partial(browser_dialogs.bookmark_dialog, app)),
            shortcut=("mod", "d"),
        ),
        MenuItem("Add Bookmark Folder", action=on(partial(bookmarks.add_folder_inline, app))),
    ]
    window_items = [
        MenuItem(pin, action=on(lambda w: tab and app.set_pinned(tab, not tab["pinned"]))),
        MenuItem(
            "Move Tab to New Window",
            action=on(lambda w: tab and app.move_tab_to_new_window(w, tab)),
        ),
        MenuItem(
            "Downloads",
            action=on(partial(navigation.toggle_downloads, app)),
            shortcut=("mod", "alt", "l"),
            separator_before=True,
        ),
    ]
    return [
        Menu("File", file_items),
        Menu("View", view_items),
        Menu("History", history_items),
        Menu("Bookmarks", bookmark_items),
        Menu("Window", window_items),
    ]


def toolbar_menu_items(app: BrowserCommands, win: Window) -> list[MenuItem]:
    """Edge's '⋯' (Settings and more) and Firefox's '≡' menu."""

    def on(f: Any) -> Any:
        return lambda: f(app.target_browser(win))

    edge = app.theme_name == "windows"
    private = ("mod", "shift", "n") if edge else ("mod", "shift", "p")
    items = [
        MenuItem("New tab", action=lambda: app.new_tab(win), shortcut=("mod", "t")),
        MenuItem("New window", action=lambda: app.new_window(), shortcut=("mod", "n")),
        MenuItem(
            "New InPrivate window" if edge else "New private window",
            action=lambda: app.new_window(private=True),
            shortcut=private,
        ),
        MenuItem(
            "Zoom in",
            action=on(lambda w: app.zoom_step(w, 1)),
            shortcut=("mod", "="),
            separator_before=True,
        ),
        MenuItem("Zoom out", action=on(lambda w: app.zoom_step(w, -1)), shortcut=("mod", "-")),
        MenuItem("Reset zoom", action=on(lambda w: app.zoom_step(w, 0)), shortcut=("mod", "0")),
        MenuItem(
            "Favorites" if edge else "Bookmarks",
            action=on(partial(navigation.show_bookmarks, app)),
            shortcut=("mod", "shift", "o"),
            separator_before=True,
        ),
        MenuItem(
            "History",
            action=on(partial(navigation.show_history, app)),
            shortcut=("mod", "h") if edge else ("mod", "shift", "h"),
        ),
        MenuItem(
            "Downloads",
            action=on(partial(navigation.toggle_downloads, app)),
            shortcut=("mod", "j") if edge else ("mod", "shift", "y"),
        ),
        MenuItem(
            "Print" if edge else "Print…",
            action=on(partial(browser_dialogs.print_dialog, app)),
            shortcut=("mod", "p"),
            separator_before=True,
        ),
        MenuItem(
            "Settings", action=on(partial(navigation.open_settings, app)), separator_before=True
        ),
        MenuItem("Close Microsoft Edge" if edge else "Exit", action=app.quit),
    ]
    return items


def _shortcut_items(app: BrowserCommands, win: Window) -> list[MenuItem]:
    """Shortcuts Edge and Firefox have without a menu entry."""

    def on(f: Any) -> Any:
        return lambda: f(app.target_browser(win))

    return [
        MenuItem(
            "Add bookmark",
            action=on(partial(browser_dialogs.bookmark_dialog, app)),
            shortcut=("mod", "d"),
        ),
        MenuItem("Address bar", action=on(app.focus_urlbar), shortcut=("mod", "l")),
        MenuItem("Address bar (Alt+D)", action=on(app.focus_urlbar), shortcut=("alt", "d")),
        MenuItem("Close tab", action=on(app.close_tab), shortcut=("mod", "w")),
        MenuItem("Back", action=on(app.go_back), shortcut=("alt", "left")),
        MenuItem("Forward", action=on(app.go_forward), shortcut=("alt", "right")),
        MenuItem("Home", action=on(app.go_home), shortcut=("alt", "home")),
        MenuItem("Reload", action=None, shortcut=("mod", "r")),
    ]
