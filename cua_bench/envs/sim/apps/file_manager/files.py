"""The file manager's model of the desktop's file system (:class:`Files`).

What it keeps beyond the file system: modification dates, Finder's per-file "Open with",
and, in the app's state, the tags, sidebar favourites and Trash origins, all of which
follow an item that moves. What a view shows for each item (:class:`Entry`) and for the
place the window shows (search results, the Trash, tags, Recents). And what the file
manager does to items: move, copy, trash, restore, delete, rename, compress, tag.

It sees the app through :class:`FilesHost` (``FileManagerApp`` is the one
implementation): the state, the place shown, the sort order, the pasteboard.
"""

from __future__ import annotations

import zlib
from collections.abc import Callable
from typing import Any, Protocol

from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.file_manager.data import (
    COPY_NAME,
    OPENERS,
    TRASH,
    ext_of,
    is_hidden,
    split_name,
    within,
)
from cua_bench.envs.sim.apps.file_manager.labels import (
    date_label,
    display_name,
    format_size,
    kind_of,
    location_label,
    size_of,
)
from cua_bench.envs.sim.apps.file_manager.widgets import TAG_COLORS, Entry
from cua_bench.envs.sim.desktop import Desktop
from cua_bench.envs.sim.window import Window


def payload_key(payload: Any) -> str | None:
    """The item a list row dragged from a file list or the sidebar carries."""
    if isinstance(payload, tuple) and len(payload) == 3 and payload[0] == "row":
        key = payload[2]
        if isinstance(key, str) and (key.startswith("~/") or key.startswith(TRASH)):
            return key
    return None


class FilesHost(Protocol):
    """What :class:`Files` reads of the app (``FileManagerApp``)."""

    desktop: Desktop
    state: dict[str, Any]
    pasteboard: dict[str, Any] | None  # {"paths": [...], "cut": bool}
    sort_reverse: bool

    @property
    def theme_name(self) -> str: ...
    @property
    def here(self) -> str: ...
    def touch(self) -> None: ...


class Files:
    """Items of the file system as the file manager lists, describes and changes them."""

    def __init__(self, app: FilesHost) -> None:
        self.app = app
        self.mtimes: dict[str, int] = {}  # path -> minutes relative to NOW
        self.file_openers: dict[str, str] = {}  # Finder's per-file "Open with"
        self._clock = 0

    @property
    def fs(self) -> paths.FileSystem:
        return self.app.desktop.fs

    @property
    def state(self) -> dict[str, Any]:
        return self.app.state

    @property
    def theme_name(self) -> str:
        return self.app.theme_name

    @property
    def defaults(self) -> dict[str, str]:
        return self.app.desktop.system.setdefault("default_apps", {})

    def touch(self) -> None:
        self.app.touch()

    def sync_trash(self) -> None:
        """``trash_origins`` and the Trash agree: one record per item, its Put Back place."""
        trash = self.fs.trash
        origins = self.state.setdefault("trash_origins", [])
        known = {o["name"]: o for o in origins}
        for key, item in trash.items():
            record = known.get(key)
            if record is None:
                origins.append({"name": key, "original_path": item.original})
            elif paths.norm(record["original_path"]) != item.original:
                item.original = paths.norm(record["original_path"])
        if any(o["name"] not in trash for o in origins):
            origins[:] = [o for o in origins if o["name"] in trash]

    # ---------------------------------------------------------------- metadata

    def nbytes(self, path: str) -> int:
        return size_of(paths.name(path), self.fs.read(path) or "")

    def size_label(self, path: str, is_dir: bool) -> str:
        look = self.theme_name
        if is_dir:
            if look == "linux":
                n = len([c for c, _ in self.fs.listdir(path) if not is_hidden(c)])
                return f"{n} item" + ("" if n == 1 else "s")
            return "--" if look == "macos" else ""
        return format_size(self.nbytes(path), look)

    def mtime(self, path: str) -> int:
        """Minutes relative to NOW (negative: in the past); stable per path."""
        if path in self.mtimes:
            return self.mtimes[path]
        return -(zlib.crc32(path.encode()) % (420 * 24 * 60)) - 60

    def touch_path(self, path: str) -> None:
        self._clock += 1
        self.mtimes[path] = self._clock

    def tags_of(self, path: str) -> tuple[str, ...]:
        return tuple(t["tag"] for t in self.state.get("tags", []) if t.get("path") == path)

    # ---------------------------------------------------------------- entries

    def entry(self, path: str, where: str = "") -> Entry:
        is_dir = self.fs.is_dir(path)
        name = paths.name(path)
        board = self.app.pasteboard
        cut = bool(board and board["cut"] and path in board["paths"])
        return Entry(
            key=path,
            name=name,
            is_dir=is_dir,
            kind=kind_of(name, is_dir, self.theme_name),
            size=self.size_label(path, is_dir),
            date=date_label(self.mtime(path), self.theme_name),
            where=where,
            hidden=is_hidden(name),
            cut=cut,
            tags=self.tags_of(path),
            ext=ext_of(name) if not is_dir else "",
            mtime=self.mtime(path),
            nbytes=0 if is_dir else self.nbytes(path),
        )

    def trash_entry(self, key: str) -> Entry:
        item = self.fs.trash[key]
        is_dir = "" not in item.files
        text = item.files.get("", "")
        look = self.theme_name
        return Entry(
            key=TRASH + key,
            name=key,
            is_dir=is_dir,
            kind=kind_of(key, is_dir, look),
            size="" if is_dir else format_size(size_of(key, text), look),
            date=date_label(self.mtime(TRASH + key), look),
            where=location_label(paths.parent(item.original), look),
            tags=self.tags_of(TRASH + key),
            ext=ext_of(key) if not is_dir else "",
            mtime=self.mtime(TRASH + key),
            nbytes=size_of(key, text),
        )

    def visible(self, name: str) -> bool:
        return self.state.get("show_hidden") or not is_hidden(name)

    def entries(self, win: Window) -> list[Entry]:
        place = self.app.here
        theme = self.app.desktop.theme
        query = (win.data.get("search") or "").strip().lower()
        if query:
            root = place if self.fs.is_dir(place) else "~"
            found = [
                p
                for p in sorted(self.fs.files.keys() | self.fs.folders)
                if p != root
                and within(p, root)
                and query in paths.name(p).lower()
                and all(self.visible(part) for part in p[2:].split("/"))
            ]
            return self.sorted([self.entry(p, display_name(paths.parent(p), theme)) for p in found])
        if place == TRASH:
            return self.sorted([self.trash_entry(k) for k in sorted(self.fs.trash)])
        if place.startswith("tag:") or place in ("starred", "home"):
            tag = {"starred": "starred", "home": "favorite"}.get(place, place[4:])
            tagged = [t["path"] for t in self.state.get("tags", []) if t.get("tag") == tag]
            found = [p for p in dict.fromkeys(tagged) if self.fs.exists(p) and p.startswith("~")]
            return self.sorted([self.entry(p, display_name(paths.parent(p), theme)) for p in found])
        if place == "recents":
            recent = sorted(
                (p for p in self.fs.files if all(not is_hidden(x) for x in p[2:].split("/"))),
                key=lambda p: (-self.mtime(p), p),
            )[:30]
            return [self.entry(p, display_name(paths.parent(p), theme)) for p in recent]
        if not self.fs.is_dir(place):
            return []
        children = [paths.join(place, n) for n, _ in self.fs.listdir(place) if self.visible(n)]
        return self.sorted([self.entry(p) for p in children])

    def sorted(self, entries: list[Entry]) -> list[Entry]:
        key = self.state.get("sort_by", "name")
        by: dict[str, Callable[[Entry], Any]] = {
            "name": lambda e: e.name.lower(),
            "date_modified": lambda e: (-e.mtime, e.name.lower()),
            "size": lambda e: (-e.nbytes, e.name.lower()),
            "kind": lambda e: (e.kind.lower(), e.name.lower()),
        }
        out = sorted(entries, key=by.get(key, by["name"]), reverse=self.app.sort_reverse)
        if self.theme_name != "macos":  # File Explorer and Files keep folders on top
            out.sort(key=lambda e: not e.is_dir)
        return out

    # ---------------------------------------------------------------- file operations

    def _remap(self, old: str, new: str | None) -> None:
        """Tags, favourites, dates and per-file openers follow an item that moved."""

        def mp(p: str) -> str | None:
            if not within(p, old):
                return p
            return None if new is None else new + p[len(old) :]

        self.mtimes = {mp(k) or k: v for k, v in self.mtimes.items() if mp(k)}
        self.file_openers = {mp(k) or k: v for k, v in self.file_openers.items() if mp(k)}
        tags = self.state.setdefault("tags", [])
        tags[:] = [{**t, "path": mp(t["path"])} for t in tags if mp(t["path"])]
        favs = self.state.setdefault("sidebar_favorites", [])
        if new is None or new.startswith(TRASH):
            favs[:] = [f for f in favs if not within(f, old)]
        else:
            favs[:] = [mp(f) or f for f in favs]

    def move_path(self, src: str, folder: str) -> str | None:
        """Move a file or folder (or an item of the Trash) into ``folder``."""
        if src.startswith(TRASH):
            return self.restore_to(src, folder)
        if not self.fs.exists(src) or not self.fs.is_dir(folder) or within(folder, src):
            return None
        if paths.parent(src) == folder:
            return None
        dst = paths.join(folder, self.fs.unique_name(folder, paths.name(src)))
        self.mtimes.setdefault(src, self.mtime(src))
        self.fs.move(src, dst)
        self._remap(src, dst)
        self.touch()
        return dst

    def copy_path(self, src: str, folder: str) -> str | None:
        if not self.fs.exists(src) or not self.fs.is_dir(folder):
            return None
        name = paths.name(src)
        if paths.parent(src) == folder or self.fs.exists(paths.join(folder, name)):
            name = self.copy_name(folder, name)
        dst = paths.join(folder, name)
        self.fs.copy(src, dst)
        self.mtimes[dst] = self.mtime(src)
        self.touch()
        return dst

    def copy_name(self, folder: str, name: str) -> str:
        stem, ext = split_name(name)
        first, nth = COPY_NAME[self.theme_name]
        candidate, n = first.format(stem=stem, ext=ext), 2
        while self.fs.exists(paths.join(folder, candidate)):
            candidate, n = nth.format(stem=stem, ext=ext, n=n), n + 1
        return candidate

    def trash(self, key: str) -> None:
        if key.startswith(TRASH) or not self.fs.exists(key) or key == "~":
            return
        self.mtimes.setdefault(key, self.mtime(key))
        name = self.fs.delete(key)
        self.state.setdefault("trash_origins", []).append({"name": name, "original_path": key})
        self._remap(key, TRASH + name)
        self.touch_path(TRASH + name)
        if self.app.pasteboard and key in self.app.pasteboard["paths"]:
            self.app.pasteboard = None
        self.touch()

    def origin_of(self, key: str) -> str:
        name = key[len(TRASH) :]
        for o in self.state.get("trash_origins", []):
            if o["name"] == name:
                return paths.norm(o["original_path"])
        item = self.fs.trash.get(name)
        return item.original if item else paths.join("~", name)

    def restore(self, key: str) -> str | None:
        """Put Back / Restore: return an item of the Trash to where it came from."""
        origin = self.origin_of(key)
        return self.restore_to(key, paths.parent(origin), paths.name(origin))

    def restore_to(self, key: str, folder: str, name: str | None = None) -> str | None:
        tkey = key[len(TRASH) :]
        item = self.fs.trash.get(tkey)
        if item is None:
            return None
        self.fs.mkdir(folder)
        name = self.fs.unique_name(folder, name or tkey)
        item.original = paths.join(folder, name)
        dst = self.fs.restore(tkey)
        origins = self.state.setdefault("trash_origins", [])
        origins[:] = [o for o in origins if o["name"] != tkey]
        self._remap(key, dst)
        self.touch()
        return dst

    def restore_all(self) -> None:
        for key in sorted(self.fs.trash):
            self.restore(TRASH + key)

    def delete_now(self, key: str) -> None:
        """Delete for good: the item skips (or leaves) the Trash."""
        if key.startswith(TRASH):
            self.fs.trash.pop(key[len(TRASH) :], None)
            self.fs.version += 1
        elif self.fs.exists(key):
            self.fs.trash.pop(self.fs.delete(key), None)
        self._remap(key, None)
        self.sync_trash()
        self.touch()

    def empty_trash(self) -> None:
        for key in list(self.fs.trash):
            self._remap(TRASH + key, None)
        self.fs.empty_trash()
        self.state["trash_origins"] = []
        self.touch()

    def is_dir(self, key: str) -> bool:
        """A folder, also for an item of the Trash."""
        if key.startswith(TRASH):
            item = self.fs.trash.get(key[len(TRASH) :])
            return bool(item) and "" not in item.files
        return self.fs.is_dir(key)

    def create_folder(self, folder: str, name: str) -> str | None:
        name = name.strip()
        if not name or "/" in name or self.fs.exists(paths.join(folder, name)):
            return None
        path = paths.join(folder, name)
        self.fs.mkdir(path)
        self.touch_path(path)
        self.touch()
        return path

    def rename_path(self, path: str, new_name: str) -> bool:
        new_name = new_name.strip()
        if not new_name or "/" in new_name or not self.fs.exists(path):
            return False
        if new_name == paths.name(path):
            return True
        dst = paths.join(paths.parent(path), new_name)
        if self.fs.exists(dst):
            return False
        self.mtimes.setdefault(path, self.mtime(path))
        self.fs.move(path, dst)
        self._remap(path, dst)
        self.touch()
        return True

    def compress(self, path: str, archive: str | None = None, fmt: str = "zip") -> str | None:
        if not self.fs.exists(path):
            return None
        folder, name = paths.parent(path), paths.name(path)
        if self.fs.is_dir(path):
            inside = [p for p in self.fs.files if within(p, path) and p != path]
            entries = sorted(f"{name}/{p[len(path) + 1 :]}" for p in inside)
            base = name
        else:
            entries, base = [name], split_name(name)[0]
        target = self.fs.unique_name(folder, f"{archive or base}.{fmt}")
        out = paths.join(folder, target)
        self.fs.write(out, paths.archive_text(fmt, entries))
        self.touch_path(out)
        archiver = self.app.desktop.apps.get("archive_manager")
        if archiver is not None:  # its catalogue lists every archive on disk
            archiver.state.setdefault("archives", []).append(
                {"path": out, "format": fmt, "entries": entries, "password": None}
            )
        self.touch()
        return out

    def drop_on_sidebar(self, payload: Any, key: str | None, places: dict[str, str | None]) -> bool:
        """An item dropped on a sidebar place: into that folder, the Trash, a tag, Favorites."""
        src = payload_key(payload)
        if src is None or key is None:
            return False
        if key == "trash":
            self.trash(src)
        elif key in ("hdr:favorites", "hdr:quick"):
            self.add_favorite(src)
        elif key.startswith("tag:") and not src.startswith(TRASH):
            if key[4:] not in self.tags_of(src):
                self.toggle_mark(src, key[4:])
        elif key == "starred" and not src.startswith(TRASH):
            if "starred" not in self.tags_of(src):
                self.toggle_mark(src, "starred")
        else:
            place = places.get(key)
            if not place or not place.startswith("~"):
                return False
            self.move_path(src, place)
        return True

    def drop_on_files(self, payload: Any, key: str | None) -> bool:
        """An item dropped on a folder of the list: moved into it."""
        src = payload_key(payload)
        if src is None or key is None or key == src or not self.fs.is_dir(key):
            return False
        self.move_path(src, key)
        return True

    # ---------------------------------------------------------------- tags, favourites, openers

    def set_tags(self, path: str, colours: list[str]) -> None:
        tags = self.state.setdefault("tags", [])
        tags[:] = [t for t in tags if not (t["path"] == path and t["tag"] in TAG_COLORS)]
        tags.extend({"path": path, "tag": c} for c in colours)
        self.touch()

    def toggle_mark(self, path: str, tag: str) -> None:
        tags = self.state.setdefault("tags", [])
        if any(t["path"] == path and t["tag"] == tag for t in tags):
            tags[:] = [t for t in tags if not (t["path"] == path and t["tag"] == tag)]
        else:
            tags.append({"path": path, "tag": tag})
        self.touch()

    def add_favorite(self, path: str) -> None:
        favs = self.state.setdefault("sidebar_favorites", [])
        if path.startswith("~") and self.fs.is_dir(path) and path not in favs:
            favs.append(path)
            self.touch()

    def remove_favorite(self, path: str) -> None:
        favs = self.state.setdefault("sidebar_favorites", [])
        if path in favs:
            favs.remove(path)
            self.touch()

    def set_default_app(self, ext: str, app_id: str) -> None:
        if ext:
            self.defaults[ext] = app_id
            self.touch()

    def opener_of(self, path: str) -> str:
        return self.file_openers.get(path) or self.defaults.get(ext_of(path), "text_editor")

    def app_choices(self, path: str) -> list[str]:
        ext = ext_of(path)
        out = list(OPENERS.get(ext, ["text_editor", "vscode"]))
        for extra in (self.defaults.get(ext), self.file_openers.get(path), "vscode", "chrome"):
            if extra and extra not in out:
                out.append(extra)
        return out
