"""``cua-bench/sim-v0``: the embedded simulated desktop as a gymnasium environment.

Observation: ``{"screenshot": uint8 array (H, W, 3), "instruction": str}``.
Action: a :class:`cua_bench.schema.Action` (or a dict of its fields).
Reward: always 0.0: the environment never scores the agent; rewards come from a judge
(and its calibration). ``info["success"]`` is the task checker's verdict on the current
state, the ground truth that no judge and no policy may see.

Reset options: ``{"task": Task | dict}``. The seed decides everything else: the
distractor content of every app, which other windows are open and where, whether the
task's app is already open, and the notifications on screen.
"""

from __future__ import annotations

import random
from functools import lru_cache
from typing import Any

import gymnasium
import numpy as np
from PIL import Image

from cua_bench.checkers import CheckResult, evaluate
from cua_bench.envs.sim.apps import SUPPORTED_APPS
from cua_bench.envs.sim.desktop import Desktop
from cua_bench.envs.sim.judgeability import judge_task
from cua_bench.envs.sim.render import render
from cua_bench.envs.sim.state import SimState
from cua_bench.envs.sim.theme import LOOKS, load_theme
from cua_bench.envs.spaces import ActionSpace, InstructionSpace
from cua_bench.errors import CuaBenchError
from cua_bench.schema import Action, Task

ENV_ID = "cua-bench/sim-v0"
NOTIFICATIONS = [
    ("Software Update", "New updates are available for your computer."),
    ("Calendar", "Team standup starts in 10 minutes."),
    ("Battery", "Your battery is running low (18%)."),
    ("Messages", "Sam: are we still on for lunch?"),
    ("Backup", "Your last backup finished successfully."),
    ("Mail", "3 new messages in Inbox."),
]


JUDGEABILITY_SEED = 0
"""Seed of the runs ``success_visible`` compares (the default of ``cua-bench tasks
judgeability``): it is a property of the task and the look, not of an episode's seed."""

_VISIBLE: dict[tuple[Any, ...], bool | None] = {}
"""success_visible per (task, look, screen size, distractors), for this process."""


class TaskNotSupported(CuaBenchError):
    """The task's app has no model in the simulated desktop."""


@lru_cache(maxsize=1)
def _app_names() -> dict[str, Any]:
    from cua_bench.resources import default_catalog_dir
    from cua_bench.tasks.catalog import load_apps

    return load_apps(default_catalog_dir())


def coerce_action(action: Any) -> Action:
    """An Action from an Action, a dict of its fields, or a (kind, ...) mapping."""
    if isinstance(action, Action):
        return action
    if isinstance(action, dict):
        return Action.model_validate(action)
    raise TypeError(
        f"an action must be a cua_bench.schema.Action or a dict, not {type(action).__name__}"
    )


class SimDesktopEnv(gymnasium.Env):
    """The simulated desktop in one of three OS looks."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 2}
    env_id = ENV_ID

    def __init__(
        self,
        *,
        task: Task | dict[str, Any] | None = None,
        look: str | None = None,
        width: int = 1280,
        height: int = 800,
        max_steps: int | None = None,
        distractors: bool = True,
        render_mode: str = "rgb_array",
    ) -> None:
        if look is not None and look not in LOOKS:
            raise CuaBenchError(f"unknown look {look!r}; choose from {', '.join(LOOKS)}")
        self.default_task = Task.model_validate(task) if isinstance(task, dict) else task
        self.look = look
        self.width, self.height = width, height
        self.max_steps = max_steps
        self.distractors = distractors
        self.render_mode = render_mode
        self.observation_space = gymnasium.spaces.Dict(
            {
                "screenshot": gymnasium.spaces.Box(0, 255, (height, width, 3), np.uint8),
                "instruction": InstructionSpace(),
            }
        )
        self.action_space = ActionSpace(width, height)
        self.desktop: Desktop | None = None
        self.task: Task | None = None
        self.steps = 0
        self._image: Image.Image | None = None

    @property
    def config(self) -> dict[str, Any]:
        """What an episode log records about this environment."""
        return {
            "width": self.width,
            "height": self.height,
            "look": self.desktop.theme.name if self.desktop else self.look,
            "max_steps": self.max_steps,
            "distractors": self.distractors,
        }

    # ---------------------------------------------------------------- gymnasium API

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, Any], dict[str, Any]]:
        super().reset(seed=seed)
        raw = (options or {}).get("task", self.default_task)
        if raw is None:
            raise CuaBenchError(
                "reset needs options={'task': ...} (or a task given to the environment)"
            )
        task = Task.model_validate(raw) if isinstance(raw, dict) else raw
        if task.app not in SUPPORTED_APPS:
            raise TaskNotSupported(
                f"task {task.task_id}: app {task.app!r} is not supported by sim-v0 (supported: {', '.join(sorted(SUPPORTED_APPS))})"
            )
        look = self.look or (task.os if task.os in LOOKS else "linux")
        rng = random.Random(int(self.np_random.integers(0, 2**63 - 1)))
        desk = Desktop(load_theme(look), (self.width, self.height))
        names = _app_names()
        for app_id, cls in SUPPORTED_APPS.items():
            desk.apps[app_id] = cls(desk, getattr(names[app_id].names, look))
        if self.distractors:
            for app in desk.apps.values():
                app.seed(rng)
        state = SimState(desk)
        state.apply_setup(task.setup or [])
        if self.distractors:
            others = [a for a in sorted(desk.apps) if a != task.app]
            for app_id in rng.sample(others, k=min(len(others), rng.randint(0, 2))):
                if not desk.apps[app_id].main_windows():
                    desk.apps[app_id].open_main(rng)
        target = desk.apps[task.app]
        if not target.main_windows() and (not self.distractors or rng.random() < 0.75):
            target.open_main(rng if self.distractors else None)
        if target.main_windows():
            desk.raise_window(target.main_windows()[-1])
        if self.distractors:
            for title, body in rng.sample(NOTIFICATIONS, k=rng.choice([0, 0, 1, 2])):
                desk.notify(title, body)
        for app in desk.apps.values():
            app.sync()
        self.desktop, self.task, self.steps = desk, task, 0
        self._image = None
        return self._observation(), self._info("reset")

    def step(self, action: Any) -> tuple[dict[str, Any], float, bool, bool, dict[str, Any]]:
        if self.desktop is None or self.task is None:
            raise CuaBenchError("call reset() before step()")
        act = coerce_action(action)
        event = self.desktop.dispatch(act)
        self.steps += 1
        self._image = None
        terminated = self.desktop.terminated is not None
        truncated = bool(
            self.max_steps is not None and self.steps >= self.max_steps and not terminated
        )
        return self._observation(), 0.0, terminated, truncated, self._info(event)

    def render(self) -> np.ndarray:
        return np.asarray(self.screenshot())

    def success_visible(self, task: Task) -> bool | None:
        """Whether ``task``'s success shows on the final frame in this environment's look
        and screen size (:func:`cua_bench.envs.sim.judgeability.judge_task` at
        :data:`JUDGEABILITY_SEED` on a scratch environment, so this one's episode is
        untouched); None when the oracle cannot solve it. Computed once per task and look
        in a process."""
        look = self.look or (task.os if task.os in LOOKS else "linux")
        # the whole task, not only its id: a test or a tool may vary a task under one id
        key = (task.model_dump_json(), look, self.width, self.height, self.distractors)
        if key not in _VISIBLE:
            scratch = SimDesktopEnv(
                look=look, width=self.width, height=self.height, distractors=self.distractors
            )
            try:
                _VISIBLE[key] = judge_task(task, JUDGEABILITY_SEED, env=scratch).success_visible
            except Exception:  # the oracle or the task's setup failed: it cannot tell
                _VISIBLE[key] = None
        return _VISIBLE[key]

    # ---------------------------------------------------------------- helpers

    def screenshot(self) -> Image.Image:
        """The current frame as a PIL image (cached until the next step)."""
        if self._image is None:
            assert self.desktop is not None
            self._image = render(self.desktop)
        return self._image

    def state(self) -> SimState:
        """The checker's view of the desktop (privileged: for checkers and oracles)."""
        assert self.desktop is not None
        return SimState(self.desktop)

    def check(self) -> tuple[bool | None, str | None]:
        """(success, detail) of the task's checker on the current state."""
        result = self.check_result()
        return (None, None) if result is None else (result.success, result.detail)

    def check_result(self) -> CheckResult | None:
        """The task's checker on the current state, with its check counts
        (``checks_passed`` / ``checks_total``); None when the task has no checker."""
        if self.task is None or self.task.checker is None:
            return None
        return evaluate(self.task.checker, self.state())

    def _observation(self) -> dict[str, Any]:
        return {
            "screenshot": np.asarray(self.screenshot()),
            "instruction": self.task.instruction if self.task else "",
        }

    def _info(self, event: str) -> dict[str, Any]:
        result = self.check_result()
        return {
            "task_id": self.task.task_id if self.task else None,
            "look": self.desktop.theme.name if self.desktop else None,
            "step": self.steps,
            "event": event,
            "success": None if result is None else result.success,
            "success_detail": None if result is None else result.detail,
            "checks_passed": None if result is None else result.checks_passed,
            "checks_total": None if result is None else result.checks_total,
            "agent_ended": self.desktop.terminated if self.desktop else None,
        }
