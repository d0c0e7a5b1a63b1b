"""Task catalogs, the generator, and the quality rules tasks must pass.

The names below are imported on first use, so reading a catalog (``tasks list``) does
not pay for the generator and the record schema (pyarrow) it imports.
"""

from __future__ import annotations

from cua_bench.lazy import lazy_exports

_EXPORTS = {
    "AppCatalog": "catalog",
    "AppRow": "catalog",
    "Catalog": "catalog",
    "Template": "catalog",
    "catalog_overview": "catalog",
    "load_catalog": "catalog",
    "suggest": "catalog",
    "GENERATOR_VERSION": "generate",
    "TASKS_PER_APP": "generate",
    "GeneratedTask": "generate",
    "LogicalTask": "generate",
    "generate_detailed": "generate",
    "generate_logical": "generate",
    "generate_tasks": "generate",
    "render_task": "generate",
    "stable_seed": "generate",
    "MIN_TEMPLATES": "lint",
    "Problem": "lint",
    "check_generated": "lint",
    "lint_wording": "lint",
    "normalize_instruction": "lint",
}

__all__ = sorted(_EXPORTS)


__getattr__ = lazy_exports(__name__, _EXPORTS, globals())
