"""How a person solves each template of ``tasks/templates/file_manager.yaml`` through
the GUI: the sidebar, menus, toolbar and command bar, context menus, keys, drag and drop
and the Trash, in each look.

Near misses: 'skip_commit' leaves out the final step (Enter on a name, Paste, the
dialog's OK, the menu item: the menu is opened and dismissed); 'wrong_place' does the
right thing to the wrong item or in the wrong folder (a neighbouring file, another
folder, Documents instead of the Trash, just this file instead of all of its type).
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.base import AppOracle
from cua_bench.envs.sim.apps.file_manager.app import FileManagerApp
from cua_bench.envs.sim.apps.file_manager.data import SORTS, TRASH, VIEWS, app_label
from cua_bench.envs.sim.oracle import OracleError
from cua_bench.envs.sim.widgets import ListView
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action

Steps = Iterator[Action]


class FileManagerOracle(AppOracle[FileManagerApp]):
    near_misses = ("skip_commit", "wrong_place")

    # -- moving around

    def _window(self) -> Iterator[Action]:
        """Focus the Finder / File Explorer / Files window with nothing in the way."""
        yield from self.d.open_app(self.app.app_id)
        win = self.d.window(self.app.app_id)
        for _ in range(3):
            if self.d.desk.dialog_of(win) is None:
                break
            yield self.d.keys("escape")
        yield from self.d.focus(win)
        return win

    def goto(self, win: Window, place: str) -> Iterator[Action]:
        """Open ``place``: its sidebar entry, else its parent and a double-click."""
        if (
            self.app.here == place
            and not win.data.get("search")
            and win.data.get("location") is None
        ):
            return
        key = self.app.sidebar_key(place)
        if key is not None:
            yield from self.d.select_row(win, "fm.sidebar", key)
        elif place == "~" and self.app.theme_name == "macos":
            yield from self.d.menu(win, "Go", "Home")
        elif place.startswith("~/"):
            yield from self.goto(win, paths.parent(place))
            yield from self.d.select_row(win, "fm.files", place, kind="double_click")
        else:
            raise OracleError(f"no way to open {place!r}")
        if self.app.here != place:
            raise OracleError(f"could not open {place!r}")

    def _pick(self, label: str) -> Action:
        """Click ``label`` in the menu that is open now."""
        popup = self.d.desk.popup
        if popup is None:
            raise OracleError(f"no menu open to choose {label!r}")
        for item, r in popup.item_rects():
            if item.label == label:
                return self.d.click_at(*r.center)
        raise OracleError(f"no {label!r} in the open menu")

    def _button_menu(self, win: Window, button: str, *labels: str) -> Iterator[Action]:
        """A toolbar menu button, then its item (and a submenu's item)."""
        yield self.d.click(win, button)
        for label in labels:
            yield self._pick(label)

    def _dismiss(self, win: Window, key: str) -> Iterator[Action]:
        """The near miss of a one-click menu command: open the menu, then close it."""
        yield from self.d.show_row(win, "fm.files", key)
        yield self.d.click_row(win, "fm.files", key, kind="right_click")
        yield self.d.keys("escape")

    def drag(self, win: Window, key: str, target_list: str, target: str) -> Iterator[Action]:
        yield from self.d.drag_row(win, "fm.files", key, target_list, target)

    def empty_spot(self, win: Window) -> tuple[int, int] | None:
        lv = win.widget("fm.files")
        if not isinstance(lv, ListView):
            return None
        r = lv.rect
        for fy in (0.92, 0.8, 0.65, 0.5):
            for fx in (0.85, 0.6, 0.3):
                lx, ly = r.x + fx * r.w, r.y + fy * r.h
                if lv.key_at(lx, ly, win) is None:
                    x, y = win.rect.x + lx, win.rect.y + ly
                    if self.d._visible(win, x, y, "fm.files"):
                        return int(x), int(y)
        return None

    # -- item commands

    def _new_folder(self, win: Window, name: str, commit: bool) -> Iterator[Action]:
        look = self.app.theme_name
        if look == "macos":
            yield from self.d.menu(win, "File", "New Folder")
        elif look == "windows":
            yield from self._button_menu(win, "fm.cmd.new", "Folder")
        else:
            spot = self.empty_spot(win)
            if spot is not None:
                yield self.d.click_at(*spot, kind="right_click")
                yield self._pick("New Folder…")
            else:
                yield self.d.keys("mod", "shift", "n")
            dlg = self.d.dialog(win)
            yield from self.d.set_field(dlg, "fm.dialog.name", name)
            if commit:
                yield self.d.click(dlg, "form.ok")
            return
        yield self.d.type(name)  # the new folder's name is selected, ready to be replaced
        if commit:
            yield self.d.keys("enter")

    def _rename(self, win: Window, key: str, new: str, commit: bool) -> Iterator[Action]:
        yield from self.d.select_row(win, "fm.files", key)
        look = self.app.theme_name
        yield self.d.keys("enter" if look == "macos" else "f2")
        if look == "linux":
            dlg = self.d.dialog(win)
            yield from self.d.set_field(dlg, "fm.dialog.name", new)
            if commit:
                yield self.d.click(dlg, "form.ok")
            return
        yield self.d.keys("mod", "a")
        yield self.d.type(new)
        if commit:
            yield self.d.keys("enter")

    def _transfer(
        self, win: Window, src: str, folder: str, *, move: bool, commit: bool = True
    ) -> Iterator[Action]:
        """Copy (or cut) an item and paste it into ``folder``; Finder moves with ⌥⌘V."""
        yield from self.goto(win, paths.parent(src))
        yield from self.d.select_row(win, "fm.files", src)
        mac = self.app.theme_name == "macos"
        yield self.d.keys("mod", "x" if move and not mac else "c")
        yield from self.goto(win, folder)
        if commit:
            yield self.d.keys("mod", "alt", "v") if move and mac else self.d.keys("mod", "v")

    def _trash_key(self, win: Window, key: str) -> Iterator[Action]:
        yield from self.d.select_row(win, "fm.files", key)
        yield (
            self.d.keys("mod", "backspace")
            if self.app.theme_name == "macos"
            else self.d.keys("delete")
        )

    def _open_trash(self, win: Window) -> Iterator[Action]:
        if self.app.here == TRASH:
            return
        dock = next((r for aid, r in self.d.desk.dock_icons() if aid == "__trash__"), None)
        if dock is not None:  # macOS: the Trash in the Dock
            yield from self.d.clear_overlays()
            yield self.d.click_at(*dock.center)
        else:
            yield from self.goto(win, TRASH)

    def _put_back(self, win: Window, key: str) -> Iterator[Action]:
        look = self.app.theme_name
        if look == "macos":
            yield from self.d.context(win, "fm.files", key, "Put Back")
        else:
            yield from self.d.select_row(win, "fm.files", key)
            yield self.d.click(win, "fm.trash.restore")

    def _confirm(self, win: Window, button: str, commit: bool) -> Iterator[Action]:
        dlg = self.d.dialog(win)
        if commit:
            yield self.d.click(dlg, f"confirm.{button}")

    def _other_folder(self, *avoid: str) -> str:
        for folder in ("~/Downloads", "~/Documents", "~/Desktop"):
            if folder not in avoid and self.app.sidebar_key(folder):
                return folder
        raise OracleError("no other folder in the sidebar")

    # -- templates

    def solve_create_folder(self, p: dict[str, Any]) -> Steps:
        folder, name = f"~/{p['folder']}", p["name"]
        win = yield from self._window()
        if self.wrong_place:
            folder = self._other_folder(folder)
        yield from self.goto(win, folder)
        yield from self._new_folder(win, name, commit=not self.skip_commit)

    def solve_organize_into_new_folder(self, p: dict[str, Any]) -> Steps:
        group = p["group"]
        win = yield from self._window()
        name, files = group["folder"], [f"~/Downloads/{f}" for f in group["files"]]
        if self.wrong_place:  # the new folder made in Downloads, the files dropped in
            yield from self.goto(win, "~/Downloads")
            yield from self._new_folder(win, name, commit=True)
            for src in files:
                yield from self.drag(win, src, "fm.files", f"~/Downloads/{name}")
            return
        yield from self.goto(win, "~/Documents")
        yield from self._new_folder(win, name, commit=True)
        for i, src in enumerate(files):
            last = i == len(files) - 1
            commit = not (last and self.skip_commit)
            yield from self._transfer(win, src, f"~/Documents/{name}", move=True, commit=commit)

    def solve_rename_item(self, p: dict[str, Any]) -> Steps:
        r = p["r"]
        win = yield from self._window()
        folder = f"~/{r['folder']}"
        key = paths.join(folder, r["old"])
        yield from self.goto(win, folder)
        if self.wrong_place:  # the neighbouring item renamed instead
            others = [e.key for e in self.app.files.entries(win) if e.key != key and not e.is_dir]
            key = others[0] if others else key
        yield from self._rename(win, key, r["new"], commit=not self.skip_commit)

    def solve_move_file(self, p: dict[str, Any]) -> Steps:
        file, dest = p["file"], p["dest"]
        win = yield from self._window()
        folder = "~/Documents" if self.wrong_place else f"~/Documents/{dest}"
        yield from self._transfer(
            win, f"~/Downloads/{file}", folder, move=True, commit=not self.skip_commit
        )

    def solve_copy_file(self, p: dict[str, Any]) -> Steps:
        file, src, dest = p["file"], p["src"], p["dest"]
        win = yield from self._window()
        folder = f"~/{dest}"
        if self.wrong_place:
            folder = next(
                f"~/{f}" for f in ("Documents", "Downloads", "Desktop") if f not in (src, dest)
            )
        yield from self._transfer(
            win, f"~/{src}/{file}", folder, move=False, commit=not self.skip_commit
        )

    def solve_duplicate_file(self, p: dict[str, Any]) -> Steps:
        file, copy = p["d"]["file"], p["d"]["copy"]
        win = yield from self._window()
        src = f"~/Documents/{file}"
        if self.wrong_place:  # the copy pasted into the Desktop instead
            yield from self._transfer(win, src, "~/Desktop", move=False)
        else:
            yield from self.goto(win, "~/Documents")
            yield from self.d.select_row(win, "fm.files", src)
            if self.app.theme_name == "macos":
                yield from self.d.menu(win, "File", "Duplicate")
            else:
                yield self.d.keys("mod", "c")
                yield self.d.keys("mod", "v")
        made = self.app.selected(win)
        if not made or made == src:
            raise OracleError("the duplicate is not selected")
        yield from self._rename(win, made, copy, commit=not self.skip_commit)

    def solve_move_to_trash(self, p: dict[str, Any]) -> Steps:
        key = f"~/Downloads/{p['file']}"
        win = yield from self._window()
        if self.wrong_place:  # moved into Documents instead of the Trash
            yield from self._transfer(win, key, "~/Documents", move=True)
            return
        yield from self.goto(win, paths.parent(key))
        if self.skip_commit:
            yield from self.d.select_row(win, "fm.files", key)
            return
        yield from self._trash_key(win, key)

    def solve_delete_permanently(self, p: dict[str, Any]) -> Steps:
        key = f"~/{p['folder']}/{p['file']}"
        win = yield from self._window()
        yield from self.goto(win, paths.parent(key))
        if self.wrong_place:  # an ordinary delete: it lands in the Trash
            yield from self._trash_key(win, key)
            return
        yield from self.d.select_row(win, "fm.files", key)
        look = self.app.theme_name
        if look == "macos":  # Option turns File > Move to Trash into Delete Immediately…
            yield Action(kind="key_down", keys=["alt"])
            yield from self.d.menu(win, "File", "Delete Immediately…")
            yield Action(kind="key_up", keys=["alt"])
        else:
            yield self.d.keys("shift", "delete")
        yield from self._confirm(
            win, "yes" if look == "windows" else "delete", not self.skip_commit
        )

    def _restore(self, win: Window, name: str, origin: str, commit: bool) -> Iterator[Action]:
        yield from self._open_trash(win)
        key = TRASH + name
        if self.wrong_place:  # dragged out of the Trash into another folder
            other = self._other_folder(origin)
            yield from self.drag(win, key, "fm.sidebar", self.app.sidebar_key(other) or "")
        elif commit:
            yield from self._put_back(win, key)
        else:
            yield from self.d.select_row(win, "fm.files", key)

    def solve_restore_from_trash(self, p: dict[str, Any]) -> Steps:
        name, origin = p["file"], f"~/{p['origin']}"
        win = yield from self._window()
        yield from self._restore(win, name, origin, commit=not self.skip_commit)

    def solve_empty_trash_keep_one(self, p: dict[str, Any]) -> Steps:
        keep, origin = p["keep"], f"~/{p['origin']}"
        win = yield from self._window()
        yield from self._restore(win, keep, origin, commit=True)
        yield from self._open_trash(win)
        look = self.app.theme_name
        if look == "macos":
            yield from self.d.menu(win, "Finder", "Empty Trash…")
        else:
            yield self.d.click(win, "fm.trash.empty")
        yield from self._confirm(win, "yes" if look == "windows" else "empty", not self.skip_commit)

    def solve_compress_folder(self, p: dict[str, Any]) -> Steps:
        folder = p["folder"]
        win = yield from self._window()
        key = f"~/Documents/{folder}"
        yield from self.goto(win, "~/Documents")
        if self.wrong_place:  # a file inside the folder compressed instead
            yield from self.goto(win, key)
            key = paths.join(key, "summary.txt")
        look = self.app.theme_name
        if self.skip_commit and look != "linux":
            yield from self._dismiss(win, key)
            return
        label = {
            "macos": f"Compress “{paths.name(key)}”",
            "windows": "Compress to ZIP file",
            "linux": "Compress…",
        }[look]
        yield from self.d.context(win, "fm.files", key, label)
        if look == "windows":
            yield self.d.keys("enter")  # keep the suggested name of the new archive
        elif look == "linux" and not self.skip_commit:
            yield self.d.click(self.d.dialog(win), "form.ok")

    def _set_view(self, win: Window, view: str) -> Iterator[Action]:
        look = self.app.theme_name
        label = dict(VIEWS[look])[view]
        if look == "macos":
            yield from self.d.menu(win, "View", label)
        elif look == "windows":
            yield from self._button_menu(win, "fm.cmd.view", label)
        elif self.app.state.get("view") != view:
            yield self.d.click(win, "fm.view_toggle")

    def solve_change_view(self, p: dict[str, Any]) -> Steps:
        folder, view = f"~/{p['v']['folder']}", p["v"]["view"]["key"]
        win = yield from self._window()
        if self.wrong_place:  # the view changed where the window already was
            yield from self._set_view(win, view)
            return
        yield from self.goto(win, folder)
        if not self.skip_commit:
            yield from self._set_view(win, view)

    def solve_sort_items(self, p: dict[str, Any]) -> Steps:
        folder, key = f"~/{p['folder']}", p["s"]["key"]
        win = yield from self._window()
        if not self.wrong_place:
            yield from self.goto(win, folder)
        if self.skip_commit:
            return
        look = self.app.theme_name
        label = next(lbl for lbl, k, rev in SORTS[look] if k == key and not rev)
        if look == "macos":
            yield from self.d.menu(win, "View", "Sort By")
            yield self._pick(label)
        else:
            button = "fm.cmd.sort" if look == "windows" else "fm.view_options"
            yield from self._button_menu(win, button, label)

    def solve_show_hidden_files(self, p: dict[str, Any]) -> Steps:
        place = p["place"]["path"]
        win = yield from self._window()
        if not self.wrong_place:
            yield from self.goto(win, place)
        if self.skip_commit:
            return
        look = self.app.theme_name
        if look == "macos":
            yield self.d.keys("mod", "shift", ".")
        elif look == "windows":
            yield from self._button_menu(win, "fm.cmd.view", "Show", "Hidden items")
        else:
            yield self.d.keys("mod", "h")

    def solve_add_sidebar_favorite(self, p: dict[str, Any]) -> Steps:
        folder = f"~/Documents/{p['folder']}"
        win = yield from self._window()
        yield from self.goto(win, "~/Documents")
        if self.wrong_place:  # a neighbouring folder pinned instead
            pinned = self.app.state.get("sidebar_favorites", [])
            siblings = [
                e.key
                for e in self.app.files.entries(win)
                if e.is_dir and e.key != folder and e.key not in pinned
            ]
            folder = siblings[0] if siblings else folder
        look = self.app.theme_name
        if self.skip_commit:
            yield from self._dismiss(win, folder)
        elif look == "macos":
            yield from self.d.select_row(win, "fm.files", folder)
            yield from self.d.menu(win, "File", "Add to Sidebar")
        else:
            label = "Pin to Quick access" if look == "windows" else "Add to Bookmarks"
            yield from self.d.context(win, "fm.files", folder, label)

    def solve_tag_or_star_file(self, p: dict[str, Any]) -> Steps:
        path, mark = f"~/Documents/{p['file']}", p["mark"]
        win = yield from self._window()
        yield from self.goto(win, "~/Documents")
        if self.wrong_place:  # the neighbouring file marked instead
            others = [
                e.key
                for e in self.app.files.entries(win)
                if not e.is_dir and e.key != path and mark not in e.tags
            ]
            path = others[0] if others else path
        look = self.app.theme_name
        if look == "macos":
            yield from self.d.select_row(win, "fm.files", path)
            yield from self.d.menu(win, "File", "Tags…")
            dlg = self.d.dialog(win)
            if mark not in self.app.files.tags_of(path):
                yield self.d.click(dlg, f"fm.tags.{mark}")
            if not self.skip_commit:
                yield self.d.click(dlg, "form.ok")
        elif self.skip_commit:
            yield from self._dismiss(win, path)
        else:
            yield from self.d.context(
                win, "fm.files", path, "Add to Favorites" if look == "windows" else "Star"
            )

    def solve_default_app_for_type(self, p: dict[str, Any]) -> Steps:
        path, app_id = f"~/Documents/{p['d']['sample']}", p["d"]["id"]
        win = yield from self._window()
        yield from self.goto(win, "~/Documents")
        look = self.app.theme_name
        name = app_label(app_id, look)
        commit = not self.skip_commit
        once = self.wrong_place  # this file only / just this once
        if look == "macos":
            yield from self.d.select_row(win, "fm.files", path)
            yield from self.d.menu(win, "File", "Get Info")
            info = self.d.dialog(win)
            yield from self.d.choose(info, "fm.info.open_with", name)
            if once:
                yield self.d.chrome(info, "close")
                return
            yield self.d.click(info, "fm.info.change_all")
            yield from self._confirm(info, "continue", commit)
            return
        if look == "windows" and once:
            yield from self.d.context(win, "fm.files", path, "Open with")
            yield self._pick(name)
            return
        if look == "windows":
            yield from self.d.context(win, "fm.files", path, "Properties")
            props = self.d.dialog(win)
            yield self.d.click(props, "fm.props.change")
            chooser = self.d.dialog(props)
            yield from self.d.select_row(chooser, "fm.chooser.apps", app_id)
            yield self.d.click(chooser, "fm.chooser.ok")
            if commit:
                yield self.d.click(props, "fm.props.ok")
            return
        yield from self.d.context(win, "fm.files", path, "Open With…")
        chooser = self.d.dialog(win)
        yield from self.d.select_row(chooser, "fm.chooser.apps", app_id)
        if not once:
            yield self.d.click(chooser, "fm.chooser.always")
        if commit:
            yield self.d.click(chooser, "fm.chooser.open")

    def solve_find_and_move(self, p: dict[str, Any]) -> Steps:
        path, dest = f"~/Documents/{p['deep']}/{p['file']}", f"~/{p['dest']}"
        win = yield from self._window()
        yield from self.goto(win, "~/Documents")
        look = self.app.theme_name
        if look == "linux":
            yield self.d.click(win, "fm.search_toggle")
        else:
            yield self.d.click(win, "fm.search")
        yield self.d.type(paths.name(path))
        if self.wrong_place:
            dest = "~/Downloads" if dest == "~/Desktop" else "~/Desktop"
        if self.skip_commit:
            yield from self.d.select_row(win, "fm.files", path)
            return
        key = self.app.sidebar_key(dest)
        if key is not None:
            yield from self.drag(win, path, "fm.sidebar", key)
        else:  # Files has no Desktop bookmark: cut, open the folder, paste
            yield from self.d.select_row(win, "fm.files", path)
            yield self.d.keys("mod", "x")
            yield from self.goto(win, dest)
            yield self.d.keys("mod", "v")
