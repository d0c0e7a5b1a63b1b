"""`finetune --ray`: environment slots on Ray actors give the run an in-process pool
gives (the policy never leaves the learner, so the weights are the same), and an actor
killed with SIGKILL stops the run naming it."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

import pytest
import torch
from safetensors.torch import load_file

from cua_bench.finetune import SlotSpec
from cua_bench.rollout import WorkerFailed

import rolloutproc as rp
from conftest import run_cli
from test_finetune import tasks_dir, tiny  # noqa: F401 (the module's fixture)

pytest.importorskip("ray")
pytestmark = pytest.mark.xdist_group("ray")  # one local Ray at a time on a small machine


def test_a_run_on_ray_actors_equals_the_in_process_run(tasks_dir, tmp_path):  # noqa: F811
    runs = {}
    for name, extra in {"local": [], "ray": ["--ray", "local", "--workers", "2"]}.items():
        out = tmp_path / name
        res = run_cli(*tiny(tasks_dir, out, "--updates", "2", *extra))
        assert res.returncode == 0, res.stderr
        runs[name] = load_file(
            str(out / "checkpoints" / "u000002" / "policy" / "model.safetensors")
        )
    a, b = runs["local"], runs["ray"]
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


def test_no_ray_cluster_is_one_line_and_writes_no_run(tasks_dir, tmp_path):  # noqa: F811
    res = run_cli(*tiny(tasks_dir, tmp_path / "run", "--updates", "1", "--ray", "auto"))
    assert res.returncode == 2 and "cannot connect to a Ray cluster" in res.stderr
    assert "Traceback" not in res.stderr and not (tmp_path / "run").exists()


def test_an_actor_killed_with_sigkill_is_named(tasks_dir):  # noqa: F811
    from cua_bench.finetune.raypool import RayPool
    from cua_bench.splits import read_tasks

    task = read_tasks(tasks_dir, "rl_train")[0]
    spec = SlotSpec("sim", {"width": 640, "height": 400}, (160, 100))
    pool = RayPool(spec, 4, 2, "local", timeout=60)
    try:
        replies = pool.run({i: ("reset", task.model_dump(), i, 3) for i in range(4)})
        assert all(r.screen.shape == (100, 160, 3) for r in replies.values())
        os.kill(pool.pids[1], signal.SIGKILL)
        with pytest.raises(WorkerFailed, match=r"environment actor 1 \(pid \d+\) died"):
            pool.run({i: ("reset", task.model_dump(), i, 3) for i in range(4)})
    finally:
        pool.close()
    assert not pool.actors and not pool.started_here


def session_processes(sid: int) -> list[int]:
    """Processes still in session ``sid`` (the CLI's own, from ``rp.start``)."""
    out = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                stat = Path(f"/proc/{entry}/stat").read_text().rsplit(")", 1)[1].split()
            except OSError:
                continue
            if int(stat[3]) == sid and stat[0] != "Z":
                out.append(int(entry))
    return out


def test_ctrl_c_stops_a_ray_run_and_leaves_no_process(tasks_dir, tmp_path):  # noqa: F811
    out = tmp_path / "run"
    proc = rp.start(*tiny(tasks_dir, out, "--updates", "50", "--ray", "local", "--workers", "2"))
    rp.wait_for(proc, out / "metrics.jsonl")
    os.killpg(proc.pid, signal.SIGINT)
    _out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "continue with --resume" in err and "Traceback" not in err
    deadline = time.monotonic() + 30
    while (left := session_processes(proc.pid)) and time.monotonic() < deadline:
        time.sleep(0.2)
    assert not left, left
