"""`cua-bench finetune` end to end on tiny budgets: the run directory it writes (logs
with per-update ids, verdicts, rewards, metrics, checkpoints usable as policies), resume
after SIGKILL weight for weight, Ctrl-C, a killed environment worker, refusals (another
judge's calibration, another config on resume), dropped error episodes, --per-os."""

from __future__ import annotations

import json
import os
import signal
from pathlib import Path

import pytest
import torch
from safetensors.torch import load_file

from cua_bench.finetune import (
    FinetuneConfig,
    LocalPool,
    SlotSpec,
    TaskStream,
    collect,
    read_metrics,
    select_tasks,
)
from cua_bench.logs import LogReader
from cua_bench.policies.pixel import PixelActorCritic, PixelConfig
from cua_bench.rollout.manifest import read_manifest

import rolloutproc as rp
from conftest import run_cli

TEMPLATES = "calculator/switch_mode,reminders/complete_reminder"


@pytest.fixture(scope="module")
def tasks_dir(tmp_path_factory, catalog):
    from cua_bench.splits import build_splits

    root = tmp_path_factory.mktemp("ft") / "tasks"
    build_splits(root, catalog, apps=["calculator", "reminders"])
    return root


def tiny(tasks_dir: Path, out: Path, *extra: str, os_name: str = "linux") -> list[str]:
    return [
        "finetune", "--tasks", str(tasks_dir), "--templates", TEMPLATES, "--os", os_name,
        "--width", "640", "--height", "400", "--max-steps", "3", "--episodes-per-update", "4",
        "--num-envs", "2", "--minibatch-size", "8", "--epochs", "2", "--checkpoint-every", "1",
        "--judge", "simulated", "--judge-arg", "e_plus=0.2", "--judge-arg", "e_minus=0.2",
        "--reward", "raw", "--seed", "3", "--out", str(out), *extra,
    ]  # fmt: skip


def weights(ckpt: Path) -> dict[str, torch.Tensor]:
    return load_file(str(ckpt / "policy" / "model.safetensors"))


def test_a_run_writes_logs_metrics_and_checkpoints(tasks_dir, tmp_path):
    out = tmp_path / "run"
    res = run_cli(
        *tiny(tasks_dir, out, "--updates", "2", "--log-screenshots", "all", "--kl-coef", "0.1")
    )
    assert res.returncode == 0, res.stderr
    assert "4 task(s) kept" in res.stderr and "other template" in res.stderr
    manifest = read_manifest(out / "logs")
    reader = LogReader(out / "logs")
    eps = reader.episodes()
    assert len(eps) == 8
    assert {e.episode_id.split("/")[1] for e in eps} == {"u1", "u2"}
    assert all(e.episode_id.startswith(f"{manifest.run_id}/u") for e in eps)
    assert all(e.run_id == manifest.run_id and e.final_screenshot for e in eps)
    steps = reader.steps_table(["episode_id", "logprob", "value", "screenshot"]).to_pylist()
    assert len(steps) == sum(e.num_steps for e in eps)
    assert all(s["logprob"] < 0 and s["value"] is not None for s in steps)
    assert all(s["screenshot"]["bytes"] for s in steps)  # --log-screenshots all
    verdicts = reader.table("verdicts", ["episode_id", "verdict"]).to_pylist()
    rewards = reader.table("rewards", ["episode_id", "mode", "reward", "run_id"]).to_pylist()
    assert {v["episode_id"] for v in verdicts} == {e.episode_id for e in eps}
    assert {r["mode"] for r in rewards} == {"raw"} and len(rewards) == 8
    by_id = {v["episode_id"]: v["verdict"] for v in verdicts}
    assert all(r["reward"] == float(by_id[r["episode_id"]] == "yes") for r in rewards)
    rows = read_metrics(out / "metrics.jsonl")
    assert [r["update"] for r in rows] == [1, 2]
    for key in ("true_success", "judged_success", "onpolicy_e_minus", "policy_loss",
                "value_loss", "entropy", "approx_kl", "clip_fraction", "explained_variance",
                "env_steps_per_s", "failed_length", "early_finish_rate", "reward_raw_mean"):  # fmt: skip
        assert key in rows[0], key
    assert rows[0]["env_steps"] == sum(e.num_steps for e in eps if "/u1/" in e.episode_id)
    assert rows[0]["kl_ref"] >= 0 and rows[1]["kl_ref"] > 0  # KL to the start, in the loss
    assert list((out / "tensorboard").iterdir())
    # a checkpoint's policy runs in rollout, and the trainer's config travels with it
    ckpt = out / "checkpoints" / "u000002"
    state = json.loads((ckpt / "trainer.json").read_text())
    assert state["update"] == 2 and state["config"]["seed"] == 3
    res = run_cli(
        "rollout", "--tasks", str(tasks_dir), "--split", "rl_train", "--os", "linux",
        "--limit", "1", "--max-steps", "2", "--policy", f"pixel:{ckpt / 'policy'}",
        "--out", str(tmp_path / "roll"),
    )  # fmt: skip
    assert res.returncode == 0, res.stderr


def test_four_updates_equal_two_killed_and_resumed(tasks_dir, tmp_path):
    straight = tmp_path / "straight"
    res = run_cli(*tiny(tasks_dir, straight, "--updates", "4"))
    assert res.returncode == 0, res.stderr

    killed = tmp_path / "killed"
    proc = rp.start(*tiny(tasks_dir, killed, "--updates", "4"))
    rp.wait_for(proc, killed / "checkpoints" / "u000002" / "trainer.json")
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    res = run_cli(*tiny(tasks_dir, killed, "--updates", "4", "--resume"))
    assert res.returncode == 0, res.stderr
    a = weights(straight / "checkpoints" / "u000004")
    b = weights(killed / "checkpoints" / "u000004")
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    # the logs hold each episode once, the same episodes as the straight run's
    ids = LogReader(killed / "logs").episode_ids()
    assert len(ids) == len(set(ids)) == 16
    assert sorted(ids) == sorted(LogReader(straight / "logs").episode_ids())
    verdicts = LogReader(killed / "logs").table("verdicts", ["episode_id"]).num_rows
    assert verdicts == 16
    assert [r["update"] for r in read_metrics(killed / "metrics.jsonl")] == [1, 2, 3, 4]
    # another configuration is refused, naming what differs
    res = run_cli(*tiny(tasks_dir, killed, "--updates", "4", "--gamma", "0.5", "--resume"))
    assert res.returncode == 2 and "gamma" in res.stderr
    res = run_cli(*tiny(tasks_dir, killed, "--updates", "4"))
    assert res.returncode == 2 and "--resume" in res.stderr


def test_ctrl_c_stops_at_once_and_a_resume_completes(tasks_dir, tmp_path):
    out = tmp_path / "run"
    proc = rp.start(*tiny(tasks_dir, out, "--updates", "5"))
    rp.wait_for(proc, out / "checkpoints" / "u000001")
    os.killpg(proc.pid, signal.SIGINT)
    _out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "continue with --resume" in err and "Traceback" not in err
    res = run_cli(*tiny(tasks_dir, out, "--updates", "5", "--resume", "--workers", "2"))
    assert res.returncode == 0, res.stderr
    assert [r["update"] for r in read_metrics(out / "metrics.jsonl")] == [1, 2, 3, 4, 5]


def test_a_killed_environment_worker_stops_the_run_naming_it(tasks_dir, tmp_path):
    out = tmp_path / "run"
    proc = rp.start(*tiny(tasks_dir, out, "--updates", "50", "--workers", "2"))
    workers = rp.worker_pids(proc.pid, 2)
    assert len(workers) == 2
    rp.wait_for(proc, out / "metrics.jsonl")
    os.kill(workers[1], signal.SIGKILL)
    _out, err = proc.communicate(timeout=60)
    assert proc.returncode == 2, err
    assert "environment worker 1" in err and "SIGKILL" in err and "Traceback" not in err


def test_rewards_use_the_calibration_and_another_judges_is_refused(tasks_dir, tmp_path):
    from cua_bench.calibrate import Calibration

    typed = tmp_path / "typed"
    res = run_cli(
        "calibrate-judge", "--from-confusion", "macos=0.5024,0.1060,0.0488,0.3429",
        "--n", "500", "--out", str(typed),
    )  # fmt: skip
    assert res.returncode == 0, res.stderr
    path = typed / "calibration.json"
    ok = run_cli(
        *tiny(tasks_dir, tmp_path / "run", "--updates", "1", "--reward", "corrected",
              "--calibration", str(path), os_name="macos"),
    )  # fmt: skip
    assert ok.returncode == 0, ok.stderr  # typed-in rates name no judge: taken as given
    rates = Calibration.load(path).rates("macos")
    d = 1 - rates["e_plus"] - rates["e_minus"]
    rows = LogReader(tmp_path / "run" / "logs").table("rewards", ["reward", "mode", "raw_reward"])
    assert set(rows.column("mode").to_pylist()) == {"corrected"}
    for row in rows.to_pylist():
        assert row["reward"] == pytest.approx((row["raw_reward"] - rates["e_minus"]) / d)
    # a calibration of one judge does not correct another's verdicts
    doc = json.loads(path.read_text())
    assert Calibration.load(path).judge_id is None
    from cua_bench.calibrate.artifact import seal_calibration

    doc["judge"] = {**(doc.get("judge") or {}), "judge_id": "0123456789abcdef"}
    other = tmp_path / "other.json"
    other.write_text(json.dumps(seal_calibration(doc)))
    bad = run_cli(
        *tiny(tasks_dir, tmp_path / "bad", "--updates", "1", "--reward", "corrected",
              "--calibration", str(other), os_name="macos"),
    )  # fmt: skip
    assert bad.returncode == 2 and "0123456789abcdef" in bad.stderr, bad.stderr
    assert "judge" in bad.stderr and not (tmp_path / "bad" / "logs").exists()


def test_error_episodes_are_dropped_and_counted(tasks_dir):
    cfg = FinetuneConfig(
        tasks=str(tasks_dir), templates=TEMPLATES.split(","), os=["linux"], width=640,
        height=400, max_steps=3, out="unused",
    )  # fmt: skip
    tasks, counts = select_tasks(cfg)
    assert counts["tasks_kept"] == len(tasks) == 4
    broken = tasks[0].model_copy(update={"setup": [{"op": "state", "path": "nowhere.x"}]})

    class Manifest:
        def episode_id(self, task_id, k, update=None):
            return f"run/u{update}/{task_id}#{k}"

    items = TaskStream([broken, *tasks[1:]], seed=0).items(1, 6, Manifest())
    assert all("/u1/" in it.episode_id for it in items)
    torch.manual_seed(0)
    model = PixelActorCritic(PixelConfig())
    pool = LocalPool(SlotSpec("sim", {"width": 640, "height": 400}, (160, 100)), 3)
    gen = torch.Generator().manual_seed(0)
    done = collect(pool, {"all": model}, items, cfg, gen, lambda it: "all", torch.device("cpu"))
    assert [ep.item.episode_id for ep in done] == [it.episode_id for it in items]
    failed = [ep for ep in done if ep.ending.outcome == "error"]
    assert failed and all(ep.item.task.task_id == broken.task_id for ep in failed)
    assert all(ep.ending.error and not ep.picks for ep in failed)
    fine = [ep for ep in done if ep.ending.outcome != "error"]
    assert all(len(ep.picks) == ep.ending.steps == len(ep.screens) for ep in fine)
    again = collect(pool, {"all": model}, items, cfg, torch.Generator().manual_seed(0),
                    lambda it: "all", torch.device("cpu"))  # fmt: skip
    assert [ep.picks for ep in again] == [ep.picks for ep in done]
    # the training forward sees what the rollout saw: ratio 1 before any update
    from cua_bench.finetune.loop import training_inputs
    from cua_bench.policies.pixel import log_prob

    screens, tokens, budget, picks = training_inputs(model.config, fine)
    with torch.no_grad():
        logits, values = model(screens.permute(0, 3, 1, 2).float() / 255, tokens, budget)
    new = log_prob(model.config, logits, picks)
    old = torch.tensor([lp for ep in fine for lp in ep.logps])
    assert torch.allclose(new, old, atol=1e-5), (new - old).abs().max()
    assert torch.allclose(values, torch.tensor([v for ep in fine for v in ep.values]), atol=1e-5)


def test_per_os_trains_one_model_per_os_on_the_same_episodes(tasks_dir, tmp_path):
    both = "linux,windows"
    controls = ["--return-norm", "per-stratum", "--adv-norm", "per-stratum"]
    controls += ["--target-kl", "1e-9", "--minibatch-size", "2"]  # several minibatches
    res = run_cli(
        *tiny(tasks_dir, tmp_path / "per", "--updates", "1", "--per-os", *controls, os_name=both)
    )
    assert res.returncode == 0, res.stderr
    res = run_cli(*tiny(tasks_dir, tmp_path / "one", "--updates", "1", os_name=both))
    assert res.returncode == 0, res.stderr
    ckpt = tmp_path / "per" / "checkpoints" / "u000001"
    assert {p.name for p in ckpt.iterdir() if p.is_dir()} == {"policy.linux", "policy.windows"}
    per = read_metrics(tmp_path / "per" / "metrics.jsonl")[0]
    one = read_metrics(tmp_path / "one" / "metrics.jsonl")[0]
    assert per["steps.linux"] + per["steps.windows"] == per["env_steps"]
    assert one["steps.all"] == one["env_steps"]
    assert per["episodes"] == one["episodes"]
    assert per["epochs_run"] == 1 and one["epochs_run"] == 2  # --target-kl stopped it
    a = {e.episode_id.split("/", 1)[1] for e in LogReader(tmp_path / "per" / "logs").episodes()}
    b = {e.episode_id.split("/", 1)[1] for e in LogReader(tmp_path / "one" / "logs").episodes()}
    assert a == b  # the same stream of tasks and seeds


def test_the_task_stream_is_seeded_and_start_states_can_be_fixed(tasks_dir):
    cfg = FinetuneConfig(
        tasks=str(tasks_dir), templates=TEMPLATES.split(","), os=["macos"], out="unused",
        tasks_per_template=1,
    )  # fmt: skip
    tasks, counts = select_tasks(cfg)
    assert sorted(t.template_id for t in tasks) == ["complete_reminder", "switch_mode"]
    assert counts["tasks_dropped"]["over --tasks-per-template"] == 2

    class Manifest:
        def episode_id(self, task_id, k, update=None):
            return f"run/u{update}/{task_id}#{k}"

    fresh = TaskStream(tasks, seed=1)
    a, b = fresh.items(3, 8, Manifest()), TaskStream(tasks, seed=1).items(3, 8, Manifest())
    assert a == b and len({it.episode_id for it in a}) == 8
    assert len({it.seed for it in a}) == 8  # a new start state every episode
    assert TaskStream(tasks, seed=2).items(3, 8, Manifest()) != a
    fixed = TaskStream(tasks, seed=1, seeds_per_task=1)
    seeds = {}
    for number in (1, 2, 3):
        for it in fixed.items(number, 8, Manifest()):
            seeds.setdefault(it.task.task_id, set()).add(it.seed)
    assert all(len(s) == 1 for s in seeds.values()) and len(seeds) == 2
    with pytest.raises(Exception, match="no task of 'calculator/nope'"):
        select_tasks(FinetuneConfig(tasks=str(tasks_dir), templates=["calculator/nope"], out="x"))


def test_hostile_inputs_are_one_line_naming_the_file(tasks_dir, tmp_path):
    bad = tmp_path / "calibration.json"
    bad.write_text('{"format": "cua-bench/calibration", "strata": ')
    res = run_cli(*tiny(tasks_dir, tmp_path / "a", "--updates", "1", "--reward", "corrected",
                        "--calibration", str(bad)))  # fmt: skip
    assert res.returncode == 2 and str(bad) in res.stderr and "Traceback" not in res.stderr
    out = tmp_path / "run"
    assert run_cli(*tiny(tasks_dir, out, "--updates", "1")).returncode == 0
    state = out / "checkpoints" / "u000001" / "trainer.safetensors"
    state.write_bytes(state.read_bytes()[:100])  # truncated by a crash or a hostile edit
    res = run_cli(*tiny(tasks_dir, out, "--updates", "1", "--resume"))
    assert res.returncode == 2 and "unreadable training checkpoint" in res.stderr
    assert "u000001" in res.stderr and "Traceback" not in res.stderr


def test_a_full_disk_stops_the_run_with_one_line_and_resume_completes(tasks_dir, tmp_path):
    import subprocess

    disk = tmp_path / "disk"
    disk.mkdir()
    mounted = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=2m", "tmpfs", str(disk)],
                             capture_output=True)  # fmt: skip
    if mounted.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {mounted.stderr.decode().strip()}")
    try:
        out = disk / "run"  # the logs fit, a checkpoint (about 30 MB) does not
        res = run_cli(*tiny(tasks_dir, out, "--updates", "2"))
        assert res.returncode == 2, res.stderr
        line = [x for x in res.stderr.splitlines() if x.startswith("error:")][-1]
        assert "No space left on device" in line and "free some space" in line
        assert "Traceback" not in res.stderr
        assert not any((out / "checkpoints").glob("u*"))  # no half-written checkpoint
        subprocess.run(["mount", "-o", "remount,size=256m", str(disk)], check=True)
        res = run_cli(*tiny(tasks_dir, out, "--updates", "2", "--resume"))
        assert res.returncode == 0, res.stderr
        assert [r["update"] for r in read_metrics(out / "metrics.jsonl")] == [1, 2]
        ids = LogReader(out / "logs").episode_ids()
        assert len(ids) == len(set(ids)) == 8
    finally:
        subprocess.run(["umount", "-l", str(disk)], check=False)
