"""What calibration reads from a log: one row per judged episode with known truth.

Only the summaries (episode rows without screenshots) and the verdict table are read,
never a step. Episodes are left out, and counted, when they errored, when the judge has
no verdict on their final frame, or when the truth rule gives them no truth. Episodes of
an RL split are refused unless allowed: calibrating on them leaks the RL tasks' labels
into the reward the trainer optimizes.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from cua_bench.errors import CuaBenchError
from cua_bench.judges import FINAL_FRAME
from cua_bench.labels import resolve_truth
from cua_bench.schema import RL_SPLITS, CalibrationRow, JudgeIdentity

ROW_FIELDS = (
    "episode_id",
    "task_id",
    "logical_task_id",
    "os",
    "app",
    "category",
    "template_id",
    "success_visible",
)


@dataclass
class CalibrationData:
    """Columns of the calibration rows (numpy arrays of one length)."""

    columns: dict[str, np.ndarray]
    done: np.ndarray  # int8 0/1: the truth r*
    verdict: np.ndarray  # str: yes / no / abstain
    probability: np.ndarray  # float, NaN where the judge gave none
    truth_source: np.ndarray  # str: checker / labels
    judge: JudgeIdentity | None = None
    judge_id: str = ""
    left_out: dict[str, int] = field(default_factory=dict)
    truth: dict[str, Any] = field(default_factory=dict)

    def __len__(self) -> int:
        return len(self.done)

    @property
    def has_probabilities(self) -> bool:
        return bool(len(self.probability)) and not np.isnan(self.probability).any()

    def to_table(self) -> pa.Table:
        """The rows as :class:`~cua_bench.schema.CalibrationRow` records (versioned Arrow)."""
        c = self.columns
        visible = {"visible": True, "hidden": False}
        rows = {
            "episode_id": c["episode_id"].tolist(),
            "task_id": c["task_id"].tolist(),
            "os": c["os"].tolist(),
            "app": c["app"].tolist(),
            "template_id": [t or None for t in c["template_id"].tolist()],
            "logical_task_id": c["logical_task_id"].tolist(),
            "category": [t or None for t in c["category"].tolist()],
            "judge_id": [self.judge_id] * len(self),
            "done": (self.done == 1).tolist(),
            "truth": self.truth_source.tolist(),
            "success_visible": [visible.get(v) for v in c["success_visible"].tolist()],
            "verdict": self.verdict.tolist(),
            "probability": [None if np.isnan(p) else float(p) for p in self.probability],
        }
        return pa.table(rows, schema=CalibrationRow.arrow_schema())

    judged_frame: str = FINAL_FRAME
    """What the judge saw: the final frame, or ``last:K``."""
    rows_sha256: str = ""
    """sha256 of the rows used, sorted by episode id (see :func:`rows_digest`)."""


def _np(column: pa.ChunkedArray | pa.Array, fill: Any = None) -> np.ndarray:
    if fill is not None:
        column = column.fill_null(fill)
    return np.asarray(column.to_numpy(zero_copy_only=False))


def rows_digest(table: pa.Table) -> str:
    """sha256 of the Arrow IPC bytes of ``table`` sorted by episode id: the same rows
    give the same digest whatever the shard order of the log."""
    sorted_rows = table.sort_by("episode_id").combine_chunks()
    sink = pa.BufferOutputStream()
    with pa.ipc.new_stream(sink, sorted_rows.schema.remove_metadata()) as out:
        out.write_table(sorted_rows)
    return hashlib.sha256(sink.getvalue()).hexdigest()


def choose_judge(verdicts: pa.Table, judge_id: str | None, *, where: str) -> str:
    """The judge to calibrate: the one given, or the only one in the log."""
    ids = sorted(pc.unique(verdicts.column("judge_id")).to_pylist())
    if not ids:
        raise CuaBenchError(f"{where}: no verdicts in the log; run `cua-bench judge` first")
    if judge_id is None:
        if len(ids) > 1:
            raise CuaBenchError(
                f"{where}: the log holds verdicts of {len(ids)} judges; choose one with "
                f"--judge-id ({', '.join(ids)})"
            )
        return ids[0]
    if judge_id not in ids:
        raise CuaBenchError(
            f"{where}: no verdicts of judge {judge_id!r} in the log (judges: {', '.join(ids)})"
        )
    return judge_id


def load_calibration_data(
    reader: Any,
    *,
    judge_id: str | None = None,
    truth_rule: str = "checker-else-labels",
    allow_any_split: bool = False,
) -> CalibrationData:
    """Calibration rows of one judge from a :class:`~cua_bench.logs.LogReader`."""
    where = f"--logs {reader.root}"
    verdicts = reader.verdicts_table(
        ["episode_id", "judge_id", "judged_frame", "verdict", "probability", "judge"]
    )
    chosen = choose_judge(verdicts, judge_id, where=where)
    # the judged frame is the final one, or the last K frames for a judge that sees K
    # (its K is part of its identity, so one judge id has one of these)
    frame = verdicts.column("judged_frame")
    keep = pc.and_(
        pc.equal(verdicts.column("judge_id"), chosen),
        pc.or_(pc.equal(frame, FINAL_FRAME), pc.starts_with(frame, "last:")),
    )
    verdicts = verdicts.filter(keep)
    frames = sorted(pc.unique(verdicts.column("judged_frame")).to_pylist())
    if len(frames) > 1:
        raise CuaBenchError(
            f"{where}: judge {chosen} has verdicts on several judged frames ({', '.join(frames)})"
        )
    summaries = reader.summaries(with_screenshot=False, with_verdicts=False)
    n_all = summaries.num_rows
    left_out = {"episodes": n_all}

    split = summaries.column("split")
    rl = pc.fill_null(pc.is_in(split, value_set=pa.array(list(RL_SPLITS))), False)
    judged = pc.is_in(summaries.column("episode_id"), value_set=verdicts.column("episode_id"))
    n_rl = pc.sum(pc.and_(rl, judged)).as_py() or 0
    if n_rl and not allow_any_split:
        raise CuaBenchError(
            f"{where}: {n_rl} judged episode(s) are of RL-split tasks (rl_train / rl_test); "
            "calibrating on them leaks those tasks into the reward; use calibration-split "
            "episodes, or pass --allow-any-split to accept it"
        )
    is_error = pc.fill_null(pc.equal(summaries.column("outcome"), "error"), False)
    left_out["error_episodes"] = pc.sum(is_error).as_py() or 0
    summaries = summaries.filter(pc.invert(is_error))

    truth = resolve_truth(summaries, truth_rule)
    pos = pc.index_in(summaries.column("episode_id"), value_set=verdicts.column("episode_id"))
    has_verdict = pc.is_valid(pos).to_numpy(zero_copy_only=False)
    done = np.array([np.nan if d is None else float(d) for d in truth.done])
    has_truth = ~np.isnan(done)
    left_out["not_judged"] = int((~has_verdict).sum())
    left_out["no_truth"] = int((has_verdict & ~has_truth).sum())
    use = has_verdict & has_truth
    rows = summaries.filter(pa.array(use))
    vpos = pos.filter(pa.array(use))
    columns = {name: _np(rows.column(name)) for name in ROW_FIELDS}
    columns["template_id"] = _np(rows.column("template_id"), "")
    columns["category"] = _np(rows.column("category"), "")
    visible = rows.column("success_visible")
    columns["success_visible"] = np.array(
        ["unknown" if v is None else ("visible" if v else "hidden") for v in visible.to_pylist()]
    )
    verdict = _np(verdicts.column("verdict").take(vpos))
    prob = verdicts.column("probability").take(vpos).cast(pa.float64())
    identity = None
    if verdicts.num_rows:
        identity = JudgeIdentity.from_row(verdicts.column("judge").slice(0, 1).to_pylist()[0])
    source = np.array(truth.source, dtype=object)[use].astype(str)
    digest = rows_digest(
        pa.table(
            {
                "episode_id": rows.column("episode_id"),
                "done": pa.array(done[use].astype(np.int8)),
                "truth": pa.array(source),
                "verdict": verdicts.column("verdict").take(vpos),
                "probability": verdicts.column("probability").take(vpos),
            }
        )
    )
    return CalibrationData(
        columns=columns,
        done=done[use].astype(np.int8),
        verdict=verdict.astype(str),
        probability=np.asarray(prob.to_numpy(zero_copy_only=False), dtype=float),
        truth_source=source,
        judge=identity,
        judge_id=chosen,
        left_out=left_out,
        truth={**truth.to_json(), "rule": truth_rule},
        judged_frame=frames[0] if frames else FINAL_FRAME,
        rows_sha256=digest,
    )
