"""Parsed catalog YAML, cached as JSON by the sha256 of the file's text.

Building Python objects from YAML is the slowest part of loading a catalog (about half
a second for the shipped one, even with libyaml's parser); ``json.loads`` of the same
data takes a hundredth of that, so light commands (``tasks list``, ``tasks show``)
answer at once. The cache is keyed by content, so an edited file is parsed again; only
data that JSON holds exactly is cached (a YAML date or a non-string key is not); the
cache is plain JSON, never pickled, and any failure to read or write it just parses
the file. ``$CUA_BENCH_CACHE`` moves it (default ``$XDG_CACHE_HOME/cua-bench`` or
``~/.cache/cua-bench``); ``CUA_BENCH_CACHE=off`` turns it off.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

from cua_bench.io import atomic_write_bytes

VERSION = "yaml-json-1"
"""Part of every key: bump it when what the loader builds from YAML changes."""


def cache_dir() -> Path | None:
    """Where parsed files go; None when caching is off."""
    where = os.environ.get("CUA_BENCH_CACHE")
    if where == "off":
        return None
    if where:
        return Path(where) / "yaml"
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return Path(base) / "cua-bench" / "yaml"


def _exact_in_json(data: Any, budget: int) -> bool:
    """Whether ``data`` survives a JSON round trip unchanged (types included) and has at
    most ``budget`` values once YAML aliases are expanded (JSON repeats what an alias
    shares: a few aliases nested ten deep are billions of values)."""
    stack = [data]
    while stack:
        budget -= 1
        if budget < 0:
            return False
        item = stack.pop()
        if item is None or isinstance(item, bool | str | int):
            continue
        if isinstance(item, float):
            if item != item or item in (float("inf"), float("-inf")):
                return False
        elif isinstance(item, list):
            stack.extend(item)
        elif isinstance(item, dict):
            if not all(isinstance(k, str) for k in item):
                return False
            stack.extend(item.values())
        else:
            return False  # dates, bytes, sets: parse them every time
    return True


def load_cached(text: str, parse: Callable[[str], Any]) -> Any:
    """``parse(text)``, from the cache when this text was parsed before."""
    root = cache_dir()
    if root is None:
        return parse(text)
    key = hashlib.sha256(f"{VERSION}\0{text}".encode()).hexdigest()
    path = root / f"{key}.json"
    with contextlib.suppress(OSError, ValueError, RecursionError):
        return json.loads(path.read_bytes())
    data = parse(text)
    if _exact_in_json(data, budget=len(text) + 10_000):
        with contextlib.suppress(OSError, ValueError, RecursionError):
            path.parent.mkdir(parents=True, exist_ok=True)
            atomic_write_bytes(path, json.dumps(data, separators=(",", ":")).encode())
    return data
