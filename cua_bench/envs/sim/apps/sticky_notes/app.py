"""Stickies / Sticky Notes / Xpad (row 33).

State (``tasks/templates/sticky_notes.yaml``): ``notes``, a list of ``{text, color}``
(colours: yellow, blue, green, pink, purple, gray; new notes are yellow). Every note is
its own small window in its colour while the app runs. A note may also carry
``open: False``: Sticky Notes and Xpad hide a note whose window is closed (it stays in
the list and comes back from the notes list / the launcher); Stickies deletes it.

Per look: Stickies keeps its menus in the menu bar (File > New Note, Close, Import
Text…, Export Text…; Color); Sticky Notes has a notes list window and, on every note,
a "+" button and a "…" menu (colours, Notes list, Delete note); an Xpad pad has a
right-click menu (New, Copy, Paste, Properties…, Close, Delete) and a Properties dialog
for its background colour.

``views`` draws the notes, menus, notes list and Properties form from this state;
``oracle`` solves the templates through them.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.apps.sticky_notes import views
from cua_bench.envs.sim.apps.sticky_notes.data import NOTE_SIZE, SEED_NOTES
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.oracle import OracleError
from cua_bench.envs.sim.widgets import Menu, Widget
from cua_bench.envs.sim.window import Window


class StickyNotesApp(App):
    app_id = "sticky_notes"
    icon_color = (240, 200, 60)
    icon_glyph = "✎"
    default_size = (300, 230)

    def initial_state(self) -> dict[str, Any]:
        self.running = False  # note windows exist only while the app runs
        self.offset = (0, 0)
        return {"notes": []}

    def seed(self, rng: random.Random) -> None:
        colors = ["yellow", "yellow", "yellow", "green", "blue", "pink"]
        for text in rng.sample(SEED_NOTES, k=rng.randint(1, 3)):
            self.notes.append({"text": text, "color": rng.choice(colors)})
        self.offset = (rng.randrange(0, 60), rng.randrange(0, 40))

    # ------------------------------------------------------------ notes

    @property
    def notes(self) -> list[dict[str, Any]]:
        return self.state.setdefault("notes", [])

    def note_windows(self) -> list[Window]:
        return [w for w in self.main_windows() if "note" in w.data]

    def list_window(self) -> Window | None:
        return next((w for w in self.main_windows() if w.data.get("list")), None)

    def window_of(self, note: dict[str, Any]) -> Window | None:
        return next((w for w in self.note_windows() if w.data["note"] is note), None)

    def note_rect(self, index: int) -> Rect:
        """Notes tile the screen from the top left, in list order (offset by the seed)."""
        area = self.desktop.work_area
        w, h = NOTE_SIZE[self.theme_name]
        width = area.w - (360 if self.theme_name == "windows" else 0)  # room for the list
        cols = max(1, (width - 40) // (w + 14))
        row, col = divmod(index, cols)
        x = area.x + 20 + self.offset[0] + col * (w + 14)
        y = area.y + 14 + self.offset[1] + (row % 3) * (h + 14) + 10 * (row // 3)
        return Rect(min(x, area.right - w), min(y, area.bottom - h), w, h)

    def sync(self) -> None:
        if not self.running:
            return
        for i, note in enumerate(self.notes):
            if note.get("open", True) and self.window_of(note) is None:
                win = Window(
                    self.desktop,
                    self,
                    self.desktop.new_id("sticky-"),
                    "",
                    self.note_rect(i),
                    data={"note": note},
                )
                win.focus_id = "note.text"
                self.desktop.add_window(win)
        for win in self.note_windows():
            note = win.data["note"]
            if not any(n is note for n in self.notes) or not note.get("open", True):
                self.desktop.close_window(win)

    def new_note(self, text: str = "") -> Window:
        note = {"text": text, "color": "yellow"}
        self.notes.append(note)
        self.running = True
        self.sync()
        self.touch()
        win = self.window_of(note)
        assert win is not None
        self.desktop.raise_window(win)
        win.focus("note.text")
        return win

    def delete(self, note: dict[str, Any]) -> None:
        self.notes[:] = [n for n in self.notes if n is not note]
        self.sync()
        self.touch()

    def set_color(self, note: dict[str, Any], color: str) -> None:
        note["color"] = color
        self.touch()

    def hide(self, note: dict[str, Any]) -> None:
        note["open"] = False
        self.sync()
        self.touch()

    def show(self, note: dict[str, Any]) -> None:
        note["open"] = True
        self.running = True
        self.sync()
        win = self.window_of(note)
        if win is not None:
            self.desktop.raise_window(win)

    def import_file(self, path: str) -> None:
        text = self.desktop.fs.read(path)
        if text is not None:
            self.new_note(text.rstrip("\n"))

    def export(self, note: dict[str, Any], path: str) -> None:
        self.desktop.fs.write(path, note["text"])

    def find(self, text: str) -> dict[str, Any]:
        """The note whose text is ``text`` (the oracle's and tests' way to name a note)."""
        note = next((n for n in self.notes if n["text"] == text), None)
        if note is None:
            raise OracleError(f"no note {text!r}")
        return note

    # ------------------------------------------------------------ app lifecycle

    def open_main(self, rng: random.Random | None = None) -> Window:
        self.running = True
        if self.theme_name == "linux":
            for note in self.notes:  # launching Xpad shows every pad
                note["open"] = True
        self.sync()
        if self.theme_name == "windows":
            return self.open_list()
        wins = self.note_windows()
        return wins[-1] if wins else self.new_note()

    def activate(self) -> None:
        """The Dock / taskbar / launcher icon: every note comes forward, then the main one."""
        win = self.open_main()
        for note_win in self.note_windows():
            self.desktop.raise_window(note_win)
        self.desktop.raise_window(win)

    def open_list(self) -> Window:
        win = self.list_window()
        if win is None:
            area = self.desktop.work_area
            rect = Rect(area.right - 350, area.y + 20, 330, min(480, area.h - 40))
            win = self.desktop.add_window(
                Window(
                    self.desktop,
                    self,
                    self.desktop.new_id("sticky-list-"),
                    "Sticky Notes",
                    rect,
                    data={"list": True},
                )
            )
        self.desktop.raise_window(win)
        return win

    def quit(self) -> None:
        self.running = False
        for win in list(self.desktop.windows_of(self.app_id)):
            self.desktop.close_window(win)

    def request_close(self, win: Window) -> None:
        if win.is_dialog:
            return self.dialog_cancel(win)
        note = win.data.get("note")
        if note is None:
            return self.desktop.close_window(win)
        if self.theme_name != "macos":
            return self.hide(note)  # Sticky Notes and Xpad keep a closed note
        if not note["text"].strip():
            return self.delete(note)
        dialogs.confirm_dialog(
            win,
            "Do you want to keep a copy of this note before deleting it?",
            [
                (
                    "dont_save",
                    self.desktop.theme.labels["dont_save"],
                    lambda: self.delete(note),
                    False,
                ),
                ("cancel", "Cancel", None, False),
                (
                    "save",
                    "Save…",
                    lambda: self.export_dialog(win, then=lambda: self.delete(note)),
                    True,
                ),
            ],
        )

    def confirm_delete(self, win: Window) -> None:
        note = win.data["note"]
        if self.theme_name == "windows":
            buttons = [
                ("keep", "Keep", None, False),
                ("delete", "Delete", lambda: self.delete(note), True),
            ]
            message = "This will delete the note."
        else:
            buttons = [
                ("cancel", "Cancel", None, False),
                ("delete", "Delete", lambda: self.delete(note), True),
            ]
            message = "Are you sure you want to delete this pad?"
        dialogs.confirm_dialog(win, message, buttons)

    def export_dialog(self, win: Window, then: Callable[[], None] | None = None) -> None:
        note = win.data["note"]

        def save(path: str) -> None:
            self.export(note, path)
            if then:
                then()

        dialogs.save_dialog(win, name="Note.txt", folder="Documents", on_save=save)

    def import_dialog(self, win: Window) -> None:
        dialogs.open_file_dialog(
            win, folder="Documents", on_open=self.import_file, extensions=(".txt", ".md")
        )

    def properties_dialog(self, win: Window) -> None:
        note = win.data["note"]
        dialogs.form_dialog(
            win,
            "Pad Properties",
            (400, 170),
            views.properties_form,
            lambda v: self.set_color(note, v["color"]),
            {"color": note["color"]},
        )

    # ------------------------------------------------------------ view

    def menus(self, win: Window) -> list[Menu]:
        return views.menus(self, win)

    def build(self, win: Window) -> Widget:
        if win.data.get("list"):
            return views.notes_list(self, win)
        return views.note_window(self, win)
