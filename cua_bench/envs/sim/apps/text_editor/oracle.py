"""How a person solves each template of ``tasks/templates/text_editor.yaml``: through the
menus, the keyboard shortcuts and the Save / Open / Font / Replace dialogs.

Near misses: 'skip_commit' cancels the save dialog, never presses Command/Ctrl+S,
answers Save instead of Don't Save, cancels the Font dialog, or (for a menu toggle)
turns on the neighbouring option.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.base import AppOracle
from cua_bench.envs.sim.apps.text_editor.app import TextEditorApp
from cua_bench.envs.sim.apps.text_editor.data import FONT_ITEMS, TOGGLES
from cua_bench.envs.sim.oracle import OracleError, first_of
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action

Steps = Iterator[Action]


class TextEditorOracle(AppOracle[TextEditorApp]):
    # ---------------------------------------------------------------- templates

    def solve_new_file_with_sentence(self, p: dict[str, Any]) -> Steps:
        yield from self._new_and_save(p["sentence"], p["folder"], p["file"])

    def solve_list_one_per_line(self, p: dict[str, Any]) -> Steps:
        yield from self._new_and_save("\n".join(p["items"]), "Desktop", p["file"])

    def solve_note_to_person(self, p: dict[str, Any]) -> Steps:
        first = p["person"]["first"]
        yield from self._new_and_save(
            f"Hi {first}! {p['note']}.", "Desktop", f"note-for-{first}.txt"
        )

    def solve_date_heading(self, p: dict[str, Any]) -> Steps:
        yield from self._new_and_save(
            f"{p['heading']}: {p['date']['text']}", "Documents", f"{p['heading_file']}.txt"
        )

    def solve_two_line_address(self, p: dict[str, Any]) -> Steps:
        person = p["person"]
        yield from self._new_and_save(
            f"{person['name']}\n{person['email']}", "Documents", f"{person['first']}-contact.txt"
        )

    def solve_append_line(self, p: dict[str, Any]) -> Steps:
        yield from self._edit_file(
            f"~/{p['folder']}/{p['file']}", lambda win: self._append(win, p["note"])
        )

    def solve_prepend_heading(self, p: dict[str, Any]) -> Steps:
        yield from self._edit_file(
            f"~/Documents/{p['file']}", lambda win: self._prepend(win, p["heading"])
        )

    def solve_replace_word(self, p: dict[str, Any]) -> Steps:
        old, new = str(p["pair"]["old"]), str(p["pair"]["new"])
        yield from self._edit_file(
            f"~/Desktop/{p['file']}", lambda win: self._replace(win, old, new)
        )

    def solve_delete_line(self, p: dict[str, Any]) -> Steps:
        yield from self._edit_file(
            f"~/Documents/{p['file']}", lambda win: self._delete_line(win, p["item"])
        )

    def solve_save_copy_as(self, p: dict[str, Any]) -> Steps:
        win = yield from self._open(f"~/Documents/{p['src']}")
        yield from self.d.focus(win)
        yield self.d.keys("mod", "shift", "s")
        yield from self._save_dialog(win, "Documents", p["dst"])

    def solve_copy_file_contents(self, p: dict[str, Any]) -> Steps:
        d = self.d
        win = yield from self._open(f"~/Documents/{p['src']}")
        yield from d.focus(win)
        yield d.click(win, "editor.text")
        yield d.keys("mod", "a")
        yield d.keys("mod", "c")
        yield d.keys("mod", "n")
        new = d.front(self.app.app_id)
        yield d.click(new, "editor.text")
        yield d.keys("mod", "v")
        yield d.keys("mod", "shift", "s")
        yield from self._save_dialog(new, "Documents", p["dst"])

    def solve_save_unsaved_document(self, p: dict[str, Any]) -> Steps:
        yield from self._front_doc(lambda doc: doc.get("modified") and not doc.get("path"))
        win = self.d.front(self.app.app_id)
        yield self.d.keys("mod", "s")
        yield from self._save_dialog(win, p["folder"], p["file"])

    def solve_close_without_saving(self, p: dict[str, Any]) -> Steps:
        d = self.d
        yield from self._front_doc(lambda doc: doc["name"] == p["file"])
        win = d.front(self.app.app_id)
        yield d.chrome(win, "close")
        dlg = d.dialog(win)
        yield d.click(dlg, "confirm.save" if self.skip_commit else "confirm.dont_save")

    def solve_word_wrap_on(self, p: dict[str, Any]) -> Steps:
        yield from self._menu_toggle("word_wrap")

    def solve_status_bar(self, p: dict[str, Any]) -> Steps:
        yield from self._menu_toggle("status_bar")

    def solve_font_size(self, p: dict[str, Any]) -> Steps:
        yield from self._font(size=p["size"])

    def solve_font_family(self, p: dict[str, Any]) -> Steps:
        yield from self._font(family=p["font"])

    # ---------------------------------------------------------------- pieces

    def _clear_dialog(self, win: Window) -> Steps:
        """Cancel a dialog left open in front of ``win`` (by an earlier plan, or by an
        action in between such as an epsilon policy's random click on a menu item)."""
        d = self.d
        for _ in range(3):
            if d.desk.dialog_of(d.live(win)) is None:
                return
            yield from d.focus(win)  # brings the dialog to the front
            yield d.keys("escape")
        raise OracleError(f"a dialog of {win.id} does not close")

    def _ready(self) -> Iterator[Action]:
        """The app in front with no dialog open; returns the window in front."""
        d = self.d
        yield from d.open_app(self.app.app_id)
        top = d.desk.focused_window
        if top is not None and top.app is self.app and top.modal_for is not None:
            yield from self._clear_dialog(top.modal_for)
        return d.front(self.app.app_id)

    def _front_doc(self, pred: Callable[[dict[str, Any]], Any] | None = None) -> Steps:
        """Focus a document window (the first matching ``pred``), launching the app."""
        yield from self._ready()
        wins = [w for w in self.app.main_windows() if pred is None or pred(w.data["doc"])]
        if not wins:
            raise OracleError("no matching document window")
        yield from self.d.focus(wins[-1])
        yield from self._clear_dialog(wins[-1])

    def _blank_doc(self) -> Steps:
        d = self.d
        win = yield from self._ready()
        doc = win.data.get("doc")
        if doc is None or doc["text"] or doc.get("path"):
            yield d.keys("mod", "n")
        win = d.front(self.app.app_id)
        yield d.click(win, "editor.text")

    def _save_dialog(self, win: Window, folder: str, name: str) -> Steps:
        d = self.d
        dlg = d.dialog(win)
        yield from d.set_field(dlg, "save.name", name)
        if dlg.data.get("folder") != folder:
            yield from d.choose(dlg, "save.folder", folder)
        yield d.click(dlg, "save.cancel" if self.skip_commit else "save.ok")

    def _new_and_save(self, text: str, folder: str, name: str) -> Steps:
        yield from self._blank_doc()
        yield self.d.type(text)
        win = self.d.front(self.app.app_id)
        yield self.d.keys("mod", "shift", "s")
        yield from self._save_dialog(win, folder, name)

    def _open(self, path: str) -> Iterator[Action]:
        """The window of the file at ``path``, opened with the Open dialog if need be."""
        d = self.d
        existing = [w for w in self.app.main_windows() if w.data["doc"].get("path") == path]
        if existing:
            yield from d.focus(existing[-1])
            yield from self._clear_dialog(existing[-1])
            return existing[-1]
        win = yield from self._ready()
        yield d.keys("mod", "o")
        dlg = d.dialog(win)
        folder = paths.parent(path)[2:]
        if dlg.data["folder"] != folder:
            yield from d.choose(dlg, "open.folder", folder)
        yield from d.select_row(dlg, "open.files", paths.name(path), kind="double_click")
        return first_of(
            (w for w in self.app.main_windows() if w.data["doc"].get("path") == path),
            f"window of {path}",
        )

    def _edit_file(self, path: str, edit: Callable[[Window], Steps]) -> Steps:
        win = yield from self._open(path)
        yield from self.d.focus(win)
        yield from edit(win)
        if not self.skip_commit:
            yield self.d.keys("mod", "s")

    def _caret_to(self, win: Window, end: bool) -> Steps:
        yield self.d.click(win, "editor.text")
        if self.app.theme_name == "macos":
            yield self.d.keys("mod", "down" if end else "up")
        else:
            yield self.d.keys("ctrl", "end" if end else "home")

    def _append(self, win: Window, line: str) -> Steps:
        yield from self._caret_to(win, end=True)
        text = win.data["doc"]["text"]
        yield self.d.type(("" if text.endswith("\n") or not text else "\n") + line)

    def _prepend(self, win: Window, line: str) -> Steps:
        yield from self._caret_to(win, end=False)
        yield self.d.type(line + "\n")

    def _replace(self, win: Window, old: str, new: str) -> Steps:
        d = self.d
        yield from d.menu(win, "Edit", "Find and Replace…")
        dlg = d.dialog(win)
        yield from d.set_field(dlg, "replace.find", old)
        yield from d.set_field(dlg, "replace.with", new)
        yield d.click(dlg, "form.ok")

    def _delete_line(self, win: Window, item: str) -> Steps:
        yield from self._caret_to(win, end=False)
        lines = win.data["doc"]["text"].split("\n")
        for _ in range(lines.index(item)):
            yield self.d.keys("down")
        yield self.d.keys("shift", "down")
        yield self.d.keys("backspace")

    def _menu_toggle(self, key: str) -> Steps:
        win = yield from self._ready()
        if self.skip_commit:  # the near miss here: the neighbouring option
            key = "status_bar" if key == "word_wrap" else "word_wrap"
        yield from self.d.menu(win, *TOGGLES[(key, self.app.theme_name)][1])

    def _font(self, *, size: int | None = None, family: str | None = None) -> Steps:
        d = self.d
        win = yield from self._ready()
        yield from d.menu(win, *FONT_ITEMS[self.app.theme_name])
        dlg = d.dialog(win)
        if size is not None:
            yield from d.choose(dlg, "font.size", str(size))
        if family is not None:
            yield from d.choose(dlg, "font.family", family)
        yield d.click(dlg, "form.cancel" if self.skip_commit else "form.ok")
