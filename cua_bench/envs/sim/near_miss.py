"""Honest near misses: each mistake is tried before it is made, and kept only if honest.

A near miss is for calibration: a failure a judge has to look at to catch. So for a
task and seed every mode is tried on a scratch desktop exactly as the episode will run
it, and its ending is classified by the checker and the final frame:

- ``near_miss``: the checker fails and the frame differs from both the oracle's
  success frame and the episode's own start frame (clock and notifications masked).
  Only these are kept.
- ``succeeds``: the checker passes; it is a success, not a near miss.
- ``identical_to_success``: fails, but looks exactly like the success: no judge can
  tell, so it measures nothing but the checker.
- ``start_frame``: fails on the untouched start screen: a trivially easy negative.
- ``gave_up``: the oracle could not carry the mistake out (a wrong value that does not
  exist in the seeded state, a wrong place the task does not have).

Modes are the app's own (``skip_commit``, ``wrong_place``), ``wrong_value`` (another
value of one slot, tried until one exists in the seeded state) and, only when none of
those is honest, ``omit_commit``: the oracle's own actions with the committing one (the
last after which the checker turned true) left out. A task with no honest mode has no
near miss for that seed; :func:`screen` lists why each mode was dropped.
"""

from __future__ import annotations

import itertools
import json
import random
from collections.abc import Iterable
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from cua_bench.envs.sim.env import SimDesktopEnv
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.judgeability import committing_step, frame_and_masks, frames_match
from cua_bench.envs.sim.oracle import Driver, OracleError
from cua_bench.schema import Action, Task
from cua_bench.tasks.generate import stable_seed
from cua_bench.tasks.perturb import wrong_values

OUTCOMES = ("near_miss", "succeeds", "identical_to_success", "start_frame", "gave_up")
FALLBACK_MODE = "omit_commit"
MAX_WRONG_VALUES = 6
"""Wrong values tried per task before the mode is dropped (each try is one episode)."""
MAX_CANDIDATES = 400
"""Wrong values looked at (not run) to find those the seeded desktop holds."""

_PLAN_ERRORS = (OracleError, ValueError, KeyError, IndexError)

Frame = tuple[np.ndarray, list[Rect]]


@dataclass(frozen=True)
class Trial:
    """One mode tried on one task and seed: what it did and how it ended."""

    mode: str
    outcome: str
    actions: tuple[Action, ...]
    detail: str | None = None
    frame: Frame | None = field(default=None, compare=False, repr=False)
    """The final frame and its masks, kept only until the trial is classified."""

    @property
    def honest(self) -> bool:
        return self.outcome == "near_miss"


@dataclass
class Screening:
    """The modes tried for one task and seed, in the order tried, and the one chosen."""

    task_id: str
    seed: int
    trials: list[Trial] = field(default_factory=list)
    chosen: Trial | None = None
    detail: str | None = None

    def dropped(self) -> dict[str, str]:
        """Mode -> why it was dropped (its first failed try), for every mode tried that
        was never honest (a wrong value that missed before one that hit is kept)."""
        out: dict[str, str] = {}
        kept = set(self.kept())
        for t in self.trials:
            if not t.honest and t.mode not in out and t.mode not in kept:
                out[t.mode] = t.outcome + (f" ({t.detail})" if t.detail else "")
        return out

    def kept(self) -> list[str]:
        return sorted({t.mode for t in self.trials if t.honest})


class NearMissScreen:
    """Tries near-miss modes on a scratch desktop configured like the episode's."""

    def __init__(
        self,
        env: SimDesktopEnv,
        *,
        max_steps: int | None = None,
        catalog: Any = None,
        max_wrong_values: int = MAX_WRONG_VALUES,
    ) -> None:
        self.scratch = SimDesktopEnv(
            look=env.look, width=env.width, height=env.height, distractors=env.distractors
        )
        self.max_steps = max_steps if max_steps is not None else env.max_steps
        self.catalog = catalog
        self.max_wrong_values = max_wrong_values

    def screen(self, task: Task, seed: int, *, exhaustive: bool = False) -> Screening:
        """Try the modes in a seeded order; stop at the first honest one unless
        ``exhaustive`` (then every mode is tried, to list what is dropped)."""
        out = Screening(task.task_id, seed)
        start = self._reset(task, seed)
        desk = self.scratch.desktop
        assert desk is not None
        solved = self._run(task, seed, task, None)
        if solved.outcome != "succeeds":
            out.detail = "the oracle does not solve the task: nothing to miss"
            return out
        success = solved.frame
        assert success is not None
        app = desk.apps[task.app]
        rng = random.Random(stable_seed(seed, "near-miss", task.task_id))
        modes = [*app.near_misses, "wrong_value"]
        rng.shuffle(modes)
        for mode in modes:
            if mode == "wrong_value":
                trials = self._wrong_values(task, seed, rng, start, success)
            else:
                trials = [self._classify(self._run(task, seed, task, mode), start, success)]
            out.trials.extend(trials)
            if out.chosen is None and trials and trials[-1].honest:
                out.chosen = trials[-1]
                if not exhaustive:
                    return out
        if out.chosen is None:
            fallback = self._classify(self._omit_commit(task, seed, solved), start, success)
            out.trials.append(fallback)
            if fallback.honest:
                out.chosen = fallback
            else:
                out.detail = "no honest near miss for this task and seed"
        return out

    # ---------------------------------------------------------------- trials

    def _reset(self, task: Task, seed: int) -> Frame:
        self.scratch.reset(seed=seed, options={"task": task})
        return frame_and_masks(self.scratch)

    def _run(self, task: Task, seed: int, plan_task: Task, mode: str | None) -> Trial:
        """Reset to ``task`` at ``seed`` and let the oracle solve ``plan_task`` with
        ``mode``'s mistake, as the near-miss policy will in the episode."""
        self._reset(task, seed)
        desk = self.scratch.desktop
        assert desk is not None
        driver = Driver(
            desk, mistake=mode, rng=random.Random(stable_seed(seed, "near-miss-oracle"))
        )
        actions: list[Action] = []
        try:
            for action in desk.apps[task.app].oracle(plan_task, driver):
                actions.append(action)
                if self._step(action):
                    break
        except _PLAN_ERRORS as err:
            return Trial(
                mode or "oracle", "gave_up", tuple(actions), f"{type(err).__name__}: {err}"
            )
        return self._ending(mode or "oracle", actions)

    def _replay(self, task: Task, seed: int, mode: str, actions: Iterable[Action]) -> Trial:
        self._reset(task, seed)
        done: list[Action] = []
        for action in actions:
            done.append(action)
            if self._step(action):
                break
        return self._ending(mode, done)

    def _step(self, action: Action) -> bool:
        """One action; whether the episode is over (terminated or out of steps)."""
        _obs, _r, terminated, _truncated, _info = self.scratch.step(action)
        return terminated or (self.max_steps is not None and self.scratch.steps >= self.max_steps)

    def _ending(self, mode: str, actions: list[Action]) -> Trial:
        ok = self.scratch.check()[0] is True
        outcome = "succeeds" if ok else "pending"
        return Trial(mode, outcome, tuple(actions), frame=frame_and_masks(self.scratch))

    def _classify(self, trial: Trial, start: Frame, success: Frame) -> Trial:
        if trial.outcome != "pending" or trial.frame is None:
            return replace(trial, frame=None)
        frame, masks = trial.frame
        if frames_match(frame, success[0], masks + success[1]):
            outcome = "identical_to_success"
        elif frames_match(frame, start[0], masks + start[1]):
            outcome = "start_frame"
        else:
            outcome = "near_miss"
        return replace(trial, outcome=outcome, frame=None)

    def _wrong_values(
        self, task: Task, seed: int, rng: random.Random, start: Frame, success: Frame
    ) -> list[Trial]:
        """Wrong values until one is honest (at most a few tries): first those the seeded
        desktop holds (a subject in the inbox, a file on disk), in seeded order, then
        the rest (a sentence to type, a number to set need not be anywhere)."""
        trials: list[Trial] = []
        seen = desktop_text(self.scratch)
        pool = list(itertools.islice(wrong_values(task, rng, self.catalog), MAX_CANDIDATES))
        ranked = [c for c in pool if mentioned(c.value, seen)]
        ranked += [c for c in pool if not mentioned(c.value, seen)]
        for candidate in ranked[: self.max_wrong_values]:
            trial = self._run(task, seed, candidate.task, None)
            detail = f"{candidate.slot}={candidate.value!r}"
            trial = self._classify(
                replace(trial, mode="wrong_value", detail=detail), start, success
            )
            trials.append(trial)
            if trial.honest:
                break
        if not trials:
            trials.append(Trial("wrong_value", "gave_up", (), "the task has no other value"))
        return trials

    def _omit_commit(self, task: Task, seed: int, solved: Trial) -> Trial:
        """The oracle's actions without the committing one."""
        self._reset(task, seed)
        passed: list[bool] = []
        for action in solved.actions:
            self._step(action)
            passed.append(self.scratch.check()[0] is True)
        commit = committing_step(passed)
        if commit is None:
            return Trial(FALLBACK_MODE, "gave_up", (), "no action turned the checker true")
        kept = [a for i, a in enumerate(solved.actions) if i != commit]
        trial = self._replay(task, seed, FALLBACK_MODE, kept)
        return replace(trial, detail=f"left out step {commit}")


def desktop_text(env: SimDesktopEnv) -> str:
    """Everything the seeded desktop holds, as one searchable text (apps' state and
    the file system's paths and contents)."""
    desk = env.desktop
    assert desk is not None
    parts = [json.dumps(app.state, default=str, ensure_ascii=False) for app in desk.apps.values()]
    parts += list(desk.fs.files) + list(desk.fs.files.values()) + sorted(desk.fs.folders)
    return "\n".join(parts)


def mentioned(value: Any, text: str) -> bool:
    """Whether a slot value (or, for a record, one of its words) occurs in ``text``."""
    if isinstance(value, str):
        return len(value) >= 3 and value in text
    if isinstance(value, dict):
        return any(mentioned(v, text) for v in value.values())
    if isinstance(value, list):
        return any(mentioned(v, text) for v in value)
    return False
