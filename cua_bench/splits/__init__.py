"""Split assignment, split pins and the task dataset in the Hub's layout."""

from cua_bench.splits.assign import HOLDOUTS, assign_splits, assignment_table, with_splits
from cua_bench.splits.build import BuildResult, build_splits, catalog_digest, write_task_dataset
from cua_bench.splits.card import AUTHOR_SPLIT_NAMES, card_data, render_task_card
from cua_bench.splits.history import Snapshot, content_digest, read_snapshot
from cua_bench.splits.load import read_tasks
from cua_bench.splits.pins import PINS_FILE, SplitPins, plan_pins, read_pins

__all__ = [
    "AUTHOR_SPLIT_NAMES",
    "HOLDOUTS",
    "PINS_FILE",
    "BuildResult",
    "Snapshot",
    "SplitPins",
    "assign_splits",
    "assignment_table",
    "build_splits",
    "card_data",
    "catalog_digest",
    "content_digest",
    "plan_pins",
    "read_pins",
    "read_snapshot",
    "read_tasks",
    "render_task_card",
    "with_splits",
    "write_task_dataset",
]
