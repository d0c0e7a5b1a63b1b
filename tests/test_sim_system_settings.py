"""System Settings / Settings / GNOME Settings on the simulated desktop: near misses the
checkers must reject, the panes and paths the phrasings name, and determinism."""

from __future__ import annotations

import hashlib
import random

import pytest

from cua_bench.checkers import evaluate
from cua_bench.envs.sim import SimDesktopEnv
from cua_bench.envs.sim.apps.system_settings import (
    CHILDREN,
    EXTRA_LABELS,
    SIDEBAR,
    SystemSettingsOracle,
)
from cua_bench.envs.sim.oracle import Driver
from cua_bench.envs.sim.solve import solve_task
from cua_bench.schema import Action
from cua_bench.tasks import generate_tasks

LOOKS = ("macos", "windows", "linux")


@pytest.fixture(scope="module")
def tasks(catalog):
    return generate_tasks(catalog, apps=["system_settings"])


@pytest.fixture(scope="module")
def one_per_template(tasks):
    """The first task of each (OS, template)."""
    out = {}
    for t in tasks:
        out.setdefault((t.os, t.template_id), t)
    return out


def _env(task, seed=0, distractors=True):
    env = SimDesktopEnv(distractors=distractors)
    env.reset(seed=seed, options={"task": task})
    return env


def _run(env, gen):
    """Dispatch the actions of an oracle-style generator."""
    for action in gen:
        env.step(action)


@pytest.mark.parametrize("mistake", ["skip_commit", "wrong_place"])
def test_every_near_miss_fails_its_checker(one_per_template, mistake):
    solved = []
    seed = {"skip_commit": 0, "wrong_place": 1}[mistake]
    for (look, tid), task in sorted(one_per_template.items()):
        result = solve_task(task, seed, mistake=mistake)
        if result.success:
            solved.append(f"{look} {tid} seed {seed}")
    assert not solved, f"near misses that pass the checker: {solved}"
    assert len(one_per_template) == 18 * 3


def test_sidebar_names_every_pane_the_phrasings_name():
    names = {look: {label for _, label in SIDEBAR[look]} for look in LOOKS}
    assert {
        "Wi-Fi",
        "Bluetooth",
        "Notifications",
        "Sound",
        "Focus",
        "General",
        "Appearance",
        "Control Center",
        "Privacy & Security",
        "Displays",
        "Wallpaper",
        "Lock Screen",
        "Users & Groups",
        "Keyboard",
        "Mouse",
        "Trackpad",
    } <= names["macos"]
    assert {
        "System",
        "Bluetooth & devices",
        "Network & internet",
        "Personalization",
        "Accounts",
        "Time & language",
        "Privacy & security",
    } <= names["windows"]
    assert {
        "Wi-Fi",
        "Bluetooth",
        "Displays",
        "Sound",
        "Power",
        "Appearance",
        "Notifications",
        "Keyboard",
        "Mouse & Touchpad",
        "Privacy & Security",
        "System",
    } <= names["linux"]
    children = {k: {label for _, label in v} for k, v in CHILDREN.items()}
    assert {"Date & Time", "Language & Region"} <= children[("macos", "general")]
    assert {"Display", "Sound", "Notifications", "Power & battery"} <= children[
        ("windows", "system")
    ]
    assert {"Background", "Colors"} <= children[("windows", "personalization")]
    assert {"Touchpad", "Mouse"} <= children[("windows", "bluetooth_devices")]
    assert {"Date & Time", "Region & Language", "Users"} <= children[("linux", "system")]
    assert EXTRA_LABELS["night_light"] == {"windows": "Night light", "linux": "Night Light"}


@pytest.mark.parametrize("look", LOOKS)
def test_no_page_spills_out_of_the_window(one_per_template, look):
    env = _env(one_per_template[(look, "output_volume")], distractors=False)
    app = env.desktop.apps["system_settings"]
    win = app.main_windows()[0]
    pages = [(k,) for k, _ in SIDEBAR[look]]
    for parent in list(pages):
        pages += [parent + (k,) for k, _ in CHILDREN.get((look, parent[0]), [])]
    pages += {
        "macos": [("notifications", "app:Mail"), ("focus", "focus:Sleep")],
        "windows": [
            ("system", "display", "night_light"),
            ("system", "sound", "volume_mixer"),
            ("network", "wifi", "available"),
            ("time_language", "language_region", "lang_options"),
            ("time_language", "language_region", "formats"),
        ],
        "linux": [("displays", "night_light")],
    }[look]
    c = win.content()
    for page in pages:
        app.go(win, list(page))
        win.rebuild()
        spill = [
            w.id for w in win.root.walk() if w.rect.bottom > c.bottom or w.rect.right > c.right
        ]
        assert not spill, (page, spill)


def test_macos_view_menu_and_night_shift_sheet(one_per_template):
    task = one_per_template[("macos", "night_light_schedule")]
    env = _env(task, seed=3)
    desk = env.desktop
    app = desk.apps["system_settings"]
    d = Driver(desk)
    _run(env, SystemSettingsOracle(app, task, d)._window())
    win = app.main_windows()[-1]
    _run(env, d.menu(win, "View", "Displays"))
    assert app.page(win) == ("displays",)
    env.step(d.click(win, "displays.night_shift"))
    sheet = desk.dialog_of(win)
    assert sheet is not None and sheet.title == "Night Shift"
    _run(env, d.choose(sheet, "night.schedule", "Custom"))
    assert sheet.widget("night.from.hour") is not None  # the times show once Custom is chosen
    env.step(d.click(sheet, "form.cancel"))  # not confirmed: nothing changes
    assert desk.system["display"]["night_light_schedule"] == "off"


def test_windows_wrong_place_is_country_not_regional_format(one_per_template):
    task = one_per_template[("windows", "region_formats")]
    env = _env(task, seed=2)
    desk = env.desktop
    app = desk.apps["system_settings"]
    d = Driver(desk)
    win = None

    def go():
        nonlocal win
        win = yield from SystemSettingsOracle(app, task, d)._goto(
            "time_language", "language_region"
        )

    _run(env, go())
    region = task.params["region"]["name"]
    _run(env, d.choose(win, "misc.country", region))
    assert evaluate(task.checker, env.state()).success is False
    _run(env, d.choose(win, "language.regional_format", task.params["region"]["win"]))
    assert evaluate(task.checker, env.state()).success is True


def test_wifi_wrong_password_keeps_the_dialog_and_joins_nothing(one_per_template):
    task = one_per_template[("linux", "wifi_join_network")]
    env = _env(task, seed=1)
    desk = env.desktop
    app = desk.apps["system_settings"]
    d = Driver(desk)
    win = None

    def go():
        nonlocal win
        oracle = SystemSettingsOracle(app, task, d)
        win = yield from oracle._goto("wifi")
        yield from oracle._toggle(win, "wifi.enabled", True)

    _run(env, go())
    _run(env, d.select_row(win, "wifi.networks", task.params["net"]))  # GNOME: one click
    dlg = desk.dialog_of(win)
    _run(env, d.set_field(dlg, "wifi.password", "not-the-password"))
    env.step(d.click(dlg, "form.ok"))
    assert desk.dialog_of(win) is dlg and dlg.widget("form.error") is not None
    assert desk.system["wifi"]["network"] != task.params["net"]
    _run(env, d.set_field(dlg, "wifi.password", task.params["pw"]))
    env.step(d.keys("enter"))  # Enter in the password field submits
    assert desk.dialog_of(win) is None
    assert env.check()[0] is True


def test_radios_and_shared_sound_state(one_per_template):
    env = _env(one_per_template[("macos", "output_volume")], seed=4)
    app = env.desktop.apps["system_settings"]
    system = env.desktop.system
    system["bluetooth"]["devices"] = [{"name": "X", "paired": True, "connected": True}]
    app.set_bluetooth(False)
    assert system["bluetooth"]["devices"][0]["connected"] is False
    app.set_wifi(False)
    assert system["wifi"]["network"] is None
    # the output volume is the current output device's volume (audio_settings shows it)
    system["sound"]["devices"] = [{"name": "USB", "kind": "output", "volume": 40, "muted": False}]
    system["sound"]["output_device"] = "USB"
    app.set_output_volume(70)
    assert system["sound"]["devices"][0]["volume"] == 70


def test_same_seed_same_actions_same_pixels(one_per_template):
    task = one_per_template[("windows", "add_user")]
    hashes = []
    for _ in range(2):
        env = _env(task, seed=7)
        d = Driver(env.desktop, rng=random.Random(7))
        frames = []
        for action in env.desktop.apps["system_settings"].oracle(task, d):
            env.step(action)
            frames.append(hashlib.sha256(env.screenshot().tobytes()).hexdigest())
        hashes.append(frames)
    assert hashes[0] == hashes[1]
    assert len(set(hashes[0])) > 5  # the screen changes as the oracle works
    env.step(Action(kind="wait"))
    assert env.check()[0] is True
