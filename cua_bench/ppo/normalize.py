"""Advantage and return normalization, global or per stratum (recorded options).

``global`` uses one mean and standard deviation over the whole batch. ``per-stratum``
uses each stratum's own (an OS, or an OS and app), so every stratum's steps are
scaled alike; that cancels the cross-stratum weighting the correction changes
(DESIGN section 3), so it is an explicit control, not the default. A stratum with
fewer than ``min_steps`` steps uses the global statistics. A (near-)constant group is
only centred, never divided by its near-zero spread (every reward of a batch equal, as
when no episode succeeded, must not blow up).
"""

from __future__ import annotations

from collections.abc import Sequence

import torch

from cua_bench.schema import NORM_MODES

NORMS = NORM_MODES
MIN_STEPS = 8
EPS = 1e-8
MIN_STD = 1e-6


def normalize(
    x: torch.Tensor,
    how: str,
    strata: Sequence[str] | None = None,
    *,
    center: bool = True,
    min_steps: int = MIN_STEPS,
) -> torch.Tensor:
    """``x`` normalized ``how`` (none, global, per-stratum: one stratum name per step).
    ``center=False`` only divides by the standard deviation (for returns, whose sign
    the critic must keep)."""
    if how not in NORMS:
        raise ValueError(f"normalization {how!r}: choose from {', '.join(NORMS)}")
    if how == "none" or x.numel() == 0:
        return x

    def scaled(v: torch.Tensor, mean: torch.Tensor, std: torch.Tensor) -> torch.Tensor:
        spread = std + EPS if std > MIN_STD else torch.ones_like(std)
        return ((v - mean) if center else v) / spread

    g_mean, g_std = x.mean(), x.std(unbiased=False)
    if how == "global":
        return scaled(x, g_mean, g_std)
    if strata is None or len(strata) != x.numel():
        raise ValueError("per-stratum normalization needs one stratum per step")
    out = torch.empty_like(x)
    groups: dict[str, list[int]] = {}
    for i, s in enumerate(strata):
        groups.setdefault(s, []).append(i)
    for idx in groups.values():
        index = torch.tensor(idx)
        part = x[index]
        if len(idx) < min_steps:
            out[index] = scaled(part, g_mean, g_std)
        else:
            out[index] = scaled(part, part.mean(), part.std(unbiased=False))
    return out
