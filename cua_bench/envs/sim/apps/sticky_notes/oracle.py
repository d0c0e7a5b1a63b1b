"""How a person solves each template of ``tasks/templates/sticky_notes.yaml``: through
each look's way in (Stickies' menu bar, Sticky Notes' notes list, "+" and "…" menu,
Xpad's right-click menu and Properties dialog), and the text editor where a look has no
import or export of its own.

Near misses: 'skip_commit' leaves out the final step (the note left empty or a line
short, the colour menu opened and left, Cancel in a dialog); 'wrong_place' puts the right
text or colour on another note (or a new one), or the file in another folder.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from cua_bench.envs.sim.apps.base import AppOracle
from cua_bench.envs.sim.apps.sticky_notes.app import StickyNotesApp
from cua_bench.envs.sim.oracle import OracleError, first_of
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action

Steps = Iterator[Action]


class StickyNotesOracle(AppOracle[StickyNotesApp]):
    near_misses = ("skip_commit", "wrong_place")

    # ------------------------------------------------------------ templates

    def solve_new_note(self, p: dict[str, Any]) -> Steps:
        yield from self._typed_note(p["note"], self.skip_commit, self.wrong_place)

    def solve_phone_number_note(self, p: dict[str, Any]) -> Steps:
        person = p["person"]
        yield from self._typed_note(
            f"{person['first']}: {person['phone']}", self.skip_commit, self.wrong_place
        )

    def solve_appointment_note(self, p: dict[str, Any]) -> Steps:
        text = f"{p['what']}: {p['date']['weekday']}, {p['date']['text']}, {p['time']['text']}"
        yield from self._typed_note(text, self.skip_commit, self.wrong_place)

    def solve_new_colored_note(self, p: dict[str, Any]) -> Steps:
        other = self.other_note(p["note"])
        win = yield from self._write_new(p["note"])
        if self.wrong_place and other is not None:  # the colour put on another note
            win = yield from self._note(other)
        yield from self._color(win, p["color"], self.skip_commit)

    def solve_recolor_note(self, p: dict[str, Any]) -> Steps:
        note = self.app.find(p["note"])
        if self.wrong_place:
            note = self.other_note(p["note"]) or note
        win = yield from self._note(note)
        yield from self._color(win, p["color"], self.skip_commit)

    def solve_recolor_all(self, p: dict[str, Any]) -> Steps:
        todo = [n for n in self.app.notes if n["color"] != p["color"]]
        if self.skip_commit:
            todo = todo[:-1]  # stopped one note short
        elif self.wrong_place:
            todo = todo[1:]  # missed the first note
        for note in todo:
            win = yield from self._note(note)
            yield from self._color(win, p["color"], False)

    def solve_edit_text(self, p: dict[str, Any]) -> Steps:
        edit = p["edit"]
        if self.wrong_place:  # a new note with the new text, the old one left as it was
            yield from self._write_new(edit["after"])
            return
        win = yield from self._note(self.app.find(edit["before"]))
        yield self.d.click(win, "note.text")
        yield self.d.keys("mod", "a")
        if not self.skip_commit:
            yield self.d.type(edit["after"])

    def solve_append_line(self, p: dict[str, Any]) -> Steps:
        if self.wrong_place:
            yield from self._write_new(p["line"])
            return
        win = yield from self._note(self.app.find(p["note"]))
        if self.skip_commit:
            yield self.d.click(win, "note.text")
            return
        yield from self._append(win, p["line"])

    def solve_delete_note(self, p: dict[str, Any]) -> Steps:
        win = yield from self._note(self.app.find(p["other"] if self.wrong_place else p["note"]))
        yield from self._delete(win, self.skip_commit)

    def solve_checklist_note(self, p: dict[str, Any]) -> Steps:
        items = list(p["items"])
        if self.wrong_place:  # three notes of one line each
            for item in items:
                yield from self._write_new(item)
            return
        yield from self._write_new("\n".join(items[:2] if self.skip_commit else items))

    def solve_two_notes(self, p: dict[str, Any]) -> Steps:
        if self.wrong_place:  # both lines on one note
            yield from self._write_new(f"{p['first']}\n{p['second']}")
            return
        yield from self._write_new(p["first"])
        if not self.skip_commit:
            yield from self._write_new(p["second"])

    def solve_merge_notes(self, p: dict[str, Any]) -> Steps:
        keep, drop = (p["second"], p["first"]) if self.wrong_place else (p["first"], p["second"])
        win = yield from self._note(self.app.find(keep))
        yield from self._append(win, drop)
        win = yield from self._note(self.app.find(drop))
        yield from self._delete(win, self.skip_commit)

    def solve_delete_marked(self, p: dict[str, Any]) -> Steps:
        marked = [n for n in self.app.notes if n["text"].startswith(p["marker"])]
        if self.skip_commit:
            marked = marked[:1]
        elif self.wrong_place:  # the kept note deleted in place of the second marked one
            marked = marked[:1] + [self.app.find(p["keep"])]
        for note in marked:
            win = yield from self._note(note)
            yield from self._delete(win, False)

    def solve_remove_line(self, p: dict[str, Any]) -> Steps:
        items = p["items"]
        win = yield from self._note(self.app.find("\n".join(items)))
        yield self.d.click(win, "note.text")
        yield (
            self.d.keys("mod", "up")
            if self.app.theme_name == "macos"
            else self.d.keys("ctrl", "home")
        )
        if not self.wrong_place:  # wrong place: the first line instead of the second
            yield self.d.keys("down")
        yield self.d.keys("shift", "down")
        if not self.skip_commit:
            yield self.d.keys("backspace")

    def solve_save_as_text_file(self, p: dict[str, Any]) -> Steps:
        folder = "Documents" if self.wrong_place else "Desktop"
        win = yield from self._note(self.app.find(p["note"]))
        if self.app.theme_name == "macos":
            yield from self.d.menu(win, "File", "Export Text…")
            host = win
        else:  # copy the text into a new text-editor document
            yield self.d.click(win, "note.text")
            yield self.d.keys("mod", "a")
            yield self.d.keys("mod", "c")
            yield from self._editor()
            yield self.d.keys("mod", "n")
            host = self.d.desk.focused_window
            yield self.d.click(host, "editor.text")
            yield self.d.keys("mod", "v")
            yield self.d.keys("mod", "shift", "s")
        dlg = self.d.dialog(host)
        yield from self.d.set_field(dlg, "save.name", p["file"])
        if dlg.data.get("folder") != folder:
            yield from self.d.choose(dlg, "save.folder", folder)
        yield self.d.click(dlg, "save.cancel" if self.skip_commit else "save.ok")

    def solve_note_from_file(self, p: dict[str, Any]) -> Steps:
        name = p["file"]
        if self.app.theme_name == "macos":
            if not self.app.note_windows():
                yield from self._launch()
            win = self.app.note_windows()[-1]
            yield from self.d.menu(win, "File", "Import Text…")
            dlg = self.d.dialog(win)
            if dlg.data.get("folder") != "Documents":
                yield from self.d.choose(dlg, "open.folder", "Documents")
            if self.skip_commit or self.wrong_place:
                yield from self.d.select_row(dlg, "open.files", name)
                yield self.d.click(dlg, "open.cancel")
            else:
                yield from self.d.select_row(dlg, "open.files", name, kind="double_click")
            return
        # open the file in the text editor, copy it, paste it on a new note
        editor = yield from self._editor()
        yield self.d.keys("mod", "o")
        dlg = self.d.dialog(editor)
        if dlg.data.get("folder") != "Documents":
            yield from self.d.choose(dlg, "open.folder", "Documents")
        yield from self.d.select_row(dlg, "open.files", name, kind="double_click")
        doc = self.d.desk.focused_window
        yield self.d.click(doc, "editor.text")
        yield self.d.keys("mod", "a")
        yield self.d.keys("mod", "c")
        win = yield from self._new()
        yield from self.d.focus(win)
        if not (self.skip_commit or self.wrong_place):
            yield self.d.keys("mod", "v")

    # ------------------------------------------------------------ finding and making notes

    def other_note(self, *texts: str) -> dict[str, Any] | None:
        return next(
            (n for n in self.app.notes if n["text"] not in texts and n["text"].strip()), None
        )

    def _launch(self) -> Iterator[Action]:
        """Click the app's Dock / taskbar / launcher entry (shows hidden pads, the list)."""
        yield from self.d.launch(self.app.app_id)

    def _close_dialogs(self) -> Iterator[Action]:
        """Cancel a dialog left open (by an earlier plan): it would cover the notes."""
        for _ in range(5):
            dlg = next(
                (w for w in self.app.desktop.windows_of(self.app.app_id) if w.is_dialog), None
            )
            if dlg is None:
                return
            yield from self.d.focus(dlg)
            yield self.d.keys("escape")

    def _note(self, note: dict[str, Any]) -> Iterator[Action]:
        """Bring ``note``'s window to the front, showing it first if it is hidden."""
        yield from self._close_dialogs()
        if self.app.window_of(note) is None:
            if self.app.theme_name == "windows":
                lst = self.app.list_window()
                if lst is None:
                    yield from self._launch()
                    lst = self.app.list_window()
                yield from self.d.focus(lst)
                if lst.data.get("search"):
                    yield from self.d.set_field(lst, "list.search", "")
                key = "n" + first_of(
                    (str(i) for i, n in enumerate(self.app.notes) if n is note), "such note"
                )
                yield from self.d.select_row(lst, "list.notes", key, kind="double_click")
            else:
                yield from self._launch()
        win = self.app.window_of(note)
        if win is None:
            raise OracleError("the note did not open")
        try:
            yield from self.d.focus(win)
        except OracleError:  # covered: focus clicked the app's icon, all notes came forward
            yield from self.d.focus(win)
        for _ in range(3):
            if self.app.desktop.dialog_of(win) is None:
                return win
            yield self.d.keys("escape")
        raise OracleError("a dialog of the note does not close")

    def _editor(self) -> Iterator[Action]:
        """The text editor in front, without a dialog left open by an earlier plan."""
        yield from self.d.open_app("text_editor")
        for _ in range(3):
            win = self.d.desk.focused_window
            if win is not None and win.app.app_id == "text_editor" and not win.is_dialog:
                return win
            yield self.d.keys("escape")
        raise OracleError("the text editor is busy with a dialog")

    def _right_click(self, win: Window, label: str) -> Iterator[Action]:
        x, y = self.d.visible_point(win, self.d.local_rect(win, "note.text"), "note.text")
        yield self.d.click_at(x, y, "right_click")
        yield from self._pick(label)

    def _pick(self, label: str) -> Iterator[Action]:
        popup = self.app.desktop.popup
        if popup is None:
            raise OracleError("no menu open")
        for item, r in popup.item_rects():
            if item.label == label:
                yield self.d.click_at(*r.center)
                return
        raise OracleError(f"no menu item {label!r}")

    def _new(self) -> Iterator[Action]:
        """A new, empty note in front with the caret in it."""
        yield from self._close_dialogs()
        if not self.app.running:
            yield from self._launch()
        front = self.d.desk.focused_window
        note = front.data.get("note") if front is not None and front.app is self.app else None
        if note is not None and not note["text"] and self.app.theme_name != "windows":
            return front  # launching made an empty note already
        before = list(self.app.notes)
        if self.app.theme_name == "windows":
            host = (
                front
                if front is not None and front.app is self.app and not front.is_dialog
                else self.app.list_window()
            )
            if host is None:
                yield from self._launch()
                host = self.app.list_window()
            yield from self.d.focus(host)
            yield self.d.click(host, "list.new" if host.data.get("list") else "note.new")
        else:
            anchor = self.app.note_windows()
            if not anchor:
                yield from self._launch()
                anchor = self.app.note_windows()
            win = anchor[-1]
            if not win.data["note"]["text"]:
                yield from self.d.focus(win)
                return win
            if self.app.theme_name == "macos":
                yield from self.d.menu(win, "File", "New Note")
            else:
                yield from self.d.focus(win)
                yield from self._right_click(win, "New")
        note = next((n for n in self.app.notes if not any(n is b for b in before)), None)
        win = self.app.window_of(note) if note is not None else None
        if win is None:
            raise OracleError("no new note")
        return win

    def _write_new(self, text: str) -> Iterator[Action]:
        done = next((n for n in self.app.notes if text and n["text"] == text), None)
        if done is not None:  # written by an earlier plan (before a replan)
            return (yield from self._note(done))
        win = yield from self._new()
        if text:
            yield self.d.type(text)
        return win

    def _append(self, win: Window, line: str) -> Iterator[Action]:
        yield self.d.click(win, "note.text")
        yield (
            self.d.keys("mod", "down")
            if self.app.theme_name == "macos"
            else self.d.keys("ctrl", "end")
        )
        yield self.d.type("\n" + line)

    def _color(self, win: Window, color: str, skip: bool) -> Iterator[Action]:
        label = color.title()
        look = self.app.theme_name
        if look == "macos":
            if skip:
                yield from self.d.focus(win)
                yield self.d.click_at(
                    *first_of(
                        (r for t, r in self.app.desktop.top_menu_titles() if t == "Color"),
                        "Color menu",
                    ).center
                )
                yield self.d.keys("escape")
            else:
                yield from self.d.menu(win, "Color", label)
        elif look == "windows":
            yield self.d.click(win, "note.menu")
            if skip:
                yield self.d.keys("escape")
            else:
                yield from self._pick(label)
        else:
            yield from self._right_click(win, "Properties…")
            dlg = self.d.dialog(win)
            yield from self.d.choose(dlg, "props.color", label)
            yield self.d.click(dlg, "form.cancel" if skip else "form.ok")

    def _delete(self, win: Window, skip: bool) -> Iterator[Action]:
        look = self.app.theme_name
        if look == "macos":
            yield from self.d.menu(win, "File", "Close")
            keep, drop = "confirm.cancel", "confirm.dont_save"
        elif look == "windows":
            yield self.d.click(win, "note.menu")
            yield from self._pick("Delete note")
            keep, drop = "confirm.keep", "confirm.delete"
        else:
            yield from self._right_click(win, "Delete")
            keep, drop = "confirm.cancel", "confirm.delete"
        dlg = self.app.desktop.dialog_of(win)
        if dlg is not None:
            yield self.d.click(dlg, keep if skip else drop)

    def _typed_note(self, text: str, skip: bool, wrong: bool) -> Iterator[Action]:
        """The text on a new note; wrong: on an existing note; skip: the note left empty."""
        other = self.other_note(text) if wrong else None
        if other is not None:
            win = yield from self._note(other)
            yield from self._append(win, text)
            return
        yield from self._write_new("" if skip else text)
