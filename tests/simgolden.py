"""The sim's frames as a golden record: proof that refactoring the apps changes nothing.

For the first task of every supported template on each look, at seeds 0, 1 and 2, the
oracle is run with rendering on and the sha256 of every screenshot is recorded (the
reset frame first, then one per oracle action), with whether the checker passed at the
end. ``tests/golden/sim_frames.json`` holds it; ``test_sim_golden.py`` recomputes it.

Regenerate (only when a change to the frames is intended, and say so in the commit)::

    python tests/simgolden.py            # every app
    python tests/simgolden.py mail notes # only these apps, the rest kept
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path
from typing import Any

GOLDEN = Path(__file__).resolve().parent / "golden" / "sim_frames.json"
SEEDS = (0, 1, 2)
MAX_STEPS = 200
# A format change of this file (not of the frames) bumps this.
GOLDEN_FORMAT = 1


def first_tasks(app: str) -> list[Any]:
    """The first generated task of each (template, OS) of ``app``, in catalog order."""
    from cua_bench.resources import default_catalog_dir
    from cua_bench.tasks import generate_tasks, load_catalog

    seen: dict[tuple[str, str], Any] = {}
    for task in generate_tasks(load_catalog(default_catalog_dir()), apps=[app]):
        seen.setdefault((task.template_id, task.os), task)
    return list(seen.values())


def frame_digest(env: Any) -> str:
    image = env.screenshot()
    head = f"{image.mode} {image.width}x{image.height}\n".encode()
    return hashlib.sha256(head + image.tobytes()).hexdigest()


def episode(task: Any, seed: int) -> dict[str, Any]:
    """The oracle's episode on ``task`` at ``seed``: every frame's digest and success."""
    import random

    from cua_bench.envs.sim import SimDesktopEnv
    from cua_bench.envs.sim.oracle import Driver

    env = SimDesktopEnv()
    env.reset(seed=seed, options={"task": task})
    desk = env.desktop
    frames = [frame_digest(env)]
    driver = Driver(desk, mistake=None, rng=random.Random(seed))
    for action in desk.apps[task.app].oracle(task, driver):
        env.step(action)
        frames.append(frame_digest(env))
        if desk.terminated or len(frames) > MAX_STEPS:
            break
    success, _ = env.check()
    return {"success": success, "frames": frames}


def app_record(app: str) -> dict[str, Any]:
    """``{"<template>/<os>/<seed>": episode}`` for every first task of ``app``."""
    out: dict[str, Any] = {}
    for task in first_tasks(app):
        for seed in SEEDS:
            out[f"{task.template_id}/{task.os}/{seed}"] = {
                "task_id": task.task_id,
                **episode(task, seed),
            }
    return out


def load() -> dict[str, Any]:
    return json.loads(GOLDEN.read_text())


def write(apps: list[str]) -> None:
    from cua_bench.envs.sim import SUPPORTED_APPS

    unknown = sorted(set(apps) - set(SUPPORTED_APPS))
    if unknown:
        raise SystemExit(
            f"not sim apps: {', '.join(unknown)} (choose from {', '.join(SUPPORTED_APPS)})"
        )
    data = load() if GOLDEN.exists() else {"format": GOLDEN_FORMAT, "apps": {}}
    for app in apps:
        print(f"{app} ...", file=sys.stderr, flush=True)
        data["apps"][app] = app_record(app)
    data["apps"] = {a: data["apps"][a] for a in sorted(data["apps"]) if a in SUPPORTED_APPS}
    from cua_bench.io import atomic_write_text

    atomic_write_text(GOLDEN, json.dumps(data, indent=1, sort_keys=True) + "\n")


if __name__ == "__main__":
    from cua_bench.envs.sim import SUPPORTED_APPS

    write(sys.argv[1:] or sorted(SUPPORTED_APPS))
