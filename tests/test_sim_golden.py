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


@pytest.mark.parametrize("app", sorted(SUPPORTED_APPS))
def test_oracle_frames_match_golden(app, golden, recomputed):
    want, got = golden[app], recomputed[app]
    assert sorted(got) == sorted(want), "the set of (template, OS, seed) episodes changed"
    changed = []
    for key in sorted(want):
        w, g = want[key], got[key]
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
