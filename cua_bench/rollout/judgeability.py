"""``Episode.success_visible``: from a precomputed table, else from the environment.

Whether a task's success shows on the final frame is a property of the task and the
look, not of an episode, so a rollout looks it up in the table ``cua-bench tasks
judgeability`` writes (``--judgeability PATH``) and asks the environment's
``success_visible(task)`` hook for tasks the table lacks. An environment without the
hook records null.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import pyarrow as pa
import pyarrow.parquet as pq
from pydantic import ValidationError

from cua_bench.errors import CuaBenchError
from cua_bench.schema import Task, TaskJudgeability, from_table, upgrade_table

JudgeabilityTable = Mapping[tuple[str, str], bool | None]
"""(task id, look) -> success_visible."""


def read_judgeability(path: str | Path, env_id: str) -> dict[tuple[str, str], bool | None]:
    """The rows of a judgeability table that ``env_id`` computed, by (task id, look).

    Bad files (missing, not Parquet, not TaskJudgeability rows, from a newer schema,
    or with no row of ``env_id``) raise :class:`CuaBenchError` naming the file.
    """
    path = Path(path)
    try:
        table = pq.read_table(path)
    except FileNotFoundError:
        raise CuaBenchError(f"--judgeability {path}: no such file") from None
    except (OSError, pa.ArrowException) as err:
        raise CuaBenchError(
            f"--judgeability {path}: not a readable Parquet file ({err}); write one with "
            "cua-bench tasks judgeability"
        ) from None
    table = upgrade_table(table, TaskJudgeability, file=path)  # SchemaError names the file
    try:
        rows = from_table(table, TaskJudgeability)
    except ValidationError as err:
        first = err.errors()[0]
        where = ".".join(str(p) for p in first["loc"])
        raise CuaBenchError(
            f"--judgeability {path}: not valid TaskJudgeability rows ({where}: {first['msg']})"
        ) from None
    mine = [r for r in rows if r.env == env_id]  # type: ignore[attr-defined]
    if rows and not mine:
        envs = sorted({r.env for r in rows})  # type: ignore[attr-defined]
        raise CuaBenchError(
            f"--judgeability {path}: computed by {', '.join(envs)}, not by {env_id}"
        )
    return {(r.task_id, r.look): r.success_visible for r in mine}  # type: ignore[attr-defined]


def success_visible_of(
    env: Any, task: Task, look: str | None, table: JudgeabilityTable | None = None
) -> bool | None:
    """``task``'s success_visible in ``look``: the table's value when it has the task,
    else the environment's hook, else None (a failing hook is None too: this column
    must never cost an episode)."""
    if table and look is not None and (task.task_id, look) in table:
        return table[task.task_id, look]
    hook = getattr(env, "success_visible", None)
    if hook is None:
        return None
    try:
        value = hook(task)
    except Exception:
        return None
    return value if isinstance(value, bool) else None
