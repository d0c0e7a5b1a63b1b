"""Safari's Settings window, built from ``settings`` on every rebuild (General, Search,
Privacy, Websites panes), with the Manage Website Data sheet. Each control changes the
setting the way the real one does: at once, or after the Change Homepage question."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.web_browser.data import is_internal, site
from cua_bench.envs.sim.apps.web_browser.views import browser_dialogs, settings_page
from cua_bench.envs.sim.apps.web_browser.views.commands import BrowserCommands
from cua_bench.envs.sim.apps.web_browser.views.settings_page import Stack
from cua_bench.envs.sim.apps.web_browser.widgets import Link
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.text import text_width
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

SAFARI_PANES = (
    "General",
    "Tabs",
    "AutoFill",
    "Passwords",
    "Search",
    "Security",
    "Privacy",
    "Websites",
    "Extensions",
    "Advanced",
)
SAFARI_WEBSITES = (
    "Reader",
    "Content Blockers",
    "Auto-Play",
    "Page Zoom",
    "Camera",
    "Microphone",
    "Screen Sharing",
    "Location",
    "Downloads",
    "Notifications",
    "Pop-up Windows",
)
POPUP_CHOICES = ("Block and Notify", "Block", "Allow")


def build_safari_settings(app: BrowserCommands, win: Window) -> Widget:
    c = win.content()
    ui = app.ui(win)
    pane = ui.get("pane", "General")
    if win.title != pane:
        win.title = pane
    out: list[Widget] = [
        Panel(
            "prefs.toolbar",
            Rect(c.x, c.y, c.w, 56),
            color=win.theme.color("sidebar"),
            border=win.theme.color("button_border"),
        )
    ]
    x = c.x + 10
    for name in SAFARI_PANES:
        w = max(62, text_width(name, 12) + 16)
        if name == pane:
            out.append(
                Panel(f"pane.{name}.hl", Rect(x, c.y + 8, w, 40), color=(220, 220, 226), radius=6)
            )
        out.append(
            Link(
                f"pane.{name}",
                Rect(x + 8, c.y + 8, w - 16, 40),
                name,
                lambda n=name: _safari_pane(app, win, n),
                size=12,
                underline=False,
                color=win.theme.color("accent") if name == pane else win.theme.color("text"),
            )
        )
        x += w + 4
    body = Rect(c.x + 40, c.y + 76, c.w - 80, c.h - 96)
    builder = {
        "General": _safari_general,
        "Search": _safari_search,
        "Privacy": _safari_privacy,
        "Websites": _safari_websites,
    }.get(pane)
    if builder is None:
        out.append(
            Label(
                "prefs.note",
                Rect(body.x, body.y, body.w, 24),
                f"{pane}: nothing to change here in this simulated browser.",
                color=win.theme.color("muted"),
            )
        )
    else:
        out += builder(app, win, body)
    return Panel("prefs", c, out)


def _safari_pane(app: BrowserCommands, win: Window, name: str) -> None:
    settings_page.drop_drafts(app, win)
    app.ui(win)["pane"] = name
    app.touch()


def _safari_general(app: BrowserCommands, win: Window, r: Rect) -> list[Widget]:
    st, ui = app.settings, app.ui(win)
    s = Stack(r.x, r.y, r.w)
    width = 300
    s.row(
        "prefs.opens_label",
        "Safari opens with:",
        lambda rr: Dropdown(
            "prefs.opens",
            rr,
            ["A new window", "All windows from last session"],
            st.get("opens_with", "A new window"),
            lambda v: app.set_setting("opens_with", v),
        ),
        width,
    )
    s.row(
        "prefs.newwin_label",
        "New windows open with:",
        lambda rr: Dropdown(
            "prefs.newwin",
            rr,
            ["Start Page", "Homepage", "Empty Page", "Same Page"],
            st.get("new_windows_open_with", "Start Page"),
            lambda v: app.set_setting("new_windows_open_with", v),
        ),
        width,
    )
    s.row(
        "prefs.newtab_label",
        "New tabs open with:",
        lambda rr: Dropdown(
            "prefs.newtab",
            rr,
            ["Start Page", "Homepage", "Empty Page", "Same Page"],
            st.get("new_tabs_open_with", "Start Page"),
            lambda v: app.set_setting("new_tabs_open_with", v),
        ),
        width,
    )
    draft = ui.get("draft.homepage", st["homepage"])

    def commit() -> None:
        text = ui.get("draft.homepage", draft).strip()
        if not text or text == st["homepage"]:
            return
        url = text if "://" in text else "https://" + text
        dialogs.confirm_dialog(
            win,
            "Are you sure you want to change your homepage?",
            [
                (
                    "dont",
                    "Don't Change",
                    lambda: (ui.pop("draft.homepage", None), app.touch()),
                    False,
                ),
                (
                    "change",
                    "Change Homepage",
                    lambda: (ui.pop("draft.homepage", None), app.set_setting("homepage", url)),
                    True,
                ),
            ],
        )

    s.row(
        "prefs.homepage_label",
        "Homepage:",
        lambda rr: TextField(
            "prefs.homepage",
            rr,
            draft,
            lambda t: ui.__setitem__("draft.homepage", t),
            on_submit=commit,
        ),
        width,
    )
    s.add(
        Button(
            "prefs.homepage_current",
            Rect(s.x + s.w - width, s.y - 4, 170, 28),
            "Set to Current Page",
            lambda: _safari_current_page(app, win),
        )
    )
    s.row(
        "prefs.history_label",
        "Remove history items:",
        lambda rr: Dropdown(
            "prefs.history",
            rr,
            [
                "After one day",
                "After one week",
                "After two weeks",
                "After one month",
                "After one year",
                "Manually",
            ],
            st.get("remove_history", "After one year"),
            lambda v: app.set_setting("remove_history", v),
        ),
        width,
    )
    folder = st["download_folder"]
    options = ["Downloads", "Desktop", "Documents", "Pictures"]
    shown = paths.name(folder)
    if paths.norm(folder) not in ("~/" + o for o in options):
        options.append(shown)
    options.append("Other…")

    def pick(option: str) -> None:
        if option == "Other…":
            browser_dialogs.choose_folder_dialog(app, win)
        elif option != shown:
            app.set_setting("download_folder", "~/" + option)

    s.row(
        "prefs.dl_label",
        "File download location:",
        lambda rr: Dropdown("prefs.download_location", rr, options, shown, pick),
        width,
    )
    s.row(
        "prefs.dl_remove_label",
        "Remove download list items:",
        lambda rr: Dropdown(
            "prefs.dl_remove",
            rr,
            ["After one day", "When Safari quits", "Upon successful download", "Manually"],
            st.get("remove_downloads", "After one day"),
            lambda v: app.set_setting("remove_downloads", v),
        ),
        width,
    )
    return s.out


def _safari_current_page(app: BrowserCommands, win: Window) -> None:
    front = app.front_browser()
    tab = app.active_of(front) if front else None
    if tab and not is_internal(tab["url"]):
        app.ui(win)["draft.homepage"] = tab["url"]
        app.touch()


def _safari_search(app: BrowserCommands, win: Window, r: Rect) -> list[Widget]:
    st = app.settings
    s = Stack(r.x, r.y, r.w)
    s.row(
        "prefs.engine_label",
        "Search engine:",
        lambda rr: Dropdown(
            "prefs.engine",
            rr,
            app.look.engines,
            st["default_search_engine"],
            lambda e: app.set_setting("default_search_engine", e),
        ),
        260,
    )
    s.row(
        "prefs.private_engine_label",
        "Private Browsing search engine:",
        lambda rr: Dropdown(
            "prefs.private_engine",
            rr,
            ["Use Default", *app.look.engines],
            st.get("private_search_engine") or "Use Default",
            lambda e: app.set_setting("private_search_engine", "" if e == "Use Default" else e),
        ),
        260,
    )
    s.line(
        lambda rr: Checkbox(
            "prefs.suggestions",
            rr,
            "Include search engine suggestions",
            st.get("suggest", True),
            lambda v: app.set_setting("suggest", v),
        ),
        h=24,
    )
    s.line(
        lambda rr: Checkbox(
            "prefs.quick_search",
            rr,
            "Enable Quick Website Search",
            st.get("quick_search", True),
            lambda v: app.set_setting("quick_search", v),
        ),
        h=24,
    )
    return s.out


def _safari_privacy(app: BrowserCommands, win: Window, r: Rect) -> list[Widget]:
    st = app.settings
    s = Stack(r.x, r.y, r.w)
    s.line(
        lambda rr: Checkbox(
            "prefs.tracking",
            rr,
            "Prevent cross-site tracking",
            st.get("tracking", True),
            lambda v: app.set_setting("tracking", v),
        ),
        h=24,
    )
    s.line(
        lambda rr: Checkbox(
            "prefs.hide_ip",
            rr,
            "Hide IP address from trackers",
            st.get("hide_ip", True),
            lambda v: app.set_setting("hide_ip", v),
        ),
        h=24,
    )
    s.add(
        Label("prefs.data_label", Rect(s.x, s.y, 260, 28), "Cookies and website data:"),
        Button(
            "prefs.manage_data",
            Rect(s.x + 270, s.y, 220, 28),
            "Manage Website Data…",
            lambda: safari_website_data(app, win),
        ),
    )
    s.line(
        lambda rr: Checkbox(
            "prefs.block_cookies",
            rr,
            "Block all cookies",
            st.get("block_cookies", False),
            lambda v: app.set_setting("block_cookies", v),
        ),
        h=24,
    )
    return s.out


def safari_website_data(app: BrowserCommands, win: Window) -> None:
    """Manage Website Data: Remove takes effect at once; Done closes the sheet."""
    v: dict[str, Any] = {"search": "", "selected": None}

    def view(dlg: Window) -> Widget:
        c = dlg.content()
        rows = settings_page.cookie_rows(app, v["search"])

        def remove() -> None:
            if v["selected"]:
                app.delete_cookies({int(v["selected"][1:])})
                v["selected"] = None

        done = lambda: dialogs.close_dialog(dlg)  # noqa: E731
        dlg.data["submit"], dlg.data["cancel"] = done, done
        return Panel(
            "wd",
            c,
            [
                Label(
                    "wd.note",
                    Rect(20, c.y + 10, c.w - 260, 40),
                    "These websites have stored data that can be used to track your browsing.",
                    size=12,
                ),
                TextField(
                    "wd.search",
                    Rect(c.w - 230, c.y + 14, 210, 28),
                    v["search"],
                    lambda t: v.__setitem__("search", t),
                    placeholder="Search",
                ),
                ListView(
                    "wd.list",
                    Rect(20, c.y + 56, c.w - 40, c.h - 120),
                    [Row(f"c{cc['id']}", [cc["domain"], "Cookies, Local Storage"]) for cc in rows],
                    columns=[("Website", 300), ("Data", 200)],
                    selected=v["selected"],
                    on_select=lambda k: v.__setitem__("selected", k),
                    empty_text="No website data",
                ),
                Button("wd.remove", Rect(20, c.bottom - 48, 100, 30), "Remove", remove),
                Button(
                    "wd.remove_all",
                    Rect(130, c.bottom - 48, 120, 30),
                    "Remove All",
                    lambda: app.delete_cookies({cc["id"] for cc in rows}),
                ),
                Button(
                    "wd.done",
                    Rect(c.w - 116, c.bottom - 48, 96, 30),
                    "Done",
                    done,
                    primary=True,
                ),
            ],
        )

    dialogs.open_dialog(win, "", (600, 440), view, {})


def _safari_websites(app: BrowserCommands, win: Window, r: Rect) -> list[Widget]:
    ui, st = app.ui(win), app.settings
    section = ui.get("ws.section", "Reader")
    out: list[Widget] = [
        ListView(
            "ws.sections",
            Rect(r.x - 20, r.y, 200, r.h),
            [Row(n, [n]) for n in SAFARI_WEBSITES],
            selected=section,
            on_select=lambda k: ui.__setitem__("ws.section", k),
            row_height=26,
        )
    ]
    x, w = r.x + 200, r.w - 200
    open_sites = app.open_sites()
    if section == "Pop-up Windows":
        configured = [site("https://" + e["site"].split("://")[-1]) for e in st["popup_exceptions"]]
        value = lambda s: "Allow" if app.allows_popups(s) else "Block and Notify"  # noqa: E731
        choose = lambda s: lambda o: app.set_popup_allowed(s, o == "Allow")  # noqa: E731
        options, default = (
            list(POPUP_CHOICES),
            ("Block and Notify" if st["block_popups"] else "Allow"),
        )
        on_default = lambda o: app.set_setting("block_popups", o != "Allow")  # noqa: E731
        heading = "Allow pop-up windows on the websites below:"
    elif section == "Page Zoom":
        configured = [z["site"] for z in st["site_zoom"] if "." in z["site"]]
        value = lambda s: f"{app.zoom_of('https://' + s)}%"  # noqa: E731
        choose = lambda s: lambda o: app.set_site_zoom(s, int(o[:-1]))  # noqa: E731
        options, default = [f"{z}%" for z in app.look.zoom_steps], f"{st['default_zoom']}%"
        on_default = lambda o: app.set_setting("default_zoom", int(o[:-1]))  # noqa: E731
        heading = "Control the page zoom on the websites below:"
    else:
        perms = st.setdefault("site_perms", {}).setdefault(section, {})
        configured = []
        options = (
            ["Off", "On"] if section in ("Reader", "Content Blockers") else ["Ask", "Deny", "Allow"]
        )
        value = lambda s: perms.get(s, options[0])  # noqa: E731
        choose = lambda s: lambda o: (perms.__setitem__(s, o), app.touch())  # noqa: E731
        default = perms.get("__other__", options[0])
        on_default = lambda o: (perms.__setitem__("__other__", o), app.touch())  # noqa: E731
        heading = f"{section} on the websites below:"
    s = Stack(x, r.y, w)
    s.text("ws.heading", heading)
    groups = [
        ("Currently Open Websites", open_sites),
        ("Configured Websites", [c for c in configured if c not in open_sites]),
    ]
    for gi, (title, sites) in enumerate(groups):
        if not sites:
            continue
        s.text(f"ws.group.{gi}", title, muted=True)
        for name in sites:
            if s.y + 36 > r.bottom - 44:  # the rest would cover the default's row
                break
            s.row(
                f"ws.site.{name}",
                name,
                lambda rr, n=name: Dropdown(f"ws.value.{n}", rr, options, value(n), choose(n)),
                180,
            )
    if not open_sites and not configured:
        s.text("ws.none", "No websites are open.", muted=True)
    s.y = max(s.y, r.bottom - 40)
    s.row(
        "ws.default_label",
        "When visiting other websites:",
        lambda rr: Dropdown("ws.default", rr, options, default, on_default),
        180,
    )
    return out + s.out
