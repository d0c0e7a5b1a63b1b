"""Training rewards (cua_bench.rewards): every mode against hand-computed values, the
corrected reward's unbiasedness at fixed rates, abstentions, and the refusals."""

from __future__ import annotations

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from cua_bench.calibrate import Calibration
from cua_bench.calibrate.artifact import seal_calibration
from cua_bench.calibrate.run import calibrate_confusion
from cua_bench.rewards import Rewarder, RewardError
from cua_bench.schema import JudgeIdentity, Verdict

JUDGE = JudgeIdentity(model="qwen2-vl", prompt_version="paper-v1", abstain_as="no")
EPISODE = {
    "episode_id": "run/u0/macos.notes.add#0",
    "os": "macos",
    "app": "notes",
    "category": "productivity",
    "template_id": "add",
    "success_visible": True,
    "success": True,
}


def verdict(said: str, p: float | None = None, judge: JudgeIdentity = JUDGE) -> Verdict:
    return Verdict(
        episode_id=EPISODE["episode_id"],
        judge_id=judge.judge_id(),
        judge=judge,
        verdict=said,
        probability=p,
    )


def calibration(counts: str = "macos=50,10,20,80", judge: str | None = None, **kw) -> Calibration:
    doc, _ = calibrate_confusion((counts,), min_separability=0.0, **kw)
    if judge is not None:
        doc = seal_calibration({**doc, "judge": {**doc["judge"], "judge_id": judge}})
    return Calibration(doc)


def test_each_mode_gives_its_hand_computed_value():
    cal = calibration(judge=JUDGE.judge_id())
    e_plus, e_minus = 10 / 60, 20 / 100  # FN / (TP + FN), FP / (FP + TN)
    d = 1 - e_plus - e_minus
    jid = JUDGE.judge_id()
    expect = {
        ("raw", "yes"): 1.0,
        ("raw", "no"): 0.0,
        ("raw-scaled", "yes"): 1 / d,
        ("raw-scaled", "no"): 0.0,
        ("corrected", "yes"): (1 - e_minus) / d,
        ("corrected", "no"): -e_minus / d,
    }
    for (mode, said), value in expect.items():
        row = Rewarder.make(mode, judge_id=jid, calibration=cal).reward(EPISODE, verdict(said))
        assert row.reward == pytest.approx(value), (mode, said)
        assert (row.mode, row.judge_id, row.episode_id) == (mode, jid, EPISODE["episode_id"])
        assert row.raw_reward == (1.0 if said == "yes" else 0.0)
    corrected = Rewarder.make("corrected", judge_id=jid, calibration=cal).reward(
        EPISODE, verdict("yes")
    )
    assert (corrected.stratum, corrected.rates_at) == ("macos", "estimate")
    assert (corrected.e_plus, corrected.e_minus) == pytest.approx((e_plus, e_minus))
    assert corrected.calibration_hash == cal.calibration_hash
    raw = Rewarder.make("raw", judge_id=jid).reward(EPISODE, verdict("yes"))
    assert (raw.reward, raw.calibration_hash, raw.rates_at) == (1.0, "", None)
    truth = Rewarder.make("ground-truth").reward({**EPISODE, "success": False}, None)
    assert (truth.reward, truth.judge_id, truth.mode) == (0.0, "ground-truth", "ground-truth")


def test_rates_at_lower_and_upper_move_both_rates_to_the_ends_of_their_intervals():
    cal = calibration(judge=JUDGE.judge_id())
    rows = {
        at: Rewarder.make(
            "corrected", judge_id=JUDGE.judge_id(), calibration=cal, rates_at=at
        ).reward(EPISODE, verdict("yes"))
        for at in ("lower", "estimate", "upper")
    }
    assert rows["lower"].e_plus > rows["estimate"].e_plus > rows["upper"].e_plus
    assert rows["lower"].e_minus > rows["estimate"].e_minus > rows["upper"].e_minus
    assert [rows[at].rates_at for at in rows] == ["lower", "estimate", "upper"]
    d_low = 1 - rows["lower"].e_plus - rows["lower"].e_minus
    assert rows["lower"].reward == pytest.approx((1 - rows["lower"].e_minus) / d_low)


@settings(max_examples=60, deadline=None)
@given(
    tp=st.integers(5, 400),
    fn=st.integers(0, 200),
    fp=st.integers(0, 200),
    tn=st.integers(5, 400),
)
def test_the_corrected_reward_is_unbiased_at_the_calibrations_rates(tp, fn, fp, tn):
    e_plus, e_minus = fn / (tp + fn), fp / (fp + tn)
    cal = calibration(f"macos={tp},{fn},{fp},{tn}", judge=JUDGE.judge_id())
    assume(cal.strata["macos"]["usable"])  # an unusable stratum is refused, not corrected
    rewarder = Rewarder.make("corrected", judge_id=JUDGE.judge_id(), calibration=cal)
    yes = rewarder.reward(EPISODE, verdict("yes")).reward
    no = rewarder.reward(EPISODE, verdict("no")).reward
    # a judge with exactly these rates: P(yes | r*=1) = 1 - e+, P(yes | r*=0) = e-
    assert (1 - e_plus) * yes + e_plus * no == pytest.approx(1.0, abs=1e-9)
    assert e_minus * yes + (1 - e_minus) * no == pytest.approx(0.0, abs=1e-9)


def test_abstentions_count_as_the_judges_abstain_as():
    jid = JUDGE.judge_id()
    assert Rewarder.make("raw", judge_id=jid).reward(EPISODE, verdict("abstain")).reward == 0.0
    drop = JudgeIdentity(model="qwen2-vl", prompt_version="paper-v1", abstain_as="drop")
    dropper = Rewarder.make("raw", judge_id=drop.judge_id(), abstain_as="drop")
    assert dropper.reward(EPISODE, verdict("abstain", judge=drop)) is None


def test_soft_corrected_needs_a_calibration_with_probabilities():
    cal = calibration(judge=JUDGE.judge_id())  # typed-in matrices carry no m0 / m1
    rewarder = Rewarder.make("soft-corrected", judge_id=JUDGE.judge_id(), calibration=cal)
    with pytest.raises(RewardError, match="no usable soft calibration"):
        rewarder.reward(EPISODE, verdict("yes", p=0.9))


def test_refusals_name_what_is_wrong():
    jid = JUDGE.judge_id()
    other = calibration(judge="someone-else@123456789abc")
    with pytest.raises(
        RewardError,
        match=f"made for judge someone-else@123456789abc, but the verdicts are from judge {jid}",
    ):
        Rewarder.make("corrected", judge_id=jid, calibration=other)
    with pytest.raises(RewardError, match="needs a calibration"):
        Rewarder.make("corrected", judge_id=jid)
    with pytest.raises(RewardError, match="needs a judge"):
        Rewarder.make("raw")
    with pytest.raises(RewardError, match="choose from"):
        Rewarder.make("bonus", judge_id=jid)
    with pytest.raises(RewardError, match="not raw ones"):
        Rewarder.make("raw", judge_id=jid, rates_at="lower")
    with pytest.raises(RewardError, match="no ground truth"):
        Rewarder.make("ground-truth").reward({**EPISODE, "success": None}, None)
    rewarder = Rewarder.make("raw", judge_id=jid)
    with pytest.raises(RewardError, match="no verdict"):
        rewarder.reward(EPISODE, None)
    stranger = JudgeIdentity(model="other", prompt_version="paper-v1")
    with pytest.raises(RewardError, match="expected"):
        rewarder.reward(EPISODE, verdict("yes", judge=stranger))
    typed_in = calibration()  # --from-confusion names no judge: taken as given
    assert Rewarder.make("corrected", judge_id=jid, calibration=typed_in).calibration is typed_in
