"""Scripted policies for data collection on the simulated desktop.

- ``oracle``: the app's oracle, solving the task through the GUI.
- ``oracle`` with ``epsilon``: each step, with probability epsilon, a random action
  instead; the oracle then carries on from wherever that left the screen, re-planning
  when its plan no longer fits, so episodes end solved, half done or failed.
- ``near-miss``: the oracle with one plausible mistake: a wrong value (another value
  of one of the task's slots that exists on the desktop), the final confirmation left
  out (not saved, not sent, OK not pressed), or the right value in the wrong place;
  only mistakes that fail without looking like the success or like the start screen
  (see ``cua_bench/envs/sim/near_miss.py``).
- ``random``: uniform random actions (a floor for success rates).
"""

from __future__ import annotations

import random
from collections.abc import Iterator
from typing import Any

from cua_bench.envs.sim.oracle import Driver, OracleError
from cua_bench.policies.base import PolicyOutput
from cua_bench.schema import Action, Task
from cua_bench.tasks.generate import stable_seed


class RandomPolicy:
    """Random actions from the environment's action space; finishes with prob. 1/30."""

    def __init__(self, finish_probability: float = 1 / 30) -> None:
        self.finish_probability = finish_probability
        self.policy_id = "random"
        self.config = {"finish_probability": finish_probability}
        self._rng = random.Random(0)
        self._space: Any = None

    def reset(self, task: Task, env: Any, seed: int) -> None:
        self._rng = random.Random(stable_seed(seed, "random-policy"))
        self._space = env.action_space
        self._space.seed(self._rng.randrange(2**31))

    def act(self, observation: dict[str, Any]) -> PolicyOutput:
        if self._rng.random() < self.finish_probability:
            return PolicyOutput(Action(kind="finished"))
        return PolicyOutput(self._space.sample())


class OraclePolicy:
    """The app's oracle, optionally with epsilon-random deviations or one mistake."""

    def __init__(
        self, epsilon: float = 0.0, mistake: str | None = None, max_replans: int = 5
    ) -> None:
        if not 0.0 <= epsilon <= 1.0:
            raise ValueError(f"epsilon must be in [0, 1], got {epsilon}")
        self.epsilon = epsilon
        self.mistake = mistake
        self.max_replans = max_replans
        self.policy_id = "oracle" if not epsilon else f"oracle-eps{epsilon:g}"
        self.config: dict[str, Any] = {"epsilon": epsilon}
        self._env: Any = None
        self._task: Task | None = None
        self._plan: Iterator[Action] | None = None
        self._rng = random.Random(0)
        self._replans = 0

    def reset(self, task: Task, env: Any, seed: int) -> None:
        self._env, self._task = env, task
        self._rng = random.Random(stable_seed(seed, "oracle-policy", self.epsilon))
        env.action_space.seed(self._rng.randrange(2**31))
        self._replans = 0
        self._plan = self._new_plan(task)

    def _new_plan(self, task: Task) -> Iterator[Action]:
        desk = self._env.desktop
        driver = Driver(desk, mistake=self.mistake, rng=self._rng)
        return desk.apps[task.app].oracle(task, driver)

    def act(self, observation: dict[str, Any]) -> PolicyOutput:
        assert self._task is not None and self._plan is not None
        if self.epsilon and self._rng.random() < self.epsilon:
            action = self._env.action_space.sample()
            if action.kind in ("finished", "fail"):
                action = Action(kind="wait", duration_s=1.0)
            return PolicyOutput(action, raw_output="random deviation")
        while True:
            try:
                return PolicyOutput(next(self._plan))
            except StopIteration:
                return PolicyOutput(Action(kind="finished"))
            except (OracleError, ValueError, KeyError, IndexError) as err:
                # The screen no longer fits the plan (a random action moved things):
                # plan again from here, a bounded number of times.
                self._replans += 1
                if self._replans > self.max_replans:
                    return PolicyOutput(Action(kind="fail", text=f"oracle gave up: {err}"))
                self._plan = self._new_plan(self._task)


class NearMissPolicy:
    """The oracle with one plausible, honest mistake, chosen per episode from the seed.

    Before the episode, every mode is tried on a scratch desktop set up like the
    episode's (:mod:`cua_bench.envs.sim.near_miss`); the first honest one (fails, and
    ends neither on the success frame nor on the start frame) is replayed action for
    action. When no mode is honest for this task and seed, the policy gives up at once
    (``fail``) and records ``mistake: null``: such an episode is not a near miss.
    """

    def __init__(self, catalog: Any = None, max_steps: int | None = None) -> None:
        self.policy_id = "near-miss"
        self.config: dict[str, Any] = {}
        self._catalog = catalog
        self.max_steps = max_steps
        self.chosen: str | None = None
        self.screening: Any = None
        self._plan: Iterator[Action] = iter(())
        self._screens: dict[tuple[Any, ...], Any] = {}

    def reset(self, task: Task, env: Any, seed: int) -> None:
        from cua_bench.envs.sim.near_miss import NearMissScreen

        key = (env.look, env.width, env.height, env.distractors, env.max_steps)
        if key not in self._screens:
            self._screens[key] = NearMissScreen(
                env, max_steps=self.max_steps, catalog=self._catalog
            )
        self.screening = self._screens[key].screen(task, seed)
        trial = self.screening.chosen
        self.chosen = trial.mode if trial is not None else None
        self.config = {"mistake": self.chosen}
        if trial is not None and trial.detail:
            self.config["detail"] = trial.detail
        if trial is None:
            self.config["detail"] = self.screening.detail
        self._plan = iter(trial.actions if trial is not None else ())

    def act(self, observation: dict[str, Any]) -> PolicyOutput:
        try:
            return PolicyOutput(next(self._plan))
        except StopIteration:
            if self.chosen is None:
                why = self.screening.detail if self.screening else "not reset"
                return PolicyOutput(Action(kind="fail", text=f"no near miss: {why}"))
            return PolicyOutput(Action(kind="finished"))
