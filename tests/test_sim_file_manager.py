"""Finder / File Explorer / Files on the simulated desktop: near misses the checker must
reject, the UI paths the phrasings name in each look (menus, command bar, header bar,
context menus, keys, drag and drop, the Trash), and determinism."""

from __future__ import annotations

import hashlib
from collections.abc import Iterator

import pytest

from cua_bench.envs.sim import SimDesktopEnv
from cua_bench.envs.sim.apps.file_manager import FileManagerApp, FileManagerOracle
from cua_bench.envs.sim.oracle import Driver
from cua_bench.envs.sim.solve import solve_task
from cua_bench.schema import Action
from cua_bench.tasks import generate_tasks


@pytest.fixture(scope="module")
def tasks(catalog):
    return generate_tasks(catalog, apps=["file_manager"])


def first(tasks, template: str, os: str):
    return next(t for t in tasks if t.template_id == template and t.os == os)


def play(env: SimDesktopEnv, actions: Iterator[Action]) -> None:
    for action in actions:
        env.step(action)


def start(tasks, template: str, os: str, seed: int = 0):
    env = SimDesktopEnv()
    env.reset(seed=seed, options={"task": first(tasks, template, os)})
    app: FileManagerApp = env.desktop.apps["file_manager"]
    d = Driver(env.desktop)
    play(env, d.open_app("file_manager"))
    win = app.main_window()
    play(env, d.focus(win))
    return env, d, app, win


def pick(env: SimDesktopEnv, label: str) -> None:
    """Click ``label`` in the menu that is open."""
    popup = env.desktop.popup
    assert popup is not None, "no menu is open"
    labels = [item.label for item, _ in popup.item_rects()]
    assert label in labels, labels
    rect = next(r for item, r in popup.item_rects() if item.label == label)
    env.step(Action(kind="click", x=float(rect.center[0]), y=float(rect.center[1])))


def goto(env, d, app, win, place: str) -> None:
    play(env, FileManagerOracle(app, env.task, d).goto(win, place))
    assert app.state["current_folder"] == place


@pytest.mark.parametrize("mistake", FileManagerOracle.near_misses)
def test_every_near_miss_fails_the_checker(tasks, mistake):
    """Each template once per mistake, on a look that rotates with the template."""
    templates = list(dict.fromkeys(t.template_id for t in tasks))
    looks = ("macos", "windows", "linux")
    shift = FileManagerOracle.near_misses.index(mistake)
    passed = []
    for i, template in enumerate(templates):
        task = first(tasks, template, looks[(i + shift) % 3])
        if solve_task(task, 4, mistake=mistake).success is not False:
            passed.append(task.task_id)
    assert len(templates) == 18 and not passed


def test_setup_values_are_not_changed_by_the_app(tasks):
    task = first(tasks, "add_sidebar_favorite", "windows")
    before = [dict(op) for op in task.setup]
    assert solve_task(task, 0).success
    assert task.setup == before and solve_task(task, 1).success


def test_finder_menus_delete_immediately_and_empty_trash(tasks):
    env, d, app, win = start(tasks, "empty_trash_keep_one", "macos")
    desk = env.desktop
    titles = [t for t, _ in desk.top_menu_titles()]
    assert titles[:5] == ["__app__", "File", "Edit", "View", "Go"]
    goto(env, d, app, win, "~/Documents")
    desk.fs.write("~/Documents/secret.txt", "x")
    app.touch()
    play(env, d.select_row(win, "fm.files", "~/Documents/secret.txt"))
    file_menu = [i.label for i in next(m for m in win.menus() if m.title == "File").items]
    assert "Move to Trash" in file_menu and "Delete Immediately…" not in file_menu
    env.step(Action(kind="key_down", keys=["alt"]))  # Option swaps the item
    play(env, d.menu(win, "File", "Delete Immediately…"))
    env.step(Action(kind="key_up", keys=["alt"]))
    env.step(d.click(d.dialog(win), "confirm.delete"))
    assert not desk.fs.exists("~/Documents/secret.txt") and "secret.txt" not in desk.fs.trash
    # The Dock's Trash opens the Trash; Finder > Empty Trash… empties it after confirming.
    dock = next(r for a, r in desk.dock_icons() if a == "__trash__")
    env.step(Action(kind="click", x=float(dock.center[0]), y=float(dock.center[1])))
    assert app.state["current_folder"] == "trash:" and desk.fs.trash
    play(env, d.menu(win, "Finder", "Empty Trash…"))
    env.step(d.click(d.dialog(win), "confirm.cancel"))
    assert desk.fs.trash  # cancelled: nothing erased
    play(env, d.menu(win, "Finder", "Empty Trash…"))
    env.step(d.click(d.dialog(win), "confirm.empty"))
    assert not desk.fs.trash and app.state["trash_origins"] == []


def test_finder_views_hidden_files_and_sorting(tasks):
    env, d, app, win = start(tasks, "change_view", "macos")
    goto(env, d, app, win, "~/Documents")
    play(env, d.menu(win, "View", "as Columns"))
    assert app.state["view"] == "columns" and win.widget("fm.col.0") is not None
    env.step(d.click(win, "fm.view.gallery"))  # the toolbar's view buttons
    assert app.state["view"] == "gallery" and win.widget("fm.preview") is not None
    names = lambda: [r.key for r in win.widget("fm.files").rows]  # noqa: E731
    assert "~/Documents/.DS_Store" not in names()
    env.step(d.keys("mod", "shift", "."))
    assert app.state["show_hidden"] and "~/Documents/.DS_Store" in names()
    play(env, d.menu(win, "View", "as List"))
    play(env, d.menu(win, "View", "Sort By"))
    pick(env, "Size")
    assert app.state["sort_by"] == "size"
    sizes = [app.entry(k).nbytes for k in names() if not app.fs.is_dir(k)]
    assert sizes == sorted(sizes, reverse=True)
    header = win.widget("fm.files")  # clicking the Name column header sorts by name again
    x = win.rect.x + header.rect.x + 20
    env.step(Action(kind="click", x=float(x), y=float(win.rect.y + header.rect.y + 8)))
    assert app.state["sort_by"] == "name"


def test_rename_selects_the_stem_escape_cancels_enter_commits(tasks):
    env, d, app, win = start(tasks, "rename_item", "windows")
    r = env.task.params["r"]
    folder = f"~/{r['folder']}"
    goto(env, d, app, win, folder)
    old = f"{folder}/{r['old']}"
    play(env, d.select_row(win, "fm.files", old))
    env.step(d.keys("f2"))
    assert win.focus_id == "fm.rename"
    env.step(d.type("draft"))  # the name without its extension was selected
    assert win.data["rename_text"].endswith("." + r["old"].rsplit(".", 1)[1])
    env.step(d.keys("escape"))
    assert app.fs.exists(old) and not win.data.get("renaming")
    play(env, d.select_row(win, "fm.files", old))
    env.step(d.keys("f2"))
    env.step(d.keys("mod", "a"))
    env.step(d.type(r["new"]))
    assert env.check()[0] is False  # typed, not committed yet
    env.step(d.keys("enter"))
    assert env.check()[0] is True


def test_explorer_command_bar_new_folder_show_hidden_and_recycle_bin(tasks):
    env, d, app, win = start(tasks, "move_to_trash", "windows")
    goto(env, d, app, win, "~/Downloads")
    env.step(d.click(win, "fm.cmd.new"))
    pick(env, "Folder")
    env.step(d.type("Scans 2027"))
    env.step(d.keys("enter"))
    assert app.fs.is_dir("~/Downloads/Scans 2027")
    env.step(d.click(win, "fm.cmd.view"))
    pick(env, "Show")
    pick(env, "Hidden items")
    assert app.state["show_hidden"] is True
    key = f"~/Downloads/{env.task.params['file']}"
    play(env, d.select_row(win, "fm.files", key))
    env.step(d.keys("delete"))
    assert env.check()[0] is True
    origins = app.state["trash_origins"]
    assert {"name": env.task.params["file"], "original_path": key} in origins
    goto(env, d, app, win, "trash:")
    play(env, d.select_row(win, "fm.files", "trash:" + env.task.params["file"]))
    env.step(d.click(win, "fm.trash.restore"))
    assert app.fs.exists(key) and env.check()[0] is False
    assert all(o["name"] != env.task.params["file"] for o in app.state["trash_origins"])


def test_paste_names_a_copy_the_way_each_os_does(tasks):
    expected = {
        "macos": "Resume copy.docx",
        "windows": "Resume - Copy.docx",
        "linux": "Resume (Copy).docx",
    }
    for os_name, copy in expected.items():
        env, d, app, win = start(tasks, "duplicate_file", os_name)
        app.fs.write("~/Documents/Resume.docx", "cv")
        app.touch()
        goto(env, d, app, win, "~/Documents")
        play(env, d.select_row(win, "fm.files", "~/Documents/Resume.docx"))
        env.step(d.keys("mod", "c"))
        env.step(d.keys("mod", "v"))
        assert app.fs.read(f"~/Documents/{copy}") == "cv", os_name
        assert win.data["selected"] == f"~/Documents/{copy}"


def test_files_header_bar_new_folder_dialog_star_and_bookmark(tasks):
    env, d, app, win = start(tasks, "add_sidebar_favorite", "linux")
    folder = f"~/Documents/{env.task.params['folder']}"
    goto(env, d, app, win, "~/Documents")
    spot = FileManagerOracle(app, env.task, d).empty_spot(win)
    env.step(Action(kind="right_click", x=float(spot[0]), y=float(spot[1])))
    pick(env, "New Folder…")
    dlg = d.dialog(win)
    assert dlg.title == "New Folder"
    env.step(d.type("Scans 2027"))
    env.step(d.click(dlg, "form.ok"))
    assert app.fs.is_dir("~/Documents/Scans 2027")
    env.step(d.keys("mod", "h"))  # GNOME's Show Hidden Files
    assert app.state["show_hidden"] is True
    env.step(d.click(win, "fm.view_toggle"))
    assert app.state["view"] == "list"
    play(env, d.context(win, "fm.files", folder, "Add to Bookmarks"))
    assert env.check()[0] is True
    assert app.sidebar_key(folder) == f"fav:{folder}"
    play(env, d.context(win, "fm.files", folder, "Star"))
    assert {"path": folder, "tag": "starred"} in app.state["tags"]


def test_drag_to_a_folder_and_to_the_dock_trash(tasks):
    env, d, app, win = start(tasks, "move_file", "macos")
    src = f"~/Downloads/{env.task.params['file']}"
    dest = f"~/Documents/{env.task.params['dest']}"
    goto(env, d, app, win, "~/Downloads")
    app.fs.mkdir("~/Downloads/Inbox")
    app.touch()
    play(env, FileManagerOracle(app, env.task, d).drag(win, src, "fm.files", "~/Downloads/Inbox"))
    assert app.fs.exists("~/Downloads/Inbox/" + env.task.params["file"])
    goto(env, d, app, win, "~/Downloads/Inbox")
    moved = "~/Downloads/Inbox/" + env.task.params["file"]
    play(env, d.show_row(win, "fm.files", moved))
    r = win.widget("fm.files").row_rect(moved, win)
    x0, y0 = win.to_screen(r).center
    dock = next(r for a, r in env.desktop.dock_icons() if a == "__trash__")
    env.step(Action(kind="drag", x=x0, y=y0, end_x=dock.center[0], end_y=dock.center[1]))
    assert env.task.params["file"] in app.fs.trash and not app.fs.exists(moved)
    assert not app.fs.exists(f"{dest}/{env.task.params['file']}")


def test_search_finds_a_buried_file_and_default_app_dialogs(tasks):
    env, d, app, win = start(tasks, "find_and_move", "windows")
    path = f"~/Documents/{env.task.params['deep']}/{env.task.params['file']}"
    goto(env, d, app, win, "~/Documents")
    env.step(d.click(win, "fm.search"))
    env.step(d.type(env.task.params["file"][:5]))
    assert path in [r.key for r in win.widget("fm.files").rows]
    # Properties > Change… picks an app, but only OK makes it the default.
    env, d, app, win = start(tasks, "default_app_for_type", "windows")
    sample = f"~/Documents/{env.task.params['d']['sample']}"
    goto(env, d, app, win, "~/Documents")
    play(env, d.context(win, "fm.files", sample, "Properties"))
    props = d.dialog(win)
    env.step(d.click(props, "fm.props.change"))
    chooser = d.dialog(props)
    play(env, d.select_row(chooser, "fm.chooser.apps", env.task.params["d"]["id"]))
    env.step(d.click(chooser, "fm.chooser.ok"))
    assert env.check()[0] is False
    env.step(d.click(props, "fm.props.cancel"))
    assert env.check()[0] is False
    play(env, FileManagerOracle(app, env.task, d).solve_default_app_for_type(env.task.params))
    assert env.check()[0] is True


def test_same_seed_and_actions_give_the_same_screenshots(tasks):
    for os_name in ("macos", "windows", "linux"):
        task = first(tasks, "sort_items", os_name)
        actions = solve_task(task, 7).actions[:-1]
        runs = []
        for _ in range(2):
            env = SimDesktopEnv()
            env.reset(seed=7, options={"task": task})
            frames = [hashlib.sha256(env.screenshot().tobytes()).hexdigest()]
            for action in actions:
                env.step(action)
            frames.append(hashlib.sha256(env.screenshot().tobytes()).hexdigest())
            runs.append((frames, env.check()[0]))
        assert runs[0] == runs[1] and runs[0][1] is True, os_name
        other = SimDesktopEnv()
        other.reset(seed=8, options={"task": task})
        assert hashlib.sha256(other.screenshot().tobytes()).hexdigest() != runs[0][0][0]
