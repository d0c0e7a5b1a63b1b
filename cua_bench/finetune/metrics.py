"""Per-update metrics: what the batch's episodes say (true and judged success, the
judge's on-policy error rates against the truth, rewards, how failures end), written as
one JSON line per update to ``metrics.jsonl`` and as TensorBoard scalars.

True success comes from the environment's checker and is never used for learning; the
on-policy e+ / e- show how far the judge's errors on the policy's own episodes drift
from the calibration's.
"""

from __future__ import annotations

import json
import math
import os
import warnings
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

from cua_bench.io import atomic_write_text

METRICS_FILE = "metrics.jsonl"
TENSORBOARD_DIR = "tensorboard"


def _mean(xs: Iterable[float]) -> float:
    xs = list(xs)
    return sum(xs) / len(xs) if xs else math.nan


def episode_metrics(rows: Sequence[dict[str, Any]], prefix: str = "") -> dict[str, float]:
    """Metrics of judged episodes: each row has ``success`` (bool or None), ``verdict``
    (yes / no / abstain), ``outcome``, ``steps``, ``reward`` and ``raw_reward``."""
    known = [r for r in rows if r["success"] is not None]
    done = [r for r in known if r["success"]]
    failed = [r for r in known if not r["success"]]
    out = {
        "true_success": _mean(float(r["success"]) for r in known),
        "judged_success": _mean(float(r["verdict"] == "yes") for r in rows),
        "onpolicy_e_plus": _mean(float(r["verdict"] != "yes") for r in done),
        "onpolicy_e_minus": _mean(float(r["verdict"] == "yes") for r in failed),
        "reward_raw_mean": _mean(r["raw_reward"] for r in rows if r["raw_reward"] is not None),
        "reward_mean": _mean(r["reward"] for r in rows),
        "failed_length": _mean(r["steps"] for r in failed),
        "early_finish_rate": _mean(float(r["outcome"] == "finished") for r in failed),
        "episode_length": _mean(r["steps"] for r in rows),
    }
    return {f"{prefix}{k}": v for k, v in out.items()}


def _json_value(v: Any) -> Any:
    if isinstance(v, float) and not math.isfinite(v):
        return None  # strict JSON has no NaN
    return v


class MetricsLog:
    """``metrics.jsonl`` and TensorBoard for a run that starts (or resumes) at
    ``start_update``: rows of later updates, left by a killed run, are dropped first."""

    def __init__(self, out: Path, start_update: int) -> None:
        self.path = out / METRICS_FILE
        kept = [r for r in read_metrics(self.path) if r.get("update", 0) <= start_update]
        atomic_write_text(self.path, "".join(json.dumps(r, sort_keys=True) + "\n" for r in kept))
        self._file = self.path.open("a", encoding="utf-8")
        self._tb: Any = None
        try:
            from torch.utils.tensorboard import SummaryWriter
        except ImportError:
            warnings.warn(
                "tensorboard is not installed (pip install 'cua-bench[models]'): "
                f"metrics go to {self.path} only",
                stacklevel=2,
            )
        else:
            self._tb = SummaryWriter(str(out / TENSORBOARD_DIR), purge_step=start_update + 1)

    def write(self, row: dict[str, Any]) -> None:
        clean = {k: _json_value(v) for k, v in row.items()}
        self._file.write(json.dumps(clean, sort_keys=True) + "\n")
        self._file.flush()
        os.fsync(self._file.fileno())
        if self._tb is not None:
            step = int(row["update"])
            for key, value in row.items():
                if key != "update" and isinstance(value, int | float) and math.isfinite(value):
                    self._tb.add_scalar(key.replace(".", "/"), value, step)
            self._tb.flush()

    def close(self) -> None:
        self._file.close()
        if self._tb is not None:
            self._tb.close()


def read_metrics(path: Path) -> list[dict[str, Any]]:
    """The rows of a metrics.jsonl (a torn last line, from a kill, is skipped)."""
    if not path.is_file():
        return []
    rows = []
    for line in path.read_text(encoding="utf-8").splitlines():
        try:
            rows.append(json.loads(line))
        except json.JSONDecodeError:
            continue
    return rows
