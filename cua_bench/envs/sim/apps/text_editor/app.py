"""TextEdit / Notepad / GNOME Text Editor (row 8): documents and preferences.

State (``tasks/templates/text_editor.yaml``): ``documents`` (open documents: name, text,
modified, path) and ``preferences`` (word_wrap, font_size, font_family, and each look's
own display option: ruler for TextEdit, status_bar for Notepad, line_numbers for GNOME
Text Editor; the other two stay off). Each open
document is a window; files live in the desktop's file system.
"""

from __future__ import annotations

import random
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.apps.text_editor import views
from cua_bench.envs.sim.apps.text_editor.data import DISTRACTOR_FILES
from cua_bench.envs.sim.widgets import Menu, Widget
from cua_bench.envs.sim.window import Window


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
                "ruler": False,
                "status_bar": False,
                "line_numbers": False,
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
        def ok(values: dict[str, Any]) -> None:
            self.prefs.update(font_family=values["family"], font_size=int(values["size"]))
            self.touch()

        dialogs.form_dialog(
            win,
            "Font",
            (380, 190),
            views.font_form,
            ok,
            {"family": self.prefs.get("font_family"), "size": self.prefs.get("font_size", 13)},
        )

    def replace_dialog(self, win: Window) -> None:
        doc = win.data["doc"]

        def ok(values: dict[str, Any]) -> None:
            if values["find"]:
                new = doc["text"].replace(values["find"], values["with"])
                if new != doc["text"]:
                    doc.update(text=new, modified=True)
                    self.touch()

        dlg = dialogs.form_dialog(
            win,
            "Replace",
            (460, 190),
            views.replace_form,
            ok,
            {"find": "", "with": ""},
            ok_label="Replace All",
        )
        dlg.focus_id = "replace.find"

    def open_dialog(self, win: Window) -> None:
        dialogs.open_file_dialog(
            win, folder="Documents", on_open=self.open_path, extensions=(".txt", ".md", ".csv")
        )

    def toggle(self, key: str) -> None:
        self.prefs[key] = not self.prefs.get(key, False)
        self.touch()

    # ---------------------------------------------------------------- view

    def menus(self, win: Window) -> list[Menu]:
        return [] if win.is_dialog else views.menus(self, win, self.prefs)

    def build(self, win: Window) -> Widget:
        return views.document(win, win.data["doc"], self.prefs)
