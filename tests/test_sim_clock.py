"""Clock on the simulated desktop: deterministic time, the editors each app has, the
near misses the checkers reject, the paths the phrasings name, and stable screenshots."""

from __future__ import annotations

import hashlib

import pytest

from cua_bench.checkers import evaluate
from cua_bench.envs.sim import SimDesktopEnv
from cua_bench.envs.sim.apps.clock import ClockOracle
from cua_bench.envs.sim.oracle import Driver
from cua_bench.envs.sim.solve import solve_task
from cua_bench.schema import Action
from cua_bench.tasks import generate_tasks


@pytest.fixture(scope="module")
def tasks(catalog):
    return generate_tasks(catalog, apps=["clock"])


def task_of(tasks, template: str, look: str):
    return next(t for t in tasks if t.template_id == template and t.os == look)


def open_clock(tasks, look: str, template: str = "one_time_alarm"):
    env = SimDesktopEnv(distractors=False)
    env.reset(seed=0, options={"task": task_of(tasks, template, look)})
    app = env.desktop.apps["clock"]
    return env, app, app.main_windows()[-1], Driver(env.desktop)


def oracle(env, d) -> ClockOracle:
    """The clock's oracle on this episode, for its pieces (pages, alarms, timers)."""
    return ClockOracle(env.desktop.apps["clock"], env.task, d)


def run(env, actions) -> None:
    for action in actions:
        env.step(action)


def go_to(env, app, win, d, tab: str) -> None:
    """Switch the window to ``tab`` the way the oracle does (tabs or navigation list)."""
    run(env, oracle(env, d)._front(tab))


def test_time_passes_only_through_actions(tasks):
    env, app, win, d = open_clock(tasks, "macos", "stopwatch_laps")
    go_to(env, app, win, d, "stopwatch")
    assert app.stopwatch["elapsed_s"] == 0
    env.step(d.click(win, "stopwatch.start"))  # the click itself takes a second
    assert app.stopwatch["elapsed_s"] == 1.0
    env.step(Action(kind="wait", duration_s=2.5))
    env.step(d.click(win, "stopwatch.lap"))
    env.step(Action(kind="wait"))  # a wait without a duration: 5 s
    env.step(d.click(win, "stopwatch.lap"))
    env.step(d.click(win, "stopwatch.stop"))
    sw = app.stopwatch
    assert sw["laps"] == [{"number": 1, "elapsed_s": 3.5}, {"number": 2, "elapsed_s": 6.0}]
    assert (sw["running"], sw["elapsed_s"]) == (False, 10.5)
    env.step(Action(kind="wait", duration_s=60))
    assert sw["elapsed_s"] == 10.5  # stopped: time no longer counts
    assert win.widget("stopwatch.time").text == "00:10.50"


def test_timers_count_down_and_ring(tasks):
    env, app, win, d = open_clock(tasks, "windows", "quick_timer")
    run(env, oracle(env, d)._new_timer(1, "Tea"))  # Windows adds it, then Start on its card
    timer = app.timers[-1]
    assert timer["running"] and timer["duration_s"] == 60
    env.step(Action(kind="wait", duration_s=30))
    assert 25 <= timer["remaining_s"] <= 30
    env.step(Action(kind="wait", duration_s=40))
    assert not timer["running"] and timer["remaining_s"] == 60
    assert any("Tea" in n.body for n in env.desktop.notifications)


def test_editor_labels_and_invalid_time(tasks):
    for look, name, repeat in (
        ("macos", "Label", "Repeat"),
        ("windows", "Alarm name", "Repeat alarm"),
        ("linux", "Name", "Repeat"),
    ):
        env, app, win, d = open_clock(tasks, look)
        go_to(env, app, win, d, "alarms")
        before = [dict(a) for a in app.alarms]
        env.step(d.click(win, "clock.add"))
        dlg = d.dialog(win)
        assert dlg.widget("alarm.label_label").text == name
        repeat_id = "alarm.repeat_on" if look == "windows" else "alarm.repeat_label"
        widget = dlg.widget(repeat_id)
        assert (widget.label if look == "windows" else widget.text) == repeat
        env.step(Action(kind="type", text="25:99"))
        env.step(d.click(dlg, "alarm.save"))
        assert env.desktop.dialog_of(win) is dlg  # stays open, says why
        assert "time" in dlg.widget("form.error").text
        assert app.alarms == before


def test_paths_the_phrasings_name(tasks):
    env, app, win, d = open_clock(tasks, "macos")
    run(env, d.menu(win, "View", "Timers"))
    assert win.data["tab"] == "timers"
    env, app, win, d = open_clock(tasks, "windows")
    run(env, d.select_row(win, "clock.nav", "world"))
    assert win.widget("clock.page_title").text == "World clock"
    run(env, d.select_row(win, "clock.nav", "focus"))  # a page of its own: no + there
    assert win.widget("clock.add") is None
    env, app, win, d = open_clock(tasks, "linux", "add_world_clock")
    go_to(env, app, win, d, "world")
    env.step(d.click(win, "clock.add"))
    dlg = d.dialog(win)
    assert dlg.title == "Add a New World Clock"
    env.step(Action(kind="type", text="sao"))  # accents do not matter to the search
    rows = [r.key for r in dlg.widget("city.results").rows]
    assert rows[0] == "São Paulo"
    run(env, d.select_row(dlg, "city.results", "São Paulo"))
    env.step(d.click(dlg, "city.add"))
    assert {"city": "São Paulo"} in app.world_clocks


def test_near_misses_hand_made(tasks):
    """A few endings built by hand that look almost right and must be rejected."""
    task = task_of(tasks, "turn_off_alarm", "linux")
    env = SimDesktopEnv(distractors=False)
    env.reset(seed=1, options={"task": task})
    app, d = env.desktop.apps["clock"], Driver(env.desktop)
    win = app.main_windows()[-1]
    run(env, oracle(env, d)._front("alarms"))
    i = oracle(env, d)._alarm_index(task.params["alarm"]["h24"], task.params["alarm"]["label"])
    env.step(d.click(win, f"alarm.{i}.delete"))  # deleted, not switched off
    assert env.check()[0] is False

    task = task_of(tasks, "move_alarm_time", "windows")
    env.reset(seed=1, options={"task": task})
    app, d = env.desktop.apps["clock"], Driver(env.desktop)
    win = app.main_windows()[-1]
    run(env, oracle(env, d)._front("alarms"))
    i = oracle(env, d)._alarm_index(task.params["alarm"]["h24"], task.params["alarm"]["label"])
    env.step(d.click(win, f"alarm.{i}.title"))
    env.step(Action(kind="type", text=task.params["new"]["text"]))
    dlg = d.dialog(win)
    env.step(d.click(dlg, "alarm.cancel"))  # typed the new time, then cancelled
    assert env.check()[0] is False
    assert evaluate(task.checker, env.state()).detail


@pytest.mark.parametrize("mistake", ["skip_commit", "wrong_place"])
def test_near_misses_are_rejected(tasks, mistake):
    """One task per template and look: the oracle with the mistake must not succeed."""
    seen, failures = set(), []
    for task in tasks:
        if (task.template_id, task.os) in seen:
            continue
        seen.add((task.template_id, task.os))
        if solve_task(task, 4, mistake=mistake).success:
            failures.append(task.task_id)
    assert not failures, failures


def test_same_seed_same_screens(tasks):
    task = task_of(tasks, "stopwatch_laps", "linux")
    hashes = []
    for seed in (3, 3, 4):
        env = SimDesktopEnv()
        env.reset(seed=seed, options={"task": task})
        desk = env.desktop
        for action in desk.apps["clock"].oracle(task, Driver(desk)):
            env.step(action)
        hashes.append(hashlib.sha256(env.screenshot().tobytes()).hexdigest())
        assert env.check()[0]
    assert hashes[0] == hashes[1]
    assert hashes[0] != hashes[2]
