"""Edge's ``edge://settings`` pages, built from ``settings`` on every rebuild (Privacy,
search, and services; Appearance; Start, home, and new tabs; Cookies and site
permissions; Downloads), with the dialog they open. Each control changes the setting the
way the real one does: at once, or on Save."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.web_browser.data import folder_label
from cua_bench.envs.sim.apps.web_browser.views import browser_dialogs, settings_page
from cua_bench.envs.sim.apps.web_browser.views.commands import BrowserCommands
from cua_bench.envs.sim.apps.web_browser.views.settings_page import Stack
from cua_bench.envs.sim.apps.web_browser.widgets import Link, Radio
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Button, Dropdown, Label, TextField, Toggle, Widget
from cua_bench.envs.sim.window import Window

EDGE_NAV = (
    ("profiles", "Profiles"),
    ("privacy", "Privacy, search, and services"),
    ("appearance", "Appearance"),
    ("sidebar", "Sidebar"),
    ("startHomeNTP", "Start, home, and new tabs"),
    ("shareCopyPaste", "Share, copy and paste"),
    ("content", "Cookies and site permissions"),
    ("defaultBrowser", "Default browser"),
    ("downloads", "Downloads"),
    ("familySafety", "Family"),
    ("languages", "Languages"),
    ("printers", "Printers"),
    ("system", "System and performance"),
    ("reset", "Reset settings"),
    ("accessibility", "Accessibility"),
    ("help", "About Microsoft Edge"),
)


def edge_settings(app: BrowserCommands, win: Window, tab: dict[str, Any], r: Rect) -> list[Widget]:
    slug = tab["url"][len("edge://settings/") :].strip("/") or "profiles"
    top = slug.split("/")[0]
    nav = settings_page.settings_nav(
        app, win, tab, Rect(r.x, r.y + 50, r.w, r.h - 50), EDGE_NAV, top, "edge://settings/"
    )
    out: list[Widget] = [
        Label("set.title", Rect(r.x + 16, r.y + 10, 240, 30), "Settings", bold=True, size=20),
        nav,
    ]
    s = Stack(r.x + 290, r.y + 14, min(640, r.w - 320))
    goto = lambda u: lambda: settings_page.goto_settings(app, win, tab, "edge://settings/" + u)  # noqa: E731
    st = app.settings
    label_of = dict(EDGE_NAV)
    if slug == "privacy":
        s.heading("set.h", "Privacy, search, and services", 18)
        s.line(
            lambda rr: Toggle(
                "set.tracking",
                rr,
                "Tracking prevention",
                st.get("tracking", True),
                lambda v: app.set_setting("tracking", v),
            )
        )
        s.heading("set.h.services", "Services")
        s.line(
            lambda rr: Link(
                "set.link.search",
                rr,
                "Address bar and search  ›",
                goto("search"),
                underline=False,
                color=win.theme.color("text"),
            ),
            width=300,
        )
    elif slug == "search":
        s.heading("set.h", "Privacy, search, and services › Address bar and search", 16)
        s.line(
            lambda rr: Toggle(
                "set.suggest",
                rr,
                "Show me search and site suggestions",
                st.get("suggest", True),
                lambda v: app.set_setting("suggest", v),
            )
        )
        s.row(
            "set.engine_label",
            "Search engine used in the address bar",
            lambda rr: Dropdown(
                "set.engine",
                rr,
                app.look.engines,
                st["default_search_engine"],
                lambda e: app.set_setting("default_search_engine", e),
            ),
            200,
        )
        s.row(
            "set.ntp_label",
            "Search on new tabs uses search box or address bar",
            lambda rr: Dropdown(
                "set.ntp_search",
                rr,
                ["Search box (recommended)", "Address bar"],
                st.get("ntp_search", "Search box (recommended)"),
                lambda e: app.set_setting("ntp_search", e),
            ),
            200,
        )
    elif slug == "appearance":
        s.heading("set.h", "Appearance", 18)
        s.row(
            "set.theme_label",
            "Overall appearance",
            lambda rr: Dropdown(
                "set.theme",
                rr,
                ["System default", "Light", "Dark"],
                st.get("theme", "System default"),
                lambda e: app.set_setting("theme", e),
            ),
            200,
        )
        s.heading("set.h.zoom", "Zoom")
        s.row(
            "set.zoom_label",
            "Page zoom",
            lambda rr: Dropdown(
                "set.zoom",
                rr,
                [f"{z}%" for z in app.look.zoom_steps],
                f"{st['default_zoom']}%",
                lambda z: app.set_setting("default_zoom", int(z[:-1])),
            ),
            140,
        )
    elif slug == "startHomeNTP":
        _edge_home(app, win, tab, s)
    elif slug == "content":
        s.heading("set.h", "Cookies and site permissions", 18)
        s.heading("set.h.cookies", "Cookies and data stored")
        s.line(
            lambda rr: Link(
                "set.link.cookies",
                rr,
                "Manage and delete cookies and site data  ›",
                goto("content/cookies"),
                underline=False,
                color=win.theme.color("text"),
            ),
            width=420,
        )
        s.heading("set.h.perms", "All permissions")
        for i, perm in enumerate(
            ("Location", "Camera", "Microphone", "Notifications", "JavaScript")
        ):
            s.line(lambda rr, p=perm, i=i: Label(f"set.perm.{i}", rr, p), width=300, h=22)
        s.line(
            lambda rr: Link(
                "set.link.popups",
                rr,
                "Pop-ups and redirects  ›",
                goto("content/popups"),
                underline=False,
                color=win.theme.color("text"),
            ),
            width=300,
            h=22,
        )
    elif slug == "content/cookies":
        s.heading("set.h", "Cookies and data stored › Manage and delete cookies and site data", 15)
        s.line(
            lambda rr: Toggle(
                "set.allow_cookies",
                rr,
                "Allow sites to save and read cookie data (recommended)",
                st.get("allow_cookies", True),
                lambda v: app.set_setting("allow_cookies", v),
            )
        )
        s.line(
            lambda rr: Toggle(
                "set.third_party",
                rr,
                "Block third-party cookies",
                st.get("block_third_party", False),
                lambda v: app.set_setting("block_third_party", v),
            )
        )
        s.line(
            lambda rr: Link(
                "set.link.sitedata",
                rr,
                "See all cookies and site data  ›",
                goto("content/siteData"),
                underline=False,
                color=win.theme.color("text"),
            ),
            width=360,
        )
    elif slug == "content/siteData":
        _edge_site_data(app, win, s)
    elif slug == "content/popups":
        _edge_popups(app, win, s)
    elif slug == "downloads":
        s.heading("set.h", "Downloads", 18)
        s.text("set.dl_label", "Location")
        s.add(
            Label(
                "set.dl_path",
                Rect(s.x, s.y, s.w - 130, 28),
                folder_label(st["download_folder"], app.theme_name),
            ),
            Button(
                "set.dl_change",
                Rect(s.x + s.w - 110, s.y, 110, 28),
                "Change",
                lambda: browser_dialogs.choose_folder_dialog(app, win),
            ),
        )
        s.line(
            lambda rr: Toggle(
                "set.ask",
                rr,
                "Ask me what to do with each download",
                st.get("ask_downloads", False),
                lambda v: app.set_setting("ask_downloads", v),
            )
        )
    else:
        s.heading("set.h", label_of.get(top, "Profiles"), 18)
        s.text("set.note", "Nothing to change here in this simulated browser.", muted=True)
    return out + s.out


def _edge_home(app: BrowserCommands, win: Window, tab: dict[str, Any], s: Stack) -> None:
    st, ui = app.settings, app.ui(win)
    s.heading("set.h", "Start, home, and new tabs", 18)
    s.heading("set.h.start", "When Edge starts")
    start = st.get("startup", "Open the new tab page")
    for i, option in enumerate(
        ("Open the new tab page", "Open tabs from the previous session", "Open these pages:")
    ):
        s.line(
            lambda rr, o=option, i=i: Radio(
                f"set.start.{i}",
                rr,
                o,
                start == o,
                lambda _v, o=o: app.set_setting("startup", o),
            ),
            width=360,
            h=24,
        )
    s.heading("set.h.home", "Home button")
    s.line(
        lambda rr: Toggle(
            "set.home_toggle",
            rr,
            "Show home button on the toolbar",
            bool(st.get("show_home_button")),
            lambda v: app.set_setting("show_home_button", v),
        )
    )
    on_ntp = st["homepage"] == app.look.newtab and ui.get("home_mode") != "url"
    s.line(
        lambda rr: Radio(
            "set.home.ntp",
            rr,
            "New tab page",
            on_ntp,
            lambda _v: (
                ui.__setitem__("home_mode", "ntp"),
                app.set_setting("homepage", app.look.newtab),
            ),
        ),
        width=300,
        h=24,
    )
    draft = ui.get("draft.home", "" if st["homepage"] == app.look.newtab else st["homepage"])

    def save() -> None:
        url = ui.pop("draft.home", draft).strip()
        if url:
            ui["home_mode"] = "url"
            app.set_setting("homepage", url if "://" in url else "https://" + url)

    s.add(
        Radio(
            "set.home.url",
            Rect(s.x, s.y, 40, 28),
            "",
            not on_ntp,
            lambda _v: (ui.__setitem__("home_mode", "url"), app.touch()),
        ),
        TextField(
            "set.home_field",
            Rect(s.x + 40, s.y, s.w - 160, 28),
            draft,
            lambda t: ui.__setitem__("draft.home", t),
            placeholder="Enter URL",
            enabled=not on_ntp,
        ),
        Button(
            "set.home_save",
            Rect(s.x + s.w - 100, s.y, 100, 28),
            "Save",
            save,
            enabled=not on_ntp,
        ),
    )


def _edge_site_data(app: BrowserCommands, win: Window, s: Stack) -> None:
    ui = app.ui(win)
    query = ui.get("set.cookie_search", "")
    s.heading("set.h", "Cookies and data stored › See all cookies and site data", 15)
    s.add(
        TextField(
            "set.cookie_search",
            Rect(s.x, s.y, 300, 28),
            query,
            lambda t: ui.__setitem__("set.cookie_search", t),
            placeholder="Search cookies",
        ),
        Button(
            "set.cookie_remove_all",
            Rect(s.x + s.w - 140, s.y, 140, 28),
            "Remove all shown" if query else "Remove all",
            lambda: app.delete_cookies({c["id"] for c in settings_page.cookie_rows(app, query)}),
        ),
    )
    rows = settings_page.cookie_rows(app, query)
    if not rows:
        s.text("set.cookie_none", "No cookies or site data found.", muted=True)
    for c in rows[:10]:
        s.add(
            Label(f"set.cookie.{c['id']}", Rect(s.x + 8, s.y, s.w - 200, 30), c["domain"]),
            Label(
                f"set.cookie_n.{c['id']}",
                Rect(s.x + s.w - 190, s.y, 90, 30),
                f"{1 + c['id'] % 7} cookies",
                color=win.theme.color("muted"),
            ),
            Button(
                f"set.cookie_delete.{c['id']}",
                Rect(s.x + s.w - 90, s.y + 1, 90, 28),
                "Delete",
                lambda cid=c["id"]: app.delete_cookies({cid}),
            ),
            h=30,
        )


def _edge_popups(app: BrowserCommands, win: Window, s: Stack) -> None:
    st = app.settings
    s.heading("set.h", "Site permissions › Pop-ups and redirects", 16)
    s.line(
        lambda rr: Toggle(
            "set.popups_block",
            rr,
            "Block (recommended)",
            bool(st["block_popups"]),
            lambda v: app.set_setting("block_popups", v),
        )
    )
    for kind, key, label in (
        ("block", "popup_blocked", "Block"),
        ("allow", "popup_exceptions", "Allow"),
    ):
        s.add(
            Label(f"set.popups_{kind}_label", Rect(s.x, s.y, 200, 28), label, bold=True),
            Button(
                f"set.popups_{kind}_add",
                Rect(s.x + s.w - 90, s.y, 90, 28),
                "Add",
                lambda k=key: add_site_dialog(app, win, k),
            ),
        )
        entries = st.get(key, [])
        if not entries:
            s.text(f"set.popups_{kind}_none", "No sites added", muted=True)
        for i, e in enumerate(entries[:4]):
            s.add(
                Label(f"set.popups_{kind}.{i}", Rect(s.x + 8, s.y, s.w - 120, 28), e["site"]),
                Button(
                    f"set.popups_{kind}_remove.{i}",
                    Rect(s.x + s.w - 90, s.y, 90, 28),
                    "Remove",
                    lambda k=key, e=e: _remove_site(app, k, e),
                ),
            )


def _remove_site(app: BrowserCommands, key: str, entry: dict[str, Any]) -> None:
    app.settings[key] = [e for e in app.settings.get(key, []) if e is not entry]
    app.touch()


def add_site_dialog(app: BrowserCommands, win: Window, key: str) -> None:
    def build(dlg: Window, c: Rect) -> list[Widget]:
        v = dlg.data["values"]
        return [
            Label("addsite.label", Rect(20, c.y + 16, 60, 28), "Site"),
            TextField(
                "addsite.field",
                Rect(80, c.y + 16, c.w - 100, 28),
                v["site"],
                lambda t: v.__setitem__("site", t),
                placeholder="[*.]example.com",
            ),
        ]

    def ok(values: dict[str, Any]) -> None:
        text = values["site"].strip()
        if text:
            app.settings.setdefault(key, []).append({"site": text})
            app.touch()

    dlg = dialogs.form_dialog(
        win, "Add a site", (440, 160), build, ok, {"site": ""}, ok_label="Add"
    )
    dlg.focus_id = "addsite.field"
