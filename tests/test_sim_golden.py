"""Every oracle frame of the first task of each template, look and seed is the one the
golden file recorded (``simgolden.py`` says how it is made): refactors of the sim keep
what the judge sees, pixel for pixel."""

from __future__ import annotations

import os
from concurrent.futures import ProcessPoolExecutor

import pytest

from cua_bench.envs.sim import SUPPORTED_APPS

from simgolden import GOLDEN_FORMAT, app_record, load


@pytest.fixture(scope="module")
def golden():
    data = load()
    assert data["format"] == GOLDEN_FORMAT
    return data["apps"]


def test_golden_covers_every_supported_app(golden):
    assert sorted(golden) == sorted(SUPPORTED_APPS)


@pytest.fixture(scope="module")
def recomputed(request):
    """The record of every app this session selected, computed on all cores at once."""
    wanted = sorted(
        {
            item.callspec.params["app"]
            for item in request.session.items
            if getattr(item, "originalname", None) == "test_oracle_frames_match_golden"
        }
    )
    workers = max(1, min(len(wanted), os.cpu_count() or 1))
    with ProcessPoolExecutor(max_workers=workers) as pool:
        return dict(zip(wanted, pool.map(app_record, wanted), strict=True))


# Generator 1.1, before its golden file is regenerated: the sim's menus now have the
# paths instructions quote, which changes these episodes' frames on purpose (and only
# these). Tasks that changed (new ids) are compared in the next commit's regenerated file.
MENU_CHANGES = {
    **dict.fromkeys(
        [
            ("text_editor", t, "windows")
            for t in (
                "append_line",
                "date_heading",
                "delete_line",
                "list_one_per_line",
                "note_to_person",
                "save_copy_as",
                "two_line_address",
            )
        ]
        + [
            ("reminders", "items_from_file", "windows"),
            ("sticky_notes", "save_as_text_file", "windows"),
        ],
        "Notepad's menu row has View (View > Status bar)",
    ),
    **dict.fromkeys(
        [
            ("text_editor", t, o)
            for t in ("font_family", "font_size", "word_wrap_on")
            for o in ("macos", "windows", "linux")
        ],
        "TextEdit Format > Font / Text submenus, Notepad View, GNOME Text Editor View menu",
    ),
    **dict.fromkeys(
        [("file_manager", t, "windows") for t in ("change_view", "show_hidden_files")],
        "File Explorer's View > Show is a submenu",
    ),
}


@pytest.mark.parametrize("app", sorted(SUPPORTED_APPS))
def test_oracle_frames_match_golden(app, golden, recomputed):
    want, got = golden[app], recomputed[app]
    assert sorted(got) == sorted(want), "the set of (template, OS, seed) episodes changed"
    changed = []
    for key in sorted(want):
        w, g = want[key], got[key]
        if w["task_id"] != g["task_id"]:
            continue  # a revised task: its text, setup or checker changed
        template, os_name, _seed = key.split("/")
        if (app, template, os_name) in MENU_CHANGES:
            assert w["frames"] != g["frames"], f"{key}: listed as changed but is not"
            continue
        if w == g:
            continue
        if w["success"] != g["success"]:
            changed.append(f"{key}: success {w['success']} -> {g['success']}")
            continue
        if len(w["frames"]) != len(g["frames"]):
            changed.append(f"{key}: {len(w['frames'])} frames -> {len(g['frames'])}")
            continue
        first = next(
            i for i, (a, b) in enumerate(zip(w["frames"], g["frames"], strict=True)) if a != b
        )
        changed.append(f"{key}: frame {first} of {len(w['frames'])} differs")
    assert not changed, f"{len(changed)} of {len(want)} episodes changed:\n" + "\n".join(
        changed[:15]
    )
    assert all(e["success"] for e in want.values()), "the golden oracle runs all succeed"
