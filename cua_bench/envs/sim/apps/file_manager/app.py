"""Finder / File Explorer / Files (row 1): the desktop's file system as an app.

State (``tasks/templates/file_manager.yaml``): ``current_folder`` (the place the window
shows: '~', '~/Documents', or one of the special places 'trash:' (Trash / Recycle Bin),
'recents', 'home' (File Explorer's Home), 'starred' (Files), 'tag:Red' (a Finder tag)),
``view``, ``sort_by``, ``show_hidden``, ``sidebar_favorites``, ``tags`` and
``trash_origins``; ``system.default_apps`` maps a file extension to the app that opens it.
Files and folders are the desktop's file system; the Trash is its ``trash``.

One main window (the state describes the front window). What a person would not call a
setting lives in the window's data: the selection, an inline rename in progress, the
search text, back / forward history. The copy / cut pasteboard is the app's.

The app is the window's side: where it is, what is selected, copy and paste, rename,
search and the location field, the dialogs it opens. What it knows and does about items
(dates, tags, the Trash, moves and copies) is its :class:`Files` (``files.py``).
"""

from __future__ import annotations

import random
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.apps.file_manager.data import (
    ARCHIVE_FORMATS,
    DEFAULT_APPS,
    DEFAULT_FAVORITES,
    DEFAULT_VIEW,
    DISTRACTOR_FILES,
    DISTRACTOR_FOLDERS,
    DISTRACTOR_TRASH,
    HIDDEN_EVERYWHERE,
    HIDDEN_FILES,
    NEW_FOLDER,
    TAG_MARK,
    TRASH,
    VIEWS,
    app_label,
    ext_of,
    split_name,
)
from cua_bench.envs.sim.apps.file_manager.files import Files, payload_key
from cua_bench.envs.sim.apps.file_manager.labels import (
    display_name,
    location_label,
    parse_location,
)
from cua_bench.envs.sim.apps.file_manager.views import dialogs as dialog_view
from cua_bench.envs.sim.apps.file_manager.views import menus as menu_view
from cua_bench.envs.sim.apps.file_manager.views import window as window_view
from cua_bench.envs.sim.apps.file_manager.views.keys import shortcuts
from cua_bench.envs.sim.apps.file_manager.views.sidebar import sidebar_rows
from cua_bench.envs.sim.apps.file_manager.widgets import TAG_COLORS, Entry
from cua_bench.envs.sim.widgets import ListView, Menu, MenuItem, Widget
from cua_bench.envs.sim.window import Window


class FileManagerApp(App):
    app_id = "file_manager"
    icon_color = (60, 140, 230)
    icon_glyph = "F"
    default_size = (960, 600)

    def __init__(self, desktop: Any, name: str) -> None:
        self.pasteboard: dict[str, Any] | None = None  # {"paths": [...], "cut": bool}
        self.sort_reverse = False
        self.files = Files(self)
        super().__init__(desktop, name)
        defaults = desktop.system.setdefault("default_apps", {})
        for ext, app_id in DEFAULT_APPS.items():
            defaults.setdefault(ext, app_id)

    # ---------------------------------------------------------------- state

    def initial_state(self) -> dict[str, Any]:
        look = self.theme_name
        return {
            "trash_origins": [],
            "current_folder": "home" if look == "windows" else "~",
            "view": DEFAULT_VIEW[look],
            "sort_by": "name",
            "show_hidden": False,
            "sidebar_favorites": list(DEFAULT_FAVORITES[look]),
            "tags": [],
        }

    def seed(self, rng: random.Random) -> None:
        fs = self.desktop.fs
        look = self.theme_name
        for parent, names in DISTRACTOR_FOLDERS.items():
            for name in rng.sample(names, k=rng.randint(1, len(names))):
                fs.mkdir(paths.join(parent, name))
        for folder, names in DISTRACTOR_FILES.items():
            if not fs.is_dir(folder) and folder.count("/") > 1:
                continue
            for name in rng.sample(names, k=rng.randint(1, len(names))):
                path = paths.join(folder, name)
                if not fs.exists(path):
                    fs.write(path, f"{name} ({rng.randint(1, 9)})")
        for path in HIDDEN_FILES[look]:
            fs.write(path, "hidden")
        for folder in ("~/Desktop", "~/Downloads"):
            fs.write(paths.join(folder, HIDDEN_EVERYWHERE[look]), "hidden")
        for name, origin in rng.sample(DISTRACTOR_TRASH, k=rng.randint(0, 2)):
            fs.write(TRASH + name, f"{name} (deleted)")
            self.state["trash_origins"].append(
                {"name": name, "original_path": paths.join(origin, name)}
            )
        self._seed_marks(rng)
        self.state["current_folder"] = rng.choice(
            ["~", "~/Documents", "~/Downloads", "~/Desktop"]
            + (["home", "home"] if look == "windows" else [])
        )

    def _seed_marks(self, rng: random.Random) -> None:
        fs = self.desktop.fs
        look = self.theme_name
        ours = {paths.join("~/Documents", n) for n in DISTRACTOR_FILES["~/Documents"]}
        files = sorted(p for p in fs.files if p in ours)  # never a file a task names
        for path in rng.sample(files, k=min(len(files), rng.randint(0, 2))):
            tag = TAG_MARK[look] or rng.choice(["Green", "Yellow", "Gray", "Purple"])
            self.state["tags"].append({"path": path, "tag": tag})
        if rng.random() < 0.4:
            extra = "~/Pictures" if look != "windows" else "~/Documents/Letters"
            if fs.is_dir(extra) and extra not in self.state["sidebar_favorites"]:
                self.state["sidebar_favorites"].append(extra)

    @property
    def fs(self) -> paths.FileSystem:
        return self.desktop.fs

    @property
    def here(self) -> str:
        return self.state.get("current_folder", "~")

    def sync(self) -> None:
        self.files.sync_trash()
        place = self.here
        if (place == "~" or place.startswith("~/")) and not self.fs.is_dir(place):
            while place != "~" and not self.fs.is_dir(place):
                place = paths.parent(place)
            self.state["current_folder"] = place
        for win in self.main_windows():
            sel = win.data.get("selected")
            if sel and not self.fs.exists(sel):
                win.data["selected"] = None
            title = self.window_title()
            if win.title != title:
                win.title = title
                win.invalidate()

    def window_title(self) -> str:
        name = display_name(self.here, self.desktop.theme)
        return f"{name} - File Explorer" if self.theme_name == "windows" else name

    def entry(self, path: str, where: str = "") -> Entry:
        """What a view shows for ``path`` (see :meth:`Files.entry`)."""
        return self.files.entry(path, where)

    def sidebar_key(self, place: str) -> str | None:
        """The sidebar row that opens ``place``, if there is one."""
        favorites = self.state.get("sidebar_favorites", [])
        for key, _, _, p in sidebar_rows(self.desktop.theme, favorites):
            if p == place:
                return key
        return None

    # ---------------------------------------------------------------- navigation

    def open_main(self, rng: random.Random | None = None) -> Window:
        win = self.open_window(self.window_title(), rng=rng, data={"back": [], "forward": []})
        win.focus_id = "fm.files"
        return win

    def main_window(self) -> Window:
        wins = self.main_windows()
        return wins[-1] if wins else self.open_main()

    def open_trash(self) -> None:
        """The Dock's Trash (macOS): show the Trash in a Finder window."""
        win = self.main_window()
        self.desktop.raise_window(win)
        self.navigate(win, TRASH)

    def navigate(self, win: Window, place: str, *, record: bool = True) -> None:
        self.commit_rename(win)
        place = paths.norm(place) if place.startswith("~") else place
        if record and place != self.here:
            win.data.setdefault("back", []).append(self.here)
            win.data["forward"] = []
        self.state["current_folder"] = place
        win.data.update(selected=None, search="", search_open=False, location=None)
        win.ui.pop("fm.files", None)  # scroll back to the top
        if win.focus_id in ("fm.search", "fm.location"):
            win.focus_id = "fm.files"
        self.sync()
        self.touch()

    def go_back(self, win: Window, forward: bool = False) -> None:
        src, dst = ("forward", "back") if forward else ("back", "forward")
        stack = win.data.setdefault(src, [])
        if stack:
            place = stack.pop()
            win.data.setdefault(dst, []).append(self.here)
            self.navigate(win, place, record=False)

    def go_up(self, win: Window) -> None:
        place = self.here
        if place.startswith("~/"):
            self.navigate(win, paths.parent(place))

    def real_folder(self) -> str | None:
        """The folder new items and pastes go to (None in Trash, search and special views)."""
        place = self.here
        return place if place.startswith("~") and self.fs.is_dir(place) else None

    # ---------------------------------------------------------------- selection and keys

    def select(self, win: Window, key: str | None) -> None:
        if win.data.get("renaming") and win.data["renaming"] != key:
            self.commit_rename(win)
        win.data["selected"] = key

    def selected(self, win: Window) -> str | None:
        key = win.data.get("selected")
        if key and key.startswith(TRASH):
            return key if key[len(TRASH) :] in self.fs.trash else None
        return key if key and self.fs.exists(key) else None

    def activate_entry(self, win: Window, key: str) -> None:
        if key.startswith(TRASH):
            return
        if self.fs.is_dir(key):
            self.navigate(win, key)
        else:
            self.open_file(key)

    def open_file(self, path: str, app_id: str | None = None) -> None:
        app_id = (
            app_id or self.files.file_openers.get(path) or self.files.defaults.get(ext_of(path))
        )
        target = self.desktop.apps.get(app_id or "")
        opener = getattr(target, "open_path", None)
        if callable(opener):
            opener(path)

    def type_select(self, win: Window, text: str) -> bool:
        if self.theme_name == "linux":  # Files: typing starts a search
            win.data["search"] = (win.data.get("search") or "") + text
            win.data["search_open"] = True
            win.focus_id = "fm.search"
            win.ui["fm.search"] = {"caret": len(win.data["search"]), "anchor": None}
            return True
        for e in self.files.entries(win):
            if e.name.lower().startswith(text.lower()):
                self.select(win, e.key)
                lv = win.widget("fm.files")
                if isinstance(lv, ListView):
                    lv.ensure_visible(e.key, win)
                return True
        return True

    def handle_key(self, win: Window, key: str, mods: frozenset[str]) -> bool:
        """Shortcuts the file list and sidebar answer (File Explorer has no menu bar)."""
        action = shortcuts(self, win).get((key, mods))
        if action is None:
            return False
        action()
        return True

    # ---------------------------------------------------------------- copy, paste, drag and drop

    def copy(self, win: Window, key: str, *, cut: bool = False) -> None:
        if key.startswith(TRASH) and not cut:
            return
        self.pasteboard = {"paths": [key], "cut": cut}
        self.desktop.clipboard = paths.name(key) if not key.startswith(TRASH) else key[len(TRASH) :]
        self.touch()

    def paste(self, win: Window, *, move: bool = False) -> None:
        folder = self.real_folder()
        board = self.pasteboard
        if folder is None or not board:
            return
        moved = move or board["cut"]
        last = None
        for src in board["paths"]:
            last = self.files.move_path(src, folder) if moved else self.files.copy_path(src, folder)
        if moved:
            self.pasteboard = None
        if last:
            self.select(win, last)
        self.touch()

    def duplicate(self, win: Window, key: str) -> None:
        if key.startswith(TRASH):
            return
        dst = self.files.copy_path(key, paths.parent(key))
        if dst:
            self.select(win, dst)

    def drop_on_trash(self, win: Window, payload: Any) -> None:
        """An item dragged onto the Dock's Trash."""
        key = payload_key(payload)
        if key is not None and not key.startswith(TRASH):
            self.files.trash(key)

    def set_view(self, view: str) -> None:
        if view in dict(VIEWS[self.theme_name]):
            self.state["view"] = view
            self.touch()

    def set_sort(self, key: str, reverse: bool = False) -> None:
        if key in ("name", "date_modified", "size", "kind"):
            self.state["sort_by"], self.sort_reverse = key, reverse
            self.touch()

    def toggle_hidden(self) -> None:
        self.state["show_hidden"] = not self.state.get("show_hidden", False)
        self.touch()

    # ---------------------------------------------------------------- rename, search, location

    def start_rename(self, win: Window, key: str) -> None:
        if key.startswith(TRASH) or not self.fs.exists(key):
            return
        name = paths.name(key)
        stem = name if self.fs.is_dir(key) else split_name(name)[0]
        if self.theme_name == "linux":
            return self.rename_dialog(win, key)
        self.select(win, key)
        win.data.update(renaming=key, rename_text=name)
        win.focus_id = "fm.rename"
        win.ui["fm.rename"] = {"caret": len(stem), "anchor": 0}
        lv = win.widget("fm.files")
        if isinstance(lv, ListView):
            lv.ensure_visible(key, win)
        self.touch()

    def commit_rename(self, win: Window) -> None:
        key = win.data.get("renaming")
        if not key:
            return
        text = win.data.get("rename_text", "")
        if self.files.rename_path(key, text):
            new = paths.join(paths.parent(key), text.strip())
            win.data.update(renaming=None, selected=new)
        else:
            win.data["renaming"] = None
        if win.focus_id == "fm.rename":
            win.focus_id = "fm.files"
        self.touch()

    def cancel_rename(self, win: Window) -> None:
        win.data["renaming"] = None
        win.focus_id = "fm.files"
        self.touch()

    def start_search(self, win: Window) -> None:
        self.commit_rename(win)
        win.data["search_open"] = True
        win.focus_id = "fm.search"
        win.ui["fm.search"] = {"caret": len(win.data.get("search") or ""), "anchor": 0}
        self.touch()

    def set_search(self, win: Window, text: str) -> None:
        win.data["search"] = text
        win.data["selected"] = None
        win.ui.pop("fm.files", None)

    def cancel_search(self, win: Window) -> None:
        win.data.update(search="", search_open=False)
        win.focus_id = "fm.files"
        self.touch()

    def start_location(self, win: Window) -> None:
        if self.theme_name == "macos":
            return self.go_to_folder_dialog(win)
        place = self.real_folder()
        text = location_label(place, self.theme_name) if place else ""
        win.data["location"] = text
        win.focus_id = "fm.location"
        win.ui["fm.location"] = {"caret": len(text), "anchor": 0}
        self.touch()

    def submit_location(self, win: Window) -> None:
        target = parse_location(win.data.get("location") or "", self.fs.folders, self.real_folder())
        if target is not None:
            self.navigate(win, target)
        win.data["location"] = None
        win.focus_id = "fm.files"
        self.touch()

    def cancel_location(self, win: Window) -> None:
        win.data["location"] = None
        win.focus_id = "fm.files"
        self.touch()

    # ---------------------------------------------------------------- new folder, delete, empty

    def new_folder(self, win: Window) -> None:
        folder = self.real_folder()
        if folder is None:
            return
        if self.theme_name == "linux":
            return self.new_folder_dialog(win, folder)
        path = self.files.create_folder(
            folder, self.fs.unique_name(folder, NEW_FOLDER[self.theme_name])
        )
        if path:
            self.start_rename(win, path)

    def confirm_delete(self, win: Window, key: str) -> None:
        dialog_view.confirm_delete(win, key, self.files)

    def confirm_empty_trash(self, win: Window) -> None:
        dialog_view.confirm_empty_trash(win, self.files)

    def compress_now(self, win: Window, key: str) -> None:
        look = self.theme_name
        if look == "linux":
            return self.compress_dialog(win, key)
        out = self.files.compress(key)
        if out:
            self.select(win, out)
            if look == "windows":  # File Explorer names the new archive inline
                self.start_rename(win, out)

    # ---------------------------------------------------------------- dialogs

    def rename_dialog(self, win: Window, key: str) -> None:
        name = paths.name(key)
        stem = name if self.fs.is_dir(key) else split_name(name)[0]
        what = "Folder" if self.fs.is_dir(key) else "File"

        def ok(text: str) -> None:
            if self.files.rename_path(key, text):
                self.select(win, paths.join(paths.parent(key), text.strip()))

        dialog_view.field_dialog(
            win, f"Rename {what}", f"{what} name", name, len(stem), "Rename", ok
        )

    def new_folder_dialog(self, win: Window, folder: str) -> None:
        def ok(text: str) -> None:
            path = self.files.create_folder(folder, text)
            if path:
                self.select(win, path)

        dialog_view.field_dialog(
            win, "New Folder", "Folder name", NEW_FOLDER["linux"], 15, "Create", ok
        )

    def compress_dialog(self, win: Window, key: str) -> None:
        name = paths.name(key)
        stem = name if self.fs.is_dir(key) else split_name(name)[0]

        def ok(text: str) -> None:
            fmt = dict(ARCHIVE_FORMATS)[dlg.data["values"]["format"]]
            out = self.files.compress(key, text.strip(), fmt)
            if out:
                self.select(win, out)

        dlg = dialog_view.field_dialog(
            win,
            "Create Archive",
            "Archive name",
            stem,
            len(stem),
            "Create",
            ok,
            extra=dialog_view.archive_format,
            values={"format": ARCHIVE_FORMATS[0][0]},
        )

    def go_to_folder_dialog(self, win: Window) -> None:
        def ok(text: str) -> None:
            target = parse_location(text, self.fs.folders, self.real_folder())
            if target is not None:
                self.navigate(win, target)

        start = self.real_folder() or "~"
        dialog_view.field_dialog(
            win, "Go to Folder", "Go to the folder:", start, len(start), "Go", ok
        )

    def tags_dialog(self, win: Window, key: str) -> None:
        current = [t for t in self.files.tags_of(key) if t in TAG_COLORS]
        dialogs.form_dialog(
            win,
            "Tags",
            (340, 350),
            lambda dlg, c: dialog_view.tags_form(dlg, c, paths.name(key)),
            lambda v: self.files.set_tags(key, [c for c in TAG_COLORS if c in v["tags"]]),
            {"tags": list(current)},
            ok_label="Done",
        )

    def info_dialog(self, win: Window, key: str) -> None:
        """Finder's Get Info: kind, size, where, tags and Open with (Change All…)."""
        if key.startswith(TRASH):
            return
        e = self.files.entry(key)
        dialogs.open_dialog(
            win,
            f"{e.name} Info",
            (400, 390),
            lambda dlg: dialog_view.info_view(self, dlg, key, e),
            {"app": self.files.opener_of(key)},
        )

    def info_choose(self, dlg: Window, key: str, app_id: str) -> None:
        dlg.data["app"] = app_id
        self.files.file_openers[key] = app_id  # Finder applies the choice to this file at once
        dlg.invalidate()

    def confirm_change_all(self, dlg: Window, key: str) -> None:
        app_id = dlg.data["app"]
        name = app_label(app_id, self.theme_name)
        dialogs.confirm_dialog(
            dlg,
            f"Are you sure you want to change all similar documents to open with “{name}”?",
            [
                ("cancel", "Cancel", None, False),
                (
                    "continue",
                    "Continue",
                    lambda: self.files.set_default_app(ext_of(key), app_id),
                    True,
                ),
            ],
        )

    def properties(self, win: Window, key: str) -> None:
        """File Explorer's / Files' Properties (General tab; Opens with: Change…)."""
        if key.startswith(TRASH) or not self.fs.exists(key):
            return
        e = self.files.entry(key)
        look = self.theme_name
        ext = ext_of(key)

        def apply(dlg: Window) -> None:
            if (
                not e.is_dir
                and dlg.data["app"] != self.files.defaults.get(ext)
                and look == "windows"
            ):
                self.files.set_default_app(ext, dlg.data["app"])

        dialogs.open_dialog(
            win,
            f"{e.name} Properties",
            (440, 460 if look == "windows" else 380),
            lambda dlg: dialog_view.properties_view(self, dlg, key, e, apply),
            {
                "app": self.files.opener_of(key),
                "tab": "General",
                "readonly": False,
                "hidden": False,
            },
        )

    def chooser_dialog(self, parent: Window, key: str, *, for_properties: bool = False) -> None:
        """Pick an app: File Explorer's 'Select an app' and GNOME's Open With dialog."""
        look = self.theme_name
        choices = self.files.app_choices(key)
        title = "Open with" if look == "windows" else "Open With"
        dialogs.open_dialog(
            parent,
            title,
            (440, 420),
            lambda dlg: dialog_view.chooser_view(self, dlg, parent, key, choices, for_properties),
            {"selected": None if not for_properties else parent.data.get("app"), "always": False},
        )

    # ---------------------------------------------------------------- view

    def build(self, win: Window) -> Widget:
        return window_view.build(self, win)

    def menus(self, win: Window) -> list[Menu]:
        return menu_view.menus(self, win)

    def app_menu_items(self, win: Window) -> list[MenuItem]:
        return menu_view.app_menu_items(self, win)
