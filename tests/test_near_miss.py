"""Honest near misses: tried before they are made, kept only when a judge must look."""

from __future__ import annotations

import random

import numpy as np
import pytest

from cua_bench.envs.sim import SUPPORTED_APPS, SimDesktopEnv
from cua_bench.envs.sim.judgeability import frame_and_masks, frames_match
from cua_bench.envs.sim.near_miss import OUTCOMES, NearMissScreen, Trial
from cua_bench.envs.sim.oracle import Driver
from cua_bench.policies import NearMissPolicy
from cua_bench.resources import default_catalog_dir
from cua_bench.tasks import generate_tasks, load_catalog
from cua_bench.tasks.perturb import wrong_values


@pytest.fixture(scope="module")
def sim_tasks():
    tasks = generate_tasks(load_catalog(default_catalog_dir()), apps=sorted(SUPPORTED_APPS))
    return {t.task_id: t for t in tasks}


def one_per_app(sim_tasks, step=7):
    seen, out = set(), []
    for t in list(sim_tasks.values())[::step]:
        if t.app not in seen:
            seen.add(t.app)
            out.append(t)
    return out


def play(env, policy, task, seed, max_steps=40):
    env.reset(seed=seed, options={"task": task})
    policy.reset(task, env, seed)
    actions = []
    for _ in range(max_steps):
        action = policy.act({}).action
        actions.append(action)
        _o, _r, terminated, truncated, _i = env.step(action)
        if terminated or truncated:
            break
    return actions


def oracle_frame(env, task, seed):
    env.reset(seed=seed, options={"task": task})
    d = Driver(env.desktop, rng=random.Random(0))
    for action in env.desktop.apps[task.app].oracle(task, d):
        env.step(action)
    assert env.check()[0] is True
    return frame_and_masks(env)


def test_chosen_near_miss_fails_and_differs_from_success_and_start(sim_tasks):
    env, policy = SimDesktopEnv(), NearMissPolicy(max_steps=40)
    checked = 0
    for task in one_per_app(sim_tasks):
        env.reset(seed=3, options={"task": task})
        start = frame_and_masks(env)
        success = oracle_frame(env, task, 3)
        play(env, policy, task, 3)
        if policy.chosen is None:
            continue
        checked += 1
        final = frame_and_masks(env)
        assert env.check()[0] is False, (task.task_id, policy.config)
        assert not frames_match(final[0], success[0], final[1] + success[1]), task.task_id
        assert not frames_match(final[0], start[0], final[1] + start[1]), task.task_id
        assert policy.config["mistake"] == policy.chosen
    assert checked >= len(SUPPORTED_APPS) - 1


def test_the_episode_replays_the_screened_trial_and_is_seeded(sim_tasks):
    task = next(t for t in sim_tasks.values() if t.app == "mail")
    env = SimDesktopEnv()
    runs = []
    for _ in range(2):
        policy = NearMissPolicy(max_steps=40)
        actions = play(env, policy, task, 11)
        runs.append((policy.chosen, actions, np.array(env.screenshot())))
    assert runs[0][0] == runs[1][0] and runs[0][1] == runs[1][1]
    assert np.array_equal(runs[0][2], runs[1][2])
    chosen = policy.screening.chosen
    assert list(chosen.actions) == runs[0][1][: len(chosen.actions)]


def test_wrong_values_the_oracle_cannot_find_are_dropped_not_played(sim_tasks):
    # A wrong value absent from the seeded desktop (a file, note or page that is not
    # there) makes the oracle give up: the screen drops it and tries the next one.
    env = SimDesktopEnv()
    screen = NearMissScreen(env, max_steps=40)
    skipped = 0
    firsts = {}
    for t in sim_tasks.values():
        if t.os == "linux" and t.template_id in ("rename_item", "rename_note", "pin_tab"):
            firsts.setdefault(t.template_id, t)
    assert len(firsts) == 3
    for task in firsts.values():
        screening = screen.screen(task, 0, exhaustive=True)
        values = [t for t in screening.trials if t.mode == "wrong_value"]
        for i, trial in enumerate(values):
            if trial.outcome == "gave_up" and trial.actions:
                skipped += 1
                assert i == len(values) - 1 or values[i + 1].detail != trial.detail
        if screening.chosen is not None:
            assert screening.chosen.outcome == "near_miss"
    assert skipped, "no wrong value was ever missing from the desktop in this sample"


def test_screening_lists_why_each_dropped_mode_was_dropped(sim_tasks):
    env = SimDesktopEnv()
    screen = NearMissScreen(env, max_steps=40)
    reasons = set()
    for task in list(sim_tasks.values())[::180]:
        screening = screen.screen(task, 0, exhaustive=True)
        assert (
            set(screening.kept()) | set(screening.dropped()) == {t.mode for t in screening.trials}
            or screening.chosen is None
        )
        for mode, why in screening.dropped().items():
            assert why.split(" ")[0] in OUTCOMES[1:], (mode, why)
            reasons.add(why.split(" ")[0])
        if screening.chosen is not None:
            assert screening.chosen.honest
    assert reasons, "no mode was ever dropped: the screen is not screening"


def test_no_honest_mode_means_no_near_miss_episode():
    policy = NearMissPolicy()
    policy.chosen, policy.screening = None, None
    policy._plan = iter(())
    out = policy.act({})
    assert out.action.kind == "fail"
    assert Trial("x", "near_miss", ()).honest and not Trial("x", "start_frame", ()).honest


def test_wrong_values_cover_every_slot_first_and_are_seeded(sim_tasks):
    from cua_bench.tasks.generate import slot_domain

    task = next(t for t in sim_tasks.values() if t.template_id == "compose_send")
    first = list(wrong_values(task, random.Random(5)))
    again = list(wrong_values(task, random.Random(5)))
    assert [c.task.params for c in first] == [c.task.params for c in again]
    app = load_catalog(default_catalog_dir()).app("mail")
    template = app.template("compose_send")
    slots = {
        n
        for n, s in template.slots.items()
        if s.sampled and not s.hidden and len(slot_domain(s, app.pools)) > 1
    }
    assert slots and {c.slot for c in first[: len(slots)]} == slots
    for c in first:
        changed = [k for k in task.params if task.params[k] != c.task.params[k]]
        assert changed and c.task.instruction == task.instruction
