"""Notes / OneNote / Gnote on the simulated desktop: near misses the checker must
reject, the UI paths the phrasings name in each look, and determinism."""

from __future__ import annotations

import hashlib
from collections.abc import Iterator

import pytest

from cua_bench.envs.sim import SimDesktopEnv
from cua_bench.envs.sim.apps.notes import NotesApp, NotesOracle
from cua_bench.envs.sim.oracle import Driver
from cua_bench.envs.sim.solve import solve_task
from cua_bench.schema import Action
from cua_bench.tasks import generate_tasks


@pytest.fixture(scope="module")
def tasks(catalog):
    return generate_tasks(catalog, apps=["notes"])


def first(tasks, template: str, os: str):
    return next(t for t in tasks if t.template_id == template and t.os == os)


def play(env: SimDesktopEnv, actions: Iterator[Action]) -> None:
    for action in actions:
        env.step(action)


def start(tasks, template: str, os: str, seed: int = 0):
    env = SimDesktopEnv()
    env.reset(seed=seed, options={"task": first(tasks, template, os)})
    app: NotesApp = env.desktop.apps["notes"]
    d = Driver(env.desktop)
    play(env, d.open_app("notes"))
    win = app.main_window()
    play(env, d.focus(win))
    return env, d, app, win


@pytest.mark.parametrize("mistake", NotesOracle.near_misses)
def test_every_near_miss_fails_the_checker(tasks, mistake):
    passed = []
    seen = set()
    for task in tasks:
        if (task.template_id, task.os) in seen:
            continue
        seen.add((task.template_id, task.os))
        if solve_task(task, 3, mistake=mistake).success:
            passed.append(task.task_id)
    assert not passed


def test_first_line_is_the_title_and_typing_keeps_line_breaks(tasks):
    env, d, app, win = start(tasks, "new_note", "macos")
    title, sentence = env.task.params["title"], env.task.params["sentence"]
    env.step(d.click(win, "notes.new"))
    env.step(d.type(title + "\n"))
    note = win.data["selected"]
    assert (note["title"], note["body"]) == (title, "")
    assert win.widget("notes.editor").value == title + "\n"  # the new line stays
    env.step(d.type(sentence))
    assert (note["title"], note["body"]) == (title, sentence)
    assert env.check()[0] is True
    env.step(d.keys("mod", "z"))  # undo takes the sentence out again
    assert env.check()[0] is False


def test_gnote_new_note_placeholder_must_be_replaced(tasks):
    env, d, app, win = start(tasks, "new_note", "linux")
    title, sentence = env.task.params["title"], env.task.params["sentence"]
    env.step(d.click(win, "notes.new"))
    note = win.data["selected"]
    assert note["title"].startswith("New Note") and note["body"] == "Describe your new note here."
    env.step(d.type(title))  # the proposed title was selected
    assert note["title"] == title and env.check()[0] is False
    env.step(d.keys("shift", "ctrl", "end"))
    env.step(d.type("\n" + sentence))
    assert note["body"] == sentence and env.check()[0] is True


def test_export_paths_per_look(tasks):
    # Notes: File > Export as PDF…
    env, d, app, win = start(tasks, "export_note", "macos")
    title = env.task.params["title"]
    play(
        env,
        d.select_row(
            win, "notes.list", app.key_of(next(n for n in app.notes if n["title"] == title))
        ),
    )
    play(env, d.menu(win, "File", "Export as PDF…"))
    dlg = d.dialog(win)
    assert dlg.data["name"] == f"{title}.pdf"
    env.step(d.click(dlg, "save.ok"))
    assert env.desktop.fs.read(f"~/Documents/{title}.pdf").startswith("%PDF")
    # OneNote: File > Export…, the format matters
    env, d, app, win = start(tasks, "export_note", "windows")
    title, folder = env.task.params["title"], env.task.params["folder"]
    play(
        env,
        d.select_row(
            win, "notes.list", app.key_of(next(n for n in app.notes if n["title"] == title))
        ),
    )
    play(env, d.menu(win, "File", "Export…"))
    play(env, d.choose(d.dialog(win), "export.format", "Word Document (*.docx)"))
    env.step(d.click(d.dialog(win), "form.ok"))
    dlg = d.dialog(win)
    assert dlg.data["name"] == f"{title}.docx"
    if dlg.data["folder"] != folder:
        play(env, d.choose(dlg, "save.folder", folder))
    env.step(d.click(dlg, "save.ok"))
    assert env.desktop.fs.exists(f"~/{folder}/{title}.docx") and env.check()[0] is False
    # Gnote: the header bar menu's Export to HTML…
    env, d, app, win = start(tasks, "export_note", "linux")
    title = env.task.params["title"]
    play(
        env,
        d.select_row(
            win, "notes.list", app.key_of(next(n for n in app.notes if n["title"] == title))
        ),
    )
    play(env, d.menu(win, "Gnote", "Export to HTML…"))
    assert d.dialog(win).data["name"] == f"{title}.html"


def test_macos_delete_goes_to_recently_deleted(tasks):
    env, d, app, win = start(tasks, "delete_note", "macos")
    title = env.task.params["title"]
    note = next(n for n in app.notes if n["title"] == title)
    play(env, d.select_row(win, "notes.list", app.key_of(note)))
    env.step(d.click(win, "notes.delete"))
    assert env.check()[0] is True
    assert any(n is note for n in app.deleted)
    folders = win.widget("notes.folders")
    assert folders.row_index_of("__deleted__") is not None
    play(env, d.select_row(win, "notes.folders", "__deleted__"))
    assert [r.cells[0] for r in win.widget("notes.list").rows][0] == title


def test_drag_a_note_onto_a_folder(tasks):
    env, d, app, win = start(tasks, "move_note", "windows")
    p = env.task.params
    note = next(n for n in app.notes if n["title"] == p["title"])
    play(env, d.select_row(win, "notes.folders", p["from_folder"]))
    src = win.widget("notes.list").row_rect(app.key_of(note), win)
    dst = win.widget("notes.folders").row_rect(p["to_folder"], win)
    x0, y0 = d.visible_point(win, src, "notes.list")
    x1, y1 = d.visible_point(win, dst, "notes.folders")
    env.step(Action(kind="drag", x=x0, y=y0, end_x=x1, end_y=y1))
    assert note["folder"] == p["to_folder"] and env.check()[0] is True


def test_gnote_delete_notebook_unfiles_its_notes(tasks):
    env, d, app, win = start(tasks, "rename_folder", "linux")
    p = env.task.params
    play(env, d.context(win, "notes.folders", p["pair"]["old"], "Delete Notebook"))
    env.step(d.click(d.dialog(win), "confirm.delete"))
    note = next(n for n in app.notes if n["title"] == p["title"])
    assert note["folder"] == "Unfiled Notes"
    assert p["pair"]["old"] not in app.folder_names()


def test_same_seed_and_actions_give_the_same_screenshot(tasks):
    task = first(tasks, "find_and_move", "linux")

    def run(seed: int) -> str:
        env = SimDesktopEnv()
        result = solve_task(task, seed, render=True, env=env)
        assert result.success
        return hashlib.sha256(env.screenshot().tobytes()).hexdigest()

    assert run(2) == run(2)
    assert run(2) != run(3)
