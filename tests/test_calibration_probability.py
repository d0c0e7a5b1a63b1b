"""Soft verdicts (cua_bench.calibration.probability) and the calibration figures
(cua_bench.calibration.plots).

Hand-computed Brier/ECE on a small example; seeded synthetic judges for ECE, the soft
means and the coverage of the gap interval (normal and task bootstrap); byte-identical,
atomically written PNGs. Run with ``-s`` to see the measured figures.
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import matplotlib
import matplotlib.figure
import numpy as np
import pytest

from cua_bench.calibration import (
    CalibrationError,
    ReliabilityBins,
    brier_score,
    ece,
    plot_confusion_heatmaps,
    plot_reliability,
    probability_metrics,
    reliability_bins,
    soft_means,
)
from cua_bench.calibration.probability import NORMAL, TASK_BOOTSTRAP

PNG = b"\x89PNG\r\n\x1a\n"
M0, M1 = 2 / 7, 5 / 7  # means of Beta(2, 5) and Beta(5, 2)


def beta_judge(n: int, seed: int, base_rate: float = 0.4):
    """y ~ Bernoulli(base_rate); p | y=0 ~ Beta(2, 5), p | y=1 ~ Beta(5, 2)."""
    rng = np.random.default_rng(seed)
    y = (rng.random(n) < base_rate).astype(int)
    p = np.where(y == 1, rng.beta(5, 2, n), rng.beta(2, 5, n))
    return p, y


def clustered_judge(tasks: int, per_task: int, seed: int):
    """Episodes share their task's difficulty: p = (a_t + e) / 2 with a_t ~ Beta(2, 2) per
    task and e ~ Beta(2, 5) or Beta(5, 2) by class; success is likelier on some tasks
    (q_t ~ U(0, 1)). a_t is independent of y, so m_k = 1/4 + E[e | y=k] / 2 and the gap
    is (M1 - M0) / 2, while episodes of one task are strongly correlated."""
    rng = np.random.default_rng(seed)
    task = np.repeat(np.arange(tasks), per_task)
    a = rng.beta(2, 2, tasks)[task]
    y = (rng.random(task.size) < rng.random(tasks)[task]).astype(int)
    e = np.where(y == 1, rng.beta(5, 2, task.size), rng.beta(2, 5, task.size))
    return (a + e) / 2, y, task


# --- Brier, reliability, ECE -----------------------------------------------------------

SMALL_P = [0.05, 0.25, 0.3, 0.75, 0.9, 1.0]
SMALL_Y = [0, 1, 0, 1, 1, 0]


def test_brier_and_ece_by_hand():
    # (p - y)^2: 0.0025, 0.5625, 0.09, 0.0625, 0.01, 1.0 -> sum 1.7275
    assert brier_score(SMALL_P, SMALL_Y) == pytest.approx(1.7275 / 6)
    # 4 bins [0, .25) [.25, .5) [.5, .75) [.75, 1]: 0.25 and 0.75 open their bins, 1.0
    # closes the last one.
    rel = reliability_bins(SMALL_P, SMALL_Y, bins=4)
    assert rel.lower.tolist() == [0, 0.25, 0.5, 0.75]
    assert rel.upper.tolist() == [0.25, 0.5, 0.75, 1.0]
    assert rel.count.tolist() == [1, 2, 0, 3]
    assert rel.n == 6 and rel.bins == 4
    np.testing.assert_allclose(rel.mean_p, [0.05, 0.275, np.nan, 2.65 / 3])
    np.testing.assert_allclose(rel.frac_pos, [0, 0.5, np.nan, 2 / 3])
    # 1/6 * 0.05 + 2/6 * 0.225 + 3/6 * (2.65/3 - 2/3)
    expected = 0.05 / 6 + 2 * 0.225 / 6 + 3 * (2.65 / 3 - 2 / 3) / 6
    assert expected == pytest.approx(0.1916667, abs=1e-7)
    assert rel.ece() == pytest.approx(expected)
    assert ece(SMALL_P, SMALL_Y, bins=4) == pytest.approx(expected)
    assert brier_score([1.0, 0.0], [1, 0]) == 0.0
    assert brier_score([0.5] * 4, [1, 0, 1, 1]) == pytest.approx(0.25)


@pytest.mark.parametrize("bins", [1, 3, 7, 10, 49])
def test_each_edge_opens_its_own_bin(bins):
    # k / bins * bins rounds below k for some k (1/49 * 49 < 1): the edge still wins.
    p = np.append(np.arange(bins) / bins, 1.0)
    rel = reliability_bins(p, np.zeros(p.size), bins=bins)
    expected = np.ones(bins, dtype=int)
    expected[-1] += 1  # p = 1 joins the last bin
    assert rel.count.tolist() == expected.tolist()
    np.testing.assert_array_equal(rel.mean_p[:-1], p[:-2])


def test_reliability_json_has_none_for_empty_bins():
    out = reliability_bins(SMALL_P, SMALL_Y, bins=4).to_json()
    json.dumps(out, allow_nan=False)
    assert out["n"] == 6
    assert out["bins"][2] == {
        "lower": 0.5,
        "upper": 0.75,
        "count": 0,
        "mean_p": None,
        "frac_pos": None,
    }
    assert out["bins"][1]["mean_p"] == pytest.approx(0.275)


def test_ece_small_when_calibrated_large_when_not():
    rng = np.random.default_rng(7)
    p = rng.random(100_000)
    calibrated = ece(p, rng.random(p.size) < p)
    # Truth drawn from p^2: E|p - p^2| = 1/6 over U(0, 1).
    overconfident = ece(p, rng.random(p.size) < p**2)
    print(f"\nECE calibrated {calibrated:.4f}, miscalibrated {overconfident:.4f}")
    assert calibrated < 0.01
    assert overconfident > 0.15
    # A Beta judge separates the classes well but is not calibrated.
    pb, yb = beta_judge(100_000, seed=3)
    assert ece(pb, yb) > 0.1


# --- soft means ------------------------------------------------------------------------


def test_soft_means_recover_the_beta_means():
    p, y = beta_judge(20_000, seed=11)
    s = soft_means(p, y, stratum="macos")
    assert s.method == NORMAL and s.stratum == "macos"
    assert s.n0 + s.n1 == 20_000 and s.n1 == int(y.sum())
    assert s.m0 == pytest.approx(p[y == 0].mean()) and s.m1 == pytest.approx(p[y == 1].mean())
    assert s.gap == pytest.approx(s.m1 - s.m0)
    assert s.m0_interval.contains(M0) and s.m1_interval.contains(M1)
    assert s.gap_interval.contains(M1 - M0)
    se = math.sqrt(p[y == 0].var(ddof=1) / s.n0 + p[y == 1].var(ddof=1) / s.n1)
    assert s.se == pytest.approx(se)
    assert s.gap_interval.upper - s.gap_interval.lower == pytest.approx(2 * 1.959964 * se)
    assert s.n_boot is None and s.seed is None and s.usable() is None


def test_normal_gap_interval_covers():
    hits = 0
    for rep in range(200):
        p, y = beta_judge(400, seed=1000 + rep)
        hits += soft_means(p, y).gap_interval.contains(M1 - M0)
    print(f"\nnormal gap interval coverage {hits / 200:.3f} (nominal 0.95)")
    assert hits / 200 >= 0.9


def test_task_bootstrap_covers_clustered_data_where_normal_does_not():
    truth = (M1 - M0) / 2
    boot = normal = 0
    reps = 150
    for rep in range(reps):
        p, y, task = clustered_judge(100, 8, seed=5000 + rep)
        b = soft_means(p, y, task_ids=task, n_boot=400, seed=rep)
        boot += b.gap_interval.contains(truth)
        normal += soft_means(p, y).gap_interval.contains(truth)
    print(
        f"\ngap coverage, clustered: task bootstrap {boot / reps:.3f}, normal {normal / reps:.3f}"
    )
    assert boot / reps >= 0.9
    # Episodes of a task are not independent: treating them so undercovers.
    assert normal / reps < 0.85


def test_task_bootstrap_matches_a_plain_resampling_loop():
    p, y, task = clustered_judge(25, 4, seed=2)
    labels = np.array([f"task-{t:02d}" for t in task])  # any sortable labels
    s = soft_means(p, y, task_ids=labels, n_boot=300, seed=9, level=0.9)
    assert s.method == TASK_BOOTSTRAP and s.n_tasks == 25 and s.n_boot == 300
    assert (s.seed, s.level) == (9, 0.9)
    # Reference: the same draws of tasks, each taking all of its episodes along.
    rng = np.random.Generator(np.random.SFC64(9))
    gaps, m0s = [], []
    for _ in range(300):
        chosen = rng.integers(0, 25, size=25)
        episodes = np.concatenate([np.flatnonzero(task == t) for t in chosen])
        pp, yy = p[episodes], y[episodes]
        if (yy == 0).any() and (yy == 1).any():
            gaps.append(pp[yy == 1].mean() - pp[yy == 0].mean())
            m0s.append(pp[yy == 0].mean())
    assert s.n_valid == len(gaps)
    lo, hi = np.quantile(gaps, [0.05, 0.95])
    assert (s.gap_interval.lower, s.gap_interval.upper) == pytest.approx((lo, hi))
    assert s.m0_interval.lower == pytest.approx(np.quantile(m0s, 0.05))
    assert s.se == pytest.approx(np.std(gaps, ddof=1))
    assert s.m0 == pytest.approx(p[y == 0].mean())  # point estimates use all episodes
    # Seeded.
    assert soft_means(p, y, task_ids=labels, n_boot=300, seed=9, level=0.9) == s
    assert soft_means(p, y, task_ids=labels, n_boot=300, seed=10).gap_interval != s.gap_interval


def test_one_episode_per_task_bootstrap_agrees_with_normal():
    p, y = beta_judge(3000, seed=4)
    boot = soft_means(p, y, task_ids=np.arange(p.size), n_boot=2000)
    normal = soft_means(p, y)
    assert boot.se == pytest.approx(normal.se, rel=0.1)
    assert boot.gap_interval.lower == pytest.approx(normal.gap_interval.lower, abs=0.005)
    assert boot.gap_interval.upper == pytest.approx(normal.gap_interval.upper, abs=0.005)


def test_usable_reasons():
    p, y = beta_judge(2000, seed=5)
    good = soft_means(p, y, stratum="windows")
    assert good.usable() is None
    assert good.usable(min_gap=0.5) is not None  # the gap is about 0.43
    # A judge whose P(yes) ignores the truth: the gap is about 0.
    rng = np.random.default_rng(6)
    blind = soft_means(rng.random(2000), rng.integers(0, 2, 2000), stratum="linux")
    reason = blind.usable()
    assert reason is not None and "\n" not in reason
    assert reason.startswith("stratum 'linux': ")
    assert f"m1 - m0 = {blind.gap:.3f}" in reason
    assert f"lower bound {blind.gap_interval.lower:.3f}" in reason
    assert f"m0 = {blind.m0:.3f}" in reason and "normal" in reason
    # The sign flipped: a judge that says yes to failures is refused too.
    flipped = soft_means(1 - p, y)
    assert flipped.gap < 0 and flipped.usable() is not None


BAD = [
    ([0.5, 1.2], [0, 1], "in \\[0, 1\\]"),
    ([-0.1, 0.5], [0, 1], "in \\[0, 1\\]"),
    ([0.5, np.nan], [0, 1], "NaN"),
    ([0.5, 0.5], [0, np.nan], "0 or 1"),
    ([0.5, 0.5], [0, 2], "0 or 1"),
    ([0.5, 0.5, 0.5], [0, 1], "3 episodes but y has 2"),
    ([], [], "no episodes"),
    ([[0.5, 0.5]], [[0, 1]], "1-d"),
    (["a", "b"], [0, 1], "numeric"),
]


@pytest.mark.parametrize(("p", "y", "message"), BAD)
@pytest.mark.parametrize("fn", [brier_score, reliability_bins, ece, soft_means])
def test_bad_inputs_are_refused_naming_the_stratum(fn, p, y, message):
    with pytest.raises(CalibrationError, match=f"^stratum 'macos': .*{message}"):
        fn(p, y, stratum="macos")


def test_soft_means_refuses_a_class_without_examples_and_bad_options():
    p = [0.2, 0.4, 0.6, 0.9]
    with pytest.raises(CalibrationError, match="stratum 'linux': 0 episodes with y = 0"):
        soft_means(p, [1, 1, 1, 1], stratum="linux")
    with pytest.raises(CalibrationError, match="1 episodes with y = 1"):
        soft_means(p, [0, 0, 0, 1])
    with pytest.raises(CalibrationError, match="task_ids"):
        soft_means(p, [0, 0, 1, 1], task_ids=[1, 2, 3])
    with pytest.raises(CalibrationError, match="task_ids cannot be sorted"):
        soft_means(p, [0, 0, 1, 1], task_ids=np.array([1, "a", None, 2.0], dtype=object))
    with pytest.raises(CalibrationError, match="n_boot"):
        soft_means(p, [0, 0, 1, 1], task_ids=[1, 1, 2, 2], n_boot=0)
    with pytest.raises(CalibrationError, match="level"):
        soft_means(p, [0, 0, 1, 1], level=1.5)
    with pytest.raises(CalibrationError, match="bins"):
        reliability_bins(p, [0, 0, 1, 1], bins=0)
    # Each task holds one class only, and only two tasks: some replicates lack a class.
    s = soft_means(p, [0, 0, 1, 1], task_ids=["a", "a", "b", "b"], n_boot=200)
    assert 0 < s.n_valid < 200


# --- everything at once ----------------------------------------------------------------


def test_probability_metrics_bundle_and_json():
    p, y, task = clustered_judge(50, 4, seed=8)
    m = probability_metrics(p, y, bins=5, stratum="macos", task_ids=task, n_boot=500, seed=3)
    assert m.n == 200 and m.stratum == "macos" and m.base_rate == pytest.approx(y.mean())
    assert m.brier == pytest.approx(brier_score(p, y))
    assert m.ece == pytest.approx(ece(p, y, bins=5))
    assert m.reliability.bins == 5
    assert m.soft == soft_means(p, y, task_ids=task, n_boot=500, seed=3, stratum="macos")
    out = m.to_json()
    assert json.loads(json.dumps(out, allow_nan=False)) == out
    assert set(out) == {"stratum", "n", "base_rate", "brier", "ece", "reliability", "soft"}
    soft = out["soft"]
    assert soft["method"] == "task-bootstrap" and soft["n_boot"] == 500
    assert soft["gap_interval"] == {
        "lower": m.soft.gap_interval.lower,
        "upper": m.soft.gap_interval.upper,
    }
    assert soft["reason"] == m.soft.usable()
    with pytest.raises(TypeError, match="unexpected"):
        probability_metrics(p, y, n_bots=10)


def test_fast_enough_for_100k_episodes():
    rng = np.random.default_rng(0)
    p, y = beta_judge(100_000, seed=1)
    best = math.inf
    for _ in range(3):
        start = time.perf_counter()
        probability_metrics(p, y)
        best = min(best, time.perf_counter() - start)
    task = rng.integers(0, 30_000, p.size)
    start = time.perf_counter()
    s = soft_means(p, y, task_ids=task, n_boot=2000)
    boot = time.perf_counter() - start
    print(
        f"\n100k episodes: metrics {best * 1000:.1f} ms, task bootstrap ({s.n_tasks} tasks, "
        f"2000 replicates) {boot:.2f} s"
    )
    assert best < 0.1
    # The target is 0.5 s; the bound leaves room for a loaded machine.
    assert boot < 2.0


# --- plots -----------------------------------------------------------------------------

CONFUSIONS = {
    "macos": (0.5024, 0.1060, 0.0488, 0.3429),
    "windows": (0.6929, 0.1226, 0.0583, 0.2488),
    "linux": (50, 10, 5, 35),  # counts are normalized too
}


def reliability_series():
    rng = np.random.default_rng(12)
    p = rng.random(5000)
    return {
        "calibrated": reliability_bins(p, rng.random(p.size) < p),
        "over-confident": reliability_bins(p, rng.random(p.size) < p**2),
    }


def test_confusion_heatmaps_are_png_and_byte_identical(tmp_path):
    a = plot_confusion_heatmaps(tmp_path / "a.png", CONFUSIONS, title="Judge by OS")
    b = plot_confusion_heatmaps(str(tmp_path / "b.png"), CONFUSIONS, title="Judge by OS")
    assert a == tmp_path / "a.png" and isinstance(b, Path)
    assert a.read_bytes().startswith(PNG)
    assert a.read_bytes() == b.read_bytes()
    other = plot_confusion_heatmaps(tmp_path / "c.png", {"macos": (1, 2, 3, 4)}, title="x")
    assert other.read_bytes() != a.read_bytes()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.png", "b.png", "c.png"]


def test_reliability_is_png_byte_identical_and_ignores_user_style(tmp_path):
    series = reliability_series()
    a = plot_reliability(tmp_path / "a.png", series, title="Reliability")
    with matplotlib.rc_context({"axes.facecolor": "red", "lines.linewidth": 5}):
        b = plot_reliability(tmp_path / "b.png", series, title="Reliability")
    assert a.read_bytes().startswith(PNG)
    assert a.read_bytes() == b.read_bytes()
    single = plot_reliability(tmp_path / "nested" / "one.png", series["calibrated"], title="x")
    assert single.read_bytes().startswith(PNG)


def test_no_partial_file_when_savefig_raises(tmp_path, monkeypatch):
    target = tmp_path / "fig.png"
    target.write_bytes(b"previous")

    def broken(self, fname, *args, **kwargs):
        fname.write(b"\x89PNG half a figure")
        raise RuntimeError("disk full")

    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", broken)
    with pytest.raises(RuntimeError, match="disk full"):
        plot_confusion_heatmaps(target, CONFUSIONS, title="t")
    with pytest.raises(RuntimeError, match="disk full"):
        plot_reliability(tmp_path / "new.png", reliability_series(), title="t")
    assert [p.name for p in tmp_path.iterdir()] == ["fig.png"]
    assert target.read_bytes() == b"previous"


def test_no_temporary_file_left_when_the_rename_fails(tmp_path, monkeypatch):
    target = tmp_path / "fig.png"
    target.write_bytes(b"previous")

    def broken(src, dst):
        raise OSError("rename refused")

    monkeypatch.setattr(os, "replace", broken)
    with pytest.raises(OSError, match="rename refused"):
        plot_confusion_heatmaps(target, {"macos": CONFUSIONS["macos"]}, title="t")
    assert [p.name for p in tmp_path.iterdir()] == ["fig.png"]
    assert target.read_bytes() == b"previous"


@pytest.mark.parametrize(
    ("matrices", "message"),
    [
        ({}, "no strata"),
        ({"macos": (1, 2, 3)}, "stratum 'macos': a confusion is 4 numbers"),
        ({"linux": (1, -2, 3, 4)}, "stratum 'linux': .*>= 0"),
        ({"linux": (0, 0, 0, 0)}, "not all 0"),
        ({"linux": (1, math.nan, 3, 4)}, "finite"),
    ],
)
def test_confusion_heatmaps_refuse_bad_cells(tmp_path, matrices, message):
    with pytest.raises(CalibrationError, match=message):
        plot_confusion_heatmaps(tmp_path / "x.png", matrices, title="t")
    assert not any(tmp_path.iterdir())


def test_reliability_refuses_bad_series(tmp_path):
    with pytest.raises(CalibrationError, match="non-empty"):
        plot_reliability(tmp_path / "x.png", {}, title="t")
    with pytest.raises(CalibrationError, match="stratum 'macos': not ReliabilityBins"):
        plot_reliability(tmp_path / "x.png", {"macos": [0.1, 0.2]}, title="t")
    nan = np.full(2, np.nan)
    empty = ReliabilityBins(np.array([0, 0.5]), np.array([0.5, 1]), np.zeros(2, int), nan, nan)
    with pytest.raises(CalibrationError, match="no episodes"):
        plot_reliability(tmp_path / "x.png", empty, title="t")


def test_plots_leave_pyplot_and_the_backend_alone(tmp_path):
    # Importing the package must not pay for matplotlib, and plotting must not switch
    # the process's backend (that would close a notebook's open figures).
    code = f"""
import sys
import cua_bench.calibration as c
assert "matplotlib" not in sys.modules, "imported matplotlib eagerly"
import matplotlib
backend = matplotlib.get_backend()
c.plot_confusion_heatmaps({str(tmp_path / "x.png")!r}, {{"a": (1, 2, 3, 4)}}, title="t")
assert "matplotlib.pyplot" not in sys.modules
assert matplotlib.get_backend() == backend
"""
    env = {**os.environ, "MPLBACKEND": "svg"}
    subprocess.run([sys.executable, "-c", code], check=True, env=env, timeout=60)
    assert (tmp_path / "x.png").read_bytes().startswith(PNG)
