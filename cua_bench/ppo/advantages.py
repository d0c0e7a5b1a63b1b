"""Returns and advantages over environment steps (one PPO step = one environment step).

A batch is a flat sequence of steps from many episodes, each episode's steps in order.
The task reward is terminal: it arrives on an episode's last transition. With
``gamma`` and ``lam`` (GAE's lambda), per step t of an episode of T steps:

    delta_t = r_t + gamma * V(s_{t+1}) * [t < T - 1] - V(s_t)
    A_t     = sum_k (gamma * lam)^k * delta_{t+k}        (within the episode)
    R_t     = A_t + V(s_t)                               (the critic's target)

so with V = 0 and lam = 1 the return from s_0 is gamma^(T-1) * r. Every episode ends
terminal: a truncated one is judged and treated as terminal too (its remaining step
budget is an input of the critic, so the value of a state near the budget can learn
that little time is left). Episodes that ended in an environment error never reach
this function: the trainer drops them from the batch.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch


def episode_bounds(lengths: Sequence[int]) -> list[tuple[int, int]]:
    """(start, end) of each episode in the flat batch, from the episode lengths."""
    bounds, start = [], 0
    for n in lengths:
        if n < 1:
            raise ValueError(f"an episode of {n} steps")
        bounds.append((start, start + n))
        start += n
    return bounds


def gae(
    rewards: torch.Tensor,
    values: torch.Tensor,
    lengths: Sequence[int],
    *,
    gamma: float,
    lam: float,
) -> tuple[torch.Tensor, torch.Tensor]:
    """(advantages, returns) of a flat batch of steps (see the module docstring).

    ``rewards[t]`` is the reward of transition t (zero but on each episode's last step),
    ``values[t]`` the critic's V(s_t); ``lengths`` the episodes' step counts in order.
    """
    if rewards.shape != values.shape or rewards.ndim != 1:
        raise ValueError(f"rewards {tuple(rewards.shape)} and values {tuple(values.shape)}")
    if sum(lengths) != rewards.shape[0]:
        raise ValueError(f"episode lengths sum to {sum(lengths)}, batch has {rewards.shape[0]}")
    rewards, values = rewards.double(), values.double()
    advantages = torch.zeros_like(rewards)
    for start, end in episode_bounds(lengths):
        running = 0.0
        for t in range(end - 1, start - 1, -1):
            next_value = values[t + 1] if t + 1 < end else 0.0  # terminal after the last
            delta = rewards[t] + gamma * next_value - values[t]
            running = delta + gamma * lam * running
            advantages[t] = running
    returns = advantages + values
    return advantages.float(), returns.float()


def terminal_rewards(rewards: Sequence[float], lengths: Sequence[int]) -> torch.Tensor:
    """The flat per-step reward vector: each episode's reward on its last step."""
    if len(rewards) != len(lengths):
        raise ValueError(f"{len(rewards)} rewards for {len(lengths)} episodes")
    out = torch.zeros(sum(lengths))
    for (_, end), r in zip(episode_bounds(lengths), rewards, strict=True):
        out[end - 1] = r
    return out
