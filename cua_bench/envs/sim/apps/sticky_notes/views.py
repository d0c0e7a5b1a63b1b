"""What the sticky notes draw from state: a note's window (with Sticky Notes' toolbar),
Stickies' menu bar, Sticky Notes' "…" menu and notes list, Xpad's right-click menu and
the form of its Properties dialog.

Views see the app through :class:`NoteCommands`, what a menu item, button or key does,
so this module imports nothing of ``app.py``.
"""

from __future__ import annotations

from collections.abc import Callable
from functools import partial
from typing import Any, Protocol

from cua_bench.envs.sim.apps.sticky_notes.data import COLORS, MENU_ORDER
from cua_bench.envs.sim.apps.sticky_notes.widgets import NoteText
from cua_bench.envs.sim.geometry import Rect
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


class NoteCommands(Protocol):
    """What the notes' menus and buttons do (``StickyNotesApp`` is the one implementation)."""

    @property
    def theme_name(self) -> str: ...
    @property
    def notes(self) -> list[dict[str, Any]]: ...

    def new_note(self, text: str = "") -> Window: ...
    def request_close(self, win: Window) -> None: ...
    def import_dialog(self, win: Window) -> None: ...
    def export_dialog(self, win: Window, then: Callable[[], None] | None = None) -> None: ...
    def properties_dialog(self, win: Window) -> None: ...
    def confirm_delete(self, win: Window) -> None: ...
    def set_color(self, note: dict[str, Any], color: str) -> None: ...
    def hide(self, note: dict[str, Any]) -> None: ...
    def show(self, note: dict[str, Any]) -> None: ...
    def delete(self, note: dict[str, Any]) -> None: ...
    def open_list(self) -> Window: ...


def menus(cmd: NoteCommands, win: Window) -> list[Menu]:
    """Stickies' File and Color menus of a note window (the other looks have none)."""
    if win.is_dialog or cmd.theme_name != "macos" or "note" not in win.data:
        return []
    note = win.data["note"]
    file_menu = Menu(
        "File",
        [
            MenuItem("New Note", action=cmd.new_note, shortcut=("mod", "n")),
            MenuItem("Close", action=lambda: cmd.request_close(win), shortcut=("mod", "w")),
            MenuItem("Import Text…", action=lambda: cmd.import_dialog(win), separator_before=True),
            MenuItem("Export Text…", action=lambda: cmd.export_dialog(win)),
        ],
    )
    colors = Menu(
        "Color",
        [
            MenuItem(
                c.title(),
                action=lambda c=c: cmd.set_color(note, c),
                checked=note["color"] == c,
            )
            for c in MENU_ORDER["macos"]
        ],
    )
    return [file_menu, colors]


def note_window(cmd: NoteCommands, win: Window) -> Widget:
    """A note's window: its text in its colour (Sticky Notes: a + and … toolbar on top)."""
    note = win.data["note"]
    c = win.content()
    body, header = COLORS.get(note.get("color"), COLORS["yellow"])
    keys: dict[str, Callable[[], None]] = {"n": cmd.new_note}
    children: list[Widget] = []
    top = c.y
    if cmd.theme_name == "windows":  # the note's own toolbar: + and …
        keys["d"] = lambda: cmd.confirm_delete(win)
        bar = Rect(c.x, c.y, c.w, 30)
        children.append(
            Panel(
                "note.toolbar",
                bar,
                [
                    Button("note.new", Rect(bar.x + 4, bar.y + 2, 30, 26), "+", cmd.new_note),
                    Button(
                        "note.menu",
                        Rect(bar.right - 34, bar.y + 2, 30, 26),
                        "…",
                        lambda: note_menu(cmd, win),
                    ),
                ],
                color=header,
            )
        )
        top += 30

    def changed(text: str) -> None:
        note["text"] = text

    context = partial(pad_menu, cmd) if cmd.theme_name == "linux" else None
    children.append(
        NoteText(
            "note.text",
            Rect(c.x, top, c.w, c.bottom - top),
            note["text"],
            changed,
            tint=body,
            keys=keys,
            context=context,
            placeholder="Take a note…" if cmd.theme_name == "windows" else "",
        )
    )
    if win.focus_id is None:
        win.focus_id = "note.text"
    return Panel("note", c, children, color=body)


def note_menu(cmd: NoteCommands, win: Window) -> None:
    """Sticky Notes' "…" menu: the colours, the notes list, delete."""
    note = win.data["note"]
    items = [
        MenuItem(
            c.title(),
            action=lambda c=c: cmd.set_color(note, c),
            checked=note["color"] == c,
            id=f"color.{c}",
        )
        for c in MENU_ORDER["windows"]
    ]
    items.append(MenuItem("Notes list", action=cmd.open_list, separator_before=True))
    items.append(MenuItem("Delete note", action=lambda: cmd.confirm_delete(win)))
    btn = win.widget("note.menu")
    r = btn.rect if btn is not None else Rect(win.rect.w - 34, 0, 30, 30)
    win.desktop.open_popup(
        items,
        win.to_screen(Rect(r.right - 180, r.bottom, 0, 0)),
        owner=win,
        popup_id="menu:note",
    )


def pad_menu(cmd: NoteCommands, field: NoteText, win: Window) -> list[MenuItem]:
    """Xpad's right-click menu."""
    note = win.data["note"]
    return [
        MenuItem("New", action=cmd.new_note),
        MenuItem(
            "Copy",
            action=lambda: field.on_key("c", frozenset({"mod"}), win),
            separator_before=True,
        ),
        MenuItem("Paste", action=lambda: field.on_key("v", frozenset({"mod"}), win)),
        MenuItem("Properties…", action=lambda: cmd.properties_dialog(win), separator_before=True),
        MenuItem("Close", action=lambda: cmd.hide(note), separator_before=True),
        MenuItem("Delete", action=lambda: cmd.confirm_delete(win)),
    ]


def list_rows(notes: list[dict[str, Any]], query: str) -> list[Row]:
    rows = []
    for i, note in enumerate(notes):
        first = note["text"].split("\n", 1)[0] or "(empty note)"
        if query.lower() in note["text"].lower():
            rows.append(
                Row(f"n{i}", [first, note["color"].title()], muted=not note.get("open", True))
            )
    return rows


def notes_list(cmd: NoteCommands, win: Window) -> Widget:
    """Sticky Notes' notes list window: search, a + button, every note (hidden ones muted)."""
    c = win.content()
    query = win.data.get("search", "")

    def open_row(key: str) -> None:
        cmd.show(cmd.notes[int(key[1:])])

    def context(key: str) -> list[MenuItem]:
        note = cmd.notes[int(key[1:])]
        return [
            MenuItem("Open note", action=lambda: cmd.show(note)),
            MenuItem("Delete note", action=lambda: cmd.delete(note)),
        ]

    return Panel(
        "list",
        c,
        [
            Label("list.title", Rect(16, c.y + 10, 200, 28), "Sticky Notes", bold=True, size=16),
            Button("list.new", Rect(c.w - 46, c.y + 10, 30, 28), "+", cmd.new_note),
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
                list_rows(cmd.notes, query),
                on_activate=open_row,
                context=context,
                columns=[("Note", 200), ("Color", 80)],
                row_height=30,
                empty_text="No notes yet.",
            ),
        ],
    )


def properties_form(dlg: Window, c: Rect) -> list[Widget]:
    """Xpad's Pad Properties dialog: the background colour, editing ``dlg.data["values"]``."""
    order = MENU_ORDER["linux"]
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
