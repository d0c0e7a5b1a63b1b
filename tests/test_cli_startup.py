"""Light commands start at once: they never import the heavy libraries (``datasets``
alone took 1.7 s before every command). ``benchmarks/bench_cli_start.py`` times them."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

HEAVY = ("datasets", "pyarrow", "pandas", "torch", "transformers", "ray", "PIL", "numpy",
         "gymnasium", "cua_bench.schema", "cua_bench.envs.sim")  # fmt: skip

PROBE = """
import json, sys
from cua_bench.cli import main
try:
    main({args!r}, standalone_mode=False)
except SystemExit:
    pass
print("LOADED " + json.dumps([m for m in {heavy!r} if m in sys.modules]))
"""


@pytest.mark.parametrize(
    "args",
    [
        ["--help"],
        ["rollout", "--help"],
        ["finetune", "--help"],
        ["judge", "--help"],
        ["tasks", "list"],
        ["tasks", "list", "--json"],
    ],
)
def test_a_light_command_imports_no_heavy_library(args, tmp_path):
    env = {"CUA_BENCH_CACHE": str(tmp_path / "cache"), "PATH": "/usr/bin:/bin"}
    for _ in range(2):  # the second run reads the parsed catalog from the cache
        res = subprocess.run(
            [sys.executable, "-c", PROBE.format(args=args, heavy=HEAVY)],
            capture_output=True, text=True, env=env, timeout=60,
        )  # fmt: skip
        assert res.returncode == 0, res.stderr
        line = next(ln for ln in res.stdout.splitlines() if ln.startswith("LOADED "))
        assert json.loads(line.removeprefix("LOADED ")) == [], args
