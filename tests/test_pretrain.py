"""`cua-bench pretrain`: behaviour cloning of the pixel policy on real oracle rollouts
(calculator, macOS, small screens), refusing episodes of other splits, deterministic
for a seed, and the CLI end to end."""

from __future__ import annotations

import os
import shutil
import signal
import time

import pytest

from cua_bench.logs import LogReader, LogWriter
from cua_bench.policies.pixel import PixelConfig, load_checkpoint
from cua_bench.pretrain import load_demonstrations, pretrain

import rolloutproc as rp
from conftest import run_cli
from logfixtures import episode

SMALL = ["--width", "640", "--height", "400", "--max-steps", "10"]


@pytest.fixture(scope="module")
def demos(tmp_path_factory, catalog):
    from cua_bench.splits import build_splits

    root = tmp_path_factory.mktemp("pretrain")
    build_splits(root / "tasks", catalog, apps=["calculator"])
    res = run_cli(
        "rollout", "--tasks", str(root / "tasks"), "--split", "rl_train", "--os", "macos",
        "--policy", "oracle", *SMALL, "--out", str(root / "logs"),
    )  # fmt: skip
    assert res.returncode == 0, res.stderr
    # three episodes of calibration tasks in the same log: they must never be cloned
    task = LogReader(root / "logs").episodes()[0].task.model_copy(update={"split": "calibration"})
    with LogWriter(root / "logs") as w:
        for i in range(3):
            ep, steps = episode(100 + i, n_steps=2)
            w.write_episode(ep.model_copy(update={"task": task}), steps)
    return root / "logs"


def test_only_successful_rl_train_steps_are_cloned_and_other_splits_are_counted(demos):
    d = load_demonstrations(demos, PixelConfig())
    assert d.refused_by_split == {"calibration": 3}
    assert d.episodes == 20 and d.unsuccessful == 0  # 20 rl_train tasks on macOS
    # typing a computed expression ("38.5*24=") copies no span of the instruction
    assert 0 < d.inexpressible_steps < d.budget.shape[0] / 4
    assert d.screens.shape[1:] == (3, 100, 160) and d.screens.dtype.is_floating_point is False
    kinds = {PixelConfig().kinds[k] for k in d.actions["kind"].tolist()}
    assert {"click", "finished"} <= kinds
    assert d.budget.max().item() == 1.0 and d.budget.min().item() > 0


def test_cloning_fits_the_demonstrations(demos, tmp_path):
    a = pretrain(demos, tmp_path / "a", epochs=10, seed=5)
    assert a.losses[-1] < a.losses[0] / 3, a.losses
    kinds = a.demonstrations.actions["kind"]
    majority = kinds.bincount().max().item() / len(kinds)  # always the commonest kind
    assert a.kind_accuracy > majority + 0.05, (a.kind_accuracy, majority)
    _model, meta, _ = load_checkpoint(tmp_path / "a")
    assert meta["refused_by_split"] == {"calibration": 3} and meta["steps"] == a.steps


def test_the_same_logs_and_seed_give_the_same_weights(demos, tmp_path):
    pretrain(demos, tmp_path / "a", epochs=2, seed=5)
    pretrain(demos, tmp_path / "b", epochs=2, seed=5)
    pretrain(demos, tmp_path / "c", epochs=2, seed=6)
    weights = [(tmp_path / d / "model.safetensors").read_bytes() for d in "abc"]
    assert weights[0] == weights[1] != weights[2]


def test_cli_end_to_end_and_its_refusals(demos, tmp_path):
    out = tmp_path / "ckpt"
    res = run_cli("pretrain", "--logs", str(demos), "--out", str(out), "--epochs", "2")
    assert res.returncode == 0, res.stderr
    assert (
        "20 rl_train episode(s)" in res.stdout and "refused by split: calibration 3" in res.stdout
    )
    again = run_cli("pretrain", "--logs", str(demos), "--out", str(out), "--epochs", "1")
    assert again.returncode == 2 and "already exists" in again.stderr
    coarse = tmp_path / "coarse"
    res = run_cli("pretrain", "--logs", str(demos), "--out", str(coarse), "--epochs", "1",
                  "--grid", "32x20")  # fmt: skip
    assert res.returncode == 0, res.stderr
    config = load_checkpoint(coarse)[0].config
    assert (config.grid_x, config.grid_y) == (32, 20)
    bad = run_cli("pretrain", "--logs", str(demos), "--out", str(tmp_path / "y"), "--grid", "32")
    assert bad.returncode == 2 and "COLUMNSxROWS" in bad.stderr
    only_calibration = tmp_path / "calib-logs"
    task = LogReader(demos).episodes()[0].task.model_copy(update={"split": "calibration"})
    with LogWriter(only_calibration) as w:
        ep, steps = episode(1, n_steps=2)
        w.write_episode(ep.model_copy(update={"task": task}), steps)
    res = run_cli("pretrain", "--logs", str(only_calibration), "--out", str(tmp_path / "x"))
    assert res.returncode == 2
    assert "no successful rl_train step to clone" in res.stderr and "calibration 1" in res.stderr
    assert not (tmp_path / "x").exists()


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGKILL])
def test_an_interrupted_pretrain_writes_no_checkpoint_and_a_rerun_succeeds(demos, tmp_path, sig):
    out = tmp_path / "ckpt"
    proc = rp.start("pretrain", "--logs", str(demos), "--out", str(out), "--epochs", "500")
    try:
        time.sleep(6)  # past start-up and loading, into the epochs
        assert proc.poll() is None, proc.communicate()
        os.killpg(proc.pid, sig)
        code, _, err = rp.finish(proc)
    finally:
        rp.kill_all(proc.pid)
    if sig == signal.SIGINT:
        assert code == 130 and err.strip().splitlines()[-1] == "error: interrupted", err
    else:
        assert code == -signal.SIGKILL
    assert list(tmp_path.iterdir()) == []
    rerun = run_cli("pretrain", "--logs", str(demos), "--out", str(out), "--epochs", "1")
    assert rerun.returncode == 0, rerun.stderr
    assert [p.name for p in tmp_path.iterdir()] == ["ckpt"]


def test_a_damaged_step_screenshot_is_named(demos, tmp_path):
    from cua_bench.schema import Action, Step

    logs = tmp_path / "logs"
    shutil.copytree(demos, logs)
    ep = next(e for e in LogReader(logs).episodes() if e.task.split == "rl_train")
    ep = ep.model_copy(update={"episode_id": ep.episode_id + "-damaged", "num_steps": 1})
    with LogWriter(logs) as w:
        bad = Step(
            episode_id=ep.episode_id,
            index=0,
            screenshot=b"\x89PNG\r\n\x1a\n garbage",
            action=Action(kind="finished"),
        )
        w.write_episode(ep, [bad])
    res = run_cli("pretrain", "--logs", str(logs), "--out", str(tmp_path / "x"))
    assert res.returncode == 2
    assert f"episode {ep.episode_id}, step 0: unreadable step" in res.stderr
    assert "Traceback" not in res.stderr and not (tmp_path / "x").exists()
