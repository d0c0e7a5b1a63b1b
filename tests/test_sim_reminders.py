"""Reminders / Microsoft To Do / Endeavour on the simulated desktop: near misses the
checkers must reject, the UI paths the phrasings name in each look, when edits are
committed, moving items, multi-line paste, and determinism."""

from __future__ import annotations

import hashlib

import pytest

from cua_bench.envs.sim import SimDesktopEnv
from cua_bench.envs.sim.apps.reminders import ItemRows, RemindersOracle
from cua_bench.envs.sim.oracle import Driver
from cua_bench.envs.sim.solve import solve_task
from cua_bench.schema import Action
from cua_bench.tasks import generate_tasks


@pytest.fixture(scope="module")
def tasks(catalog):
    return generate_tasks(catalog, apps=["reminders"])


def pick(tasks, template, os_name):
    return next(t for t in tasks if t.template_id == template and t.os == os_name)


def session(tasks, template, os_name, *, seed=0, distractors=False):
    env = SimDesktopEnv(distractors=distractors)
    env.reset(seed=seed, options={"task": pick(tasks, template, os_name)})
    desk = env.desktop
    return env, desk, desk.apps["reminders"], Driver(desk)


def play(desk, actions):
    """Dispatch a generator's actions; returns the generator's return value."""
    while True:
        try:
            desk.dispatch(next(actions))
        except StopIteration as stop:
            return stop.value


def oracle(app, d):
    """The oracle's pieces (scroll to an item, choose from a menu) driving ``d``."""
    return RemindersOracle(app, None, d)


def titles(app, list_name=None):
    return [it["title"] for it in app.items if list_name is None or it["list"] == list_name]


@pytest.mark.parametrize("mistake", ["skip_commit", "wrong_place"])
def test_every_near_miss_is_rejected(tasks, mistake):
    accepted = []
    for template in sorted({t.template_id for t in tasks}):
        for os_name in ("macos", "windows", "linux"):
            result = solve_task(pick(tasks, template, os_name), 4, mistake=mistake)
            if result.success is not False:
                accepted.append(f"{os_name} {template}")
    assert not accepted


def test_macos_plus_button_return_and_clicking_away(tasks):
    env, desk, app, d = session(tasks, "add_reminder", "macos")
    win = d.window("reminders")
    desk.dispatch(d.click(win, "rem.add"))
    assert win.focus_id == "rem.new_item"
    desk.dispatch(d.type("Feed the cat"))
    assert "Feed the cat" not in titles(app)  # still being typed
    desk.dispatch(d.keys("enter"))
    assert titles(app, "Reminders") == ["Feed the cat"]
    desk.dispatch(d.click(win, "rem.add"))
    desk.dispatch(d.type("Buy cat food"))
    desk.dispatch(d.click(win, "rem.heading"))  # the heading takes no focus: still editing
    assert "Buy cat food" not in titles(app)
    desk.dispatch(d.click(win, "rem.items"))  # clicking the list ends editing, keeping it
    assert titles(app) == ["Feed the cat", "Buy cat food"]


def test_macos_info_dialog_cancel_and_done(tasks):
    env, desk, app, d = session(tasks, "add_note", "macos")
    item = app.items[0]
    win = d.window("reminders")
    point = play(desk, oracle(app, d)._at(win, item))
    desk.dispatch(d.click_at(*point, "double_click"))
    dlg = d.dialog(win)
    play(desk, d.set_field(dlg, "info.notes", "Gate code 1234"))
    desk.dispatch(d.click(dlg, "info.flagged"))
    desk.dispatch(d.click(dlg, "info.cancel"))
    assert (item["notes"], item["flagged"]) == ("", False)
    desk.dispatch(d.click_at(*point, "double_click"))
    dlg = d.dialog(win)
    desk.dispatch(d.click(dlg, "info.has_date"))
    play(desk, d.set_field(dlg, "info.date", "3/9/2027"))
    desk.dispatch(d.click(dlg, "info.flagged"))
    desk.dispatch(d.click(dlg, "info.done"))
    assert (item["due_date"], item["flagged"]) == ("2027-03-09", True)
    rows = win.widget("rem.items")
    assert "3/9/27" in app.detail_line(item, False) and isinstance(rows, ItemRows)
    play(desk, d.select_row(win, "rem.lists", "Reminders"))
    desk.dispatch(d.click(win, "rem.tile.flagged"))
    assert [it for kind, it in win.widget("rem.items").rows] == [item]


def test_macos_context_menu_rename_and_delete_key(tasks):
    env, desk, app, d = session(tasks, "rename_list", "macos")
    old, new = (pick(tasks, "rename_list", "macos").params["pair"][k] for k in ("old", "new"))
    win = d.window("reminders")
    desk.dispatch(Action(kind="key_down", keys=["ctrl"]))  # Control-click, as the phrasing says
    desk.dispatch(d.click_row(win, "rem.lists", old))
    desk.dispatch(Action(kind="key_up", keys=["ctrl"]))
    assert [i.label for i in desk.popup.items] == ["Rename", "Delete"]
    desk.dispatch(d.keys("escape"))
    play(desk, d.context(win, "rem.lists", old, "Rename"))
    dlg = d.dialog(win)
    play(desk, d.set_field(dlg, "listname.name", new))
    desk.dispatch(d.click(dlg, "listname.ok"))
    assert new in app.list_names() and old not in app.list_names() and env.check()[0] is True
    item = app.items[0]
    point = play(desk, oracle(app, d)._at(win, item))
    desk.dispatch(d.click_at(*point))
    desk.dispatch(d.keys("delete"))
    assert not app.items


def test_windows_add_a_task_needs_return(tasks):
    env, desk, app, d = session(tasks, "add_reminder", "windows")
    win = d.window("reminders")
    desk.dispatch(d.click(win, "rem.new_item"))
    desk.dispatch(d.type("Water the cactus"))
    desk.dispatch(d.click(win, "rem.items"))  # clicking away does not add it
    assert not app.items and win.widget("rem.new_item").value == "Water the cactus"
    desk.dispatch(d.click(win, "rem.new_item"))
    desk.dispatch(d.keys("enter"))
    assert titles(app, "Tasks") == ["Water the cactus"]
    desk.dispatch(d.click(win, "rem.new_list"))
    desk.dispatch(d.type("Garden\n"))
    assert "Garden" in app.list_names() and win.data["current"] == "Garden"


def test_windows_pane_note_commits_when_the_caret_leaves(tasks):
    env, desk, app, d = session(tasks, "add_note", "windows")
    item = app.items[0]
    win = d.window("reminders")
    desk.dispatch(d.click_at(*play(desk, oracle(app, d)._at(win, item))))
    play(desk, d.set_field(win, "pane.notes", "Bring the receipt"))
    assert item["notes"] == "" and win.widget("pane.notes").value == "Bring the receipt"
    desk.dispatch(d.click(win, "pane.footer"))  # the pane's background
    assert item["notes"] == "Bring the receipt"
    play(desk, d.set_field(win, "pane.title", "Renamed"))
    assert item["title"] != "Renamed"
    desk.dispatch(d.keys("enter"))
    assert item["title"] == "Renamed"


def test_windows_star_context_menu_move_and_delete_confirm(tasks):
    env, desk, app, d = session(tasks, "move_to_list", "windows")
    params = pick(tasks, "move_to_list", "windows").params
    item = app.items[0]
    win = d.window("reminders")
    play(desk, oracle(app, d)._show(win, params["from_list"]))
    desk.dispatch(d.click_at(*play(desk, oracle(app, d)._at(win, item, "star"))))
    assert item["flagged"] is True
    desk.dispatch(d.click_at(*play(desk, oracle(app, d)._at(win, item)), "right_click"))
    labels = [i.label for i, _ in desk.popup.item_rects()]
    assert "Remove importance" in labels and f"Move task to {params['entry']['list']}" in labels
    play(desk, oracle(app, d)._popup_choose(f"move:{params['entry']['list']}"))
    assert env.check()[0] is True
    play(desk, oracle(app, d)._show(win, params["entry"]["list"]))
    desk.dispatch(d.click_at(*play(desk, oracle(app, d)._at(win, item)), "right_click"))
    play(desk, oracle(app, d)._popup_choose("Delete task"))
    desk.dispatch(d.click(d.dialog(win), "confirm.cancel"))
    assert app.items == [item]


def test_windows_completed_tasks_move_to_their_section(tasks):
    env, desk, app, d = session(tasks, "complete_reminder", "windows")
    item = app.items[0]
    win = d.window("reminders")
    desk.dispatch(d.click_at(*play(desk, oracle(app, d)._at(win, item, "circle"))))
    rows = win.widget("rem.items").rows
    assert item["completed"] and rows[0] == ("header", "Completed  1") and rows[1][1] is item


def test_gnome_drag_to_list_list_menu_and_multiline_paste(tasks):
    env, desk, app, d = session(tasks, "move_to_list", "linux")
    params = pick(tasks, "move_to_list", "linux").params
    win = d.window("reminders")
    play(desk, oracle(app, d)._show(win, params["from_list"]))
    play(
        desk,
        oracle(app, d)._o_move(
            params["entry"]["title"], params["from_list"], params["entry"]["list"]
        ),
    )
    assert env.check()[0] is True
    item = app.items[0]
    play(desk, oracle(app, d)._show(win, params["entry"]["list"]))
    desk.dispatch(d.click_at(*play(desk, oracle(app, d)._at(win, item))))
    play(desk, d.choose(win, "pane.list", params["from_list"]))  # the pane's List moves it back
    assert item["list"] == params["from_list"] and env.check()[0] is False
    desk.dispatch(d.click(win, "rem.list_menu"))
    assert [i.label for i, _ in desk.popup.item_rects()] == ["Rename", "Delete"]
    desk.dispatch(d.keys("escape"))
    desk.dispatch(d.click(win, "rem.new_item"))
    desk.dispatch(d.type("Pack the tent\nBuy gas\nCheck the map"))
    here = win.data["current"]
    assert here == params["entry"]["list"]
    assert titles(app, here) == ["Pack the tent", "Buy gas"]  # the last line waits
    assert win.widget("rem.new_item").value == "Check the map"
    desk.dispatch(d.keys("enter"))
    assert titles(app, here)[-1] == "Check the map"


def test_gnome_pane_delete_and_inbox_is_protected(tasks):
    env, desk, app, d = session(tasks, "delete_reminder", "linux")
    params = pick(tasks, "delete_reminder", "linux").params
    win = d.window("reminders")
    desk.dispatch(d.click_row(win, "rem.lists", "Inbox", kind="right_click"))
    assert not any(i.enabled for i in desk.popup.items)
    desk.dispatch(d.keys("escape"))
    item = next(it for it in app.items if it["title"] == params["title"])
    desk.dispatch(d.click_at(*play(desk, oracle(app, d)._at(win, item))))
    desk.dispatch(d.click(win, "pane.delete"))
    assert titles(app) == [params["other"]] and env.check()[0] is True


def test_same_seed_and_actions_give_identical_screens(tasks):
    task = pick(tasks, "call_person", "linux")

    def run(seed):
        env = SimDesktopEnv()
        env.reset(seed=seed, options={"task": task})
        for action in env.desktop.apps["reminders"].oracle(task, Driver(env.desktop)):
            env.step(action)
        return hashlib.sha256(env.screenshot().tobytes()).hexdigest(), env.check()[0]

    assert run(3) == run(3)
    assert run(3)[1] is True and run(4)[0] != run(3)[0]


def test_scrolls_to_an_item_below_the_fold(tasks):
    env, desk, app, d = session(tasks, "complete_reminder", "macos")
    for i in range(20):
        app.items.insert(0, {**app.items[-1], "title": f"Filler {i}", "completed": False})
    app.touch()
    win = d.window("reminders")
    target = next(
        it
        for it in app.items
        if it["title"] == pick(tasks, "complete_reminder", "macos").params["title"]
    )
    actions = []
    gen = oracle(app, d)._at(win, target, "circle")
    while True:
        try:
            action = next(gen)
        except StopIteration as stop:
            point = stop.value
            break
        actions.append(action)
        desk.dispatch(action)
    assert actions and all(a.kind == "scroll" for a in actions)
    desk.dispatch(Action(kind="click", x=point[0], y=point[1]))
    assert target["completed"] and env.check()[0] is True
