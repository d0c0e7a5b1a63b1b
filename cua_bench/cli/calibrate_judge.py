"""``cua-bench calibrate-judge``: a judge's error rates per stratum, with intervals, as
``calibration.json``, ``report.md`` and plots."""

from __future__ import annotations

from pathlib import Path

import click

from cua_bench.errors import CuaBenchError


@click.command("calibrate-judge")
@click.option(
    "--logs",
    type=click.Path(path_type=Path),
    default=None,
    help="Log directory with the judge's verdicts (from `cua-bench rollout` and `judge`).",
)
@click.option(
    "--judge-id", default=None, help="Judge to calibrate (default: the only one in the log)."
)
@click.option(
    "--by",
    default="os",
    show_default=True,
    help="Strata, one or two levels: os, app, category, template, visible (e.g. os,app).",
)
@click.option(
    "--truth",
    "truth_rule",
    type=click.Choice(["checker", "labels", "checker-else-labels", "labels-else-checker"]),
    default="checker-else-labels",
    show_default=True,
    help="Where the true outcome comes from: the environment's checker, the majority of "
    "human labels, or one with the other as fallback.",
)
@click.option(
    "--min-separability",
    type=click.FloatRange(0, 1),
    default=0.15,
    show_default=True,
    help="A stratum whose D lower bound is below this is unusable for correction.",
)
@click.option(
    "--allow-any-split",
    is_flag=True,
    help="Accept episodes of RL-split tasks (by default refused: they leak into the reward).",
)
@click.option(
    "--from-confusion",
    "confusion",
    multiple=True,
    metavar="STRATUM=TP,FN,FP,TN",
    help="A confusion matrix typed in (the paper's Table 1 order), counts or fractions; "
    "repeatable; instead of --logs.",
)
@click.option("--n", type=click.IntRange(1), default=None, help="Episodes behind fractions.")
@click.option(
    "--per-class-rows",
    is_flag=True,
    help="Read each row of the fractions as within-class rates (recorded as an assumption).",
)
@click.option("--seed", type=int, default=0, show_default=True, help="Seed of the interval draws.")
@click.option("--out", type=click.Path(path_type=Path), required=True, help="Report directory.")
@click.option("--overwrite", is_flag=True, help="Replace an existing report directory.")
def calibrate_judge(
    logs: Path | None,
    judge_id: str | None,
    by: str,
    truth_rule: str,
    min_separability: float,
    allow_any_split: bool,
    confusion: tuple[str, ...],
    n: int | None,
    per_class_rows: bool,
    seed: int,
    out: Path,
    overwrite: bool,
) -> None:
    """Measure how often a judge is wrong, per stratum, and write the calibration.

    Reads only episode summaries and verdicts (never a step screenshot). Exit 2 when a
    top-level stratum is unusable for correction (the report is written anyway).

    \b
    Examples:
      cua-bench calibrate-judge --logs logs/calib --by os,app --out reports/calib
      cua-bench calibrate-judge --from-confusion windows=0.6929,0.1226,0.0583,0.2488 \\
        --per-class-rows --n 500 --out reports/paper-windows
    """
    from cua_bench.calibrate import calibrate_confusion, calibrate_logs, parse_by, write_report

    if (logs is None) == (not confusion):
        raise CuaBenchError("give either --logs or --from-confusion (one of them)")
    if logs is not None:
        if not logs.is_dir():
            raise CuaBenchError(f"--logs {logs}: no such log directory")
        if n is not None or per_class_rows:
            raise CuaBenchError("--n and --per-class-rows go with --from-confusion")
        doc, strata, _data = calibrate_logs(
            logs,
            judge_id=judge_id,
            by=parse_by(by),
            truth_rule=truth_rule,
            min_separability=min_separability,
            allow_any_split=allow_any_split,
            seed=seed,
        )
    else:
        doc, strata = calibrate_confusion(
            confusion,
            n=n,
            per_class_rows=per_class_rows,
            min_separability=min_separability,
            seed=seed,
        )
    write_report(out, doc, strata, overwrite=overwrite)
    for name in doc["top_level"]:
        s = doc["strata"][name]
        d = s.get("d") or {}
        iv = s.get("d_interval_used")
        text = f"{name}: n {s['episodes']}"
        if d:
            text += (
                f", e+ {s['e_plus']['estimate']:.3f}, e- {s['e_minus']['estimate']:.3f}, "
                f"D {d['estimate']:.3f}"
            )
            if iv:
                text += f" [{iv[0]:.3f}, {iv[1]:.3f}]"
        text += ", usable" if s["usable"] else f", UNUSABLE ({s['unusable_reason']})"
        click.echo(text)
    click.echo(
        f"wrote {out}/calibration.json (calibration_hash {doc['calibration_hash'][:16]}…), report.md"
    )
    if (doc.get("judge") or {}).get("simulated"):
        click.echo("note: the simulated judge is a simulation (ground truth flipped at set rates)")
    bad = [n for n in doc["top_level"] if not doc["strata"][n]["usable"]]
    if bad:
        raise CuaBenchError(
            f"top-level stratum {', '.join(bad)} unusable for correction "
            f"({doc['strata'][bad[0]]['unusable_reason']}); the report is in {out}"
        )
