"""Benchmark: how fast light commands answer (wall seconds, best of ``--repeat`` runs,
each a fresh ``cua-bench`` process), and how fast a taken ``build-splits --out`` is
refused. Target: under 0.5 s each.

The first ``tasks list`` after a catalog edit parses its YAML again (about 0.5 s more);
the figure is the usual case, with the parsed catalog cached
(:mod:`cua_bench.tasks.yaml_cache`).

    python benchmarks/bench_cli_start.py [--repeat 5]
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import tempfile
import time
from pathlib import Path

from rich.console import Console
from rich.table import Table

TARGET_S = 0.5


def best_of(args: list[str], repeat: int) -> tuple[float, int]:
    exe = shutil.which("cua-bench") or "cua-bench"
    times, code = [], 0
    for _ in range(repeat):
        t0 = time.perf_counter()
        code = subprocess.run([exe, *args], capture_output=True).returncode
        times.append(time.perf_counter() - t0)
    return min(times), code


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        taken = Path(tmp) / "tasks"
        taken.mkdir()
        commands = [
            ["--help"],
            ["rollout", "--help"],
            ["finetune", "--help"],
            ["tasks", "list"],
            ["tasks", "list", "--json"],
            ["build-splits", "--out", str(taken)],
        ]
        table = Table(title=f"cua-bench start-up, best of {args.repeat} (s)")
        for col in ("command", "seconds", "exit", "target"):
            table.add_column(col)
        for cmd in commands:
            seconds, code = best_of(cmd, args.repeat)
            shown = " ".join(cmd).replace(str(taken), "TAKEN")
            verdict = "met" if seconds < TARGET_S else "MISSED"
            table.add_row(shown, f"{seconds:.2f}", str(code), f"< {TARGET_S}: {verdict}")
    Console().print(table)


if __name__ == "__main__":
    main()
