"""``success_visible``: does a task's success show on the final frame at all?

A judge sees only the instruction and the last screenshot, so a task whose success
leaves no trace on screen (a mail sent, after which the client returns to the inbox)
can only be judged by guessing. This measures it instead of hiding it: the oracle
solves the task as a person would and stops; the same seed is then replayed with the
committing action (the last one after which the checker turned true) left out. If the
two final frames are the same once the clock and the notifications are masked, the
success is not visible. The oracle is never made to end on a view that shows the
result.
"""

from __future__ import annotations

import random
from typing import Any

import numpy as np

from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.oracle import Driver
from cua_bench.envs.sim.render import clock_rects
from cua_bench.schema import Action, Task, TaskJudgeability

MAX_STEPS = 200


def frame_and_masks(env: Any) -> tuple[np.ndarray, list[Rect]]:
    """The current frame and the rectangles that say nothing about the task."""
    desk = env.desktop
    assert desk is not None
    return np.array(env.screenshot()), clock_rects(desk) + [n.rect for n in desk.notifications]


def frames_match(a: np.ndarray, b: np.ndarray, masks: list[Rect]) -> bool:
    """Whether two frames are equal outside ``masks``."""
    a, b = a.copy(), b.copy()
    for r in masks:
        a[max(0, r.y) : max(0, r.bottom), max(0, r.x) : max(0, r.right)] = 0
        b[max(0, r.y) : max(0, r.bottom), max(0, r.x) : max(0, r.right)] = 0
    return bool(np.array_equal(a, b))


def committing_step(passed: list[bool]) -> int | None:
    """Index of the committing action: the last one after which the checker turned
    true (``passed[i]``: the checker after action i); None when it never did."""
    turned = [i for i, ok in enumerate(passed) if ok and (i == 0 or not passed[i - 1])]
    return turned[-1] if turned else None


def judge_task(task: Task, seed: int, *, env: Any) -> TaskJudgeability:
    """``success_visible`` of ``task`` on the simulated desktop ``env`` (a
    ``SimDesktopEnv``, typed loosely because the environment's ``success_visible`` hook
    calls this module) at ``seed``."""
    env.reset(seed=seed, options={"task": task})
    desk = env.desktop
    assert desk is not None
    driver = Driver(desk, mistake=None, rng=random.Random(seed))
    actions: list[Action] = []
    passed: list[bool] = []
    for action in desk.apps[task.app].oracle(task, driver):
        env.step(action)
        actions.append(action)
        passed.append(env.check()[0] is True)
        if desk.terminated or len(actions) >= MAX_STEPS:
            break
    row = {
        "task_id": task.task_id,
        "app": task.app,
        "template_id": task.template_id,
        "os": task.os,
        "look": desk.theme.name,
        "env": env.env_id,
        "seed": seed,
        "steps": len(actions),
    }
    if not passed or not passed[-1]:
        return TaskJudgeability(**row, detail="the oracle did not solve the task")
    commit = committing_step(passed)
    solved, solved_masks = frame_and_masks(env)
    env.reset(seed=seed, options={"task": task})
    for i, action in enumerate(actions):
        if i != commit:
            env.step(action)
    skipped, skipped_masks = frame_and_masks(env)
    visible = not frames_match(solved, skipped, solved_masks + skipped_masks)
    return TaskJudgeability(**row, success_visible=visible, committing_step=commit)
