"""What the settings pages share: the stack that lays a page out, the navigation list of
Edge's and Firefox's settings with the drafts a page keeps, and the site-data rows."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim.apps.web_browser.views.commands import BrowserCommands
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Label, ListView, Row, Widget
from cua_bench.envs.sim.window import Window


class Stack:
    """Lays out a settings page top to bottom."""

    def __init__(self, x: int, y: int, w: int) -> None:
        self.x, self.y, self.w = x, y, w
        self.out: list[Widget] = []

    def heading(self, id: str, text: str, size: int = 15) -> None:
        self.y += 6
        self.out.append(Label(id, Rect(self.x, self.y, self.w, 24), text, bold=True, size=size))
        self.y += 28

    def text(self, id: str, text: str, muted: bool = False) -> None:
        self.out.append(
            Label(
                id, Rect(self.x, self.y, self.w, 22), text, color=(110, 110, 118) if muted else None
            )
        )
        self.y += 24

    def row(
        self, label_id: str, label: str, make: Callable[[Rect], Widget], width: int = 220
    ) -> None:
        """A label on the left and a control on the right of one line."""
        self.out.append(Label(label_id, Rect(self.x, self.y, self.w - width - 16, 28), label))
        self.out.append(make(Rect(self.x + self.w - width, self.y, width, 28)))
        self.y += 36

    def line(self, make: Callable[[Rect], Widget], width: int | None = None, h: int = 28) -> None:
        self.out.append(make(Rect(self.x, self.y, width or self.w, h)))
        self.y += h + 8

    def add(self, *widgets: Widget, h: int = 28) -> None:
        self.out.extend(widgets)
        self.y += h + 8


def goto_settings(app: BrowserCommands, win: Window, tab: dict[str, Any], url: str) -> None:
    drop_drafts(app, win)
    app.navigate(tab, url)


def drop_drafts(app: BrowserCommands, win: Window) -> None:
    ui = app.ui(win)
    for key in [k for k in ui if k.startswith("draft.")]:
        del ui[key]


def settings_nav(
    app: BrowserCommands,
    win: Window,
    tab: dict[str, Any],
    r: Rect,
    nav: tuple[tuple[str, str], ...],
    current: str,
    prefix: str,
) -> Widget:
    return ListView(
        "set.nav",
        Rect(r.x, r.y, 260, r.h),
        [Row(k, [label]) for k, label in nav],
        selected=current,
        on_select=lambda k: goto_settings(app, win, tab, prefix + k),
        row_height=28,
    )


def cookie_rows(app: BrowserCommands, query: str) -> list[dict[str, Any]]:
    q = query.strip().casefold()
    return [c for c in app.state["cookies"] if q in c["domain"].casefold()]
