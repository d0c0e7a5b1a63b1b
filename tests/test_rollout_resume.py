"""Runs fixed by their manifest: deterministic, unique episode ids; --resume refuses
another configuration and names the difference; error episodes re-run on request; logs
from before manifests resume; every user mistake is one line and exit 2."""

from __future__ import annotations

import hashlib
import json
import re
import shutil
from pathlib import Path

import pytest

from cua_bench.errors import CuaBenchError
from cua_bench.logs import LogReader
from cua_bench.rollout import RolloutConfig, make_manifest, read_manifest, run_rollout
from cua_bench.splits import build_splits
from cua_bench.tasks import generate_tasks

from conftest import run_cli

LEGACY = Path(__file__).parent / "fixtures" / "legacy_log_v1"
SMALL = {"width": 640, "height": 400}


@pytest.fixture(scope="module")
def editor_tasks(catalog):
    return [t for t in generate_tasks(catalog, apps=["text_editor"]) if t.os == "linux"][:3]


def config(out: Path, **kw) -> RolloutConfig:
    return RolloutConfig(out=str(out), env_kwargs=dict(SMALL), **{"max_steps": 15, **kw})


def test_episode_ids_are_the_run_id_and_deterministic(tmp_path, editor_tasks):
    a = run_rollout(editor_tasks, config(tmp_path / "a"), seed=3)
    b = run_rollout(editor_tasks, config(tmp_path / "b"), seed=3)
    c = run_rollout(editor_tasks, config(tmp_path / "c"), seed=4)
    ids_a, ids_b = (LogReader(tmp_path / d).episode_ids() for d in "ab")
    assert ids_a == ids_b and a.run_id == b.run_id != c.run_id
    assert all(re.fullmatch(rf"{a.run_id}/linux\.text_editor\.[^/]+#0", i) for i in ids_a)
    body = json.loads((tmp_path / "a" / "manifest.json").read_text())
    canonical = json.dumps(body["manifest"], sort_keys=True, separators=(",", ":"))
    assert body["run_id"] == a.run_id == hashlib.sha256(canonical.encode()).hexdigest()[:12]
    assert {e.run_id for e in LogReader(tmp_path / "a").episodes()} == {a.run_id}
    manifest = make_manifest(config(tmp_path / "x"), 3)
    assert manifest.episode_id("t", 2, update=7) == f"{a.run_id}/u7/t#2"


@pytest.mark.parametrize(
    ("change", "named"),
    [
        ({"seed": 1}, "seed 0 -> 1"),
        ({"epsilon": 0.3}, 'policy_config {"epsilon": 0.0} -> {"epsilon": 0.3}'),
        ({"policy": "random"}, 'policy "oracle" -> "random"'),
        ({"max_steps": 9}, "max_steps 15 -> 9"),
        ({"width": 800}, "env_config"),
    ],
)
def test_resume_refuses_another_configuration_and_names_it(tmp_path, editor_tasks, change, named):
    """The landed --resume mixed runs; with another --seed it ran nothing."""
    out = tmp_path / "logs"
    run_rollout(editor_tasks[:1], config(out))
    kw = {k: v for k, v in change.items() if k in ("epsilon", "policy", "max_steps")}
    cfg = config(out, **kw)
    if "width" in change:
        cfg = RolloutConfig(out=str(out), env_kwargs={**SMALL, "width": 800}, max_steps=15)
    with pytest.raises(CuaBenchError, match=re.escape(named)):
        run_rollout(editor_tasks, cfg, resume=True, seed=change.get("seed", 0))
    assert len(LogReader(out).episode_ids()) == 1


def test_resume_adds_episodes_and_retries_errors_on_request(tmp_path, editor_tasks):
    out = tmp_path / "logs"
    good = editor_tasks[0]
    broken = good.model_copy(
        update={"setup": [{"op": "state", "path": "text_editor.documents.first", "value": 1}]}
    )
    first = run_rollout([broken, *editor_tasks[1:]], config(out))
    assert first.totals.errors == 1 and first.totals.episodes == 3
    again = run_rollout(editor_tasks, config(out), resume=True)
    assert again.episodes == [] and again.skipped == 3  # an error episode counts as done
    with pytest.raises(CuaBenchError, match="needs --resume"):
        run_rollout(editor_tasks, config(out), retry_errors=True)
    retried = run_rollout(editor_tasks, config(out), resume=True, retry_errors=True)
    assert [e.episode_id.split("/")[1] for e in retried.episodes] == [f"{good.task_id}#0"]
    assert retried.totals.errors == 0 and retried.totals.successes == 3  # the whole run
    more = run_rollout(editor_tasks, config(out), resume=True, episodes_per_task=2)
    assert len(more.episodes) == 3 and more.totals.episodes == 6


@pytest.mark.filterwarnings("ignore::cua_bench.logs.UnverifiedLogWarning")
def test_a_log_from_before_manifests_resumes_with_its_old_ids(tmp_path):
    root = shutil.copytree(LEGACY, tmp_path / "legacy")
    reader = LogReader(root)
    before = reader.episode_ids()
    tasks = [e.task for e in reader.episodes()]
    cfg = RolloutConfig(out=str(root), env_kwargs=dict(SMALL), epsilon=0.3, max_steps=2)
    result = run_rollout(tasks, cfg, resume=True, episodes_per_task=2)
    assert result.skipped == 3 and len(result.episodes) == 3
    assert any("written before run manifests" in n for n in result.notices)
    assert any("carry no checksums" in n for n in result.notices)
    ids = LogReader(root).episode_ids()
    assert ids[:3] == before and ids[3:] == [f"{t.task_id}#1" for t in tasks]
    assert read_manifest(root).legacy_episode_ids
    assert LogReader(root).summaries().column("verdicts").to_pylist()[0][0]["verdict"] == "yes"
    with pytest.raises(CuaBenchError, match="seed 0 -> 5"):
        run_rollout(tasks, cfg, resume=True, seed=5)


@pytest.fixture(scope="module")
def task_dir(tmp_path_factory, catalog):
    out = tmp_path_factory.mktemp("tasks") / "tasks"
    build_splits(out, catalog, apps=["text_editor", "calculator", "terminal"])
    return out


def one_line(res) -> str:
    assert res.returncode == 2, (res.returncode, res.stderr)
    assert "Traceback" not in res.stderr
    lines = [ln for ln in res.stderr.splitlines() if ln.startswith("error:")]
    assert len(lines) == 1, res.stderr
    return lines[0]


def test_cli_mistakes_are_one_line_naming_the_mistake(tmp_path, task_dir):
    base = ["rollout", "--tasks", str(task_dir), "--os", "linux", "--limit", "1"]
    line = one_line(run_cli(*base, "--apps", "termnal", "--out", str(tmp_path / "a")))
    assert "'termnal'" in line and "did you mean terminal" in line
    line = one_line(run_cli(*base, "--apps", "terminal", "--out", str(tmp_path / "a")))
    assert "supports none of the apps asked for (terminal)" in line and "text_editor" in line
    line = one_line(run_cli(*base, "--env", "simm", "--out", str(tmp_path / "a")))
    assert "unknown environment 'simm'; choose from sim (cua-bench/sim-v0)" in line
    (tmp_path / "file").write_text("x")
    line = one_line(run_cli(*base, "--apps", "calculator", "--out", str(tmp_path / "file")))
    assert "is a file" in line
    line = one_line(run_cli(*base, "--apps", "calculator", "--out", ".", cwd=tmp_path))
    assert "holds no cua-bench log" in line
    line = one_line(
        run_cli(*base, "--apps", "calculator", "--ray", "auto", "--out", str(tmp_path / "r"))
    )
    assert "cannot connect to a Ray cluster" in line and not (tmp_path / "r").exists()
    res = run_cli(*base, "--apps", "calculator", "--width", "100", "--out", str(tmp_path / "w"))
    assert res.returncode == 2 and "--width" in res.stderr


def test_cli_accepts_the_gymnasium_id_of_the_environment(tmp_path, task_dir):
    out = tmp_path / "logs"
    res = run_cli(
        "rollout", "--tasks", str(task_dir), "--env", "cua-bench/sim-v0", "--apps",
        "calculator", "--os", "linux", "--limit", "1", "--width", "640", "--height", "400",
        "--out", str(out),
    )  # fmt: skip
    assert res.returncode == 0, res.stderr
    assert read_manifest(out).env == "sim" and "1 episode(s) logged" in res.stdout


def test_resume_sets_a_damaged_shard_aside_and_runs_its_lost_episodes_again(tmp_path, editor_tasks):
    """The landed resume kept a damaged partial shard's prefix, deleted the rest and left
    episodes with num_steps > 0 and no steps, never re-run."""
    out = tmp_path / "logs"
    run_rollout(editor_tasks, config(out))
    shard = next((out / "steps").glob("*.arrow"))
    partial = shard.with_name(shard.name + ".partial")
    shard.rename(partial)  # as a killed writer leaves it
    data = bytearray(partial.read_bytes())
    # Batch bodies are zstd-compressed, their checksums are not: damage the second
    # batch's (the second episode's steps) checksum of its episode_id column
    key = b'"episode_id": "'
    at = data.index(key, data.index(key) + 1) + len(key)
    data[at : at + 8] = bytes(b ^ 0x5A for b in data[at : at + 8])  # 8 corrupted bytes
    partial.write_bytes(bytes(data))
    result = run_rollout(editor_tasks, config(out), resume=True)
    assert [e.episode_id.split("/")[1] for e in result.episodes] == [f"{editor_tasks[1].task_id}#0"]
    assert any("set aside damaged shard" in n for n in result.notices)
    assert (out / "damaged" / "steps" / partial.name).stat().st_size == len(data)
    reader = LogReader(out)
    episodes = reader.episodes_table(["episode_id", "num_steps"])
    steps = reader.steps_table(["episode_id"])
    assert steps.num_rows == sum(episodes.column("num_steps").to_pylist()) > 0
