"""`cua-bench evaluate`: true success with a bootstrap over tasks, per OS and app, for any
agent (a scripted policy, a Python callable), and on logs already written."""

from __future__ import annotations

import json
import textwrap

import numpy as np
import pytest

from cua_bench.evaluation import bootstrap_success, evaluate_logs

from conftest import run_cli

SMALL = ["--width", "640", "--height", "400", "--max-steps", "6"]


@pytest.fixture(scope="module")
def tasks_dir(tmp_path_factory, catalog):
    from cua_bench.splits import build_splits

    root = tmp_path_factory.mktemp("eval") / "tasks"
    build_splits(root, catalog, apps=["calculator", "reminders"])
    return root


def test_bootstrap_resamples_tasks_not_episodes():
    # one task always solved (3 episodes), one never (3 episodes): the interval must
    # reach both ends, as whole tasks are drawn
    lo, hi = bootstrap_success(np.array([3.0, 0.0]), np.array([3.0, 3.0]), samples=4000, seed=0)
    assert lo == 0.0 and hi == 1.0
    # the same 6 episodes as 6 one-episode tasks: a narrower interval
    lo6, hi6 = bootstrap_success(np.array([1.0] * 3 + [0.0] * 3), np.ones(6), samples=4000, seed=0)
    assert 0.0 < lo6 < 0.5 < hi6 < 1.0
    assert bootstrap_success(np.array([2.0]), np.array([2.0]), samples=10, seed=0) == (1.0, 1.0)


def test_evaluate_runs_an_agent_and_reports_per_os_and_app(tasks_dir, tmp_path):
    out = tmp_path / "eval"
    res = run_cli(
        "evaluate", "--policy", "oracle", "--tasks", str(tasks_dir), "--split", "rl_test",
        "--os", "macos,linux", "--limit", "6", "--episodes-per-task", "2", *SMALL,
        "--out", str(out),
    )  # fmt: skip
    assert res.returncode == 0, res.stderr
    doc = json.loads((out / "evaluation.json").read_text())
    rows = {r["group"]: r for r in doc["rows"]}
    assert rows["all"]["episodes"] == 12 and rows["all"]["tasks"] == 6
    assert sum(r["episodes"] for g, r in rows.items() if g.startswith("os:")) == 12
    assert {g for g in rows if g.startswith("app:")} <= {"app:calculator", "app:reminders"}
    for r in rows.values():
        assert r["ci_low"] <= r["success"] <= r["ci_high"]
        assert r["success"] == r["successes"] / r["episodes"]
    assert "95% CI" in res.stdout and "all" in res.stdout
    # --logs reports on the same episodes without running any, the same numbers
    again = run_cli("evaluate", "--logs", str(out), "--json", str(tmp_path / "again.json"))
    assert again.returncode == 0, again.stderr
    assert json.loads((tmp_path / "again.json").read_text())["rows"] == doc["rows"]
    assert evaluate_logs(out).rows[0].success == rows["all"]["success"]
    bad = run_cli("evaluate", "--logs", str(tmp_path / "nothing"))
    assert bad.returncode == 2 and "no such log directory" in bad.stderr
    bad = run_cli("evaluate", "--policy", "oracle")
    assert bad.returncode == 2 and "--tasks" in bad.stderr


def test_a_python_callable_is_an_agent(tasks_dir, tmp_path):
    (tmp_path / "my_agents.py").write_text(
        textwrap.dedent(
            """
            from cua_bench.schema import Action

            class Clicker:
                '''Clicks the middle of the screen once, then says it is finished.'''

                def reset(self, task):
                    self.steps = 0

                def __call__(self, observation):
                    self.steps += 1
                    if self.steps == 1:
                        h, w = observation["screenshot"].shape[:2]
                        return Action(kind="click", x=w / 2, y=h / 2)
                    return "Thought: done.\\nAction: finished(content='ok')"
            """
        )
    )
    env = {"PYTHONPATH": str(tmp_path)}
    out = tmp_path / "eval"
    res = run_cli(
        "evaluate", "--policy", "my_agents:Clicker", "--tasks", str(tasks_dir), "--limit", "2",
        *SMALL, "--out", str(out), env=env,
    )  # fmt: skip
    assert res.returncode == 0, res.stderr
    from cua_bench.logs import LogReader

    eps = LogReader(out).episodes()
    assert {e.num_steps for e in eps} == {2} and {e.outcome for e in eps} == {"finished"}
    kinds = LogReader(out).steps_table(["action"]).column("action").to_pylist()
    assert [k["kind"] for k in kinds] == ["click", "finished"] * 2
    bad = run_cli(
        "evaluate", "--policy", "my_agents:Nobody", "--tasks", str(tasks_dir),
        "--out", str(tmp_path / "x"), env=env,
    )  # fmt: skip
    assert bad.returncode == 2 and "has no Nobody" in bad.stderr
