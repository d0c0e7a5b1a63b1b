"""The epsilon-oracle never crashes: random actions come between the oracle's, the oracle
plans again from wherever they leave the screen (a window closed, a dialog dismissed, a
selection lost, the launcher shut), and neither the desktop nor the oracle raises.

One task per (app, template, OS) of every app the sim supports, several seeds and
epsilons, driven the way ``cua_bench/rollout/episode.py`` drives an episode (env.reset,
policy.reset, policy.act, env.step) but without encoding frames. Success is not required
here (random actions undo work); the plain oracle's success on every task is
tests/test_sim_oracle.py's. An episode of 40 steps starts with the 15 steps of the
rollout's default budget (same seeds, same actions), so 40 covers both.
"""

from __future__ import annotations

import traceback
from typing import Any

import numpy as np
import pytest

from cua_bench.envs.sim import SUPPORTED_APPS, SimDesktopEnv
from cua_bench.policies import OraclePolicy
from cua_bench.tasks import generate_tasks
from cua_bench.tasks.generate import stable_seed

ROLLOUT_STEPS = 15  # the rollout's default budget
LONG_STEPS = 40


class StateOnlyEnv(SimDesktopEnv):
    """The simulated desktop without drawing frames: scripted policies read its state,
    never the pixels (drawing after random actions is the slow test's part)."""

    _blank = np.zeros((1, 1, 3), np.uint8)

    def _observation(self) -> dict[str, Any]:
        return {"screenshot": self._blank, "instruction": self.task.instruction}


@pytest.fixture(scope="module")
def template_tasks(catalog):
    """{app: one task of each (template, OS)}."""
    out = {}
    for app in sorted(SUPPORTED_APPS):
        seen = {}
        for task in generate_tasks(catalog, apps=[app]):
            seen.setdefault((task.template_id, task.os), task)
        out[app] = list(seen.values())
    return out


def run_epsilon_episode(env, task, seed: int, epsilon: float, max_steps: int) -> dict[str, Any]:
    """One epsilon-oracle episode; returns its last info (raises what the env or policy
    raises)."""
    policy = OraclePolicy(epsilon=epsilon)
    obs, info = env.reset(seed=seed, options={"task": task})
    policy.reset(task, env, seed)
    for _ in range(max_steps):
        out = policy.act(obs)
        obs, _reward, terminated, truncated, info = env.step(out.action)
        if terminated or truncated:
            break
    return info


def episode_seed(run_seed: int, task) -> int:
    """The seed of a task's episode, derived the way the rollout plans them: every task
    sees its own random actions, so a few run seeds cover many different sequences."""
    return stable_seed(run_seed, task.task_id, 0) % 2**31


def crashes(env, tasks, run_seeds, epsilons, max_steps: int) -> list[str]:
    failures = []
    for task in tasks:
        for epsilon in epsilons:
            for seed in (episode_seed(s, task) for s in run_seeds):
                try:
                    run_epsilon_episode(env, task, seed, epsilon, max_steps)
                except Exception as err:  # every crash is reported, not only the first
                    where = "".join(traceback.format_tb(err.__traceback__)[-3:])
                    failures.append(
                        f"({task.task_id!r}, seed={seed}) epsilon={epsilon} at step "
                        f"{env.steps}: {type(err).__name__}: {err}\n{where}"
                    )
    return failures


def check(failures: list[str], episodes: int) -> None:
    assert not failures, (
        f"{len(failures)} of {episodes} epsilon-oracle episodes raised:\n" + "\n".join(failures)
    )


@pytest.mark.parametrize("app", sorted(SUPPORTED_APPS))
def test_epsilon_oracle_never_crashes(app, template_tasks):
    tasks, seeds, epsilons = template_tasks[app], (0, 1, 2), (0.3, 0.5)
    assert {t.os for t in tasks} == {"macos", "windows", "linux"}
    check(crashes(StateOnlyEnv(), tasks, seeds, epsilons, LONG_STEPS), len(tasks) * 6)


@pytest.mark.slow
@pytest.mark.parametrize("app", sorted(SUPPORTED_APPS))
def test_epsilon_oracle_never_crashes_heavy(app, template_tasks):
    """Other seeds with a low and a high epsilon; and the README's rollout (epsilon 0.3,
    15 steps) with every frame drawn, so drawing what random actions leave is covered."""
    tasks = template_tasks[app]
    failures = crashes(StateOnlyEnv(), tasks, (3, 4), (0.1, 0.8), LONG_STEPS)
    failures += crashes(SimDesktopEnv(), tasks, (7,), (0.3,), ROLLOUT_STEPS)
    check(failures, len(tasks) * 5)
