"""It must learn: PPO raises the pixel policy's true success on the sim's
``calculator/switch_mode`` and ``reminders/complete_reminder`` (distractors on, macOS
look, the first rl_train task of each template at one fixed start state) from an
imperfect cloned start with the ground-truth reward; and with the simulated judge at
the paper's macOS rates the corrected reward is unbiased on the policy's own episodes.

This is a reduced setting, and the issue's bar is not met here: it asks for 90% on
every task of both templates, with a new start state every episode, on all three
looks, with both rewards. This CPU policy does not get there in the time a test may take
(``benchmarks/bench_pixel_learning.py`` runs that setting and prints how far it gets).
With the noisy judge, 20 updates of 32 episodes learn for some judge seeds and
collapse for others (measured: true success over the last 5 updates 0.56 and 0.46 for
two seeds, 0.01 for two others), so that run's learning is a benchmark figure, not a
test; its unbiasedness holds for every seed.
"""

from __future__ import annotations

import pytest

from learning import MACOS_RATES, build_tasks, config, typed_calibration, weak_start

# slow; one xdist worker runs both, so the cloned start is made once
pytestmark = [pytest.mark.slow, pytest.mark.xdist_group("must-learn")]


@pytest.fixture(scope="module")
def setting(tmp_path_factory):
    root = tmp_path_factory.mktemp("learn")
    tasks = build_tasks(root)
    start = weak_start(root, tasks, ["macos"], demos_per_task=15, epochs=10)
    return root, tasks, start, typed_calibration(root)


def run(setting, name, updates, **kw):
    from cua_bench.finetune import train

    root, tasks, start, _ = setting
    cfg = config(tasks, start, root / name, os=["macos"], seeds_per_task=1,
                 tasks_per_template=1, updates=updates, **kw)  # fmt: skip
    return train(cfg), root / name


def test_it_learns_from_the_ground_truth(setting):
    result, _ = run(setting, "truth", 20, reward="ground-truth")
    curve = [row["true_success"] for row in result.metrics]
    start, end = curve[0], sum(curve[-5:]) / 5
    assert start <= 0.2, curve
    assert end >= 0.6 and end >= start + 0.35, curve


def test_the_corrected_reward_of_a_noisy_judge_is_unbiased_on_policy(setting):
    from cua_bench.logs import LogReader

    *_, calibration = setting
    result, out = run(setting, "corrected", 12, reward="corrected", judge="simulated",
                      judge_arg=[*MACOS_RATES, "seed=2"], calibration=str(calibration))  # fmt: skip
    assert result.metrics[0]["true_success"] <= 0.2
    reader = LogReader(out / "logs")
    truth = dict(zip(*(reader.episodes_table(["episode_id", "success"]).column(c).to_pylist()
                       for c in ("episode_id", "success")), strict=True))  # fmt: skip
    rows = reader.table("rewards", ["episode_id", "reward", "raw_reward"]).to_pylist()
    assert len(rows) == len(truth) == 12 * 32
    n = len(rows)
    true_rate = sum(truth[r["episode_id"]] for r in rows) / n
    corrected = sum(r["reward"] for r in rows) / n
    raw = sum(r["raw_reward"] for r in rows) / n
    # E[r^ | r*] = r*: the corrected mean tracks true success (sd of r^ about 0.6 per
    # episode, so about 0.03 over 384 episodes); the raw verdicts are off by
    # e- (1 - s) - e+ s
    assert abs(corrected - true_rate) < 0.1, (corrected, true_rate, raw)
    expected_raw = true_rate + 0.125 * (1 - true_rate) - 0.174 * true_rate
    assert abs(raw - expected_raw) < 0.08, (raw, expected_raw)
