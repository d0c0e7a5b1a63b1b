"""Safari / Microsoft Edge / Firefox (row 2): a browser with a URL bar and local pages.

State (``tasks/templates/web_browser.yaml``): ``tabs`` (every open tab of every window:
url, title, pinned, private, plus its id, window and back / forward lists),
``active_tab`` (the front window's current tab), ``bookmarks`` (title, url, folder),
``history``, ``cookies`` (site data per domain), ``downloads`` and ``settings``
(homepage, default_search_engine, block_popups, popup_exceptions, default_zoom,
download_folder, and what the settings pages show besides: private_search_engine,
site_zoom, popup_blocked, show_home_button). ``windows`` lists the browser windows (id,
private, active tab); ``folders`` the folders the user made.

Browser windows are built from ``windows`` and ``tabs`` on every sync. Safari's Settings
and Firefox's Library are windows of their own; Edge's and Firefox's settings are pages
(``edge://settings``, ``about:preferences``) in a tab, as in the real browsers.
"""

from __future__ import annotations

import random
from typing import Any

from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.apps.web_browser.data import (
    DISTRACTORS,
    LOOKS,
    POOL_VISITS,
    SEED_DOWNLOADS,
    SEED_FOLDERS,
    Look,
    file_name,
    is_download,
    is_internal,
    page_for,
    resolve,
    site,
)
from cua_bench.envs.sim.apps.web_browser.views import library, menus, safari_settings, window
from cua_bench.envs.sim.widgets import Menu, MenuItem, Widget
from cua_bench.envs.sim.window import Window


class WebBrowserApp(App):
    app_id = "web_browser"
    icon_color = (30, 136, 229)
    icon_glyph = "◎"
    default_size = (1000, 650)

    def __init__(self, desktop: Any, name: str) -> None:
        self._written_url: str | None = None
        super().__init__(desktop, name)

    @property
    def look(self) -> Look:
        return LOOKS[self.theme_name]

    # ---------------------------------------------------------------- state

    def initial_state(self) -> dict[str, Any]:
        look = LOOKS[self.desktop.theme.name]
        return {
            "tabs": [],
            "windows": [],
            "active_tab": {"url": "", "title": ""},
            "bookmarks": [],
            "folders": [],
            "history": [],
            "cookies": [],
            "downloads": [],
            "settings": {
                "homepage": look.homepage,
                "default_search_engine": look.engine,
                "private_search_engine": "",
                "block_popups": True,
                "popup_exceptions": [],
                "popup_blocked": [],
                "default_zoom": 100,
                "site_zoom": [],
                "download_folder": "~/Downloads",
                "show_home_button": self.desktop.theme.name == "linux",
                "new_tabs_open_with": "Start Page",
            },
            "next_id": 1,
        }

    def seed(self, rng: random.Random) -> None:
        look = self.look
        sites = list(DISTRACTORS)
        rng.shuffle(sites)
        folders = [look.bar] * rng.randint(2, 3) + list(look.folders[1:])
        if rng.random() < 0.5:
            folder = rng.choice(SEED_FOLDERS)
            self.state["folders"].append(folder)
            folders.append(folder)
        for folder, (title, url) in zip(folders, sites, strict=False):
            self.state["bookmarks"].append({"title": title, "url": url, "folder": folder})
        visits = rng.sample(sites, k=rng.randint(3, 5)) + rng.sample(
            POOL_VISITS, k=rng.randint(1, 3)
        )
        rng.shuffle(visits)
        self.state["history"] += [{"url": u, "title": t} for t, u in visits]
        self.state["cookies"] += [
            {"domain": site(u)} for _, u in rng.sample(sites, k=rng.randint(3, 6))
        ]
        for name in rng.sample(SEED_DOWNLOADS, k=rng.randint(0, 2)):
            path = "~/Downloads/" + name
            self.desktop.fs.write(path, f"Downloaded file {name}\n")
            url = "https://files.example.org/" + name
            self.state["downloads"].append({"file": name, "url": url, "folder": "~/Downloads"})
        if rng.random() < 0.4:
            self.state["settings"]["popup_exceptions"].append({"site": "secure.mybank.com"})

    # -- collections

    @property
    def tabs(self) -> list[dict[str, Any]]:
        return self.state["tabs"]

    @property
    def settings(self) -> dict[str, Any]:
        return self.state["settings"]

    def new_id(self) -> int:
        n = int(self.state.get("next_id", 1))
        self.state["next_id"] = n + 1
        return n

    def folders(self) -> list[str]:
        """Every bookmark folder the browser shows: the built-in ones, then the user's."""
        return list(self.look.folders) + [
            f for f in self.state["folders"] if f not in self.look.folders
        ]

    def tabs_of(self, wid: int) -> list[dict[str, Any]]:
        """A window's tabs in strip order: pinned tabs first."""
        tabs = [t for t in self.tabs if t.get("window") == wid]
        return [t for t in tabs if t.get("pinned")] + [t for t in tabs if not t.get("pinned")]

    def record(self, wid: int | None) -> dict[str, Any] | None:
        return next((r for r in self.state["windows"] if r["id"] == wid), None)

    def tab_by_id(self, tid: int | None) -> dict[str, Any] | None:
        return next((t for t in self.tabs if t["id"] == tid), None)

    def active_of(self, win: Window) -> dict[str, Any] | None:
        rec = self.record(win.data.get("wid"))
        return self.tab_by_id(rec["active"]) if rec else None

    # ---------------------------------------------------------------- sync

    def sync(self) -> None:
        raise_wid = self._normalize()
        for rec in self.state["windows"]:
            if self.window_for(rec["id"]) is None:
                self.open_window("", data={"kind": "browser", "wid": rec["id"]})
        for win in self.browser_windows():
            if self.record(win.data["wid"]) is None:
                self.desktop.close_window(win)
        if raise_wid is not None:
            win = self.window_for(raise_wid)
            if win is not None and self.desktop.focused_window is not win:
                self.desktop.raise_window(win)
        for win in self.browser_windows():
            title = window.window_title(self, win)
            if win.title != title:
                win.title = title
                win.invalidate()
        self._write_active()

    def _normalize(self) -> int | None:
        """Give tabs and items ids and windows (setups add bare items); returns the
        window to raise when a setup named the active tab."""
        st = self.state
        for tab in self.tabs:
            if "id" not in tab:  # a tab a setup opened: it shows its page's title once loaded
                tab["id"] = self.new_id()
                tab["title"] = page_for(tab.get("url", ""), self.look).title
            tab["pinned"], tab["private"] = bool(tab.get("pinned")), bool(tab.get("private"))
            tab.setdefault("back", [])
            tab.setdefault("forward", [])
            rec = self.record(tab.get("window"))
            if rec is None or rec["private"] != tab["private"]:
                rec = next((r for r in st["windows"] if r["private"] == tab["private"]), None)
                if rec is None:
                    rec = {"id": self.new_id(), "private": tab["private"], "active": None}
                    st["windows"].append(rec)
                tab["window"] = rec["id"]
        st["windows"] = [r for r in st["windows"] if self.tabs_of(r["id"])]
        for rec in st["windows"]:
            ids = [t["id"] for t in self.tabs_of(rec["id"])]
            if rec.get("active") not in ids:
                rec["active"] = ids[-1]
        for key in ("history", "bookmarks", "cookies", "downloads"):
            for item in st[key]:
                item.setdefault("id", self.new_id())
        for b in st["bookmarks"]:
            if b.get("folder") not in self.look.folders and b.get("folder") not in st["folders"]:
                st["folders"].append(b["folder"])
        want = st.get("active_tab", {}).get("url")
        if want is not None and want != self._written_url:
            tab = next((t for t in reversed(self.tabs) if t["url"] == want), None)
            if tab is not None:
                rec = self.record(tab["window"])
                rec["active"] = tab["id"]
                return rec["id"]
        return None

    def _write_active(self) -> None:
        win = self.front_browser()
        tab = self.active_of(win) if win else None
        active = self.state.setdefault("active_tab", {})
        active["url"] = tab["url"] if tab else ""
        active["title"] = tab["title"] if tab else ""
        self._written_url = active["url"]

    # ---------------------------------------------------------------- windows

    def open_window(
        self,
        title: str,
        *,
        rng: random.Random | None = None,
        size: tuple[int, int] | None = None,
        data: dict[str, Any] | None = None,
    ) -> Window:
        """Every window of the browser (Safari's Settings and Firefox's Library too) has
        the browser's chrome: a :class:`~.views.window.BrowserWindow`."""
        win = window.BrowserWindow(
            self.desktop,
            self,
            self.desktop.new_id(f"{self.app_id}-"),
            title,
            self.place(size, rng),
            data=data,
        )
        return self.desktop.add_window(win)

    def browser_windows(self) -> list[Window]:
        return [w for w in self.main_windows() if w.data.get("kind") == "browser"]

    def window_for(self, wid: int) -> Window | None:
        return next((w for w in self.browser_windows() if w.data["wid"] == wid), None)

    def front_browser(self) -> Window | None:
        wins = self.browser_windows()
        shown = [w for w in wins if not w.minimized]
        return (shown or wins or [None])[-1]

    def new_window(self, *, private: bool = False, url: str | None = None) -> Window:
        rec = {"id": self.new_id(), "private": private, "active": None}
        self.state["windows"].append(rec)
        tab = self._add_tab(rec, self.look.private_newtab if private else self.look.newtab)
        home_first = self.theme_name == "linux" or (
            self.settings.get("new_windows_open_with") == "Homepage"
        )  # Firefox opens new windows on the homepage; Safari when told to
        if url or (home_first and not private):
            self.navigate(tab, url or self.settings.get("homepage") or self.look.newtab)
        self.sync()
        win = self.window_for(rec["id"])
        assert win is not None
        self.desktop.raise_window(win)
        self.focus_urlbar(win)
        return win

    def open_main(self, rng: random.Random | None = None) -> Window:
        rec = {"id": self.new_id(), "private": False, "active": None}
        self.state["windows"].append(rec)
        if rng is not None and rng.random() < 0.5:
            title, url = rng.choice(DISTRACTORS)
            self.navigate(self._add_tab(rec, url), url)
        home = self.settings.get("homepage") or self.look.newtab
        self.navigate(self._add_tab(rec, self.look.newtab), home)
        win = self.open_window("", rng=rng, data={"kind": "browser", "wid": rec["id"]})
        self.sync()
        return win

    def activate(self) -> None:
        """The Dock / taskbar icon brings a browser window forward (not the Library)."""
        win = self.front_browser()
        if win is not None:
            self.desktop.raise_window(win)
        else:
            self.open_main()

    def target_browser(self, win: Window | None) -> Window:
        """The browser window a command acts on: ``win`` itself, else the front one."""
        if win is not None and win.data.get("kind") == "browser" and not win.closed:
            return win
        return self.front_browser() or self.new_window()

    def request_close(self, win: Window) -> None:
        if win.is_dialog:
            return self.dialog_cancel(win)
        if win.data.get("kind") == "browser":
            wid = win.data["wid"]
            self.state["tabs"] = [t for t in self.tabs if t.get("window") != wid]
            self.state["windows"] = [r for r in self.state["windows"] if r["id"] != wid]
        self.desktop.close_window(win)
        self.sync()

    # ---------------------------------------------------------------- tabs

    def _add_tab(self, rec: dict[str, Any], url: str) -> dict[str, Any]:
        tab = {
            "url": url,
            "title": page_for(url, self.look).title if url else self.look.newtab_title,
            "pinned": False,
            "private": rec["private"],
            "id": self.new_id(),
            "window": rec["id"],
            "back": [],
            "forward": [],
        }
        self.tabs.append(tab)
        rec["active"] = tab["id"]
        return tab

    def new_tab(self, win: Window | None, url: str | None = None) -> dict[str, Any]:
        win = self.target_browser(win)
        rec = self.record(win.data["wid"])
        private = rec["private"]
        start = self.look.private_newtab if private else self.look.newtab
        if not private and self.settings.get("new_tabs_open_with") == "Homepage":
            start = self.settings.get("homepage") or start
        tab = self._add_tab(rec, start)
        if url:
            self.navigate(tab, url)
        self.desktop.raise_window(win)
        if not url:
            self.focus_urlbar(win)
        self.touch()
        return tab

    def select_tab(self, win: Window, tab: dict[str, Any]) -> None:
        rec = self.record(win.data["wid"])
        rec["active"] = tab["id"]
        self.ui(win).pop("overlay", None)
        self.touch()

    def close_tab(self, win: Window, tab: dict[str, Any] | None = None) -> None:
        win = self.target_browser(win)
        tab = tab or self.active_of(win)
        if tab is None:
            return
        strip = self.tabs_of(win.data["wid"])
        rec = self.record(win.data["wid"])
        if rec["active"] == tab["id"] and len(strip) > 1:
            i = strip.index(tab)
            rec["active"] = strip[i + 1 if i + 1 < len(strip) else i - 1]["id"]
        self.tabs.remove(tab)
        self.sync()
        self.touch()

    def set_pinned(self, tab: dict[str, Any], pinned: bool) -> None:
        tab["pinned"] = pinned
        self.touch()

    def duplicate_tab(self, win: Window, tab: dict[str, Any]) -> None:
        self.new_tab(win, tab["url"])

    def move_tab_to_new_window(self, win: Window, tab: dict[str, Any]) -> None:
        rec = {"id": self.new_id(), "private": tab["private"], "active": tab["id"]}
        self.state["windows"].append(rec)
        tab["window"] = rec["id"]
        self.sync()
        self.touch()

    # ---------------------------------------------------------------- navigation

    def navigate(self, tab: dict[str, Any], url: str, *, push: bool = True) -> None:
        """Load ``url`` in ``tab``: a download link saves the file and leaves the page."""
        url = url.strip()
        if is_download(url) and not url.lower().endswith(".pdf"):
            self.download(url)  # the page stays; the address bar shows it again
            for win in self.browser_windows():
                win.data.setdefault("drafts", {}).pop(tab["id"], None)
            return
        if push and tab["url"] != url:
            tab["back"].append(tab["url"])
            tab["forward"].clear()
        tab["url"] = url
        tab["title"] = page_for(url, self.look).title
        if not tab["private"] and not is_internal(url):
            history = self.state["history"]
            if not history or history[-1]["url"] != url:
                history.append({"url": url, "title": tab["title"], "id": self.new_id()})
            domain = site(url)
            if domain and not any(c["domain"] == domain for c in self.state["cookies"]):
                self.state["cookies"].append({"domain": domain, "id": self.new_id()})
        for win in self.browser_windows():
            win.data.setdefault("drafts", {}).pop(tab["id"], None)
        self.touch()

    def go_back(self, win: Window) -> None:
        tab = self.active_of(self.target_browser(win))
        if tab and tab["back"]:
            tab["forward"].append(tab["url"])
            self.navigate(tab, tab["back"].pop(), push=False)

    def go_forward(self, win: Window) -> None:
        tab = self.active_of(self.target_browser(win))
        if tab and tab["forward"]:
            tab["back"].append(tab["url"])
            self.navigate(tab, tab["forward"].pop(), push=False)

    def go_home(self, win: Window) -> None:
        win = self.target_browser(win)
        tab = self.active_of(win)
        if tab:
            self.navigate(tab, self.settings.get("homepage") or self.look.newtab)

    def engine_for(self, tab: dict[str, Any]) -> str:
        private = self.settings.get("private_search_engine")
        if tab.get("private") and private and private != "Use Default":
            return private
        return self.settings.get("default_search_engine") or self.look.engine

    def submit_address(self, win: Window, text: str) -> None:
        tab = self.active_of(win)
        url = resolve(text, self.engine_for(tab)) if tab else None
        if tab is None or url is None:
            return
        self.navigate(tab, url)
        win.focus_id = None

    def open_url(self, win: Window | None, url: str, *, new_tab: bool = False) -> None:
        """Open a link, a bookmark or a history item in the front browser window."""
        target = self.target_browser(win)
        if new_tab:
            self.new_tab(target, url)
            return
        tab = self.active_of(target)
        if tab is not None:
            self.navigate(tab, url)
        self.desktop.raise_window(target)

    def focus_urlbar(self, win: Window) -> None:
        win = self.target_browser(win)
        tab = self.active_of(win)
        text = window.address_text(self, win, tab)
        win.focus("urlbar")
        win.ui["urlbar"] = {"caret": len(text), "anchor": 0, "undo": [], "redo": []}
        self.touch()

    # ---------------------------------------------------------------- zoom

    def zoom_of(self, url: str) -> int:
        s = site(url) or url.split(":")[0]
        own = next((z for z in self.settings["site_zoom"] if z["site"] == s), None)
        return int(own["zoom"]) if own else int(self.settings.get("default_zoom", 100))

    def set_site_zoom(self, s: str, zoom: int | None) -> None:
        zooms = [z for z in self.settings["site_zoom"] if z["site"] != s]
        if zoom is not None:
            zooms.append({"site": s, "zoom": int(zoom)})
        self.settings["site_zoom"] = zooms
        self.touch()

    def zoom_step(self, win: Window, direction: int) -> None:
        """Command/Ctrl +, -, 0: the current site's own zoom (the default stays)."""
        tab = self.active_of(self.target_browser(win))
        if tab is None:
            return
        s = site(tab["url"]) or tab["url"].split(":")[0]
        if direction == 0:
            return self.set_site_zoom(s, None)
        now = self.zoom_of(tab["url"])
        steps = self.look.zoom_steps
        nxt = [z for z in steps if (z > now if direction > 0 else z < now)]
        if nxt:
            self.set_site_zoom(s, nxt[0] if direction > 0 else nxt[-1])

    # ---------------------------------------------------------------- downloads, pdf

    def download(self, url: str, *, folder: str | None = None, name: str | None = None) -> str:
        folder = folder or self.settings.get("download_folder") or "~/Downloads"
        fs = self.desktop.fs
        fs.mkdir(folder)
        fname = fs.unique_name(folder, name or file_name(url))
        fs.write(paths.join(folder, fname), f"Downloaded from {url}\n")
        self.state["downloads"].append(
            {"file": fname, "url": url, "folder": folder, "id": self.new_id()}
        )
        front = self.front_browser()
        if front is not None:
            self.ui(front)["overlay"] = "downloads"
        self.touch()
        return fname

    def save_pdf(self, tab: dict[str, Any], path: str) -> None:
        self.desktop.fs.write(path, f"%PDF-1.7\n% {tab['title']}\n% {tab['url']}\n")
        self.touch()

    # ---------------------------------------------------------------- bookmarks

    def add_bookmark(self, title: str, url: str, folder: str) -> None:
        if folder not in self.folders():
            self.state["folders"].append(folder)
        self.state["bookmarks"].append(
            {"title": title, "url": url, "folder": folder, "id": self.new_id()}
        )
        self.touch()

    def new_folder(self, name: str) -> str:
        taken = set(self.folders())
        final, i = name, 2
        while final in taken:
            final, i = f"{name} {i}", i + 1
        self.state["folders"].append(final)
        self.touch()
        return final

    def rename_folder(self, old: str, new: str) -> None:
        new = new.strip()
        if not new or old in self.look.folders or new in self.folders():
            return
        self.state["folders"] = [new if f == old else f for f in self.state["folders"]]
        for b in self.state["bookmarks"]:
            if b["folder"] == old:
                b["folder"] = new
        self.touch()

    def delete_folder(self, name: str) -> None:
        if name in self.look.folders:
            return
        self.state["folders"] = [f for f in self.state["folders"] if f != name]
        self.state["bookmarks"] = [b for b in self.state["bookmarks"] if b["folder"] != name]
        self.touch()

    def bookmark(self, bid: int) -> dict[str, Any] | None:
        return next((b for b in self.state["bookmarks"] if b["id"] == bid), None)

    def delete_bookmark(self, bid: int) -> None:
        self.state["bookmarks"] = [b for b in self.state["bookmarks"] if b["id"] != bid]
        self.touch()

    def edit_bookmark(self, bid: int, **fields: str) -> None:
        b = self.bookmark(bid)
        if b is not None:
            b.update({k: v.strip() for k, v in fields.items() if v.strip()})
            self.touch()

    # ---------------------------------------------------------------- history, data

    def delete_history(self, hid: int) -> None:
        self.state["history"] = [h for h in self.state["history"] if h["id"] != hid]
        self.touch()

    def forget_site(self, domain: str) -> None:
        """Firefox's 'Forget About This Site': its history and its data."""
        self.state["history"] = [h for h in self.state["history"] if site(h["url"]) != domain]
        self.state["cookies"] = [c for c in self.state["cookies"] if c["domain"] != domain]
        self.touch()

    def delete_cookies(self, ids: set[int]) -> None:
        self.state["cookies"] = [c for c in self.state["cookies"] if c["id"] not in ids]
        self.touch()

    # ---------------------------------------------------------------- settings

    def set_setting(self, key: str, value: Any) -> None:
        self.settings[key] = value
        self.touch()

    def allows_popups(self, domain: str) -> bool:
        return any(domain in e["site"] for e in self.settings["popup_exceptions"])

    def set_popup_allowed(self, domain: str, allowed: bool) -> None:
        rest = [e for e in self.settings["popup_exceptions"] if domain not in e["site"]]
        self.settings["popup_exceptions"] = rest + ([{"site": domain}] if allowed else [])
        self.touch()

    # ---------------------------------------------------------------- view

    def ui(self, win: Window) -> dict[str, Any]:
        """The window's view state (overlay, selections, drafts): not checker state."""
        return win.data.setdefault("ui", {})

    def open_sites(self) -> list[str]:
        seen: list[str] = []
        for tab in self.tabs:
            s = site(tab["url"])
            if s and s not in seen:
                seen.append(s)
        return seen

    def build(self, win: Window) -> Widget:
        kind = win.data.get("kind")
        if kind == "settings":
            return safari_settings.build_safari_settings(self, win)
        if kind == "library":
            return library.build_library(self, win)
        return window.build_browser(self, win)

    def app_menu_items(self, win: Window) -> list[MenuItem]:
        return menus.app_menu_items(self, win)

    def menus(self, win: Window) -> list[Menu]:
        return menus.menus(self, win)
