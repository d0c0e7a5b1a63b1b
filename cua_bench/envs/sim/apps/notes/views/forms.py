"""The Notes dialogs' forms, built from the dialog's values: a folder's name, OneNote's
Move or Copy Pages and Export, and Find and Replace. What a button does comes in as a
callback."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.notes.data import EXPORT_FORMATS
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import (
    Button,
    Dropdown,
    Label,
    ListView,
    Panel,
    Row,
    TextField,
    Widget,
)
from cua_bench.envs.sim.window import Window


def name_form(dlg: Window, c: Rect, label: str) -> list[Widget]:
    """The name field of New Folder / Section / Notebook and Rename, under ``label``."""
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


def move_form(
    dlg: Window,
    note: dict[str, Any],
    folders: list[str],
    on_move: Callable[[str, bool], None],
) -> Widget:
    """OneNote's Move or Copy Pages: pick a section (of ``folders``), then Move or Copy."""
    c = dlg.content()
    d = dlg.data

    def done(copy: bool) -> None:
        dialogs.close_dialog(dlg)
        if d.get("target"):
            on_move(d["target"], copy)

    def cancel() -> None:
        dialogs.close_dialog(dlg)

    d["cancel"] = cancel
    rows = [Row(n, [n]) for n in folders]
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


def replace_form(dlg: Window, c: Rect, on_replace: Callable[[str, str], None]) -> list[Widget]:
    """Find and Replace: Replace (the first one, ``on_replace``) beside Replace All."""
    v = dlg.data["values"]

    def replace_one() -> None:
        dialogs.close_dialog(dlg)
        on_replace(v["find"], v["with"])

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
        Button("replace.one", Rect(c.w - 324, c.bottom - 44, 96, 30), "Replace", replace_one),
    ]


def export_form(dlg: Window, c: Rect) -> list[Widget]:
    """OneNote's Export: what (Page, Section) and the format."""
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
