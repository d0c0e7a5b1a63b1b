"""Contacts / People / GNOME Contacts on the simulated desktop: near misses the checker
must reject, the UI paths the phrasings name in each look, and determinism."""

from __future__ import annotations

import hashlib
from collections.abc import Iterator

import pytest

from cua_bench.envs.sim import SimDesktopEnv
from cua_bench.envs.sim.apps.contacts import ContactsApp, ContactsOracle, parse_date
from cua_bench.envs.sim.oracle import Driver
from cua_bench.envs.sim.solve import solve_task
from cua_bench.schema import Action
from cua_bench.tasks import generate_tasks


@pytest.fixture(scope="module")
def tasks(catalog):
    return generate_tasks(catalog, apps=["contacts"])


def first(tasks, template: str, os: str):
    return next(t for t in tasks if t.template_id == template and t.os == os)


def play(env: SimDesktopEnv, actions: Iterator[Action]) -> None:
    for action in actions:
        env.step(action)


def start(
    tasks, template: str, os: str, seed: int = 0
) -> tuple[SimDesktopEnv, Driver, ContactsApp]:
    env = SimDesktopEnv()
    env.reset(seed=seed, options={"task": first(tasks, template, os)})
    app = env.desktop.apps["contacts"]
    return env, Driver(env.desktop), app


def pick(env: SimDesktopEnv, d: Driver, label: str) -> Iterator[Action]:
    rect = next(r for item, r in env.desktop.popup.item_rects() if item.label == label)
    yield d.click_at(*rect.center)


def main_window(env: SimDesktopEnv, d: Driver, app: ContactsApp):
    play(env, d.open_app("contacts"))
    win = app.main_window()
    play(env, d.focus(win))
    return win


@pytest.mark.parametrize("mistake", ContactsOracle.near_misses)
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


@pytest.mark.parametrize("os", ["macos", "windows", "linux"])
def test_typed_but_not_committed_edit_is_not_saved(tasks, os):
    env, d, app = start(tasks, "change_phone", os)
    task = env.task
    person = task.params["person"]
    win = main_window(env, d, app)
    card = next(p for p in app.people if p["first"] == person["first"])
    play(env, d.select_row(win, "contacts.list", app.key_of(card)))
    env.step(d.click(win, "contacts.edit"))
    play(env, d.set_field(win, "edit.phone", task.params["phone"]))
    assert env.check()[0] is False  # the form shows the new number, the card does not
    assert card["phone"] == person["phone"]
    env.step(d.click(win, "contacts.cancel"))
    assert card["phone"] == person["phone"] and env.check()[0] is False
    env.step(d.click(win, "contacts.edit"))
    play(env, d.set_field(win, "edit.phone", task.params["phone"]))
    env.step(d.click(win, "contacts.done"))
    assert env.check()[0] is True


def test_macos_add_field_menu_and_date_formats(tasks):
    env, d, app = start(tasks, "add_birthday", "macos")
    day = env.task.params["day"]
    win = main_window(env, d, app)
    person = env.task.params["person"]
    card = next(p for p in app.people if p["last"] == person["last"])
    play(env, d.select_row(win, "contacts.list", app.key_of(card)))
    assert win.widget("edit.birthday") is None
    play(env, d.menu(win, "Card", "Add Field"))  # enters Edit mode and opens the submenu
    labels = [item.label for item, _ in env.desktop.popup.item_rects()]
    assert labels == ["Job Title", "Birthday", "Nickname", "URL"]
    play(env, pick(env, d, "Birthday"))
    play(env, d.set_field(win, "edit.birthday", "not a date"))
    env.step(d.click(win, "contacts.done"))
    assert card["birthday"] == "" and env.check()[0] is False  # an invalid date is dropped
    env.step(d.click(win, "contacts.edit"))
    assert win.widget("edit.birthday") is None  # an empty optional field is hidden again
    play(env, d.menu(win, "Card", "Add Field"))
    play(env, pick(env, d, "Birthday"))
    play(env, d.set_field(win, "edit.birthday", day["iso"]))  # typed as YYYY-MM-DD
    env.step(d.click(win, "contacts.done"))
    assert card["birthday"] == day["iso"] and env.check()[0] is True
    assert parse_date("3/9/1988") == parse_date("9 March 1988") == "1988-03-09"
    assert parse_date("Feb 30, 1990") is None


def test_sort_order_paths_per_look(tasks):
    # macOS: Contacts > Settings… > General > Sort By
    env, d, app = start(tasks, "sort_order", "macos")
    win = main_window(env, d, app)
    play(env, d.menu(win, "Contacts", "Settings…"))
    settings = env.desktop.focused_window
    assert settings.data["kind"] == "settings" and settings.title == "General"
    play(env, d.choose(settings, "settings.name_order", "Following last name"))
    assert app.settings["name_order"] == "last" and env.check()[0] is False
    play(env, d.choose(settings, "settings.sort_by", "Last Name"))
    play(env, d.choose(settings, "settings.sort_by", "First Name"))
    assert app.settings["sort_by"] == "first"
    # People: … > Settings, in the window
    env, d, app = start(tasks, "sort_order", "windows")
    win = main_window(env, d, app)
    env.step(d.click(win, "contacts.more"))
    play(env, pick(env, d, "Settings"))
    assert win.data["pane"] == "settings"
    play(env, d.choose(win, "settings.sort_by", "Last name"))
    assert app.settings["sort_by"] == "last"
    # GNOME Contacts: the header bar's main menu
    env, d, app = start(tasks, "sort_order", "linux")
    win = main_window(env, d, app)
    play(env, d.menu(win, "Contacts", "Sort by Surname"))
    assert app.settings["sort_by"] == "last"
    names = [row.cells[0] for row in win.widget("contacts.list").rows]
    lasts = [
        next(p for p in app.people if app.display_name(p) == n).get("last") or n for n in names
    ]
    assert lasts == sorted(lasts, key=str.casefold)


def test_macos_merge_needs_two_selected_cards(tasks):
    env, d, app = start(tasks, "merge_duplicates", "macos")
    person = env.task.params["person"]
    win = main_window(env, d, app)
    a, b = [p for p in app.people if p["last"] == person["last"]]
    play(env, d.select_row(win, "contacts.list", app.key_of(a)))
    card_menu = next(m for m in win.menus() if m.title == "Card")
    merge = next(i for i in card_menu.items if i.label == "Merge Selected Cards")
    assert not merge.enabled
    env.step(Action(kind="key_down", keys=["cmd"]))
    env.step(d.click_row(win, "contacts.list", app.key_of(b)))
    env.step(Action(kind="key_up", keys=["cmd"]))
    assert len(win.data["selected"]) == 2
    assert env.check()[0] is False
    play(env, d.menu(win, "Card", "Merge Selected Cards"))
    assert env.check()[0] is True
    assert win.widget("contacts.list").row_index_of(app.key_of(a)) is not None


def test_search_finds_by_phone_digits(tasks):
    env, d, app = start(tasks, "email_for_phone_number", "linux")
    phone = env.task.params["person"]["phone"]
    win = main_window(env, d, app)
    play(env, d.set_field(win, "contacts.search", phone.replace("(", "").replace(")", "")))
    rows = win.widget("contacts.list").rows
    assert [app.person_at(r.key)["phone"] for r in rows] == [phone]


def test_same_seed_and_actions_give_the_same_screenshot(tasks):
    task = first(tasks, "add_address", "windows")

    def run(seed: int) -> str:
        env = SimDesktopEnv()
        result = solve_task(task, seed, render=True, env=env)
        assert result.success
        return hashlib.sha256(env.screenshot().tobytes()).hexdigest()

    assert run(4) == run(4)
    assert run(4) != run(5)
