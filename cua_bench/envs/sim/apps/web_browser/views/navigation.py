"""Which of the browser's own views shows: the Downloads flyout, the history (Safari's
page, Edge's hub, Firefox's Library), the bookmarks editor, Firefox's Library window and
the settings (Safari's Settings window, Edge's and Firefox's pages in a tab)."""

from __future__ import annotations

from cua_bench.envs.sim.apps.web_browser.views.commands import BrowserCommands
from cua_bench.envs.sim.window import Window


def toggle_downloads(app: BrowserCommands, win: Window) -> None:
    if app.theme_name == "linux" and win.data.get("kind") != "browser":
        return open_library(app, "Downloads")
    win = app.target_browser(win)
    ui = app.ui(win)
    ui["overlay"] = None if ui.get("overlay") == "downloads" else "downloads"
    app.touch()


def close_overlay(app: BrowserCommands, win: Window) -> None:
    if app.ui(win).get("overlay"):
        app.ui(win)["overlay"] = None
        app.touch()


def show_history(app: BrowserCommands, win: Window) -> None:
    """Safari: History in the tab; Edge: the History hub; Firefox: the Library."""
    if app.theme_name == "linux":
        return open_library(app, "History")
    win = app.target_browser(win)
    if app.theme_name == "windows":
        ui = app.ui(win)
        ui["overlay"] = None if ui.get("overlay") == "history" else "history"
        app.touch()
        return
    tab = app.active_of(win)
    if tab is not None:
        app.navigate(tab, app.look.history_url)


def show_bookmarks(app: BrowserCommands, win: Window) -> None:
    """Safari: Edit Bookmarks in the tab; Edge: the favorites page; Firefox: Library."""
    if app.theme_name == "linux":
        return open_library(app, "All Bookmarks")
    win = app.target_browser(win)
    tab = app.active_of(win)
    if app.theme_name == "windows":
        existing = next(
            (t for t in app.tabs_of(win.data["wid"]) if t["url"] == app.look.bookmarks_url),
            None,
        )
        if existing:
            app.select_tab(win, existing)
        else:
            app.new_tab(win, app.look.bookmarks_url)
    elif tab is not None:
        app.navigate(tab, app.look.bookmarks_url)


def open_library(app: BrowserCommands, pane: str) -> None:
    win = next((w for w in app.main_windows() if w.data.get("kind") == "library"), None)
    if win is None:
        win = app.open_window("Library", size=(820, 520), data={"kind": "library"})
    app.ui(win)["lib.pane"] = pane
    app.ui(win).pop("lib.selected", None)
    app.desktop.raise_window(win)
    app.touch()


def open_settings(app: BrowserCommands, win: Window | None = None) -> None:
    if app.theme_name == "macos":
        settings = next((w for w in app.main_windows() if w.data.get("kind") == "settings"), None)
        if settings is None:
            settings = app.open_window("General", size=(780, 540), data={"kind": "settings"})
        app.desktop.raise_window(settings)
        app.touch()
        return
    url = "edge://settings/profiles" if app.theme_name == "windows" else "about:preferences"
    app.new_tab(win, url)
