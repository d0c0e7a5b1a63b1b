"""The file manager's menus: the menu bar (Finder), the header-bar menu (Files), and
the context menus of items, empty space and the Trash, in each OS's words."""

from __future__ import annotations

from collections.abc import Callable

from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.file_manager.data import SORTS, TRASH, VIEWS, app_label
from cua_bench.envs.sim.apps.file_manager.labels import location_label
from cua_bench.envs.sim.apps.file_manager.views.commands import FileManagerCommands
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Menu, MenuItem
from cua_bench.envs.sim.window import Window


def submenu(win: Window, items: list[MenuItem]) -> Callable[[], None]:
    """An item that opens a follow-up menu where the pointer is (Sort By ›, Show ›)."""

    def open_it() -> None:
        x, y = win.desktop.pointer
        win.desktop.open_popup(
            items, Rect(int(x) + 40, int(y) - 8, 0, 0), owner=win, popup_id="ctx:submenu"
        )

    return open_it


def _editing(win: Window) -> bool:
    """A text field has focus: Copy, Paste and Select All belong to it."""
    return win.focus_id in ("fm.rename", "fm.search", "fm.location")


def sort_items(cmd: FileManagerCommands, win: Window) -> list[MenuItem]:
    key = cmd.state.get("sort_by")
    return [
        MenuItem(
            label,
            action=lambda k=k, r=r: cmd.set_sort(k, r),
            checked=(k == key and r == cmd.sort_reverse),
        )
        for label, k, r in SORTS[cmd.theme_name]
    ]


def view_items(cmd: FileManagerCommands) -> list[MenuItem]:
    view = cmd.state.get("view")
    look = cmd.theme_name
    out = []
    for i, (key, label) in enumerate(VIEWS[look], start=1):
        shortcut = {"macos": ("mod", str(i)), "windows": ("mod", "shift", str(i))}.get(look)
        out.append(
            MenuItem(
                label,
                action=lambda k=key: cmd.set_view(k),
                checked=(key == view),
                shortcut=shortcut,
            )
        )
    return out


def app_menu_items(cmd: FileManagerCommands, win: Window) -> list[MenuItem]:
    """Finder's app menu: Empty Trash…"""
    if win.is_dialog:
        return []
    return [
        MenuItem(
            "Empty Trash…",
            action=lambda: cmd.confirm_empty_trash(win),
            shortcut=("mod", "shift", "backspace"),
            enabled=bool(cmd.fs.trash),
        )
    ]


def menus(cmd: FileManagerCommands, win: Window) -> list[Menu]:
    """The menu bar: Finder's File, Edit, View and Go, the Files header-bar menu."""
    look = cmd.theme_name
    if look == "windows":
        return []  # File Explorer: a command bar instead of a menu bar
    sel = cmd.selected(win)
    editing = _editing(win)
    in_trash = cmd.here == TRASH
    alt = "alt" in win.desktop.held

    def on(fn: Callable[[str], None]) -> Callable[[], None]:
        return lambda: sel and fn(sel)

    def sc(*keys: str) -> tuple[str, ...] | None:
        return None if editing else keys

    if look == "linux":
        return [
            Menu(
                "Files",
                [
                    MenuItem(
                        "New Folder…",
                        action=lambda: cmd.new_folder(win),
                        shortcut=("mod", "shift", "n"),
                        enabled=cmd.real_folder() is not None,
                    ),
                    MenuItem(
                        "Show Hidden Files",
                        action=cmd.toggle_hidden,
                        shortcut=("mod", "h"),
                        checked=bool(cmd.state.get("show_hidden")),
                        separator_before=True,
                    ),
                    MenuItem(
                        "Bookmark This Location",
                        shortcut=sc("mod", "d"),
                        action=lambda: cmd.files.add_favorite(cmd.real_folder() or ""),
                        enabled=cmd.real_folder() is not None,
                    ),
                    MenuItem(
                        "Properties",
                        action=on(lambda k: cmd.properties(win, k)),
                        enabled=bool(sel) and not in_trash,
                        separator_before=True,
                    ),
                    MenuItem("Keyboard Shortcuts", separator_before=True),
                    MenuItem("About Files"),
                ],
            )
        ]
    if in_trash:
        delete = MenuItem(
            "Put Back",
            action=on(lambda k: cmd.files.restore(k)),
            shortcut=sc("mod", "backspace"),
            enabled=bool(sel),
            separator_before=True,
        )
    elif alt:
        delete = MenuItem(
            "Delete Immediately…",
            action=on(lambda k: cmd.confirm_delete(win, k)),
            shortcut=sc("mod", "alt", "backspace"),
            enabled=bool(sel),
            separator_before=True,
        )
    else:
        delete = MenuItem(
            "Move to Trash",
            action=on(lambda k: cmd.files.trash(k)),
            shortcut=sc("mod", "backspace"),
            enabled=bool(sel),
            separator_before=True,
        )
    real = bool(sel) and not in_trash
    name = paths.name(sel) if sel and not in_trash else ""
    file_menu = [
        MenuItem(
            "New Folder",
            action=lambda: cmd.new_folder(win),
            shortcut=("mod", "shift", "n"),
            enabled=cmd.real_folder() is not None,
        ),
        MenuItem(
            "Open",
            action=on(lambda k: cmd.activate_entry(win, k)),
            shortcut=sc("mod", "o"),
            enabled=real,
        ),
        MenuItem(
            "Get Info",
            action=on(lambda k: cmd.info_dialog(win, k)),
            shortcut=("mod", "i"),
            enabled=real,
            separator_before=True,
        ),
        MenuItem("Rename", action=on(lambda k: cmd.start_rename(win, k)), enabled=real),
        MenuItem(
            f"Compress “{name}”" if name else "Compress",
            enabled=real,
            action=on(lambda k: cmd.compress_now(win, k)),
        ),
        MenuItem(
            "Duplicate",
            action=on(lambda k: cmd.duplicate(win, k)),
            shortcut=sc("mod", "d"),
            enabled=real,
        ),
        MenuItem(
            "Add to Sidebar",
            action=on(cmd.files.add_favorite),
            shortcut=("ctrl", "mod", "t"),
            enabled=real and cmd.fs.is_dir(sel or ""),
            separator_before=True,
        ),
        delete,
        MenuItem(
            "Tags…",
            action=on(lambda k: cmd.tags_dialog(win, k)),
            enabled=real,
            separator_before=True,
        ),
        MenuItem(
            "Find",
            action=lambda: cmd.start_search(win),
            shortcut=sc("mod", "f"),
            separator_before=True,
        ),
    ]
    edit_menu = [
        MenuItem(
            "Copy",
            action=on(lambda k: cmd.copy(win, k)),
            shortcut=sc("mod", "c"),
            enabled=real,
        ),
        MenuItem(
            "Move Item Here",
            action=lambda: cmd.paste(win, move=True),
            shortcut=sc("mod", "alt", "v"),
            enabled=bool(cmd.pasteboard),
        )
        if alt
        else MenuItem(
            "Paste Item",
            action=lambda: cmd.paste(win),
            shortcut=sc("mod", "v"),
            enabled=bool(cmd.pasteboard) and cmd.real_folder() is not None,
        ),
        MenuItem("Select All", shortcut=sc("mod", "a"), enabled=False),
    ]
    view_menu = [
        *view_items(cmd),
        MenuItem("Sort By", action=submenu(win, sort_items(cmd, win)), separator_before=True),
    ]
    go_menu = [
        MenuItem(
            "Back",
            action=lambda: cmd.go_back(win),
            shortcut=sc("mod", "["),
            enabled=bool(win.data.get("back")),
        ),
        MenuItem(
            "Forward",
            action=lambda: cmd.go_back(win, forward=True),
            shortcut=sc("mod", "]"),
            enabled=bool(win.data.get("forward")),
        ),
        MenuItem(
            "Enclosing Folder",
            action=lambda: cmd.go_up(win),
            shortcut=("mod", "up"),
            enabled=cmd.here.startswith("~/"),
        ),
        MenuItem(
            "Recents",
            action=lambda: cmd.navigate(win, "recents"),
            shortcut=("mod", "shift", "f"),
            separator_before=True,
        ),
        MenuItem(
            "Documents",
            action=lambda: cmd.navigate(win, "~/Documents"),
            shortcut=("mod", "shift", "o"),
        ),
        MenuItem(
            "Desktop",
            action=lambda: cmd.navigate(win, "~/Desktop"),
            shortcut=("mod", "shift", "d"),
        ),
        MenuItem(
            "Downloads",
            action=lambda: cmd.navigate(win, "~/Downloads"),
            shortcut=("mod", "alt", "l"),
        ),
        MenuItem("Home", action=lambda: cmd.navigate(win, "~"), shortcut=("mod", "shift", "h")),
        MenuItem(
            "Go to Folder…",
            action=lambda: cmd.go_to_folder_dialog(win),
            shortcut=("mod", "shift", "g"),
            separator_before=True,
        ),
    ]
    return [
        Menu("File", file_menu),
        Menu("Edit", edit_menu),
        Menu("View", view_menu),
        Menu("Go", go_menu),
    ]


def open_with_items(cmd: FileManagerCommands, win: Window, key: str) -> list[MenuItem]:
    look = cmd.theme_name
    items = [
        MenuItem(app_label(a, look), action=lambda a=a: cmd.open_file(key, a))
        for a in cmd.files.app_choices(key)
    ]
    other = "Other…" if look == "macos" else "Choose another app"
    items.append(
        MenuItem(other, action=lambda: cmd.chooser_dialog(win, key), separator_before=True)
    )
    return items


def context_menu(cmd: FileManagerCommands, win: Window, key: str) -> list[MenuItem]:
    """Right-click on an item, in this OS's words."""
    look = cmd.theme_name
    cmd.select(win, key)
    if key.startswith(TRASH):
        return _trash_context(cmd, win, key)
    is_dir = cmd.fs.is_dir(key)
    name = paths.name(key)
    tags = cmd.files.tags_of(key)
    open_item = MenuItem("Open", action=lambda: cmd.activate_entry(win, key))
    if look == "macos":
        items = [
            open_item,
            MenuItem(
                "Open With",
                action=submenu(win, open_with_items(cmd, win, key)),
                enabled=not is_dir,
            ),
            MenuItem("Move to Trash", action=lambda: cmd.files.trash(key), separator_before=True),
            MenuItem("Get Info", action=lambda: cmd.info_dialog(win, key), separator_before=True),
            MenuItem("Rename", action=lambda: cmd.start_rename(win, key)),
            MenuItem(f"Compress “{name}”", action=lambda: cmd.compress_now(win, key)),
            MenuItem("Duplicate", action=lambda: cmd.duplicate(win, key)),
            MenuItem(f"Copy “{name}”", action=lambda: cmd.copy(win, key), separator_before=True),
            MenuItem("Tags…", action=lambda: cmd.tags_dialog(win, key), separator_before=True),
        ]
        return items
    if look == "windows":
        fav = "favorite" in tags
        items = [
            open_item,
            MenuItem(
                "Open with",
                action=submenu(win, open_with_items(cmd, win, key)),
                enabled=not is_dir,
            ),
            MenuItem("Cut", action=lambda: cmd.copy(win, key, cut=True), separator_before=True),
            MenuItem("Copy", action=lambda: cmd.copy(win, key)),
            MenuItem("Rename", action=lambda: cmd.start_rename(win, key)),
            MenuItem("Delete", action=lambda: cmd.files.trash(key)),
            MenuItem(
                "Compress to ZIP file",
                action=lambda: cmd.compress_now(win, key),
                separator_before=True,
            ),
            MenuItem(
                "Copy as path",
                action=lambda: setattr(win.desktop, "clipboard", location_label(key, look)),
            ),
        ]
        if is_dir:
            pinned = key in cmd.state.get("sidebar_favorites", [])
            items.append(
                MenuItem(
                    "Unpin from Quick access" if pinned else "Pin to Quick access",
                    action=(lambda: cmd.files.remove_favorite(key))
                    if pinned
                    else (lambda: cmd.files.add_favorite(key)),
                )
            )
            items.append(MenuItem("Pin to Start"))
        else:
            items.append(
                MenuItem(
                    "Remove from Favorites" if fav else "Add to Favorites",
                    action=lambda: cmd.files.toggle_mark(key, "favorite"),
                )
            )
        items.append(
            MenuItem("Properties", action=lambda: cmd.properties(win, key), separator_before=True)
        )
        return items
    starred = "starred" in tags
    items = [
        open_item,
        MenuItem("Open With…", action=lambda: cmd.chooser_dialog(win, key), enabled=not is_dir),
        MenuItem("Cut", action=lambda: cmd.copy(win, key, cut=True), separator_before=True),
        MenuItem("Copy", action=lambda: cmd.copy(win, key)),
        MenuItem("Rename…", action=lambda: cmd.start_rename(win, key), separator_before=True),
        MenuItem("Compress…", action=lambda: cmd.compress_now(win, key)),
        MenuItem(
            "Unstar" if starred else "Star", action=lambda: cmd.files.toggle_mark(key, "starred")
        ),
    ]
    if is_dir:
        items.append(MenuItem("Add to Bookmarks", action=lambda: cmd.files.add_favorite(key)))
    items += [
        MenuItem("Move to Trash", action=lambda: cmd.files.trash(key), separator_before=True),
        MenuItem("Properties", action=lambda: cmd.properties(win, key), separator_before=True),
    ]
    return items


def _trash_context(cmd: FileManagerCommands, win: Window, key: str) -> list[MenuItem]:
    look = cmd.theme_name
    if look == "macos":
        return [
            MenuItem("Put Back", action=lambda: cmd.files.restore(key)),
            MenuItem("Delete Immediately…", action=lambda: cmd.confirm_delete(win, key)),
            MenuItem(
                "Empty Trash",
                action=lambda: cmd.confirm_empty_trash(win),
                separator_before=True,
            ),
        ]
    if look == "windows":
        return [
            MenuItem("Restore", action=lambda: cmd.files.restore(key)),
            MenuItem("Cut", action=lambda: cmd.copy(win, key, cut=True), separator_before=True),
            MenuItem("Delete", action=lambda: cmd.confirm_delete(win, key)),
        ]
    return [
        MenuItem("Restore From Trash", action=lambda: cmd.files.restore(key)),
        MenuItem("Delete From Trash", action=lambda: cmd.confirm_delete(win, key)),
    ]


def background_menu(cmd: FileManagerCommands, win: Window) -> list[MenuItem]:
    """Right-click on an empty spot of the folder."""
    look = cmd.theme_name
    if cmd.here == TRASH:
        label = "Empty Recycle Bin" if look == "windows" else "Empty Trash"
        return [
            MenuItem(label, action=lambda: cmd.confirm_empty_trash(win), enabled=bool(cmd.fs.trash))
        ]
    can_new = cmd.real_folder() is not None
    paste_ok = bool(cmd.pasteboard) and can_new
    if look == "macos":
        return [
            MenuItem("New Folder", action=lambda: cmd.new_folder(win), enabled=can_new),
            MenuItem(
                "Paste Item",
                action=lambda: cmd.paste(win),
                enabled=paste_ok,
                separator_before=True,
            ),
            MenuItem(
                "Sort By",
                action=submenu(win, sort_items(cmd, win)),
                separator_before=True,
            ),
            MenuItem("Show View Options", shortcut=("mod", "j")),
        ]
    if look == "windows":
        return [
            MenuItem("View", action=submenu(win, view_items(cmd))),
            MenuItem("Sort by", action=submenu(win, sort_items(cmd, win))),
            MenuItem("Refresh"),
            MenuItem(
                "Paste", action=lambda: cmd.paste(win), enabled=paste_ok, separator_before=True
            ),
            MenuItem(
                "New folder",
                action=lambda: cmd.new_folder(win),
                enabled=can_new,
                separator_before=True,
            ),
            MenuItem("Properties", separator_before=True),
        ]
    return [
        MenuItem("New Folder…", action=lambda: cmd.new_folder(win), enabled=can_new),
        MenuItem("Paste", action=lambda: cmd.paste(win), enabled=paste_ok, separator_before=True),
        MenuItem("Select All", enabled=False),
        MenuItem("Properties", separator_before=True),
    ]
