"""The simulated desktop: gymnasium contract, determinism, the three looks, interaction."""

from __future__ import annotations

import hashlib
import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import cua_bench.envs  # noqa: F401  (registers cua-bench/sim-v0)
from cua_bench.envs.sim import SUPPORTED_APPS, SimDesktopEnv, TaskNotSupported
from cua_bench.envs.sim.oracle import Driver
from cua_bench.schema import Action
from cua_bench.tasks import generate_tasks


@pytest.fixture(scope="module")
def sample_tasks(catalog):
    """One task per (supported app, OS)."""
    out = {}
    for app in sorted(SUPPORTED_APPS):
        for t in generate_tasks(catalog, apps=[app]):
            out.setdefault((app, t.os), t)
    return out


def digest(env: SimDesktopEnv) -> str:
    return hashlib.sha256(env.screenshot().tobytes()).hexdigest()


def test_check_env_on_every_supported_app_and_look(sample_tasks):
    for (app, os_name), task in sample_tasks.items():
        env = SimDesktopEnv(task=task, max_steps=5)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            check_env(env, skip_render_check=True)
        obs, info = env.reset(seed=1)
        assert env.observation_space.contains(obs), (app, os_name)
        assert obs["screenshot"].shape == (800, 1280, 3) and obs["instruction"] == task.instruction
        assert info["success"] is False and info["look"] == os_name


def test_registered_id_and_make(sample_tasks):
    task = next(iter(sample_tasks.values()))
    env = gymnasium.make("cua-bench/sim-v0", task=task, width=1920, height=1080)
    obs, _ = env.reset(seed=0)
    assert obs["screenshot"].shape == (1080, 1920, 3)


def test_step_contract_and_truncation(sample_tasks):
    task = sample_tasks[("text_editor", "linux")]
    env = SimDesktopEnv(task=task, max_steps=3)
    env.reset(seed=0)
    for i in range(3):
        obs, reward, terminated, truncated, info = env.step(Action(kind="wait"))
        assert reward == 0.0 and not terminated and truncated == (i == 2)
        assert info["step"] == i + 1
    env.reset(seed=0)
    _, _, terminated, _, info = env.step({"kind": "finished"})
    assert terminated and info["agent_ended"] == "finished"


def test_same_seed_and_actions_give_identical_frames(sample_tasks):
    for (app, os_name), task in sample_tasks.items():
        hashes = []
        for _ in range(2):
            env = SimDesktopEnv()
            env.reset(seed=7, options={"task": task})
            run = [digest(env)]
            for action in env.desktop.apps[app].oracle(task, Driver(env.desktop)):
                env.step(action)
                run.append(digest(env))
            hashes.append(run)
        assert hashes[0] == hashes[1], (app, os_name)


def test_seeds_vary_the_initial_screen(sample_tasks):
    task = sample_tasks[("text_editor", "windows")]
    env = SimDesktopEnv()
    frames = set()
    for seed in range(6):
        env.reset(seed=seed, options={"task": task})
        frames.add(digest(env))
    assert len(frames) >= 4


def test_unsupported_app_is_a_clear_error(catalog):
    task = generate_tasks(catalog, apps=["spreadsheet"])[0]
    with pytest.raises(TaskNotSupported, match="not supported by sim-v0"):
        SimDesktopEnv().reset(seed=0, options={"task": task})


def _pixel(env: SimDesktopEnv, x: int, y: int) -> tuple[int, ...]:
    return tuple(int(v) for v in np.asarray(env.screenshot())[y, x])


def test_macos_landmarks(sample_tasks):
    env = SimDesktopEnv(distractors=False)
    env.reset(seed=0, options={"task": sample_tasks[("text_editor", "macos")]})
    desk = env.desktop
    assert desk.theme.global_menu_bar and desk.theme.top_height == 24
    titles = [t for t, _ in desk.top_menu_titles()]
    assert titles[:2] == ["__app__", "File"]  # the app's menus live in the menu bar
    assert _pixel(env, 640, 4) == tuple(desk.theme.top_bar["color"])
    win = desk.focused_window
    buttons = dict(win.chrome_buttons())
    assert (
        buttons["close"].x < buttons["minimize"].x < buttons["maximize"].x < 80
    )  # traffic lights, left
    assert any(a == "__trash__" for a, _ in desk.dock_icons())  # the Dock with the Trash
    assert all(r.bottom <= desk.height and r.y > desk.height - 70 for _, r in desk.dock_icons())


def test_windows_landmarks(sample_tasks):
    env = SimDesktopEnv(distractors=False)
    env.reset(seed=0, options={"task": sample_tasks[("text_editor", "windows")]})
    desk = env.desktop
    assert desk.theme.top_height == 0 and desk.theme.bottom_bar["kind"] == "taskbar"
    assert desk.start_button() is not None and desk.start_button().y > desk.height - 44
    win = desk.focused_window
    names = [n for n, _ in sorted(win.chrome_buttons(), key=lambda nr: nr[1].x)]
    assert (
        names == ["minimize", "maximize", "close"]
        and dict(win.chrome_buttons())["close"].right == win.rect.w
    )
    assert win.has_menu_row and [m.title for m, _ in win.menu_titles()][0] == "File"
    assert _pixel(env, 5, desk.height - 5) == tuple(desk.theme.bottom_bar["color"])


def test_gnome_landmarks(sample_tasks):
    env = SimDesktopEnv(distractors=False)
    env.reset(seed=0, options={"task": sample_tasks[("text_editor", "linux")]})
    desk = env.desktop
    assert desk.theme.top_bar["kind"] == "gnome" and desk.theme.bottom_height == 0
    assert desk.activities_button().x < 20
    assert _pixel(env, 640, 2) == tuple(desk.theme.top_bar["color"])
    win = desk.focused_window
    buttons = dict(win.chrome_buttons())
    assert (
        buttons["close"].right > win.rect.w - 20 and "menu" in buttons
    )  # header bar: menu and close, right
    assert not win.has_menu_row


def test_launchers_open_apps_in_each_look(sample_tasks):
    for os_name in ("macos", "windows", "linux"):
        env = SimDesktopEnv(distractors=False)
        env.reset(seed=0, options={"task": sample_tasks[("text_editor", os_name)]})
        desk = env.desktop
        for win in list(desk.windows):
            desk.close_window(win)
        d = Driver(desk)
        for action in d.open_app("text_editor"):
            env.step(action)
        assert (
            desk.focused_window is not None and desk.focused_window.app.app_id == "text_editor"
        ), os_name


def test_a_window_too_small_for_its_layout_renders(catalog):
    """At 640x400 a background file manager can be squeezed until its list has a
    negative height (Windows calculator task, seed 16): that widget draws nothing
    instead of Pillow raising 'y1 must be greater than or equal to y0' from reset."""
    from cua_bench.tasks import generate_tasks

    task = next(
        t
        for t in generate_tasks(catalog, apps=["calculator"])
        if t.task_id == "windows.calculator.decimal_to_base.31fa49420d"
    )
    env = SimDesktopEnv(width=640, height=400)
    obs, _ = env.reset(seed=16, options={"task": task})
    squeezed = [
        w for win in env.desktop.windows for w in win.root.walk() if w.rect.w < 0 or w.rect.h < 0
    ]
    assert squeezed, "the regression state has no squeezed widget any more"
    assert obs["screenshot"].shape == (400, 640, 3)
