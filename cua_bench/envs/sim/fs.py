"""The simulated desktop's file system: text files and folders in memory, and a Trash.

Paths use the checker spelling: '~/Documents/notes.txt' under the home folder, and
'trash:notes.txt' for an item in the Trash / Recycle Bin.
"""

from __future__ import annotations

import posixpath
from dataclasses import dataclass, field

HOME_FOLDERS = ("Desktop", "Documents", "Downloads", "Pictures", "Music", "Videos")


def norm(path: str) -> str:
    """Canonical spelling of a path ('~/a//b/' -> '~/a/b')."""
    if path.startswith("trash:"):
        return "trash:" + path[len("trash:") :].strip("/")
    if path == "~" or path.startswith("~/"):
        rest = posixpath.normpath(path[2:]) if len(path) > 2 else ""
        return "~" if rest in ("", ".") else "~/" + rest
    return posixpath.normpath(path)


def parent(path: str) -> str:
    return posixpath.dirname(norm(path)) or "~"


def name(path: str) -> str:
    return posixpath.basename(norm(path))


def join(folder: str, child: str) -> str:
    return norm(folder.rstrip("/") + "/" + child)


def archive_text(fmt: str, entries: list[str]) -> str:
    """What an archive file holds on the simulated disk: its format and member paths."""
    return f"{fmt} archive:\n" + "".join(f"{e}\n" for e in entries)


def archive_members(text: str | None) -> list[str] | None:
    """The member paths of an archive file written by :func:`archive_text`, else ``None``."""
    head, _, rest = (text or "").partition("\n")
    if not head.endswith(" archive:") or " " in head[: -len(" archive:")]:
        return None
    return [line for line in rest.split("\n") if line]


@dataclass
class TrashItem:
    """A deleted file or folder and where it came from."""

    original: str
    files: dict[str, str]  # relative path ('' for a file itself) -> content
    folders: list[str]


@dataclass
class FileSystem:
    files: dict[str, str] = field(default_factory=dict)
    folders: set[str] = field(default_factory=lambda: {"~", *(f"~/{f}" for f in HOME_FOLDERS)})
    trash: dict[str, TrashItem] = field(default_factory=dict)
    version: int = 0

    def _touch(self) -> None:
        self.version += 1

    # -- queries
    def exists(self, path: str) -> bool:
        p = norm(path)
        if p.startswith("trash:"):
            return p[6:] in self.trash
        return p in self.files or p in self.folders

    def is_dir(self, path: str) -> bool:
        return norm(path) in self.folders

    def read(self, path: str) -> str | None:
        p = norm(path)
        if p.startswith("trash:"):
            item = self.trash.get(p[6:])
            return item.files.get("") if item else None
        return self.files.get(p)

    def listdir(self, folder: str) -> list[tuple[str, bool]]:
        """(name, is_folder) of a folder's children, folders first, by name."""
        f = norm(folder)
        names = {posixpath.basename(p): False for p in self.files if parent(p) == f}
        names.update(
            {posixpath.basename(p): True for p in self.folders if p != f and parent(p) == f}
        )
        return sorted(names.items(), key=lambda kv: (not kv[1], kv[0].lower()))

    # -- changes
    def mkdir(self, path: str) -> None:
        p = norm(path)
        while p not in self.folders and p not in ("~", "/", ""):
            self.folders.add(p)
            p = parent(p)
        self._touch()

    def write(self, path: str, text: str) -> None:
        p = norm(path)
        if p.startswith("trash:"):  # a setup's 'trash:NAME': an item already in the Trash
            key = p[len("trash:") :]
            self.trash[key] = TrashItem(join("~", key), {"": text}, [])
            self._touch()
            return
        self.mkdir(parent(p))
        self.files[p] = text
        self._touch()

    def _subtree(self, path: str) -> tuple[dict[str, str], list[str]]:
        p = norm(path)
        files = {k[len(p) + 1 :]: v for k, v in self.files.items() if k.startswith(p + "/")}
        folders = [k[len(p) + 1 :] for k in self.folders if k.startswith(p + "/")]
        return files, folders

    def _remove(self, path: str) -> None:
        p = norm(path)
        self.files.pop(p, None)
        for k in [k for k in self.files if k.startswith(p + "/")]:
            del self.files[k]
        for k in [k for k in self.folders if k == p or k.startswith(p + "/")]:
            self.folders.discard(k)

    def move(self, src: str, dst: str) -> None:
        s, d = norm(src), norm(dst)
        if s == d:
            return
        if s in self.files:
            self.write(d, self.files.pop(s))
        elif s in self.folders:
            files, folders = self._subtree(s)
            self._remove(s)
            self.mkdir(d)
            for rel in folders:
                self.mkdir(join(d, rel))
            for rel, text in files.items():
                self.write(join(d, rel), text)
        self._touch()

    def copy(self, src: str, dst: str) -> None:
        s, d = norm(src), norm(dst)
        if s in self.files:
            self.write(d, self.files[s])
        elif s in self.folders:
            files, folders = self._subtree(s)
            self.mkdir(d)
            for rel in folders:
                self.mkdir(join(d, rel))
            for rel, text in files.items():
                self.write(join(d, rel), text)

    def unique_name(self, folder: str, wanted: str) -> str:
        """``wanted``, or 'stem 2.ext' style when taken."""
        if not self.exists(join(folder, wanted)):
            return wanted
        stem, dot, ext = wanted.rpartition(".")
        if not dot:
            stem, ext = wanted, ""
        i = 2
        while self.exists(join(folder, f"{stem} {i}{'.' + ext if ext else ''}")):
            i += 1
        return f"{stem} {i}{'.' + ext if ext else ''}"

    def delete(self, path: str) -> str:
        """Move a file or folder to the Trash; returns its name there."""
        p = norm(path)
        base = posixpath.basename(p)
        key = base
        i = 2
        while key in self.trash:
            key = f"{base} {i}"
            i += 1
        if p in self.files:
            self.trash[key] = TrashItem(p, {"": self.files[p]}, [])
        else:
            files, folders = self._subtree(p)
            self.trash[key] = TrashItem(p, files, folders)
        self._remove(p)
        self._touch()
        return key

    def restore(self, key: str) -> str:
        item = self.trash.pop(key)
        if "" in item.files:
            self.write(item.original, item.files[""])
        else:
            self.mkdir(item.original)
            for rel in item.folders:
                self.mkdir(join(item.original, rel))
            for rel, text in item.files.items():
                self.write(join(item.original, rel), text)
        self._touch()
        return item.original

    def empty_trash(self) -> None:
        self.trash.clear()
        self._touch()
