"""The mail app (Mail / Outlook / Thunderbird): near-miss endings the checkers must
reject, the UI paths the phrasings name in each look, drag and drop, drafts on close,
and seeded, deterministic screens."""

from __future__ import annotations

import hashlib
import random

import pytest

from cua_bench.checkers import evaluate
from cua_bench.envs.sim import SimDesktopEnv
from cua_bench.envs.sim.apps.mail import DISTRACTOR_FOLDERS, DISTRACTOR_MESSAGES, MailOracle
from cua_bench.envs.sim.oracle import Driver
from cua_bench.envs.sim.solve import solve_task
from cua_bench.schema import Action
from cua_bench.tasks import generate_tasks

LOOKS = ("macos", "windows", "linux")


@pytest.fixture(scope="module")
def mail_tasks(catalog):
    return generate_tasks(catalog, apps=["mail"])


def first(tasks, look, template):
    return next(t for t in tasks if t.os == look and t.template_id == template)


def fresh(tasks, look, template, seed=0, distractors=True):
    """A reset env for a task, with the viewer in front, and a Driver."""
    task = first(tasks, look, template)
    env = SimDesktopEnv(distractors=distractors)
    env.reset(seed=seed, options={"task": task})
    desk = env.desktop
    d = Driver(desk)
    app = desk.apps["mail"]
    for action in oracle(env, d)._viewer():
        env.step(action)
    return env, desk, app, app.viewer(), d, task


def oracle(env, d):
    """The mail oracle of the env's task, to run its pieces one at a time."""
    return MailOracle(env.desktop.apps["mail"], env.task, d)


def run(env, actions):
    for a in actions:
        env.step(a)


def test_every_template_has_both_near_misses_and_each_fails(mail_tasks):
    """skip_commit and wrong_place reach an ending the checker rejects, on every template
    and look, while the same oracle without the mistake succeeds."""
    templates = sorted({t.template_id for t in mail_tasks})
    assert len(templates) == 18
    wrong = []
    for look in LOOKS:
        for template in templates:
            task = first(mail_tasks, look, template)
            if not solve_task(task, 7).success:
                wrong.append(f"{task.task_id}: oracle failed")
            for mistake in ("skip_commit", "wrong_place"):
                if solve_task(task, 7, mistake=mistake).success is not False:
                    wrong.append(f"{task.task_id}: {mistake} passed the checker")
    assert not wrong, wrong


def test_unsent_reply_and_reply_to_sender_only_are_rejected(mail_tasks):
    env, desk, app, win, d, task = fresh(mail_tasks, "macos", "reply_all")
    index = oracle(env, d)._find(task.params["subject"], task.params["sender"]["email"])
    run(env, oracle(env, d)._select(win, index))
    env.step(d.keys("mod", "r"))  # Reply, not Reply All
    cw = desk.focused_window
    assert cw.data["kind"] == "compose" and task.params["other"]["email"] not in cw.data["c"]["to"]
    run(env, oracle(env, d)._type_body(cw, task.params["reply"]))
    assert env.check()[0] is False  # not sent yet
    env.step(d.click(cw, "compose.send"))
    assert desk.apps["mail"].sent[-1]["to"] == [task.params["sender"]["email"]]
    assert env.check()[0] is False  # the other recipient never got it


@pytest.mark.parametrize("look", LOOKS)
def test_settings_paths_named_in_the_phrasings(mail_tasks, look):
    env, desk, app, win, d, _ = fresh(mail_tasks, look, "rule_move_from_sender")
    rules_path, sig_path = {
        "macos": (("Mail", "Settings…"), ("Mail", "Settings…")),
        "windows": (("File", "Manage Rules & Alerts…"), ("File", "Options")),
        "linux": (("Tools", "Message Filters"), ("Tools", "Account Settings")),
    }[look]
    run(env, d.menu(win, *rules_path))
    dlg = d.dialog(win)
    assert (
        dlg.title
        == {"macos": "Settings", "windows": "Outlook Options", "linux": "Account Settings"}[look]
    )
    tabs = dlg.widget("settings.tabs").labels
    assert {"macos": "Rules", "windows": "Rules", "linux": "Message Filters"}[look] in tabs
    assert {"macos": "Signatures", "windows": "Mail", "linux": "Account"}[look] in tabs
    env.step(d.keys("escape"))
    assert desk.dialog_of(win) is None
    run(env, d.menu(win, *sig_path))
    dlg = d.dialog(win)
    if dlg.widget("settings.signature") is None:  # Settings and Options open on General
        label = app.tab_label("signature")
        r = next(r for lbl, r in dlg.widget("settings.tabs").tab_rects() if lbl == label)
        env.step(d.click_at(*dlg.to_screen(r).center))
    run(env, d.set_field(dlg, "settings.signature", "Cheers, Alex"))
    env.step(d.click(dlg, "settings.cancel"))
    assert app.state["signature"] == ""  # Cancel keeps the old signature
    if look == "macos":
        env.step(d.keys("cmd", ","))  # Command-, opens Settings too
        assert d.dialog(win).title == "Settings"


def test_rule_needs_ok_and_apply_rules_moves_existing_mail(mail_tasks):
    env, desk, app, win, d, task = fresh(mail_tasks, "linux", "rule_move_from_sender")
    person, folder = task.params["person"], task.params["folder"]
    app.inbox.append(
        {
            "from": person["email"],
            "to": ["alex@example.com"],
            "cc": [],
            "subject": "Hello",
            "body": "Hi.",
            "attachments": [],
            "read": False,
            "flagged": False,
            "folder": "Inbox",
        }
    )
    run(env, oracle(env, d)._open_settings(win, "rules"))
    dlg = d.dialog(win)
    env.step(d.click(dlg, "rules.add"))
    form = d.dialog(dlg)
    run(env, d.set_field(form, "rule.from", person["email"]))
    run(env, d.choose(form, "rule.folder", folder))
    env.step(d.keys("escape"))  # the filter dialog dismissed: nothing saved
    assert app.rules == [r for r in app.rules if r["from"] != person["email"]]
    assert env.check()[0] is False
    env.step(d.click(dlg, "rules.add"))
    form = d.dialog(dlg)
    run(env, d.set_field(form, "rule.from", person["email"]))
    run(env, d.choose(form, "rule.folder", folder))
    env.step(d.click(form, "form.ok"))
    assert env.check()[0] is True
    env.step(d.click(dlg, "rules.run"))  # Run Now applies it to the Inbox
    assert app.inbox[-1]["folder"] == folder


@pytest.mark.parametrize("look", LOOKS)
def test_reply_and_forward_shortcuts(mail_tasks, look):
    env, desk, app, win, d, task = fresh(mail_tasks, look, "forward")
    index = oracle(env, d)._find(task.params["subject"], task.params["sender"]["email"])
    run(env, oracle(env, d)._select(win, index))
    env.step(d.keys("mod", "r"))
    cw = desk.focused_window
    c = cw.data["c"]
    assert c["to"] == task.params["sender"]["email"]
    assert c["subject"].lower() == ("re: " + task.params["subject"]).lower()
    env.step(d.keys("mod", "w"))  # unchanged: closes without asking
    assert cw.closed and desk.dialog_of(cw) is None
    run(env, d.focus(win))
    env.step(
        d.keys(
            *{"macos": ("cmd", "shift", "f"), "windows": ("ctrl", "f"), "linux": ("ctrl", "l")}[
                look
            ]
        )
    )
    fw = desk.focused_window
    assert fw.data["kind"] == "compose" and fw.data["c"]["to"] == ""
    assert task.params["subject"] in fw.data["c"]["subject"]


@pytest.mark.parametrize("look", LOOKS)
def test_drag_a_message_onto_a_folder(mail_tasks, look):
    env, desk, app, win, d, task = fresh(mail_tasks, look, "move_to_folder")
    index = oracle(env, d)._find(task.params["subject"], task.params["person"]["email"])
    key = f"inbox:{index}"
    run(env, oracle(env, d)._drag_to_folder(win, key, "Inbox"))  # dropped where it already is
    assert app.inbox[index]["folder"] == "Inbox"
    run(env, oracle(env, d)._drag_to_folder(win, key, app.trash_name))
    assert app.inbox[index]["folder"] == app.trash_name and env.check()[0] is False
    run(env, oracle(env, d)._select(win, index))
    run(env, oracle(env, d)._drag_to_folder(win, key, task.params["folder"]))
    assert env.check()[0] is True


def test_drag_onto_the_dock_trash_deletes(mail_tasks):
    env, desk, app, win, d, task = fresh(mail_tasks, "macos", "delete_message")
    index = oracle(env, d)._find(task.params["subject"], task.params["person"]["email"])
    run(env, d.show_row(win, "mail.messages", f"inbox:{index}"))
    row = win.widget("mail.messages").row_rect(f"inbox:{index}", win)
    x, y = d.visible_point(win, row, "mail.messages")
    trash = next(r for aid, r in desk.dock_icons() if aid == "__trash__")
    env.step(Action(kind="drag", x=x, y=y, end_x=trash.center[0], end_y=trash.center[1]))
    assert env.check()[0] is True


def steps(env, gen):
    """Dispatch an oracle piece's actions; return its value (a window it opened)."""
    try:
        while True:
            env.step(next(gen))
    except StopIteration as stop:
        return stop.value


@pytest.mark.parametrize("look", LOOKS)
def test_closing_a_message_asks_to_save_a_draft(mail_tasks, look):
    env, desk, app, win, d, task = fresh(mail_tasks, look, "save_draft")
    p = task.params
    drafts = len(app.drafts)

    def write_and_close():
        cw = steps(env, oracle(env, d)._new_compose(win))
        steps(
            env,
            oracle(env, d)._fill(cw, to=p["person"]["email"], subject=p["subject"], body=p["note"]),
        )
        return cw

    def close(cw, answer):
        close = next(r for n, r in cw.chrome_buttons() if n == "close")
        env.step(d.click_at(*cw.to_screen(close).center))
        env.step(d.click(d.dialog(cw), f"confirm.{answer}"))

    cw = write_and_close()
    close(cw, "cancel")
    assert not cw.closed and len(app.drafts) == drafts
    close(cw, "dont_save")
    assert cw.closed and len(app.drafts) == drafts and env.check()[0] is False
    cw = write_and_close()
    close(cw, "save")
    assert cw.closed and len(app.drafts) == drafts + 1 and env.check()[0] is True
    # Opening the draft and sending it moves it from Drafts to Sent.
    steps(env, d.focus(win))
    steps(env, oracle(env, d)._folder(win, "__drafts__"))
    steps(env, d.select_row(win, "mail.messages", f"drafts:{drafts}", kind="double_click"))
    cw = desk.focused_window
    assert cw.data["c"]["subject"] == p["subject"]
    env.step(d.click(cw, "compose.send"))
    assert len(app.drafts) == drafts and app.sent[-1]["subject"] == p["subject"]
    assert env.check()[0] is False  # no longer a draft, and it went out


def test_send_refuses_a_bad_address(mail_tasks):
    env, desk, app, win, d, _ = fresh(mail_tasks, "windows", "compose_send")
    sent = len(app.sent)
    cw = steps(env, oracle(env, d)._new_compose(win))
    run(env, d.set_field(cw, "compose.to", "maria.lopez"))
    env.step(d.click(cw, "compose.send"))
    assert len(app.sent) == sent and desk.dialog_of(cw) is not None
    env.step(d.keys("enter"))
    run(env, d.set_field(cw, "compose.to", "Maria Lopez"))  # a contact's name resolves
    env.step(d.keys("ctrl", "enter"))
    assert app.sent[-1]["to"] == ["maria.lopez@example.com"]


def test_viewing_marks_read_and_thunderbird_keys(mail_tasks):
    env, desk, app, win, d, task = fresh(mail_tasks, "linux", "reply")
    index = oracle(env, d)._find(task.params["subject"], task.params["person"]["email"])
    assert app.inbox[index]["read"] is False
    run(env, oracle(env, d)._select(win, index))
    assert app.inbox[index]["read"] is True
    env.step(d.keys("m"))
    assert app.inbox[index]["read"] is False
    env.step(d.keys("s"))
    assert app.inbox[index]["flagged"] is True
    env.step(d.keys("j"))
    assert app.inbox[index]["folder"] == "Junk"


def test_mark_folder_read_by_opening_one_message_is_not_enough(mail_tasks):
    env, desk, app, win, d, task = fresh(mail_tasks, "windows", "mark_folder_read")
    folder = task.params["folder"]
    run(env, oracle(env, d)._folder(win, folder))
    key = app.visible_messages(win)[0][0]
    run(env, d.select_row(win, "mail.messages", key))
    assert env.check()[0] is False
    run(env, d.context(win, "mail.sidebar", folder, "Mark all as read"))
    assert env.check()[0] is True


def test_search_filters_the_list(mail_tasks):
    env, desk, app, win, d, task = fresh(mail_tasks, "macos", "move_all_from_sender")
    email = task.params["person"]["email"]
    run(env, d.set_field(win, "toolbar.search", email))
    shown = app.visible_messages(win)
    assert len(shown) == 2 and all(m["from"] == email for _, m in shown)
    run(env, d.set_field(win, "toolbar.search", ""))
    assert len(app.visible_messages(win)) > 2


def test_seeded_distractors_vary_and_stay_out_of_the_pools(catalog, mail_tasks):
    pools = catalog.app("mail").pools
    subjects = set(pools["email_subjects"]) | {s["subject"] for s in pools["mail_newsletters"]}
    subjects |= {m["subject"] for m in pools["mails"]}
    people = {p["email"] for p in pools["people"]}
    assert not subjects & {m[1] for m in DISTRACTOR_MESSAGES}
    attachments = {m["attachment"] for m in pools["mails"]}
    assert not attachments & {f for m in DISTRACTOR_MESSAGES for f in m[3]}
    assert not people & {m[0] for m in DISTRACTOR_MESSAGES}
    assert not set(pools["mail_folders"]) & set(DISTRACTOR_FOLDERS)
    task = first(mail_tasks, "macos", "create_folder")
    seen = set()
    for seed in range(4):
        env = SimDesktopEnv()
        env.reset(seed=seed, options={"task": task})
        inbox = env.desktop.apps["mail"].inbox
        seen.add(tuple(m["subject"] for m in inbox))
    assert len(seen) > 1


@pytest.mark.parametrize("look", LOOKS)
def test_same_seed_and_actions_give_the_same_screens(mail_tasks, look):
    task = first(mail_tasks, look, "reply")

    def episode(seed):
        env = SimDesktopEnv()
        env.reset(seed=seed, options={"task": task})
        d = Driver(env.desktop, rng=random.Random(0))
        hashes = []
        for i, action in enumerate(env.desktop.apps["mail"].oracle(task, d)):
            env.step(action)
            if i % 4 == 0 or action.kind == "finished":
                hashes.append(hashlib.sha256(env.screenshot().tobytes()).hexdigest())
        assert env.check()[0] is True
        return hashes

    assert episode(11) == episode(11)
    assert episode(11)[0] != episode(12)[0]


def test_checker_rejects_a_reply_saved_only_as_a_draft(mail_tasks):
    """A hand-made near miss: the right reply, left in Drafts."""
    env, desk, app, win, d, task = fresh(mail_tasks, "windows", "reply")
    p = task.params
    app.drafts.append(
        {
            "to": [p["person"]["email"]],
            "cc": [],
            "bcc": [],
            "subject": "RE: " + p["subject"],
            "body": p["reply"],
            "attachments": [],
        }
    )
    assert evaluate(task.checker, env.state()).success is False
