"""The bookmarks editor (Safari's Edit Bookmarks, Edge's favorites page): folders and
items, the inline field that renames one, and the menus of a bookmark and a folder."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim.apps.web_browser.views import browser_dialogs, navigation
from cua_bench.envs.sim.apps.web_browser.views.commands import BrowserCommands
from cua_bench.envs.sim.apps.web_browser.widgets import InlineField, KeyList
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Button, Label, ListView, MenuItem, Row, TextField, Widget
from cua_bench.envs.sim.window import Window


def bookmark_menu(app: BrowserCommands, win: Window, b: dict[str, Any]) -> list[MenuItem]:
    open_ = lambda: app.open_url(win, b["url"])  # noqa: E731
    new_tab = lambda: app.open_url(win, b["url"], new_tab=True)  # noqa: E731
    delete = lambda: app.delete_bookmark(b["id"])  # noqa: E731
    rename = lambda: start_inline(app, win, "bookmark", b["id"], "title")  # noqa: E731
    if app.theme_name == "windows":
        return [
            MenuItem("Open in new tab", action=new_tab),
            MenuItem("Open in new window", action=lambda: app.new_window(url=b["url"])),
            MenuItem(
                "Open in new InPrivate window",
                action=lambda: app.new_window(private=True, url=b["url"]),
            ),
            MenuItem(
                "Edit",
                action=lambda: browser_dialogs.edit_favorite_dialog(app, win, b),
                separator_before=True,
            ),
            MenuItem("Rename", action=rename),
            MenuItem("Delete", action=delete),
        ]
    if app.theme_name == "linux":
        return [
            MenuItem("Open", action=open_),
            MenuItem("Open in New Tab", action=new_tab),
            MenuItem(
                "Open in New Private Window",
                action=lambda: app.new_window(private=True, url=b["url"]),
            ),
            MenuItem("Delete Bookmark", action=delete, separator_before=True),
        ]
    return [
        MenuItem("Open", action=open_),
        MenuItem("Open in New Tab", action=new_tab),
        MenuItem("Rename", action=rename, separator_before=True),
        MenuItem("Edit Address", action=lambda: start_inline(app, win, "bookmark", b["id"], "url")),
        MenuItem("Delete", action=delete, separator_before=True),
    ]


def folder_menu(app: BrowserCommands, win: Window, name: str) -> list[MenuItem]:
    if name in app.look.folders:
        return []
    return [
        MenuItem("Rename", action=lambda: start_inline(app, win, "folder", name, "title")),
        MenuItem("Delete", action=lambda: app.delete_folder(name)),
    ]


def start_inline(app: BrowserCommands, win: Window, kind: str, key: Any, field: str) -> None:
    if kind == "bookmark":
        b = app.bookmark(key)
        text = b[field] if b else ""
        if b:
            app.ui(win)["bm.folder"] = b["folder"]
    else:
        text = key
    app.ui(win)["inline"] = {"kind": kind, "key": key, "field": field, "text": text}
    win.focus("bm.inline")
    win.ui["bm.inline"] = {"caret": len(text), "anchor": 0, "undo": [], "redo": []}
    app.touch()


def _commit_inline(app: BrowserCommands, win: Window) -> None:
    ui = app.ui(win)
    edit = ui.pop("inline", None)
    if not edit:
        return
    if edit["kind"] == "bookmark":
        app.edit_bookmark(edit["key"], **{edit["field"]: edit["text"]})
    else:
        app.rename_folder(edit["key"], edit["text"])
        if edit["text"].strip() in app.folders():
            ui["bm.folder"] = edit["text"].strip()
    win.focus_id = None
    app.touch()


def _cancel_inline(app: BrowserCommands, win: Window) -> None:
    app.ui(win).pop("inline", None)
    win.focus_id = None
    app.touch()


def add_folder_inline(app: BrowserCommands, win: Window) -> None:
    """Safari's Bookmarks > Add Bookmark Folder, Edge's 'Add folder': a new folder
    waiting for its name in the bookmarks editor."""
    win = app.target_browser(win)
    tab = app.active_of(win)
    if tab is not None and tab["url"] != app.look.bookmarks_url:
        navigation.show_bookmarks(app, win)
    win = app.target_browser(win)
    name = app.new_folder("untitled folder" if app.theme_name == "macos" else "New folder")
    app.ui(win)["bm.folder"] = name
    start_inline(app, win, "folder", name, "title")


def bookmark_rows(app: BrowserCommands, folder: str, query: str) -> list[dict[str, Any]]:
    q = query.strip().casefold()
    if q:
        return [
            b
            for b in app.state["bookmarks"]
            if q in b["title"].casefold() or q in b["url"].casefold()
        ]
    return [b for b in app.state["bookmarks"] if b["folder"] == folder]


def bookmarks_view(app: BrowserCommands, win: Window, r: Rect) -> list[Widget]:
    """Safari's Edit Bookmarks view and Edge's favorites page: folders and items."""
    ui = app.ui(win)
    mac = app.theme_name == "macos"
    folders = app.folders()
    folder = ui.get("bm.folder") if ui.get("bm.folder") in folders else app.look.bar
    query = ui.get("bm.search", "")
    out: list[Widget] = [
        Label(
            "bm.title",
            Rect(r.x, r.y, 260, 30),
            "Bookmarks" if mac else "Favorites",
            bold=True,
            size=20,
        ),
        Button(
            "bm.newfolder",
            Rect(r.x + 270, r.y, 120, 30),
            "New Folder" if mac else "Add folder",
            lambda: add_folder_inline(app, win),
        ),
        TextField(
            "bm.search",
            Rect(r.right - 280, r.y, 280, 30),
            query,
            lambda t: ui.__setitem__("bm.search", t),
            placeholder="Search" if mac else "Search favorites",
        ),
    ]
    top = r.y + 44
    left = ListView(
        "bm.folders",
        Rect(r.x, top, 220, r.bottom - top),
        [Row(f, [f], icon="▸") for f in folders],
        selected=folder,
        on_select=lambda k: (ui.__setitem__("bm.folder", k), ui.__setitem__("bm.search", "")),
        context=lambda k: folder_menu(app, win, k),
        row_height=28,
    )
    items = bookmark_rows(app, folder, query)
    right = KeyList(
        "bm.list",
        Rect(r.x + 232, top, r.w - 232, r.bottom - top),
        [Row(f"b{b['id']}", [b["title"], b["url"]]) for b in items],
        selected=ui.get("bm.selected"),
        on_select=lambda k: ui.__setitem__("bm.selected", k),
        on_activate=lambda k: open_bookmark(app, win, k),
        context=lambda k: (
            bookmark_menu(app, win, app.bookmark(int(k[1:]))) if app.bookmark(int(k[1:])) else []
        ),
        on_delete=lambda k: app.delete_bookmark(int(k[1:])),
        columns=[
            ("Bookmark" if mac else "Name", 300),
            ("Address" if mac else "URL", r.w - 540),
        ],
        row_height=28,
        empty_text="This folder is empty.",
    )
    out += [left, right]
    out += _inline_field(app, win, left, right)
    return out


def _inline_field(
    app: BrowserCommands, win: Window, folders: ListView, items: ListView
) -> list[Widget]:
    edit = app.ui(win).get("inline")
    if not edit:
        return []
    if edit["kind"] == "folder":
        rect = folders.row_rect(edit["key"], win)
    else:
        rect = items.row_rect(f"b{edit['key']}", win)
        if rect is not None and edit["field"] == "url":
            rect = Rect(rect.x + 300, rect.y, rect.w - 300, rect.h)
    if rect is None:
        return []
    return [
        InlineField(
            "bm.inline",
            Rect(rect.x + 2, rect.y, min(rect.w - 4, 420), rect.h),
            edit["text"],
            lambda t: edit.__setitem__("text", t),
            on_submit=lambda: _commit_inline(app, win),
            on_cancel=lambda: _cancel_inline(app, win),
        )
    ]


def open_bookmark(app: BrowserCommands, win: Window, key: str) -> None:
    b = app.bookmark(int(key[1:]))
    if b is not None:
        app.open_url(win, b["url"])
