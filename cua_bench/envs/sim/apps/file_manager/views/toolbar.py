"""The toolbar of the file manager's window in each look: Finder's toolbar (back and
forward, the view buttons, Sort, the action menu, search), File Explorer's address bar
and command bar (New, Cut, Copy, Paste, Rename, Delete, Sort, View, the Recycle Bin's
commands) and the Files header bar (path bar, search, view toggle and options)."""

from __future__ import annotations

from collections.abc import Callable

from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.file_manager.data import TRASH, VIEWS
from cua_bench.envs.sim.apps.file_manager.labels import display_name
from cua_bench.envs.sim.apps.file_manager.views.commands import FileManagerCommands
from cua_bench.envs.sim.apps.file_manager.views.menus import (
    background_menu,
    context_menu,
    sort_items,
    view_items,
)
from cua_bench.envs.sim.apps.file_manager.widgets import EditField, Link, MenuButton, ToolButton
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.text import text_width
from cua_bench.envs.sim.widgets import Label, MenuItem, Panel, Widget
from cua_bench.envs.sim.window import Window


def button(
    id: str,
    x: int,
    y: int,
    w: int,
    text: str,
    action: Callable[[], None],
    *,
    primary: bool = False,
    enabled: bool = True,
) -> ToolButton:
    """A toolbar button 28 pixels high."""
    return ToolButton(id, Rect(x, y, w, 28), text, action, primary=primary, enabled=enabled)


def toolbar(cmd: FileManagerCommands, win: Window, bar: Rect, side_w: int) -> list[Widget]:
    """The look's toolbar: Finder's, File Explorer's address and command bars, the Files
    header bar."""
    return {
        "macos": _toolbar_macos,
        "windows": _toolbar_windows,
        "linux": _toolbar_linux,
    }[cmd.theme_name](cmd, win, bar, side_w)


def _search_field(cmd: FileManagerCommands, win: Window, r: Rect, placeholder: str) -> Widget:
    return EditField(
        "fm.search",
        r,
        win.data.get("search") or "",
        lambda t: cmd.set_search(win, t),
        placeholder=placeholder,
        on_cancel=lambda: cmd.cancel_search(win),
    )


def _toolbar_macos(cmd: FileManagerCommands, win: Window, bar: Rect, side_w: int) -> list[Widget]:
    y = bar.y + 8
    x = side_w + 8
    view = cmd.state.get("view")
    out: list[Widget] = [
        button(
            "fm.back",
            x,
            y,
            28,
            "‹",
            lambda: cmd.go_back(win),
            enabled=bool(win.data.get("back")),
        ),
        button(
            "fm.forward",
            x + 32,
            y,
            28,
            "›",
            lambda: cmd.go_back(win, forward=True),
            enabled=bool(win.data.get("forward")),
        ),
        Label("fm.heading", Rect(x + 70, y, 170, 28), display_name(cmd.here, win.theme), bold=True),
    ]
    vx = bar.w - 180 - 8 - 4 * 34 - 150
    for i, (key, glyph) in enumerate(zip([k for k, _ in VIEWS["macos"]], "▦☰▥▭", strict=True)):
        out.append(
            button(
                f"fm.view.{key}",
                vx + 34 * i,
                y,
                32,
                glyph,
                lambda k=key: cmd.set_view(k),
                primary=(key == view),
            )
        )
    sx = vx + 4 * 34 + 8
    out += [
        MenuButton("fm.sort", Rect(sx, y, 66, 28), "Sort ▾", lambda: sort_items(cmd, win)),
        MenuButton("fm.action", Rect(sx + 72, y, 66, 28), "⋯ ▾", lambda: _action_items(cmd, win)),
        _search_field(cmd, win, Rect(bar.w - 188, y, 180, 28), "Search"),
    ]
    return out


def _action_items(cmd: FileManagerCommands, win: Window) -> list[MenuItem]:
    sel = cmd.selected(win)
    return context_menu(cmd, win, sel) if sel else background_menu(cmd, win)


def _crumbs(cmd: FileManagerCommands, win: Window) -> list[tuple[str, str | None]]:
    """Breadcrumb segments (label, place) of the current place."""
    place = cmd.here
    if not place.startswith("~"):
        return [(display_name(place, win.theme), place)]
    out = [(display_name("~", win.theme), "~")]
    acc = "~"
    for part in place[2:].split("/") if place != "~" else []:
        acc = paths.join(acc, part)
        out.append((part, acc))
    return out


def links(
    cmd: FileManagerCommands, win: Window, x: int, y: int, max_x: int, sep: str
) -> list[Widget]:
    """The breadcrumb of the current place: a link per folder, ``sep`` between."""
    out: list[Widget] = []
    size = win.theme.font_size
    for i, (label, place) in enumerate(_crumbs(cmd, win)):
        if i:
            out.append(
                Label(f"fm.crumb_sep.{i}", Rect(x, y, 14, 28), sep, color=win.theme.color("muted"))
            )
            x += 16
        w = text_width(label, size) + 12
        if x + w > max_x:
            break
        out.append(
            Link(
                f"fm.crumb.{i}",
                Rect(x, y, w, 28),
                label,
                (lambda p=place: p and cmd.navigate(win, p)),
                align="center",
            )
        )
        x += w
    return out


def _toolbar_windows(cmd: FileManagerCommands, win: Window, bar: Rect, side_w: int) -> list[Widget]:
    y = bar.y + 8
    out: list[Widget] = [
        button(
            "fm.back",
            8,
            y,
            30,
            "←",
            lambda: cmd.go_back(win),
            enabled=bool(win.data.get("back")),
        ),
        button(
            "fm.forward",
            42,
            y,
            30,
            "→",
            lambda: cmd.go_back(win, forward=True),
            enabled=bool(win.data.get("forward")),
        ),
        button("fm.up", 76, y, 30, "↑", lambda: cmd.go_up(win), enabled=cmd.here.startswith("~/")),
    ]
    addr = Rect(116, y, bar.w - 116 - 250, 28)
    if win.data.get("location") is not None:
        out.append(
            EditField(
                "fm.location",
                addr,
                win.data["location"],
                lambda t: win.data.__setitem__("location", t),
                on_submit=lambda: cmd.submit_location(win),
                on_cancel=lambda: cmd.cancel_location(win),
            )
        )
    else:
        out.append(
            Panel(
                "fm.address",
                addr,
                [
                    Link("fm.address_bar", addr, "", lambda: cmd.start_location(win)),
                    *links(cmd, win, addr.x + 6, addr.y, addr.right - 10, "›"),
                ],
                color=win.theme.color("field"),
                border=win.theme.color("field_border"),
            )
        )
    name = display_name(cmd.here, win.theme)
    out.append(_search_field(cmd, win, Rect(bar.w - 240, y, 232, 28), f"Search {name}"))
    y2 = bar.y + 48
    sel = cmd.selected(win)
    if cmd.here == TRASH:
        out += [
            button(
                "fm.trash.empty",
                8,
                y2,
                140,
                "Empty Recycle Bin",
                lambda: cmd.confirm_empty_trash(win),
                enabled=bool(cmd.fs.trash),
            ),
            button(
                "fm.trash.restore_all",
                152,
                y2,
                130,
                "Restore all items",
                lambda: cmd.files.restore_all(),
                enabled=bool(cmd.fs.trash),
            ),
            button(
                "fm.trash.restore",
                286,
                y2,
                190,
                "Restore the selected items",
                lambda: sel and cmd.files.restore(sel),
                enabled=bool(sel),
            ),
            button(
                "fm.cmd.delete",
                480,
                y2,
                70,
                "Delete",
                lambda: sel and cmd.confirm_delete(win, sel),
                enabled=bool(sel),
            ),
        ]
        x = 560
    else:
        can = cmd.real_folder() is not None
        out += [
            MenuButton(
                "fm.cmd.new",
                Rect(8, y2, 72, 28),
                "New ▾",
                lambda: [
                    MenuItem("Folder", action=lambda: cmd.new_folder(win), enabled=can),
                    MenuItem("Shortcut", enabled=False, separator_before=True),
                    MenuItem("Text Document", enabled=False),
                ],
                enabled=can,
            ),
            button(
                "fm.cmd.cut",
                88,
                y2,
                48,
                "Cut",
                lambda: sel and cmd.copy(win, sel, cut=True),
                enabled=bool(sel),
            ),
            button(
                "fm.cmd.copy",
                140,
                y2,
                52,
                "Copy",
                lambda: sel and cmd.copy(win, sel),
                enabled=bool(sel),
            ),
            button(
                "fm.cmd.paste",
                196,
                y2,
                56,
                "Paste",
                lambda: cmd.paste(win),
                enabled=bool(cmd.pasteboard) and can,
            ),
            button(
                "fm.cmd.rename",
                256,
                y2,
                68,
                "Rename",
                lambda: sel and cmd.start_rename(win, sel),
                enabled=bool(sel),
            ),
            button(
                "fm.cmd.delete",
                328,
                y2,
                62,
                "Delete",
                lambda: sel and cmd.files.trash(sel),
                enabled=bool(sel),
            ),
        ]
        x = 400
    show = [
        MenuItem("Navigation pane", checked=True),
        MenuItem("Details pane", checked=False),
        MenuItem("Preview pane", checked=False),
        MenuItem("Item check boxes", checked=False, separator_before=True),
        MenuItem("File name extensions", checked=True),
        MenuItem(
            "Hidden items",
            action=cmd.toggle_hidden,
            checked=bool(cmd.state.get("show_hidden")),
        ),
    ]
    out += [
        MenuButton("fm.cmd.sort", Rect(x, y2, 70, 28), "Sort ▾", lambda: sort_items(cmd, win)),
        MenuButton(
            "fm.cmd.view",
            Rect(x + 76, y2, 70, 28),
            "View ▾",
            lambda: [
                *view_items(cmd),
                MenuItem("Compact view", separator_before=True),
                MenuItem("Show", submenu=show),
            ],
        ),
        MenuButton("fm.cmd.more", Rect(x + 152, y2, 40, 28), "⋯", lambda: _more_items(cmd, win)),
    ]
    return out


def _more_items(cmd: FileManagerCommands, win: Window) -> list[MenuItem]:
    sel = cmd.selected(win)
    folder = bool(sel) and not sel.startswith(TRASH) and cmd.fs.is_dir(sel)
    return [
        MenuItem(
            "Pin to Quick access",
            action=lambda: sel and cmd.files.add_favorite(sel),
            enabled=folder,
        ),
        MenuItem("Select all", enabled=False, separator_before=True),
        MenuItem("Select none", action=lambda: cmd.select(win, None)),
        MenuItem(
            "Properties",
            action=lambda: sel and cmd.properties(win, sel),
            enabled=bool(sel) and not sel.startswith(TRASH),
            separator_before=True,
        ),
        MenuItem("Options"),
    ]


def _toolbar_linux(cmd: FileManagerCommands, win: Window, bar: Rect, side_w: int) -> list[Widget]:
    y = bar.y + 9
    out: list[Widget] = [
        button(
            "fm.back",
            8,
            y,
            30,
            "‹",
            lambda: cmd.go_back(win),
            enabled=bool(win.data.get("back")),
        ),
        button(
            "fm.forward",
            42,
            y,
            30,
            "›",
            lambda: cmd.go_back(win, forward=True),
            enabled=bool(win.data.get("forward")),
        ),
    ]
    mid = Rect(side_w + 8, y, bar.w - side_w - 8 - 130, 28)
    name = display_name(cmd.here, win.theme)
    if win.data.get("location") is not None:
        out.append(
            EditField(
                "fm.location",
                mid,
                win.data["location"],
                lambda t: win.data.__setitem__("location", t),
                on_submit=lambda: cmd.submit_location(win),
                on_cancel=lambda: cmd.cancel_location(win),
            )
        )
    elif win.data.get("search_open") or win.data.get("search"):
        out.append(_search_field(cmd, win, mid, f"Search {name}"))
    else:
        out.append(
            Panel(
                "fm.pathbar",
                mid,
                links(cmd, win, mid.x + 4, mid.y, mid.right, "/"),
                color=win.theme.color("button"),
                radius=6,
            )
        )
    view = cmd.state.get("view")
    rx = bar.w - 120
    out += [
        button(
            "fm.search_toggle",
            rx,
            y,
            32,
            "⚲",
            lambda: (
                cmd.cancel_search(win) if win.data.get("search_open") else cmd.start_search(win)
            ),
            primary=bool(win.data.get("search_open")),
        ),
        button(
            "fm.view_toggle",
            rx + 38,
            y,
            32,
            "☰" if view == "grid" else "▦",
            lambda: cmd.set_view("list" if view == "grid" else "grid"),
        ),
        MenuButton("fm.view_options", Rect(rx + 74, y, 32, 28), "▾", lambda: sort_items(cmd, win)),
    ]
    return out
