"""The forms of the file manager's dialogs: the one-field form of Rename and New Folder
(Files), Create Archive and Go to Folder; Tags; Get Info (Open with, Change All…);
Properties; the app chooser (Open With / Select an app); and the questions before
deleting for good or emptying the Trash. The app opens them
(``FileManagerApp.info_dialog`` …) with what they show."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.file_manager.data import ARCHIVE_FORMATS, TRASH, app_label, ext_of
from cua_bench.envs.sim.apps.file_manager.files import Files
from cua_bench.envs.sim.apps.file_manager.labels import location_label
from cua_bench.envs.sim.apps.file_manager.views.commands import FileManagerCommands
from cua_bench.envs.sim.apps.file_manager.widgets import TAG_COLORS, Entry, IconView
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import (
    Button,
    Checkbox,
    Dropdown,
    Label,
    ListView,
    Panel,
    Row,
    Tabs,
    TextField,
    Toggle,
    Widget,
)
from cua_bench.envs.sim.window import Window


def field_dialog(
    win: Window,
    title: str,
    label: str,
    value: str,
    select_to: int,
    ok_label: str,
    on_ok: Callable[[str], None],
    extra: Callable[[Window, Rect], list[Widget]] | None = None,
    values: dict[str, Any] | None = None,
) -> Window:
    """A small form: one text field (its leading part selected) and an OK button."""

    def build(dlg: Window, c: Rect) -> list[Widget]:
        v = dlg.data["values"]
        widgets: list[Widget] = [
            Label("fm.dialog.label", Rect(20, c.y + 14, c.w - 40, 22), label),
            TextField(
                "fm.dialog.name",
                Rect(20, c.y + 40, c.w - 40, 28),
                v["name"],
                lambda t: v.__setitem__("name", t),
                on_submit=lambda: dlg.data["submit"](),
            ),
        ]
        return widgets + (extra(dlg, c) if extra else [])

    dlg = dialogs.form_dialog(
        win,
        title,
        (420, 200 if extra else 170),
        build,
        lambda v: on_ok(v["name"]) if v["name"].strip() else None,
        {"name": value, **(values or {})},
        ok_label=ok_label,
    )
    dlg.focus_id = "fm.dialog.name"
    dlg.ui["fm.dialog.name"] = {"caret": select_to, "anchor": 0}
    return dlg


def archive_format(dlg: Window, c: Rect) -> list[Widget]:
    """Create Archive's format picker, under the name field."""
    v = dlg.data["values"]
    return [
        Dropdown(
            "fm.dialog.format",
            Rect(20, c.y + 80, 140, 28),
            [label for label, _ in ARCHIVE_FORMATS],
            v["format"],
            lambda f: v.__setitem__("format", f),
        )
    ]


def tags_form(dlg: Window, c: Rect, name: str) -> list[Widget]:
    """The Tags dialog: a checkbox per colour for the item called ``name``."""
    chosen = dlg.data["values"]["tags"]
    out: list[Widget] = [Label("fm.tags.file", Rect(24, c.y + 10, c.w - 48, 22), name, bold=True)]
    for i, colour in enumerate(TAG_COLORS):

        def flip(on: bool, colour: str = colour) -> None:
            if on and colour not in chosen:
                chosen.append(colour)
            elif not on and colour in chosen:
                chosen.remove(colour)

        out.append(
            Checkbox(
                f"fm.tags.{colour}",
                Rect(24, c.y + 40 + 30 * i, 200, 26),
                colour,
                colour in chosen,
                flip,
            )
        )
    return out


def info_view(cmd: FileManagerCommands, dlg: Window, key: str, e: Entry) -> Widget:
    """Finder's Get Info: kind, size, where, tags and Open with (Change All…)."""
    look = cmd.theme_name
    c = dlg.content()
    d = dlg.data
    d["cancel"] = lambda: dialogs.close_dialog(dlg)
    rows = [
        ("Kind:", e.kind),
        ("Size:", e.size if not e.is_dir else "--"),
        ("Where:", location_label(paths.parent(key), look)),
        ("Modified:", e.date),
        ("Tags:", ", ".join(cmd.files.tags_of(key)) or "None"),
    ]
    widgets: list[Widget] = [
        IconView("fm.info.icon", Rect(20, c.y + 14, 40, 48), e, look),
        Label("fm.info.name", Rect(74, c.y + 18, c.w - 90, 22), e.name, bold=True),
        Label(
            "fm.info.summary",
            Rect(74, c.y + 40, c.w - 90, 20),
            e.size or "--",
            color=dlg.theme.color("muted"),
        ),
    ]
    y = c.y + 76
    for i, (k, v) in enumerate(rows):
        widgets.append(Label(f"fm.info.k{i}", Rect(20, y, 80, 22), k, bold=True))
        widgets.append(Label(f"fm.info.v{i}", Rect(104, y, c.w - 120, 22), v))
        y += 24
    if not e.is_dir:
        choices = cmd.files.app_choices(key)
        names = [app_label(a, look) for a in choices]
        widgets += [
            Label(
                "fm.info.open_with_label",
                Rect(20, y + 14, 200, 22),
                "Open with:",
                bold=True,
            ),
            Dropdown(
                "fm.info.open_with",
                Rect(20, y + 40, c.w - 40, 28),
                names,
                app_label(d["app"], look),
                lambda n: cmd.info_choose(dlg, key, choices[names.index(n)]),
            ),
            Label(
                "fm.info.hint",
                Rect(20, y + 74, c.w - 40, 22),
                "Use this application to open all documents like this one.",
                size=12,
            ),
            Button(
                "fm.info.change_all",
                Rect(c.w - 140, y + 102, 120, 28),
                "Change All…",
                lambda: cmd.confirm_change_all(dlg, key),
            ),
        ]
    return Panel("fm.info", c, widgets)


def properties_view(
    cmd: FileManagerCommands, dlg: Window, key: str, e: Entry, apply: Callable[[Window], None]
) -> Widget:
    """File Explorer's / Files' Properties (General tab; Opens with: Change…)."""
    look = cmd.theme_name
    ext = ext_of(key)
    c = dlg.content()
    d = dlg.data

    def close(commit: bool) -> None:
        if commit:
            apply(dlg)
        dialogs.close_dialog(dlg)

    d["cancel"] = lambda: close(False)
    d["submit"] = lambda: close(True)
    widgets: list[Widget] = []
    y = c.y + 10
    if look == "windows":
        widgets.append(
            Tabs(
                "fm.props.tabs",
                Rect(12, y, c.w - 24, 28),
                ["General", "Security", "Details", "Previous Versions"],
                d["tab"],
                lambda t: (d.__setitem__("tab", t), dlg.invalidate()),
            )
        )
        y += 40
    if d["tab"] == "General":
        kind = e.kind + (f" (.{ext})" if ext and look == "windows" else "")
        rows = [("Type of file:" if look == "windows" else "Type:", kind)]
        widgets += [
            IconView("fm.props.icon", Rect(20, y, 32, 38), e, look),
            Label("fm.props.name", Rect(70, y + 8, c.w - 90, 24), e.name, bold=True),
        ]
        y += 52
        if not e.is_dir and look == "windows":
            widgets += [
                Label("fm.props.opens_label", Rect(20, y + 30, 110, 24), "Opens with:"),
                Label("fm.props.opens", Rect(134, y + 30, 190, 24), app_label(d["app"], look)),
                Button(
                    "fm.props.change",
                    Rect(c.w - 116, y + 28, 96, 28),
                    "Change…",
                    lambda: cmd.chooser_dialog(dlg, key, for_properties=True),
                ),
            ]
        for i, (k, v) in enumerate(rows):
            widgets.append(Label(f"fm.props.k{i}", Rect(20, y, 110, 24), k))
            widgets.append(Label(f"fm.props.v{i}", Rect(134, y, c.w - 150, 24), v))
        y += 66
        for i, (k, v) in enumerate(
            [
                ("Location:", location_label(paths.parent(key), look)),
                ("Size:", e.size or "--"),
                ("Modified:", e.date),
            ]
        ):
            widgets.append(Label(f"fm.props.l{i}", Rect(20, y, 110, 24), k))
            widgets.append(Label(f"fm.props.w{i}", Rect(134, y, c.w - 150, 24), v))
            y += 26
        if look == "windows":
            widgets += [
                Label("fm.props.attrs", Rect(20, y + 8, 110, 24), "Attributes:"),
                Checkbox(
                    "fm.props.readonly",
                    Rect(134, y + 8, 110, 24),
                    "Read-only",
                    d["readonly"],
                    lambda v: (d.__setitem__("readonly", v), dlg.invalidate()),
                ),
                Checkbox(
                    "fm.props.hidden",
                    Rect(250, y + 8, 100, 24),
                    "Hidden",
                    d["hidden"],
                    lambda v: (d.__setitem__("hidden", v), dlg.invalidate()),
                ),
            ]
    else:
        widgets.append(
            Label(
                "fm.props.other",
                Rect(20, y, c.w - 40, 24),
                f"{d['tab']}: nothing to change here.",
                color=dlg.theme.color("muted"),
            )
        )
    bottom = c.bottom - 44
    if look == "windows":
        widgets += [
            Button(
                "fm.props.ok",
                Rect(c.w - 316, bottom, 96, 30),
                "OK",
                lambda: close(True),
                primary=True,
            ),
            Button(
                "fm.props.cancel",
                Rect(c.w - 212, bottom, 96, 30),
                "Cancel",
                lambda: close(False),
            ),
            Button(
                "fm.props.apply",
                Rect(c.w - 108, bottom, 90, 30),
                "Apply",
                lambda: (apply(dlg), dlg.invalidate()),
                enabled=not e.is_dir and d["app"] != cmd.files.defaults.get(ext),
            ),
        ]
    else:
        widgets.append(
            Button(
                "fm.props.close",
                Rect(c.w - 116, bottom, 96, 30),
                "Close",
                lambda: close(False),
            )
        )
    return Panel("fm.props", c, widgets)


def chooser_view(
    cmd: FileManagerCommands,
    dlg: Window,
    parent: Window,
    key: str,
    choices: list[str],
    for_properties: bool,
) -> Widget:
    """Pick an app: File Explorer's 'Select an app' and GNOME's Open With dialog."""
    look = cmd.theme_name
    ext = ext_of(key)
    c = dlg.content()
    d = dlg.data
    d["cancel"] = lambda: dialogs.close_dialog(dlg)
    rows = [Row(a, [app_label(a, look)]) for a in choices]

    def finish(always: bool) -> None:
        app_id = d["selected"]
        if not app_id:
            return
        dialogs.close_dialog(dlg)
        if for_properties:
            parent.data["app"] = app_id
            parent.invalidate()
            return
        if always:
            cmd.files.set_default_app(ext, app_id)
        cmd.open_file(key, app_id)

    title = (
        f"Select an app to open .{ext} files"
        if look == "windows"
        else f"Choose an app to open “{paths.name(key)}”"
    )
    widgets: list[Widget] = [
        Label("fm.chooser.title", Rect(20, c.y + 12, c.w - 40, 24), title, bold=True),
        ListView(
            "fm.chooser.apps",
            Rect(20, c.y + 44, c.w - 40, c.h - 140),
            rows,
            selected=d["selected"],
            on_select=lambda a: (d.__setitem__("selected", a), dlg.invalidate()),
            on_activate=lambda a: (d.__setitem__("selected", a), finish(d["always"])),
            row_height=30,
        ),
    ]
    bottom = c.bottom - 44
    if look == "linux":
        widgets += [
            Toggle(
                "fm.chooser.always",
                Rect(20, bottom - 44, c.w - 40, 30),
                "Always use for this file type",
                d["always"],
                lambda v: (d.__setitem__("always", v), dlg.invalidate()),
            ),
            Button(
                "fm.chooser.cancel",
                Rect(c.w - 220, bottom, 96, 30),
                "Cancel",
                lambda: dialogs.close_dialog(dlg),
            ),
            Button(
                "fm.chooser.open",
                Rect(c.w - 116, bottom, 96, 30),
                "Open",
                lambda: finish(d["always"]),
                primary=True,
            ),
        ]
    elif for_properties:
        widgets += [
            Button(
                "fm.chooser.cancel",
                Rect(c.w - 220, bottom, 96, 30),
                "Cancel",
                lambda: dialogs.close_dialog(dlg),
            ),
            Button(
                "fm.chooser.ok",
                Rect(c.w - 116, bottom, 96, 30),
                "OK",
                lambda: finish(False),
                primary=True,
            ),
        ]
    else:
        widgets += [
            Button(
                "fm.chooser.always",
                Rect(c.w - 236, bottom, 104, 30),
                "Always",
                lambda: finish(True),
                primary=True,
            ),
            Button(
                "fm.chooser.once",
                Rect(c.w - 124, bottom, 104, 30),
                "Just once",
                lambda: finish(False),
            ),
        ]
    return Panel("fm.chooser", c, widgets)


def confirm_delete(win: Window, key: str, files: Files) -> None:
    """Delete Immediately… / Shift+Delete / Delete From Trash: are you sure?"""
    look = win.theme.name
    name = paths.name(key) if not key.startswith(TRASH) else key[len(TRASH) :]
    if look == "macos":
        message = (
            f"Are you sure you want to delete “{name}”? This item will be deleted immediately."
        )
        buttons = [("cancel", "Cancel", None, False), ("delete", "Delete", None, True)]
    elif look == "windows":
        what = "folder" if files.is_dir(key) else "file"
        message = f"Are you sure you want to permanently delete this {what}?"
        buttons = [("yes", "Yes", None, True), ("no", "No", None, False)]
    else:
        message = f"Are you sure you want to permanently delete “{name}”?"
        buttons = [("cancel", "Cancel", None, False), ("delete", "Delete", None, True)]
    buttons = [
        (
            bid,
            label,
            (lambda: files.delete_now(key)) if bid in ("delete", "yes") else None,
            p,
        )
        for bid, label, _, p in buttons
    ]
    dialogs.confirm_dialog(win, message, buttons)


def confirm_empty_trash(win: Window, files: Files) -> None:
    """Empty Trash / Empty Recycle Bin: are you sure?"""
    look = win.theme.name
    n = len(files.fs.trash)
    if look == "macos":
        message = "Are you sure you want to permanently erase the items in the Trash?"
        buttons = [
            ("cancel", "Cancel", None, False),
            ("empty", "Empty Trash", files.empty_trash, True),
        ]
    elif look == "windows":
        message = f"Are you sure you want to permanently delete these {n} items?"
        buttons = [("yes", "Yes", files.empty_trash, True), ("no", "No", None, False)]
    else:
        message = "Empty all items from Trash? All items will be permanently deleted."
        buttons = [
            ("cancel", "Cancel", None, False),
            ("empty", "Empty Trash", files.empty_trash, True),
        ]
    dialogs.confirm_dialog(win, message, buttons)
