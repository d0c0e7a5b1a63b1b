"""Stickies / Sticky Notes / Xpad on the simulated desktop: near misses the checkers must
reject, each look's menus, colours drawn from state, and determinism."""

from __future__ import annotations

import hashlib
import random

import pytest

from cua_bench.checkers import evaluate
from cua_bench.envs.sim import SimDesktopEnv
from cua_bench.envs.sim.apps.sticky_notes import StickyNotesOracle
from cua_bench.envs.sim.apps.sticky_notes.data import COLORS
from cua_bench.envs.sim.oracle import Driver
from cua_bench.envs.sim.solve import solve_task
from cua_bench.schema import Action
from cua_bench.tasks import generate_tasks


@pytest.fixture(scope="module")
def one_per_template(catalog):
    out = {}
    for t in generate_tasks(catalog, apps=["sticky_notes"]):
        out.setdefault((t.os, t.template_id), t)
    return out


def _env(task, seed=0):
    env = SimDesktopEnv()
    env.reset(seed=seed, options={"task": task})
    return env


def _run(env, gen):
    for action in gen:
        env.step(action)


def _front_note(env, task, text):
    """Launch the app if needed and bring the note ``text`` forward."""
    app = env.desktop.apps["sticky_notes"]
    d = Driver(env.desktop)
    oracle = StickyNotesOracle(app, task, d)
    box = {}

    def go():
        if not app.running:
            yield from oracle._launch()
        box["win"] = yield from oracle._note(app.find(text))

    _run(env, go())
    return app, d, box["win"]


@pytest.mark.parametrize("mistake", ["skip_commit", "wrong_place"])
def test_every_near_miss_fails_its_checker(one_per_template, mistake):
    seed = {"skip_commit": 0, "wrong_place": 1}[mistake]
    solved = [
        f"{look} {tid}"
        for (look, tid), task in sorted(one_per_template.items())
        if solve_task(task, seed, mistake=mistake).success
    ]
    assert not solved, f"near misses that pass the checker: {solved}"
    assert len(one_per_template) == 16 * 3


@pytest.mark.parametrize("look", ["windows", "linux"])
def test_closing_a_note_hides_it_instead_of_deleting(one_per_template, look):
    # Sticky Notes and Xpad keep a closed note: closing is not deleting.
    task = one_per_template[(look, "delete_note")]
    env = _env(task, seed=2)
    app, d, win = _front_note(env, task, task.params["note"])
    if look == "windows":
        close = next(r for n, r in win.chrome_buttons() if n == "close")
        env.step(d.click_at(*win.to_screen(close).center))
    else:
        _run(env, StickyNotesOracle(app, task, d)._right_click(win, "Close"))
    assert app.window_of(app.find(task.params["note"])) is None
    assert evaluate(task.checker, env.state()).success is False
    # it comes back from the notes list / the launcher, and can then be deleted
    win = None

    def again():
        nonlocal win
        oracle = StickyNotesOracle(app, task, d)
        win = yield from oracle._note(app.find(task.params["note"]))
        yield from oracle._delete(win, skip=False)

    _run(env, again())
    assert env.check()[0] is True


def test_stickies_close_asks_and_cancel_keeps_the_note(one_per_template):
    task = one_per_template[("macos", "delete_note")]
    env = _env(task, seed=1)
    app, d, win = _front_note(env, task, task.params["note"])
    _run(env, d.menu(win, "File", "Close"))
    dlg = env.desktop.dialog_of(win)
    assert dlg is not None and dlg.widget("confirm.dont_save") is not None
    env.step(d.click(dlg, "confirm.cancel"))
    assert app.find(task.params["note"]) is not None
    assert env.check()[0] is False


def test_each_look_offers_its_own_menus(one_per_template):
    # Stickies: menu bar File and Color menus
    task = one_per_template[("macos", "recolor_note")]
    env = _env(task)
    app, d, win = _front_note(env, task, task.params["note"])
    titles = {m.title: [i.label for i in m.items] for m in app.menus(win)}
    assert titles["File"] == ["New Note", "Close", "Import Text…", "Export Text…"]
    assert titles["Color"] == ["Yellow", "Blue", "Green", "Pink", "Purple", "Gray"]
    # Sticky Notes: the note's "…" menu
    task = one_per_template[("windows", "recolor_note")]
    env = _env(task)
    app, d, win = _front_note(env, task, task.params["note"])
    assert app.menus(win) == []
    env.step(d.click(win, "note.menu"))
    labels = [i.label for i, _ in env.desktop.popup.item_rects()]
    assert labels[-2:] == ["Notes list", "Delete note"] and "Purple" in labels
    # Xpad: the pad's right-click menu and its Properties dialog
    task = one_per_template[("linux", "recolor_note")]
    env = _env(task)
    app, d, win = _front_note(env, task, task.params["note"])
    _run(env, StickyNotesOracle(app, task, d)._right_click(win, "Properties…"))
    dlg = env.desktop.dialog_of(win)
    assert dlg.title == "Pad Properties"
    _run(env, d.choose(dlg, "props.color", task.params["color"].title()))
    env.step(d.click(dlg, "form.ok"))
    assert env.check()[0] is True


def test_a_note_is_drawn_in_its_colour(one_per_template):
    task = one_per_template[("linux", "recolor_note")]
    env = _env(task, seed=3)
    app, d, win = _front_note(env, task, task.params["note"])
    note = app.find(task.params["note"])
    app.set_color(note, "blue")
    env.step(Action(kind="wait"))  # a new frame, drawn from the changed state
    text = win.widget("note.text").rect
    x, y = win.rect.x + text.right - 6, win.rect.y + text.bottom - 6
    assert env.screenshot().getpixel((x, y)) == COLORS["blue"][0]


def test_same_seed_same_actions_same_pixels(one_per_template):
    task = one_per_template[("windows", "merge_notes")]
    runs = []
    for _ in range(2):
        env = _env(task, seed=11)
        d = Driver(env.desktop, rng=random.Random(11))
        frames = []
        for action in env.desktop.apps["sticky_notes"].oracle(task, d):
            env.step(action)
            frames.append(hashlib.sha256(env.screenshot().tobytes()).hexdigest())
        runs.append(frames)
    assert runs[0] == runs[1] and len(set(runs[0])) > 3
    assert env.check()[0] is True
