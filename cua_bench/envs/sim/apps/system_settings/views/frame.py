"""The System Settings window: the sidebar of panes, the page header with its back
button, the macOS menus, and :class:`SettingsView`, which finds the page to draw among
the page groups (a ``_p_<look>_<key>`` or ``_p_<key>`` method, ``_d_<look>_<kind>`` for
a detail page such as ``app:Mail``; nav rows or filler where a page has none)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim.apps.system_settings.data import CHILDREN, EXTRA_LABELS, SIDEBAR
from cua_bench.envs.sim.apps.system_settings.views.accounts import AccountPages
from cua_bench.envs.sim.apps.system_settings.views.appearance import AppearancePages
from cua_bench.envs.sim.apps.system_settings.views.connections import ConnectionPages
from cua_bench.envs.sim.apps.system_settings.views.devices import InputDevicePages
from cua_bench.envs.sim.apps.system_settings.views.display import DisplayPages
from cua_bench.envs.sim.apps.system_settings.views.host import SettingsHost
from cua_bench.envs.sim.apps.system_settings.views.kit import PageKit
from cua_bench.envs.sim.apps.system_settings.views.power import PowerPages
from cua_bench.envs.sim.apps.system_settings.views.region import RegionPages
from cua_bench.envs.sim.apps.system_settings.views.sound import SoundPages
from cua_bench.envs.sim.apps.system_settings.widgets import Form
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import (
    Button,
    Label,
    ListView,
    Menu,
    MenuItem,
    Panel,
    Row,
    TextField,
    Widget,
)
from cua_bench.envs.sim.window import Window

GROUPS: tuple[type[PageKit], ...] = (
    ConnectionPages,
    SoundPages,
    PowerPages,
    InputDevicePages,
    RegionPages,
    AccountPages,
    DisplayPages,
    AppearancePages,
)


class SettingsView(PageKit):
    """What the app's window shows, built from the app's state on every rebuild."""

    def __init__(self, app: SettingsHost) -> None:
        super().__init__(app)
        self.pages: dict[str, Callable[..., Any]] = {}
        for group in (cls(app) for cls in GROUPS):
            for name in dir(group):
                if name.startswith(("_p_", "_d_")):
                    if name in self.pages:
                        raise RuntimeError(f"two System Settings pages named {name}")
                    self.pages[name] = getattr(group, name)

    def label_of(self, page: tuple[str, ...], i: int) -> str:
        look = self.app.theme_name
        key = page[i]
        if i == 0:
            return dict(SIDEBAR[look]).get(key, key)
        children = dict(CHILDREN.get((look, page[i - 1]), []))
        if key in children:
            return children[key]
        if key in EXTRA_LABELS:
            return EXTRA_LABELS[key].get(look, key)
        return key.partition(":")[2] or key

    def menus(self, win: Window) -> list[Menu]:
        if win.is_dialog or self.app.theme_name != "macos":
            return []
        items = [MenuItem("Back", action=lambda: self.app.back(win), shortcut=("mod", "["))]
        for i, (key, label) in enumerate(SIDEBAR["macos"]):
            items.append(
                MenuItem(label, action=lambda k=key: self.app.go(win, [k]), separator_before=i == 0)
            )
        return [
            Menu(
                "Edit",
                [MenuItem("Find", action=lambda: win.focus("search"), shortcut=("mod", "f"))],
            ),
            Menu("View", items),
        ]

    def build(self, win: Window) -> Widget:
        c = win.content()
        look = self.app.theme_name
        page = self.app.page(win)
        side_w = {"macos": 220, "windows": 250, "linux": 230}[look]
        if look != "windows":
            title = self.label_of(page, len(page) - 1)
            if win.title != title:
                win.title = title
        sidebar = self._sidebar(win, Rect(c.x, c.y, side_w, c.h))
        body = self._page(win, Rect(c.x + side_w, c.y, c.w - side_w, c.h))
        return Panel("settings", c, [sidebar, body])

    def _sidebar(self, win: Window, r: Rect) -> Widget:
        t = win.theme
        look = self.app.theme_name
        query = win.data.get("search", "").strip().lower()
        rows = [Row(k, [label]) for k, label in SIDEBAR[look] if query in label.lower()]
        kids: list[Widget] = []
        y = r.y + 10
        if look == "windows":
            kids.append(
                Label("sidebar.user", Rect(r.x + 16, y, r.w - 32, 22), "Alex Morgan", bold=True)
            )
            kids.append(
                Label(
                    "sidebar.account",
                    Rect(r.x + 16, y + 22, r.w - 32, 18),
                    "Local Account",
                    color=t.color("muted"),
                    size=12,
                )
            )
            y += 50
        placeholder = {"macos": "Search", "windows": "Find a setting", "linux": "Search"}[look]
        kids.append(
            TextField(
                "search",
                Rect(r.x + 10, y, r.w - 20, 28),
                win.data.get("search", ""),
                lambda v: win.data.__setitem__("search", v),
                placeholder=placeholder,
            )
        )
        y += 38
        kids.append(
            ListView(
                "sidebar",
                Rect(r.x + 6, y, r.w - 12, r.bottom - y - 6),
                rows,
                selected=self.app.page(win)[0],
                on_select=lambda k: self.app.go(win, [k]),
                row_height=26,
                empty_text="No Results",
            )
        )
        return Panel("sidebar.panel", r, kids, color=t.color("sidebar"))

    def _page(self, win: Window, area: Rect) -> Widget:
        look = self.app.theme_name
        page = self.app.page(win)
        f = Form(win, Rect(area.x, area.y + 12, area.w, area.h - 12))
        self._header(f, win, page)
        key = page[-1]
        kind, _, arg = key.partition(":")
        if arg:
            self.pages[f"_d_{look}_{kind}"](f, win, arg)
        else:
            fn = self.pages.get(f"_p_{look}_{key}") or self.pages.get(f"_p_{key}")
            if fn is not None:
                fn(f, win)
            elif (look, key) in CHILDREN:
                self.nav_rows(f, win)
            else:
                self._filler(f, key)
        return Panel("page", area, f.out)

    def _header(self, f: Form, win: Window, page: tuple[str, ...]) -> None:
        labels = [self.label_of(page, i) for i in range(len(page))]
        x = f.x
        if len(page) > 1:
            f.add(
                Button(
                    "page.back",
                    Rect(f.x, f.y, 32, 30),
                    "‹" if self.app.theme_name != "windows" else "←",
                    lambda: self.app.back(win),
                )
            )
            x += 42
        text = "  ›  ".join(labels) if self.app.theme_name == "windows" else labels[-1]
        f.add(Label("page.title", Rect(x, f.y, f.w - (x - f.x), 30), text, bold=True, size=18))
        f.y += 44
