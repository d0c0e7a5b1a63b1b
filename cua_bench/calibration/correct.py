"""Reward corrections (DESIGN.md section 3).

- corrected: r^ = (r~ - e-) / D, unbiased given the true rates: E[r^ | r*] = r*.
- raw-scaled: r~ / D, the control that has the correction's scale but not its shift.
- soft-corrected: r^ = (p - m0) / (m1 - m0) with m_k = E[p | r* = k], unbiased likewise.

Every function takes a float or a numpy array and returns the same kind. With rates
estimated from a finite calibration set the plug-in version is biased (E[1/D^] > 1/D);
these functions do not hide that, they take the rates they are given.
"""

from __future__ import annotations

import math

import numpy as np

from cua_bench.calibration.rates import CalibrationError, JudgeRates


def _check_d(d: float) -> None:
    if not (math.isfinite(d) and d > 0):
        raise CalibrationError(
            f"separability D = {d} is not > 0: the judge is no better than chance, "
            "so its verdicts cannot be corrected"
        )


def _out(x):
    return float(x) if np.ndim(x) == 0 else x


def corrected_reward(r_tilde, e_minus: float, d: float):
    """(r~ - e-) / D; refuses D <= 0."""
    _check_d(d)
    return _out((np.asarray(r_tilde, dtype=float) - e_minus) / d)


def raw_scaled_reward(r_tilde, d: float):
    """r~ / D; refuses D <= 0."""
    _check_d(d)
    return _out(np.asarray(r_tilde, dtype=float) / d)


def soft_corrected_reward(p, m0: float, m1: float):
    """(p - m0) / (m1 - m0); refuses m1 - m0 not > 0."""
    gap = m1 - m0
    if not (math.isfinite(gap) and gap > 0):
        raise CalibrationError(
            f"m1 - m0 = {gap} is not > 0: the judge's probability does not separate "
            "successes from failures, so it cannot be corrected"
        )
    return _out((np.asarray(p, dtype=float) - m0) / gap)


def correct_with(rates: JudgeRates, r_tilde):
    """Corrected reward at a stratum's point estimates."""
    return corrected_reward(r_tilde, rates.e_minus.estimate, rates.d)
