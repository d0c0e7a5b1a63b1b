"""Firefox's ``about:preferences`` panes, built from ``settings`` on every rebuild
(General, Home, Search, Privacy & Security), with the dialogs they open. Each control
changes the setting the way the real one does: at once, or on Enter / Save Changes."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.web_browser.data import is_internal
from cua_bench.envs.sim.apps.web_browser.views import browser_dialogs, settings_page
from cua_bench.envs.sim.apps.web_browser.views.commands import BrowserCommands
from cua_bench.envs.sim.apps.web_browser.views.settings_page import Stack
from cua_bench.envs.sim.apps.web_browser.widgets import Radio
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import (
    Button,
    Checkbox,
    Dropdown,
    Label,
    ListView,
    Panel,
    Row,
    TextField,
    Widget,
)
from cua_bench.envs.sim.window import Window

FIREFOX_NAV = (
    ("general", "General"),
    ("home", "Home"),
    ("search", "Search"),
    ("privacy", "Privacy & Security"),
    ("sync", "Sync"),
    ("moreFromMozilla", "More from Mozilla"),
)
FIREFOX_HOME = ("Firefox Home (Default)", "Custom URLs…", "Blank Page")


def firefox_settings(
    app: BrowserCommands, win: Window, tab: dict[str, Any], r: Rect
) -> list[Widget]:
    pane = tab["url"].partition("#")[2] or "general"
    nav = settings_page.settings_nav(
        app, win, tab, Rect(r.x, r.y + 20, r.w, r.h - 20), FIREFOX_NAV, pane, "about:preferences#"
    )
    s = Stack(r.x + 290, r.y + 10, min(620, r.w - 320))
    st = app.settings
    if pane == "general":
        s.heading("set.h", "General", 18)
        s.line(
            lambda rr: Checkbox(
                "set.restore",
                rr,
                "Open previous windows and tabs",
                st.get("restore", False),
                lambda v: app.set_setting("restore", v),
            ),
            h=24,
        )
        s.heading("set.h.zoom", "Zoom")
        s.row(
            "set.zoom_label",
            "Default zoom",
            lambda rr: Dropdown(
                "set.zoom",
                rr,
                [f"{z}%" for z in app.look.zoom_steps],
                f"{st['default_zoom']}%",
                lambda z: app.set_setting("default_zoom", int(z[:-1])),
            ),
            120,
        )
        s.line(
            lambda rr: Checkbox(
                "set.text_only",
                rr,
                "Zoom text only",
                st.get("zoom_text_only", False),
                lambda v: app.set_setting("zoom_text_only", v),
            ),
            h=24,
        )
        s.heading("set.h.files", "Files and Applications")
        s.text("set.h.downloads", "Downloads")
        ask = bool(st.get("ask_downloads"))
        s.add(
            Radio(
                "set.dl_save",
                Rect(s.x, s.y, 130, 28),
                "Save files to",
                not ask,
                lambda _v: app.set_setting("ask_downloads", False),
            ),
            Label(
                "set.dl_path",
                Rect(s.x + 140, s.y, s.w - 260, 28),
                "▸ " + paths.name(st["download_folder"]),
            ),
            Button(
                "set.dl_browse",
                Rect(s.x + s.w - 110, s.y, 110, 28),
                "Browse…",
                lambda: browser_dialogs.choose_folder_dialog(app, win),
            ),
        )
        s.line(
            lambda rr: Radio(
                "set.dl_ask",
                rr,
                "Always ask you where to save files",
                ask,
                lambda _v: app.set_setting("ask_downloads", True),
            ),
            h=24,
        )
    elif pane == "home":
        _firefox_home(app, win, tab, s)
    elif pane == "search":
        s.heading("set.h", "Search", 18)
        s.heading("set.h.engine", "Default Search Engine")
        s.text(
            "set.engine_note",
            "This is your default search engine in the address bar and search bar.",
            muted=True,
        )
        s.line(
            lambda rr: Dropdown(
                "set.engine",
                rr,
                app.look.engines,
                st["default_search_engine"],
                lambda e: app.set_setting("default_search_engine", e),
            ),
            width=260,
        )
        private_on = bool(st.get("private_search_engine"))
        s.line(
            lambda rr: Checkbox(
                "set.private_engine_on",
                rr,
                "Use a different default search engine for Private Windows only",
                private_on,
                lambda v: app.set_setting(
                    "private_search_engine", st["default_search_engine"] if v else ""
                ),
            ),
            h=24,
        )
        s.line(
            lambda rr: Dropdown(
                "set.private_engine",
                rr,
                app.look.engines,
                st.get("private_search_engine") or st["default_search_engine"],
                lambda e: app.set_setting("private_search_engine", e),
                enabled=private_on,
            ),
            width=260,
        )
    elif pane == "privacy":
        s.heading("set.h", "Privacy & Security", 18)
        s.heading("set.h.cookies", "Cookies and Site Data")
        s.text(
            "set.cookies_note",
            "Your stored cookies, site data, and cache are currently using 48.2 MB of disk space.",
            muted=True,
        )
        s.add(
            Button(
                "set.clear_data",
                Rect(s.x, s.y, 140, 28),
                "Clear Data…",
                lambda: _clear_all_data(app, win),
            ),
            Button(
                "set.manage_data",
                Rect(s.x + 150, s.y, 150, 28),
                "Manage Data…",
                lambda: firefox_manage_data(app, win),
            ),
        )
        s.heading("set.h.perms", "Permissions")
        for i, perm in enumerate(("Location", "Camera", "Microphone", "Notifications")):
            s.add(
                Label(f"set.perm.{i}", Rect(s.x, s.y, 200, 22), perm),
                Button(
                    f"set.perm_btn.{i}",
                    Rect(s.x + s.w - 110, s.y - 3, 110, 26),
                    "Settings…",
                    None,
                ),
                h=20,
            )
        block = bool(st["block_popups"])
        s.add(
            Checkbox(
                "set.popups_block",
                Rect(s.x, s.y, 300, 28),
                "Block pop-up windows",
                block,
                lambda v: app.set_setting("block_popups", v),
            ),
            Button(
                "set.popups_exceptions",
                Rect(s.x + s.w - 110, s.y, 110, 28),
                "Exceptions…",
                lambda: firefox_exceptions(app, win),
                enabled=block,
            ),
        )
    else:
        s.heading("set.h", dict(FIREFOX_NAV).get(pane, "General"), 18)
        s.text("set.note", "Nothing to change here in this simulated browser.", muted=True)
    return [nav, *s.out]


def _firefox_home(app: BrowserCommands, win: Window, tab: dict[str, Any], s: Stack) -> None:
    st, ui = app.settings, app.ui(win)
    home = st["homepage"]
    mode = (
        "Firefox Home (Default)"
        if home == "about:home"
        else "Blank Page"
        if home == "about:blank"
        else "Custom URLs…"
    )
    mode = ui.get("home_mode", mode) if ui.get("home_mode") in FIREFOX_HOME else mode

    def choose(option: str) -> None:
        ui["home_mode"] = option
        if option != "Custom URLs…":
            ui.pop("draft.home", None)
            app.set_setting(
                "homepage", "about:home" if option.startswith("Firefox") else "about:blank"
            )
        app.touch()

    s.heading("set.h", "Home", 18)
    s.add(
        Label("set.h.windows", Rect(s.x, s.y, 300, 28), "New Windows and Tabs", bold=True),
        Button(
            "set.home_restore",
            Rect(s.x + s.w - 150, s.y, 150, 28),
            "Restore Defaults",
            lambda: choose(FIREFOX_HOME[0]),
        ),
    )
    s.row(
        "set.home_mode_label",
        "Homepage and new windows",
        lambda rr: Dropdown("set.home_mode", rr, FIREFOX_HOME, mode, choose),
        240,
    )
    if mode == "Custom URLs…":
        draft = ui.get("draft.home", "" if home in ("about:home", "about:blank") else home)

        def commit() -> None:
            url = ui.pop("draft.home", draft).strip()
            if url:
                app.set_setting("homepage", url)

        s.add(
            TextField(
                "set.home_field",
                Rect(s.x + s.w - 420, s.y, 420, 28),
                draft,
                lambda t: ui.__setitem__("draft.home", t),
                on_submit=commit,
                placeholder="Paste a URL…",
            ),
        )
        s.add(
            Button(
                "set.home_current",
                Rect(s.x + s.w - 420, s.y, 160, 28),
                "Use Current Page",
                lambda: _use_current_page(app, win),
            )
        )
    s.row(
        "set.newtabs_label",
        "New tabs",
        lambda rr: Dropdown(
            "set.newtabs",
            rr,
            ["Firefox Home (Default)", "Blank Page"],
            st.get("ff_newtabs", "Firefox Home (Default)"),
            lambda v: app.set_setting("ff_newtabs", v),
        ),
        240,
    )


def _use_current_page(app: BrowserCommands, win: Window) -> None:
    pages = (
        [t for t in app.tabs_of(win.data["wid"]) if not is_internal(t["url"])]
        if win.data.get("wid")
        else []
    )
    if pages:
        app.ui(win).pop("draft.home", None)
        app.set_setting("homepage", pages[-1]["url"])


def _clear_all_data(app: BrowserCommands, win: Window) -> None:
    dialogs.confirm_dialog(
        win,
        "Clear all cookies and site data? You may be signed out of websites.",
        [
            ("cancel", "Cancel", None, False),
            (
                "clear",
                "Clear",
                lambda: app.delete_cookies({c["id"] for c in app.state["cookies"]}),
                True,
            ),
        ],
    )


def firefox_manage_data(app: BrowserCommands, win: Window) -> None:
    """'Manage Cookies and Site Data': removals wait for Save Changes."""
    v: dict[str, Any] = {"search": "", "removed": set(), "selected": None}

    def view(dlg: Window) -> Widget:
        c = dlg.content()
        q = v["search"].strip().casefold()
        rows = [
            cc
            for cc in app.state["cookies"]
            if cc["id"] not in v["removed"] and q in cc["domain"].casefold()
        ]

        def remove_selected() -> None:
            if v["selected"]:
                v["removed"].add(int(v["selected"][1:]))
                v["selected"] = None

        def save() -> None:
            dialogs.close_dialog(dlg)
            app.delete_cookies(set(v["removed"]))

        dlg.data["submit"], dlg.data["cancel"] = save, lambda: dialogs.close_dialog(dlg)
        return Panel(
            "md",
            c,
            [
                Label(
                    "md.note",
                    Rect(20, c.y + 10, c.w - 40, 24),
                    "The following websites store cookies and site data on your computer.",
                    size=12,
                ),
                TextField(
                    "md.search",
                    Rect(20, c.y + 40, c.w - 40, 28),
                    v["search"],
                    lambda t: v.__setitem__("search", t),
                    placeholder="Search websites",
                ),
                ListView(
                    "md.list",
                    Rect(20, c.y + 78, c.w - 40, c.h - 180),
                    [
                        Row(
                            f"c{cc['id']}",
                            [
                                cc["domain"],
                                str(1 + cc["id"] % 7),
                                f"{(cc['id'] * 37) % 900 + 12} KB",
                            ],
                        )
                        for cc in rows
                    ],
                    columns=[("Site", 300), ("Cookies", 100), ("Storage", 120)],
                    selected=v["selected"],
                    on_select=lambda k: v.__setitem__("selected", k),
                    empty_text="No websites",
                ),
                Button(
                    "md.remove",
                    Rect(20, c.bottom - 92, 150, 30),
                    "Remove Selected",
                    remove_selected,
                ),
                Button(
                    "md.remove_all",
                    Rect(180, c.bottom - 92, 150, 30),
                    "Remove All Shown" if q else "Remove All",
                    lambda: v["removed"].update(cc["id"] for cc in rows),
                ),
                Button(
                    "md.cancel",
                    Rect(c.w - 270, c.bottom - 44, 110, 30),
                    "Cancel",
                    dlg.data["cancel"],
                ),
                Button(
                    "md.save",
                    Rect(c.w - 150, c.bottom - 44, 130, 30),
                    "Save Changes",
                    save,
                    primary=True,
                ),
            ],
        )

    dialogs.open_dialog(win, "Manage Cookies and Site Data", (620, 460), view, {})


def firefox_exceptions(app: BrowserCommands, win: Window) -> None:
    """'Allowed Websites - Pop-ups': the list changes on Save Changes."""
    v: dict[str, Any] = {
        "field": "",
        "sites": [dict(e) for e in app.settings["popup_exceptions"]],
        "selected": None,
    }

    def view(dlg: Window) -> Widget:
        c = dlg.content()

        def allow() -> None:
            text = v["field"].strip()
            if text:
                v["sites"].append({"site": text if "://" in text else "https://" + text})
                v["field"] = ""

        def remove() -> None:
            if v["selected"] is not None:
                v["sites"] = [e for i, e in enumerate(v["sites"]) if f"s{i}" != v["selected"]]
                v["selected"] = None

        def save() -> None:
            dialogs.close_dialog(dlg)
            app.set_setting("popup_exceptions", v["sites"])

        dlg.data["submit"], dlg.data["cancel"] = save, lambda: dialogs.close_dialog(dlg)
        return Panel(
            "ex",
            c,
            [
                Label(
                    "ex.note",
                    Rect(20, c.y + 10, c.w - 40, 24),
                    "You can specify which websites are allowed to open pop-up windows.",
                    size=12,
                ),
                Label("ex.field_label", Rect(20, c.y + 40, 200, 24), "Address of website"),
                TextField(
                    "ex.field",
                    Rect(20, c.y + 66, c.w - 150, 28),
                    v["field"],
                    lambda t: v.__setitem__("field", t),
                    on_submit=allow,
                ),
                Button("ex.allow", Rect(c.w - 120, c.y + 66, 100, 28), "Allow", allow),
                ListView(
                    "ex.list",
                    Rect(20, c.y + 106, c.w - 40, c.h - 210),
                    [Row(f"s{i}", [e["site"], "Allow"]) for i, e in enumerate(v["sites"])],
                    columns=[("Website", 360), ("Status", 100)],
                    selected=v["selected"],
                    on_select=lambda k: v.__setitem__("selected", k),
                    empty_text="No websites",
                ),
                Button("ex.remove", Rect(20, c.bottom - 92, 150, 30), "Remove Website", remove),
                Button(
                    "ex.remove_all",
                    Rect(180, c.bottom - 92, 170, 30),
                    "Remove All Websites",
                    lambda: v.__setitem__("sites", []),
                ),
                Button(
                    "ex.cancel",
                    Rect(c.w - 270, c.bottom - 44, 110, 30),
                    "Cancel",
                    dlg.data["cancel"],
                ),
                Button(
                    "ex.save",
                    Rect(c.w - 150, c.bottom - 44, 130, 30),
                    "Save Changes",
                    save,
                    primary=True,
                ),
            ],
        )

    dialogs.open_dialog(win, "Allowed Websites - Pop-ups", (600, 480), view, {})
