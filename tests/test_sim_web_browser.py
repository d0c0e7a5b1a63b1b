"""Safari / Edge / Firefox on the simulated desktop: near misses the checker must reject,
the UI paths the phrasings name in each look, real browsing (address bar, links, back,
downloads, private windows) and determinism."""

from __future__ import annotations

import hashlib
from collections.abc import Iterator

import pytest

from cua_bench.envs.sim import SimDesktopEnv
from cua_bench.envs.sim.apps.web_browser import WebBrowserApp, WebBrowserOracle
from cua_bench.envs.sim.oracle import Driver
from cua_bench.envs.sim.solve import solve_task
from cua_bench.schema import Action
from cua_bench.tasks import generate_tasks

LOOKS = ("macos", "windows", "linux")


@pytest.fixture(scope="module")
def tasks(catalog):
    return generate_tasks(catalog, apps=["web_browser"])


def first(tasks, template: str, os: str):
    return next(t for t in tasks if t.template_id == template and t.os == os)


def play(env: SimDesktopEnv, actions: Iterator[Action]) -> None:
    for action in actions:
        env.step(action)


def start(tasks, template: str, os: str, seed: int = 0, distractors: bool = True):
    """Reset on a task and bring the browser forward; (env, driver, app, window)."""
    env = SimDesktopEnv(distractors=distractors)
    env.reset(seed=seed, options={"task": first(tasks, template, os)})
    app: WebBrowserApp = env.desktop.apps["web_browser"]
    d = Driver(env.desktop)
    win = yield_from(env, oracle(env, d)._browser())
    return env, d, app, win


def oracle(env: SimDesktopEnv, d: Driver) -> WebBrowserOracle:
    """The browser's oracle on the env's task, for its pieces (the front window, a
    settings page, an item of the open menu)."""
    return WebBrowserOracle(env.desktop.apps["web_browser"], env.task, d)


def yield_from(env: SimDesktopEnv, gen: Iterator[Action]):
    """Step a generator's actions and hand back its return value."""
    while True:
        try:
            env.step(next(gen))
        except StopIteration as stop:
            return stop.value


def popup_labels(env: SimDesktopEnv) -> list[str]:
    assert env.desktop.popup is not None
    return [item.label for item in env.desktop.popup.items]


# ---------------------------------------------------------------- near misses


@pytest.mark.parametrize("mistake", WebBrowserOracle.near_misses)
def test_every_near_miss_fails_the_checker(tasks, mistake):
    passed, seen = [], set()
    for task in tasks:
        if (task.template_id, task.os) in seen:
            continue
        if mistake == "wrong_place" and not WebBrowserOracle.supports_wrong_place(
            task.template_id, task.os
        ):
            continue
        seen.add((task.template_id, task.os))
        if solve_task(task, 3, mistake=mistake).success:
            passed.append(task.task_id)
    assert not passed
    assert len(seen) >= 40


def test_typed_but_not_entered_address_is_not_a_visit(tasks):
    env, d, app, win = start(tasks, "open_in_new_tab", "windows")
    url = env.task.params["site"]["url"]
    env.step(d.keys("ctrl", "t"))
    play(env, d.set_field(win, "urlbar", url))
    assert win.widget("urlbar").value == url and env.check()[0] is False
    env.step(d.keys("escape"))  # Escape puts the page's address back
    assert win.widget("urlbar").value == ""
    play(env, d.set_field(win, "urlbar", url))
    env.step(d.keys("enter"))
    assert env.check()[0] is True


def test_renamed_bookmark_without_enter_keeps_its_old_name(tasks):
    env = SimDesktopEnv()
    task = first(tasks, "rename_bookmark", "macos")
    env.reset(seed=1, options={"task": task})
    app = env.desktop.apps["web_browser"]
    d = Driver(env.desktop, mistake="skip_commit")
    for action in app.oracle(task, d):
        if action.kind != "finished":
            env.step(action)
    old = task.params["page"]["title"]
    assert any(b["title"] == old for b in app.state["bookmarks"])
    assert env.desktop.focused_window.widget("bm.inline").value == task.params["title"]
    env.step(d.keys("escape"))
    assert env.desktop.focused_window.widget("bm.inline") is None
    assert env.check()[0] is False


def test_firefox_cookie_removal_waits_for_save_changes(tasks):
    env, d, app, win = start(tasks, "clear_site_data", "linux")
    domain = env.task.params["site"]["domain"]
    yield_from(env, oracle(env, d)._settings("data"))
    win = app.front_browser()
    env.step(d.click(win, "set.manage_data"))
    dlg = d.dialog(win)
    play(env, d.set_field(dlg, "md.search", domain))
    cid = next(c["id"] for c in app.state["cookies"] if c["domain"] == domain)
    play(env, d.select_row(dlg, "md.list", f"c{cid}"))
    env.step(d.click(dlg, "md.remove"))
    assert dlg.widget("md.list").rows == [] and env.check()[0] is False  # not saved yet
    env.step(d.click(dlg, "md.save"))
    assert env.check()[0] is True


# ---------------------------------------------------------------- UI paths per look


def test_safari_settings_live_in_the_app_menu(tasks):
    env, d, app, win = start(tasks, "set_homepage", "macos")
    titles = [t for t, _ in env.desktop.top_menu_titles()]
    assert titles[:6] == ["__app__", "File", "View", "History", "Bookmarks", "Window"]
    r = dict(env.desktop.top_menu_titles())["__app__"]
    env.step(d.click_at(*r.center))
    assert popup_labels(env)[:2] == ["About Safari", "Settings…"]
    env.step(d.keys("escape"))
    env.step(d.keys("cmd", ","))  # Command-Comma, as in Safari
    settings = env.desktop.focused_window
    assert settings.data["kind"] == "settings" and settings.title == "General"
    play(env, d.set_field(settings, "prefs.homepage", env.task.params["site"]["url"]))
    env.step(d.keys("enter"))
    confirm = d.dialog(settings)
    assert confirm.widget("confirm.change").text == "Change Homepage"
    env.step(d.click(confirm, "confirm.change"))
    assert env.check()[0] is True
    env.step(d.keys("cmd", "w"))  # closes Settings, not a tab
    assert settings.closed and app.browser_windows()


def test_edge_has_settings_and_more_instead_of_a_menu_row(tasks):
    env, d, app, win = start(tasks, "private_window", "windows")
    assert not win.has_menu_row and win.menu_titles() == []
    env.step(d.click(win, "nav.more"))
    labels = popup_labels(env)
    assert {
        "New tab",
        "New InPrivate window",
        "Favorites",
        "History",
        "Downloads",
        "Print",
        "Settings",
    } <= set(labels)
    assert "Address bar" not in labels  # shortcut-only entries stay hidden
    env.step(d.keys("escape"))
    env.step(d.keys("ctrl", "shift", "n"))
    private = env.desktop.focused_window
    assert private.title.endswith("- [InPrivate] - Microsoft Edge")
    assert private.widget("nav.private_label").text == "InPrivate"


def test_firefox_menu_is_in_the_toolbar_and_library_is_a_window(tasks):
    env, d, app, win = start(tasks, "remove_site_history", "linux")
    assert [n for n, _ in win.chrome_buttons()] == ["close"]  # no header-bar menu
    env.step(d.click(win, "nav.menu"))
    assert {"New private window", "Bookmarks", "History", "Print…", "Settings"} <= set(
        popup_labels(env)
    )
    env.step(d.keys("escape"))
    env.step(d.keys("ctrl", "shift", "h"))
    library = env.desktop.focused_window
    assert library.title == "Library" and library.widget("lib.tree").selected == "History"
    env.step(d.keys("ctrl", "shift", "p"))  # the Library has no browser shortcuts
    assert not any(r["private"] for r in app.state["windows"])


@pytest.mark.parametrize("os", LOOKS)
def test_settings_paths_named_in_the_phrasings(tasks, os):
    env, d, app, win = start(tasks, "default_zoom", os)
    where = yield_from(env, oracle(env, d)._settings("zoom"))
    if os == "macos":
        play(env, d.select_row(where, "ws.sections", "Page Zoom"))
        assert where.widget("ws.default_label").text == "When visiting other websites:"
        assert "115%" in where.widget("ws.default").options
    else:
        assert where.widget("set.zoom").options[
            where.widget("set.zoom").options.index("100%") + 1
        ] == ("110%")
    downloads = yield_from(env, oracle(env, d)._settings("downloads"))
    button = {
        "macos": "prefs.download_location",
        "windows": "set.dl_change",
        "linux": "set.dl_browse",
    }[os]
    assert downloads.widget(button) is not None


# ---------------------------------------------------------------- browsing


@pytest.mark.parametrize("os", LOOKS)
def test_address_bar_searches_with_the_default_engine(tasks, os):
    env, d, app, win = start(tasks, "address_bar_search", os, distractors=False)
    play(env, d.set_field(win, "urlbar", "vegetarian lasagna recipe"))
    env.step(d.keys("enter"))
    engine = app.settings["default_search_engine"]
    host = {"Google": "https://www.google.com", "Bing": "https://www.bing.com"}[engine]
    assert app.state["active_tab"]["url"] == f"{host}/search?q=vegetarian+lasagna+recipe"
    assert win.title.startswith("vegetarian lasagna recipe")


def test_links_back_forward_and_history(tasks):
    env, d, app, win = start(tasks, "pin_tab", "linux")
    play(env, d.set_field(win, "urlbar", "nasa.gov"))
    env.step(d.keys("enter"))
    assert app.state["active_tab"]["url"] == "https://nasa.gov"
    env.step(d.click(win, "page.link.0"))  # Image of the Day
    assert app.state["active_tab"]["url"] == "https://www.nasa.gov/image-of-the-day/"
    assert app.state["history"][-1]["title"] == "NASA Image of the Day"
    env.step(d.keys("alt", "left"))
    assert app.state["active_tab"]["url"] == "https://nasa.gov"
    env.step(d.click(win, "nav.forward"))
    assert app.state["active_tab"]["url"].endswith("/image-of-the-day/")
    assert any(c["domain"] == "nasa.gov" for c in app.state["cookies"])


def test_download_link_saves_into_the_download_folder(tasks):
    env, d, app, win = start(tasks, "download_file", "windows")
    play(env, d.set_field(win, "urlbar", "https://downloads.example.com/files/"))
    env.step(d.keys("enter"))
    before = app.active_of(win)["url"]
    link = next(w for w in win.root.walk() if getattr(w, "text", None) == "fonts.zip")
    env.step(d.click(win, link.id))
    assert env.desktop.fs.exists("~/Downloads/fonts.zip")
    assert app.state["downloads"][-1]["file"] == "fonts.zip"
    assert app.active_of(win)["url"] == before  # a download leaves the page
    assert win.widget("dl.list").rows[0].cells[0] == "fonts.zip"  # the downloads flyout
    env.step(d.click(win, link.id))  # again: Windows-style unique name, nothing overwritten
    assert app.state["downloads"][-1]["file"] == "fonts 2.zip"


def test_private_window_keeps_no_history(tasks):
    env, d, app, win = start(tasks, "private_window", "macos")
    env.step(d.keys("cmd", "shift", "n"))
    private = app.front_browser()
    assert private is not win and app.record(private.data["wid"])["private"]
    visits = len(app.state["history"])
    play(env, d.set_field(private, "urlbar", "https://www.gutenberg.org"))
    env.step(d.keys("enter"))
    assert len(app.state["history"]) == visits
    assert any(t["private"] and "gutenberg.org" in t["url"] for t in app.tabs)


def test_pinned_tab_moves_to_the_left(tasks):
    env, d, app, win = start(tasks, "pin_tab", "windows")
    domain = env.task.params["site"]["domain"]
    tab = next(t for t in app.tabs if domain in t["url"])
    env.step(d.click(win, f"tab.{tab['id']}", kind="right_click"))
    assert "Pin tab" in popup_labels(env)
    play(env, oracle(env, d)._pick("Pin tab"))
    assert app.tabs_of(tab["window"])[0] is tab and env.check()[0] is True
    assert win.widget(f"tab.{tab['id']}").rect.w == 44  # a pinned tab shows only its icon


def test_setup_names_the_active_tab(tasks):
    for os in LOOKS:
        task = first(tasks, "save_page_pdf", os)
        env = SimDesktopEnv()
        env.reset(seed=4, options={"task": task})
        app = env.desktop.apps["web_browser"]
        assert app.state["active_tab"]["url"] == task.params["site"]["url"]
        assert app.front_browser().title.startswith(app.active_of(app.front_browser())["title"])


# ---------------------------------------------------------------- determinism


def test_same_seed_and_actions_give_the_same_screens(tasks):
    def run(seed: int) -> list[str]:
        env = SimDesktopEnv()
        task = first(tasks, "bookmark_in_new_folder", "linux")
        env.reset(seed=seed, options={"task": task})
        d = Driver(env.desktop)
        hashes = [hashlib.sha256(env.screenshot().tobytes()).hexdigest()]
        for action in env.desktop.apps["web_browser"].oracle(task, d):
            env.step(action)
            hashes.append(hashlib.sha256(env.screenshot().tobytes()).hexdigest())
        return hashes

    first_run = run(11)
    assert first_run == run(11)
    assert len(set(first_run)) > 5
    assert first_run[0] != run(12)[0]


def test_seed_varies_content_but_not_for_the_same_seed(tasks):
    task = first(tasks, "remove_site_history", "macos")
    states = []
    for seed in (1, 1, 2):
        env = SimDesktopEnv()
        env.reset(seed=seed, options={"task": task})
        st = env.desktop.apps["web_browser"].state
        states.append((repr(st["bookmarks"]), repr(st["history"]), repr(st["cookies"])))
    assert states[0] == states[1] and states[0] != states[2]
