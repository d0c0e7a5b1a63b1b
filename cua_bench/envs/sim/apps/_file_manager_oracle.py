"""The file manager's oracle: every template of ``tasks/templates/file_manager.yaml``
solved through the GUI, with the near misses 'skip_commit' and 'wrong_place'.

Mixed into :class:`~cua_bench.envs.sim.apps.file_manager.FileManagerApp`.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps._file_manager_data import SORTS, TRASH, VIEWS, app_label
from cua_bench.envs.sim.oracle import Driver, OracleError
from cua_bench.envs.sim.widgets import ListView
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action, Task


class OracleMixin:
    # ---------------------------------------------------------------- oracle

    def oracle(self, task: Task, d: Driver) -> Iterator[Action]:
        p = task.params
        tid = task.template_id
        steps: dict[str, Callable[[], Iterator[Action]]] = {
            "create_folder": lambda: self._o_create_folder(d, f"~/{p['folder']}", p["name"]),
            "organize_into_new_folder": lambda: self._o_organize(d, p["group"]),
            "rename_item": lambda: self._o_rename_item(d, p["r"]),
            "move_file": lambda: self._o_move_file(d, p["file"], p["dest"]),
            "copy_file": lambda: self._o_copy_file(d, p["file"], p["src"], p["dest"]),
            "duplicate_file": lambda: self._o_duplicate(d, p["d"]["file"], p["d"]["copy"]),
            "move_to_trash": lambda: self._o_move_to_trash(d, f"~/Downloads/{p['file']}"),
            "delete_permanently": lambda: self._o_delete_permanently(
                d, f"~/{p['folder']}/{p['file']}"
            ),
            "restore_from_trash": lambda: self._o_restore_item(d, p["file"], f"~/{p['origin']}"),
            "empty_trash_keep_one": lambda: self._o_empty_keep(d, p["keep"], f"~/{p['origin']}"),
            "compress_folder": lambda: self._o_compress(d, p["folder"]),
            "change_view": lambda: self._o_change_view(
                d, f"~/{p['v']['folder']}", p["v"]["view"]["key"]
            ),
            "sort_items": lambda: self._o_sort(d, f"~/{p['folder']}", p["s"]["key"]),
            "show_hidden_files": lambda: self._o_show_hidden(d, p["place"]["path"]),
            "add_sidebar_favorite": lambda: self._o_favorite(d, f"~/Documents/{p['folder']}"),
            "tag_or_star_file": lambda: self._o_tag(d, f"~/Documents/{p['file']}", p["mark"]),
            "default_app_for_type": lambda: self._o_default_app(
                d, f"~/Documents/{p['d']['sample']}", p["d"]["id"]
            ),
            "find_and_move": lambda: self._o_find_and_move(
                d, f"~/Documents/{p['deep']}/{p['file']}", f"~/{p['dest']}"
            ),
        }
        if tid not in steps:
            raise OracleError(f"file_manager has no oracle for template {tid!r}")
        yield from steps[tid]()
        yield d.finish()

    # -- moving around

    def _o_window(self, d: Driver) -> Iterator[Action]:
        """Focus the Finder / File Explorer / Files window with nothing in the way."""
        yield from d.open_app(self.app_id)
        win = d.window(self.app_id)
        for _ in range(3):
            if d.desk.dialog_of(win) is None:
                break
            yield d.keys("escape")
        yield from d.focus(win)
        return win

    def _o_goto(self, d: Driver, win: Window, place: str) -> Iterator[Action]:
        """Open ``place``: its sidebar entry, else its parent and a double-click."""
        if self.here == place and not win.data.get("search") and win.data.get("location") is None:
            return
        key = self.sidebar_key(place)
        if key is not None:
            yield from d.select_row(win, "fm.sidebar", key)
        elif place == "~" and self.theme_name == "macos":
            yield from d.menu(win, "Go", "Home")
        elif place.startswith("~/"):
            yield from self._o_goto(d, win, paths.parent(place))
            yield from d.select_row(win, "fm.files", place, kind="double_click")
        else:
            raise OracleError(f"no way to open {place!r}")
        if self.here != place:
            raise OracleError(f"could not open {place!r}")

    def _pick(self, d: Driver, label: str) -> Action:
        """Click ``label`` in the menu that is open now."""
        popup = d.desk.popup
        if popup is None:
            raise OracleError(f"no menu open to choose {label!r}")
        for item, r in popup.item_rects():
            if item.label == label:
                return d.click_at(*r.center)
        raise OracleError(f"no {label!r} in the open menu")

    def _o_button_menu(self, d: Driver, win: Window, button: str, *labels: str) -> Iterator[Action]:
        """A toolbar menu button, then its item (and a submenu's item)."""
        yield d.click(win, button)
        for label in labels:
            yield self._pick(d, label)

    def _o_dismiss(self, d: Driver, win: Window, key: str) -> Iterator[Action]:
        """The near miss of a one-click menu command: open the menu, then close it."""
        yield from d.show_row(win, "fm.files", key)
        yield d.click_row(win, "fm.files", key, kind="right_click")
        yield d.keys("escape")

    def _o_drag(
        self, d: Driver, win: Window, key: str, target_list: str, target: str
    ) -> Iterator[Action]:
        yield from d.drag_row(win, "fm.files", key, target_list, target)

    def _o_empty_spot(self, d: Driver, win: Window) -> tuple[int, int] | None:
        lv = win.widget("fm.files")
        if not isinstance(lv, ListView):
            return None
        r = lv.rect
        for fy in (0.92, 0.8, 0.65, 0.5):
            for fx in (0.85, 0.6, 0.3):
                lx, ly = r.x + fx * r.w, r.y + fy * r.h
                if lv.key_at(lx, ly, win) is None:
                    x, y = win.rect.x + lx, win.rect.y + ly
                    if d._visible(win, x, y, "fm.files"):
                        return int(x), int(y)
        return None

    # -- item commands

    def _o_new_folder(self, d: Driver, win: Window, name: str, commit: bool) -> Iterator[Action]:
        look = self.theme_name
        if look == "macos":
            yield from d.menu(win, "File", "New Folder")
        elif look == "windows":
            yield from self._o_button_menu(d, win, "fm.cmd.new", "Folder")
        else:
            spot = self._o_empty_spot(d, win)
            if spot is not None:
                yield d.click_at(*spot, kind="right_click")
                yield self._pick(d, "New Folder…")
            else:
                yield d.keys("mod", "shift", "n")
            dlg = d.dialog(win)
            yield from d.set_field(dlg, "fm.dialog.name", name)
            if commit:
                yield d.click(dlg, "form.ok")
            return
        yield d.type(name)  # the new folder's name is selected, ready to be replaced
        if commit:
            yield d.keys("enter")

    def _o_rename(
        self, d: Driver, win: Window, key: str, new: str, commit: bool
    ) -> Iterator[Action]:
        yield from d.select_row(win, "fm.files", key)
        look = self.theme_name
        yield d.keys("enter" if look == "macos" else "f2")
        if look == "linux":
            dlg = d.dialog(win)
            yield from d.set_field(dlg, "fm.dialog.name", new)
            if commit:
                yield d.click(dlg, "form.ok")
            return
        yield d.keys("mod", "a")
        yield d.type(new)
        if commit:
            yield d.keys("enter")

    def _o_transfer(
        self, d: Driver, win: Window, src: str, folder: str, *, move: bool, commit: bool = True
    ) -> Iterator[Action]:
        """Copy (or cut) an item and paste it into ``folder``; Finder moves with ⌥⌘V."""
        yield from self._o_goto(d, win, paths.parent(src))
        yield from d.select_row(win, "fm.files", src)
        mac = self.theme_name == "macos"
        yield d.keys("mod", "x" if move and not mac else "c")
        yield from self._o_goto(d, win, folder)
        if commit:
            yield d.keys("mod", "alt", "v") if move and mac else d.keys("mod", "v")

    def _o_trash_key(self, d: Driver, win: Window, key: str) -> Iterator[Action]:
        yield from d.select_row(win, "fm.files", key)
        yield d.keys("mod", "backspace") if self.theme_name == "macos" else d.keys("delete")

    def _o_open_trash(self, d: Driver, win: Window) -> Iterator[Action]:
        if self.here == TRASH:
            return
        dock = next((r for aid, r in d.desk.dock_icons() if aid == "__trash__"), None)
        if dock is not None:  # macOS: the Trash in the Dock
            yield from d.clear_overlays()
            yield d.click_at(*dock.center)
        else:
            yield from self._o_goto(d, win, TRASH)

    def _o_put_back(self, d: Driver, win: Window, key: str) -> Iterator[Action]:
        look = self.theme_name
        if look == "macos":
            yield from d.context(win, "fm.files", key, "Put Back")
        else:
            yield from d.select_row(win, "fm.files", key)
            yield d.click(win, "fm.trash.restore")

    def _o_confirm(self, d: Driver, win: Window, button: str, commit: bool) -> Iterator[Action]:
        dlg = d.dialog(win)
        if commit:
            yield d.click(dlg, f"confirm.{button}")

    def _other_folder(self, *avoid: str) -> str:
        for folder in ("~/Downloads", "~/Documents", "~/Desktop"):
            if folder not in avoid and self.sidebar_key(folder):
                return folder
        raise OracleError("no other folder in the sidebar")

    # -- templates

    def _o_create_folder(self, d: Driver, folder: str, name: str) -> Iterator[Action]:
        win = yield from self._o_window(d)
        if d.mistake == "wrong_place":
            folder = self._other_folder(folder)
        yield from self._o_goto(d, win, folder)
        yield from self._o_new_folder(d, win, name, commit=d.mistake != "skip_commit")

    def _o_organize(self, d: Driver, group: dict[str, Any]) -> Iterator[Action]:
        win = yield from self._o_window(d)
        name, files = group["folder"], [f"~/Downloads/{f}" for f in group["files"]]
        if d.mistake == "wrong_place":  # the new folder made in Downloads, the files dropped in
            yield from self._o_goto(d, win, "~/Downloads")
            yield from self._o_new_folder(d, win, name, commit=True)
            for src in files:
                yield from self._o_drag(d, win, src, "fm.files", f"~/Downloads/{name}")
            return
        yield from self._o_goto(d, win, "~/Documents")
        yield from self._o_new_folder(d, win, name, commit=True)
        for i, src in enumerate(files):
            last = i == len(files) - 1
            commit = not (last and d.mistake == "skip_commit")
            yield from self._o_transfer(
                d, win, src, f"~/Documents/{name}", move=True, commit=commit
            )

    def _o_rename_item(self, d: Driver, r: dict[str, Any]) -> Iterator[Action]:
        win = yield from self._o_window(d)
        folder = f"~/{r['folder']}"
        key = paths.join(folder, r["old"])
        yield from self._o_goto(d, win, folder)
        if d.mistake == "wrong_place":  # the neighbouring item renamed instead
            others = [e.key for e in self.entries(win) if e.key != key and not e.is_dir]
            key = others[0] if others else key
        yield from self._o_rename(d, win, key, r["new"], commit=d.mistake != "skip_commit")

    def _o_move_file(self, d: Driver, file: str, dest: str) -> Iterator[Action]:
        win = yield from self._o_window(d)
        folder = "~/Documents" if d.mistake == "wrong_place" else f"~/Documents/{dest}"
        yield from self._o_transfer(
            d, win, f"~/Downloads/{file}", folder, move=True, commit=d.mistake != "skip_commit"
        )

    def _o_copy_file(self, d: Driver, file: str, src: str, dest: str) -> Iterator[Action]:
        win = yield from self._o_window(d)
        folder = f"~/{dest}"
        if d.mistake == "wrong_place":
            folder = next(
                f"~/{f}" for f in ("Documents", "Downloads", "Desktop") if f not in (src, dest)
            )
        yield from self._o_transfer(
            d, win, f"~/{src}/{file}", folder, move=False, commit=d.mistake != "skip_commit"
        )

    def _o_duplicate(self, d: Driver, file: str, copy: str) -> Iterator[Action]:
        win = yield from self._o_window(d)
        src = f"~/Documents/{file}"
        if d.mistake == "wrong_place":  # the copy pasted into the Desktop instead
            yield from self._o_transfer(d, win, src, "~/Desktop", move=False)
        else:
            yield from self._o_goto(d, win, "~/Documents")
            yield from d.select_row(win, "fm.files", src)
            if self.theme_name == "macos":
                yield from d.menu(win, "File", "Duplicate")
            else:
                yield d.keys("mod", "c")
                yield d.keys("mod", "v")
        made = self.selected(win)
        if not made or made == src:
            raise OracleError("the duplicate is not selected")
        yield from self._o_rename(d, win, made, copy, commit=d.mistake != "skip_commit")

    def _o_move_to_trash(self, d: Driver, key: str) -> Iterator[Action]:
        win = yield from self._o_window(d)
        if d.mistake == "wrong_place":  # moved into Documents instead of the Trash
            yield from self._o_transfer(d, win, key, "~/Documents", move=True)
            return
        yield from self._o_goto(d, win, paths.parent(key))
        if d.mistake == "skip_commit":
            yield from d.select_row(win, "fm.files", key)
            return
        yield from self._o_trash_key(d, win, key)

    def _o_delete_permanently(self, d: Driver, key: str) -> Iterator[Action]:
        win = yield from self._o_window(d)
        yield from self._o_goto(d, win, paths.parent(key))
        if d.mistake == "wrong_place":  # an ordinary delete: it lands in the Trash
            yield from self._o_trash_key(d, win, key)
            return
        yield from d.select_row(win, "fm.files", key)
        look = self.theme_name
        if look == "macos":  # Option turns File > Move to Trash into Delete Immediately…
            yield Action(kind="key_down", keys=["alt"])
            yield from d.menu(win, "File", "Delete Immediately…")
            yield Action(kind="key_up", keys=["alt"])
        else:
            yield d.keys("shift", "delete")
        yield from self._o_confirm(
            d, win, "yes" if look == "windows" else "delete", d.mistake != "skip_commit"
        )

    def _o_restore(
        self, d: Driver, win: Window, name: str, origin: str, commit: bool
    ) -> Iterator[Action]:
        yield from self._o_open_trash(d, win)
        key = TRASH + name
        if d.mistake == "wrong_place":  # dragged out of the Trash into another folder
            other = self._other_folder(origin)
            yield from self._o_drag(d, win, key, "fm.sidebar", self.sidebar_key(other) or "")
        elif commit:
            yield from self._o_put_back(d, win, key)
        else:
            yield from d.select_row(win, "fm.files", key)

    def _o_restore_item(self, d: Driver, name: str, origin: str) -> Iterator[Action]:
        win = yield from self._o_window(d)
        yield from self._o_restore(d, win, name, origin, commit=d.mistake != "skip_commit")

    def _o_empty_keep(self, d: Driver, keep: str, origin: str) -> Iterator[Action]:
        win = yield from self._o_window(d)
        yield from self._o_restore(d, win, keep, origin, commit=True)
        yield from self._o_open_trash(d, win)
        look = self.theme_name
        if look == "macos":
            yield from d.menu(win, "Finder", "Empty Trash…")
        else:
            yield d.click(win, "fm.trash.empty")
        yield from self._o_confirm(
            d, win, "yes" if look == "windows" else "empty", d.mistake != "skip_commit"
        )

    def _o_compress(self, d: Driver, folder: str) -> Iterator[Action]:
        win = yield from self._o_window(d)
        key = f"~/Documents/{folder}"
        yield from self._o_goto(d, win, "~/Documents")
        if d.mistake == "wrong_place":  # a file inside the folder compressed instead
            yield from self._o_goto(d, win, key)
            key = paths.join(key, "summary.txt")
        look = self.theme_name
        if d.mistake == "skip_commit" and look != "linux":
            yield from self._o_dismiss(d, win, key)
            return
        label = {
            "macos": f"Compress “{paths.name(key)}”",
            "windows": "Compress to ZIP file",
            "linux": "Compress…",
        }[look]
        yield from d.context(win, "fm.files", key, label)
        if look == "windows":
            yield d.keys("enter")  # keep the suggested name of the new archive
        elif look == "linux" and d.mistake != "skip_commit":
            yield d.click(d.dialog(win), "form.ok")

    def _o_set_view(self, d: Driver, win: Window, view: str) -> Iterator[Action]:
        look = self.theme_name
        label = dict(VIEWS[look])[view]
        if look == "macos":
            yield from d.menu(win, "View", label)
        elif look == "windows":
            yield from self._o_button_menu(d, win, "fm.cmd.view", label)
        elif self.state.get("view") != view:
            yield d.click(win, "fm.view_toggle")

    def _o_change_view(self, d: Driver, folder: str, view: str) -> Iterator[Action]:
        win = yield from self._o_window(d)
        if d.mistake == "wrong_place":  # the view changed where the window already was
            yield from self._o_set_view(d, win, view)
            return
        yield from self._o_goto(d, win, folder)
        if d.mistake != "skip_commit":
            yield from self._o_set_view(d, win, view)

    def _o_sort(self, d: Driver, folder: str, key: str) -> Iterator[Action]:
        win = yield from self._o_window(d)
        if d.mistake != "wrong_place":
            yield from self._o_goto(d, win, folder)
        if d.mistake == "skip_commit":
            return
        look = self.theme_name
        label = next(lbl for lbl, k, rev in SORTS[look] if k == key and not rev)
        if look == "macos":
            yield from d.menu(win, "View", "Sort By")
            yield self._pick(d, label)
        else:
            button = "fm.cmd.sort" if look == "windows" else "fm.view_options"
            yield from self._o_button_menu(d, win, button, label)

    def _o_show_hidden(self, d: Driver, place: str) -> Iterator[Action]:
        win = yield from self._o_window(d)
        if d.mistake != "wrong_place":
            yield from self._o_goto(d, win, place)
        if d.mistake == "skip_commit":
            return
        look = self.theme_name
        if look == "macos":
            yield d.keys("mod", "shift", ".")
        elif look == "windows":
            yield from self._o_button_menu(d, win, "fm.cmd.view", "Show", "Hidden items")
        else:
            yield d.keys("mod", "h")

    def _o_favorite(self, d: Driver, folder: str) -> Iterator[Action]:
        win = yield from self._o_window(d)
        yield from self._o_goto(d, win, "~/Documents")
        if d.mistake == "wrong_place":  # a neighbouring folder pinned instead
            pinned = self.state.get("sidebar_favorites", [])
            siblings = [
                e.key
                for e in self.entries(win)
                if e.is_dir and e.key != folder and e.key not in pinned
            ]
            folder = siblings[0] if siblings else folder
        look = self.theme_name
        if d.mistake == "skip_commit":
            yield from self._o_dismiss(d, win, folder)
        elif look == "macos":
            yield from d.select_row(win, "fm.files", folder)
            yield from d.menu(win, "File", "Add to Sidebar")
        else:
            label = "Pin to Quick access" if look == "windows" else "Add to Bookmarks"
            yield from d.context(win, "fm.files", folder, label)

    def _o_tag(self, d: Driver, path: str, mark: str) -> Iterator[Action]:
        win = yield from self._o_window(d)
        yield from self._o_goto(d, win, "~/Documents")
        if d.mistake == "wrong_place":  # the neighbouring file marked instead
            others = [
                e.key
                for e in self.entries(win)
                if not e.is_dir and e.key != path and mark not in e.tags
            ]
            path = others[0] if others else path
        look = self.theme_name
        if look == "macos":
            yield from d.select_row(win, "fm.files", path)
            yield from d.menu(win, "File", "Tags…")
            dlg = d.dialog(win)
            if mark not in self.tags_of(path):
                yield d.click(dlg, f"fm.tags.{mark}")
            if d.mistake != "skip_commit":
                yield d.click(dlg, "form.ok")
        elif d.mistake == "skip_commit":
            yield from self._o_dismiss(d, win, path)
        else:
            yield from d.context(
                win, "fm.files", path, "Add to Favorites" if look == "windows" else "Star"
            )

    def _o_default_app(self, d: Driver, path: str, app_id: str) -> Iterator[Action]:
        win = yield from self._o_window(d)
        yield from self._o_goto(d, win, "~/Documents")
        look = self.theme_name
        name = app_label(app_id, look)
        commit = d.mistake != "skip_commit"
        once = d.mistake == "wrong_place"  # this file only / just this once
        if look == "macos":
            yield from d.select_row(win, "fm.files", path)
            yield from d.menu(win, "File", "Get Info")
            info = d.dialog(win)
            yield from d.choose(info, "fm.info.open_with", name)
            if once:
                yield d.chrome(info, "close")
                return
            yield d.click(info, "fm.info.change_all")
            yield from self._o_confirm(d, info, "continue", commit)
            return
        if look == "windows" and once:
            yield from d.context(win, "fm.files", path, "Open with")
            yield self._pick(d, name)
            return
        if look == "windows":
            yield from d.context(win, "fm.files", path, "Properties")
            props = d.dialog(win)
            yield d.click(props, "fm.props.change")
            chooser = d.dialog(props)
            yield from d.select_row(chooser, "fm.chooser.apps", app_id)
            yield d.click(chooser, "fm.chooser.ok")
            if commit:
                yield d.click(props, "fm.props.ok")
            return
        yield from d.context(win, "fm.files", path, "Open With…")
        chooser = d.dialog(win)
        yield from d.select_row(chooser, "fm.chooser.apps", app_id)
        if not once:
            yield d.click(chooser, "fm.chooser.always")
        if commit:
            yield d.click(chooser, "fm.chooser.open")

    def _o_find_and_move(self, d: Driver, path: str, dest: str) -> Iterator[Action]:
        win = yield from self._o_window(d)
        yield from self._o_goto(d, win, "~/Documents")
        look = self.theme_name
        if look == "linux":
            yield d.click(win, "fm.search_toggle")
        else:
            yield d.click(win, "fm.search")
        yield d.type(paths.name(path))
        if d.mistake == "wrong_place":
            dest = "~/Downloads" if dest == "~/Desktop" else "~/Desktop"
        if d.mistake == "skip_commit":
            yield from d.select_row(win, "fm.files", path)
            return
        key = self.sidebar_key(dest)
        if key is not None:
            yield from self._o_drag(d, win, path, "fm.sidebar", key)
        else:  # Files has no Desktop bookmark: cut, open the folder, paste
            yield from d.select_row(win, "fm.files", path)
            yield d.keys("mod", "x")
            yield from self._o_goto(d, win, dest)
            yield d.keys("mod", "v")
