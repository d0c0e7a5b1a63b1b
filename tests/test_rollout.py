"""Policies and rollouts: oracle / epsilon / near-miss / random, the CLI, resume, errors, Ray."""

from __future__ import annotations

import numpy as np
import pytest

from cua_bench.envs.sim import SimDesktopEnv
from cua_bench.logs import LogReader
from cua_bench.policies import make_policy, perturb_task
from cua_bench.rollout import RolloutConfig, run_episode, run_rollout
from cua_bench.screenshots import decode_screenshot
from cua_bench.splits import build_splits
from cua_bench.tasks import generate_tasks

from conftest import run_cli


@pytest.fixture(scope="module")
def editor_tasks(catalog):
    return [t for t in generate_tasks(catalog, apps=["text_editor"]) if t.os == "linux"]


def play(policy_name, task, seed, env=None, **kw):
    env = env or SimDesktopEnv()
    policy = make_policy(policy_name, **kw)
    return run_episode(
        env, policy, task, seed=seed, max_steps=40, episode_id=f"e{seed}", env_id="cua-bench/sim-v0"
    )


def test_oracle_succeeds_and_logs_every_frame(editor_tasks):
    env = SimDesktopEnv()
    episode, steps = play("oracle", editor_tasks[0], 3, env=env)
    assert episode.outcome == "finished" and episode.success is True
    assert [s.index for s in steps] == list(range(episode.num_steps))
    # every frame in the default format (qoi), losslessly: the final one is the env's
    assert steps[-1].action.kind == "finished" and all(
        s.screenshot.startswith(b"qoif") for s in steps
    )
    final = np.asarray(decode_screenshot(episode.final_screenshot))
    assert np.array_equal(final, np.asarray(env.screenshot()))
    # the judged frame is the observation after the last action, not the one before it
    assert episode.final_screenshot != steps[-2].screenshot


def test_near_miss_episodes_fail_their_checker(editor_tasks):
    results = [play("near-miss", t, i)[0].success for i, t in enumerate(editor_tasks[::6])]
    assert results.count(False) == len(results)


def test_wrong_value_perturbs_one_visible_slot(editor_tasks):
    import random

    task = next(t for t in editor_tasks if t.template_id == "new_file_with_sentence")
    from cua_bench.resources import default_catalog_dir
    from cua_bench.tasks import load_catalog

    other = perturb_task(task, random.Random(0))
    template = load_catalog(default_catalog_dir()).app(task.app).template(task.template_id)
    sampled = [n for n, s in template.slots.items() if s.sampled]
    changed = [k for k in sampled if task.params[k] != other.params[k]]
    # one drawn slot changes; slots derived from it (a record's fields) follow
    assert len(changed) == 1 and other.instruction == task.instruction


def test_epsilon_gives_a_mix_and_is_seeded(editor_tasks):
    outcomes = [
        play("oracle", t, i, epsilon=0.5)[0].success for i, t in enumerate(editor_tasks[:12])
    ]
    assert True in outcomes and False in outcomes
    a, b = (
        play("oracle", editor_tasks[1], 9, epsilon=0.5),
        play("oracle", editor_tasks[1], 9, epsilon=0.5),
    )
    assert [s.action for s in a[1]] == [s.action for s in b[1]]


def test_random_policy_rarely_succeeds(editor_tasks):
    assert [play("random", t, i)[0].success for i, t in enumerate(editor_tasks[:5])].count(
        True
    ) <= 1


def test_environment_errors_become_error_episodes_and_the_run_goes_on(tmp_path, editor_tasks):
    broken = editor_tasks[0].model_copy(
        update={"setup": [{"op": "state", "path": "text_editor.documents.first", "value": 1}]}
    )
    summary = run_rollout(
        [broken, editor_tasks[1]], RolloutConfig(out=str(tmp_path / "logs"), max_steps=40)
    )
    assert [e.outcome for e in summary.episodes] == ["error", "finished"]
    rows = {e.episode_id: e for e in LogReader(tmp_path / "logs").episodes()}
    bad = rows[f"{summary.run_id}/{broken.task_id}#0"]
    assert bad.error and bad.success is None and bad.run_id == summary.run_id
    assert summary.totals.errors == 1 and summary.totals.error_examples[0][1].startswith(
        summary.episodes[0].error
    )


@pytest.fixture(scope="module")
def task_dir(tmp_path_factory, catalog):
    out = tmp_path_factory.mktemp("tasks") / "tasks"
    build_splits(out, catalog, apps=["text_editor", "calculator"])
    return out


def test_rollout_cli_end_to_end_with_resume(tmp_path, task_dir):
    out = tmp_path / "logs"
    args = [
        "rollout",
        "--tasks",
        str(task_dir),
        "--split",
        "calibration",
        "--env",
        "sim",
        "--policy",
        "oracle",
        "--epsilon",
        "0.3",
        "--episodes-per-task",
        "1",
        "--max-steps",
        "15",
        "--workers",
        "2",
        "--apps",
        "text_editor",
        "--os",
        "linux",
        "--limit",
        "6",
        "--out",
        str(out),
    ]
    first = run_cli(*args)
    assert first.returncode == 0, first.stderr
    assert "6 episode(s) run" in first.stdout and "6 episode(s) logged" in first.stdout
    assert len(LogReader(out).episode_ids()) == 6
    again = run_cli(*args)
    assert again.returncode == 2 and "--resume" in again.stderr
    resumed = run_cli(*args, "--resume", "--episodes-per-task", "2")
    assert resumed.returncode == 0, resumed.stderr
    assert "6 episode(s) run" in resumed.stdout and "6 already done" in resumed.stdout
    assert "12 episode(s) logged" in resumed.stdout  # the summary counts the whole run
    assert len(LogReader(out).episode_ids()) == 12


def test_rollout_on_ray_actors(tmp_path, editor_tasks):
    pytest.importorskip("ray")
    summary = run_rollout(
        editor_tasks[:3],
        RolloutConfig(out=str(tmp_path / "logs"), max_steps=40),
        workers=2,
        ray_address="local",
    )
    assert sorted(e.outcome for e in summary.episodes) == ["finished"] * 3
    assert len(LogReader(tmp_path / "logs").episode_ids()) == 3


def test_unparseable_model_output_is_a_recorded_noop_step(editor_tasks):
    from cua_bench.policies import replay

    policy = replay(
        [
            "I think I should click somewhere",
            "Thought: save\nAction: hotkey(key='ctrl s')",
            "Action: finished(content='done')",
        ]
    )
    episode, steps = run_episode(
        SimDesktopEnv(),
        policy,
        editor_tasks[0],
        seed=0,
        max_steps=10,
        episode_id="t",
        env_id="cua-bench/sim-v0",
    )
    assert [s.action.kind for s in steps] == ["noop", "hotkey", "finished"]
    assert steps[0].parse_error == "no 'Action:' in the output" and steps[0].raw_output.startswith(
        "I think"
    )
    assert steps[1].thought == "save" and steps[1].parse_error is None
    assert episode.outcome == "finished" and episode.success is False
