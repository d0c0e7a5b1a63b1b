"""The browser's oracle: every template of ``web_browser.yaml`` solved through the GUI.

Near misses (``Driver.mistake``):
- 'skip_commit': the last confirming step is left out (Enter in the address bar, Add /
  Done / Save, Save Changes, Change Homepage, the Remove or Delete click).
- 'wrong_place': the right thing where it does not count: the URL in the current tab
  instead of a new or private one, the bookmark in the default folder, the new name in
  the address field, the homepage typed into the address bar, the private-window search
  engine, pop-ups allowed for every site, the page zoomed instead of the default zoom,
  the file saved to the Desktop, the PDF left in Downloads, the other tab pinned.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from cua_bench.envs.sim.apps.base import AppOracle
from cua_bench.envs.sim.apps.web_browser.app import WebBrowserApp
from cua_bench.envs.sim.apps.web_browser.data import DL, page_for, site
from cua_bench.envs.sim.oracle import OracleError, first_of
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action

# Where each command lives: (menu, item) in Safari's menu bar, the item of Edge's '⋯'
# and of Firefox's '≡' menu.
COMMANDS: dict[str, dict[str, Any]] = {
    "history": {"macos": ("History", "Show All History"), "windows": "History", "linux": "History"},
    "bookmarks": {
        "macos": ("Bookmarks", "Edit Bookmarks"),
        "windows": "Favorites",
        "linux": "Bookmarks",
    },
    "settings": {"macos": ("Safari", "Settings…"), "windows": "Settings", "linux": "Settings"},
    "print": {"macos": ("File", "Print…"), "windows": "Print", "linux": "Print…"},
}
PRIVATE_KEYS = {
    "macos": ("mod", "shift", "n"),
    "windows": ("mod", "shift", "n"),
    "linux": ("mod", "shift", "p"),
}
DELETE_BOOKMARK = {"macos": "Delete", "windows": "Delete", "linux": "Delete Bookmark"}
DELETE_HISTORY = {"macos": "Delete", "windows": "Delete", "linux": "Delete Page"}
PIN = {"macos": "Pin Tab", "windows": "Pin tab", "linux": "Pin Tab"}
SAVE_LINK = {
    "macos": "Download Linked File As…",
    "windows": "Save link as",
    "linux": "Save Link As…",
}
PDF_DEST = {"macos": "Save as PDF", "windows": "Save as PDF", "linux": "Save to PDF"}
# Settings: Safari's pane, Edge's settings page, Firefox's preferences pane.
SETTINGS = {
    "homepage": {"macos": "General", "windows": "startHomeNTP", "linux": "home"},
    "search": {"macos": "Search", "windows": "privacy", "linux": "search"},
    "popups": {"macos": "Websites", "windows": "content", "linux": "privacy"},
    "downloads": {"macos": "General", "windows": "downloads", "linux": "general"},
    "zoom": {"macos": "Websites", "windows": "appearance", "linux": "general"},
    "data": {"macos": "Privacy", "windows": "content", "linux": "privacy"},
}


class WebBrowserOracle(AppOracle[WebBrowserApp]):
    """How a person solves each template of ``web_browser.yaml`` in Safari, Edge and
    Firefox."""

    near_misses = ("skip_commit", "wrong_place")
    # Templates with no 'wrong place' to put the value in (the oracle then does it right).
    no_wrong_place = frozenset(
        {"address_bar_search", "delete_bookmark", "download_location", "reopen_from_history"}
    )

    @classmethod
    def supports_wrong_place(cls, template_id: str, os: str) -> bool:
        """Edge has a single search-engine setting: no wrong place for it either."""
        if (template_id, os) == ("default_search_engine", "windows"):
            return False
        return template_id not in cls.no_wrong_place

    def has_wrong_place(self) -> bool:  # the solvers then do it right
        return self.supports_wrong_place(self.task.template_id, self.task.os)

    # ---------------------------------------------------------------- pieces

    def _browser(self) -> Iterator[Action]:
        """Focus the front browser window, launching the browser; returns it."""
        d = self.d
        yield from d.open_app(self.app.app_id)
        win = self.app.front_browser()
        if win is None:
            yield d.keys("mod", "n")
            win = self.app.front_browser()
        if win is None:
            raise OracleError("no browser window")
        yield from d.focus(win)
        return win

    @staticmethod
    def _find(items: list[dict[str, Any]], pred: Any, what: str) -> dict[str, Any]:
        found = next((item for item in items if pred(item)), None)
        if found is None:
            raise OracleError(f"the browser has no {what}")
        return found

    def _pick(self, label: str) -> Iterator[Action]:
        """Click ``label`` in the open popup menu."""
        d = self.d
        popup = d.desk.popup
        if popup is None:
            raise OracleError(f"no menu open to choose {label!r}")
        for item, r in popup.item_rects():
            if item.label == label:
                yield d.click_at(*r.center)
                return
        raise OracleError(f"no item {label!r} in the open menu")

    def _command(self, win: Window, name: str) -> Iterator[Action]:
        d = self.d
        where = COMMANDS[name][self.app.theme_name]
        if self.app.theme_name == "macos":
            yield from d.menu(win, *where)
            return
        yield from d.focus(win)
        yield d.click(win, "nav.more" if self.app.theme_name == "windows" else "nav.menu")
        yield from self._pick(where)

    def _load(self, win: Window, url: str, *, commit: bool = True) -> Iterator[Action]:
        d = self.d
        yield from d.set_field(win, "urlbar", url)
        if commit:
            yield d.keys("enter")

    def _show(self, win: Window, url: str) -> Iterator[Action]:
        """Make ``url`` the page in front: its tab if one shows it, else a new tab."""
        d = self.d
        tab = self.app.active_of(win)
        if tab and tab["url"] == url:
            return
        other = next((t for t in self.app.tabs_of(win.data["wid"]) if t["url"] == url), None)
        if other is not None:
            yield d.click(win, f"tab.{other['id']}")
            return
        yield d.keys("mod", "t")
        yield from self._load(win, url)

    def _settings(self, topic: str) -> Iterator[Action]:
        """Open the settings of ``topic``; returns the window that shows them."""
        d = self.d
        win = yield from self._browser()
        where = SETTINGS[topic][self.app.theme_name]
        yield from self._command(win, "settings")
        if self.app.theme_name == "macos":
            sw = first_of(
                (w for w in self.app.main_windows() if w.data.get("kind") == "settings"),
                "settings window",
            )
            yield from d.focus(sw)
            if self.app.ui(sw).get("pane") != where:
                yield d.click(sw, f"pane.{where}")
            return sw
        win = self.app.front_browser()
        yield from d.select_row(win, "set.nav", where)
        return win

    def _escape_dropdown(self, win: Window, widget_id: str) -> Iterator[Action]:
        """The near miss of a setting that applies at once: opened, nothing chosen."""
        d = self.d
        yield d.click(win, widget_id)
        yield d.keys("escape")

    def _save_dialog(self, win: Window, folder: str, name: str | None) -> Iterator[Action]:
        d = self.d
        dlg = d.dialog(win)
        if name is not None:
            yield from d.set_field(dlg, "save.name", name)
        if dlg.data.get("folder") != folder:
            yield from d.choose(dlg, "save.folder", folder)
        yield d.click(dlg, "save.cancel" if self.skip_commit else "save.ok")

    # ---------------------------------------------------------------- tabs, address bar

    def solve_open_in_new_tab(self, p: dict[str, Any]) -> Iterator[Action]:
        url = p["site"]["url"]
        d = self.d
        win = yield from self._browser()
        if not self.wrong_place:
            yield d.keys("mod", "t")
        yield from self._load(win, url, commit=not self.skip_commit)

    def solve_address_bar_search(self, p: dict[str, Any]) -> Iterator[Action]:
        text = p["query"]["text"]
        win = yield from self._browser()
        yield from self._load(win, text, commit=not self.skip_commit)

    def solve_private_window(self, p: dict[str, Any]) -> Iterator[Action]:
        url = p["site"]["url"]
        d = self.d
        win = yield from self._browser()
        if self.wrong_place:
            yield d.keys("mod", "t")
        else:
            yield d.keys(*PRIVATE_KEYS[self.app.theme_name])
            win = self.app.front_browser()
        yield from self._load(win, url, commit=not self.skip_commit)

    def solve_pin_tab(self, p: dict[str, Any]) -> Iterator[Action]:
        domain = p["site"]["domain"]
        d = self.d
        yield from self._browser()
        tab = self._find(self.app.tabs, lambda t: domain in t["url"], f"a tab of {domain}")
        if self.wrong_place:  # the neighbouring tab
            strip = self.app.tabs_of(tab["window"])
            tab = first_of((t for t in strip if t is not tab and not t["pinned"]), "other tab")
        win = self.app.window_for(tab["window"])
        yield from d.focus(win)
        yield d.click(win, f"tab.{tab['id']}", kind="right_click")
        if self.skip_commit:
            yield d.keys("escape")
        else:
            yield from self._pick(PIN[self.app.theme_name])

    # ---------------------------------------------------------------- bookmarks

    def solve_bookmark_to_bar(self, p: dict[str, Any]) -> Iterator[Action]:
        url, folder = p["site"]["url"], p["bar"]["folder"]
        d = self.d
        win = yield from self._browser()
        yield from self._show(win, url)
        yield d.keys("mod", "d")
        dlg = d.dialog(win)
        if not self.wrong_place:
            yield from d.choose(dlg, "bmdlg.folder", folder)
        yield d.click(dlg, "bmdlg.cancel" if self.skip_commit else "bmdlg.ok")

    def solve_bookmark_in_new_folder(self, p: dict[str, Any]) -> Iterator[Action]:
        url, folder = p["site"]["url"], p["folder"]
        d = self.d
        win = yield from self._browser()
        if self.app.theme_name == "macos":  # Safari makes folders in the bookmarks editor
            yield from d.menu(win, "Bookmarks", "Add Bookmark Folder")
            yield d.type(folder)
            yield d.keys("enter")
        yield from self._show(win, url)
        yield d.keys("mod", "d")
        dlg = d.dialog(win)
        if self.app.theme_name != "macos":
            yield d.click(dlg, "bmdlg.newfolder")
            yield from d.set_field(dlg, "bmdlg.newname", folder)
            yield d.click(dlg, "bmdlg.create")
        target = self.app.look.bar if self.wrong_place else folder
        if getattr(d.widget(dlg, "bmdlg.folder"), "value", None) != target:
            yield from d.choose(dlg, "bmdlg.folder", target)
        yield d.click(dlg, "bmdlg.cancel" if self.skip_commit else "bmdlg.ok")

    def _bookmark_editor(self, folder: str) -> Iterator[Action]:
        """Open the bookmarks manager on ``folder``; returns (window, list id)."""
        d = self.d
        win = yield from self._browser()
        yield from self._command(win, "bookmarks")
        if self.app.theme_name == "linux":
            lib = first_of(
                (w for w in self.app.main_windows() if w.data.get("kind") == "library"),
                "Library window",
            )
            yield from d.select_row(lib, "lib.tree", f"folder:{folder}")
            return lib, "lib.list"
        win = self.app.front_browser()
        yield from d.select_row(win, "bm.folders", folder)
        return win, "bm.list"

    def _bookmark_key(self, title: str) -> str:
        b = self._find(
            self.app.state["bookmarks"], lambda b: b["title"] == title, f"bookmark {title!r}"
        )
        return f"b{b['id']}"

    def solve_delete_bookmark(self, p: dict[str, Any]) -> Iterator[Action]:
        title = p["page"]["title"]
        d = self.d
        folder = self._find(self.app.state["bookmarks"], lambda b: b["title"] == title, title)[
            "folder"
        ]
        win, lst = yield from self._bookmark_editor(folder)
        key = self._bookmark_key(title)
        if self.skip_commit:
            yield from d.select_row(win, lst, key)
            return
        yield from d.context(win, lst, key, DELETE_BOOKMARK[self.app.theme_name])

    def solve_rename_bookmark(self, p: dict[str, Any]) -> Iterator[Action]:
        old, new = p["page"]["title"], p["title"]
        d = self.d
        folder = self._find(self.app.state["bookmarks"], lambda b: b["title"] == old, old)["folder"]
        win, lst = yield from self._bookmark_editor(folder)
        key = self._bookmark_key(old)
        wrong = self.wrong_place
        commit = not self.skip_commit
        if self.app.theme_name == "macos":
            yield from d.context(win, lst, key, "Edit Address" if wrong else "Rename")
            yield d.type(new)
            if commit:
                yield d.keys("enter")
        elif self.app.theme_name == "windows":
            yield from d.context(win, lst, key, "Edit")
            dlg = d.dialog(win)
            yield from d.set_field(dlg, "editfav.url" if wrong else "editfav.name", new)
            yield d.click(dlg, "form.ok" if commit else "form.cancel")
        else:
            yield from d.select_row(win, lst, key)
            yield from d.set_field(win, "lib.url" if wrong else "lib.name", new)
            if commit:
                yield d.keys("enter")

    # ---------------------------------------------------------------- history

    def _history(self, query: str) -> Iterator[Action]:
        """Open the history, search it; returns (window, list id)."""
        d = self.d
        win = yield from self._browser()
        if self.app.theme_name == "windows":
            yield d.keys("ctrl", "h")
            prefix = "hub"
        else:
            yield from self._command(win, "history")
            prefix = "lib" if self.app.theme_name == "linux" else "hist"
        if self.app.theme_name == "linux":
            win = first_of(
                (w for w in self.app.main_windows() if w.data.get("kind") == "library"),
                "Library window",
            )
            yield from d.select_row(win, "lib.tree", "History")
        yield from d.set_field(win, f"{prefix}.search", query)
        return win, f"{prefix}.list"

    def solve_remove_site_history(self, p: dict[str, Any]) -> Iterator[Action]:
        yield from self._remove_history(p["site"]["domain"])

    def _remove_history(self, domain: str, *, swap: bool = True) -> Iterator[Action]:
        d = self.d
        if swap and self.wrong_place:  # the site's data cleared, not its history
            yield from self._clear_data(domain, swap=False)
            return
        win, lst = yield from self._history(domain)
        if self.skip_commit:
            return
        for _ in range(30):
            visits = [h for h in self.app.state["history"] if domain in h["url"].casefold()]
            if not visits:
                return
            yield from d.context(
                win, lst, f"h{visits[-1]['id']}", DELETE_HISTORY[self.app.theme_name]
            )
        raise OracleError("history entries keep coming back")

    def solve_reopen_from_history(self, p: dict[str, Any]) -> Iterator[Action]:
        title = p["page"]["title"]
        d = self.d
        win, lst = yield from self._history(title)
        h = self._find(
            self.app.state["history"][::-1], lambda h: h["title"] == title, f"visit {title!r}"
        )
        key = f"h{h['id']}"
        if self.skip_commit:
            if self.app.theme_name != "windows":  # Edge's hub opens on a click
                yield from d.select_row(win, lst, key)
            return
        kind = "click" if self.app.theme_name == "windows" else "double_click"
        yield from d.select_row(win, lst, key, kind=kind)

    # ---------------------------------------------------------------- settings

    def solve_set_homepage(self, p: dict[str, Any]) -> Iterator[Action]:
        url = p["site"]["url"]
        d = self.d
        commit = not self.skip_commit
        if self.wrong_place:  # typed into the address bar: visited, not set
            win = yield from self._browser()
            yield from self._load(win, url)
            return
        win = yield from self._settings("homepage")
        if self.app.theme_name == "macos":
            yield from d.set_field(win, "prefs.homepage", url)
            yield d.keys("enter")
            yield d.click(d.dialog(win), "confirm.change" if commit else "confirm.dont")
        elif self.app.theme_name == "windows":
            field = win.widget("set.home_field")
            if field is None or not field.enabled:
                yield d.click(win, "set.home.url")
            yield from d.set_field(win, "set.home_field", url)
            if commit:
                yield d.click(win, "set.home_save")
        else:
            if getattr(d.widget(win, "set.home_mode"), "value", None) != "Custom URLs…":
                yield from d.choose(win, "set.home_mode", "Custom URLs…")
            yield from d.set_field(win, "set.home_field", url)
            if commit:
                yield d.keys("enter")

    def solve_default_search_engine(self, p: dict[str, Any]) -> Iterator[Action]:
        engine = p["engine"]
        d = self.d
        win = yield from self._settings("search")
        look = self.app.theme_name
        field = {"macos": "prefs.engine", "windows": "set.engine", "linux": "set.engine"}[look]
        if look == "windows":
            yield d.click(win, "set.link.search")
        if self.wrong_place and look == "macos":
            field = "prefs.private_engine"
        elif self.wrong_place and look == "linux":
            yield d.click(win, "set.private_engine_on")
            field = "set.private_engine"
        if self.skip_commit:
            yield from self._escape_dropdown(win, field)
        else:
            yield from d.choose(win, field, engine)

    def solve_allow_popups_for_site(self, p: dict[str, Any]) -> Iterator[Action]:
        target = p["site"]
        d = self.d
        domain, look = target["domain"], self.app.theme_name
        commit = not self.skip_commit
        if look == "macos":  # Safari lists the websites that are open
            win = yield from self._browser()
            if site(target["url"]) not in self.app.open_sites():
                yield d.keys("mod", "t")
                yield from self._load(win, target["url"])
        win = yield from self._settings("popups")
        if look == "macos":
            yield from d.select_row(win, "ws.sections", "Pop-up Windows")
            if self.wrong_place:
                yield from d.choose(win, "ws.default", "Allow")
            elif commit:
                yield from d.choose(win, f"ws.value.{site(target['url'])}", "Allow")
            else:
                yield from self._escape_dropdown(win, f"ws.value.{site(target['url'])}")
        elif look == "windows":
            yield d.click(win, "set.link.popups")
            if self.wrong_place:
                yield d.click(win, "set.popups_block")
                return
            yield d.click(win, "set.popups_allow_add")
            dlg = d.dialog(win)
            yield from d.set_field(dlg, "addsite.field", domain)
            yield d.click(dlg, "form.ok" if commit else "form.cancel")
        else:
            if self.wrong_place:
                yield d.click(win, "set.popups_block")
                return
            yield d.click(win, "set.popups_exceptions")
            dlg = d.dialog(win)
            yield from d.set_field(dlg, "ex.field", domain)
            yield d.click(dlg, "ex.allow")
            yield d.click(dlg, "ex.save" if commit else "ex.cancel")

    def solve_download_location(self, p: dict[str, Any]) -> Iterator[Action]:
        path = p["folder"]["path"]
        d = self.d
        rel = path[2:]
        win = yield from self._settings("downloads")
        commit = not self.skip_commit
        if self.app.theme_name == "macos":
            if rel in ("Desktop", "Documents", "Pictures") and commit:
                yield from d.choose(win, "prefs.download_location", rel)
                return
            yield from d.choose(win, "prefs.download_location", "Other…")
        else:
            yield d.click(
                win, "set.dl_change" if self.app.theme_name == "windows" else "set.dl_browse"
            )
        dlg = d.dialog(win)
        yield from d.select_row(dlg, "folders.list", rel)
        yield d.click(dlg, "folders.ok" if commit else "folders.cancel")

    def solve_default_zoom(self, p: dict[str, Any]) -> Iterator[Action]:
        zoom = int(p["zoom"])
        d = self.d
        if self.wrong_place:  # Command/Ctrl + on the page: that site's own zoom
            win = yield from self._browser()
            for _ in range(20):
                tab = self.app.active_of(win)
                if self.app.zoom_of(tab["url"]) >= zoom:
                    return
                yield d.keys("mod", "=")
            return
        win = yield from self._settings("zoom")
        field = "set.zoom"
        if self.app.theme_name == "macos":
            yield from d.select_row(win, "ws.sections", "Page Zoom")
            field = "ws.default"
        if self.skip_commit:
            yield from self._escape_dropdown(win, field)
        else:
            yield from d.choose(win, field, f"{zoom}%")

    def solve_clear_site_data(self, p: dict[str, Any]) -> Iterator[Action]:
        yield from self._clear_data(p["site"]["domain"])

    def _clear_data(self, domain: str, *, swap: bool = True) -> Iterator[Action]:
        d = self.d
        if swap and self.wrong_place:  # the site's history deleted, not its data
            yield from self._remove_history(domain, swap=False)
            return
        win = yield from self._settings("data")
        commit = not self.skip_commit
        ids = lambda: [c["id"] for c in self.app.state["cookies"] if c["domain"] == domain]  # noqa: E731
        if self.app.theme_name == "windows":
            yield d.click(win, "set.link.cookies")
            yield d.click(win, "set.link.sitedata")
            yield from d.set_field(win, "set.cookie_search", domain)
            while commit and ids():
                yield d.click(win, f"set.cookie_delete.{ids()[0]}")
            return
        button = "prefs.manage_data" if self.app.theme_name == "macos" else "set.manage_data"
        yield d.click(win, button)
        dlg = d.dialog(win)
        prefix = "wd" if self.app.theme_name == "macos" else "md"
        yield from d.set_field(dlg, f"{prefix}.search", domain)
        pending = ids()
        for cid in pending:
            yield from d.select_row(dlg, f"{prefix}.list", f"c{cid}")
            if commit or self.app.theme_name == "linux":  # Firefox: removals wait for Save
                yield d.click(dlg, f"{prefix}.remove")
        if self.app.theme_name == "macos":
            yield d.click(dlg, "wd.done")
        else:
            yield d.click(dlg, "md.save" if commit else "md.cancel")

    # ---------------------------------------------------------------- files

    def solve_download_file(self, p: dict[str, Any]) -> Iterator[Action]:
        url = p["url"]
        d = self.d
        win = yield from self._browser()
        commit = not self.skip_commit
        if self.wrong_place:  # 'Save link as' to the Desktop
            yield from self._load(win, DL)
            page = self.app.active_of(win)
            links = [u for _, u in page_for(page["url"], self.app.look).links]
            yield d.click(win, f"page.link.{links.index(url)}", kind="right_click")
            yield from self._pick(SAVE_LINK[self.app.theme_name])
            yield from self._save_dialog(win, "Desktop", None)
            return
        is_pdf = url.lower().endswith(".pdf")
        yield from self._load(win, url, commit=commit or is_pdf)
        if is_pdf and commit:
            yield d.click(win, "pdf.download")

    def solve_save_page_pdf(self, p: dict[str, Any]) -> Iterator[Action]:
        domain, file = p["site"]["domain"], p["file"]
        d = self.d
        win = yield from self._browser()
        tab = self.app.active_of(win)
        if tab is None or domain not in tab["url"]:
            other = self._find(self.app.tabs, lambda t: domain in t["url"], f"a tab of {domain}")
            win = self.app.window_for(other["window"])
            yield from d.focus(win)
            yield d.click(win, f"tab.{other['id']}")
        folder = "Downloads" if self.wrong_place else "Documents"
        if self.app.theme_name == "macos":
            yield from d.menu(win, "File", "Export as PDF…")
        else:
            yield d.keys("mod", "p")
            dlg = d.dialog(win)
            yield from d.choose(dlg, "print.dest", PDF_DEST[self.app.theme_name])
            yield d.click(dlg, "print.ok")
        yield from self._save_dialog(win, folder, file)
