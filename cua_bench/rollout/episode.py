"""One episode: reset, let the policy act until it finishes or runs out of steps, log it.

Every step's screenshot is the observation the action was chosen from; the episode's
final screenshot is the observation after the last action (the frame judges see). An
exception from the environment ends the episode as ``error`` with its message, so a run
goes on and such episodes are never scored. ``checks_passed`` / ``checks_total`` come
from the environment's ``info`` (None when it gives none, and on error episodes).
``success_visible`` (does the task's success
show on the final frame at all) comes from a judgeability table or the environment's hook,
after the episode's clock has stopped (:mod:`cua_bench.rollout.judgeability`).
"""

from __future__ import annotations

import time
import traceback
from collections.abc import Callable
from typing import Any

from cua_bench.policies.base import Policy
from cua_bench.rollout.judgeability import JudgeabilityTable, success_visible_of
from cua_bench.schema import Episode, Step, Task, utc_now
from cua_bench.screenshots import DEFAULT_SCREENSHOT_FORMAT, encode_screenshot


class EpisodeInterrupted(Exception):
    """The run was asked to stop: the episode in progress is abandoned, never logged."""


def run_episode(
    env: Any,
    policy: Policy,
    task: Task,
    *,
    seed: int,
    max_steps: int,
    episode_id: str,
    env_id: str,
    run_id: str | None = None,
    should_stop: Callable[[], bool] | None = None,
    heartbeat: Callable[[], None] | None = None,
    judgeability: JudgeabilityTable | None = None,
    screenshot_format: str = DEFAULT_SCREENSHOT_FORMAT,
) -> tuple[Episode, list[Step]]:
    """Run one episode and return its records (nothing is written here).

    ``should_stop`` is asked before every step: when it says yes the episode raises
    :class:`EpisodeInterrupted`. ``heartbeat`` is called at every step, so a supervisor
    can tell a slow worker from a hung one. ``judgeability`` holds precomputed
    success_visible values by (task id, look); tasks it lacks ask the environment.
    ``screenshot_format`` encodes every frame (:mod:`cua_bench.screenshots`).
    """
    steps: list[Step] = []
    started = utc_now()
    outcome, error, success, detail = "truncated", None, None, None
    passed: int | None = None
    total: int | None = None
    final: bytes | None = None
    try:
        obs, info = env.reset(seed=seed, options={"task": task})
        policy.reset(task, env, seed)
        for index in range(max_steps):
            if should_stop is not None and should_stop():
                raise EpisodeInterrupted(episode_id)
            if heartbeat is not None:
                heartbeat()
            t0 = time.perf_counter()
            out = policy.act(obs)
            shot = encode_screenshot(obs["screenshot"], screenshot_format)
            obs, _reward, terminated, truncated, info = env.step(out.action)
            steps.append(
                Step(
                    episode_id=episode_id,
                    index=index,
                    screenshot=shot,
                    action=out.action,
                    raw_output=out.raw_output,
                    thought=out.thought,
                    parse_error=out.parse_error,
                    logprob=out.logprob,
                    token_logprobs=out.token_logprobs,
                    value=out.value,
                    elapsed_s=time.perf_counter() - t0,
                )
            )
            if terminated:
                outcome = "finished"
                break
            if truncated:
                break
        final = encode_screenshot(obs["screenshot"], screenshot_format)
        success, detail = info.get("success"), info.get("success_detail")
        passed, total = info.get("checks_passed"), info.get("checks_total")
    except EpisodeInterrupted:
        raise
    except Exception as err:  # the environment failed: record it, never score it
        outcome = "error"
        error = f"{type(err).__name__}: {err}\n{traceback.format_exc(limit=4)}"
        steps = [s for s in steps if s.screenshot is not None]
    ended = utc_now()
    config = dict(getattr(env, "config", {}))
    visible = (
        None
        if outcome == "error"  # the environment failed on the task: it cannot tell
        else success_visible_of(env, task, config.get("look"), judgeability)
    )
    episode = Episode(
        episode_id=episode_id,
        run_id=run_id,
        task=task,
        env_id=env_id,
        env_config=config,
        policy_id=policy.policy_id,
        policy_config=policy.config,
        seed=seed,
        max_steps=max_steps,
        num_steps=len(steps),
        final_screenshot=final,
        outcome=outcome,
        error=error,
        success=success if outcome != "error" else None,
        success_detail=detail,
        checks_passed=passed if outcome != "error" else None,
        checks_total=total if outcome != "error" else None,
        success_visible=visible,
        started_at=started,
        ended_at=ended,
    )
    return episode, steps
