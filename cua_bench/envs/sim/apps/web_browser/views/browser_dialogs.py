"""The browser's dialogs, each built from its own values: Add Bookmark (Favorite added,
Add bookmark), Edge's Edit favorite, Export as PDF and Save link as, Print, and the
download folder chooser."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.web_browser.data import PRINTERS, file_name
from cua_bench.envs.sim.apps.web_browser.views.commands import BrowserCommands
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


def save_link_dialog(app: BrowserCommands, win: Window, url: str) -> None:
    folder = paths.norm(app.settings.get("download_folder") or "~/Downloads")[2:]
    dialogs.save_dialog(
        win,
        name=file_name(url),
        folder=folder,
        on_save=lambda p: app.download(url, folder=paths.parent(p), name=paths.name(p)),
    )


def bookmark_dialog(app: BrowserCommands, win: Window) -> None:
    """Command/Ctrl+D: the page's title and a folder; Add / Done / Save commits."""
    win = app.target_browser(win)
    tab = app.active_of(win)
    if tab is None or app.desktop.dialog_of(win) is not None:
        return
    look = app.theme_name
    title = {"macos": "", "windows": "Favorite added", "linux": "Add bookmark"}[look]
    values = {
        "title": tab["title"],
        "url": tab["url"],
        "folder": app.look.add_default,
        "new": None,
    }

    def view(dlg: Window) -> Widget:
        return _bookmark_dialog_view(app, dlg, values)

    dlg = dialogs.open_dialog(win, title, (460, 260 if look == "macos" else 250), view, {})
    dlg.focus_id = "bmdlg.name"
    dlg.ui["bmdlg.name"] = {"caret": len(values["title"]), "anchor": 0, "undo": [], "redo": []}


def _bookmark_dialog_view(app: BrowserCommands, dlg: Window, v: dict[str, Any]) -> Widget:
    c = dlg.content()
    look = app.theme_name

    def save() -> None:
        dialogs.close_dialog(dlg)
        app.add_bookmark(v["title"].strip() or v["url"], v["url"], v["folder"])

    def cancel() -> None:
        dialogs.close_dialog(dlg)

    def create() -> None:
        if v["new"] and v["new"].strip():
            v["folder"] = app.new_folder(v["new"].strip())
            v["new"] = None

    dlg.data["submit"], dlg.data["cancel"] = save, cancel
    folders = app.folders()
    out: list[Widget] = []
    y = c.y + 16
    name_label = {"macos": "Title:", "windows": "Name", "linux": "Name"}[look]
    folder_label = {"macos": "Add this page to:", "windows": "Folder", "linux": "Folder"}[look]
    rows = (
        [(folder_label, "folder"), (name_label, "title")]
        if look == "macos"
        else [(name_label, "title"), (folder_label, "folder")]
    )
    for label, field in rows:
        out.append(Label(f"bmdlg.{field}_label", Rect(20, y, 130, 28), label))
        if field == "title":
            out.append(
                TextField(
                    "bmdlg.name",
                    Rect(160, y, c.w - 180, 28),
                    v["title"],
                    lambda t: v.__setitem__("title", t),
                    on_submit=save,
                )
            )
        else:
            out.append(
                Dropdown(
                    "bmdlg.folder",
                    Rect(160, y, c.w - 180, 28),
                    folders,
                    v["folder"],
                    lambda f: v.__setitem__("folder", f),
                )
            )
        y += 40
    if look == "macos":
        out.append(Label("bmdlg.desc_label", Rect(20, y, 130, 28), "Description:"))
        out.append(TextField("bmdlg.desc", Rect(160, y, c.w - 180, 28), "", lambda t: None))
    elif v["new"] is None:
        out.append(
            Button(
                "bmdlg.newfolder",
                Rect(160, y, 130, 28),
                "New folder" if look == "windows" else "New Folder",
                lambda: v.__setitem__("new", ""),
            )
        )
    else:
        out.append(
            TextField(
                "bmdlg.newname",
                Rect(160, y, c.w - 290, 28),
                v["new"],
                lambda t: v.__setitem__("new", t),
                on_submit=create,
                placeholder="Folder name",
            )
        )
        out.append(Button("bmdlg.create", Rect(c.w - 120, y, 100, 28), "Create", create))
    labels = {
        "macos": ("Cancel", "Add"),
        "windows": ("Remove", "Done"),
        "linux": ("Cancel", "Save"),
    }[look]
    out.append(Button("bmdlg.cancel", Rect(c.w - 220, c.bottom - 44, 96, 30), labels[0], cancel))
    out.append(
        Button("bmdlg.ok", Rect(c.w - 116, c.bottom - 44, 96, 30), labels[1], save, primary=True)
    )
    return Panel("bmdlg", c, out)


def edit_favorite_dialog(app: BrowserCommands, win: Window, b: dict[str, Any]) -> None:
    """Edge's 'Edit' on a favorite: its name and URL."""

    def build(dlg: Window, c: Rect) -> list[Widget]:
        v = dlg.data["values"]
        return [
            Label("editfav.name_label", Rect(20, c.y + 16, 60, 28), "Name"),
            TextField(
                "editfav.name",
                Rect(90, c.y + 16, c.w - 110, 28),
                v["title"],
                lambda t: v.__setitem__("title", t),
            ),
            Label("editfav.url_label", Rect(20, c.y + 56, 60, 28), "URL"),
            TextField(
                "editfav.url",
                Rect(90, c.y + 56, c.w - 110, 28),
                v["url"],
                lambda t: v.__setitem__("url", t),
            ),
        ]

    dialogs.form_dialog(
        win,
        "Edit favorite",
        (460, 200),
        build,
        lambda v: app.edit_bookmark(b["id"], title=v["title"], url=v["url"]),
        {"title": b["title"], "url": b["url"]},
        ok_label="Save",
    )


def export_pdf_dialog(app: BrowserCommands, win: Window) -> None:
    win = app.target_browser(win)
    tab = app.active_of(win)
    if tab is None:
        return
    dialogs.save_dialog(
        win,
        name=_pdf_name(app, tab),
        folder="Downloads",
        on_save=lambda p: app.save_pdf(tab, p),
    )


def _pdf_name(app: BrowserCommands, tab: dict[str, Any]) -> str:
    base = "".join(ch for ch in tab["title"] if ch not in '/\\:*?"<>|').strip() or "page"
    return base[:40] + ".pdf"


def print_dialog(app: BrowserCommands, win: Window) -> None:
    """Print: a destination (a printer or the PDF one) and Print / Save."""
    win = app.target_browser(win)
    tab = app.active_of(win)
    if tab is None or app.desktop.dialog_of(win) is not None:
        return
    look = app.theme_name
    pdf = {"macos": "Save as PDF", "windows": "Save as PDF", "linux": "Save to PDF"}[look]
    choices = [*PRINTERS, pdf] + (["Microsoft Print to PDF"] if look == "windows" else [])
    v = {"dest": PRINTERS[0], "layout": "Portrait"}

    def view(dlg: Window) -> Widget:
        c = dlg.content()
        to_pdf = "PDF" in v["dest"]

        def go() -> None:
            dialogs.close_dialog(dlg)
            if to_pdf:
                dialogs.save_dialog(
                    win,
                    name=_pdf_name(app, tab),
                    folder="Downloads",
                    on_save=lambda p: app.save_pdf(tab, p),
                )
            else:
                app.desktop.notify(v["dest"], f"Printing “{tab['title']}”…")

        dlg.data["submit"], dlg.data["cancel"] = go, lambda: dialogs.close_dialog(dlg)
        dest = {"macos": "Printer:", "windows": "Printer", "linux": "Destination"}[look]
        return Panel(
            "print",
            c,
            [
                Label(
                    "print.title_label",
                    Rect(20, c.y + 12, c.w - 40, 26),
                    tab["title"],
                    bold=True,
                ),
                Label("print.dest_label", Rect(20, c.y + 52, 110, 28), dest),
                Dropdown(
                    "print.dest",
                    Rect(140, c.y + 52, c.w - 160, 28),
                    choices,
                    v["dest"],
                    lambda d: v.__setitem__("dest", d),
                ),
                Label("print.layout_label", Rect(20, c.y + 92, 110, 28), "Layout"),
                Dropdown(
                    "print.layout",
                    Rect(140, c.y + 92, 160, 28),
                    ["Portrait", "Landscape"],
                    v["layout"],
                    lambda d: v.__setitem__("layout", d),
                ),
                Label(
                    "print.pages",
                    Rect(20, c.y + 132, c.w - 40, 28),
                    "Pages: All",
                    color=dlg.theme.color("muted"),
                ),
                Button(
                    "print.cancel",
                    Rect(c.w - 220, c.bottom - 44, 96, 30),
                    "Cancel",
                    dlg.data["cancel"],
                ),
                Button(
                    "print.ok",
                    Rect(c.w - 116, c.bottom - 44, 96, 30),
                    "Save" if to_pdf else "Print",
                    go,
                    primary=True,
                ),
            ],
        )

    dialogs.open_dialog(win, "Print", (480, 260), view, {})


def choose_folder_dialog(app: BrowserCommands, win: Window) -> None:
    """'Change' / 'Browse…' / 'Other…': pick the download folder."""
    v = {"selected": paths.norm(app.settings.get("download_folder") or "~/Downloads")[2:]}
    ok_label = {"macos": "Select", "windows": "Select Folder", "linux": "Select"}[app.theme_name]

    def view(dlg: Window) -> Widget:
        c = dlg.content()
        choices = dialogs.folder_choices(app.desktop)

        def ok() -> None:
            dialogs.close_dialog(dlg)
            if v["selected"]:
                app.set_setting("download_folder", "~/" + v["selected"])

        dlg.data["submit"], dlg.data["cancel"] = ok, lambda: dialogs.close_dialog(dlg)
        rows = [Row(f, [f.replace("/", " › ")], icon="▸") for f in choices]
        return Panel(
            "folders",
            c,
            [
                ListView(
                    "folders.list",
                    Rect(20, c.y + 14, c.w - 40, c.h - 74),
                    rows,
                    selected=v["selected"],
                    on_select=lambda k: v.__setitem__("selected", k),
                    on_activate=lambda k: (v.__setitem__("selected", k), ok()),
                ),
                Button(
                    "folders.cancel",
                    Rect(c.w - 250, c.bottom - 44, 100, 30),
                    "Cancel",
                    dlg.data["cancel"],
                ),
                Button(
                    "folders.ok",
                    Rect(c.w - 140, c.bottom - 44, 120, 30),
                    ok_label,
                    ok,
                    primary=True,
                ),
            ],
        )

    dialogs.open_dialog(
        win,
        "Choose a download folder" if app.theme_name != "windows" else "Select Folder",
        (480, 400),
        view,
        {},
    )
