"""The Notes oracle: every template of ``tasks/templates/notes.yaml`` solved through the
GUI (toolbar, folder and note lists, the editor, context menus, dialogs, drag), with its
near misses: 'skip_commit' leaves out the last piece or the confirming click;
'wrong_place' puts the right text in the wrong place (the title line, another note or
folder, another position in the text)."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any, ClassVar

from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.base import AppOracle
from cua_bench.envs.sim.apps.notes.app import NotesApp
from cua_bench.envs.sim.apps.notes.data import ALL, EXPORT_FORMATS, compose
from cua_bench.envs.sim.oracle import OracleError, first_of
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action

Steps = Iterator[Action]


class NotesOracle(AppOracle[NotesApp]):
    """NotesApp's oracle: every template solved through the GUI, with its near misses."""

    near_misses: ClassVar[tuple[str, ...]] = ("skip_commit", "wrong_place")

    # ---------------------------------------------------------------- templates

    def solve_new_note(self, p: dict[str, Any]) -> Steps:
        yield from self._write(p["title"], [p["sentence"]])

    def solve_list_note(self, p: dict[str, Any]) -> Steps:
        yield from self._write(p["heading"], list(p["items"]))

    def solve_contact_note(self, p: dict[str, Any]) -> Steps:
        yield from self._write(p["person"]["name"], [p["person"]["phone"], p["person"]["email"]])

    def solve_meeting_note(self, p: dict[str, Any]) -> Steps:
        yield from self._write(
            f"1:1 with {p['person']['first']}, {p['date']['text']}",
            [f"Agenda: {p['topic']}"],
        )

    def solve_note_in_folder(self, p: dict[str, Any]) -> Steps:
        yield from self._write(p["title"], [], folder=None if self.wrong_place else p["folder"])

    def solve_new_folder(self, p: dict[str, Any]) -> Steps:
        yield from self._new_folder(p["name"])

    def solve_rename_note(self, p: dict[str, Any]) -> Steps:
        yield from self._rename_note(p["pair"]["old"], p["pair"]["new"])

    def solve_delete_note(self, p: dict[str, Any]) -> Steps:
        yield from self._delete_note(p["other"] if self.wrong_place else p["title"])

    def solve_append_line(self, p: dict[str, Any]) -> Steps:
        yield from self._append(p["title"], p["line"])

    def solve_replace_text(self, p: dict[str, Any]) -> Steps:
        yield from self._replace(p["title"], str(p["pair"]["old"]), str(p["pair"]["new"]))

    def solve_move_note(self, p: dict[str, Any]) -> Steps:
        yield from self._move(lambda n: n.get("title") == p["title"], p["to_folder"])

    def solve_find_and_move(self, p: dict[str, Any]) -> Steps:
        yield from self._find_and_move(p["word"], p["folder"])

    def solve_rename_folder(self, p: dict[str, Any]) -> Steps:
        yield from self._rename_folder(p["pair"]["old"], p["pair"]["new"])

    def solve_delete_folder(self, p: dict[str, Any]) -> Steps:
        yield from self._delete_folder(p["name"])

    def solve_empty_folder(self, p: dict[str, Any]) -> Steps:
        yield from self._empty_folder(p["folder"])

    def solve_export_note(self, p: dict[str, Any]) -> Steps:
        yield from self._export(p["title"], p["folder"], p["ext"])

    def solve_note_from_file(self, p: dict[str, Any]) -> Steps:
        yield from self._from_file(p["file"], p["title"])

    # -- pieces

    def _main(self) -> Iterator[Action]:
        d = self.d
        yield from d.open_app(self.app.app_id)
        win = self.app.main_window()
        if win is None:
            raise OracleError("Notes has no window")
        yield from d.focus(win)
        return win

    def _find(self, pred: Callable[[dict[str, Any]], bool]) -> dict[str, Any]:
        found = [n for n in self.app.notes if pred(n)]
        if not found:
            raise OracleError("no such note")
        return found[0]

    def _titled(self, title: str) -> dict[str, Any]:
        return self._find(lambda n: n.get("title") == title)

    def _pick(self, label: str) -> Iterator[Action]:
        d = self.d
        popup = d.desk.popup
        for item, r in popup.item_rects() if popup else []:
            if item.label == label:
                yield d.click_at(*r.center)
                return
        raise OracleError(f"no item {label!r} in the open menu")

    def _open_folder(self, win: Window, folder: str) -> Iterator[Action]:
        d = self.d
        if win.data.get("folder") != folder or win.data.get("query", "").strip():
            yield from d.select_row(win, "notes.folders", folder)

    def _show(self, win: Window, note: dict[str, Any]) -> Iterator[Action]:
        """Select ``note`` in the list, opening its folder first."""
        d = self.d
        if not any(n is note for n in self.app.listed(win)):
            yield from self._open_folder(win, note["folder"])
        yield from d.select_row(win, "notes.list", self.app.key_of(note))

    def _caret(self, win: Window, *, end: bool) -> Iterator[Action]:
        d = self.d
        field = "notes.body" if self.app.theme_name == "windows" else "notes.editor"
        yield d.click(win, field)
        if self.app.theme_name == "macos":
            yield d.keys("mod", "down" if end else "up")
        else:
            yield d.keys("ctrl", "end" if end else "home")

    def _to_body(self, win: Window) -> Iterator[Action]:
        """Caret to the start of the body (Notes, Gnote: the line after the title)."""
        d = self.d
        yield from self._caret(win, end=False)
        if self.app.theme_name != "windows":
            yield d.keys("end")
            yield d.keys("right")

    def _write(self, title: str, lines: list[str], folder: str | None = None) -> Iterator[Action]:
        """A new note with ``title`` and ``lines`` (in ``folder``)."""
        d = self.d
        win = yield from self._main()
        if folder is not None:
            yield from self._open_folder(win, folder)
        elif self.app.theme_name == "linux" and win.data.get("folder") == ALL:
            pass  # new notes from All Notes go to Unfiled Notes
        elif win.data.get("folder") not in self.app.folder_names():
            yield from self._open_folder(win, self.app.default_folder)
        if self.skip_commit:  # the last piece is left out
            if lines:
                lines = lines[:-1]
            else:
                title = ""
        yield d.click(win, "notes.new")
        if self.wrong_place and lines:  # everything on the title line
            title, lines = " ".join([title, *lines]), []
        if self.app.theme_name == "windows":
            yield d.type(title)
            if lines:
                yield d.click(win, "notes.body")
                yield d.type("\n".join(lines))
            return
        if self.app.theme_name == "linux":
            yield d.type(title)
            yield d.keys("shift", "ctrl", "end")  # Gnote's placeholder text goes
            if lines:
                yield d.type("\n" + "\n".join(lines))
            else:
                yield d.keys("backspace")
            return
        yield d.type(title + ("\n" + "\n".join(lines) if lines else ""))

    def _new_folder(self, name: str) -> Iterator[Action]:
        d = self.d
        if self.wrong_place:  # a note called that, not a folder
            yield from self._write(name, ["Ideas go here."])
            return
        win = yield from self._main()
        if self.app.theme_name == "linux":
            yield from d.menu(win, "Gnote", "New Notebook…")
        else:
            yield d.click(win, "notes.new_folder")
        dlg = d.dialog(win)
        yield from d.set_field(dlg, "name.field", name)
        yield d.click(dlg, "form.cancel" if self.skip_commit else "form.ok")

    def _rename_note(self, old: str, new: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        yield from self._show(win, self._titled(old))
        if self.app.theme_name == "windows":
            yield d.click(win, "notes.title")
            yield d.keys("mod", "a")
            if self.wrong_place:  # the new name typed as the page's first line
                yield from self._to_body(win)
                yield d.type(new + "\n")
            elif not self.skip_commit:
                yield d.type(new)
            return
        yield from self._caret(win, end=False)
        if self.wrong_place:
            yield from self._to_body(win)
            yield d.type(new + "\n")
            return
        yield d.keys("shift", "end")
        if not self.skip_commit:
            yield d.type(new)

    def _delete_note(self, title: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        note = self._titled(title)
        yield from self._show(win, note)
        theme = self.app.theme_name
        if theme == "linux":
            yield d.click(win, "notes.delete")
            dlg = d.dialog(win)
            yield d.click(dlg, "confirm.cancel" if self.skip_commit else "confirm.delete")
        elif not self.skip_commit:
            if theme == "macos":
                yield d.click(win, "notes.delete")
            else:
                yield from d.context(win, "notes.list", self.app.key_of(note), "Delete")

    def _append(self, title: str, line: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        yield from self._show(win, self._titled(title))
        if self.skip_commit:
            return
        if self.wrong_place:  # above the text instead of below it
            yield from self._to_body(win)
            yield d.type(line + "\n")
            return
        yield from self._caret(win, end=True)
        yield d.type("\n" + line)

    def _replace(self, title: str, old: str, new: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        note = self._titled(title)
        yield from self._show(win, note)
        every = d.mistake is None
        if self.app.theme_name == "macos":
            yield from d.menu(win, "Edit", "Find and Replace…")
            dlg = d.dialog(win)
            yield from d.set_field(dlg, "replace.find", old)
            yield from d.set_field(dlg, "replace.with", new)
            yield d.click(dlg, "form.ok" if every else "replace.one")
            return
        # OneNote and Gnote have no Replace: the body is retyped with the change.
        body = str(note.get("body", "")).replace(old, new, -1 if every else 1)
        if self.app.theme_name == "windows":
            yield d.click(win, "notes.body")
            yield d.keys("mod", "a")
        else:
            yield from self._to_body(win)
            yield d.keys("shift", "ctrl", "end")
        yield d.type(body)

    def _move(
        self,
        pred: Callable[[dict[str, Any]], bool],
        folder: str,
        *,
        search: str | None = None,
    ) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        note = self._find(pred)
        if self.wrong_place:  # filed in the wrong place: another folder
            folder = first_of(
                (f for f in self.app.folder_names() if f not in (folder, note["folder"])),
                "other folder",
            )
        if search is not None:
            yield from d.set_field(win, "notes.search", search)
            yield from d.select_row(win, "notes.list", self.app.key_of(note))
        else:
            yield from self._show(win, note)
        if self.skip_commit:
            return
        key = self.app.key_of(note)
        theme = self.app.theme_name
        if theme == "macos":  # drag the note onto the folder in the sidebar
            yield from d.drag_row(win, "notes.list", key, "notes.folders", folder, width=150)
        elif theme == "windows":
            yield from d.context(win, "notes.list", key, "Move or Copy…")
            dlg = d.dialog(win)
            yield from d.select_row(dlg, "move.sections", folder)
            yield d.click(dlg, "move.move")
        else:
            yield d.click(win, "notes.notebook")
            yield from self._pick(folder)

    def _find_and_move(self, word: str, folder: str) -> Iterator[Action]:
        yield from self._move(
            lambda n: word.casefold() in compose(n).casefold(), folder, search=word
        )

    def _rename_folder(self, old: str, new: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        if self.wrong_place:  # a new folder with the name; the notes stay behind
            yield from self._new_folder(new)
            return
        label = {"macos": "Rename Folder", "windows": "Rename", "linux": "Rename Notebook…"}[
            self.app.theme_name
        ]
        yield from d.context(win, "notes.folders", old, label)
        dlg = d.dialog(win)
        yield from d.set_field(dlg, "name.field", new)
        yield d.click(dlg, "form.cancel" if self.skip_commit else "form.ok")

    def _delete_folder(self, name: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        if self.wrong_place:  # the folder next to it
            name = first_of((f for f in self.app.folder_names()[1:] if f != name), "other folder")
        label = {"macos": "Delete Folder", "windows": "Delete", "linux": "Delete Notebook"}[
            self.app.theme_name
        ]
        yield from d.context(win, "notes.folders", name, label)
        dlg = d.dialog(win)
        yield d.click(dlg, "confirm.cancel" if self.skip_commit else "confirm.delete")

    def _empty_folder(self, folder: str) -> Iterator[Action]:
        if self.wrong_place:  # the folder itself deleted with its notes
            yield from self._delete_folder_with_notes(folder)
            return
        titles = [n["title"] for n in self.app.notes if n.get("folder") == folder]
        if self.skip_commit:
            titles = titles[:-1]
        for title in titles:
            yield from self._delete_note(title)

    def _delete_folder_with_notes(self, folder: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        label = {"macos": "Delete Folder", "windows": "Delete", "linux": "Delete Notebook"}[
            self.app.theme_name
        ]
        yield from d.context(win, "notes.folders", folder, label)
        yield d.click(d.dialog(win), "confirm.delete")

    def _export(self, title: str, folder: str, ext: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        yield from self._show(win, self._titled(title))
        if self.wrong_place:
            folder = "Desktop" if folder != "Desktop" else "Documents"
        theme = self.app.theme_name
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
        yield d.click(dlg, "save.cancel" if self.skip_commit else "save.ok")

    def _from_file(self, file: str, title: str) -> Iterator[Action]:
        d = self.d
        if self.app.theme_name == "macos":
            yield from self._import(file, title)
            return
        # OneNote and Gnote import no text files: copy the text in the text editor.
        yield from self._copy_from_editor(f"~/Documents/{file}")
        win = yield from self._main()
        if win.data.get("folder") not in self.app.folder_names():
            yield from self._open_folder(win, self.app.default_folder)
        yield d.click(win, "notes.new")
        if self.wrong_place:  # the text pasted over the title
            yield d.keys("mod", "v")
            return
        yield d.type(title)
        if self.app.theme_name == "windows":
            yield d.click(win, "notes.body")
        else:
            yield d.keys("shift", "ctrl", "end")
            yield d.type("\n")
        if not self.skip_commit:
            yield d.keys("mod", "v")

    def _import(self, file: str, title: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._main()
        yield from d.menu(win, "File", "Import to Notes…")
        dlg = d.dialog(win)
        if dlg.data["folder"] != "Documents":
            yield from d.choose(dlg, "open.folder", "Documents")
        yield from d.select_row(dlg, "open.files", file, kind="double_click")
        if self.skip_commit:
            return
        yield from self._caret(win, end=False)
        if self.wrong_place:  # the title below the text instead of above it
            yield from self._caret(win, end=True)
            yield d.type("\n" + title)
            return
        yield d.type(title + "\n")

    def _copy_from_editor(self, path: str) -> Iterator[Action]:
        """Open ``path`` in the text editor, select everything and copy it."""
        d = self.d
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
