"""The history: the list with its search field (Safari's and Edge's History pages,
Edge's History hub), the menu of a visit, and what opening one does."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim.apps.web_browser.data import site
from cua_bench.envs.sim.apps.web_browser.views import navigation
from cua_bench.envs.sim.apps.web_browser.views.commands import BrowserCommands
from cua_bench.envs.sim.apps.web_browser.widgets import ClickList, GlyphButton, KeyList
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Button, Label, MenuItem, Panel, Row, TextField, Widget
from cua_bench.envs.sim.window import Window


def history_rows(app: BrowserCommands, query: str) -> list[dict[str, Any]]:
    q = query.strip().casefold()
    rows = [h for h in reversed(app.state["history"])]
    return [h for h in rows if not q or q in h["url"].casefold() or q in h["title"].casefold()]


def history_menu(app: BrowserCommands, win: Window, key: str) -> list[MenuItem]:
    h = next((h for h in app.state["history"] if f"h{h['id']}" == key), None)
    if h is None:
        return []
    open_ = lambda: app.open_url(win, h["url"])  # noqa: E731
    new_tab = lambda: app.open_url(win, h["url"], new_tab=True)  # noqa: E731
    delete = lambda: app.delete_history(h["id"])  # noqa: E731
    if app.theme_name == "windows":
        return [
            MenuItem("Open in new tab", action=new_tab),
            MenuItem("Open in new window", action=lambda: app.new_window(url=h["url"])),
            MenuItem("Copy link", action=lambda: setattr(app.desktop, "clipboard", h["url"])),
            MenuItem("Delete", action=delete, separator_before=True),
            MenuItem("More from the same site", action=lambda: _search_site(app, win, h["url"])),
        ]
    if app.theme_name == "linux":
        return [
            MenuItem("Open", action=open_),
            MenuItem("Open in New Tab", action=new_tab),
            MenuItem("Delete Page", action=delete, separator_before=True),
            MenuItem("Forget About This Site", action=lambda: app.forget_site(site(h["url"]))),
        ]
    return [
        MenuItem("Open", action=open_),
        MenuItem("Open in New Tab", action=new_tab),
        MenuItem(
            "Copy",
            action=lambda: setattr(app.desktop, "clipboard", h["url"]),
            separator_before=True,
        ),
        MenuItem("Delete", action=delete),
    ]


def _search_site(app: BrowserCommands, win: Window, url: str) -> None:
    ui = app.ui(win)
    ui["hub.search"] = ui["hist.search"] = site(url)
    app.touch()


def history_view(
    app: BrowserCommands, win: Window, r: Rect, prefix: str, *, page: bool
) -> list[Widget]:
    """The history list with its search field (Safari's and Edge's pages, Edge's hub)."""
    ui = app.ui(win)
    query = ui.get(f"{prefix}.search", "")
    rows = history_rows(app, query)
    opener = lambda key: open_history(app, win, key)  # noqa: E731
    placeholder = "Search History" if app.theme_name == "macos" else "Search history"
    out: list[Widget] = []
    y = r.y
    if page:
        out.append(Label(f"{prefix}.title", Rect(r.x, y, 300, 30), "History", bold=True, size=20))
        y += 40
    out.append(
        TextField(
            f"{prefix}.search",
            Rect(r.x, y, min(360, r.w), 30),
            query,
            lambda t: ui.__setitem__(f"{prefix}.search", t),
            placeholder=placeholder,
        )
    )
    y += 42
    list_rect = Rect(r.x, y, r.w, r.bottom - y)
    lrows = [Row(f"h{h['id']}", [h["title"], h["url"]] if page else [h["title"]]) for h in rows]
    kwargs: dict[str, Any] = dict(
        selected=ui.get(f"{prefix}.selected"),
        on_select=lambda k: ui.__setitem__(f"{prefix}.selected", k),
        on_activate=opener,
        context=lambda k: history_menu(app, win, k),
        empty_text="No history" if not query else "No results",
        row_height=26,
    )
    if page:
        out.append(
            KeyList(
                f"{prefix}.list",
                list_rect,
                lrows,
                columns=[
                    ("Website" if app.theme_name == "macos" else "Title", min(380, r.w // 2)),
                    ("Address", r.w // 2),
                ],
                on_delete=lambda k: app.delete_history(int(k[1:])),
                **kwargs,
            )
        )
    else:
        out.append(ClickList(f"{prefix}.list", list_rect, lrows, **kwargs))
    return out


def open_history(app: BrowserCommands, win: Window, key: str) -> None:
    h = next((h for h in app.state["history"] if f"h{h['id']}" == key), None)
    if h is not None:
        if win.data.get("kind") == "browser":
            app.ui(win)["overlay"] = None
        app.open_url(win, h["url"])


def history_hub(app: BrowserCommands, win: Window, page: Rect) -> Widget:
    r = Rect(page.right - 392, page.y + 4, 384, page.h - 8)
    inner = Rect(r.x + 12, r.y + 44, r.w - 24, r.h - 96)
    return Panel(
        "hub",
        r,
        [
            Label("hub.title", Rect(r.x + 14, r.y + 8, 200, 28), "History", bold=True, size=15),
            GlyphButton(
                "hub.close",
                Rect(r.right - 34, r.y + 8, 26, 26),
                "×",
                lambda: navigation.close_overlay(app, win),
            ),
            *history_view(app, win, inner, "hub", page=False),
            Button(
                "hub.page",
                Rect(r.x + 12, r.bottom - 44, 180, 30),
                "Open history page",
                lambda: (
                    navigation.close_overlay(app, win),
                    app.new_tab(win, app.look.history_url),
                ),
            ),
        ],
        color=win.theme.color("menu"),
        border=win.theme.color("menu_border"),
        radius=8,
    )
