"""What a tab shows: the local copy of a web page (search results too), the PDF viewer,
the start page, the Downloads page and the browser's own pages (History, Bookmarks,
Edge's and Firefox's settings), with the menu of a link."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim.apps.web_browser.data import file_name, folder_label, page_for, resolve
from cua_bench.envs.sim.apps.web_browser.views import (
    bookmarks,
    browser_dialogs,
    edge_settings,
    firefox_settings,
    history,
)
from cua_bench.envs.sim.apps.web_browser.views.commands import BrowserCommands
from cua_bench.envs.sim.apps.web_browser.widgets import Link
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.text import line_height, text_width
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


def page_widgets(app: BrowserCommands, win: Window, tab: dict[str, Any], r: Rect) -> list[Widget]:
    url, look = tab["url"], app.look
    if url in (look.newtab, look.private_newtab, "about:home", "about:blank", ""):
        return _start_page(app, win, tab, r)
    if url == look.history_url and app.theme_name != "linux":
        return history.history_view(app, win, r.inset(24, 16), "hist", page=True)
    if url == look.bookmarks_url and app.theme_name != "linux":
        return bookmarks.bookmarks_view(app, win, r.inset(24, 16))
    if url.startswith("edge://settings"):
        return edge_settings.edge_settings(app, win, tab, r)
    if url.startswith("about:preferences"):
        return firefox_settings.firefox_settings(app, win, tab, r)
    if url in ("edge://downloads/all", "about:downloads"):
        return _downloads_page(app, win, r)
    page = page_for(url, look)
    if page.kind == "pdf":
        return _pdf_viewer(app, win, tab, r)
    return _web_page(app, win, tab, page, r)


def _web_page(
    app: BrowserCommands, win: Window, tab: dict[str, Any], page: Any, r: Rect
) -> list[Widget]:
    z = app.zoom_of(tab["url"]) / 100
    ts, bs = max(8, int(22 * z)), max(7, int(14 * z))
    x, y, w = r.x + 32, r.y + 22, r.w - 64
    out: list[Widget] = []
    if page.kind == "search":
        engine = next(
            (
                e
                for e in ("Google", "Bing", "DuckDuckGo", "Yahoo", "Ecosia")
                if e.lower() in tab["url"]
            ),
            "Google",
        )
        out.append(
            Label(
                "page.engine",
                Rect(x, y, w, line_height(ts)),
                engine,
                bold=True,
                size=ts,
                color=(66, 133, 244),
            )
        )
        y += line_height(ts) + 10
    out.append(Label("page.title", Rect(x, y, w, line_height(ts)), page.title, bold=True, size=ts))
    y += line_height(ts) + 12
    for i, text in enumerate(page.lines):
        if y + line_height(bs) > r.bottom - 8:
            break
        out.append(Label(f"page.line.{i}", Rect(x, y, w, line_height(bs)), text, size=bs))
        y += line_height(bs) + 6
    y += 8
    for i, (text, link) in enumerate(page.links):
        if y + line_height(bs) > r.bottom - 8:
            break
        out.append(
            Link(
                f"page.link.{i}",
                Rect(x, y, min(w, text_width(text, bs) + 4), line_height(bs)),
                text,
                lambda u=link: app.navigate(tab, u),
                size=bs,
                context=lambda u=link: link_menu(app, win, u),
            )
        )
        y += line_height(bs) + 8
    return out


def link_menu(app: BrowserCommands, win: Window, url: str) -> list[MenuItem]:
    new_tab = lambda: app.new_tab(win, url)  # noqa: E731
    new_win = lambda: app.new_window(url=url)  # noqa: E731
    private = lambda: app.new_window(private=True, url=url)  # noqa: E731
    save_as = lambda: browser_dialogs.save_link_dialog(app, win, url)  # noqa: E731
    copy = lambda: setattr(app.desktop, "clipboard", url)  # noqa: E731
    if app.theme_name == "windows":
        return [
            MenuItem("Open link in new tab", action=new_tab),
            MenuItem("Open link in new window", action=new_win),
            MenuItem("Open link in InPrivate window", action=private),
            MenuItem("Save link as", action=save_as, separator_before=True),
            MenuItem("Copy link", action=copy),
        ]
    if app.theme_name == "linux":
        return [
            MenuItem("Open Link in New Tab", action=new_tab),
            MenuItem("Open Link in New Window", action=new_win),
            MenuItem("Open Link in New Private Window", action=private),
            MenuItem("Save Link As…", action=save_as, separator_before=True),
            MenuItem("Copy Link", action=copy),
        ]
    return [
        MenuItem("Open Link in New Tab", action=new_tab),
        MenuItem("Open Link in New Window", action=new_win),
        MenuItem("Download Linked File", action=lambda: app.download(url), separator_before=True),
        MenuItem("Download Linked File As…", action=save_as),
        MenuItem("Copy Link", action=copy, separator_before=True),
    ]


def _pdf_viewer(app: BrowserCommands, win: Window, tab: dict[str, Any], r: Rect) -> list[Widget]:
    name = file_name(tab["url"])
    label = {"macos": "Download", "windows": "Save", "linux": "Download"}[app.theme_name]
    bar = Rect(r.x, r.y, r.w, 36)
    sheet = Rect(r.x + r.w // 2 - 220, r.y + 52, 440, r.h - 64)
    lines = [
        Label(f"pdf.line.{i}", Rect(sheet.x + 30, sheet.y + 60 + 26 * i, 380, 20), text, size=12)
        for i, text in enumerate(
            [
                "Page 1 of 2",
                f"Document: {name}",
                "Lorem ipsum dolor sit amet,",
                "consectetur adipiscing elit.",
            ]
        )
    ]
    return [
        Panel(
            "pdf.toolbar",
            bar,
            [
                Label("pdf.name", Rect(bar.x + 14, bar.y, 400, 36), name, color=(240, 240, 240)),
                Button(
                    "pdf.download",
                    Rect(bar.right - 200, bar.y + 4, 90, 28),
                    label,
                    lambda: app.download(tab["url"]),
                ),
                Button(
                    "pdf.print",
                    Rect(bar.right - 100, bar.y + 4, 80, 28),
                    "Print",
                    lambda: browser_dialogs.print_dialog(app, win),
                ),
            ],
            color=(56, 56, 61),
        ),
        Panel(
            "pdf.back",
            Rect(r.x, r.y + 36, r.w, r.h - 36),
            [
                Panel(
                    "pdf.sheet",
                    sheet,
                    [
                        Label(
                            "pdf.heading",
                            Rect(sheet.x + 30, sheet.y + 24, 380, 26),
                            name,
                            bold=True,
                            size=16,
                        ),
                        *lines,
                    ],
                    color=(255, 255, 255),
                    border=(200, 200, 200),
                ),
            ],
            color=(82, 86, 89),
        ),
    ]


def _start_page(app: BrowserCommands, win: Window, tab: dict[str, Any], r: Rect) -> list[Widget]:
    look, url = app.theme_name, tab["url"]
    x, y, w = r.x + 60, r.y + 40, r.w - 120
    out: list[Widget] = []
    if tab["private"]:
        heading = {
            "macos": "Private Browsing Enabled",
            "windows": "InPrivate browsing",
            "linux": "You’re in a Private Window",
        }[look]
        out.append(Label("start.private", Rect(x, y, w, 30), heading, bold=True, size=20))
        y += 40
        out.append(
            Label(
                "start.private_note",
                Rect(x, y, w, 22),
                "Pages you view here won't appear in your history.",
                color=win.theme.color("muted"),
            )
        )
        y += 40
    if url == "about:blank":
        return out
    if look != "macos" or tab["private"]:
        ui = app.ui(win)
        engine = app.engine_for(tab)
        out.append(
            TextField(
                "start.search",
                Rect(x, y, min(560, w), 34),
                ui.get("start.search", ""),
                lambda t: ui.__setitem__("start.search", t),
                on_submit=lambda: _start_search(app, win, tab),
                placeholder=f"Search with {engine} or enter address"
                if look == "linux"
                else "Search the web",
            )
        )
        y += 56
    heading = "Favorites" if look == "macos" else "Shortcuts" if look == "linux" else "Quick links"
    out.append(Label("start.heading", Rect(x, y, w, 26), heading, bold=True, size=16))
    y += 34
    tiles = [b for b in app.state["bookmarks"] if b["folder"] == app.look.bar][:8]
    tx = x
    for b in tiles:
        out.append(
            Panel(
                f"start.tile.{b['id']}",
                Rect(tx, y, 110, 70),
                [
                    Link(
                        f"start.link.{b['id']}",
                        Rect(tx + 6, y + 24, 98, 22),
                        b["title"],
                        lambda u=b["url"]: app.navigate(tab, u),
                        size=12,
                        underline=False,
                    )
                ],
                color=win.theme.color("sidebar"),
                radius=8,
            )
        )
        tx += 120
        if tx + 110 > r.right - 40:
            break
    return out


def _start_search(app: BrowserCommands, win: Window, tab: dict[str, Any]) -> None:
    text = app.ui(win).pop("start.search", "")
    url = resolve(text, app.engine_for(tab))
    if url:
        app.navigate(tab, url)


def download_rows(app: BrowserCommands) -> list[Row]:
    return [
        Row(
            f"d{d['id']}",
            [d["file"], folder_label(d.get("folder") or "~/Downloads", app.theme_name)],
        )
        for d in reversed(app.state["downloads"])
    ]


def _downloads_page(app: BrowserCommands, win: Window, r: Rect) -> list[Widget]:
    return [
        Label(
            "downloads.title",
            Rect(r.x + 32, r.y + 20, 300, 30),
            "Downloads",
            bold=True,
            size=20,
        ),
        ListView(
            "downloads.list",
            Rect(r.x + 32, r.y + 64, r.w - 64, r.h - 90),
            download_rows(app),
            columns=[("Name", 320), ("Folder", 400)],
            empty_text="No downloads yet.",
        ),
    ]
