"""The browser window, built from its state on every rebuild: its chrome (no menu row,
the title), the tab strip, the toolbar with the address bar, the bookmarks bar, and the
page area with its Downloads and History flyouts. What a tab shows is in ``pages``."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim.apps.web_browser.views import (
    bookmarks,
    browser_dialogs,
    history,
    menus,
    navigation,
    pages,
)
from cua_bench.envs.sim.apps.web_browser.views.commands import BrowserCommands
from cua_bench.envs.sim.apps.web_browser.widgets import (
    Backdrop,
    GlyphButton,
    InlineField,
    Link,
    TabButton,
)
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.text import text_width
from cua_bench.envs.sim.widgets import Label, ListView, MenuItem, Panel, Widget
from cua_bench.envs.sim.window import Window

TOOLBAR_H, TABS_H, BAR_H = 40, 34, 26
PRIVATE_BG = (46, 40, 64)


class BrowserWindow(Window):
    """Edge keeps its menu behind '⋯' and Firefox behind '≡' in the toolbar: no Windows
    menu row and no GNOME header-bar menu button (the shortcuts still work)."""

    @property
    def has_menu_row(self) -> bool:
        return False

    def chrome_buttons(self) -> list[tuple[str, Rect]]:
        return [(n, r) for n, r in super().chrome_buttons() if n != "menu"]


def window_title(app: BrowserCommands, win: Window) -> str:
    tab = app.active_of(win)
    title = tab["title"] if tab else app.name
    rec = app.record(win.data["wid"])
    private = bool(rec and rec["private"])
    if app.theme_name == "windows":
        return title + (" - [InPrivate]" if private else "") + app.look.app_title
    if app.theme_name == "linux":
        return title + app.look.app_title + (" Private Browsing" if private else "")
    return title


def address_text(app: BrowserCommands, win: Window, tab: dict[str, Any] | None) -> str:
    if tab is None:
        return ""
    drafts = win.data.setdefault("drafts", {})
    if tab["id"] in drafts:
        return drafts[tab["id"]]
    url, look = tab["url"], app.look
    hidden = {look.newtab, look.private_newtab, "about:home", "about:blank"}
    if app.theme_name == "macos":  # Safari's History and Bookmarks views have no URL
        hidden |= {look.history_url, look.bookmarks_url}
    return "" if url in hidden else url


def build_browser(app: BrowserCommands, win: Window) -> Widget:
    c = win.content()
    rec = app.record(win.data.get("wid"))
    tab = app.active_of(win)
    if rec is None or tab is None:
        return Panel("browser", c)
    private = rec["private"]
    children: list[Widget] = []
    y = c.y
    if app.theme_name == "macos":
        children += _toolbar(app, win, tab, Rect(c.x, y, c.w, TOOLBAR_H), private)
        children += _tab_strip(app, win, rec, Rect(c.x, y + TOOLBAR_H, c.w, TABS_H - 4), private)
        y += TOOLBAR_H + TABS_H - 4
    else:
        children += _tab_strip(app, win, rec, Rect(c.x, y, c.w, TABS_H), private)
        children += _toolbar(app, win, tab, Rect(c.x, y + TABS_H, c.w, TOOLBAR_H), private)
        y += TABS_H + TOOLBAR_H
    children += _bookmarks_bar(app, win, Rect(c.x, y, c.w, BAR_H))
    y += BAR_H
    page = Rect(c.x, y, c.w, c.bottom - y)
    children.append(
        Backdrop(
            "page",
            page,
            pages.page_widgets(app, win, tab, page),
            on_click=lambda: navigation.close_overlay(app, win),
            color=(255, 255, 255),
        )
    )
    overlay = app.ui(win).get("overlay")
    if overlay == "downloads":
        children.append(_downloads_panel(app, win, page))
    elif overlay == "history":
        children.append(history.history_hub(app, win, page))
    return Panel("browser", c, children)


def _toolbar(
    app: BrowserCommands, win: Window, tab: dict[str, Any], r: Rect, private: bool
) -> list[Widget]:
    look = app.theme_name
    fg = (240, 240, 245) if private else None
    bg = PRIVATE_BG if private else win.theme.color("sidebar")
    out: list[Widget] = [Panel("toolbar", r, color=bg, border=win.theme.color("button_border"))]
    x = r.x + 8
    cy = r.y + 6
    left = [
        ("nav.back", "←", lambda: app.go_back(win), bool(tab["back"])),
        ("nav.forward", "→", lambda: app.go_forward(win), bool(tab["forward"])),
    ]
    if look != "macos":
        left.append(("nav.reload", "↻", None, True))
    if app.settings.get("show_home_button") or look == "linux":
        left.append(("nav.home", "⌂", lambda: app.go_home(win), True))
    for wid, glyph, action, enabled in left:
        out.append(GlyphButton(wid, Rect(x, cy, 30, 28), glyph, action, color=fg, enabled=enabled))
        x += 32
    right: list[tuple[str, str, Any, int]] = []
    zoom = app.zoom_of(tab["url"])
    if zoom != int(app.settings.get("default_zoom", 100)) or zoom != 100:
        right.append(("nav.zoom", f"{zoom}%", lambda: app.zoom_step(win, 0), 52))
    right.append(("nav.bookmark", "☆", lambda: browser_dialogs.bookmark_dialog(app, win), 30))
    right.append(("nav.downloads", "↓", lambda: navigation.toggle_downloads(app, win), 30))
    if look == "macos":
        right.append(("nav.newtab", "+", lambda: app.new_tab(win), 30))
    elif look == "windows":
        right.append(("nav.more", "⋯", lambda: menus.open_toolbar_menu(app, win, "nav.more"), 30))
    else:
        right.append(("nav.menu", "≡", lambda: menus.open_toolbar_menu(app, win, "nav.menu"), 30))
    rx = r.right - 8
    for wid, glyph, action, width in reversed(right):
        rx -= width + 2
        out.append(
            GlyphButton(
                wid,
                Rect(rx, cy, width, 28),
                glyph,
                action,
                color=fg,
                size=13 if width > 30 else 15,
            )
        )
    if private:
        label = app.look.private_label
        w = text_width(label, 12) + 18
        rx -= w + 6
        out.append(
            Panel(
                "nav.private",
                Rect(rx, cy + 3, w, 22),
                [
                    Label(
                        "nav.private_label",
                        Rect(rx + 9, cy + 3, w - 12, 22),
                        label,
                        color=(255, 255, 255),
                        size=12,
                    )
                ],
                color=(120, 90, 200),
                radius=10,
            )
        )
    placeholder = {
        "macos": "Search or enter website name",
        "windows": "Search or enter web address",
        "linux": f"Search with {app.settings.get('default_search_engine')} or enter address",
    }[look]
    drafts = win.data.setdefault("drafts", {})
    out.append(
        InlineField(
            "urlbar",
            Rect(x + 8, cy, rx - x - 16, 28),
            address_text(app, win, tab),
            lambda t: drafts.__setitem__(tab["id"], t),
            on_submit=lambda: app.submit_address(win, address_text(app, win, tab)),
            on_cancel=lambda: (drafts.pop(tab["id"], None), app.touch()),
            placeholder=placeholder,
        )
    )
    return out


def _tab_strip(
    app: BrowserCommands, win: Window, rec: dict[str, Any], r: Rect, private: bool
) -> list[Widget]:
    bg = (30, 26, 44) if private else win.theme.window["title_background"][:3]
    out: list[Widget] = [Panel("tabs", r, color=bg)]
    strip = app.tabs_of(rec["id"])
    pinned = [t for t in strip if t["pinned"]]
    room = r.w - 16 - 44 * len(pinned) - (0 if app.theme_name == "macos" else 40)
    n = max(1, len(strip) - len(pinned))
    width = max(60, min(220, room // n))
    x = r.x + 8
    for tab in strip:
        w = 44 if tab["pinned"] else width
        rect = Rect(x, r.y, w, r.h)
        kids: list[Widget] = []
        if not tab["pinned"]:
            kids.append(
                GlyphButton(
                    f"tab.{tab['id']}.close",
                    Rect(rect.right - 26, rect.y + (rect.h - 20) // 2, 20, 20),
                    "×",
                    lambda t=tab: app.close_tab(win, t),
                    size=13,
                    color=(230, 230, 235) if private else None,
                )
            )
        out.append(
            TabButton(
                f"tab.{tab['id']}",
                rect,
                tab["title"],
                active=tab["id"] == rec["active"],
                pinned=tab["pinned"],
                on_select=lambda t=tab: app.select_tab(win, t),
                context=lambda t=tab: tab_menu(app, win, t),
                children=kids,
                dark=private,
            )
        )
        x += w
    if app.theme_name != "macos":
        out.append(
            GlyphButton(
                "tabs.new",
                Rect(x + 4, r.y + 4, 30, r.h - 8),
                "+",
                lambda: app.new_tab(win),
                color=(230, 230, 235) if private else None,
            )
        )
    return out


def tab_menu(app: BrowserCommands, win: Window, tab: dict[str, Any]) -> list[MenuItem]:
    pin = ("Unpin" if tab["pinned"] else "Pin") + (
        " tab" if app.theme_name == "windows" else " Tab"
    )
    toggle = lambda: app.set_pinned(tab, not tab["pinned"])  # noqa: E731
    close = lambda: app.close_tab(win, tab)  # noqa: E731
    dup = lambda: app.duplicate_tab(win, tab)  # noqa: E731
    move = lambda: app.move_tab_to_new_window(win, tab)  # noqa: E731
    bookmark = lambda: (app.select_tab(win, tab), browser_dialogs.bookmark_dialog(app, win))  # noqa: E731
    if app.theme_name == "windows":
        return [
            MenuItem("New tab to the right", action=lambda: app.new_tab(win)),
            MenuItem("Reload"),
            MenuItem("Duplicate tab", action=dup),
            MenuItem(pin, action=toggle),
            MenuItem("Add tab to favorites", action=bookmark, separator_before=True),
            MenuItem("Move tab to new window", action=move),
            MenuItem("Close tab", action=close, separator_before=True),
        ]
    if app.theme_name == "linux":
        return [
            MenuItem("New Tab", action=lambda: app.new_tab(win)),
            MenuItem("Reload Tab"),
            MenuItem(pin, action=toggle, separator_before=True),
            MenuItem("Duplicate Tab", action=dup),
            MenuItem("Bookmark Tab…", action=bookmark),
            MenuItem("Move to New Window", action=move),
            MenuItem("Close Tab", action=close, separator_before=True),
        ]
    return [
        MenuItem("New Tab", action=lambda: app.new_tab(win)),
        MenuItem(pin, action=toggle, separator_before=True),
        MenuItem("Duplicate Tab", action=dup),
        MenuItem("Move Tab to New Window", action=move),
        MenuItem("Add Bookmark…", action=bookmark),
        MenuItem("Close Tab", action=close, separator_before=True),
    ]


def _bookmarks_bar(app: BrowserCommands, win: Window, r: Rect) -> list[Widget]:
    out: list[Widget] = [
        Panel("bar", r, color=win.theme.color("field"), border=win.theme.color("button_border"))
    ]
    items = [b for b in app.state["bookmarks"] if b["folder"] == app.look.bar]
    x = r.x + 10
    for b in items:
        w = min(160, text_width(b["title"], 12) + 14)
        if x + w > r.right - 10:
            break
        out.append(
            Link(
                f"bar.{b['id']}",
                Rect(x, r.y + 2, w, r.h - 4),
                b["title"],
                lambda u=b["url"]: app.open_url(win, u),
                size=12,
                color=win.theme.color("text"),
                underline=False,
                context=lambda b=b: bookmarks.bookmark_menu(app, win, b),
            )
        )
        x += w + 6
    if not items:
        hint = {
            "macos": "Favorites Bar",
            "windows": "For quick access, place your favorites here on the favorites bar.",
            "linux": "For quick access, place your bookmarks here on the bookmarks toolbar.",
        }[app.theme_name]
        out.append(
            Label(
                "bar.empty",
                Rect(x, r.y, r.w - 20, r.h),
                hint,
                color=win.theme.color("muted"),
                size=12,
            )
        )
    return out


def _downloads_panel(app: BrowserCommands, win: Window, page: Rect) -> Widget:
    r = Rect(page.right - 372, page.y + 4, 360, 260)
    close = GlyphButton(
        "dl.close",
        Rect(r.right - 32, r.y + 6, 24, 24),
        "×",
        lambda: navigation.close_overlay(app, win),
    )
    return Panel(
        "dl.panel",
        r,
        [
            Label("dl.title", Rect(r.x + 14, r.y + 6, 200, 26), "Downloads", bold=True),
            close,
            ListView(
                "dl.list",
                Rect(r.x + 8, r.y + 38, r.w - 16, r.h - 48),
                pages.download_rows(app),
                empty_text="No downloads yet.",
            ),
        ],
        color=win.theme.color("menu"),
        border=win.theme.color("menu_border"),
        radius=8,
    )
