"""The sidebar: its places in each look (Finder's Favorites, Locations and Tags, File
Explorer's Home, Quick access and This PC, the Files sidebar), the list widget, and the
menu a right-click on a place opens."""

from __future__ import annotations

from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.file_manager.data import TRASH, USER
from cua_bench.envs.sim.apps.file_manager.labels import display_name
from cua_bench.envs.sim.apps.file_manager.views.commands import FileManagerCommands
from cua_bench.envs.sim.apps.file_manager.widgets import TAG_COLORS, Sidebar
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.theme import Theme
from cua_bench.envs.sim.widgets import MenuItem, Row, Widget
from cua_bench.envs.sim.window import Window


def sidebar_rows(theme: Theme, favorites: list[str]) -> list[tuple[str, str, str, str | None]]:
    """(row key, label, icon, place) of the sidebar; headers have no place."""
    look = theme.name
    favs = [
        (f"fav:{p}", display_name(p, theme), "home" if p == "~" else "folder", p) for p in favorites
    ]
    trash = ("trash", theme.labels.get("trash", "Trash"), "trash", TRASH)
    if look == "macos":
        return [
            ("hdr:favorites", "Favorites", "", None),
            ("recents", "Recents", "recent", "recents"),
            *favs,
            ("hdr:locations", "Locations", "", None),
            trash,
            ("hdr:tags", "Tags", "", None),
            *[(f"tag:{c}", c, f"tag:{c}", f"tag:{c}") for c in TAG_COLORS],
        ]
    if look == "windows":
        return [
            ("home", "Home", "home", "home"),
            ("hdr:quick", "Quick access", "", None),
            *favs,
            ("hdr:pc", "This PC", "", None),
            ("pc:~", USER, "home", "~"),
            *[(f"pc:~/{f}", f, "folder", f"~/{f}") for f in paths.HOME_FOLDERS],
            trash,
        ]
    return [
        ("recents", "Recent", "recent", "recents"),
        ("starred", "Starred", "star", "starred"),
        ("home", "Home", "home", "~"),
        *favs,
        trash,
        ("other", "Other Locations", "", None),
    ]


def sidebar(cmd: FileManagerCommands, win: Window, r: Rect) -> Widget:
    rows = sidebar_rows(win.theme, cmd.state.get("sidebar_favorites", []))
    places = {k: p for k, _, _, p in rows}

    def choose(key: str) -> None:
        if places.get(key):
            cmd.navigate(win, places[key])

    current = cmd.sidebar_key(cmd.here) if not win.data.get("search") else None
    return Sidebar(
        "fm.sidebar",
        r,
        [Row(k, [label], bold=k.startswith("hdr:"), muted=p is None) for k, label, _, p in rows],
        icons={k: icon for k, _, icon, _ in rows},
        selected=current,
        on_select=choose,
        context=lambda k: sidebar_context(cmd, win, k),
        on_drop=lambda payload, key: cmd.files.drop_on_sidebar(payload, key, places),
        on_key_fallback=lambda k, m: cmd.handle_key(win, k, m),
        look=cmd.theme_name,
    )


def sidebar_context(cmd: FileManagerCommands, win: Window, key: str) -> list[MenuItem]:
    rows = sidebar_rows(win.theme, cmd.state.get("sidebar_favorites", []))
    place = {k: p for k, _, _, p in rows}.get(key)
    look = cmd.theme_name
    if not place or not key.startswith("fav:"):
        return [MenuItem("Open", action=lambda: place and cmd.navigate(win, place))]
    label = {
        "macos": "Remove from Sidebar",
        "windows": "Unpin from Quick access",
        "linux": "Remove from Bookmarks",
    }[look]
    return [
        MenuItem("Open", action=lambda: cmd.navigate(win, place)),
        MenuItem(label, action=lambda: cmd.files.remove_favorite(place), separator_before=True),
    ]
