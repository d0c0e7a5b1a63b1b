"""The statistics core of judge calibration (cua_bench.calibration).

Coverage of the rate intervals is exact (binomial sums); unbiasedness and the bootstrap
use seeded draws with tolerances derived from their standard errors. Run with ``-s``
to see the measured figures.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st
from scipy import stats

from cua_bench.calibration import (
    PER_CLASS_ROWS_ASSUMPTION,
    CalibrationError,
    beta_interval,
    bootstrap_episodes,
    bootstrap_tasks,
    correct_with,
    corrected_reward,
    judge_rates,
    parse_confusion,
    rates_from_confusion,
    raw_scaled_reward,
    shrink_judge_rates,
    shrink_rates,
    soft_corrected_reward,
    task_counts,
    wilson_interval,
)
from cua_bench.errors import CuaBenchError

MACOS = "macos=0.5024,0.1060,0.0488,0.3429"
WINDOWS = "windows=0.6929,0.1226,0.0583,0.2488"
LINUX = "linux=0.2488,0.2690,0.1226,0.3595"
PAPER_RATES = (0.174, 0.125, 0.150, 0.190, 0.520, 0.254)


# --- rates ---------------------------------------------------------------------------


def test_rates_and_metrics_from_counts():
    r = judge_rates(50, 10, 5, 35, stratum="macos")
    assert r.e_plus.estimate == pytest.approx(10 / 60)
    assert r.e_minus.estimate == pytest.approx(5 / 40)
    assert r.d == pytest.approx(1 - 10 / 60 - 5 / 40)
    assert r.inv_d2 == pytest.approx(1 / r.d**2)
    assert r.accuracy == pytest.approx(0.85)
    assert r.precision == pytest.approx(50 / 55)
    assert r.recall == pytest.approx(50 / 60)
    assert r.npv == pytest.approx(35 / 45)
    assert r.tnr == pytest.approx(35 / 40)
    assert r.f1 == pytest.approx(100 / 115)
    assert r.kappa == pytest.approx((0.85 - 0.51) / (1 - 0.51))
    assert r.normalized_confusion == pytest.approx((0.5, 0.1, 0.05, 0.35))
    for rate in (r.e_plus, r.e_minus):
        assert rate.wilson.contains(rate.estimate)
        assert rate.posterior.contains(rate.estimate)
    # e+ ~ Beta(1 + n10, 1 + n11)
    lo, hi = stats.beta.ppf([0.025, 0.975], 11, 51)
    assert (r.e_plus.posterior.lower, r.e_plus.posterior.upper) == pytest.approx((lo, hi))


def test_d_interval_from_draws_not_from_adding_ends():
    r = judge_rates(50, 10, 5, 35)
    added_lo = 1 - r.e_plus.posterior.upper - r.e_minus.posterior.upper
    added_hi = 1 - r.e_plus.posterior.lower - r.e_minus.posterior.lower
    assert added_lo < r.d_interval.lower < r.d < r.d_interval.upper < added_hi
    assert judge_rates(50, 10, 5, 35).d_interval == r.d_interval  # seeded
    assert judge_rates(50, 10, 5, 35, seed=1).d_interval != r.d_interval
    lo, hi = r.d_interval.lower, r.d_interval.upper
    assert (r.inv_d2_interval.lower, r.inv_d2_interval.upper) == pytest.approx(
        (1 / hi**2, 1 / lo**2)
    )


def test_rates_refuse_bad_counts():
    with pytest.raises(CalibrationError, match="'linux'.*n10 must be >= 0"):
        judge_rates(5, -1, 3, 4, stratum="linux")
    with pytest.raises(CalibrationError, match="no true-positive"):
        judge_rates(0, 0, 3, 4)
    with pytest.raises(CalibrationError, match="no true-negative"):
        judge_rates(3, 4, 0, 0)
    assert issubclass(CalibrationError, CuaBenchError)


def test_usable_uses_d_lower_bound():
    assert rates_from_confusion(MACOS, n=200).usable() is None
    reason = rates_from_confusion(LINUX, n=200).usable()
    assert reason and "'linux'" in reason and "lower bound" in reason and "0.15" in reason
    assert rates_from_confusion(LINUX, n=200).usable(min_separability=0.05) is None
    # no interval: the point estimate, said so
    assert "point estimate" in rates_from_confusion(LINUX).usable(min_separability=0.3)


def test_exact_coverage_of_rate_intervals():
    cov = {"wilson": [], "beta": []}
    for p in PAPER_RATES:
        for n in (30, 50, 100):
            k = np.arange(n + 1)
            pmf = stats.binom.pmf(k, n, p)
            for name, (lo, hi) in (
                ("wilson", wilson_interval(k, n)),
                ("beta", beta_interval(k, n, (1, 1))),
            ):
                cov[name].append(pmf[(lo <= p) & (p <= hi)].sum())
    for name, c in cov.items():
        print(f"\nexact coverage {name}: min {min(c):.4f} mean {np.mean(c):.4f}")
        assert min(c) >= 0.92, name
        assert np.mean(c) >= 0.94, name


# --- confusion -----------------------------------------------------------------------


@pytest.mark.parametrize(
    ("value", "e_plus", "e_minus", "d"),
    [(MACOS, 0.174, 0.125, 0.701), (LINUX, 0.520, 0.254, 0.226)],
)
def test_paper_rows(value, e_plus, e_minus, d):
    r = rates_from_confusion(value)
    assert round(r.e_plus.estimate, 3) == e_plus
    assert round(r.e_minus.estimate, 3) == e_minus
    assert round(r.d, 3) == d
    assert not r.has_intervals and r.e_plus.wilson is None and r.assumption is None
    with_n = rates_from_confusion(value, n=500)
    assert with_n.d == pytest.approx(r.d) and with_n.d_interval.contains(r.d)


def test_windows_matrix_is_refused_not_renormalized():
    with pytest.raises(CalibrationError) as err:
        parse_confusion(WINDOWS)
    msg = str(err.value)
    assert "'windows'" in msg and "1.1226" in msg and "renormalize" in msg
    r = rates_from_confusion(WINDOWS, per_class_rows=True)
    assert round(r.e_plus.estimate, 3) == 0.150
    assert round(r.e_minus.estimate, 3) == 0.190
    assert round(r.d, 3) == 0.660
    assert r.assumption.startswith(PER_CLASS_ROWS_ASSUMPTION)
    assert rates_from_confusion(WINDOWS, per_class_rows=True, n=300).has_intervals
    # on a consistent matrix the per-class reading agrees with the plain one
    m = rates_from_confusion(MACOS, per_class_rows=True)
    assert m.d == pytest.approx(rates_from_confusion(MACOS).d, abs=1e-3)


def test_counts_and_fractions():
    c = parse_confusion("macos=50,10,5,35")
    assert c.kind == "counts" and c.cells == (50, 10, 5, 35)
    assert rates_from_confusion(c).has_intervals
    f = parse_confusion(MACOS)
    assert f.kind == "fractions" and not rates_from_confusion(f).has_intervals
    r = rates_from_confusion(MACOS, n=1000)
    assert r.n11 == pytest.approx(502.4) and r.has_intervals
    assert parse_confusion("macos=50,10,5,35", n=100).n == 100


@pytest.mark.parametrize(
    ("value", "n", "match"),
    [
        ("linux=1,2,3", None, "'linux'.*4 values"),
        ("linux=1,2,3,4,5", None, "'linux'.*4 values"),
        ("linux=1,-2,3,4", None, "'linux'.*FN must be >= 0"),
        ("linux=0.5,-0.1,0.3,0.3", None, "'linux'.*FN must be >= 0"),
        ("linux=1,x,3,4", None, "'linux'.*'x' is not a number"),
        ("linux=0.5,nan,0.2,0.3", None, "'linux'.*FN must be >= 0"),
        ("linux=1,2,3,4", 11, "'linux'.*sum to 10"),
        ("linux=0,0,3,4", None, "'linux'.*true-1"),
        ("linux=0.2,0.2,0.3,0.3", 0, "'linux'.*positive integer"),
        ("1,2,3,4", None, "STRATUM=TP,FN,FP,TN"),
        ("=1,2,3,4", None, "STRATUM=TP,FN,FP,TN"),
    ],
)
def test_bad_confusion_refused(value, n, match):
    with pytest.raises(CalibrationError, match=match):
        parse_confusion(value, n=n)


# --- correction ----------------------------------------------------------------------


def test_corrections_and_refusals():
    assert corrected_reward(1, 0.125, 0.7) == pytest.approx(0.875 / 0.7)
    out = corrected_reward(np.array([0, 1]), 0.1, 0.5)
    assert isinstance(out, np.ndarray) and out == pytest.approx([-0.2, 1.8])
    assert raw_scaled_reward(1, 0.5) == pytest.approx(2.0)
    assert soft_corrected_reward(0.6, 0.2, 0.8) == pytest.approx(2 / 3)
    r = judge_rates(50, 10, 5, 35)
    assert correct_with(r, 0) == pytest.approx(-r.e_minus.estimate / r.d)
    for bad in (0.0, -0.1, math.nan):
        with pytest.raises(CalibrationError, match="D = .* not > 0"):
            corrected_reward(1, 0.1, bad)
        with pytest.raises(CalibrationError, match="not > 0"):
            raw_scaled_reward(1, bad)
    with pytest.raises(CalibrationError, match="m1 - m0"):
        soft_corrected_reward(0.5, 0.6, 0.6)


@settings(max_examples=40, deadline=None, derandomize=True)
@given(
    e_plus=st.floats(0.0, 0.6),
    e_minus=st.floats(0.0, 0.6),
    p_success=st.floats(0.0, 1.0),
)
def test_corrected_reward_unbiased_at_true_rates(e_plus, e_minus, p_success):
    d = 1 - e_plus - e_minus
    assume(d > 0.2)
    rng = np.random.default_rng(7)
    n = 20_000
    truth = rng.random(n) < p_success
    verdict = np.where(truth, rng.random(n) >= e_plus, rng.random(n) < e_minus)
    err = corrected_reward(verdict.astype(float), e_minus, d) - truth
    # Var(r^ - r* | r*) = e(1 - e) / D^2 per class
    var = np.where(truth, e_plus * (1 - e_plus), e_minus * (1 - e_minus)).mean() / d**2
    assert abs(err.mean()) <= 4.5 * math.sqrt(var / n) + 1e-12


@pytest.mark.parametrize(("e_plus", "e_minus"), [(0.174, 0.125), (0.520, 0.254)])
@pytest.mark.parametrize("n", [30, 100])
def test_reestimated_rates_bias_inverse_d_upward(e_plus, e_minus, n):
    """E[1/D^] > 1/D (exact sum over calibration sets of n per class, D^ > 0)."""
    k = np.arange(n + 1)
    joint = np.outer(stats.binom.pmf(k, n, e_plus), stats.binom.pmf(k, n, e_minus))
    surplus = n - k[:, None] - k[None, :]  # n D^, exact in integers
    ok = surplus > 0
    d_hat = surplus / n
    mean_inv = (joint[ok] / d_hat[ok]).sum() / joint[ok].sum()
    d = 1 - e_plus - e_minus
    print(
        f"\nE[1/D^ | D^>0] e+={e_plus} e-={e_minus} n={n}/class: {mean_inv:.4f} vs "
        f"1/D = {1 / d:.4f} (x{mean_inv * d:.3f}; P(D^<=0) = {joint[~ok].sum():.2e})"
    )
    assert mean_inv > 1 / d


@pytest.mark.parametrize("truth", [0, 1])
def test_soft_correction_unbiased(truth):
    rng = np.random.default_rng(11)
    a1, b1, a0, b0 = 4.0, 2.0, 2.0, 5.0
    m1, m0 = a1 / (a1 + b1), a0 / (a0 + b0)
    n = 50_000
    p = rng.beta(a1, b1, n) if truth else rng.beta(a0, b0, n)
    r = soft_corrected_reward(p, m0, m1)
    assert abs(r.mean() - truth) <= 4.5 * r.std() / math.sqrt(n)


# --- shrinkage -----------------------------------------------------------------------


def test_shrinkage_moves_small_children_more():
    s = shrink_rates({"few": (3, 6), "many": (60, 120), "a": (10, 100), "b": (15, 100)})
    assert 0 < s.prior_strength < math.inf
    few, many = s.children["few"], s.children["many"]
    assert few.raw == many.raw == 0.5
    assert few.shrunk < many.shrunk < 0.5  # both toward the parent's lower rate
    assert abs(few.shrunk - few.raw) > abs(many.shrunk - many.raw)
    for c in s.children.values():  # every child toward the parent, none past it
        assert min(c.raw, s.prior_mean) <= c.shrunk <= max(c.raw, s.prior_mean)


def test_identical_children_do_not_move():
    s = shrink_rates({"a": (10, 50), "b": (20, 100), "c": (4, 20)})
    assert math.isinf(s.prior_strength)
    for c in s.children.values():
        assert c.shrunk == pytest.approx(c.raw)
    empty = shrink_rates({"a": (10, 50), "none": (0, 0)}).children["none"]
    assert empty.raw is None and empty.shrunk == pytest.approx(0.2)
    with pytest.raises(CalibrationError, match="'bad'"):
        shrink_rates({"bad": (5, 3)})


def test_shrink_judge_rates():
    kids = {"macos/notes": judge_rates(5, 3, 1, 4), "macos/mail": judge_rates(80, 10, 5, 90)}
    out = shrink_judge_rates(kids)
    assert out["macos/notes"].d_raw == pytest.approx(kids["macos/notes"].d)
    assert set(out) == set(kids)


# --- bootstrap -----------------------------------------------------------------------


def test_task_counts():
    c = task_counts(["a", "a", "b", "b", "b"], [1, 1, 0, 0, 1], [1, 0, 1, 0, 0])
    assert c.tolist() == [[1, 1, 0, 0], [0, 1, 1, 1]]
    with pytest.raises(CalibrationError, match="0 or 1"):
        task_counts(["a"], [2], [1])


def test_task_bootstrap_covers_and_episode_bootstrap_does_not():
    """2,000 seeded synthetic calibrations at macOS's rates: 35 tasks per class, 3
    episodes per task, each task's own rate from a Beta with intra-task correlation
    0.3 around the stratum's. 1,000 bootstrap replicates each."""
    e_plus, e_minus, rho = 0.174, 0.125, 0.3
    d_true = 1 - e_plus - e_minus
    strength = 1 / rho - 1  # Beta(mu k, (1-mu) k) has intra-class correlation 1/(k+1)
    n_tasks, per_task, n_cal, n_boot = 35, 3, 2000, 1000
    rng = np.random.default_rng(2024)
    hits_task = hits_episode = 0
    for i in range(n_cal):
        rate_plus = rng.beta(e_plus * strength, (1 - e_plus) * strength, n_tasks)
        rate_minus = rng.beta(e_minus * strength, (1 - e_minus) * strength, n_tasks)
        fn = rng.binomial(per_task, rate_plus)
        fp = rng.binomial(per_task, rate_minus)
        counts = np.zeros((2 * n_tasks, 4))
        counts[:n_tasks, 0], counts[:n_tasks, 1] = per_task - fn, fn
        counts[n_tasks:, 2], counts[n_tasks:, 3] = fp, per_task - fp
        task = bootstrap_tasks(counts, n_boot=n_boot, seed=i)
        episode = bootstrap_episodes(*counts.sum(axis=0), n_boot=n_boot, seed=i)
        hits_task += task.d_interval.contains(d_true)
        hits_episode += episode.d_interval.contains(d_true)
    cov_task, cov_episode = hits_task / n_cal, hits_episode / n_cal
    print(f"\nD coverage: task bootstrap {cov_task:.4f}, episode bootstrap {cov_episode:.4f}")
    assert 0.93 <= cov_task <= 0.975
    assert cov_episode < 0.93
