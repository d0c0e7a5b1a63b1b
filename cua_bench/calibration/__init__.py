"""The statistics of judge calibration (DESIGN.md section 3): error rates with
intervals, ``--from-confusion`` parsing, reward corrections, empirical-Bayes shrinkage
and task-level bootstraps. Pure functions; no I/O, no CLI.
"""

from cua_bench.calibration.bootstrap import (
    BootstrapRates,
    bootstrap_episodes,
    bootstrap_tasks,
    task_counts,
)
from cua_bench.calibration.confusion import (
    FRACTION_TOLERANCE,
    PER_CLASS_ROWS_ASSUMPTION,
    ConfusionSpec,
    parse_confusion,
    rates_from_confusion,
)
from cua_bench.calibration.correct import (
    correct_with,
    corrected_reward,
    raw_scaled_reward,
    soft_corrected_reward,
)
from cua_bench.calibration.plots import plot_confusion_heatmaps, plot_reliability
from cua_bench.calibration.probability import (
    ProbabilityMetrics,
    ReliabilityBins,
    SoftMeans,
    brier_score,
    ece,
    probability_metrics,
    reliability_bins,
    soft_means,
)
from cua_bench.calibration.rates import (
    CalibrationError,
    Interval,
    JudgeRates,
    RateEstimate,
    beta_interval,
    judge_rates,
    wilson_interval,
)
from cua_bench.calibration.shrinkage import (
    Shrinkage,
    ShrunkJudgeRates,
    ShrunkRate,
    shrink_judge_rates,
    shrink_rates,
)

__all__ = [
    "FRACTION_TOLERANCE",
    "PER_CLASS_ROWS_ASSUMPTION",
    "BootstrapRates",
    "CalibrationError",
    "ConfusionSpec",
    "Interval",
    "JudgeRates",
    "ProbabilityMetrics",
    "RateEstimate",
    "ReliabilityBins",
    "Shrinkage",
    "ShrunkJudgeRates",
    "ShrunkRate",
    "SoftMeans",
    "beta_interval",
    "bootstrap_episodes",
    "bootstrap_tasks",
    "brier_score",
    "correct_with",
    "corrected_reward",
    "ece",
    "judge_rates",
    "parse_confusion",
    "plot_confusion_heatmaps",
    "plot_reliability",
    "probability_metrics",
    "rates_from_confusion",
    "raw_scaled_reward",
    "reliability_bins",
    "shrink_judge_rates",
    "shrink_rates",
    "soft_corrected_reward",
    "soft_means",
    "task_counts",
    "wilson_interval",
]
