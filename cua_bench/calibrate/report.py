"""``report.md`` and the PNG plots beside ``calibration.json``."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from cua_bench.calibrate.estimate import StratumEstimate


def _f(x: float | None, digits: int = 3) -> str:
    return "–" if x is None else f"{x:.{digits}f}"


def _iv(pair: list[float] | None) -> str:
    return "" if not pair else f" [{pair[0]:.3f}, {pair[1]:.3f}]"


def _estimate(entry: dict[str, Any] | None, interval: str) -> str:
    """'0.123 [lo, hi] boot [lo, hi]': the estimate, its ``interval`` and the task
    bootstrap's where there is one."""
    if not entry:
        return "–"
    text = f"{entry['estimate']:.3f}{_iv(entry.get(interval))}"
    if entry.get("task_bootstrap"):
        text += f" boot{_iv(entry['task_bootstrap'])}"
    return text


def render_report(doc: dict[str, Any], plots: dict[str, str]) -> str:
    """The markdown report of a sealed calibration document."""
    judge = doc.get("judge") or {}
    lines = [f"# Judge calibration: {judge.get('judge_id') or 'typed-in confusion matrices'}", ""]
    if judge.get("simulated"):
        lines += [
            "> **Simulation.** The `simulated` judge flips the environment's ground truth at "
            "set rates and never looks at a frame; these numbers measure the simulation, "
            "not a model.",
            "",
        ]
    lines.append(f"- calibration_hash: `{doc['calibration_hash']}`")
    if judge.get("model"):
        lines.append(
            f"- judge: model `{judge['model']}`, prompt `{judge.get('prompt_version')}`, "
            f"abstain as `{judge.get('abstain_as')}`"
        )
    truth = doc.get("truth") or {}
    lines.append(f"- truth: `{truth.get('rule')}`")
    if truth.get("counts"):
        lines.append(
            "- truth counts: " + ", ".join(f"{k} {v}" for k, v in sorted(truth["counts"].items()))
        )
    agreement = truth.get("agreement") or {}
    if agreement.get("n"):
        lines.append(
            f"- label-checker agreement: {_f(agreement.get('rate'))} on {agreement['n']} episode(s)"
        )
    kappa = truth.get("kappa") or {}
    if kappa.get("kappa") is not None:
        lines.append(
            f"- inter-labeller kappa ({kappa.get('method')}, {kappa.get('labellers')} "
            f"labellers): {_f(kappa['kappa'])}"
        )
    for log in doc.get("logs", []):
        left = ", ".join(f"{k} {v}" for k, v in log.get("left_out", {}).items())
        lines.append(
            f"- logs `{log['path']}`: {log['rows']} calibration rows (of {left}); rows sha256 "
            f"`{log['rows_sha256'][:16]}…`"
        )
    for spec in doc.get("confusion", []):
        lines.append(f"- from confusion `{spec['value']}` ({spec['kind']}, n = {spec['n']})")
        if spec.get("assumption"):
            lines.append(f"  - assumption: {spec['assumption']}")
    settings = doc.get("settings", {})
    lines += [
        f"- strata by: `{','.join(doc.get('by') or []) or '-'}`; minimum separability "
        f"{settings.get('min_separability')}; intervals 95% (Wilson for rates; Beta(1,1) "
        "posterior for D; a bootstrap over tasks where tasks have several episodes)",
        "",
        "## Error rates",
        "",
        "| stratum | n | abstain | TP | FN | FP | TN | e+ | e- | D | 1/D² | shrunk e+ / e- | corrected with |",
        "|---|---:|---:|---:|---:|---:|---:|---|---|---|---:|---|---|",
    ]
    strata = doc["strata"]
    for name, s in strata.items():
        nc = s.get("normalized_confusion") or {}
        shrunk = s.get("shrunk")
        lines.append(
            "| "
            + " | ".join(
                [
                    f"`{name}`",
                    str(s["episodes"]),
                    _f(s.get("abstention_rate")),
                    _f(nc.get("TP")),
                    _f(nc.get("FN")),
                    _f(nc.get("FP")),
                    _f(nc.get("TN")),
                    _estimate(s.get("e_plus"), "wilson"),
                    _estimate(s.get("e_minus"), "wilson"),
                    _estimate(s.get("d"), "posterior"),
                    _f((s.get("inv_d2") or {}).get("estimate"), 2),
                    f"{shrunk['e_plus']:.3f} / {shrunk['e_minus']:.3f}" if shrunk else "–",
                    "itself" if s.get("corrected_with") == name else f"`{s.get('corrected_with')}`",
                ]
            )
            + " |"
        )
    lines += [
        "",
        "## Agreement metrics",
        "",
        "| stratum | accuracy | precision | recall | NPV | TNR | F1 | Cohen's kappa |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for name, s in strata.items():
        m = s.get("metrics") or {}
        lines.append(
            f"| `{name}` | "
            + " | ".join(
                _f(m.get(k))
                for k in ("accuracy", "precision", "recall", "npv", "tnr", "f1", "kappa")
            )
            + " |"
        )
    with_p = [(n, s) for n, s in strata.items() if s.get("probability")]
    if with_p:
        lines += [
            "",
            "## Probabilities",
            "",
            "| stratum | Brier | ECE | m0 | m1 | m1 - m0 (95%) | soft correction |",
            "|---|---:|---:|---:|---:|---|---|",
        ]
        for name, s in with_p:
            p = s["probability"]
            soft = p.get("soft") or {}
            gap = soft.get("gap_interval") or {}
            gap = [gap["lower"], gap["upper"]] if gap.get("lower") is not None else None
            lines.append(
                f"| `{name}` | {_f(p.get('brier'))} | {_f(p.get('ece'))} | {_f(soft.get('m0'))} "
                f"| {_f(soft.get('m1'))} | {_f(soft.get('gap'))}{_iv(gap)} | "
                f"{'usable' if s.get('soft_usable') else s.get('soft_unusable_reason')} |"
            )
    bad = [(n, s["unusable_reason"]) for n, s in strata.items() if s.get("unusable_reason")]
    if bad:
        lines += ["", "## Unusable strata", ""]
        lines += [f"- {why}; corrected with `{strata[n].get('corrected_with')}`" for n, why in bad]
    if plots:
        lines += ["", "## Plots", ""]
        lines += [f"![{title}]({file})" for title, file in plots.items()]
    return "\n".join(lines) + "\n"


def write_plots(
    out: Path, doc: dict[str, Any], strata: dict[str, StratumEstimate]
) -> dict[str, str]:
    """The confusion heatmaps of the top-level strata and, for judges with
    probabilities, their reliability diagram; returns title -> file name."""
    from cua_bench.calibration import plot_confusion_heatmaps, plot_reliability

    judge = doc.get("judge") or {}
    label = judge.get("judge_id") or "typed-in confusion"
    if judge.get("simulated"):
        label += " (SIMULATED judge)"
    top = [strata[n] for n in doc["top_level"]]
    plots: dict[str, str] = {}
    matrices = {}
    for s in top:
        total = sum(s.counts)
        if total:
            matrices[s.name] = tuple(c / total for c in s.counts)
    if matrices:
        plot_confusion_heatmaps(
            out / "confusion.png", matrices, title=f"Normalized confusion: {label}"
        )
        plots["confusion heatmap per stratum"] = "confusion.png"
    bins = {s.name: s.probability.reliability for s in top if s.probability is not None}
    if bins:
        plot_reliability(out / "reliability.png", bins, title=f"Reliability: {label}")
        plots["reliability diagram"] = "reliability.png"
    return plots
