"""Windows: chrome laid out by the theme, content built by the owning app.

Widget rectangles are in window-local pixels (0, 0 is the window's top-left corner), so a
window can move without being rebuilt; the desktop converts screen points on dispatch.
"""

from __future__ import annotations

from typing import Any, Protocol

from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.text import text_width
from cua_bench.envs.sim.theme import Theme
from cua_bench.envs.sim.widgets import Menu, MenuItem, Widget

MENU_ROW = 26


class AppLike(Protocol):
    """What windows and the desktop ask of an app (``apps.base.App`` is the one kind).

    Windows and the desktop are written against this, not against the app class, so
    they sit below the apps and nothing here imports them."""

    app_id: str
    name: str
    launchable: bool
    icon_color: tuple[int, int, int]
    icon_glyph: str

    def build(self, win: Window) -> Widget: ...
    def menus(self, win: Window) -> list[Menu]: ...
    def app_menu_items(self, win: Window) -> list[MenuItem]: ...
    def activate(self) -> None: ...
    def request_close(self, win: Window) -> None: ...
    def dialog_cancel(self, win: Window) -> None: ...
    def drop_on_trash(self, win: Window, payload: Any) -> None: ...
    def quit(self) -> None: ...
    def touch(self) -> None: ...
    def sync(self) -> None: ...
    def advance(self, seconds: float) -> None: ...


class Screen(Protocol):
    """What a window uses of the desktop it is on (widgets reach more of it through
    :class:`~cua_bench.envs.sim.widgets.Host`'s ``desktop``)."""

    theme: Theme


class Window:
    """A top-level window (or a modal dialog when ``modal_for`` is set)."""

    def __init__(
        self,
        desktop: Screen,
        app: AppLike,
        id: str,
        title: str,
        rect: Rect,
        *,
        modal_for: Window | None = None,
        data: dict[str, Any] | None = None,
    ) -> None:
        self.desktop = desktop
        self.app = app
        self.id = id
        self.title = title
        self.rect = rect
        self.modal_for = modal_for
        self.data = data or {}
        self.ui: dict[str, Any] = {}
        self.focus_id: str | None = None
        self.root: Widget | None = None
        self.minimized = False
        self.maximized_from: Rect | None = None
        self.dirty = True
        self.image: Any = None  # cached rendering
        self.draw_cache: dict[str, Any] = {}  # widget id -> (cache key, pixels)
        self.closed = False

    @property
    def theme(self) -> Theme:
        return self.desktop.theme

    @property
    def is_dialog(self) -> bool:
        return self.modal_for is not None

    # ---------------------------------------------------------------- chrome layout

    def menus(self) -> list[Menu]:
        return [] if self.is_dialog else self.app.menus(self)

    @property
    def has_menu_row(self) -> bool:
        """Windows shows an app's menus in a row under the title bar."""
        return self.theme.name == "windows" and bool(self.menus())

    def title_bar(self) -> Rect:
        """Local rectangle of the title bar."""
        return Rect(0, 0, self.rect.w, self.theme.title_height)

    def menu_row(self) -> Rect | None:
        return (
            Rect(0, self.theme.title_height, self.rect.w, MENU_ROW) if self.has_menu_row else None
        )

    def content(self) -> Rect:
        """Local rectangle apps lay their widgets out in."""
        top = self.theme.title_height + (MENU_ROW if self.has_menu_row else 0)
        return Rect(0, top, self.rect.w, self.rect.h - top)

    def chrome_buttons(self) -> list[tuple[str, Rect]]:
        """(name, local rect) of close / minimize / maximize and GNOME's menu button."""
        spec = self.theme.window["buttons"]
        th = self.theme.title_height
        order = [b for b in spec["order"] if not (self.is_dialog and b != "close")]
        out: list[tuple[str, Rect]] = []
        if spec["kind"] == "traffic_lights":
            x = 12
            for name in order:
                s = spec["size"]
                out.append((name, Rect(x, (th - s) // 2, s, s)))
                x += s + spec["gap"]
        elif spec["kind"] == "glyphs":
            x = self.rect.w
            for name in reversed(order):
                x -= spec["size"]
                out.append((name, Rect(x, 0, spec["size"], th)))
        else:  # GNOME: round close button, a menu button when the app has menus
            s = spec["size"]
            x = self.rect.w - 8 - s
            out.append(("close", Rect(x, (th - s) // 2, s, s)))
            if self.menus():
                out.append(("menu", Rect(x - s - 10, (th - s) // 2, s + 4, s)))
        return out

    def menu_titles(self) -> list[tuple[Menu, Rect]]:
        """Local rectangles of the menu titles in the Windows menu row."""
        row = self.menu_row()
        if row is None:
            return []
        out, x = [], 6
        for menu in self.menus():
            w = text_width(menu.title, self.theme.font_size) + 16
            out.append((menu, Rect(x, row.y, w, row.h)))
            x += w
        return out

    # ---------------------------------------------------------------- content

    def to_local(self, x: float, y: float) -> tuple[float, float]:
        return x - self.rect.x, y - self.rect.y

    def to_screen(self, r: Rect) -> Rect:
        return r.moved(self.rect.x, self.rect.y)

    def invalidate(self) -> None:
        self.dirty = True

    def rebuild(self) -> None:
        view = self.data.get("view")  # dialogs bring their own view
        self.root = view(self) if view else self.app.build(self)
        if self.focus_id is not None and (
            self.root is None or self.root.find(self.focus_id) is None
        ):
            self.focus_id = None

    def widget(self, widget_id: str) -> Widget | None:
        # A closed window is never rebuilt: its view may close over state that is gone
        # (a dialog listing contacts since merged); whoever held on to it sees its last
        # widgets.
        if (self.root is None or self.dirty) and not self.closed:
            self.rebuild()
        return self.root.find(widget_id) if self.root else None

    def focusables(self) -> list[Widget]:
        return [w for w in (self.root.walk() if self.root else []) if w.focusable and w.enabled]

    def focus(self, widget_id: str | None) -> None:
        self.focus_id = widget_id
        self.dirty = True
