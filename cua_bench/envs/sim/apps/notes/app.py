"""Notes / OneNote / Gnote (row 6).

State (``tasks/templates/notes.yaml``): ``notes`` ({title, body, folder, pinned, locked}),
``folders`` ({name}: Notes folders, OneNote sections, Gnote notebooks; the default one,
'Notes', 'Quick Notes' or 'Unfiled Notes', is always there) and ``deleted`` (notes moved
to Recently Deleted / Deleted Pages, which are not in ``notes``).

One main window: the folders on the left, the notes of the chosen folder (or the search
results) in the middle, the note on the right. Notes save as you type, as in all three
apps: in Notes and Gnote the first line of the text is the title, OneNote has a title
field above the page. Folder changes go through dialogs (New, Rename, Delete confirms);
notes move by drag and drop onto a folder, the note's context menu (Move To, Move or
Copy…, Move to Notebook) or Gnote's Notebook button.

This module holds the state and what the UI does to it; ``views`` draws it, ``oracle``
solves the templates.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.apps.notes import views
from cua_bench.envs.sim.apps.notes.data import (
    ALL,
    CONTAINER,
    DEFAULT_FOLDER,
    DELETED,
    DISTRACTOR_FOLDERS,
    DISTRACTOR_NOTES,
    EXPORT_FORMATS,
    GNOTE_PLACEHOLDER,
    compose,
    split_text,
)
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Menu, MenuItem, Widget
from cua_bench.envs.sim.window import Window


class NotesApp(App):
    app_id = "notes"
    icon_color = (230, 180, 40)
    icon_glyph = "N"
    default_size = (940, 580)

    def initial_state(self) -> dict[str, Any]:
        return {"notes": [], "folders": [{"name": self.default_folder}], "deleted": []}

    def seed(self, rng: random.Random) -> None:
        folders = rng.sample(DISTRACTOR_FOLDERS, k=rng.randint(1, 3))
        self.folders.extend({"name": f} for f in folders)
        homes = [self.default_folder, *folders]
        for title, body in rng.sample(DISTRACTOR_NOTES, k=rng.randint(3, 6)):
            self.notes.append(
                {
                    "title": title,
                    "body": body,
                    "folder": rng.choice(homes),
                    "pinned": False,
                    "locked": False,
                }
            )

    # ---------------------------------------------------------------- state helpers

    @property
    def default_folder(self) -> str:
        return DEFAULT_FOLDER[self.desktop.theme.name]

    @property
    def notes(self) -> list[dict[str, Any]]:
        return self.state.setdefault("notes", [])

    @property
    def folders(self) -> list[dict[str, Any]]:
        return self.state.setdefault("folders", [])

    @property
    def deleted(self) -> list[dict[str, Any]]:
        return self.state.setdefault("deleted", [])

    def folder_names(self) -> list[str]:
        names = [str(f.get("name", "")) for f in self.folders]
        default = self.default_folder
        return [default] + [n for n in names if n != default] if default in names else names

    def has(self, note: dict[str, Any] | None) -> bool:
        return note is not None and any(n is note for n in self.notes)

    def key_of(self, note: dict[str, Any]) -> str:
        for i, n in enumerate(self.notes):
            if n is note:
                return str(i)
        raise KeyError("the note is no longer in the notes")

    def note_at(self, key: str) -> dict[str, Any] | None:
        if not key.isdigit() or int(key) >= len(self.notes):
            return None
        return self.notes[int(key)]

    @staticmethod
    def matches(note: dict[str, Any], query: str) -> bool:
        q = query.strip().casefold()
        return not q or q in compose(note).casefold()

    def listed(self, win: Window) -> list[dict[str, Any]]:
        """The notes the middle column shows, newest first (pinned ones on top)."""
        query = win.data.get("query", "")
        folder = win.data.get("folder")
        if folder == DELETED:
            return list(reversed(self.deleted))
        if query.strip():
            found = [n for n in self.notes if self.matches(n, query)]
        else:
            found = [n for n in self.notes if folder == ALL or n.get("folder") == folder]
        found.reverse()
        return sorted(found, key=lambda n: not n.get("pinned"))

    # ---------------------------------------------------------------- windows

    def main_window(self) -> Window | None:
        wins = self.main_windows()
        return wins[-1] if wins else None

    def open_main(self, rng: random.Random | None = None) -> Window:
        title = {"macos": "Notes", "windows": "My Notebook - OneNote", "linux": "Gnote"}
        win = self.open_window(
            title[self.theme_name], rng=rng, data={"folder": self.default_folder, "query": ""}
        )
        self.open_folder(win, self.default_folder)
        return win

    def activate(self) -> None:
        win = self.main_window()
        if win is None:
            self.open_main()
        else:
            self.desktop.raise_window(win)

    def sync(self) -> None:
        names = self.folder_names()
        for win in self.main_windows():
            data = win.data
            if data.get("folder") not in (*names, ALL, DELETED):
                self.open_folder(win, self.default_folder)
            if data.get("selected") is not None and not self.has(data["selected"]):
                data["selected"] = None

    # ---------------------------------------------------------------- actions

    def open_folder(self, win: Window, folder: str) -> None:
        win.data.update(folder=folder, query="")
        listed = self.listed(win)
        self.select(win, listed[0] if listed and folder != DELETED else None)

    def select(self, win: Window, note: dict[str, Any] | None) -> None:
        if note is not win.data.get("selected"):
            for wid in ("notes.editor", "notes.title", "notes.body"):
                win.ui.pop(wid, None)  # a new caret and undo history per note
        win.data["selected"] = note
        self.touch()

    def current_home(self, win: Window) -> str:
        folder = win.data.get("folder")
        return folder if folder in self.folder_names() else self.default_folder

    def new_note(self, win: Window) -> None:
        note = {
            "title": "",
            "body": "",
            "folder": self.current_home(win),
            "pinned": False,
            "locked": False,
        }
        if self.theme_name == "linux":  # Gnote names the note and selects the name
            taken = {n.get("title") for n in self.notes}
            i = len(self.notes) + 1
            while f"New Note {i}" in taken:
                i += 1
            note.update(title=f"New Note {i}", body=GNOTE_PLACEHOLDER)
        self.notes.append(note)
        win.data["query"] = ""
        if win.data.get("folder") == DELETED:
            win.data["folder"] = note["folder"]
        self.select(win, note)
        if self.theme_name == "windows":
            win.focus("notes.title")
        else:
            win.focus("notes.editor")
            if self.theme_name == "linux":
                win.ui["notes.editor"] = {"caret": len(note["title"]), "anchor": 0}

    def edit_text(self, win: Window, note: dict[str, Any], text: str) -> None:
        note["title"], note["body"] = split_text(text)
        win.data["raw"] = (note, text)

    def editor_text(self, win: Window, note: dict[str, Any]) -> str:
        """The editor's text: what was typed, while it still says what the note holds."""
        raw = win.data.get("raw")
        if raw and raw[0] is note and split_text(raw[1]) == (note.get("title"), note.get("body")):
            return raw[1]
        return compose(note)

    def delete_note(
        self, win: Window, note: dict[str, Any] | None, *, confirm: bool = True
    ) -> None:
        if not self.has(note):
            return
        if confirm and self.theme_name == "linux":
            dialogs.confirm_dialog(
                win,
                "Really delete this note? If you delete a note it is permanently lost.",
                [
                    ("cancel", "Cancel", None, False),
                    ("delete", "Delete", lambda: self.delete_note(win, note, confirm=False), True),
                ],
            )
            return
        listed = self.listed(win)
        index = next((i for i, n in enumerate(listed) if n is note), 0)
        self.state["notes"] = [n for n in self.notes if n is not note]
        self.deleted.append(note)
        rest = [n for n in listed if n is not note]
        self.select(win, rest[min(index, len(rest) - 1)] if rest else None)

    def move_note(
        self, win: Window, note: dict[str, Any] | None, folder: str, *, copy: bool = False
    ) -> None:
        if not self.has(note) or folder not in self.folder_names():
            return
        if copy:
            self.notes.append({**note, "folder": folder})
        else:
            note["folder"] = folder
        listed = self.listed(win)
        if win.data.get("selected") is note and not any(n is note for n in listed):
            self.select(win, listed[0] if listed else None)  # it left the folder on show
        self.touch()

    def toggle_pin(self, note: dict[str, Any]) -> None:
        note["pinned"] = not note.get("pinned")
        self.touch()

    def create_folder(self, win: Window, name: str) -> None:
        name = name.strip()
        if not name or name in self.folder_names():
            return
        self.folders.append({"name": name})
        self.open_folder(win, name)

    def rename_folder(self, old: str, new: str) -> None:
        new = new.strip()
        if not new or new == old or new in self.folder_names() or old == self.default_folder:
            return
        for f in self.folders:
            if f.get("name") == old:
                f["name"] = new
        for n in self.notes:
            if n.get("folder") == old:
                n["folder"] = new
        for win in self.main_windows():
            if win.data.get("folder") == old:
                win.data["folder"] = new
        self.touch()

    def delete_folder(self, win: Window, name: str) -> None:
        """Notes and OneNote delete the folder's notes with it; Gnote unfiles them."""
        if name == self.default_folder:
            return
        self.state["folders"] = [f for f in self.folders if f.get("name") != name]
        for n in [n for n in self.notes if n.get("folder") == name]:
            if self.theme_name == "linux":
                n["folder"] = self.default_folder
            else:
                self.state["notes"] = [m for m in self.notes if m is not n]
                self.deleted.append(n)
        self.sync()
        self.touch()

    def replace(self, note: dict[str, Any], old: str, new: str, *, every: bool) -> None:
        if old and note is not None:
            note["body"] = str(note.get("body", "")).replace(old, new, -1 if every else 1)
            self.touch()

    def import_file(self, win: Window, path: str) -> None:
        """File > Import to Notes: a note per file, in the Imported Notes folder."""
        text = self.desktop.fs.read(path)
        if text is None:
            return
        if "Imported Notes" not in self.folder_names():
            self.folders.append({"name": "Imported Notes"})
        title, body = split_text(text.rstrip("\n"))
        note = {
            "title": title,
            "body": body,
            "folder": "Imported Notes",
            "pinned": False,
            "locked": False,
        }
        self.notes.append(note)
        win.data.update(folder="Imported Notes", query="")
        self.select(win, note)

    def export(self, note: dict[str, Any], path: str) -> None:
        title, body = note.get("title") or "Untitled", note.get("body", "")
        ext = paths.name(path).rpartition(".")[2].lower()
        if ext == "html":
            text = f"<html><head><title>{title}</title></head><body><h1>{title}</h1><p>{body}</p></body></html>\n"
        elif ext == "pdf":
            text = f"%PDF-1.4\n% {title}\n{body}\n%%EOF\n"
        else:
            text = f"{title}\n\n{body}\n"
        self.desktop.fs.write(path, text)

    # ---------------------------------------------------------------- dialogs

    def name_dialog(
        self,
        win: Window,
        title: str,
        label: str,
        value: str,
        on_ok: Callable[[str], None],
        ok_label: str = "OK",
    ) -> None:
        dlg = dialogs.form_dialog(
            win,
            title,
            (440, 170),
            lambda dlg, c: views.name_form(dlg, c, label),
            lambda v: on_ok(v["name"]),
            {"name": value},
            ok_label=ok_label,
        )
        dlg.focus_id = "name.field"
        dlg.ui["name.field"] = {"caret": len(value), "anchor": 0}  # the proposed name is selected

    def new_folder_dialog(self, win: Window) -> None:
        theme = self.theme_name
        if theme == "windows":
            i = 1
            while f"New Section {i}" in self.folder_names():
                i += 1
            self.name_dialog(
                win,
                "New Section",
                "Section name:",
                f"New Section {i}",
                lambda n: self.create_folder(win, n),
            )
        elif theme == "linux":
            self.name_dialog(
                win,
                "Create Notebook",
                "Notebook name:",
                "",
                lambda n: self.create_folder(win, n),
                ok_label="Create",
            )
        else:
            self.name_dialog(
                win, "New Folder", "Name:", "New Folder", lambda n: self.create_folder(win, n)
            )

    def rename_folder_dialog(self, win: Window, name: str) -> None:
        word = CONTAINER[self.theme_name]
        self.name_dialog(
            win,
            f"Rename {word}",
            f"{word} name:",
            name,
            lambda n: self.rename_folder(name, n),
            ok_label="Rename",
        )

    def delete_folder_dialog(self, win: Window, name: str) -> None:
        count = sum(1 for n in self.notes if n.get("folder") == name)
        message = {
            "macos": f"Are you sure you want to delete the folder “{name}”?"
            + (f" Its {count} notes will be moved to Recently Deleted." if count else ""),
            "windows": f"Are you sure you want to delete the section “{name}”?",
            "linux": f"Really delete the notebook “{name}”? Its notes will not be deleted.",
        }[self.theme_name]
        dialogs.confirm_dialog(
            win,
            message,
            [
                ("cancel", "Cancel", None, False),
                ("delete", "Delete", lambda: self.delete_folder(win, name), True),
            ],
        )

    def move_dialog(self, win: Window, note: dict[str, Any]) -> None:
        """OneNote's Move or Copy Pages: pick a section, then Move or Copy."""

        def view(dlg: Window) -> Widget:
            return views.move_form(
                dlg,
                note,
                self.folder_names(),
                lambda target, copy: self.move_note(win, note, target, copy=copy),
            )

        dialogs.open_dialog(win, "Move or Copy Pages", (440, 360), view, {"target": None})

    def replace_dialog(self, win: Window) -> None:
        note = win.data.get("selected")
        if not self.has(note):
            return

        def build(dlg: Window, c: Rect) -> list[Widget]:
            return views.replace_form(
                dlg, c, lambda old, new: self.replace(note, old, new, every=False)
            )

        dlg = dialogs.form_dialog(
            win,
            "Find and Replace",
            (480, 200),
            build,
            lambda v: self.replace(note, v["find"], v["with"], every=True),
            {"find": "", "with": ""},
            ok_label="Replace All",
        )
        dlg.focus_id = "replace.find"

    def export_dialog(self, win: Window) -> None:
        note = win.data.get("selected")
        if not self.has(note):
            return
        title = note.get("title") or "Untitled"
        if self.theme_name != "windows":
            ext = "pdf" if self.theme_name == "macos" else "html"
            dialogs.save_dialog(
                win,
                name=f"{title}.{ext}",
                folder="Documents",
                on_save=lambda p: self.export(note, p),
            )
            return

        def ok(v: dict[str, Any]) -> None:
            ext = EXPORT_FORMATS[v["format"]]
            name = f"{title}.{ext}" if v["what"] == "Page" else f"{note.get('folder')}.{ext}"
            dialogs.save_dialog(
                win, name=name, folder="Documents", on_save=lambda p: self.export(note, p)
            )

        dialogs.form_dialog(
            win,
            "Export",
            (460, 200),
            views.export_form,
            ok,
            {"what": "Page", "format": "PDF (*.pdf)"},
            ok_label="Export",
        )

    def import_dialog(self, win: Window) -> None:
        dialogs.open_file_dialog(
            win,
            folder="Documents",
            on_open=lambda p: self.import_file(win, p),
            extensions=(".txt", ".md", ".html"),
        )

    def submenu(self, win: Window, items: list[MenuItem], name: str) -> None:
        """A submenu (Move To ▸) opens beside the item that was chosen."""
        x, y = win.desktop.pointer
        win.desktop.open_popup(
            items, Rect(int(x) + 80, int(y) - 14, 0, 0), owner=win, popup_id=f"menu:{name}"
        )

    def popup_below(self, win: Window, r: Rect, items: list[MenuItem], name: str) -> None:
        win.desktop.open_popup(
            items, win.to_screen(Rect(r.x, r.bottom, r.w, 0)), owner=win, popup_id=f"menu:{name}"
        )

    # ---------------------------------------------------------------- view

    def menus(self, win: Window) -> list[Menu]:
        return views.menu_bar(self, win)

    def build(self, win: Window) -> Widget:
        return views.window(self, win)
