"""Standard dialogs every app shares: save, open, confirm, and a generic form.

A dialog is a modal window in front of its parent; its widgets come from the dialog
object's ``view``. Dialogs keep their own field values in ``Window.data``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.desktop import Desktop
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


def open_dialog(
    parent: Window,
    title: str,
    size: tuple[int, int],
    view: Callable[[Window], Widget],
    data: dict[str, Any],
) -> Window:
    desk = parent.desktop
    w, h = size
    area = desk.work_area
    x = min(max(area.x, parent.rect.x + (parent.rect.w - w) // 2), area.right - w)
    y = min(max(area.y, parent.rect.y + 60), area.bottom - h)
    win = Window(
        desk,
        parent.app,
        desk.new_id("dialog"),
        title,
        Rect(x, y, w, h),
        modal_for=parent,
        data={**data, "view": view},
    )
    desk.add_window(win)
    return win


def close_dialog(win: Window) -> None:
    win.desktop.close_window(win)
    if win.modal_for is not None:
        win.modal_for.invalidate()


def folder_choices(desk: Desktop) -> list[str]:
    """Folders a save dialog offers: the home folders and their subfolders."""
    out = []
    for f in sorted(desk.fs.folders):
        if f == "~" or f.count("/") > 2:
            continue
        out.append(f[2:])
    return out


def save_dialog(
    parent: Window,
    *,
    name: str,
    folder: str,
    on_save: Callable[[str], None],
    on_cancel: Callable[[], None] | None = None,
) -> Window:
    """'Save As': a file name and a folder; ``on_save`` gets the full path."""
    labels = parent.theme.labels

    def view(win: Window) -> Widget:
        d = win.data
        c = win.content()
        choices = folder_choices(win.desktop)

        def save() -> None:
            fname = d["name"].strip()
            if not fname:
                return
            path = paths.join("~/" + d["folder"], fname)
            close_dialog(win)
            d["on_save"](path)

        def cancel() -> None:
            close_dialog(win)
            if d.get("on_cancel"):
                d["on_cancel"]()

        win.data["submit"], win.data["cancel"] = save, cancel
        x0, y0 = 20, c.y + 16
        return Panel(
            "save",
            c,
            [
                Label(
                    "save.name_label",
                    Rect(x0, y0, 90, 28),
                    "Save As:" if win.theme.name == "macos" else "File name:",
                ),
                TextField(
                    "save.name",
                    Rect(x0 + 100, y0, c.w - x0 - 120, 28),
                    d["name"],
                    lambda v: d.__setitem__("name", v),
                    on_submit=save,
                ),
                Label(
                    "save.folder_label",
                    Rect(x0, y0 + 44, 90, 28),
                    "Where:" if win.theme.name == "macos" else "Folder:",
                ),
                Dropdown(
                    "save.folder",
                    Rect(x0 + 100, y0 + 44, c.w - x0 - 120, 28),
                    choices,
                    d["folder"],
                    lambda v: d.__setitem__("folder", v),
                ),
                Button(
                    "save.cancel", Rect(c.w - 220, c.bottom - 44, 96, 30), labels["cancel"], cancel
                ),
                Button(
                    "save.ok",
                    Rect(c.w - 116, c.bottom - 44, 96, 30),
                    labels["save"],
                    save,
                    primary=True,
                ),
            ],
        )

    win = open_dialog(
        parent,
        "Save As",
        (520, 200),
        view,
        {"name": name, "folder": folder, "on_save": on_save, "on_cancel": on_cancel},
    )
    win.focus_id = "save.name"
    win.ui["save.name"] = {"caret": len(name), "anchor": 0}  # the name is selected, as on every OS
    return win


def open_file_dialog(
    parent: Window, *, folder: str, on_open: Callable[[str], None], extensions: tuple[str, ...] = ()
) -> Window:
    """'Open': a folder and its files; ``on_open`` gets the chosen file's path."""
    labels = parent.theme.labels

    def view(win: Window) -> Widget:
        d = win.data
        c = win.content()
        desk = win.desktop
        folder_path = "~/" + d["folder"]
        files = [(n, is_dir) for n, is_dir in desk.fs.listdir(folder_path)]
        rows = [
            Row(
                n,
                [n],
                icon="▸" if is_dir else None,
                muted=bool(extensions) and not is_dir and not n.endswith(extensions),
            )
            for n, is_dir in files
        ]

        def activate(key: str) -> None:
            p = paths.join(folder_path, key)
            if desk.fs.is_dir(p):
                d["folder"], d["selected"] = p[2:], None
                return
            close_dialog(win)
            d["on_open"](p)

        def open_selected() -> None:
            if d.get("selected"):
                activate(d["selected"])

        def cancel() -> None:
            close_dialog(win)

        win.data["submit"], win.data["cancel"] = open_selected, cancel
        return Panel(
            "open",
            c,
            [
                Dropdown(
                    "open.folder",
                    Rect(20, c.y + 14, c.w - 40, 28),
                    folder_choices(desk),
                    d["folder"],
                    lambda v: d.update(folder=v, selected=None),
                ),
                ListView(
                    "open.files",
                    Rect(20, c.y + 52, c.w - 40, c.h - 110),
                    rows,
                    selected=d.get("selected"),
                    on_select=lambda k: d.__setitem__("selected", k),
                    on_activate=activate,
                    empty_text="This folder is empty.",
                ),
                Button(
                    "open.cancel", Rect(c.w - 220, c.bottom - 44, 96, 30), labels["cancel"], cancel
                ),
                Button(
                    "open.ok",
                    Rect(c.w - 116, c.bottom - 44, 96, 30),
                    "Open",
                    open_selected,
                    primary=True,
                ),
            ],
        )

    return open_dialog(
        parent, "Open", (560, 400), view, {"folder": folder, "on_open": on_open, "selected": None}
    )


def confirm_dialog(
    parent: Window, message: str, buttons: list[tuple[str, str, Callable[[], None] | None, bool]]
) -> Window:
    """A message and buttons: (id, label, callback, primary). Every button closes it."""

    def view(win: Window) -> Widget:
        c = win.content()
        widgets: list[Widget] = [
            Label("confirm.message", Rect(20, c.y + 16, c.w - 40, 40), message)
        ]
        x = c.w - 20
        for bid, label, cb, primary in reversed(buttons):
            w = max(96, 14 + len(label) * 8)
            x -= w

            def press(cb: Callable[[], None] | None = cb) -> None:
                close_dialog(win)
                if cb:
                    cb()

            widgets.append(
                Button(
                    f"confirm.{bid}", Rect(x, c.bottom - 44, w, 30), label, press, primary=primary
                )
            )
            x -= 10
        cancel = next((b for b in buttons if b[0] == "cancel"), None)
        win.data["cancel"] = (
            (lambda: (close_dialog(win), cancel[2]() if cancel and cancel[2] else None))
            if cancel
            else (lambda: close_dialog(win))
        )
        return Panel("confirm", c, widgets)

    width = max(440, 60 + len(message) * 7)
    return open_dialog(parent, "", (min(width, 640), 150), view, {})


def form_dialog(
    parent: Window,
    title: str,
    size: tuple[int, int],
    build: Callable[[Window, Rect], list[Widget]],
    on_ok: Callable[[dict[str, Any]], None],
    values: dict[str, Any],
    *,
    ok_label: str = "OK",
) -> Window:
    """A dialog whose fields ``build`` lays out in the content rect; OK hands back values."""
    labels = parent.theme.labels

    def view(win: Window) -> Widget:
        c = win.content()

        def ok() -> None:
            close_dialog(win)
            on_ok(win.data["values"])

        def cancel() -> None:
            close_dialog(win)

        win.data["submit"], win.data["cancel"] = ok, cancel
        widgets = build(win, c)
        widgets += [
            Button("form.cancel", Rect(c.w - 220, c.bottom - 44, 96, 30), labels["cancel"], cancel),
            Button("form.ok", Rect(c.w - 116, c.bottom - 44, 96, 30), ok_label, ok, primary=True),
        ]
        return Panel("form", c, widgets)

    return open_dialog(parent, title, size, view, {"values": dict(values)})
