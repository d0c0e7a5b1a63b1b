"""Screenshot formats: lossless, read by plain Pillow through ``datasets.Image``, chosen
per run and kept in its manifest, converted to PNG wherever a person or a model API
sees them; logs written before the choice resume in PNG under their old run id."""

from __future__ import annotations

import io
import shutil
from pathlib import Path

import datasets
import numpy as np
import pytest
from PIL import Image

from cua_bench.envs.sim import SimDesktopEnv
from cua_bench.judges.openai_judge import image_data_url
from cua_bench.logs import LogReader
from cua_bench.rollout import read_manifest
from cua_bench.screenshots import (
    DEFAULT_SCREENSHOT_FORMAT,
    SCREENSHOT_FORMATS,
    decode_screenshot,
    encode_screenshot,
    image_format,
    viewable,
)
from cua_bench.splits import build_splits, read_tasks
from cua_bench.tasks import generate_tasks

from conftest import run_cli

OLD_LOG = Path(__file__).parent / "fixtures" / "log_png_before_formats"
"""A one-episode log written by cua-bench before screenshot formats (PNG frames, a
manifest without the field; calculator, linux, 640x400, 3 steps)."""


@pytest.fixture(scope="module")
def frame(catalog):
    task = next(t for t in generate_tasks(catalog, apps=["reminders"]) if t.os == "macos")
    env = SimDesktopEnv(width=640, height=400)
    obs, _ = env.reset(seed=3, options={"task": task})
    return obs["screenshot"]


@pytest.mark.parametrize("fmt", SCREENSHOT_FORMATS)
def test_every_format_is_lossless_and_read_by_plain_pillow_through_datasets(frame, fmt):
    data = encode_screenshot(frame, fmt)
    assert image_format(data) == fmt
    assert np.array_equal(np.asarray(decode_screenshot(data)), frame)
    with Image.open(io.BytesIO(data)) as img:  # Pillow alone, no qoi package
        assert np.array_equal(np.asarray(img.convert("RGB")), frame)
    feature = datasets.Features({"image": datasets.Image()})
    ds = datasets.Dataset.from_dict({"image": [{"bytes": data, "path": None}]}, features=feature)
    assert np.array_equal(np.asarray(ds[0]["image"].convert("RGB")), frame)


@pytest.mark.parametrize("fmt", ["qoi", "tga"])
def test_formats_no_viewer_shows_are_converted_to_png(frame, fmt):
    data = encode_screenshot(frame, fmt)
    shown = viewable(data)
    assert image_format(shown) == "png"
    assert np.array_equal(np.asarray(decode_screenshot(shown)), frame)
    url = image_data_url(data)  # what a model API receives
    assert url.startswith("data:image/png;base64,")


@pytest.mark.parametrize("fmt", ["png", "webp"])
def test_viewable_formats_pass_unchanged(frame, fmt):
    data = encode_screenshot(frame, fmt)
    assert viewable(data) is data
    assert image_data_url(data).startswith(f"data:image/{fmt};base64,")


def test_hostile_frame_bytes_are_errors_not_allocations():
    # a 16-byte QOI header claiming 4 billion pixels: refused before decoding
    bomb = b"qoif" + (65535).to_bytes(4, "big") + (65535).to_bytes(4, "big") + b"\x03\x00"
    with pytest.raises(Image.DecompressionBombError, match="65535x65535"):
        decode_screenshot(bomb + b"\x00" * 16)
    with pytest.raises(ValueError, match="QOI"):
        decode_screenshot(b"qoif" + (4).to_bytes(4, "big") * 2 + b"\x03\x00" + b"\xff" * 3)
    with pytest.raises(OSError):
        decode_screenshot(b"not an image at all")
    with pytest.raises(ValueError, match="unknown screenshot format 'jxl'"):
        encode_screenshot(np.zeros((4, 4, 3), np.uint8), "jxl")


@pytest.fixture(scope="module")
def task_dir(tmp_path_factory, catalog):
    out = tmp_path_factory.mktemp("tasks") / "tasks"
    build_splits(out, catalog, apps=["calculator"])
    return out


def rollout(task_dir: Path, out: Path, *extra: str):
    return run_cli(
        "rollout", "--tasks", str(task_dir), "--apps", "calculator", "--os", "linux",
        "--limit", "1", "--width", "640", "--height", "400", "--max-steps", "3",
        "--out", str(out), *extra,
    )  # fmt: skip


def frame_formats(out: Path) -> set[str | None]:
    reader = LogReader(out)
    frames = [s.screenshot for _e, steps in reader.iter_episodes() for s in steps]
    frames += [e.final_screenshot for e in reader.episodes()]
    return {image_format(f) for f in frames}


def test_the_cli_records_the_format_and_a_resume_keeps_or_refuses_it(task_dir, tmp_path):
    out = tmp_path / "logs"
    res = rollout(task_dir, out, "--screenshot-format", "webp")
    assert res.returncode == 0, res.stderr
    assert read_manifest(out).screenshot_format == "webp"
    assert frame_formats(out) == {"webp"}
    # a resume that names no format keeps the run's
    res = rollout(task_dir, out, "--episodes-per-task", "2", "--resume")
    assert res.returncode == 0, res.stderr
    assert frame_formats(out) == {"webp"} and "2 episode(s) logged" in res.stdout
    res = rollout(task_dir, out, "--resume", "--screenshot-format", "qoi")
    assert res.returncode == 2 and 'screenshot_format "webp" -> "qoi"' in res.stderr


def test_a_new_run_uses_the_default_format(task_dir, tmp_path):
    out = tmp_path / "logs"
    assert rollout(task_dir, out).returncode == 0
    assert read_manifest(out).screenshot_format == DEFAULT_SCREENSHOT_FORMAT
    assert frame_formats(out) == {DEFAULT_SCREENSHOT_FORMAT}


def test_a_log_from_before_formats_resumes_in_png_under_its_run_id(task_dir, tmp_path):
    out = tmp_path / "old"
    shutil.copytree(OLD_LOG, out)
    before = read_manifest(out)
    assert before.screenshot_format is None and before.run_id == "b21c79ee59be"
    assert read_tasks(task_dir, "calibration")  # the fixture's task is in this dataset
    res = rollout(task_dir, out, "--episodes-per-task", "2", "--resume")
    assert res.returncode == 0, res.stderr
    assert "run b21c79ee59be: 2 episode(s) logged" in res.stdout
    assert read_manifest(out) == before
    assert frame_formats(out) == {"png"}
