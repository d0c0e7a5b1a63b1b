"""Judges: check counts on episodes, the registry, the simulated judge, `cua-bench judge`."""

from __future__ import annotations

import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow as pa
import pytest

from cua_bench.checkers import DictState, evaluate
from cua_bench.judges import (
    JudgeArgError,
    JudgeInput,
    SimulatedJudge,
    is_near_miss,
    judge_names,
    make_judge,
)
from cua_bench.logs import LogReader, LogWriter
from cua_bench.rollout import run_episode
from cua_bench.schema import UPGRADES, Episode, from_table, upgrade_table
from cua_bench.splits import build_splits

from conftest import run_cli
from logfixtures import TASK, png

TESTS = Path(__file__).parent
V1_LOG = TESTS / "fixtures" / "log_schema_v1"
ARGS = ["--judge", "simulated", "--judge-arg", "e_plus=0.2", "--judge-arg", "e_minus=0.1"]


# ---------------------------------------------------------------- check counts


STATE = DictState(files={"~/a.txt": "hello"}, state={"app": {"x": 1, "y": 2}})
ALL = {
    "kind": "all",
    "checks": [
        {"kind": "file_exists", "path": "~/a.txt"},
        {"kind": "state", "path": "app.x", "op": "eq", "value": 1},
        {"kind": "state", "path": "app.y", "op": "eq", "value": 3},
    ],
}


def test_an_all_checker_counts_its_passing_checks():
    res = evaluate(ALL, STATE)
    assert (res.success, res.checks_passed, res.checks_total) == (False, 2, 3)
    assert "app.y" in res.detail  # the first failing check still explains it
    first_fails = {**ALL, "checks": [ALL["checks"][2], *ALL["checks"][:2]]}
    assert evaluate(first_fails, STATE).checks_passed == 2  # no short circuit
    good = {**ALL, "checks": ALL["checks"][:2]}
    assert (evaluate(good, STATE).checks_passed, evaluate(good, STATE).checks_total) == (2, 2)


def test_a_single_check_is_one_or_zero_of_one():
    ok = evaluate({"kind": "file_exists", "path": "~/a.txt"}, STATE)
    bad = evaluate({"kind": "file_exists", "path": "~/b.txt"}, STATE)
    anyc = evaluate({"kind": "any", "checks": ALL["checks"]}, STATE)
    assert [(r.checks_passed, r.checks_total) for r in (ok, bad, anyc)] == [(1, 1), (0, 1), (1, 1)]


def test_v1_episodes_upgrade_with_null_check_counts():
    from cua_bench.logs import shard_paths
    from cua_bench.logs.tables import read_batches

    (path,) = shard_paths(V1_LOG / "episodes")
    v1 = pa.Table.from_batches(list(read_batches(path)))
    stepped = UPGRADES[("episode", 1)](v1)
    assert stepped.column("checks_passed").null_count == stepped.column("checks_total").null_count
    assert stepped.column("checks_total").type == pa.int64()
    episodes = from_table(upgrade_table(v1, Episode), Episode)
    assert {(e.checks_passed, e.checks_total) for e in episodes} == {(None, None)}
    assert Episode.model_fields["checks_passed"].description


@pytest.fixture(scope="module")
def task_dir(tmp_path_factory, catalog):
    out = tmp_path_factory.mktemp("tasks") / "tasks"
    build_splits(out, catalog, apps=["text_editor"])
    return out


def test_rollouts_record_check_counts_and_none_for_errors(task_dir):
    from cua_bench.envs.sim import SimDesktopEnv
    from cua_bench.policies import make_policy
    from cua_bench.splits import read_tasks

    task = next(t for t in read_tasks(task_dir, "calibration") if t.checker["kind"] == "all")
    env = SimDesktopEnv(width=640, height=400)
    kw = {"max_steps": 40, "env_id": "cua-bench/sim-v0", "seed": 1}
    good, _ = run_episode(env, make_policy("oracle"), task, episode_id="g", **kw)
    n = len(task.checker["checks"])
    assert good.success is True and (good.checks_passed, good.checks_total) == (n, n)
    broken = task.model_copy(
        update={"setup": [{"op": "state", "path": "text_editor.documents.first", "value": 1}]}
    )
    bad, _ = run_episode(env, make_policy("oracle"), broken, episode_id="b", **kw)
    assert bad.outcome == "error" and (bad.checks_passed, bad.checks_total) == (None, None)


# ---------------------------------------------------------------- registry


@pytest.mark.parametrize(
    "args, key",
    [
        (["e_plus=1.5"], "e_plus"),
        (["e_minus=-0.1"], "e_minus"),
        (["e_plus.macos=abc"], "e_plus.macos"),
        (["soft=maybe"], "soft"),
        (["seed=1.5"], "seed"),
        (["temperature=0"], "temperature"),
        (["e_plus.atari=0.1"], "e_plus.atari"),
        (["e_plus=0.1", "e_plus=0.2"], "e_plus"),
        (["e_plus"], "e_plus"),
    ],
)
def test_bad_judge_arguments_are_refused_naming_the_key(args, key):
    with pytest.raises(JudgeArgError, match=key.replace(".", r"\.")):
        make_judge("simulated", args)


def test_arguments_are_typed_and_the_seed_comes_either_way():
    judge = make_judge("simulated", ["e_plus=0.25", "soft=true", "e_minus.app.notes=0.3"])
    assert judge.args["e_plus"] == 0.25 and judge.args["soft"] is True
    assert judge.args["e_minus.app.notes"] == 0.3 and judge.args["seed"] == 0
    assert make_judge("simulated", seed=4).args["seed"] == 4
    assert (
        make_judge("simulated", ["seed=4"], seed=4).judge_id()
        == make_judge("simulated", seed=4).judge_id()
    )
    with pytest.raises(JudgeArgError, match="conflicts"):
        make_judge("simulated", ["seed=3"], seed=4)
    with pytest.raises(JudgeArgError, match="unknown judge 'nope'"):
        make_judge("nope")
    assert "simulated" in judge_names()


def test_identity_records_the_simulation_and_all_arguments():
    judge = make_judge("simulated", ["e_plus=0.174", "e_minus=0.125"], seed=2)
    ident = judge.identity()
    assert ident.model == "simulated" and ident.prompt_version == "simulated-v1"
    assert ident.extra["simulation"] is True
    assert ident.extra["args"]["e_plus"] == 0.174 and ident.extra["args"]["seed"] == 2
    assert judge.judge_id() == ident.judge_id() != make_judge("simulated", seed=3).judge_id()
    assert "simulat" in SimulatedJudge.__doc__.lower()
    out = judge.judge([JudgeInput("e", "do it", "linux", success=True)])[0]
    assert json.loads(out.raw_output)["simulated"] is True and "simulation" in out.raw_output


# ---------------------------------------------------------------- simulated draws


def synthetic(n: int, *, os_: str = "linux", app: str = "notes", success: bool = True, **kw):
    return [
        JudgeInput(f"task-{os_}-{app}#{i}", "x", os_, app=app, success=success, **kw)
        for i in range(n)
    ]


def rate_of(judge, items, verdict: str) -> float:
    return sum(o.verdict == verdict for o in judge.judge(items)) / len(items)


def close(observed: float, expected: float, n: int) -> bool:
    return abs(observed - expected) <= 4 * math.sqrt(expected * (1 - expected) / n) + 1e-9


def test_empirical_rates_match_global_os_app_and_near_miss_rates():
    judge = make_judge(
        "simulated",
        [
            "e_plus=0.174",
            "e_minus=0.125",
            "e_plus.macos=0.4",
            "e_minus.app.notes=0.3",
            "e_minus.windows=0.05",
            "near_miss_e_minus=0.5",
        ],
        seed=7,
    )
    n = 4000
    cases = [  # (items, verdict counted, expected rate): app beats OS beats global
        (synthetic(n, app="mail"), "no", 0.174),
        (synthetic(n, os_="macos", app="mail"), "no", 0.4),
        (synthetic(n, app="mail", success=False), "yes", 0.125),
        (synthetic(n, os_="windows", app="notes", success=False), "yes", 0.3),
        (synthetic(n, os_="windows", app="mail", success=False), "yes", 0.05),
        (synthetic(n, app="notes", success=False, checks_passed=2, checks_total=3), "yes", 0.5),
        # a single-check task one short is never a near miss
        (synthetic(n, app="mail", success=False, checks_passed=0, checks_total=1), "yes", 0.125),
        (synthetic(n, app="mail", success=False, checks_passed=1, checks_total=3), "yes", 0.125),
    ]
    for items, verdict, expected in cases:
        assert close(rate_of(judge, items, verdict), expected, n), (items[0], expected)
    assert not is_near_miss(
        JudgeInput("e", "x", "linux", success=False, checks_passed=0, checks_total=1)
    )


def test_draws_are_fixed_by_seed_and_episode_and_independent_across_episodes():
    judge = make_judge("simulated", ["e_plus=0.5"], seed=1)
    items = synthetic(3000)
    first = [o.verdict for o in judge.judge(items)]
    assert first == [
        o.verdict for o in make_judge("simulated", ["e_plus=0.5"], seed=1).judge(items)
    ]
    # order and batching change nothing
    assert [o.verdict for o in judge.judge(items[::-1])][::-1] == first
    assert [judge.judge([it])[0].verdict for it in items[:50]] == first[:50]
    # two episodes of one task: independent flips (agreement about 1/2, not 1)
    a = [
        o.verdict
        for o in judge.judge(
            [JudgeInput(f"t{i}#0", "x", "linux", success=True) for i in range(3000)]
        )
    ]
    b = [
        o.verdict
        for o in judge.judge(
            [JudgeInput(f"t{i}#1", "x", "linux", success=True) for i in range(3000)]
        )
    ]
    both_no = sum(x == y == "no" for x, y in zip(a, b, strict=True)) / 3000
    assert close(both_no, 0.25, 3000)
    other = [o.verdict for o in make_judge("simulated", ["e_plus=0.5"], seed=2).judge(items)]
    assert close(sum(x != y for x, y in zip(first, other, strict=True)) / 3000, 0.5, 3000)


def test_soft_draws_beta_probabilities_per_class_and_keeps_the_verdicts():
    hard = make_judge("simulated", ["e_plus=0.2", "e_minus=0.1"], seed=5)
    soft = make_judge("simulated", ["e_plus=0.2", "e_minus=0.1", "soft=true"], seed=5)
    for success, mean in ((True, 5 / 7), (False, 2 / 7)):
        items = synthetic(3000, success=success)
        outs = soft.judge(items)
        assert [o.verdict for o in outs] == [o.verdict for o in hard.judge(items)]
        p = np.array([o.probability for o in outs])
        sd = math.sqrt(mean * (1 - mean) / 8)  # Beta(5,2) / Beta(2,5) variance
        assert abs(p.mean() - mean) < 4 * sd / math.sqrt(3000) and ((p > 0) & (p < 1)).all()
    assert hard.judge(synthetic(1))[0].probability is None


def test_no_ground_truth_abstains():
    out = make_judge("simulated").judge([JudgeInput("e", "x", "linux", success=None)])[0]
    assert out.verdict == "abstain" and out.probability is None


# ---------------------------------------------------------------- the CLI


def write_logs(root: Path, n: int) -> None:
    """n calibration episodes (some near misses), one error episode, two rl_train ones."""
    calib = TASK.model_copy(update={"split": "calibration"})
    with LogWriter(root) as w:
        for i in range(n + 3):
            task = calib if i < n + 1 else TASK.model_copy(update={"split": "rl_train"})
            ep = Episode(
                episode_id=f"r/{task.task_id}#{i}",
                task=task,
                env_id="cua-bench/sim-v0",
                policy_id="oracle",
                seed=i,
                num_steps=0,
                outcome="error" if i == n else "finished",
                success=None if i == n else i % 3 == 0,
                checks_passed=None if i == n else (3 if i % 3 == 0 else 2),
                checks_total=None if i == n else 3,
                final_screenshot=png(i),
            )
            w.write_episode(ep, [])


def test_judge_cli_appends_resumes_filters_and_counts(tmp_path):
    logs = tmp_path / "logs"
    write_logs(logs, 30)
    first = run_cli("judge", "--logs", str(logs), *ARGS, "--batch-size", "7")
    assert first.returncode == 0, first.stderr
    assert "30 judged, 0 skipped as already judged, 1 error episode(s)" in first.stdout
    assert "simulation" in first.stdout and "yes-rate" in first.stdout
    verdicts = LogReader(logs).verdicts()
    judge_id = make_judge("simulated", ["e_plus=0.2", "e_minus=0.1"]).judge_id()
    assert len(verdicts) == 30 and {v.judge_id for v in verdicts} == {judge_id}
    assert len(list((logs / "verdicts").iterdir())) == 5  # one shard per batch
    again = run_cli("judge", "--logs", str(logs), *ARGS)
    assert "0 judged, 30 skipped as already judged" in again.stdout
    everything = run_cli("judge", "--logs", str(logs), *ARGS, "--split", "any")
    assert "2 judged, 30 skipped" in everything.stdout
    other = run_cli("judge", "--logs", str(logs), *ARGS, "--seed", "9")
    assert "30 judged" in other.stdout and len(LogReader(logs).verdicts()) == 62


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--logs", "/no/such/logs", "--judge", "simulated"], "no such log directory"),
        (["--judge", "nope"], "unknown judge 'nope'"),
        (["--judge", "simulated", "--judge-arg", "e_plus=2"], "judge argument e_plus"),
        (["--judge", "simulated", "--judge-arg", "bogus=1"], "'bogus'"),
    ],
)
def test_judge_cli_refusals_are_one_line_and_exit_2(tmp_path, extra, message):
    logs = tmp_path / "logs"
    write_logs(logs, 2)
    args = extra if "--logs" in extra else ["--logs", str(logs), *extra]
    res = run_cli("judge", *args)
    assert res.returncode == 2 and message in res.stderr
    assert len(res.stderr.strip().splitlines()) == 1


def test_kill_9_mid_run_leaves_readable_logs_and_a_rerun_completes(tmp_path):
    logs = tmp_path / "logs"
    write_logs(logs, 60)
    proc = start_slow_judge(logs)
    try:
        deadline = time.monotonic() + 30
        while len(LogReader(logs).table("verdicts", ["episode_id"])) < 10:
            assert proc.poll() is None, proc.stderr.read()
            assert time.monotonic() < deadline
            time.sleep(0.02)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(10)
    finally:
        if proc.poll() is None:
            proc.kill()
    partial = len(LogReader(logs).verdicts())
    assert 10 <= partial < 60
    # the slow judge has the simulated judge's identity: the real CLI completes the rest
    rerun = run_cli("judge", "--logs", str(logs), *ARGS)
    assert rerun.returncode == 0, rerun.stderr
    assert f"{60 - partial} judged, {partial} skipped as already judged" in rerun.stdout
    verdicts = LogReader(logs).table("verdicts", ["episode_id"]).column("episode_id")
    assert len(verdicts) == 60 == len(set(verdicts.to_pylist()))


def start_slow_judge(logs: Path) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, str(TESTS / "slowjudge.py"), "judge", "--logs", str(logs)]
        + ["--judge", "slow-simulated", "--judge-arg", "e_plus=0.2", "--judge-arg"]
        + ["e_minus=0.1", "--batch-size", "5"],
        env={**os.environ, "CUA_TEST_JUDGE_SLEEP": "0.15"},
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
    )


def test_ctrl_c_stops_with_one_line_and_whole_batches_and_a_rerun_completes(tmp_path):
    logs = tmp_path / "logs"
    write_logs(logs, 60)
    proc = start_slow_judge(logs)
    try:
        deadline = time.monotonic() + 30
        while len(LogReader(logs).table("verdicts", ["episode_id"])) < 10:
            assert proc.poll() is None, proc.stderr.read()
            assert time.monotonic() < deadline
            time.sleep(0.02)
        os.kill(proc.pid, signal.SIGINT)
        _out, err = proc.communicate(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 130
    assert err.strip().splitlines() == ["error: interrupted"]
    partial = len(LogReader(logs).verdicts())
    assert 10 <= partial < 60 and partial % 5 == 0  # only whole batches were written
    rerun = run_cli("judge", "--logs", str(logs), *ARGS)
    assert rerun.returncode == 0, rerun.stderr
    assert f"{60 - partial} judged, {partial} skipped as already judged" in rerun.stdout


def test_a_damaged_log_is_one_line_naming_the_shard_and_exit_2(tmp_path):
    logs = tmp_path / "logs"
    write_logs(logs, 4)
    shard = next((logs / "episodes").iterdir())
    data = bytearray(shard.read_bytes())
    data[len(data) // 2 : len(data) // 2 + 64] = bytes(64)  # zero a run inside a batch
    shard.write_bytes(bytes(data))
    res = run_cli("judge", "--logs", str(logs), *ARGS)
    assert res.returncode == 2, res.stderr
    assert len(res.stderr.strip().splitlines()) == 1 and shard.name in res.stderr
    assert not (logs / "verdicts").exists() or not any((logs / "verdicts").iterdir())


def test_rollout_then_judge_end_to_end(tmp_path, task_dir):
    logs = tmp_path / "logs"
    roll = run_cli(
        "rollout", "--tasks", str(task_dir), "--policy", "oracle", "--epsilon", "0.5",
        "--os", "linux", "--limit", "5", "--episodes-per-task", "2", "--width", "640",
        "--height", "400", "--max-steps", "15", "--out", str(logs),
    )  # fmt: skip
    assert roll.returncode == 0, roll.stderr
    res = run_cli("judge", "--logs", str(logs), *ARGS)
    assert res.returncode == 0, res.stderr
    assert "10 judged" in res.stdout
    reader = LogReader(logs)
    episodes = {e.episode_id: e for e in reader.episodes()}
    assert all(e.checks_total is not None for e in episodes.values())
    verdicts = reader.verdicts()
    assert {v.episode_id for v in verdicts} == set(episodes)
    for v in verdicts:
        raw = json.loads(v.raw_output)
        assert raw["truth"] == int(episodes[v.episode_id].success)
        assert (v.verdict == "yes") == (bool(raw["truth"]) != raw["flipped"])
        assert v.judge.model == "simulated" and v.judged_frame == "final_observation"
