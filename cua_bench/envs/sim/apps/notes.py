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
"""

from __future__ import annotations

import random
from collections.abc import Callable, Iterator
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.oracle import Driver, OracleError, first_of
from cua_bench.envs.sim.widgets import (
    Button,
    Dropdown,
    Label,
    ListView,
    Menu,
    MenuItem,
    Panel,
    Row,
    TextField,
    Widget,
)
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action, Task

DEFAULT_FOLDER = {"macos": "Notes", "windows": "Quick Notes", "linux": "Unfiled Notes"}
CONTAINER = {"macos": "Folder", "windows": "Section", "linux": "Notebook"}
ALL, DELETED = "__all__", "__deleted__"  # Gnote's All Notes, macOS's Recently Deleted
GNOTE_PLACEHOLDER = "Describe your new note here."
EXPORT_FORMATS = {  # OneNote's File > Export formats: label -> extension
    "PDF (*.pdf)": "pdf",
    "Word Document (*.docx)": "docx",
    "Single File Web Page (*.mht)": "mht",
}
# Seeded content: no title, folder or word that a template of the catalog uses.
DISTRACTOR_FOLDERS = ["Reading", "Finance", "Hobbies", "Kids"]
DISTRACTOR_NOTES = [
    ("Movies to watch", "Arrival\nPaddington 2\nThe Station Agent"),
    ("Bike maintenance", "Oil the chain and check the tyre pressure."),
    ("Podcast recommendations", "Ask around for a good history podcast."),
    ("Parking spot", "Level 3, row F, near the elevators."),
    ("Piano practice", "Scales for ten minutes, then the Chopin waltz."),
    ("Dinner party menu", "Soup, roast vegetables, lemon tart."),
    ("Book quotes", "A reader lives a thousand lives before he dies."),
    ("Birthday party", "Balloons, candles and a playlist."),
]


def split_text(text: str) -> tuple[str, str]:
    """(title, body): the first line and the text below it."""
    title, _, body = text.partition("\n")
    return title, body


def compose(note: dict[str, Any]) -> str:
    body = str(note.get("body", "") or "")
    return str(note.get("title", "") or "") + ("\n" + body if body else "")


class NotesApp(App):
    app_id = "notes"
    icon_color = (230, 180, 40)
    icon_glyph = "N"
    default_size = (940, 580)
    near_misses = ("skip_commit", "wrong_place")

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
        def build(dlg: Window, c: Rect) -> list[Widget]:
            v = dlg.data["values"]
            return [
                Label("name.label", Rect(20, c.y + 18, 130, 28), label),
                TextField(
                    "name.field",
                    Rect(150, c.y + 18, c.w - 170, 28),
                    v["name"],
                    lambda t: v.__setitem__("name", t),
                ),
            ]

        dlg = dialogs.form_dialog(
            win,
            title,
            (440, 170),
            build,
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
            c = dlg.content()
            d = dlg.data

            def done(copy: bool) -> None:
                dialogs.close_dialog(dlg)
                if d.get("target"):
                    self.move_note(win, note, d["target"], copy=copy)

            def cancel() -> None:
                dialogs.close_dialog(dlg)

            d["cancel"] = cancel
            rows = [Row(n, [n]) for n in self.folder_names()]
            return Panel(
                "move",
                c,
                [
                    Label(
                        "move.prompt",
                        Rect(20, c.y + 12, c.w - 40, 24),
                        f"Move or copy “{note.get('title') or 'Untitled page'}” to:",
                    ),
                    ListView(
                        "move.sections",
                        Rect(20, c.y + 42, c.w - 40, c.h - 104),
                        rows,
                        selected=d.get("target"),
                        on_select=lambda k: d.__setitem__("target", k),
                    ),
                    Button("move.cancel", Rect(c.w - 316, c.bottom - 44, 96, 30), "Cancel", cancel),
                    Button(
                        "move.copy",
                        Rect(c.w - 212, c.bottom - 44, 90, 30),
                        "Copy",
                        lambda: done(True),
                        enabled=bool(d.get("target")),
                    ),
                    Button(
                        "move.move",
                        Rect(c.w - 114, c.bottom - 44, 94, 30),
                        "Move",
                        lambda: done(False),
                        primary=True,
                        enabled=bool(d.get("target")),
                    ),
                ],
            )

        dialogs.open_dialog(win, "Move or Copy Pages", (440, 360), view, {"target": None})

    def replace_dialog(self, win: Window) -> None:
        note = win.data.get("selected")
        if not self.has(note):
            return

        def build(dlg: Window, c: Rect) -> list[Widget]:
            v = dlg.data["values"]

            def replace_one() -> None:
                dialogs.close_dialog(dlg)
                self.replace(note, v["find"], v["with"], every=False)

            return [
                Label("replace.find_label", Rect(20, c.y + 16, 100, 28), "Find:"),
                TextField(
                    "replace.find",
                    Rect(120, c.y + 16, c.w - 140, 28),
                    v["find"],
                    lambda t: v.__setitem__("find", t),
                ),
                Label("replace.with_label", Rect(20, c.y + 54, 100, 28), "Replace with:"),
                TextField(
                    "replace.with",
                    Rect(120, c.y + 54, c.w - 140, 28),
                    v["with"],
                    lambda t: v.__setitem__("with", t),
                ),
                Button(
                    "replace.one", Rect(c.w - 324, c.bottom - 44, 96, 30), "Replace", replace_one
                ),
            ]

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

        def build(dlg: Window, c: Rect) -> list[Widget]:
            v = dlg.data["values"]
            return [
                Label("export.what_label", Rect(20, c.y + 16, 120, 28), "Export current:"),
                Dropdown(
                    "export.what",
                    Rect(150, c.y + 16, c.w - 170, 28),
                    ["Page", "Section"],
                    v["what"],
                    lambda s: v.__setitem__("what", s),
                ),
                Label("export.format_label", Rect(20, c.y + 56, 120, 28), "Select format:"),
                Dropdown(
                    "export.format",
                    Rect(150, c.y + 56, c.w - 170, 28),
                    list(EXPORT_FORMATS),
                    v["format"],
                    lambda s: v.__setitem__("format", s),
                ),
            ]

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
            build,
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

    def folder_items(self, win: Window, note: dict[str, Any]) -> list[MenuItem]:
        return [
            MenuItem(
                name,
                action=lambda name=name: self.move_note(win, note, name),
                checked=note.get("folder") == name,
                id=f"to:{name}",
            )
            for name in self.folder_names()
        ]

    # ---------------------------------------------------------------- menus

    def menus(self, win: Window) -> list[Menu]:
        if win.is_dialog:
            return []
        note = win.data.get("selected")
        has_note = self.has(note)
        theme = self.theme_name
        if theme == "macos":
            return [
                Menu(
                    "File",
                    [
                        MenuItem(
                            "New Note", action=lambda: self.new_note(win), shortcut=("mod", "n")
                        ),
                        MenuItem(
                            "New Folder",
                            action=lambda: self.new_folder_dialog(win),
                            shortcut=("mod", "shift", "n"),
                        ),
                        MenuItem(
                            "Import to Notes…",
                            action=lambda: self.import_dialog(win),
                            separator_before=True,
                        ),
                        MenuItem(
                            "Export as PDF…",
                            action=lambda: self.export_dialog(win),
                            enabled=has_note,
                        ),
                    ],
                ),
                Menu(
                    "Edit",
                    [
                        MenuItem(
                            "Delete", action=lambda: self.delete_note(win, note), enabled=has_note
                        ),
                        MenuItem(
                            "Find and Replace…",
                            action=lambda: self.replace_dialog(win),
                            shortcut=("mod", "alt", "f"),
                            enabled=has_note,
                            separator_before=True,
                        ),
                    ],
                ),
            ]
        if theme == "windows":
            return [
                Menu(
                    "File",
                    [
                        MenuItem(
                            "New Page", action=lambda: self.new_note(win), shortcut=("mod", "n")
                        ),
                        MenuItem(
                            "New Section",
                            action=lambda: self.new_folder_dialog(win),
                            shortcut=("mod", "t"),
                        ),
                        MenuItem(
                            "Export…",
                            action=lambda: self.export_dialog(win),
                            enabled=has_note,
                            separator_before=True,
                        ),
                    ],
                ),
                Menu(
                    "Home",
                    [
                        MenuItem(
                            "Move or Copy Page…",
                            action=lambda: self.move_dialog(win, note),
                            shortcut=("mod", "alt", "m"),
                            enabled=has_note,
                        ),
                        MenuItem(
                            "Delete Page",
                            action=lambda: self.delete_note(win, note),
                            enabled=has_note,
                        ),
                    ],
                ),
            ]
        return [
            Menu(
                "Gnote",
                [
                    MenuItem("New Note", action=lambda: self.new_note(win), shortcut=("mod", "n")),
                    MenuItem("New Notebook…", action=lambda: self.new_folder_dialog(win)),
                    MenuItem(
                        "Export to HTML…",
                        action=lambda: self.export_dialog(win),
                        enabled=has_note,
                        separator_before=True,
                    ),
                    MenuItem(
                        "Delete Note", action=lambda: self.delete_note(win, note), enabled=has_note
                    ),
                ],
            )
        ]

    def note_context(self, win: Window, key: str) -> list[MenuItem]:
        note = self.note_at(key)
        if note is None:
            return []
        theme = self.theme_name
        if theme == "macos":
            return [
                MenuItem(
                    "Pin Note" if not note.get("pinned") else "Unpin Note",
                    action=lambda: self.toggle_pin(note),
                ),
                MenuItem(
                    "Move To",
                    action=lambda: self.submenu(win, self.folder_items(win, note), "Move To"),
                ),
                MenuItem(
                    "Delete", action=lambda: self.delete_note(win, note), separator_before=True
                ),
            ]
        if theme == "windows":
            return [
                MenuItem("Move or Copy…", action=lambda: self.move_dialog(win, note)),
                MenuItem(
                    "Delete", action=lambda: self.delete_note(win, note), separator_before=True
                ),
            ]
        return [
            MenuItem(
                "Move to Notebook",
                action=lambda: self.submenu(win, self.folder_items(win, note), "Move to Notebook"),
            ),
            MenuItem("Delete", action=lambda: self.delete_note(win, note), separator_before=True),
        ]

    def folder_context(self, win: Window, key: str) -> list[MenuItem]:
        if key in (ALL, DELETED):
            return []
        theme = self.theme_name
        fixed = key == self.default_folder  # the default folder cannot go
        rename = {"macos": "Rename Folder", "windows": "Rename", "linux": "Rename Notebook…"}[theme]
        delete = {"macos": "Delete Folder", "windows": "Delete", "linux": "Delete Notebook"}[theme]
        new = {"macos": "New Folder", "windows": "New Section", "linux": "New Notebook…"}[theme]
        return [
            MenuItem(rename, action=lambda: self.rename_folder_dialog(win, key), enabled=not fixed),
            MenuItem(delete, action=lambda: self.delete_folder_dialog(win, key), enabled=not fixed),
            MenuItem(new, action=lambda: self.new_folder_dialog(win), separator_before=True),
        ]

    # ---------------------------------------------------------------- view

    def build(self, win: Window) -> Widget:
        c = win.content()
        theme = self.theme_name
        side_w, list_w = (180, 230) if theme != "windows" else (170, 220)
        top = 0 if theme == "windows" else 44
        side = Rect(c.x, c.y + top, side_w, c.h - top)
        middle = Rect(side.right + 1, c.y + top, list_w, c.h - top)
        editor = Rect(middle.right + 1, c.y + top, c.w - side_w - list_w - 2, c.h - top)
        line = win.theme.color("field_border")
        children: list[Widget] = []
        if top:
            children.append(
                Panel(
                    "notes.toolbar",
                    Rect(c.x, c.y, c.w, top),
                    self._toolbar(win, Rect(c.x, c.y, c.w, top)),
                    color=win.theme.color("sidebar"),
                )
            )
        children += [
            Panel(
                "notes.sidebar", side, self._sidebar(win, side), color=win.theme.color("sidebar")
            ),
            Panel("notes.rule1", Rect(side.right, side.y, 1, side.h), color=line),
            Panel("notes.middle", middle, self._note_column(win, middle)),
            Panel("notes.rule2", Rect(middle.right, middle.y, 1, middle.h), color=line),
            Panel("notes.page", editor, self._editor(win, editor)),
        ]
        return Panel("notes", c, children)

    def _toolbar(self, win: Window, r: Rect) -> list[Widget]:
        out: list[Widget] = []
        if self.theme_name == "macos":
            note = win.data.get("selected")
            out.append(
                Button(
                    "notes.delete",
                    Rect(r.x + 196, r.y + 8, 70, 28),
                    "Delete",
                    lambda: self.delete_note(win, note),
                    enabled=self.has(note),
                )
            )
            out.append(
                Button(
                    "notes.new",
                    Rect(r.x + 274, r.y + 8, 90, 28),
                    "New Note",
                    lambda: self.new_note(win),
                )
            )
        else:
            out.append(
                Button(
                    "notes.new", Rect(r.x + 10, r.y + 8, 60, 28), "New", lambda: self.new_note(win)
                )
            )
        out.append(self._search(win, Rect(r.right - 250, r.y + 8, 240, 28)))
        return out

    def _search(self, win: Window, r: Rect) -> Widget:
        def changed(text: str) -> None:
            win.data["query"] = text

        placeholder = {"macos": "Search", "windows": "Search (Ctrl+E)", "linux": "Search notes"}[
            self.theme_name
        ]
        return TextField(
            "notes.search", r, win.data.get("query", ""), changed, placeholder=placeholder
        )

    def _sidebar(self, win: Window, r: Rect) -> list[Widget]:
        theme = self.theme_name
        out: list[Widget] = []
        y = r.y + 8
        heading = {"macos": "iCloud", "windows": "My Notebook", "linux": "Notebooks"}[theme]
        out.append(
            Label(
                "notes.sidebar_heading",
                Rect(r.x + 10, y, r.w - 20, 24),
                heading,
                bold=theme == "windows",
                color=None if theme == "windows" else win.theme.color("muted"),
            )
        )
        y += 30
        rows = [Row(ALL, ["All Notes"])] if theme == "linux" else []
        rows += [Row(n, [n]) for n in self.folder_names()]
        if theme == "macos" and self.deleted:
            rows.append(Row(DELETED, ["Recently Deleted"], muted=True))

        def drop(payload: Any, key: str | None) -> bool:
            if not (isinstance(payload, tuple) and payload[:2] == ("row", "notes.list")) or key in (
                None,
                ALL,
                DELETED,
            ):
                return False
            self.move_note(win, self.note_at(payload[2]), key)
            return True

        bottom = r.bottom - (44 if theme != "linux" else 0)
        out.append(
            ListView(
                "notes.folders",
                Rect(r.x, y, r.w, bottom - y),
                rows,
                selected=win.data.get("folder") if not win.data.get("query", "").strip() else None,
                on_select=lambda k: self.open_folder(win, k),
                context=lambda k: self.folder_context(win, k),
                on_drop=drop,
                row_height=28,
            )
        )
        if theme != "linux":
            label = "New Folder" if theme == "macos" else "+ Add section"
            out.append(
                Button(
                    "notes.new_folder",
                    Rect(r.x + 8, r.bottom - 38, r.w - 16, 30),
                    label,
                    lambda: self.new_folder_dialog(win),
                )
            )
        return out

    def _note_column(self, win: Window, r: Rect) -> list[Widget]:
        theme = self.theme_name
        out: list[Widget] = []
        y = r.y
        if theme == "windows":
            out.append(self._search(win, Rect(r.x + 8, y + 8, r.w - 16, 28)))
            out.append(
                Button(
                    "notes.new",
                    Rect(r.x + 8, y + 44, r.w - 16, 30),
                    "+ Add page",
                    lambda: self.new_note(win),
                )
            )
            y += 82
        listed = self.listed(win)
        deleted = win.data.get("folder") == DELETED
        untitled = "Untitled page" if theme == "windows" else "New Note"
        rows = [
            Row(
                f"d{i}" if deleted else self.key_of(n),
                [n.get("title") or untitled],
                bold=bool(n.get("pinned")),
            )
            for i, n in enumerate(listed)
        ]
        sel = win.data.get("selected")
        query = win.data.get("query", "").strip()
        empty = (
            "No results"
            if query
            else {"macos": "No Notes", "windows": "No pages in this section", "linux": "No notes"}[
                theme
            ]
        )
        out.append(
            ListView(
                "notes.list",
                Rect(r.x, y, r.w, r.bottom - y),
                rows,
                selected=self.key_of(sel) if self.has(sel) else None,
                on_select=lambda k: self.select(win, self.note_at(k)) if not deleted else None,
                context=(lambda k: self.note_context(win, k)) if not deleted else None,
                draggable=not deleted,
                row_height=30,
                empty_text=empty,
            )
        )
        return out

    def _editor(self, win: Window, r: Rect) -> list[Widget]:
        theme = self.theme_name
        note = win.data.get("selected")
        if not self.has(note):
            text = {"macos": "No Note Selected", "windows": "", "linux": "Select a note"}[theme]
            return [
                Label(
                    "notes.empty",
                    Rect(r.x, r.y + r.h // 2 - 14, r.w, 28),
                    text,
                    color=win.theme.color("muted"),
                    align="center",
                )
            ]
        if theme == "windows":
            return self._page(win, r, note)
        out: list[Widget] = []
        y = r.y
        if theme == "linux":  # the note's own toolbar: its notebook and Delete
            nb = Rect(r.x + 8, y + 6, 170, 28)
            out.append(
                Button(
                    "notes.notebook",
                    nb,
                    f"Notebook: {note.get('folder')}",
                    lambda: self.popup_below(win, nb, self.folder_items(win, note), "notebook"),
                )
            )
            out.append(
                Button(
                    "notes.delete",
                    Rect(r.right - 78, y + 6, 70, 28),
                    "Delete",
                    lambda: self.delete_note(win, note),
                )
            )
            y += 40
        out.append(
            TextField(
                "notes.editor",
                Rect(r.x, y, r.w, r.bottom - y),
                self.editor_text(win, note),
                lambda t: self.edit_text(win, note, t),
                multiline=True,
                wrap=True,
                size=14,
            )
        )
        return out

    def _page(self, win: Window, r: Rect, note: dict[str, Any]) -> list[Widget]:
        def title(t: str) -> None:
            note["title"] = t

        def body(t: str) -> None:
            note["body"] = t

        return [
            TextField(
                "notes.title",
                Rect(r.x + 16, r.y + 16, r.w - 32, 36),
                str(note.get("title", "")),
                title,
                placeholder="Page title",
                size=18,
            ),
            Label(
                "notes.date",
                Rect(r.x + 20, r.y + 56, r.w - 40, 20),
                "Monday, January 4, 2027   9:41 AM",
                color=win.theme.color("muted"),
                size=11,
            ),
            TextField(
                "notes.body",
                Rect(r.x + 16, r.y + 84, r.w - 32, r.h - 100),
                str(note.get("body", "")),
                body,
                multiline=True,
                wrap=True,
            ),
        ]

    # ---------------------------------------------------------------- oracle

    def oracle(self, task: Task, d: Driver) -> Iterator[Action]:
        p = task.params
        tid = task.template_id
        m = d.mistake
        steps: dict[str, Callable[[], Iterator[Action]]] = {
            "new_note": lambda: self._write(d, p["title"], [p["sentence"]]),
            "list_note": lambda: self._write(d, p["heading"], list(p["items"])),
            "contact_note": lambda: self._write(
                d, p["person"]["name"], [p["person"]["phone"], p["person"]["email"]]
            ),
            "meeting_note": lambda: self._write(
                d,
                f"1:1 with {p['person']['first']}, {p['date']['text']}",
                [f"Agenda: {p['topic']}"],
            ),
            "note_in_folder": lambda: self._write(
                d, p["title"], [], folder=p["folder"] if m != "wrong_place" else None
            ),
            "new_folder": lambda: self._new_folder(d, p["name"]),
            "rename_note": lambda: self._rename_note(d, p["pair"]["old"], p["pair"]["new"]),
            "delete_note": lambda: self._delete_note(
                d, p["other"] if m == "wrong_place" else p["title"]
            ),
            "append_line": lambda: self._append(d, p["title"], p["line"]),
            "replace_text": lambda: self._replace(
                d, p["title"], str(p["pair"]["old"]), str(p["pair"]["new"])
            ),
            "move_note": lambda: self._move(
                d, lambda n: n.get("title") == p["title"], p["to_folder"]
            ),
            "find_and_move": lambda: self._find_and_move(d, p["word"], p["folder"]),
            "rename_folder": lambda: self._rename_folder(d, p["pair"]["old"], p["pair"]["new"]),
            "delete_folder": lambda: self._delete_folder(d, p["name"]),
            "empty_folder": lambda: self._empty_folder(d, p["folder"]),
            "export_note": lambda: self._export(d, p["title"], p["folder"], p["ext"]),
            "note_from_file": lambda: self._from_file(d, p["file"], p["title"]),
        }
        if tid not in steps:
            raise OracleError(f"notes has no oracle for template {tid!r}")
        yield from steps[tid]()
        yield d.finish()

    # -- pieces

    def _main(self, d: Driver) -> Iterator[Action]:
        yield from d.open_app(self.app_id)
        win = self.main_window()
        if win is None:
            raise OracleError("Notes has no window")
        yield from d.focus(win)
        return win

    def _find(self, pred: Callable[[dict[str, Any]], bool]) -> dict[str, Any]:
        found = [n for n in self.notes if pred(n)]
        if not found:
            raise OracleError("no such note")
        return found[0]

    def _titled(self, title: str) -> dict[str, Any]:
        return self._find(lambda n: n.get("title") == title)

    def _pick(self, d: Driver, label: str) -> Iterator[Action]:
        popup = d.desk.popup
        for item, r in popup.item_rects() if popup else []:
            if item.label == label:
                yield d.click_at(*r.center)
                return
        raise OracleError(f"no item {label!r} in the open menu")

    def _open_folder(self, d: Driver, win: Window, folder: str) -> Iterator[Action]:
        if win.data.get("folder") != folder or win.data.get("query", "").strip():
            yield from d.select_row(win, "notes.folders", folder)

    def _show(self, d: Driver, win: Window, note: dict[str, Any]) -> Iterator[Action]:
        """Select ``note`` in the list, opening its folder first."""
        if not any(n is note for n in self.listed(win)):
            yield from self._open_folder(d, win, note["folder"])
        yield from d.select_row(win, "notes.list", self.key_of(note))

    def _caret(self, d: Driver, win: Window, *, end: bool) -> Iterator[Action]:
        field = "notes.body" if self.theme_name == "windows" else "notes.editor"
        yield d.click(win, field)
        if self.theme_name == "macos":
            yield d.keys("mod", "down" if end else "up")
        else:
            yield d.keys("ctrl", "end" if end else "home")

    def _to_body(self, d: Driver, win: Window) -> Iterator[Action]:
        """Caret to the start of the body (Notes, Gnote: the line after the title)."""
        yield from self._caret(d, win, end=False)
        if self.theme_name != "windows":
            yield d.keys("end")
            yield d.keys("right")

    def _write(
        self, d: Driver, title: str, lines: list[str], folder: str | None = None
    ) -> Iterator[Action]:
        """A new note with ``title`` and ``lines`` (in ``folder``)."""
        win = yield from self._main(d)
        if folder is not None:
            yield from self._open_folder(d, win, folder)
        elif self.theme_name == "linux" and win.data.get("folder") == ALL:
            pass  # new notes from All Notes go to Unfiled Notes
        elif win.data.get("folder") not in self.folder_names():
            yield from self._open_folder(d, win, self.default_folder)
        if d.mistake == "skip_commit":  # the last piece is left out
            if lines:
                lines = lines[:-1]
            else:
                title = ""
        yield d.click(win, "notes.new")
        if d.mistake == "wrong_place" and lines:  # everything on the title line
            title, lines = " ".join([title, *lines]), []
        if self.theme_name == "windows":
            yield d.type(title)
            if lines:
                yield d.click(win, "notes.body")
                yield d.type("\n".join(lines))
            return
        if self.theme_name == "linux":
            yield d.type(title)
            yield d.keys("shift", "ctrl", "end")  # Gnote's placeholder text goes
            if lines:
                yield d.type("\n" + "\n".join(lines))
            else:
                yield d.keys("backspace")
            return
        yield d.type(title + ("\n" + "\n".join(lines) if lines else ""))

    def _new_folder(self, d: Driver, name: str) -> Iterator[Action]:
        if d.mistake == "wrong_place":  # a note called that, not a folder
            yield from self._write(d, name, ["Ideas go here."])
            return
        win = yield from self._main(d)
        if self.theme_name == "linux":
            yield from d.menu(win, "Gnote", "New Notebook…")
        else:
            yield d.click(win, "notes.new_folder")
        dlg = d.dialog(win)
        yield from d.set_field(dlg, "name.field", name)
        yield d.click(dlg, "form.cancel" if d.mistake == "skip_commit" else "form.ok")

    def _rename_note(self, d: Driver, old: str, new: str) -> Iterator[Action]:
        win = yield from self._main(d)
        yield from self._show(d, win, self._titled(old))
        if self.theme_name == "windows":
            yield d.click(win, "notes.title")
            yield d.keys("mod", "a")
            if d.mistake == "wrong_place":  # the new name typed as the page's first line
                yield from self._to_body(d, win)
                yield d.type(new + "\n")
            elif d.mistake != "skip_commit":
                yield d.type(new)
            return
        yield from self._caret(d, win, end=False)
        if d.mistake == "wrong_place":
            yield from self._to_body(d, win)
            yield d.type(new + "\n")
            return
        yield d.keys("shift", "end")
        if d.mistake != "skip_commit":
            yield d.type(new)

    def _delete_note(self, d: Driver, title: str) -> Iterator[Action]:
        win = yield from self._main(d)
        note = self._titled(title)
        yield from self._show(d, win, note)
        theme = self.theme_name
        if theme == "linux":
            yield d.click(win, "notes.delete")
            dlg = d.dialog(win)
            yield d.click(dlg, "confirm.cancel" if d.mistake == "skip_commit" else "confirm.delete")
        elif d.mistake != "skip_commit":
            if theme == "macos":
                yield d.click(win, "notes.delete")
            else:
                yield from d.context(win, "notes.list", self.key_of(note), "Delete")

    def _append(self, d: Driver, title: str, line: str) -> Iterator[Action]:
        win = yield from self._main(d)
        yield from self._show(d, win, self._titled(title))
        if d.mistake == "skip_commit":
            return
        if d.mistake == "wrong_place":  # above the text instead of below it
            yield from self._to_body(d, win)
            yield d.type(line + "\n")
            return
        yield from self._caret(d, win, end=True)
        yield d.type("\n" + line)

    def _replace(self, d: Driver, title: str, old: str, new: str) -> Iterator[Action]:
        win = yield from self._main(d)
        note = self._titled(title)
        yield from self._show(d, win, note)
        every = d.mistake is None
        if self.theme_name == "macos":
            yield from d.menu(win, "Edit", "Find and Replace…")
            dlg = d.dialog(win)
            yield from d.set_field(dlg, "replace.find", old)
            yield from d.set_field(dlg, "replace.with", new)
            yield d.click(dlg, "form.ok" if every else "replace.one")
            return
        # OneNote and Gnote have no Replace: the body is retyped with the change.
        body = str(note.get("body", "")).replace(old, new, -1 if every else 1)
        if self.theme_name == "windows":
            yield d.click(win, "notes.body")
            yield d.keys("mod", "a")
        else:
            yield from self._to_body(d, win)
            yield d.keys("shift", "ctrl", "end")
        yield d.type(body)

    def _move(
        self,
        d: Driver,
        pred: Callable[[dict[str, Any]], bool],
        folder: str,
        *,
        search: str | None = None,
    ) -> Iterator[Action]:
        win = yield from self._main(d)
        note = self._find(pred)
        if d.mistake == "wrong_place":  # filed in the wrong place: another folder
            folder = first_of(
                (f for f in self.folder_names() if f not in (folder, note["folder"])),
                "other folder",
            )
        if search is not None:
            yield from d.set_field(win, "notes.search", search)
            yield from d.select_row(win, "notes.list", self.key_of(note))
        else:
            yield from self._show(d, win, note)
        if d.mistake == "skip_commit":
            return
        key = self.key_of(note)
        theme = self.theme_name
        if theme == "macos":  # drag the note onto the folder in the sidebar
            yield from d.drag_row(win, "notes.list", key, "notes.folders", folder, width=150)
        elif theme == "windows":
            yield from d.context(win, "notes.list", key, "Move or Copy…")
            dlg = d.dialog(win)
            yield from d.select_row(dlg, "move.sections", folder)
            yield d.click(dlg, "move.move")
        else:
            yield d.click(win, "notes.notebook")
            yield from self._pick(d, folder)

    def _find_and_move(self, d: Driver, word: str, folder: str) -> Iterator[Action]:
        yield from self._move(
            d, lambda n: word.casefold() in compose(n).casefold(), folder, search=word
        )

    def _rename_folder(self, d: Driver, old: str, new: str) -> Iterator[Action]:
        win = yield from self._main(d)
        if d.mistake == "wrong_place":  # a new folder with the name; the notes stay behind
            yield from self._new_folder(d, new)
            return
        label = {"macos": "Rename Folder", "windows": "Rename", "linux": "Rename Notebook…"}[
            self.theme_name
        ]
        yield from d.context(win, "notes.folders", old, label)
        dlg = d.dialog(win)
        yield from d.set_field(dlg, "name.field", new)
        yield d.click(dlg, "form.cancel" if d.mistake == "skip_commit" else "form.ok")

    def _delete_folder(self, d: Driver, name: str) -> Iterator[Action]:
        win = yield from self._main(d)
        if d.mistake == "wrong_place":  # the folder next to it
            name = first_of((f for f in self.folder_names()[1:] if f != name), "other folder")
        label = {"macos": "Delete Folder", "windows": "Delete", "linux": "Delete Notebook"}[
            self.theme_name
        ]
        yield from d.context(win, "notes.folders", name, label)
        dlg = d.dialog(win)
        yield d.click(dlg, "confirm.cancel" if d.mistake == "skip_commit" else "confirm.delete")

    def _empty_folder(self, d: Driver, folder: str) -> Iterator[Action]:
        if d.mistake == "wrong_place":  # the folder itself deleted with its notes
            yield from self._delete_folder_with_notes(d, folder)
            return
        titles = [n["title"] for n in self.notes if n.get("folder") == folder]
        if d.mistake == "skip_commit":
            titles = titles[:-1]
        for title in titles:
            yield from self._delete_note(d, title)

    def _delete_folder_with_notes(self, d: Driver, folder: str) -> Iterator[Action]:
        win = yield from self._main(d)
        label = {"macos": "Delete Folder", "windows": "Delete", "linux": "Delete Notebook"}[
            self.theme_name
        ]
        yield from d.context(win, "notes.folders", folder, label)
        yield d.click(d.dialog(win), "confirm.delete")

    def _export(self, d: Driver, title: str, folder: str, ext: str) -> Iterator[Action]:
        win = yield from self._main(d)
        yield from self._show(d, win, self._titled(title))
        if d.mistake == "wrong_place":
            folder = "Desktop" if folder != "Desktop" else "Documents"
        theme = self.theme_name
        if theme == "macos":
            yield from d.menu(win, "File", "Export as PDF…")
        elif theme == "windows":
            yield from d.menu(win, "File", "Export…")
            dlg = d.dialog(win)
            fmt = next(label for label, e in EXPORT_FORMATS.items() if e == ext)
            if dlg.data["values"]["format"] != fmt:
                yield from d.choose(dlg, "export.format", fmt)
            yield d.click(dlg, "form.ok")
        else:
            yield from d.menu(win, "Gnote", "Export to HTML…")
        dlg = d.dialog(win)
        yield from d.set_field(dlg, "save.name", f"{title}.{ext}")
        if dlg.data.get("folder") != folder:
            yield from d.choose(dlg, "save.folder", folder)
        yield d.click(dlg, "save.cancel" if d.mistake == "skip_commit" else "save.ok")

    def _from_file(self, d: Driver, file: str, title: str) -> Iterator[Action]:
        if self.theme_name == "macos":
            yield from self._import(d, file, title)
            return
        # OneNote and Gnote import no text files: copy the text in the text editor.
        yield from self._copy_from_editor(d, f"~/Documents/{file}")
        win = yield from self._main(d)
        if win.data.get("folder") not in self.folder_names():
            yield from self._open_folder(d, win, self.default_folder)
        yield d.click(win, "notes.new")
        if d.mistake == "wrong_place":  # the text pasted over the title
            yield d.keys("mod", "v")
            return
        yield d.type(title)
        if self.theme_name == "windows":
            yield d.click(win, "notes.body")
        else:
            yield d.keys("shift", "ctrl", "end")
            yield d.type("\n")
        if d.mistake != "skip_commit":
            yield d.keys("mod", "v")

    def _import(self, d: Driver, file: str, title: str) -> Iterator[Action]:
        win = yield from self._main(d)
        yield from d.menu(win, "File", "Import to Notes…")
        dlg = d.dialog(win)
        if dlg.data["folder"] != "Documents":
            yield from d.choose(dlg, "open.folder", "Documents")
        yield from d.select_row(dlg, "open.files", file, kind="double_click")
        if d.mistake == "skip_commit":
            return
        yield from self._caret(d, win, end=False)
        if d.mistake == "wrong_place":  # the title below the text instead of above it
            yield from self._caret(d, win, end=True)
            yield d.type("\n" + title)
            return
        yield d.type(title + "\n")

    def _copy_from_editor(self, d: Driver, path: str) -> Iterator[Action]:
        """Open ``path`` in the text editor, select everything and copy it."""
        editor = d.desk.apps.get("text_editor")
        if editor is None:
            raise OracleError("no text editor to copy from")
        yield from d.open_app("text_editor")
        win = d.front("text_editor")
        yield d.keys("mod", "o")
        dlg = d.dialog(win)
        folder = paths.parent(path)[2:]
        if dlg.data["folder"] != folder:
            yield from d.choose(dlg, "open.folder", folder)
        yield from d.select_row(dlg, "open.files", paths.name(path), kind="double_click")
        doc_win = first_of(
            (w for w in editor.main_windows() if (w.data.get("doc") or {}).get("path") == path),
            f"editor window of {path}",
        )
        yield from d.focus(doc_win)
        yield d.click(doc_win, "editor.text")
        yield d.keys("mod", "a")
        yield d.keys("mod", "c")
