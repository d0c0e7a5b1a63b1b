"""PPO's arithmetic against worked examples: the gamma^(T-1) indexing of a terminal
reward, GAE across episode boundaries, the clipped surrogate, value clipping, the KL
term, and global / per-stratum normalization."""

from __future__ import annotations

import math

import pytest
import torch

from cua_bench.ppo import explained_variance, gae, normalize, ppo_loss, terminal_rewards


def test_a_terminal_reward_on_the_t_th_transition_returns_gamma_to_the_t_minus_1():
    gamma, r = 0.9, 1.0
    for T in (1, 2, 3, 7):
        rewards = terminal_rewards([r], [T])
        adv, ret = gae(rewards, torch.zeros(T), [T], gamma=gamma, lam=1.0)
        assert ret[0].item() == pytest.approx(gamma ** (T - 1) * r)
        assert ret.tolist() == pytest.approx([gamma ** (T - 1 - t) for t in range(T)])
        assert adv.tolist() == pytest.approx(ret.tolist())  # V = 0


def test_gae_matches_a_hand_computed_batch_and_stops_at_episode_ends():
    gamma, lam = 0.9, 0.8
    rewards = terminal_rewards([1.0, 0.5], [2, 1])
    assert rewards.tolist() == [0.0, 1.0, 0.5]
    values = torch.tensor([0.5, 0.2, 0.1])
    adv, ret = gae(rewards, values, [2, 1], gamma=gamma, lam=lam)
    # episode A: delta_1 = 1 - 0.2 = 0.8 (terminal: no bootstrap from episode B's 0.1)
    #            delta_0 = 0 + 0.9 * 0.2 - 0.5 = -0.32; A_0 = -0.32 + 0.72 * 0.8 = 0.256
    # episode B: delta = 0.5 - 0.1 = 0.4
    assert adv.tolist() == pytest.approx([0.256, 0.8, 0.4])
    assert ret.tolist() == pytest.approx([0.756, 1.0, 0.5])


def test_gae_refuses_inputs_that_do_not_fit():
    with pytest.raises(ValueError, match="sum to"):
        gae(torch.zeros(3), torch.zeros(3), [2, 2], gamma=0.9, lam=0.95)
    with pytest.raises(ValueError, match="0 steps"):
        gae(torch.zeros(2), torch.zeros(2), [2, 0], gamma=0.9, lam=0.95)


def _loss(new, old, adv, **kw):
    n = len(adv)
    zeros = torch.zeros(n)
    return ppo_loss(
        torch.tensor(new), torch.tensor(old), torch.tensor(adv), zeros, zeros, zeros, zeros, **kw
    )


def test_on_the_first_minibatch_the_ratio_is_one_nothing_clips_and_kl_is_zero():
    terms = _loss([-1.0, -2.0], [-1.0, -2.0], [1.0, -3.0], entropy_coef=0.0, value_coef=0.0)
    assert terms.clip_fraction == 0.0 and terms.approx_kl == pytest.approx(0.0)
    assert terms.policy_loss == pytest.approx(-(1.0 - 3.0) / 2)


def test_the_surrogate_clips_the_ratio_on_the_side_that_would_overshoot():
    up = math.log(1.5)
    # A > 0 and ratio 1.5: the gain is capped at 1.2 A; A < 0 and ratio 1.5: not capped
    assert _loss([up], [0.0], [1.0], clip=0.2).policy_loss == pytest.approx(-1.2)
    assert _loss([up], [0.0], [-1.0], clip=0.2).policy_loss == pytest.approx(1.5)
    assert _loss([up], [0.0], [1.0], clip=0.2).clip_fraction == 1.0


def test_value_clipping_keeps_the_larger_of_the_two_errors():
    def value_loss(new, old, ret, clip):
        z = torch.zeros(1)
        t = ppo_loss(
            z,
            z,
            z,
            torch.tensor([new]),
            torch.tensor([old]),
            torch.tensor([ret]),
            z,
            value_clip=clip,
        )
        return t.value_loss

    # old 0, new 1, target 1: unclipped error 0, clipped prediction 0.2 -> 0.5 * 0.8^2
    assert value_loss(1.0, 0.0, 1.0, 0.2) == pytest.approx(0.32)
    assert value_loss(1.0, 0.0, 1.0, None) == pytest.approx(0.0)
    assert value_loss(0.1, 0.0, 1.0, 0.2) == pytest.approx(0.5 * 0.81)


def test_the_kl_to_the_reference_is_in_the_loss_and_zero_when_equal():
    logp = torch.tensor([-1.0, -0.5])
    z = torch.zeros(2)
    same = ppo_loss(logp, logp, z, z, z, z, z, ref_logp=logp, kl_coef=1.0)
    apart = ppo_loss(logp, logp, z, z, z, z, z, ref_logp=logp - 1.0, kl_coef=1.0)
    assert same.kl_ref == pytest.approx(0.0)
    assert apart.kl_ref == pytest.approx(math.exp(-1) - 1 + 1)
    assert apart.loss.item() == pytest.approx(same.loss.item() + apart.kl_ref)


def test_normalization_global_and_per_stratum():
    x = torch.cat(
        [
            torch.full((10,), 4.0) + torch.arange(10.0),
            torch.arange(10.0),
            torch.tensor([100.0, 0.0]),
        ]
    )
    strata = ["macos"] * 10 + ["linux"] * 10 + ["windows"] * 2
    g = normalize(x, "global")
    assert g.mean().item() == pytest.approx(0.0, abs=1e-6) and g.std(
        unbiased=False
    ).item() == pytest.approx(1.0, abs=1e-5)
    s = normalize(x, "per-stratum", strata)
    for name in ("macos", "linux"):
        part = s[[i for i, k in enumerate(strata) if k == name]]
        assert part.mean().item() == pytest.approx(0.0, abs=1e-6)
    # windows has fewer than 8 steps: the global statistics
    assert s[20:].tolist() == pytest.approx(g[20:].tolist())
    assert torch.equal(normalize(x, "none"), x)
    scaled = normalize(x, "global", center=False)
    assert scaled.tolist() == pytest.approx((x / x.std(unbiased=False)).tolist(), rel=1e-5)
    with pytest.raises(ValueError, match="one stratum per step"):
        normalize(x, "per-stratum", strata[:3])
    # a constant batch (no episode succeeded: every corrected reward -e-/D) keeps its
    # scale instead of being divided by a zero spread
    flat = torch.full((12,), -0.25)
    assert normalize(flat, "global", center=False).tolist() == flat.tolist()
    assert normalize(flat, "global").tolist() == [0.0] * 12


def test_explained_variance():
    t = torch.tensor([1.0, 2.0, 3.0])
    assert explained_variance(t, t) == pytest.approx(1.0)
    assert explained_variance(torch.full((3,), 2.0), t) == pytest.approx(0.0)
    assert math.isnan(explained_variance(t, torch.ones(3)))
