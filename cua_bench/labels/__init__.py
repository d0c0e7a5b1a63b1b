"""Human labels: CSV import and export, and ground truth from the checker and labels."""

from __future__ import annotations

from cua_bench.labels.csv_io import (
    BASES,
    LABEL_COLUMNS,
    LabelImport,
    export_labels,
    import_labels,
    labels_csv_text,
    parse_labels_csv,
)
from cua_bench.labels.truth import TRUTH_RULES, Truth, cohen_kappa, resolve_truth

__all__ = [
    "BASES",
    "LABEL_COLUMNS",
    "TRUTH_RULES",
    "LabelImport",
    "Truth",
    "cohen_kappa",
    "export_labels",
    "import_labels",
    "labels_csv_text",
    "parse_labels_csv",
    "resolve_truth",
]
