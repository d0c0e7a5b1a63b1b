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
"""

from __future__ import annotations

import random
from collections.abc import Callable, Iterator
from typing import Any

from PIL import Image, ImageChops

from cua_bench.envs.sim import dialogs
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

# colour -> (note body, Sticky Notes header strip)
COLORS = {
    "yellow": ((255, 244, 168), (247, 226, 112)),
    "blue": ((205, 230, 255), (160, 202, 245)),
    "green": ((212, 242, 200), (168, 222, 150)),
    "pink": ((255, 214, 234), (245, 170, 205)),
    "purple": ((228, 214, 255), (196, 174, 245)),
    "gray": ((230, 230, 232), (200, 200, 204)),
}
MENU_ORDER = {  # the order each app lists its colours in
    "macos": ["yellow", "blue", "green", "pink", "purple", "gray"],
    "windows": ["yellow", "green", "pink", "purple", "blue", "gray"],
    "linux": ["yellow", "blue", "green", "pink", "purple", "gray"],
}
NOTE_SIZE = {"macos": (250, 200), "windows": (300, 230), "linux": (260, 210)}
# Distractor notes: texts outside every task pool (checkers match on text).
SEED_NOTES = [
    "Wi-Fi password is on the fridge",
    "Dinner with Lee at 7",
    "Ideas: garden bench, new lamp",
    "Parking spot B14",
    "Bring an umbrella tomorrow",
    "Recycling goes out on Tuesday",
    "Library card number 2291",
    "Try the new ramen place",
]


class NoteText(TextField):
    """A note's text area: the note's colour behind the text, app shortcuts, a context menu."""

    def __init__(
        self,
        id: str,
        rect: Rect,
        value: str,
        on_change: Callable[[str], None],
        *,
        tint: tuple[int, int, int],
        keys: dict[str, Callable[[], None]],
        context: Callable[[NoteText, Window], list[MenuItem]] | None = None,
        **kw: Any,
    ):
        super().__init__(id, rect, value, on_change, multiline=True, wrap=True, size=14, **kw)
        self.tint, self.keys, self.context = tint, keys, context

    def draw_self(self, img: Image.Image, win: Window) -> None:
        super().draw_self(img, win)
        # Multiply the white field by the note colour: dark text and its edges stay right.
        box = self.rect.box()
        region = img.crop(box)
        img.paste(ImageChops.multiply(region, Image.new("RGB", region.size, self.tint)), box[:2])

    def on_key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        if "mod" in mods and key in self.keys:
            self.keys[key]()
            return True
        return super().on_key(key, mods, win)

    def context_items(self, x: float, y: float, win: Window) -> list[MenuItem] | None:
        return self.context(self, win) if self.context else None


class StickyNotesApp(App):
    app_id = "sticky_notes"
    icon_color = (240, 200, 60)
    icon_glyph = "✎"
    default_size = (300, 230)
    near_misses = ("skip_commit", "wrong_place")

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
        order = MENU_ORDER["linux"]

        def build(dlg: Window, c: Rect) -> list[Widget]:
            v = dlg.data["values"]
            return [
                Label("props.color_label", Rect(20, c.y + 20, 140, 28), "Background color:"),
                Dropdown(
                    "props.color",
                    Rect(170, c.y + 20, 180, 28),
                    [x.title() for x in order],
                    v["color"].title(),
                    lambda lab: v.__setitem__("color", lab.lower()),
                ),
            ]

        dialogs.form_dialog(
            win,
            "Pad Properties",
            (400, 170),
            build,
            lambda v: self.set_color(note, v["color"]),
            {"color": note["color"]},
        )

    # ------------------------------------------------------------ view

    def menus(self, win: Window) -> list[Menu]:
        if win.is_dialog or self.theme_name != "macos" or "note" not in win.data:
            return []
        note = win.data["note"]
        file_menu = Menu(
            "File",
            [
                MenuItem("New Note", action=self.new_note, shortcut=("mod", "n")),
                MenuItem("Close", action=lambda: self.request_close(win), shortcut=("mod", "w")),
                MenuItem(
                    "Import Text…", action=lambda: self.import_dialog(win), separator_before=True
                ),
                MenuItem("Export Text…", action=lambda: self.export_dialog(win)),
            ],
        )
        colors = Menu(
            "Color",
            [
                MenuItem(
                    c.title(),
                    action=lambda c=c: self.set_color(note, c),
                    checked=note["color"] == c,
                )
                for c in MENU_ORDER["macos"]
            ],
        )
        return [file_menu, colors]

    def build(self, win: Window) -> Widget:
        if win.data.get("list"):
            return self.build_list(win)
        note = win.data["note"]
        c = win.content()
        body, header = COLORS.get(note.get("color"), COLORS["yellow"])
        keys: dict[str, Callable[[], None]] = {"n": self.new_note}
        children: list[Widget] = []
        top = c.y
        if self.theme_name == "windows":  # the note's own toolbar: + and …
            keys["d"] = lambda: self.confirm_delete(win)
            bar = Rect(c.x, c.y, c.w, 30)
            children.append(
                Panel(
                    "note.toolbar",
                    bar,
                    [
                        Button("note.new", Rect(bar.x + 4, bar.y + 2, 30, 26), "+", self.new_note),
                        Button(
                            "note.menu",
                            Rect(bar.right - 34, bar.y + 2, 30, 26),
                            "…",
                            lambda: self.note_menu(win),
                        ),
                    ],
                    color=header,
                )
            )
            top += 30

        def changed(text: str) -> None:
            note["text"] = text

        context = self.pad_menu if self.theme_name == "linux" else None
        children.append(
            NoteText(
                "note.text",
                Rect(c.x, top, c.w, c.bottom - top),
                note["text"],
                changed,
                tint=body,
                keys=keys,
                context=context,
                placeholder="Take a note…" if self.theme_name == "windows" else "",
            )
        )
        if win.focus_id is None:
            win.focus_id = "note.text"
        return Panel("note", c, children, color=body)

    def note_menu(self, win: Window) -> None:
        """Sticky Notes' "…" menu: the colours, the notes list, delete."""
        note = win.data["note"]
        items = [
            MenuItem(
                c.title(),
                action=lambda c=c: self.set_color(note, c),
                checked=note["color"] == c,
                id=f"color.{c}",
            )
            for c in MENU_ORDER["windows"]
        ]
        items.append(MenuItem("Notes list", action=self.open_list, separator_before=True))
        items.append(MenuItem("Delete note", action=lambda: self.confirm_delete(win)))
        btn = win.widget("note.menu")
        r = btn.rect if btn is not None else Rect(win.rect.w - 34, 0, 30, 30)
        self.desktop.open_popup(
            items,
            win.to_screen(Rect(r.right - 180, r.bottom, 0, 0)),
            owner=win,
            popup_id="menu:note",
        )

    def pad_menu(self, field: NoteText, win: Window) -> list[MenuItem]:
        """Xpad's right-click menu."""
        note = win.data["note"]
        return [
            MenuItem("New", action=self.new_note),
            MenuItem(
                "Copy",
                action=lambda: field.on_key("c", frozenset({"mod"}), win),
                separator_before=True,
            ),
            MenuItem("Paste", action=lambda: field.on_key("v", frozenset({"mod"}), win)),
            MenuItem(
                "Properties…", action=lambda: self.properties_dialog(win), separator_before=True
            ),
            MenuItem("Close", action=lambda: self.hide(note), separator_before=True),
            MenuItem("Delete", action=lambda: self.confirm_delete(win)),
        ]

    def list_rows(self, query: str) -> list[Row]:
        rows = []
        for i, note in enumerate(self.notes):
            first = note["text"].split("\n", 1)[0] or "(empty note)"
            if query.lower() in note["text"].lower():
                rows.append(
                    Row(f"n{i}", [first, note["color"].title()], muted=not note.get("open", True))
                )
        return rows

    def build_list(self, win: Window) -> Widget:
        c = win.content()
        query = win.data.get("search", "")

        def open_row(key: str) -> None:
            self.show(self.notes[int(key[1:])])

        def context(key: str) -> list[MenuItem]:
            note = self.notes[int(key[1:])]
            return [
                MenuItem("Open note", action=lambda: self.show(note)),
                MenuItem("Delete note", action=lambda: self.delete(note)),
            ]

        return Panel(
            "list",
            c,
            [
                Label(
                    "list.title", Rect(16, c.y + 10, 200, 28), "Sticky Notes", bold=True, size=16
                ),
                Button("list.new", Rect(c.w - 46, c.y + 10, 30, 28), "+", self.new_note),
                TextField(
                    "list.search",
                    Rect(16, c.y + 48, c.w - 32, 28),
                    query,
                    lambda t: win.data.__setitem__("search", t),
                    placeholder="Search…",
                ),
                ListView(
                    "list.notes",
                    Rect(16, c.y + 86, c.w - 32, c.h - 100),
                    self.list_rows(query),
                    on_activate=open_row,
                    context=context,
                    columns=[("Note", 200), ("Color", 80)],
                    row_height=30,
                    empty_text="No notes yet.",
                ),
            ],
        )

    # ------------------------------------------------------------ oracle

    def oracle(self, task: Task, d: Driver) -> Iterator[Action]:
        solve = getattr(self, f"_o_{task.template_id}", None)
        if solve is None:
            raise OracleError(f"sticky_notes has no oracle for template {task.template_id!r}")
        yield from solve(d, task.params, d.mistake == "skip_commit", d.mistake == "wrong_place")
        yield d.finish()

    # -- finding and making notes

    def find(self, text: str) -> dict[str, Any]:
        note = next((n for n in self.notes if n["text"] == text), None)
        if note is None:
            raise OracleError(f"no note {text!r}")
        return note

    def other_note(self, *texts: str) -> dict[str, Any] | None:
        return next((n for n in self.notes if n["text"] not in texts and n["text"].strip()), None)

    def _launch(self, d: Driver) -> Iterator[Action]:
        """Click the app's Dock / taskbar / launcher entry (shows hidden pads, the list)."""
        yield from d.launch(self.app_id)

    def _close_dialogs(self, d: Driver) -> Iterator[Action]:
        """Cancel a dialog left open (by an earlier plan): it would cover the notes."""
        for _ in range(5):
            dlg = next((w for w in self.desktop.windows_of(self.app_id) if w.is_dialog), None)
            if dlg is None:
                return
            yield from d.focus(dlg)
            yield d.keys("escape")

    def _note(self, d: Driver, note: dict[str, Any]) -> Iterator[Action]:
        """Bring ``note``'s window to the front, showing it first if it is hidden."""
        yield from self._close_dialogs(d)
        if self.window_of(note) is None:
            if self.theme_name == "windows":
                lst = self.list_window()
                if lst is None:
                    yield from self._launch(d)
                    lst = self.list_window()
                yield from d.focus(lst)
                if lst.data.get("search"):
                    yield from d.set_field(lst, "list.search", "")
                key = "n" + first_of(
                    (str(i) for i, n in enumerate(self.notes) if n is note), "such note"
                )
                yield from d.select_row(lst, "list.notes", key, kind="double_click")
            else:
                yield from self._launch(d)
        win = self.window_of(note)
        if win is None:
            raise OracleError("the note did not open")
        try:
            yield from d.focus(win)
        except OracleError:  # covered: focus clicked the app's icon, all notes came forward
            yield from d.focus(win)
        for _ in range(3):
            if self.desktop.dialog_of(win) is None:
                return win
            yield d.keys("escape")
        raise OracleError("a dialog of the note does not close")

    def _editor(self, d: Driver) -> Iterator[Action]:
        """The text editor in front, without a dialog left open by an earlier plan."""
        yield from d.open_app("text_editor")
        for _ in range(3):
            win = d.desk.focused_window
            if win is not None and win.app.app_id == "text_editor" and not win.is_dialog:
                return win
            yield d.keys("escape")
        raise OracleError("the text editor is busy with a dialog")

    def _right_click(self, d: Driver, win: Window, label: str) -> Iterator[Action]:
        x, y = d.visible_point(win, d.local_rect(win, "note.text"), "note.text")
        yield d.click_at(x, y, "right_click")
        yield from self._pick(d, label)

    def _pick(self, d: Driver, label: str) -> Iterator[Action]:
        popup = self.desktop.popup
        if popup is None:
            raise OracleError("no menu open")
        for item, r in popup.item_rects():
            if item.label == label:
                yield d.click_at(*r.center)
                return
        raise OracleError(f"no menu item {label!r}")

    def _new(self, d: Driver) -> Iterator[Action]:
        """A new, empty note in front with the caret in it."""
        yield from self._close_dialogs(d)
        if not self.running:
            yield from self._launch(d)
        front = d.desk.focused_window
        note = front.data.get("note") if front is not None and front.app is self else None
        if note is not None and not note["text"] and self.theme_name != "windows":
            return front  # launching made an empty note already
        before = list(self.notes)
        if self.theme_name == "windows":
            host = (
                front
                if front is not None and front.app is self and not front.is_dialog
                else self.list_window()
            )
            if host is None:
                yield from self._launch(d)
                host = self.list_window()
            yield from d.focus(host)
            yield d.click(host, "list.new" if host.data.get("list") else "note.new")
        else:
            anchor = self.note_windows()
            if not anchor:
                yield from self._launch(d)
                anchor = self.note_windows()
            win = anchor[-1]
            if not win.data["note"]["text"]:
                yield from d.focus(win)
                return win
            if self.theme_name == "macos":
                yield from d.menu(win, "File", "New Note")
            else:
                yield from d.focus(win)
                yield from self._right_click(d, win, "New")
        note = next((n for n in self.notes if not any(n is b for b in before)), None)
        win = self.window_of(note) if note is not None else None
        if win is None:
            raise OracleError("no new note")
        return win

    def _write_new(self, d: Driver, text: str) -> Iterator[Action]:
        done = next((n for n in self.notes if text and n["text"] == text), None)
        if done is not None:  # written by an earlier plan (before a replan)
            return (yield from self._note(d, done))
        win = yield from self._new(d)
        if text:
            yield d.type(text)
        return win

    def _append(self, d: Driver, win: Window, line: str) -> Iterator[Action]:
        yield d.click(win, "note.text")
        yield d.keys("mod", "down") if self.theme_name == "macos" else d.keys("ctrl", "end")
        yield d.type("\n" + line)

    def _color(self, d: Driver, win: Window, color: str, skip: bool) -> Iterator[Action]:
        label = color.title()
        look = self.theme_name
        if look == "macos":
            if skip:
                yield from d.focus(win)
                yield d.click_at(
                    *first_of(
                        (r for t, r in self.desktop.top_menu_titles() if t == "Color"),
                        "Color menu",
                    ).center
                )
                yield d.keys("escape")
            else:
                yield from d.menu(win, "Color", label)
        elif look == "windows":
            yield d.click(win, "note.menu")
            if skip:
                yield d.keys("escape")
            else:
                yield from self._pick(d, label)
        else:
            yield from self._right_click(d, win, "Properties…")
            dlg = d.dialog(win)
            yield from d.choose(dlg, "props.color", label)
            yield d.click(dlg, "form.cancel" if skip else "form.ok")

    def _delete(self, d: Driver, win: Window, skip: bool) -> Iterator[Action]:
        look = self.theme_name
        if look == "macos":
            yield from d.menu(win, "File", "Close")
            keep, drop = "confirm.cancel", "confirm.dont_save"
        elif look == "windows":
            yield d.click(win, "note.menu")
            yield from self._pick(d, "Delete note")
            keep, drop = "confirm.keep", "confirm.delete"
        else:
            yield from self._right_click(d, win, "Delete")
            keep, drop = "confirm.cancel", "confirm.delete"
        dlg = self.desktop.dialog_of(win)
        if dlg is not None:
            yield d.click(dlg, keep if skip else drop)

    # -- one solver per template: (driver, params, skip the commit?, wrong place?)

    def _typed_note(self, d: Driver, text: str, skip: bool, wrong: bool) -> Iterator[Action]:
        """The text on a new note; wrong: on an existing note; skip: the note left empty."""
        other = self.other_note(text) if wrong else None
        if other is not None:
            win = yield from self._note(d, other)
            yield from self._append(d, win, text)
            return
        yield from self._write_new(d, "" if skip else text)

    def _o_new_note(
        self, d: Driver, p: dict[str, Any], skip: bool, wrong: bool
    ) -> Iterator[Action]:
        yield from self._typed_note(d, p["note"], skip, wrong)

    def _o_phone_number_note(
        self, d: Driver, p: dict[str, Any], skip: bool, wrong: bool
    ) -> Iterator[Action]:
        person = p["person"]
        yield from self._typed_note(d, f"{person['first']}: {person['phone']}", skip, wrong)

    def _o_appointment_note(
        self, d: Driver, p: dict[str, Any], skip: bool, wrong: bool
    ) -> Iterator[Action]:
        text = f"{p['what']}: {p['date']['weekday']}, {p['date']['text']}, {p['time']['text']}"
        yield from self._typed_note(d, text, skip, wrong)

    def _o_new_colored_note(
        self, d: Driver, p: dict[str, Any], skip: bool, wrong: bool
    ) -> Iterator[Action]:
        other = self.other_note(p["note"])
        win = yield from self._write_new(d, p["note"])
        if wrong and other is not None:  # the colour put on another note
            win = yield from self._note(d, other)
        yield from self._color(d, win, p["color"], skip)

    def _o_recolor_note(
        self, d: Driver, p: dict[str, Any], skip: bool, wrong: bool
    ) -> Iterator[Action]:
        note = self.find(p["note"])
        if wrong:
            note = self.other_note(p["note"]) or note
        win = yield from self._note(d, note)
        yield from self._color(d, win, p["color"], skip)

    def _o_recolor_all(
        self, d: Driver, p: dict[str, Any], skip: bool, wrong: bool
    ) -> Iterator[Action]:
        todo = [n for n in self.notes if n["color"] != p["color"]]
        if skip:
            todo = todo[:-1]  # stopped one note short
        elif wrong:
            todo = todo[1:]  # missed the first note
        for note in todo:
            win = yield from self._note(d, note)
            yield from self._color(d, win, p["color"], False)

    def _o_edit_text(
        self, d: Driver, p: dict[str, Any], skip: bool, wrong: bool
    ) -> Iterator[Action]:
        edit = p["edit"]
        if wrong:  # a new note with the new text, the old one left as it was
            yield from self._write_new(d, edit["after"])
            return
        win = yield from self._note(d, self.find(edit["before"]))
        yield d.click(win, "note.text")
        yield d.keys("mod", "a")
        if not skip:
            yield d.type(edit["after"])

    def _o_append_line(
        self, d: Driver, p: dict[str, Any], skip: bool, wrong: bool
    ) -> Iterator[Action]:
        if wrong:
            yield from self._write_new(d, p["line"])
            return
        win = yield from self._note(d, self.find(p["note"]))
        if skip:
            yield d.click(win, "note.text")
            return
        yield from self._append(d, win, p["line"])

    def _o_delete_note(
        self, d: Driver, p: dict[str, Any], skip: bool, wrong: bool
    ) -> Iterator[Action]:
        win = yield from self._note(d, self.find(p["other"] if wrong else p["note"]))
        yield from self._delete(d, win, skip)

    def _o_checklist_note(
        self, d: Driver, p: dict[str, Any], skip: bool, wrong: bool
    ) -> Iterator[Action]:
        items = list(p["items"])
        if wrong:  # three notes of one line each
            for item in items:
                yield from self._write_new(d, item)
            return
        yield from self._write_new(d, "\n".join(items[:2] if skip else items))

    def _o_two_notes(
        self, d: Driver, p: dict[str, Any], skip: bool, wrong: bool
    ) -> Iterator[Action]:
        if wrong:  # both lines on one note
            yield from self._write_new(d, f"{p['first']}\n{p['second']}")
            return
        yield from self._write_new(d, p["first"])
        if not skip:
            yield from self._write_new(d, p["second"])

    def _o_merge_notes(
        self, d: Driver, p: dict[str, Any], skip: bool, wrong: bool
    ) -> Iterator[Action]:
        keep, drop = (p["second"], p["first"]) if wrong else (p["first"], p["second"])
        win = yield from self._note(d, self.find(keep))
        yield from self._append(d, win, drop)
        win = yield from self._note(d, self.find(drop))
        yield from self._delete(d, win, skip)

    def _o_delete_marked(
        self, d: Driver, p: dict[str, Any], skip: bool, wrong: bool
    ) -> Iterator[Action]:
        marked = [n for n in self.notes if n["text"].startswith(p["marker"])]
        if skip:
            marked = marked[:1]
        elif wrong:  # the kept note deleted in place of the second marked one
            marked = marked[:1] + [self.find(p["keep"])]
        for note in marked:
            win = yield from self._note(d, note)
            yield from self._delete(d, win, False)

    def _o_remove_line(
        self, d: Driver, p: dict[str, Any], skip: bool, wrong: bool
    ) -> Iterator[Action]:
        items = p["items"]
        win = yield from self._note(d, self.find("\n".join(items)))
        yield d.click(win, "note.text")
        yield d.keys("mod", "up") if self.theme_name == "macos" else d.keys("ctrl", "home")
        if not wrong:  # wrong: the first line instead of the second
            yield d.keys("down")
        yield d.keys("shift", "down")
        if not skip:
            yield d.keys("backspace")

    def _o_save_as_text_file(
        self, d: Driver, p: dict[str, Any], skip: bool, wrong: bool
    ) -> Iterator[Action]:
        folder = "Documents" if wrong else "Desktop"
        win = yield from self._note(d, self.find(p["note"]))
        if self.theme_name == "macos":
            yield from d.menu(win, "File", "Export Text…")
            host = win
        else:  # copy the text into a new text-editor document
            yield d.click(win, "note.text")
            yield d.keys("mod", "a")
            yield d.keys("mod", "c")
            yield from self._editor(d)
            yield d.keys("mod", "n")
            host = d.desk.focused_window
            yield d.click(host, "editor.text")
            yield d.keys("mod", "v")
            yield d.keys("mod", "shift", "s")
        dlg = d.dialog(host)
        yield from d.set_field(dlg, "save.name", p["file"])
        if dlg.data.get("folder") != folder:
            yield from d.choose(dlg, "save.folder", folder)
        yield d.click(dlg, "save.cancel" if skip else "save.ok")

    def _o_note_from_file(
        self, d: Driver, p: dict[str, Any], skip: bool, wrong: bool
    ) -> Iterator[Action]:
        name = p["file"]
        if self.theme_name == "macos":
            if not self.note_windows():
                yield from self._launch(d)
            win = self.note_windows()[-1]
            yield from d.menu(win, "File", "Import Text…")
            dlg = d.dialog(win)
            if dlg.data.get("folder") != "Documents":
                yield from d.choose(dlg, "open.folder", "Documents")
            if skip or wrong:
                yield from d.select_row(dlg, "open.files", name)
                yield d.click(dlg, "open.cancel")
            else:
                yield from d.select_row(dlg, "open.files", name, kind="double_click")
            return
        # open the file in the text editor, copy it, paste it on a new note
        editor = yield from self._editor(d)
        yield d.keys("mod", "o")
        dlg = d.dialog(editor)
        if dlg.data.get("folder") != "Documents":
            yield from d.choose(dlg, "open.folder", "Documents")
        yield from d.select_row(dlg, "open.files", name, kind="double_click")
        doc = d.desk.focused_window
        yield d.click(doc, "editor.text")
        yield d.keys("mod", "a")
        yield d.keys("mod", "c")
        win = yield from self._new(d)
        yield from d.focus(win)
        if not (skip or wrong):
            yield d.keys("mod", "v")
