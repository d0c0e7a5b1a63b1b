"""Scoring an agent: true success (the environment's checker) with 95% intervals from a
bootstrap over tasks, overall, per OS and per app.

Episodes of one task are clustered (several episodes per task share the task's
difficulty), so the bootstrap resamples tasks, not episodes. Episodes that ended in an
environment error, and episodes of tasks without a checker, have no true outcome: they
are left out and counted.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from cua_bench.errors import CuaBenchError
from cua_bench.io import atomic_write_text

BOOTSTRAP_SAMPLES = 2000
EVALUATION_FILE = "evaluation.json"


@dataclass(frozen=True)
class SuccessRow:
    """Success of one group of episodes."""

    group: str
    """``all``, ``os:<os>`` or ``app:<app>``."""
    tasks: int
    episodes: int
    successes: int
    success: float
    ci_low: float
    ci_high: float


@dataclass
class Evaluation:
    logs: str
    policies: list[str]
    episodes: int
    errors: int
    no_checker: int
    rows: list[SuccessRow] = field(default_factory=list)

    def to_json(self) -> dict[str, Any]:
        return {**asdict(self), "rows": [asdict(r) for r in self.rows]}

    def table(self) -> str:
        """The rows as an aligned text table."""
        head = f"{'group':<28} {'tasks':>5} {'episodes':>8} {'success':>8}  95% CI (tasks)"
        lines = [head, "-" * len(head)]
        for r in self.rows:
            lines.append(
                f"{r.group:<28} {r.tasks:>5} {r.episodes:>8} {r.success:>8.3f}  "
                f"[{r.ci_low:.3f}, {r.ci_high:.3f}]"
            )
        return "\n".join(lines)


def bootstrap_success(
    successes: np.ndarray, counts: np.ndarray, *, samples: int, seed: int
) -> tuple[float, float]:
    """95% percentile interval of sum(successes) / sum(counts) over tasks resampled with
    replacement (one entry per task)."""
    if len(counts) == 0:
        return float("nan"), float("nan")
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, len(counts), size=(samples, len(counts)))
    rates = successes[idx].sum(1) / counts[idx].sum(1)
    lo, hi = np.percentile(rates, [2.5, 97.5])
    return float(lo), float(hi)


def evaluate_logs(logs: Path, *, seed: int = 0, samples: int = BOOTSTRAP_SAMPLES) -> Evaluation:
    """The success table of every episode in ``logs``."""
    from cua_bench.logs import LogReader

    if not logs.is_dir():
        raise CuaBenchError(f"--logs {logs}: no such log directory")
    table = LogReader(logs).episodes_table(
        ["episode_id", "task", "outcome", "success", "policy_id"]
    )
    if table.num_rows == 0:
        raise CuaBenchError(f"--logs {logs}: no episodes to evaluate")
    rows = table.to_pylist()
    errors = sum(r["outcome"] == "error" for r in rows)
    scored = [r for r in rows if r["outcome"] != "error" and r["success"] is not None]
    if not scored:
        raise CuaBenchError(
            f"--logs {logs}: none of its {len(rows)} episode(s) has a true outcome "
            f"({errors} ended in an environment error, the rest have no checker)"
        )
    result = Evaluation(
        logs=str(logs),
        policies=sorted({r["policy_id"] for r in rows}),
        episodes=len(rows),
        errors=errors,
        no_checker=len(rows) - errors - len(scored),
    )
    groups: dict[str, list[dict[str, Any]]] = {"all": scored}
    for r in scored:
        groups.setdefault(f"os:{r['task']['os']}", []).append(r)
    for r in scored:
        groups.setdefault(f"app:{r['task']['app']}", []).append(r)
    order = ["all"] + sorted(k for k in groups if k.startswith("os:"))
    order += sorted(k for k in groups if k.startswith("app:"))
    for name in order:
        members = groups[name]
        per_task: dict[str, list[int]] = {}
        for r in members:
            per_task.setdefault(r["task"]["task_id"], []).append(int(bool(r["success"])))
        s = np.array([sum(v) for v in per_task.values()], dtype=float)
        n = np.array([len(v) for v in per_task.values()], dtype=float)
        lo, hi = bootstrap_success(s, n, samples=samples, seed=seed)
        total = int(n.sum())
        result.rows.append(
            SuccessRow(
                group=name,
                tasks=len(per_task),
                episodes=total,
                successes=int(s.sum()),
                success=float(s.sum() / total) if total else float("nan"),
                ci_low=lo,
                ci_high=hi,
            )
        )
    return result


def write_evaluation(path: Path, evaluation: Evaluation) -> None:
    doc = json.dumps(evaluation.to_json(), indent=2, sort_keys=True, allow_nan=False, default=str)
    atomic_write_text(path, doc + "\n")
