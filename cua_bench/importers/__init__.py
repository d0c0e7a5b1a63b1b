"""Importers: task descriptions from OmniAct, GUI-World and GUIDE into Task rows.

Each importer reads a dataset as its authors release it from a local path and yields
:class:`cua_bench.schema.Task` records (no checker, ``split`` unset, no siblings);
:func:`import_source` runs one and removes duplicates, :func:`merge_imported` adds the
results to a task list (deduplicated by normalized instruction) for ``build-splits``.

How to add an importer: see CONTRIBUTING.md.
"""

from cua_bench.actions.pyautogui import ScriptError, parse_script
from cua_bench.importers.apps import AppIndex, AppMatch, slug
from cua_bench.importers.archive import SafeArchive, unsafe_member
from cua_bench.importers.base import (
    IMPORTER_VERSION,
    PUBLISH_OPT_IN_KEY,
    ImportDataError,
    ImportIssue,
    ImportResult,
    RecordError,
    Report,
    requires_publish_opt_in,
)
from cua_bench.importers.dedup import SOURCE_ORDER, dedup_key, merge_imported, unique_tasks
from cua_bench.importers.gui_world import read_gui_world
from cua_bench.importers.guide import read_guide
from cua_bench.importers.omniact import parse_task_file, read_omniact
from cua_bench.importers.registry import (
    IMPORTERS,
    SOURCE_NAMES,
    Importer,
    import_source,
    source_name,
)
from cua_bench.importers.session_log import (
    ImportOptions,
    SessionImport,
    SessionLogError,
    import_session_logs,
    read_session,
)

__all__ = [
    "IMPORTERS",
    "IMPORTER_VERSION",
    "PUBLISH_OPT_IN_KEY",
    "SOURCE_NAMES",
    "SOURCE_ORDER",
    "AppIndex",
    "AppMatch",
    "ImportDataError",
    "ImportIssue",
    "ImportOptions",
    "ImportResult",
    "Importer",
    "RecordError",
    "Report",
    "SafeArchive",
    "ScriptError",
    "SessionImport",
    "SessionLogError",
    "dedup_key",
    "import_session_logs",
    "import_source",
    "merge_imported",
    "parse_script",
    "parse_task_file",
    "read_gui_world",
    "read_guide",
    "read_omniact",
    "read_session",
    "requires_publish_opt_in",
    "slug",
    "source_name",
    "unique_tasks",
    "unsafe_member",
]
