"""The file manager's window, built from state: the toolbar (``toolbar``), the sidebar
(``sidebar``), the place shown in the current view (list / details table, icon grid,
Finder's columns and gallery, File Explorer's Home), the inline rename field and the
status / path bar."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.file_manager.data import COLUMNS, GRIDS, TRASH
from cua_bench.envs.sim.apps.file_manager.labels import display_name
from cua_bench.envs.sim.apps.file_manager.views.commands import FileManagerCommands
from cua_bench.envs.sim.apps.file_manager.views.menus import background_menu, context_menu
from cua_bench.envs.sim.apps.file_manager.views.sidebar import sidebar
from cua_bench.envs.sim.apps.file_manager.views.toolbar import button, links, toolbar
from cua_bench.envs.sim.apps.file_manager.widgets import (
    EditField,
    Entry,
    FileGrid,
    FileTable,
    IconView,
)
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Label, ListView, MenuItem, Panel, Widget
from cua_bench.envs.sim.window import Window


def build(cmd: FileManagerCommands, win: Window) -> Widget:
    """The main window: toolbar, sidebar, the place shown and the status / path bar."""
    c = win.content()
    look = cmd.theme_name
    bar_h = {"macos": 44, "windows": 84, "linux": 46}[look]
    side_w = {"macos": 170, "windows": 200, "linux": 180}[look]
    status_h = 24
    top = c.y + bar_h
    children: list[Widget] = [
        Panel("fm.toolbar_bg", Rect(0, c.y, c.w, bar_h), color=win.theme.color("sidebar")),
        *toolbar(cmd, win, Rect(0, c.y, c.w, bar_h), side_w),
        sidebar(cmd, win, Rect(0, top, side_w, c.bottom - top)),
    ]
    main = Rect(side_w + 1, top, c.w - side_w - 1, c.bottom - top - status_h)
    children += _main(cmd, win, main)
    children.append(_status(cmd, win, Rect(side_w + 1, c.bottom - status_h, main.w, status_h)))
    if win.focus_id is None:
        win.focus_id = "fm.files"
    return Panel("fm", c, children)


def _status(cmd: FileManagerCommands, win: Window, r: Rect) -> Widget:
    look = cmd.theme_name
    entries = cmd.files.entries(win)
    sel = cmd.selected(win)
    chosen = next((e for e in entries if e.key == sel), None)
    n = len(entries)
    count = f"{n} item" + ("" if n == 1 else "s")
    muted = win.theme.color("muted")
    children: list[Widget] = []
    if look == "macos":
        if cmd.here.startswith("~"):
            children.append(
                Label(
                    "fm.path_root",
                    Rect(r.x + 8, r.y, 150, r.h),
                    "Macintosh HD › Users ›",
                    color=muted,
                    size=12,
                )
            )
            children += links(cmd, win, r.x + 152, r.y - 2, r.right - 140, "›")
        children.append(
            Label(
                "fm.status",
                Rect(r.right - 130, r.y, 122, r.h),
                count,
                color=muted,
                size=12,
                align="right",
            )
        )
    elif look == "windows":
        text = count + (f"    1 item selected  {chosen.size}" if chosen else "")
        children.append(
            Label("fm.status", Rect(r.x + 8, r.y, r.w - 16, r.h), text, color=muted, size=12)
        )
    else:
        text = f"“{chosen.name}” selected ({chosen.size})" if chosen else count
        children.append(
            Label(
                "fm.status",
                Rect(r.x + 8, r.y, r.w - 16, r.h),
                text,
                color=muted,
                size=12,
                align="right",
            )
        )
    return Panel("fm.statusbar", r, children, color=win.theme.color("sidebar"))


def _main(cmd: FileManagerCommands, win: Window, r: Rect) -> list[Widget]:
    look = cmd.theme_name
    place = cmd.here
    out: list[Widget] = []
    search = (win.data.get("search") or "").strip()
    if search:
        scope = display_name(place if cmd.fs.is_dir(place) else "~", win.theme)
        text = {
            "macos": f"Searching “{scope}”",
            "windows": f"Search results in {scope}",
            "linux": f"Results in {scope}",
        }[look]
        out.append(
            Label(
                "fm.search_scope",
                Rect(r.x + 10, r.y, r.w - 20, 26),
                text,
                color=win.theme.color("muted"),
            )
        )
        r = Rect(r.x, r.y + 26, r.w, r.h - 26)
    elif place == TRASH and look != "windows":
        out += _trash_banner(cmd, win, r)
        r = Rect(r.x, r.y + 40, r.w, r.h - 40)
    elif place == "home" and look == "windows":
        return out + _windows_home(cmd, win, r)
    entries = cmd.files.entries(win)
    view = cmd.state.get("view")
    real = place.startswith("~") and not search
    if look == "macos" and view == "columns" and real:
        out += _columns(cmd, win, r, entries)
    elif look == "macos" and view == "gallery" and real:
        out += _gallery(cmd, win, r, entries)
    else:
        out.append(_file_widget(cmd, win, r, entries))
    return out + _rename_overlay(cmd, win, out)


def _trash_banner(cmd: FileManagerCommands, win: Window, r: Rect) -> list[Widget]:
    sel = cmd.selected(win)
    out: list[Widget] = [
        Panel("fm.trash.banner", Rect(r.x, r.y, r.w, 40), color=win.theme.color("sidebar")),
        Label(
            "fm.trash.title",
            Rect(r.x + 12, r.y + 6, 200, 28),
            display_name(TRASH, win.theme),
            bold=True,
        ),
    ]
    if cmd.theme_name == "linux":
        out.append(
            button(
                "fm.trash.restore",
                r.right - 210,
                r.y + 6,
                80,
                "Restore",
                lambda: sel and cmd.files.restore(sel),
                enabled=bool(sel),
            )
        )
    label = "Empty" if cmd.theme_name == "macos" else "Empty Trash"
    out.append(
        button(
            "fm.trash.empty",
            r.right - 120,
            r.y + 6,
            108,
            label,
            lambda: cmd.confirm_empty_trash(win),
            enabled=bool(cmd.fs.trash),
        )
    )
    return out


def _list_kwargs(cmd: FileManagerCommands, win: Window) -> dict[str, Any]:
    look = cmd.theme_name
    empty = {"macos": "", "windows": "This folder is empty.", "linux": "Folder is Empty"}[look]
    if cmd.here == TRASH:
        empty = {"macos": "", "windows": "", "linux": "Trash is Empty"}[look]
    return {
        "selected": win.data.get("selected"),
        "on_select": lambda k: cmd.select(win, k),
        "on_activate": lambda k: cmd.activate_entry(win, k),
        "context": lambda k: context_menu(cmd, win, k),
        "draggable": True,
        "on_drop": lambda p, k: cmd.files.drop_on_files(p, k),
        "on_background": lambda: background_menu(cmd, win),
        "on_type_text": lambda t: cmd.type_select(win, t),
        "on_key_fallback": lambda k, m: cmd.handle_key(win, k, m),
        "on_blank": lambda: cmd.select(win, None),
        "look": look,
        "empty_text": empty,
    }


def _columns_for(cmd: FileManagerCommands, win: Window) -> list[tuple[str, int, str]]:
    look = cmd.theme_name
    cols = list(COLUMNS[look])
    place = cmd.here
    if place == TRASH:
        where = "Original Location" if look != "linux" else "Original Location"
        cols.insert(1, (where, 220, "where"))
        if look == "windows":
            cols[2] = ("Date Deleted", 150, "date_modified")
    elif win.data.get("search") or not place.startswith("~"):
        cols.insert(
            1,
            ({"macos": "Where", "windows": "Folder", "linux": "Location"}[look], 150, "where"),
        )
    if look == "linux" and place != TRASH:
        cols.append(("", 34, "star"))
    return cols


def _file_widget(cmd: FileManagerCommands, win: Window, r: Rect, entries: list[Entry]) -> Widget:
    look = cmd.theme_name
    view = cmd.state.get("view")
    grid = GRIDS.get((look, view))
    if look == "windows" and view == "content":
        grid = (r.w - 24, 58, "content")
    kw = _list_kwargs(cmd, win)
    if grid:
        return FileGrid("fm.files", r, entries, cell=grid[:2], style=grid[2], **kw)
    cols = _columns_for(cmd, win)

    def cells(e: Entry) -> list[str]:
        values = {
            "name": e.name,
            "where": e.where,
            "date_modified": e.date,
            "size": e.size,
            "kind": e.kind,
            "star": "★" if "starred" in e.tags else "☆",
        }
        return [values[k] for _, _, k in cols]

    return FileTable(
        "fm.files",
        r,
        entries,
        cols,
        cells,
        sort_by=cmd.state.get("sort_by"),
        on_sort=lambda k: cmd.set_sort(k, k == cmd.state.get("sort_by") and not cmd.sort_reverse),
        on_star=lambda k: cmd.files.toggle_mark(k, "starred"),
        **kw,
    )


def _columns(cmd: FileManagerCommands, win: Window, r: Rect, entries: list[Entry]) -> list[Widget]:
    """Finder's column view: one column per folder from the home folder down."""
    chain = ["~"]
    for part in cmd.here[2:].split("/") if cmd.here != "~" else []:
        chain.append(paths.join(chain[-1], part))
    width = 210
    fit = max(1, r.w // width)
    shown = list(range(len(chain)))[-fit:]
    out: list[Widget] = []
    kw = _list_kwargs(cmd, win)
    for pos, i in enumerate(shown):
        col = Rect(
            r.x + pos * width, r.y, width - 1 if i < len(chain) - 1 else r.w - pos * width, r.h
        )
        folder = chain[i]
        if i == len(chain) - 1:
            out.append(FileTable("fm.files", col, entries, [], lambda e: [e.name], **kw))
            continue
        listed = cmd.files.sorted(
            [
                cmd.files.entry(paths.join(folder, n))
                for n, _ in cmd.fs.listdir(folder)
                if cmd.files.visible(n)
            ]
        )

        def pick(key: str, folder: str = folder) -> None:
            if cmd.fs.is_dir(key):
                cmd.navigate(win, key)
            else:
                cmd.navigate(win, folder)
                cmd.select(win, key)

        out.append(
            FileTable(
                f"fm.col.{i}",
                col,
                listed,
                [],
                lambda e: [e.name],
                **{**kw, "selected": chain[i + 1], "on_select": pick, "on_activate": pick},
            )
        )
    return out


def _gallery(cmd: FileManagerCommands, win: Window, r: Rect, entries: list[Entry]) -> list[Widget]:
    sel = cmd.selected(win)
    shown = next((e for e in entries if e.key == sel), entries[0] if entries else None)
    strip_h = 130
    out: list[Widget] = [
        Panel("fm.preview", Rect(r.x, r.y, r.w, r.h - strip_h), color=win.theme.color("field"))
    ]
    if shown is not None:
        side = min(160, r.h - strip_h - 80)
        out += [
            IconView(
                "fm.preview.icon",
                Rect(r.x + (r.w - side) // 2, r.y + 20, side, side),
                shown,
                cmd.theme_name,
            ),
            Label(
                "fm.preview.name",
                Rect(r.x + 10, r.y + side + 30, r.w - 20, 22),
                shown.name,
                bold=True,
                align="center",
            ),
            Label(
                "fm.preview.info",
                Rect(r.x + 10, r.y + side + 52, r.w - 20, 22),
                f"{shown.kind} – {shown.size}" if shown.size else shown.kind,
                color=win.theme.color("muted"),
                align="center",
            ),
        ]
    out.append(
        FileGrid(
            "fm.files",
            Rect(r.x, r.bottom - strip_h, r.w, strip_h),
            entries,
            cell=(96, 116),
            style="icon",
            **_list_kwargs(cmd, win),
        )
    )
    return out


def _windows_home(cmd: FileManagerCommands, win: Window, r: Rect) -> list[Widget]:
    pinned = [
        cmd.files.entry(p) for p in cmd.state.get("sidebar_favorites", []) if cmd.fs.is_dir(p)
    ]
    kw = _list_kwargs(cmd, win)
    favorites = cmd.files.entries(win)
    cols = [
        ("Name", 260, "name"),
        ("Date modified", 160, "date_modified"),
        ("File location", 220, "where"),
    ]
    return [
        Label("fm.home.quick", Rect(r.x + 12, r.y + 6, 300, 24), "Quick access", bold=True),
        FileGrid(
            "fm.home.pinned",
            Rect(r.x, r.y + 30, r.w, 140),
            pinned,
            cell=(220, 62),
            style="tile",
            **{
                **kw,
                "context": lambda k: [
                    MenuItem("Open", action=lambda: cmd.navigate(win, k)),
                    MenuItem(
                        "Unpin from Quick access", action=lambda: cmd.files.remove_favorite(k)
                    ),
                ],
            },
        ),
        Label("fm.home.favorites", Rect(r.x + 12, r.y + 176, 300, 24), "Favorites", bold=True),
        FileTable(
            "fm.files",
            Rect(r.x, r.y + 202, r.w, r.h - 202),
            favorites,
            cols,
            lambda e: [e.name, e.date, e.where],
            **{**kw, "empty_text": "After you've favorited some files, we'll show them here."},
        ),
    ]


def _rename_overlay(cmd: FileManagerCommands, win: Window, widgets: list[Widget]) -> list[Widget]:
    """The inline name field over the item being renamed (Finder, File Explorer)."""
    key = win.data.get("renaming")
    lv = next((w.find("fm.files") for w in widgets if w.find("fm.files")), None)
    if not key or not isinstance(lv, ListView):
        return []
    r = lv.row_rect(key, win)
    if r is None:
        return []
    if isinstance(lv, FileTable):
        name_w = lv.columns[0][1] if lv.columns else r.w
        field = Rect(r.x + 26, r.y, min(name_w, r.w) - 30, r.h)
    elif isinstance(lv, FileGrid) and lv.style == "icon":
        field = Rect(r.x - 24, r.bottom - 30, r.w + 48, 26)
    else:
        field = Rect(r.x + 52, r.y + (r.h - 26) // 2, r.w - 56, 26)
    return [
        EditField(
            "fm.rename",
            field,
            win.data.get("rename_text", ""),
            lambda t: win.data.__setitem__("rename_text", t),
            on_submit=lambda: cmd.commit_rename(win),
            on_cancel=lambda: cmd.cancel_rename(win),
        )
    ]
