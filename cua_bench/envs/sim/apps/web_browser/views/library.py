"""Firefox's Library window: History, Downloads, Tags and the bookmark folders in its
tree, the list of the pane chosen, a bookmark's Name and URL fields, and the Organize
menu."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.web_browser.views import bookmarks, history, pages
from cua_bench.envs.sim.apps.web_browser.views.commands import BrowserCommands
from cua_bench.envs.sim.apps.web_browser.widgets import GlyphButton, KeyList
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import (
    Button,
    Label,
    ListView,
    MenuItem,
    Panel,
    Row,
    TextField,
    Widget,
)
from cua_bench.envs.sim.window import Window


def build_library(app: BrowserCommands, win: Window) -> Widget:
    c = win.content()
    ui = app.ui(win)
    pane = ui.get("lib.pane", "History")
    folders = app.folders()
    tree = [
        Row("History", ["History"], icon="◷"),
        Row("Downloads", ["Downloads"], icon="↓"),
        Row("Tags", ["Tags"], icon="#"),
        Row("All Bookmarks", ["All Bookmarks"], icon="★"),
    ]
    tree += [Row(f"folder:{f}", ["  " + f], icon="▸") for f in folders]
    placeholder = {"History": "Search History", "Downloads": "Search Downloads"}.get(
        pane, "Search Bookmarks"
    )
    query = ui.get("lib.search", "")
    out: list[Widget] = [
        Panel("lib.toolbar", Rect(c.x, c.y, c.w, 44), color=win.theme.color("sidebar")),
        GlyphButton("lib.back", Rect(c.x + 8, c.y + 8, 28, 28), "←", None, enabled=False),
        GlyphButton("lib.forward", Rect(c.x + 38, c.y + 8, 28, 28), "→", None, enabled=False),
        Button(
            "lib.organize",
            Rect(c.x + 76, c.y + 8, 100, 28),
            "Organize ▾",
            lambda: _organize_menu(app, win),
        ),
        Button("lib.views", Rect(c.x + 182, c.y + 8, 80, 28), "Views ▾", None),
        TextField(
            "lib.search",
            Rect(c.right - 270, c.y + 8, 260, 28),
            query,
            lambda t: ui.__setitem__("lib.search", t),
            placeholder=placeholder,
        ),
        ListView(
            "lib.tree",
            Rect(c.x, c.y + 44, 210, c.h - 44),
            tree,
            selected=pane
            if pane in ("History", "Downloads", "Tags", "All Bookmarks")
            else f"folder:{pane}",
            on_select=lambda k: (
                ui.__setitem__("lib.pane", k[7:] if k.startswith("folder:") else k),
                ui.pop("lib.selected", None),
                ui.__setitem__("lib.search", ""),
            ),
            row_height=26,
        ),
    ]
    body = Rect(c.x + 212, c.y + 44, c.w - 212, c.h - 44)
    if pane == "History":
        rows = [
            Row(f"h{h['id']}", [h["title"], h["url"]]) for h in history.history_rows(app, query)
        ]
        out.append(
            KeyList(
                "lib.list",
                body,
                rows,
                columns=[("Name", 300), ("Location", 300)],
                selected=ui.get("lib.selected"),
                on_select=lambda k: ui.__setitem__("lib.selected", k),
                on_activate=lambda k: history.open_history(app, win, k),
                context=lambda k: history.history_menu(app, win, k),
                on_delete=lambda k: app.delete_history(int(k[1:])),
                row_height=26,
                empty_text="No history",
            )
        )
    elif pane == "Downloads":
        out.append(
            ListView(
                "lib.list",
                body,
                pages.download_rows(app),
                columns=[("Name", 300), ("Folder", 300)],
                row_height=26,
                empty_text="No downloads",
            )
        )
    elif pane in ("Tags", "All Bookmarks") and not query:
        rows = (
            [Row(f"folder:{f}", [f, ""], icon="▸") for f in folders]
            if pane == "All Bookmarks"
            else []
        )
        out.append(
            ListView(
                "lib.list",
                body,
                rows,
                columns=[("Name", 300), ("Location", 300)],
                on_activate=lambda k: ui.__setitem__("lib.pane", k[7:]),
                row_height=26,
                empty_text="No tags",
            )
        )
    else:
        out += _library_bookmarks(app, win, body, pane, query)
    return Panel("library", c, out)


def _library_bookmarks(
    app: BrowserCommands, win: Window, body: Rect, folder: str, query: str
) -> list[Widget]:
    ui = app.ui(win)
    items = bookmarks.bookmark_rows(app, folder, query)
    sel = ui.get("lib.selected")
    chosen = app.bookmark(int(sel[1:])) if sel and sel.startswith("b") else None
    details_h = 96 if chosen else 0
    out: list[Widget] = [
        KeyList(
            "lib.list",
            Rect(body.x, body.y, body.w, body.h - details_h),
            [Row(f"b{b['id']}", [b["title"], b["url"]]) for b in items],
            columns=[("Name", 300), ("Location", 300)],
            selected=sel,
            on_select=lambda k: _library_select(app, win, k),
            on_activate=lambda k: bookmarks.open_bookmark(app, win, k),
            context=lambda k: (
                bookmarks.bookmark_menu(app, win, app.bookmark(int(k[1:])))
                if app.bookmark(int(k[1:]))
                else []
            ),
            on_delete=lambda k: app.delete_bookmark(int(k[1:])),
            row_height=26,
            empty_text="This folder is empty.",
        )
    ]
    if chosen:
        draft = ui.setdefault(
            "lib.draft", {"id": chosen["id"], "title": chosen["title"], "url": chosen["url"]}
        )
        if draft["id"] != chosen["id"]:
            draft.update(id=chosen["id"], title=chosen["title"], url=chosen["url"])
        y = body.bottom - details_h + 10
        for i, (field, label) in enumerate((("title", "Name:"), ("url", "URL:"))):
            out.append(Label(f"lib.{field}_label", Rect(body.x + 12, y + 38 * i, 60, 28), label))
            out.append(
                TextField(
                    f"lib.{'name' if field == 'title' else 'url'}",
                    Rect(body.x + 76, y + 38 * i, body.w - 96, 28),
                    draft[field],
                    lambda t, f=field: draft.__setitem__(f, t),
                    on_submit=lambda f=field: app.edit_bookmark(draft["id"], **{f: draft[f]}),
                )
            )
    return out


def _library_select(app: BrowserCommands, win: Window, key: str) -> None:
    ui = app.ui(win)
    ui["lib.selected"] = key
    ui.pop("lib.draft", None)


def _organize_menu(app: BrowserCommands, win: Window) -> None:
    ui = app.ui(win)
    sel = ui.get("lib.selected")
    items = [
        MenuItem("New Bookmark…", enabled=False),
        MenuItem("New Folder…", action=lambda: _library_new_folder(app, win)),
        MenuItem(
            "Delete",
            action=lambda: sel and sel.startswith("b") and app.delete_bookmark(int(sel[1:])),
            enabled=bool(sel),
            separator_before=True,
        ),
    ]
    r = win.widget("lib.organize").rect
    app.desktop.open_popup(
        items, win.to_screen(Rect(r.x, r.bottom, 0, 0)), owner=win, popup_id="menu:organize"
    )


def _library_new_folder(app: BrowserCommands, win: Window) -> None:
    def build(dlg: Window, c: Rect) -> list[Widget]:
        v = dlg.data["values"]
        return [
            Label("newfolder.label", Rect(20, c.y + 20, 60, 28), "Name:"),
            TextField(
                "newfolder.name",
                Rect(90, c.y + 20, c.w - 110, 28),
                v["name"],
                lambda t: v.__setitem__("name", t),
            ),
        ]

    def ok(values: dict[str, Any]) -> None:
        if values["name"].strip():
            app.ui(win)["lib.pane"] = app.new_folder(values["name"].strip())
            app.touch()

    dlg = dialogs.form_dialog(
        win, "New Folder", (420, 150), build, ok, {"name": "New Folder"}, ok_label="Save"
    )
    dlg.focus_id = "newfolder.name"
