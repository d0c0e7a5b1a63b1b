"""Calendar / Outlook Calendar / GNOME Calendar on the simulated desktop: near misses
the checkers must reject, the UI paths the phrasings name in each look, event editing
by keyboard, context menu and drag, .ics import, and determinism."""

from __future__ import annotations

import datetime as dt
import hashlib

import pytest

from cua_bench.envs.sim import SimDesktopEnv
from cua_bench.envs.sim.apps.calendar import CalendarOracle, MonthGrid, parse_ics
from cua_bench.envs.sim.dates import parse_date, parse_time, time_label
from cua_bench.envs.sim.oracle import Driver
from cua_bench.envs.sim.solve import solve_task
from cua_bench.schema import Action
from cua_bench.tasks import generate_tasks

ICS = (
    "BEGIN:VCALENDAR\nVERSION:2.0\nBEGIN:VEVENT\nDTSTART:20270611T190000\n"
    "DTEND:20270611T213000\nSUMMARY:Jazz in the Park\nLOCATION:Riverside Park\n"
    "END:VEVENT\nEND:VCALENDAR\n"
)


@pytest.fixture(scope="module")
def tasks(catalog):
    return generate_tasks(catalog, apps=["calendar"])


def pick(tasks, template, os_name):
    return next(t for t in tasks if t.template_id == template and t.os == os_name)


def session(tasks, template, os_name, *, seed=0, distractors=False):
    env = SimDesktopEnv(distractors=distractors)
    env.reset(seed=seed, options={"task": pick(tasks, template, os_name)})
    desk = env.desktop
    app = desk.apps["calendar"]
    d = Driver(desk)
    return env, desk, app, d


def oracle(env, d):
    """The calendar's oracle on this episode, for its pieces (moves and points)."""
    return CalendarOracle(env.desktop.apps["calendar"], env.task, d)


def play(desk, actions):
    """Dispatch a generator's actions; returns the generator's return value."""
    while True:
        try:
            desk.dispatch(next(actions))
        except StopIteration as stop:
            return stop.value


def find(app, title):
    return next(e for e in app.events if e["title"] == title)


@pytest.mark.parametrize("mistake", ["skip_commit", "wrong_place"])
def test_every_near_miss_is_rejected(tasks, mistake):
    accepted = []
    for template in sorted({t.template_id for t in tasks}):
        for os_name in ("macos", "windows", "linux"):
            result = solve_task(pick(tasks, template, os_name), 4, mistake=mistake)
            if result.success is not False:
                accepted.append(f"{os_name} {template}")
    assert not accepted


def test_cancelled_editor_changes_nothing(tasks):
    env, desk, app, d = session(tasks, "change_location", "windows")
    before = [dict(e) for e in app.events]
    ev = app.events[0]
    win, dlg = play(desk, oracle(env, d)._open_editor(ev))
    play(desk, d.set_field(dlg, "event.location", "Somewhere else"))
    desk.dispatch(d.click(dlg, "event.cancel"))
    assert app.events == before and env.check()[0] is False


def test_editor_refuses_an_end_before_the_start(tasks):
    env, desk, app, d = session(tasks, "create_event", "linux")
    win = d.window("calendar")
    desk.dispatch(d.click(win, "cal.add"))
    dlg = d.dialog(win)
    play(desk, d.set_field(dlg, "event.title", "Backwards"))
    play(desk, d.set_field(dlg, "event.start", "3:00 PM"))
    play(desk, d.set_field(dlg, "event.end", "2:00 PM"))
    desk.dispatch(d.click(dlg, "event.ok"))
    assert desk.dialog_of(win) is dlg and "before it starts" in dlg.data["error"]
    assert not app.events
    play(desk, d.set_field(dlg, "event.end", "16:30"))
    desk.dispatch(Action(kind="hotkey", keys=["enter"]))  # Return in a field commits
    assert find(app, "Backwards")["end"] == "16:30"


def test_macos_file_new_event_and_all_day_checkbox(tasks):
    env, desk, app, d = session(tasks, "all_day_event", "macos")
    win = d.window("calendar")
    play(desk, d.menu(win, "File", "New Event"))
    dlg = d.dialog(win)
    assert dlg.widget("event.start").visible
    desk.dispatch(d.click(dlg, "event.all_day"))
    assert dlg.widget("event.start") is None  # hidden: all-day events have no times
    play(desk, d.set_field(dlg, "event.title", "Office closed"))
    play(desk, d.set_field(dlg, "event.date", "February 3"))
    desk.dispatch(d.click(dlg, "event.ok"))
    ev = find(app, "Office closed")
    assert (ev["date"], ev["all_day"], ev["start"], ev["end"]) == ("2027-02-03", True, None, None)
    assert win.data["month"] == [2027, 2]  # the calendar shows what it saved
    grid = win.widget("cal.grid")
    assert isinstance(grid, MonthGrid) and grid.chip_rect(ev, dt.date(2027, 2, 3)) is not None


def test_macos_keyboard_menus_and_context_menu(tasks):
    env, desk, app, d = session(tasks, "move_event_to_calendar", "macos")
    win = d.window("calendar")
    ev = app.events[0]
    day = dt.date.fromisoformat(ev["date"])
    play(desk, oracle(env, d)._goto(win, day))
    point = oracle(env, d)._chip_point(win, ev, day)
    desk.dispatch(d.click_at(*point))
    desk.dispatch(d.keys("mod", "d"))  # Edit > Duplicate
    assert sum(e["title"] == ev["title"] for e in app.events) == 2
    desk.dispatch(d.keys("delete"))  # the duplicate is selected; Delete removes it
    assert sum(e["title"] == ev["title"] for e in app.events) == 1
    desk.dispatch(Action(kind="key_down", keys=["ctrl"]))  # Control-click opens the same menu
    desk.dispatch(d.click_at(*oracle(env, d)._chip_point(win, ev, day)))
    desk.dispatch(Action(kind="key_up", keys=["ctrl"]))
    labels = [i.label for i, _ in desk.popup.item_rects()]
    assert labels[:4] == ["Get Info", "Copy", "Duplicate", "Delete"]
    task_cal = pick(tasks, "move_event_to_calendar", "macos").params["cal"]
    assert task_cal in labels
    play(desk, oracle(env, d)._popup_choose(f"calendar:{task_cal}"))
    assert ev["calendar"] == task_cal and env.check()[0] is True


def test_macos_edit_delete_removes_the_selected_calendar_with_its_events(tasks):
    env, desk, app, d = session(tasks, "delete_calendar", "macos")
    name = pick(tasks, "delete_calendar", "macos").params["name"]
    app.events.append(
        {**app._event("Old kickoff", dt.date(2027, 1, 20), "09:00", "10:00"), "calendar": name}
    )
    win = d.window("calendar")
    play(desk, d.select_row(win, "cal.calendars", name))
    play(desk, d.menu(win, "Edit", "Delete"))
    dlg = d.dialog(win)
    desk.dispatch(d.click(dlg, "confirm.delete"))
    assert name not in app.calendar_names() and not any(e["calendar"] == name for e in app.events)


def test_windows_add_calendar_upload_from_file(tasks):
    env, desk, app, d = session(tasks, "import_ics", "windows")
    desk.fs.write("~/Desktop/extra.ics", ICS)
    win = d.window("calendar")
    desk.dispatch(d.click(win, "cal.add_calendar"))
    dlg = d.dialog(win)
    assert [r.key for r in dlg.widget("addcal.nav").rows] == [
        "Create blank calendar",
        "Upload from file",
    ]
    play(desk, d.select_row(dlg, "addcal.nav", "Upload from file"))
    assert not dlg.widget("addcal.import").enabled  # nothing chosen yet
    desk.dispatch(d.click(dlg, "addcal.browse"))
    play(desk, oracle(env, d)._open_file(d.dialog(dlg), "Desktop", "extra.ics"))
    desk.dispatch(d.click(dlg, "addcal.import"))
    ev = find(app, "Jazz in the Park")
    assert (ev["date"], ev["start"], ev["end"], ev["calendar"]) == (
        "2027-06-11",
        "19:00",
        "21:30",
        "Calendar",
    )
    assert win.data["month"] == [2027, 6]


def test_windows_calendar_context_menu_and_blank_calendar(tasks):
    env, desk, app, d = session(tasks, "delete_calendar", "windows")
    name = pick(tasks, "delete_calendar", "windows").params["name"]
    win = d.window("calendar")
    play(desk, d.context(win, "cal.calendars", name, "Delete calendar"))
    desk.dispatch(d.click(d.dialog(win), "confirm.cancel"))
    assert name in app.calendar_names()
    desk.dispatch(d.click_row(win, "cal.calendars", "Calendar", kind="right_click"))
    assert not desk.popup.items[0].enabled  # the default calendar stays
    desk.dispatch(d.keys("escape"))
    desk.dispatch(d.click(win, "cal.add_calendar"))
    dlg = d.dialog(win)
    play(desk, d.set_field(dlg, "addcal.name", name))
    desk.dispatch(d.click(dlg, "addcal.save"))
    assert "already exists" in dlg.data["error"] and desk.dialog_of(win) is dlg


def test_gnome_popover_edit_delete_and_manage_calendars(tasks):
    env, desk, app, d = session(tasks, "delete_event", "linux")
    params = pick(tasks, "delete_event", "linux").params
    ev = find(app, params["title"])
    day = dt.date.fromisoformat(ev["date"])
    win = d.window("calendar")
    play(desk, oracle(env, d)._goto(win, day))
    desk.dispatch(d.click_at(*oracle(env, d)._chip_point(win, ev, day)))
    pop = d.dialog(win)
    assert pop.widget("popover.title").text == params["title"]
    desk.dispatch(d.click(pop, "popover.edit"))
    editor = d.dialog(win)
    assert editor.widget("event.delete").text == "Delete Event"
    desk.dispatch(d.click(editor, "event.delete"))
    assert env.check()[0] is True
    play(desk, d.menu(win, "Calendar", "Manage Calendars…"))
    manage = d.dialog(win)
    desk.dispatch(d.click(manage, "manage.add"))
    form = d.dialog(manage)
    play(desk, d.set_field(form, "calform.name", "Climbing"))
    desk.dispatch(d.click(form, "calform.ok"))
    assert "Climbing" in [r.key for r in manage.widget("manage.calendars").rows]
    play(desk, d.select_row(manage, "manage.calendars", "Personal"))
    assert not manage.widget("manage.remove").enabled


def test_drag_moves_an_event_and_repeats_show_every_week(tasks):
    env, desk, app, d = session(tasks, "stop_repeating", "linux")
    ev = app.events[0]
    assert ev["repeat"] == "weekly"
    first = dt.date.fromisoformat(ev["date"])
    win = d.window("calendar")
    play(desk, oracle(env, d)._goto(win, first))
    grid = win.widget("cal.grid")
    shown = [day for day in grid.days if grid.chip_rect(ev, day) is not None]
    assert shown and all((day - first).days % 7 == 0 and day >= first for day in shown)
    start = oracle(env, d)._chip_point(win, ev, first)
    target = next(
        day
        for day in grid.days
        if day.month == first.month and day != first and not grid.chips(day)[0]
    )
    end = oracle(env, d)._day_point(win, target)
    desk.dispatch(Action(kind="drag", x=start[0], y=start[1], end_x=end[0], end_y=end[1]))
    assert ev["date"] == target.isoformat()


def test_copy_and_paste_onto_another_day(tasks):
    env, desk, app, d = session(tasks, "duplicate_event", "windows")
    params = pick(tasks, "duplicate_event", "windows").params
    play(
        desk,
        oracle(env, d)._o_duplicate(params["title"], params["date"]["iso"], dt.date(2027, 9, 1)),
    )
    copies = [e for e in app.events if e["title"] == params["title"]]
    assert sorted(e["date"] for e in copies) == sorted([params["date"]["iso"], "2027-09-01"])
    assert len({(e["start"], e["end"]) for e in copies}) == 1


def test_typed_dates_times_and_ics():
    assert parse_date("Thu 1/28/2027") == parse_date("January 28") == dt.date(2027, 1, 28)
    assert parse_date("2027-03-18") == parse_date("18 March 2027") == dt.date(2027, 3, 18)
    assert parse_date("January 28th") == dt.date(2027, 1, 28) and parse_date("9:30 a.m.") is None
    assert parse_date("Feb 30") is None and parse_date("soon") is None
    assert parse_time("9am") == parse_time("9:00 AM") == parse_time("9 a.m.") == "09:00"
    assert parse_time("12:30 PM") == "12:30" and parse_time("21:05") == "21:05"
    assert parse_time("9") is None and parse_time("25:00") is None
    assert time_label("00:15") == "12:15 AM" and time_label("13:30") == "1:30 PM"
    (ev,) = parse_ics(ICS)
    assert (ev["title"], ev["location"], ev["all_day"]) == (
        "Jazz in the Park",
        "Riverside Park",
        False,
    )
    (day,) = parse_ics(
        "BEGIN:VEVENT\nDTSTART;VALUE=DATE:20270704\nSUMMARY:Fourth\nRRULE:FREQ=YEARLY\nEND:VEVENT"
    )
    assert (day["all_day"], day["start"], day["repeat"]) == (True, None, "yearly")


def test_same_seed_and_actions_give_identical_screens(tasks):
    task = pick(tasks, "reschedule_event", "macos")

    def run(seed):
        env = SimDesktopEnv()
        env.reset(seed=seed, options={"task": task})
        d = Driver(env.desktop)
        for action in env.desktop.apps["calendar"].oracle(task, d):
            env.step(action)
        return hashlib.sha256(env.screenshot().tobytes()).hexdigest(), env.check()[0]

    assert run(7) == run(7)
    assert run(7)[1] is True and run(8)[0] != run(7)[0]


@pytest.mark.parametrize("os_name", ["macos", "windows", "linux"])
def test_a_full_day_shows_four_chips_and_the_rest_behind_more(tasks, os_name):
    env, desk, app, d = session(tasks, "create_event", os_name)
    day = dt.date(2027, 1, 20)
    for hour in range(8, 14):
        app.events.append(app._event(f"Slot {hour}", day, f"{hour:02d}:00", f"{hour:02d}:30"))
    app.touch()
    win = d.window("calendar")
    grid = win.widget("cal.grid")
    chips, more = grid.chips(day)
    assert (len(chips), more) == (3, 3)  # four rows: three chips and "+3 more"
    more_rect = grid.more_rect(day)
    desk.dispatch(d.click_at(*d.visible_point(win, more_rect, "cal.grid")))
    assert [i.label for i in desk.popup.items] == [
        "11:00 AM Slot 11",
        "12:00 PM Slot 12",
        "1:00 PM Slot 13",
    ]
    play(desk, oracle(env, d)._popup_choose("1:00 PM Slot 13"))
    assert win.data["selected"]["title"] == "Slot 13" and d.dialog(win) is not None
