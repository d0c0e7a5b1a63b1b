"""The main window of Notes / OneNote / Gnote, built from state: the toolbar and search,
the folders (sections, notebooks) on the left, the notes of the folder or the search in
the middle, and the note on the right (OneNote: a page with a title field).

Views see the app through :class:`NotesCommands`, what they read of it and what a click,
a field or a drop does, so this module imports nothing of ``app.py``.
"""

from __future__ import annotations

from typing import Any, Protocol

from cua_bench.envs.sim.apps.notes.data import ALL, DELETED
from cua_bench.envs.sim.apps.notes.views.menus import (
    MenuCommands,
    folder_context,
    folder_items,
    note_context,
)
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import (
    Button,
    Label,
    ListView,
    MenuItem,
    Panel,
    Row,
    TextField,
    Widget,
)
from cua_bench.envs.sim.window import Window


class NotesCommands(MenuCommands, Protocol):
    """What the main window reads and does (``NotesApp`` is the one implementation)."""

    @property
    def deleted(self) -> list[dict[str, Any]]: ...
    def key_of(self, note: dict[str, Any]) -> str: ...
    def listed(self, win: Window) -> list[dict[str, Any]]: ...
    def open_folder(self, win: Window, folder: str) -> None: ...
    def select(self, win: Window, note: dict[str, Any] | None) -> None: ...
    def edit_text(self, win: Window, note: dict[str, Any], text: str) -> None: ...
    def editor_text(self, win: Window, note: dict[str, Any]) -> str: ...
    def popup_below(self, win: Window, r: Rect, items: list[MenuItem], name: str) -> None: ...


def window(app: NotesCommands, win: Window) -> Widget:
    """The main window: toolbar (Notes, Gnote), folders, the notes column, the note."""
    c = win.content()
    theme = app.theme_name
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
                _toolbar(app, win, Rect(c.x, c.y, c.w, top)),
                color=win.theme.color("sidebar"),
            )
        )
    children += [
        Panel("notes.sidebar", side, _sidebar(app, win, side), color=win.theme.color("sidebar")),
        Panel("notes.rule1", Rect(side.right, side.y, 1, side.h), color=line),
        Panel("notes.middle", middle, _note_column(app, win, middle)),
        Panel("notes.rule2", Rect(middle.right, middle.y, 1, middle.h), color=line),
        Panel("notes.page", editor, _editor(app, win, editor)),
    ]
    return Panel("notes", c, children)


def _toolbar(app: NotesCommands, win: Window, r: Rect) -> list[Widget]:
    out: list[Widget] = []
    if app.theme_name == "macos":
        note = win.data.get("selected")
        out.append(
            Button(
                "notes.delete",
                Rect(r.x + 196, r.y + 8, 70, 28),
                "Delete",
                lambda: app.delete_note(win, note),
                enabled=app.has(note),
            )
        )
        out.append(
            Button(
                "notes.new",
                Rect(r.x + 274, r.y + 8, 90, 28),
                "New Note",
                lambda: app.new_note(win),
            )
        )
    else:
        out.append(
            Button("notes.new", Rect(r.x + 10, r.y + 8, 60, 28), "New", lambda: app.new_note(win))
        )
    out.append(_search(app, win, Rect(r.right - 250, r.y + 8, 240, 28)))
    return out


def _search(app: NotesCommands, win: Window, r: Rect) -> Widget:
    def changed(text: str) -> None:
        win.data["query"] = text

    placeholder = {"macos": "Search", "windows": "Search (Ctrl+E)", "linux": "Search notes"}[
        app.theme_name
    ]
    return TextField("notes.search", r, win.data.get("query", ""), changed, placeholder=placeholder)


def _sidebar(app: NotesCommands, win: Window, r: Rect) -> list[Widget]:
    theme = app.theme_name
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
    rows += [Row(n, [n]) for n in app.folder_names()]
    if theme == "macos" and app.deleted:
        rows.append(Row(DELETED, ["Recently Deleted"], muted=True))

    def drop(payload: Any, key: str | None) -> bool:
        if not (isinstance(payload, tuple) and payload[:2] == ("row", "notes.list")) or key in (
            None,
            ALL,
            DELETED,
        ):
            return False
        app.move_note(win, app.note_at(payload[2]), key)
        return True

    bottom = r.bottom - (44 if theme != "linux" else 0)
    out.append(
        ListView(
            "notes.folders",
            Rect(r.x, y, r.w, bottom - y),
            rows,
            selected=win.data.get("folder") if not win.data.get("query", "").strip() else None,
            on_select=lambda k: app.open_folder(win, k),
            context=lambda k: folder_context(app, win, k),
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
                lambda: app.new_folder_dialog(win),
            )
        )
    return out


def _note_column(app: NotesCommands, win: Window, r: Rect) -> list[Widget]:
    theme = app.theme_name
    out: list[Widget] = []
    y = r.y
    if theme == "windows":
        out.append(_search(app, win, Rect(r.x + 8, y + 8, r.w - 16, 28)))
        out.append(
            Button(
                "notes.new",
                Rect(r.x + 8, y + 44, r.w - 16, 30),
                "+ Add page",
                lambda: app.new_note(win),
            )
        )
        y += 82
    listed = app.listed(win)
    deleted = win.data.get("folder") == DELETED
    untitled = "Untitled page" if theme == "windows" else "New Note"
    rows = [
        Row(
            f"d{i}" if deleted else app.key_of(n),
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
            selected=app.key_of(sel) if app.has(sel) else None,
            on_select=lambda k: app.select(win, app.note_at(k)) if not deleted else None,
            context=(lambda k: note_context(app, win, k)) if not deleted else None,
            draggable=not deleted,
            row_height=30,
            empty_text=empty,
        )
    )
    return out


def _editor(app: NotesCommands, win: Window, r: Rect) -> list[Widget]:
    theme = app.theme_name
    note = win.data.get("selected")
    if not app.has(note):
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
        return _page(win, r, note)
    out: list[Widget] = []
    y = r.y
    if theme == "linux":  # the note's own toolbar: its notebook and Delete
        nb = Rect(r.x + 8, y + 6, 170, 28)
        out.append(
            Button(
                "notes.notebook",
                nb,
                f"Notebook: {note.get('folder')}",
                lambda: app.popup_below(win, nb, folder_items(app, win, note), "notebook"),
            )
        )
        out.append(
            Button(
                "notes.delete",
                Rect(r.right - 78, y + 6, 70, 28),
                "Delete",
                lambda: app.delete_note(win, note),
            )
        )
        y += 40
    out.append(
        TextField(
            "notes.editor",
            Rect(r.x, y, r.w, r.bottom - y),
            app.editor_text(win, note),
            lambda t: app.edit_text(win, note, t),
            multiline=True,
            wrap=True,
            size=14,
        )
    )
    return out


def _page(win: Window, r: Rect, note: dict[str, Any]) -> list[Widget]:
    """OneNote's page: a title field above the body."""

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
