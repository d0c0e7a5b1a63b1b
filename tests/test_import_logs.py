"""`cua-bench import-logs --format session-log`: the paper authors' UI-TARS run folders
(tests/fixtures/session_log: two sessions exactly as their agent_core.py writes them)
into trajectory logs; the real CLI in a subprocess for the main path, click's runner
in-process for the refusals (exit 2 naming the file, nothing left at --out)."""

from __future__ import annotations

import io
import json
import shutil
from collections.abc import Callable
from pathlib import Path

import pytest
from click.testing import CliRunner
from PIL import Image

from cua_bench.cli.main import main
from cua_bench.importers import session_log
from cua_bench.logs import LogReader
from cua_bench.rollout.manifest import read_manifest

from conftest import run_cli

FIXTURE = Path(__file__).parent / "fixtures" / "session_log"
NIGHT_SHIFT = "2025-06-01_10-00-00"  # 3 steps, ends FINISHED
SAFARI = "2025-06-01_10-05-00"  # 3 steps, the last reply has no action


def sessions(tmp_path: Path) -> Path:
    return Path(shutil.copytree(FIXTURE, tmp_path / "sessions"))


def args(src: Path, out: Path, *extra: str) -> list[str]:
    return ["import-logs", "--format", "session-log", str(src), "--out", str(out), *extra]


def invoke(*argv: str):
    return CliRunner().invoke(main, list(argv))


def pixels(png: bytes | Path) -> tuple[tuple[int, int], bytes]:
    with Image.open(io.BytesIO(png) if isinstance(png, bytes) else png) as img:
        rgb = img.convert("RGB")
        return rgb.size, rgb.tobytes()


def test_two_sessions_import_read_back_and_take_labels(tmp_path):
    src = sessions(tmp_path)
    out = tmp_path / "logs"
    run = run_cli(*args(src, out, "--os", "macos", "--app", "System Settings"))
    assert run.returncode == 0, run.stderr
    assert "wrote 2 episode(s) (1 finished, 1 truncated) with 6 step(s)" in run.stdout

    reader = LogReader(out)
    episodes = sorted(reader.episodes(), key=lambda e: e.env_config["source_dir"])
    run_id = read_manifest(out).run_id
    assert [e.env_config for e in episodes] == [
        {"final_frame": "before_last_action", "source_dir": NIGHT_SHIFT},
        {"final_frame": "before_last_action", "source_dir": SAFARI},
    ]
    assert [e.outcome for e in episodes] == ["finished", "truncated"]
    for ep, name in zip(episodes, (NIGHT_SHIFT, SAFARI), strict=True):
        task = ep.task
        assert ep.episode_id == f"{run_id}/{task.task_id}#0" and ep.run_id == run_id
        assert task.task_id.startswith("session-log.macos.system_settings.")
        assert task.logical_task_id.startswith("session-log.system_settings.")
        assert (task.source, task.split, task.license, task.app_name, task.category) == (
            "session-log",
            "calibration",
            "unknown",
            "System Settings",
            "system",
        )
        assert (ep.env_id, ep.policy_id, ep.success, ep.num_steps) == (
            "session-log",
            "session-log",
            None,
            3,
        )
        assert pixels(ep.final_screenshot) == pixels(src / name / "step_002.png")
    assert episodes[0].task.instruction == "Open System Settings and enable Night Shift."

    shot = reader.steps(episodes[0].episode_id)
    assert [(s.action.kind, s.action.x, s.action.y) for s in shot] == [
        ("click", 30.0, 20.0),
        ("double_click", 12.0, 30.0),
        ("finished", None, None),
    ]
    assert shot[0].screenshot == (src / NIGHT_SHIFT / "step_000.png").read_bytes()
    assert shot[0].thought == "I need to open System Settings from the Dock."
    assert shot[0].raw_output.endswith("click(start_box='<|box_start|>(30,20)<|box_end|>')")
    assert shot[2].action.text == "Night Shift is on"
    safari = reader.steps(episodes[1].episode_id)
    assert [s.action.kind for s in safari] == ["hotkey", "type", "noop"]
    assert safari[0].action.keys == ["cmd", "t"] and safari[1].action.text == "apple.com\n"
    assert safari[2].parse_error and safari[2].thought is None
    assert [s.parse_error for s in safari[:2]] == [None, None]

    # the same folders and options give the same ids; other options give other ids
    again = invoke(*args(src, tmp_path / "again", "--os", "macos", "--app", "System Settings"))
    assert again.exit_code == 0, again.output
    assert LogReader(tmp_path / "again").episode_ids() == reader.episode_ids()
    other = invoke(*args(src, tmp_path / "other", "--os", "linux"))
    assert other.exit_code == 0, other.output
    assert set(LogReader(tmp_path / "other").episode_ids()).isdisjoint(reader.episode_ids())

    labels = tmp_path / "labels.csv"
    ids = [e.episode_id for e in episodes]
    labels.write_text(
        f"episode_id,done,labeller,basis,note\n{ids[0]},1,alice,trajectory,\n"
        f"{ids[1]},0,alice,final_only,\n"
    )
    labelled = run_cli("label", "import", "--logs", str(out), "--csv", str(labels))
    assert labelled.returncode == 0, labelled.stderr
    assert {(lab.episode_id, lab.done) for lab in LogReader(out).labels()} == {
        (ids[0], True),
        (ids[1], False),
    }


def test_one_session_folder_with_a_jpeg_relative_to_it(tmp_path):
    folder = tmp_path / "run"
    folder.mkdir()
    Image.new("RGB", (64, 40), (200, 30, 30)).save(folder / "step_000.jpg", "JPEG")
    log = {
        "task": "Open Notes",
        "steps": [
            {
                "step": 0,
                "screenshot_path": "step_000.jpg",
                "model_reply": "Thought: Done.\nAction: finished(content='ok')",
                "thought": "Done.",
                "parsed_action": {"type": "finished", "content": "ok"},
                "status_after_action": "FINISHED",
            }
        ],
    }
    (folder / "session_log.json").write_text(json.dumps(log, indent=2))
    result = invoke(*args(folder, tmp_path / "logs", "--os", "macos", "--split", "rl_test"))
    assert result.exit_code == 0, result.output
    (episode,) = LogReader(tmp_path / "logs").episodes()
    assert episode.final_screenshot.startswith(b"\x89PNG")
    assert pixels(episode.final_screenshot) == pixels(folder / "step_000.jpg")
    assert (episode.task.app, episode.task.split, episode.env_config["source_dir"]) == (
        "unknown",
        "rl_test",
        "run",
    )


def _edit_log(src: Path, edit: Callable[[dict], None]) -> None:
    path = src / NIGHT_SHIFT / "session_log.json"
    data = json.loads(path.read_text())
    edit(data)
    path.write_text(json.dumps(data, indent=2))


def _set_path(value: str) -> Callable[[Path], None]:
    def breaks(src: Path) -> None:
        Image.new("RGB", (8, 8)).save(src / "secret.png")  # a real image outside the session
        _edit_log(src, lambda d: d["steps"][1].__setitem__("screenshot_path", value))

    return breaks


def _symlink_out(src: Path) -> None:
    Image.new("RGB", (8, 8)).save(src / "secret.png")
    shot = src / NIGHT_SHIFT / "step_001.png"
    shot.unlink()
    shot.symlink_to(src / "secret.png")


BREAKS: dict[str, tuple[Callable[[Path], None], str]] = {
    "missing log": (
        lambda s: (s / NIGHT_SHIFT / "session_log.json").unlink(),
        f"{NIGHT_SHIFT}/session_log.json: session_log.json not found",
    ),
    "invalid json": (
        lambda s: (s / NIGHT_SHIFT / "session_log.json").write_text('{\n  "task": '),
        f"{NIGHT_SHIFT}/session_log.json: invalid JSON: Expecting value (line 2",
    ),
    "missing screenshot": (
        lambda s: (s / NIGHT_SHIFT / "step_001.png").unlink(),
        f"{NIGHT_SHIFT}/step_001.png not found",
    ),
    "dotdot": (_set_path("../secret.png"), "step 1: screenshot_path '../secret.png' is outside"),
    "absolute": (_set_path("/etc/passwd"), "screenshot_path '/etc/passwd' is outside"),
    "symlink": (
        _symlink_out,
        "screenshot_path 'sessions/2025-06-01_10-00-00/step_001.png' is outside",
    ),
    "not an image": (
        lambda s: (s / NIGHT_SHIFT / "step_001.png").write_bytes(b"not a png"),
        f"{NIGHT_SHIFT}/step_001.png, step 1: not an image PIL can open",
    ),
    "no steps": (
        lambda s: _edit_log(s, lambda d: d.__setitem__("steps", [])),
        "session_log.json: no steps",
    ),
}


@pytest.mark.parametrize("case", list(BREAKS))
def test_refusals_exit_2_name_the_file_and_leave_nothing(tmp_path, case):
    src = sessions(tmp_path)
    breaks, message = BREAKS[case]
    breaks(src)
    result = invoke(*args(src, tmp_path / "logs", "--os", "macos"))
    assert result.exit_code == 2, result.output
    assert result.output.startswith("error: ") and message in result.output, result.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sessions"]  # no --out, no temp dir


def test_skip_bad_leaves_a_bad_session_out_with_a_warning(tmp_path):
    src = sessions(tmp_path)
    (src / NIGHT_SHIFT / "session_log.json").unlink()
    result = invoke(*args(src, tmp_path / "logs", "--os", "macos", "--skip-bad"))
    assert result.exit_code == 0, result.output
    assert f"warning: skipped {src / NIGHT_SHIFT / 'session_log.json'}" in result.output
    assert "wrote 1 episode(s)" in result.output and "1 bad session(s) skipped" in result.output
    assert [e.env_config["source_dir"] for e in LogReader(tmp_path / "logs").episodes()] == [SAFARI]


def test_size_limits_and_decompression_bombs_are_refused(tmp_path, monkeypatch):
    src = sessions(tmp_path)
    monkeypatch.setattr(session_log, "MAX_IMAGE_SIDE", 32)
    big = invoke(*args(src, tmp_path / "logs", "--os", "macos"))
    assert (
        big.exit_code == 2
        and "step_000.png, step 0: image of 64x40 is over the 32x32" in big.output
    )
    monkeypatch.setattr(session_log, "MAX_IMAGE_SIDE", 8192)
    monkeypatch.setattr(session_log, "MAX_IMAGE_BYTES", 100)
    heavy = invoke(*args(src, tmp_path / "logs", "--os", "macos"))
    assert heavy.exit_code == 2 and "over the 100 byte limit" in heavy.output
    monkeypatch.setattr(session_log, "MAX_IMAGE_BYTES", 50 * 2**20)
    monkeypatch.setattr(Image, "MAX_IMAGE_PIXELS", 2000)  # 64x40 = 2560: PIL only warns
    bomb = invoke(*args(src, tmp_path / "logs", "--os", "macos"))
    assert bomb.exit_code == 2 and "not an image PIL can open" in bomb.output, bomb.output
    assert sorted(p.name for p in tmp_path.iterdir()) == ["sessions"]


def test_existing_out_is_refused_untouched_and_errors_are_one_line(tmp_path):
    src = sessions(tmp_path)
    out = tmp_path / "logs"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    result = run_cli(*args(src, out, "--os", "macos"))
    assert result.returncode == 2 and result.stderr.count("\n") == 1, result.stderr
    assert result.stderr.startswith("error: ") and "logs: already exists" in result.stderr
    assert sorted(p.name for p in out.iterdir()) == ["keep.txt"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["logs", "sessions"]
    replaced = invoke(*args(src, out, "--os", "macos", "--overwrite"))
    assert replaced.exit_code == 0, replaced.output
    assert len(LogReader(out).episode_ids()) == 2 and not (out / "keep.txt").exists()
