"""Judge calibration from logs: the rows calibration reads, strata, per-stratum
estimates, the sealed ``calibration.json`` and the :class:`Calibration` API the trainer
corrects rewards with, and the report. The statistics themselves are in
:mod:`cua_bench.calibration`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from cua_bench.calibrate.artifact import (
    FORMAT,
    VERSION,
    Calibration,
    CorrectedReward,
    seal_calibration,
    write_calibration,
)
from cua_bench.calibrate.data import CalibrationData, load_calibration_data
from cua_bench.calibrate.estimate import DEFAULT_MIN_SEPARABILITY, StratumEstimate, estimate_strata
from cua_bench.calibrate.report import render_report, write_plots
from cua_bench.calibrate.run import calibrate_confusion, calibrate_logs
from cua_bench.calibrate.strata import BY_KEYS, parse_by
from cua_bench.io import atomic_directory


def write_report(
    out: Path, doc: dict[str, Any], strata: dict[str, StratumEstimate], *, overwrite: bool = False
) -> None:
    """Write calibration.json, the plots and report.md into ``out``, atomically."""
    with atomic_directory(out, overwrite=overwrite) as tmp:
        write_calibration(tmp / "calibration.json", doc)
        plots = write_plots(tmp, doc, strata)
        (tmp / "report.md").write_text(render_report(doc, plots), encoding="utf-8")


__all__ = [
    "BY_KEYS",
    "DEFAULT_MIN_SEPARABILITY",
    "FORMAT",
    "VERSION",
    "Calibration",
    "CalibrationData",
    "CorrectedReward",
    "StratumEstimate",
    "calibrate_confusion",
    "calibrate_logs",
    "estimate_strata",
    "load_calibration_data",
    "parse_by",
    "render_report",
    "seal_calibration",
    "write_calibration",
    "write_plots",
    "write_report",
]
