"""The PPO loss of one minibatch: clipped surrogate, clipped value loss, entropy bonus
and, for policies with a frozen reference, a KL penalty in the loss (never in the
reward, so the task reward stays terminal and its scale does not change the KL's
strength). Also the diagnostics a run logs: approx-KL, clip fraction.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch


@dataclass(frozen=True)
class LossTerms:
    """The loss to minimise and its parts (detached floats for the metrics)."""

    loss: torch.Tensor
    policy_loss: float
    value_loss: float
    entropy: float
    kl_ref: float
    approx_kl: float
    clip_fraction: float


def ppo_loss(
    new_logp: torch.Tensor,
    old_logp: torch.Tensor,
    advantages: torch.Tensor,
    new_values: torch.Tensor,
    old_values: torch.Tensor,
    returns: torch.Tensor,
    entropy: torch.Tensor,
    *,
    clip: float = 0.2,
    value_clip: float | None = 0.2,
    value_coef: float = 0.5,
    entropy_coef: float = 0.01,
    ref_logp: torch.Tensor | None = None,
    kl_coef: float = 0.0,
) -> LossTerms:
    """PPO's loss (cleanrl's ppo.py): per step log-probs of the taken action now and at
    rollout, advantages, values now and at rollout, critic targets, entropies."""
    log_ratio = new_logp - old_logp
    ratio = log_ratio.exp()
    surrogate = torch.max(-advantages * ratio, -advantages * ratio.clamp(1 - clip, 1 + clip)).mean()
    unclipped = (new_values - returns) ** 2
    if value_clip is not None:
        clipped = old_values + (new_values - old_values).clamp(-value_clip, value_clip)
        value_loss = 0.5 * torch.max(unclipped, (clipped - returns) ** 2).mean()
    else:
        value_loss = 0.5 * unclipped.mean()
    ent = entropy.mean()
    loss = surrogate + value_coef * value_loss - entropy_coef * ent
    kl_ref = torch.zeros(())
    if ref_logp is not None and kl_coef:
        # k3 estimator of KL(policy || reference) on the taken actions (non-negative)
        d = ref_logp - new_logp
        kl_ref = (d.exp() - 1 - d).mean()
        loss = loss + kl_coef * kl_ref
    with torch.no_grad():
        approx_kl = ((ratio - 1) - log_ratio).mean().item()  # k3 of KL(old || new)
        clip_fraction = ((ratio - 1).abs() > clip).float().mean().item()
    return LossTerms(
        loss,
        surrogate.item(),
        value_loss.item(),
        ent.item(),
        float(kl_ref),
        approx_kl,
        clip_fraction,
    )


def explained_variance(predicted: torch.Tensor, target: torch.Tensor) -> float:
    """1 - Var(target - predicted) / Var(target) (nan when the target is constant)."""
    var = target.var(unbiased=False)
    if var == 0:
        return float("nan")
    return float(1 - (target - predicted).var(unbiased=False) / var)
