"""The real CLI in a subprocess, on a tiny budget."""

from __future__ import annotations

import json

import datasets
import pytest

from conftest import run_cli

COMMANDS = [
    ["build-splits"],
    ["import"],
    ["tasks"],
    ["tasks", "list"],
    ["tasks", "show"],
    ["tasks", "validate"],
]


@pytest.mark.parametrize("command", COMMANDS)
def test_every_command_has_help_with_an_example(command):
    result = run_cli(*command, "--help")
    assert result.returncode == 0, result.stderr
    assert "Example" in result.stdout and "cua-bench" in result.stdout


def test_build_splits_end_to_end(tmp_path):
    out = tmp_path / "tasks"
    result = run_cli(
        "build-splits",
        "--out",
        str(out),
        "--apps",
        "text_editor,calculator",
        "--os",
        "linux,windows",
        "--seed",
        "2",
    )
    assert result.returncode == 0, result.stderr
    assert "wrote 240 tasks (rl_train: 80, rl_test: 80, calibration: 80)" in result.stdout
    ds = datasets.load_dataset(str(out))
    assert {r["os"] for s in ds for r in ds[s]} == {"linux", "windows"}
    again = run_cli("build-splits", "--out", str(out), "--apps", "text_editor")
    assert again.returncode == 2 and "already exists; pass --overwrite" in again.stderr
    # the taken --out is refused before anything is read or generated: a catalog that
    # does not exist is never reached
    early = run_cli("build-splits", "--out", str(out), "--catalog", str(tmp_path / "none"))
    assert early.returncode == 2 and "already exists; pass --overwrite" in early.stderr


def test_bad_usage_exits_2_with_one_line(tmp_path):
    result = run_cli("build-splits", "--out", str(tmp_path / "o"), "--os", "beos")
    assert result.returncode == 2 and "unknown OS beos" in result.stderr
    result = run_cli("build-splits")
    assert result.returncode == 2 and "Missing option '--out'" in result.stderr
    result = run_cli("tasks", "show", "linux.text_editor.nope.0000000000")
    assert (
        result.returncode == 2
        and result.stderr.startswith("error: no task")
        and result.stderr.count("\n") == 1
    )


def test_tasks_list_show_validate():
    listed = run_cli("tasks", "list", "--json")
    apps = [json.loads(line) for line in listed.stdout.splitlines()]
    assert listed.returncode == 0 and len(apps) == 42 and all(a["templates"] >= 15 for a in apps)
    tasks = run_cli("tasks", "list", "text_editor", "--os", "macos", "--json")
    rows = [json.loads(line) for line in tasks.stdout.splitlines()]
    assert len(rows) == 60 and {r["app_name"] for r in rows} == {"TextEdit"}
    shown = run_cli("tasks", "show", rows[0]["task_id"])
    assert json.loads(shown.stdout)["instruction"] == rows[0]["instruction"]
    siblings = run_cli("tasks", "show", rows[0]["logical_task_id"])
    assert siblings.returncode == 0 and siblings.stdout.count('"task_id"') == 3
    app = run_cli("tasks", "show", "text_editor")
    assert "TextEdit / Notepad / GNOME Text Editor" in app.stdout
    valid = run_cli("tasks", "validate", "--apps", "text_editor")
    assert valid.returncode == 0 and "catalog OK" in valid.stdout
