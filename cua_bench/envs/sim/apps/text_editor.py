"""TextEdit / Notepad / GNOME Text Editor (row 8).

State (``tasks/templates/text_editor.yaml``): ``documents`` (open documents: name, text,
modified, path) and ``preferences`` (word_wrap, font_size, font_family, status_bar:
TextEdit's ruler, Notepad's status bar, GNOME Text Editor's line numbers). Each open
document is a window; files live in the desktop's file system.
"""

from __future__ import annotations

import random
from collections.abc import Iterator
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.oracle import Driver, OracleError, first_of
from cua_bench.envs.sim.widgets import Dropdown, Label, Menu, MenuItem, Panel, TextField, Widget
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action, Task

FONTS = [
    "Helvetica",
    "Arial",
    "Courier New",
    "Menlo",
    "Monaco",
    "Consolas",
    "Georgia",
    "Verdana",
    "Times New Roman",
]
SIZES = [str(s) for s in (9, 10, 11, 12, 13, 14, 16, 18, 20, 24, 28, 36, 48)]
TOGGLES = {  # (preference, look) -> (menu, item)
    ("word_wrap", "macos"): ("Format", "Wrap to Window"),
    ("word_wrap", "windows"): ("Format", "Word Wrap"),
    ("word_wrap", "linux"): ("View", "Text Wrapping"),
    ("status_bar", "macos"): ("Format", "Show Ruler"),
    ("status_bar", "windows"): ("Format", "Status Bar"),
    ("status_bar", "linux"): ("View", "Show Line Numbers"),
}
FONT_ITEMS = {
    "macos": ("Format", "Show Fonts"),
    "windows": ("Format", "Font…"),
    "linux": ("View", "Font…"),
}
DISTRACTOR_FILES = {
    "~/Documents/old-notes.txt": "Old notes from last year.\n",
    "~/Documents/wishlist.txt": "Headphones\nA new backpack\n",
    "~/Desktop/scratch.txt": "phone: 555-0100\n",
    "~/Downloads/readme.txt": "Thanks for downloading.\n",
}


class TextEditorApp(App):
    app_id = "text_editor"
    icon_color = (90, 120, 200)
    icon_glyph = "T"
    default_size = (720, 500)

    def initial_state(self) -> dict[str, Any]:
        default_font = {"macos": "Helvetica", "windows": "Consolas", "linux": "Monaco"}.get(
            self.desktop.theme.name, "Helvetica"
        )
        return {
            "documents": [],
            "preferences": {
                "word_wrap": False,
                "font_size": 13,
                "font_family": default_font,
                "status_bar": False,
            },
        }

    def seed(self, rng: random.Random) -> None:
        for path, text in rng.sample(sorted(DISTRACTOR_FILES.items()), k=rng.randint(1, 3)):
            if not self.desktop.fs.exists(path):
                self.desktop.fs.write(path, text)

    # ---------------------------------------------------------------- documents

    @property
    def docs(self) -> list[dict[str, Any]]:
        return self.state.setdefault("documents", [])

    @property
    def prefs(self) -> dict[str, Any]:
        return self.state.setdefault("preferences", {})

    def window_of(self, doc: dict[str, Any]) -> Window | None:
        return next((w for w in self.main_windows() if w.data.get("doc") is doc), None)

    def sync(self) -> None:
        for doc in self.docs:
            if self.window_of(doc) is None:
                self.open_window(self.title_of(doc), data={"doc": doc})
        for win in self.main_windows():
            if not any(win.data.get("doc") is d for d in self.docs):
                self.desktop.close_window(win)
            else:
                title = self.title_of(win.data["doc"])
                if win.title != title:
                    win.title = title
                    win.invalidate()

    def title_of(self, doc: dict[str, Any]) -> str:
        name = doc["name"]
        if self.theme_name == "macos":
            return name + (" — Edited" if doc.get("modified") else "")
        if self.theme_name == "windows":
            return ("*" if doc.get("modified") else "") + name + " - Notepad"
        return ("• " if doc.get("modified") else "") + name

    def new_document(self) -> dict[str, Any]:
        taken = {d["name"] for d in self.docs}
        name, i = "Untitled", 2
        while name in taken:
            name, i = f"Untitled {i}", i + 1
        doc = {"name": name, "text": "", "modified": False, "path": None}
        self.docs.append(doc)
        self.sync()
        return doc

    def open_main(self, rng: random.Random | None = None) -> Window:
        doc = self.new_document()
        win = self.window_of(doc)
        assert win is not None
        return win

    def open_path(self, path: str) -> None:
        for doc in self.docs:
            if doc.get("path") == path:
                win = self.window_of(doc)
                if win:
                    self.desktop.raise_window(win)
                return
        text = self.desktop.fs.read(path)
        if text is None:
            return
        self.docs.append({"name": paths.name(path), "text": text, "modified": False, "path": path})
        self.sync()

    def write(self, doc: dict[str, Any], path: str) -> None:
        self.desktop.fs.write(path, doc["text"])
        doc.update(path=path, name=paths.name(path), modified=False)
        self.touch()

    def save(self, win: Window, then: Any = None) -> None:
        doc = win.data["doc"]
        if doc.get("path"):
            self.write(doc, doc["path"])
            if then:
                then()
        else:
            self.save_as(win, then)

    def save_as(self, win: Window, then: Any = None) -> None:
        doc = win.data["doc"]
        folder = paths.parent(doc["path"])[2:] if doc.get("path") else "Documents"
        name = doc["name"] if doc.get("path") else doc["name"] + ".txt"

        def done(path: str) -> None:
            self.write(doc, path)
            if then:
                then()

        dialogs.save_dialog(win, name=name, folder=folder or "Documents", on_save=done)

    def close_doc(self, win: Window) -> None:
        doc = win.data.get("doc")
        if doc in self.docs:
            self.docs.remove(doc)
        self.sync()

    def request_close(self, win: Window) -> None:
        if win.is_dialog:
            return self.dialog_cancel(win)
        doc = win.data["doc"]
        if not doc.get("modified"):
            return self.close_doc(win)
        labels = self.desktop.theme.labels
        dialogs.confirm_dialog(
            win,
            f"Do you want to save the changes made to “{doc['name']}”?",
            [
                ("dont_save", labels["dont_save"], lambda: self.close_doc(win), False),
                ("cancel", labels["cancel"], None, False),
                (
                    "save",
                    labels["save"],
                    lambda: self.save(win, then=lambda: self.close_doc(win)),
                    True,
                ),
            ],
        )

    # ---------------------------------------------------------------- dialogs

    def font_dialog(self, win: Window) -> None:
        def build(dlg: Window, c: Rect) -> list[Widget]:
            v = dlg.data["values"]
            return [
                Label("font.family_label", Rect(20, c.y + 16, 80, 28), "Font:"),
                Dropdown(
                    "font.family",
                    Rect(110, c.y + 16, 220, 28),
                    FONTS,
                    v["family"],
                    lambda f: v.__setitem__("family", f),
                ),
                Label("font.size_label", Rect(20, c.y + 56, 80, 28), "Size:"),
                Dropdown(
                    "font.size",
                    Rect(110, c.y + 56, 120, 28),
                    SIZES,
                    str(v["size"]),
                    lambda s: v.__setitem__("size", int(s)),
                ),
            ]

        def ok(values: dict[str, Any]) -> None:
            self.prefs.update(font_family=values["family"], font_size=int(values["size"]))
            self.touch()

        dialogs.form_dialog(
            win,
            "Font",
            (380, 190),
            build,
            ok,
            {"family": self.prefs.get("font_family"), "size": self.prefs.get("font_size", 13)},
        )

    def replace_dialog(self, win: Window) -> None:
        doc = win.data["doc"]

        def build(dlg: Window, c: Rect) -> list[Widget]:
            v = dlg.data["values"]
            return [
                Label("replace.find_label", Rect(20, c.y + 16, 90, 28), "Find:"),
                TextField(
                    "replace.find",
                    Rect(110, c.y + 16, c.w - 130, 28),
                    v["find"],
                    lambda t: v.__setitem__("find", t),
                ),
                Label("replace.with_label", Rect(20, c.y + 56, 90, 28), "Replace with:"),
                TextField(
                    "replace.with",
                    Rect(110, c.y + 56, c.w - 130, 28),
                    v["with"],
                    lambda t: v.__setitem__("with", t),
                ),
            ]

        def ok(values: dict[str, Any]) -> None:
            if values["find"]:
                new = doc["text"].replace(values["find"], values["with"])
                if new != doc["text"]:
                    doc.update(text=new, modified=True)
                    self.touch()

        dlg = dialogs.form_dialog(
            win, "Replace", (460, 190), build, ok, {"find": "", "with": ""}, ok_label="Replace All"
        )
        dlg.focus_id = "replace.find"

    def open_dialog(self, win: Window) -> None:
        dialogs.open_file_dialog(
            win, folder="Documents", on_open=self.open_path, extensions=(".txt", ".md", ".csv")
        )

    # ---------------------------------------------------------------- view

    def _toggle(self, key: str) -> None:
        self.prefs[key] = not self.prefs.get(key, False)
        self.touch()

    def menus(self, win: Window) -> list[Menu]:
        if win.is_dialog:
            return []
        theme = self.theme_name
        file_items = [
            MenuItem("New", action=self.new_document, shortcut=("mod", "n")),
            MenuItem("Open…", action=lambda: self.open_dialog(win), shortcut=("mod", "o")),
            MenuItem(
                "Save", action=lambda: self.save(win), shortcut=("mod", "s"), separator_before=True
            ),
            MenuItem("Save As…", action=lambda: self.save_as(win), shortcut=("mod", "shift", "s")),
            MenuItem(
                "Close",
                action=lambda: self.request_close(win),
                shortcut=("mod", "w"),
                separator_before=True,
            ),
        ]
        edit_items = [
            MenuItem(
                "Find and Replace…",
                action=lambda: self.replace_dialog(win),
                shortcut=("mod", "h") if theme != "macos" else ("mod", "alt", "f"),
            ),
        ]
        prefs = self.prefs
        menu_title, wrap = TOGGLES[("word_wrap", theme)]
        bar = TOGGLES[("status_bar", theme)][1]
        font_item = MenuItem(
            FONT_ITEMS[theme][1],
            action=lambda: self.font_dialog(win),
            shortcut=("mod", "t") if theme == "macos" else None,
        )
        view = Menu(
            menu_title,
            [
                MenuItem(
                    wrap, action=lambda: self._toggle("word_wrap"), checked=prefs.get("word_wrap")
                ),
                MenuItem(
                    bar, action=lambda: self._toggle("status_bar"), checked=prefs.get("status_bar")
                ),
                font_item,
            ],
        )
        return [Menu("File", file_items), Menu("Edit", edit_items), view]

    def build(self, win: Window) -> Widget:
        doc = win.data["doc"]
        c = win.content()
        prefs = self.prefs
        bar = 24 if prefs.get("status_bar") else 0

        def changed(text: str) -> None:
            doc["text"] = text
            doc["modified"] = True

        editor = TextField(
            "editor.text",
            Rect(c.x, c.y, c.w, c.h - bar),
            doc["text"],
            changed,
            multiline=True,
            wrap=bool(prefs.get("word_wrap")),
            size=int(prefs.get("font_size", 13)),
            font_family=prefs.get("font_family"),
        )
        children: list[Widget] = [editor]
        if bar:
            caret = win.ui.get("editor.text", {}).get("caret", 0)
            line = doc["text"][:caret].count("\n") + 1
            col = caret - (doc["text"][:caret].rfind("\n") + 1) + 1
            label = {"macos": "Ruler", "windows": f"Ln {line}, Col {col}", "linux": f"Line {line}"}[
                self.theme_name
            ]
            children.append(
                Panel(
                    "editor.status",
                    Rect(c.x, c.bottom - bar, c.w, bar),
                    [
                        Label(
                            "editor.status_text",
                            Rect(c.x + 10, c.bottom - bar, c.w - 20, bar),
                            label,
                            color=win.theme.color("muted"),
                            size=12,
                        ),
                    ],
                    color=win.theme.color("sidebar"),
                )
            )
        if win.focus_id is None:
            win.focus_id = "editor.text"
        return Panel("editor", c, children)

    # ---------------------------------------------------------------- oracle

    def oracle(self, task: Task, d: Driver) -> Iterator[Action]:
        p = task.params
        tid = task.template_id
        steps = {
            "new_file_with_sentence": lambda: self._new_and_save(
                d, p["sentence"], p["folder"], p["file"]
            ),
            "list_one_per_line": lambda: self._new_and_save(
                d, "\n".join(p["items"]), "Desktop", p["file"]
            ),
            "note_to_person": lambda: self._new_and_save(
                d,
                f"Hi {p['person']['first']}! {p['note']}.",
                "Desktop",
                f"note-for-{p['person']['first']}.txt",
            ),
            "date_heading": lambda: self._new_and_save(
                d, f"{p['heading']}: {p['date']['text']}", "Documents", f"{p['heading_file']}.txt"
            ),
            "two_line_address": lambda: self._new_and_save(
                d,
                f"{p['person']['name']}\n{p['person']['email']}",
                "Documents",
                f"{p['person']['first']}-contact.txt",
            ),
            "append_line": lambda: self._edit_file(
                d, f"~/{p['folder']}/{p['file']}", lambda win: self._append(d, win, p["note"])
            ),
            "prepend_heading": lambda: self._edit_file(
                d, f"~/Documents/{p['file']}", lambda win: self._prepend(d, win, p["heading"])
            ),
            "replace_word": lambda: self._edit_file(
                d,
                f"~/Desktop/{p['file']}",
                lambda win: self._replace(d, win, str(p["pair"]["old"]), str(p["pair"]["new"])),
            ),
            "delete_line": lambda: self._edit_file(
                d, f"~/Documents/{p['file']}", lambda win: self._delete_line(d, win, p["item"])
            ),
            "save_copy_as": lambda: self._save_copy(
                d, f"~/Documents/{p['src']}", "Documents", p["dst"]
            ),
            "copy_file_contents": lambda: self._copy_contents(
                d, f"~/Documents/{p['src']}", p["dst"]
            ),
            "save_unsaved_document": lambda: self._save_existing(d, p["folder"], p["file"]),
            "close_without_saving": lambda: self._close_discard(d, p["file"]),
            "word_wrap_on": lambda: self._menu_toggle(d, "word_wrap"),
            "status_bar": lambda: self._menu_toggle(d, "status_bar"),
            "font_size": lambda: self._font(d, size=p["size"]),
            "font_family": lambda: self._font(d, family=p["font"]),
        }
        if tid not in steps:
            raise OracleError(f"text_editor has no oracle for template {tid!r}")
        yield from steps[tid]()
        yield d.finish()

    # -- pieces

    def _clear_dialog(self, d: Driver, win: Window) -> Iterator[Action]:
        """Cancel a dialog left open in front of ``win`` (by an earlier plan, or by an
        action in between such as an epsilon policy's random click on a menu item)."""
        for _ in range(3):
            if d.desk.dialog_of(d.live(win)) is None:
                return
            yield from d.focus(win)  # brings the dialog to the front
            yield d.keys("escape")
        raise OracleError(f"a dialog of {win.id} does not close")

    def _ready(self, d: Driver) -> Iterator[Action]:
        """The app in front with no dialog open; returns the window in front."""
        yield from d.open_app(self.app_id)
        top = d.desk.focused_window
        if top is not None and top.app is self and top.modal_for is not None:
            yield from self._clear_dialog(d, top.modal_for)
        return d.front(self.app_id)

    def _front_doc(self, d: Driver, pred: Any = None) -> Iterator[Action]:
        """Focus a document window (the first matching ``pred``), launching the app."""
        yield from self._ready(d)
        wins = [w for w in self.main_windows() if pred is None or pred(w.data["doc"])]
        if not wins:
            raise OracleError("no matching document window")
        yield from d.focus(wins[-1])
        yield from self._clear_dialog(d, wins[-1])

    def _blank_doc(self, d: Driver) -> Iterator[Action]:
        win = yield from self._ready(d)
        doc = win.data.get("doc")
        if doc is None or doc["text"] or doc.get("path"):
            yield d.keys("mod", "n")
        win = d.front(self.app_id)
        yield d.click(win, "editor.text")

    def _save_dialog(self, d: Driver, win: Window, folder: str, name: str) -> Iterator[Action]:
        dlg = d.dialog(win)
        yield from d.set_field(dlg, "save.name", name)
        if dlg.data.get("folder") != folder:
            yield from d.choose(dlg, "save.folder", folder)
        if d.mistake != "skip_commit":
            yield d.click(dlg, "save.ok")
        else:
            yield d.click(dlg, "save.cancel")

    def _new_and_save(self, d: Driver, text: str, folder: str, name: str) -> Iterator[Action]:
        yield from self._blank_doc(d)
        yield d.type(text)
        win = d.front(self.app_id)
        yield d.keys("mod", "shift", "s")
        yield from self._save_dialog(d, win, folder, name)

    def _open(self, d: Driver, path: str) -> Iterator[Action]:
        existing = [w for w in self.main_windows() if w.data["doc"].get("path") == path]
        if existing:
            yield from d.focus(existing[-1])
            yield from self._clear_dialog(d, existing[-1])
            return existing[-1]
        win = yield from self._ready(d)
        yield d.keys("mod", "o")
        dlg = d.dialog(win)
        folder = paths.parent(path)[2:]
        if dlg.data["folder"] != folder:
            yield from d.choose(dlg, "open.folder", folder)
        yield from d.select_row(dlg, "open.files", paths.name(path), kind="double_click")
        return first_of(
            (w for w in self.main_windows() if w.data["doc"].get("path") == path),
            f"window of {path}",
        )

    def _edit_file(self, d: Driver, path: str, edit: Any) -> Iterator[Action]:
        win = yield from self._open(d, path)
        yield from d.focus(win)
        yield from edit(win)
        if d.mistake != "skip_commit":
            yield d.keys("mod", "s")

    def _caret_to(self, d: Driver, win: Window, end: bool) -> Iterator[Action]:
        yield d.click(win, "editor.text")
        if self.theme_name == "macos":
            yield d.keys("mod", "down" if end else "up")
        else:
            yield d.keys("ctrl", "end" if end else "home")

    def _append(self, d: Driver, win: Window, line: str) -> Iterator[Action]:
        yield from self._caret_to(d, win, end=True)
        text = win.data["doc"]["text"]
        yield d.type(("" if text.endswith("\n") or not text else "\n") + line)

    def _prepend(self, d: Driver, win: Window, line: str) -> Iterator[Action]:
        yield from self._caret_to(d, win, end=False)
        yield d.type(line + "\n")

    def _replace(self, d: Driver, win: Window, old: str, new: str) -> Iterator[Action]:
        yield from d.menu(win, "Edit", "Find and Replace…")
        dlg = d.dialog(win)
        yield from d.set_field(dlg, "replace.find", old)
        yield from d.set_field(dlg, "replace.with", new)
        yield d.click(dlg, "form.ok")

    def _delete_line(self, d: Driver, win: Window, item: str) -> Iterator[Action]:
        yield from self._caret_to(d, win, end=False)
        lines = win.data["doc"]["text"].split("\n")
        row = lines.index(item)
        for _ in range(row):
            yield d.keys("down")
        yield d.keys("shift", "down")
        yield d.keys("backspace")

    def _save_copy(self, d: Driver, src: str, folder: str, name: str) -> Iterator[Action]:
        win = yield from self._open(d, src)
        yield from d.focus(win)
        yield d.keys("mod", "shift", "s")
        yield from self._save_dialog(d, win, folder, name)

    def _copy_contents(self, d: Driver, src: str, dst: str) -> Iterator[Action]:
        win = yield from self._open(d, src)
        yield from d.focus(win)
        yield d.click(win, "editor.text")
        yield d.keys("mod", "a")
        yield d.keys("mod", "c")
        yield d.keys("mod", "n")
        new = d.front(self.app_id)
        yield d.click(new, "editor.text")
        yield d.keys("mod", "v")
        yield d.keys("mod", "shift", "s")
        yield from self._save_dialog(d, new, "Documents", dst)

    def _save_existing(self, d: Driver, folder: str, name: str) -> Iterator[Action]:
        yield from self._front_doc(d, lambda doc: doc.get("modified") and not doc.get("path"))
        win = d.front(self.app_id)
        yield d.keys("mod", "s")
        yield from self._save_dialog(d, win, folder, name)

    def _close_discard(self, d: Driver, name: str) -> Iterator[Action]:
        yield from self._front_doc(d, lambda doc: doc["name"] == name)
        win = d.front(self.app_id)
        yield d.chrome(win, "close")
        dlg = d.dialog(win)
        yield d.click(dlg, "confirm.save" if d.mistake == "skip_commit" else "confirm.dont_save")

    def _menu_toggle(self, d: Driver, key: str) -> Iterator[Action]:
        win = yield from self._ready(d)
        if d.mistake == "skip_commit":  # the near miss here: the neighbouring option
            key = "status_bar" if key == "word_wrap" else "word_wrap"
        yield from d.menu(win, *TOGGLES[(key, self.theme_name)])

    def _font(
        self, d: Driver, *, size: int | None = None, family: str | None = None
    ) -> Iterator[Action]:
        win = yield from self._ready(d)
        yield from d.menu(win, *FONT_ITEMS[self.theme_name])
        dlg = d.dialog(win)
        if size is not None:
            yield from d.choose(dlg, "font.size", str(size))
        if family is not None:
            yield from d.choose(dlg, "font.family", family)
        yield d.click(dlg, "form.cancel" if d.mistake == "skip_commit" else "form.ok")
