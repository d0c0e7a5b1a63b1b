"""build-splits output: Hub layout, load_dataset, identical bytes, atomic writes, the card."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import datasets
import pyarrow.parquet as pq
import pytest
import yaml

from cua_bench.errors import CuaBenchError
from cua_bench.schema import SCHEMA_VERSION, VERSION_KEY
from cua_bench.splits import build_splits

APPS = ["text_editor", "calculator"]


def digest(root: Path) -> dict[str, str]:
    return {
        p.relative_to(root).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(root.rglob("*"))
        if p.is_file()
    }


@pytest.fixture(scope="module")
def built(tmp_path_factory, catalog):
    out = tmp_path_factory.mktemp("build") / "tasks"
    build_splits(out, catalog, seed=0, apps=APPS)
    return out


def test_hub_layout_and_load_dataset(built):
    assert sorted(p.name for p in (built / "data").iterdir()) == [
        "calibration-00000-of-00001.parquet",
        "rl_test-00000-of-00001.parquet",
        "rl_train-00000-of-00001.parquet",
    ]
    ds = datasets.load_dataset(str(built))
    assert set(ds) == {"rl_train", "rl_test", "calibration"}
    assert all(ds[s].num_rows == 2 * 3 * 20 for s in ds)
    assert {r["split"] for r in ds["calibration"]} == {"calibration"}
    row = ds["rl_train"][0]
    assert json.loads(row["checker"])["kind"]
    assignment = datasets.load_dataset(str(built), "split_assignment")["train"]
    assert {r["task_id"]: r["split"] for r in assignment} == {
        r["task_id"]: r["split"] for s in ds for r in ds[s]
    }


def test_files_carry_the_schema_version(built):
    meta = pq.read_schema(built / "data" / "rl_train-00000-of-00001.parquet").metadata
    assert meta[VERSION_KEY] == str(SCHEMA_VERSION).encode()


def test_same_seed_same_bytes_other_seed_other_splits(tmp_path, catalog, built):
    again = tmp_path / "again"
    build_splits(again, catalog, seed=0, apps=APPS)
    assert digest(again) == digest(built)
    other = tmp_path / "other"
    build_splits(other, catalog, seed=1, apps=APPS)
    assert (
        digest(other)["data/rl_train-00000-of-00001.parquet"]
        != digest(built)["data/rl_train-00000-of-00001.parquet"]
    )


def test_os_filter_keeps_the_same_assignment(tmp_path, catalog, built):
    mac = tmp_path / "mac"
    build_splits(mac, catalog, seed=0, apps=APPS, oses=["macos"])
    full = {
        r["task_id"]: r["split"]
        for r in pq.read_table(built / "metadata" / "split_assignment.parquet").to_pylist()
    }
    part = {
        r["task_id"]: r["split"]
        for r in pq.read_table(mac / "metadata" / "split_assignment.parquet").to_pylist()
    }
    assert part and all(k.startswith("macos.") for k in part)
    assert part == {k: v for k, v in full.items() if k.startswith("macos.")}


def test_card_has_configs_counts_and_the_authors_names(built):
    text = (built / "README.md").read_text()
    header = yaml.safe_load(text.split("---")[1])
    assert header["configs"][0]["config_name"] == "default"
    assert {d["split"] for d in header["configs"][0]["data_files"]} == {
        "rl_train",
        "rl_test",
        "calibration",
    }
    infos = {i["config_name"]: i for i in header["dataset_info"]}
    assert {s["name"]: s["num_examples"] for s in infos["default"]["splits"]} == {
        "rl_train": 120,
        "rl_test": 120,
        "calibration": 120,
    }
    assert "| `calibration` | 120 | `evaluation` |" in text
    assert "| `rl_train` | 120 | `learning` |" in text
    assert "| macos | 40 | 40 | 40 | 120 |" in text
    info = json.loads((built / "build_info.json").read_text())
    assert (
        info["seed"] == 0
        and info["schema_version"] == SCHEMA_VERSION
        and len(info["catalog_sha256"]) == 64
    )


def test_existing_output_needs_overwrite(tmp_path, catalog):
    out = tmp_path / "o"
    build_splits(out, catalog, apps=["notes"])
    with pytest.raises(CuaBenchError, match="already exists; pass --overwrite"):
        build_splits(out, catalog, apps=["notes"])
    (out / "stale.txt").write_text("old")
    build_splits(out, catalog, apps=["notes"], overwrite=True)
    assert not (out / "stale.txt").exists()


def test_failure_mid_write_leaves_old_output_and_no_temp(tmp_path, catalog, monkeypatch):
    out = tmp_path / "o"
    build_splits(out, catalog, apps=["notes"])
    before = digest(out)

    def boom(*_a, **_k):
        raise RuntimeError("disk full")

    monkeypatch.setattr("cua_bench.splits.build.render_task_card", boom)
    with pytest.raises(RuntimeError):
        build_splits(out, catalog, apps=["notes", "calendar"], overwrite=True)
    assert digest(out) == before
    assert [p.name for p in tmp_path.iterdir()] == ["o"]


def test_two_builds_to_one_out_at_once_never_replace_each_other(tmp_path):
    """The landed build checked --out only on entry: both exited 0, the second silently
    replaced the first."""
    import subprocess

    from rolloutproc import cli_command

    out = tmp_path / "tasks"
    args = [*cli_command(), "build-splits", "--out", str(out), "--apps", "notes", "--os", "linux"]
    procs = [subprocess.Popen(args, stderr=subprocess.PIPE, text=True) for _ in range(2)]
    results = [(p.wait(timeout=120), p.stderr.read()) for p in procs]
    assert sorted(code for code, _ in results) == [0, 2], results
    loser = next(err for code, err in results if code == 2)
    assert "already exists" in loser or "appeared while this command ran" in loser
    assert datasets.load_dataset(str(out))["calibration"].num_rows == 20
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]


@pytest.mark.parametrize("signum", ["SIGINT", "SIGKILL"])
def test_an_interrupted_build_leaves_no_output_and_a_rerun_succeeds(tmp_path, signum):
    import signal
    import subprocess
    import time

    from rolloutproc import cli_command

    out = tmp_path / "tasks"
    args = [*cli_command(), "build-splits", "--out", str(out)]
    proc = subprocess.Popen(args, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not any(p.name.startswith(".tasks.") for p in tmp_path.iterdir()):
        assert proc.poll() is None and time.monotonic() < deadline, proc.stderr.read()
        time.sleep(0.02)  # the build is writing its temporary directory now
    proc.send_signal(getattr(signal, signum))
    code = proc.wait(timeout=60)
    if signum == "SIGINT":
        assert code == 130 and proc.stderr.read().strip().splitlines()[-1] == "error: interrupted"
        assert list(tmp_path.iterdir()) == []  # its temporary directory removed too
    else:
        assert code == -9 and not out.exists()  # never a half-written --out
    rerun = subprocess.run([*args, "--apps", "notes"], capture_output=True, text=True)
    assert rerun.returncode == 0, rerun.stderr
    assert datasets.load_dataset(str(out))["calibration"].num_rows == 60
    assert [p.name for p in tmp_path.iterdir()] == ["tasks"]  # a killed run's temporary too
