"""Small real trajectory records for log tests (PNG screenshots made with Pillow)."""

from __future__ import annotations

import io
from pathlib import Path

from PIL import Image

from cua_bench.logs import LogWriter
from cua_bench.schema import Action, Episode, Step, Task


def png(shade: int, size: tuple[int, int] = (64, 40)) -> bytes:
    buf = io.BytesIO()
    Image.new("RGB", size, (shade % 256, 40, 90)).save(buf, "PNG")
    return buf.getvalue()


TASK = Task(
    task_id="linux.notes.add.0123456789",
    logical_task_id="notes.add.0123456789",
    os="linux",
    app="notes",
    app_name="Gnote",
    category="productivity",
    instruction="Add a note",
    source="cua-bench",
    source_id="notes.add.0123456789",
    template_id="add",
    generator_version="1.0",
    license="MIT",
)


def episode(
    i: int, n_steps: int = 3, screenshot: bytes | None = None
) -> tuple[Episode, list[Step]]:
    eid = f"ep-{i:05d}"
    steps = [
        Step(
            episode_id=eid,
            index=j,
            screenshot=screenshot or png(j),
            action=Action(kind="click", x=10.0 * j, y=5.0),
            raw_output=f"Action: click(point='<point>{j} 5</point>')",
            token_logprobs=[-0.5, -0.1],
            logprob=-0.6,
            value=0.1 * j,
        )
        for j in range(n_steps)
    ]
    ep = Episode(
        episode_id=eid,
        task=TASK,
        env_id="cua-bench/sim-v0",
        policy_id="oracle",
        seed=i,
        num_steps=n_steps,
        outcome="finished",
        success=i % 2 == 0,
        final_screenshot=png(200 + i),
    )
    return ep, steps


def write(root: Path, n: int, close: bool = True, **kw) -> LogWriter:
    """A log of ``n`` episodes (left open, partial shards and all, unless ``close``)."""
    w = LogWriter(root, **kw)
    for i in range(n):
        w.write_episode(*episode(i))
    if close:
        w.close()
    return w
