"""The ``cua-bench`` console entry point: imports the command group under a Ctrl-C guard.

Importing the commands loads pyarrow, datasets and pandas (about a second); a Ctrl-C in
that second would otherwise print a traceback. Here it is one line and exit 130, as it
is once a command runs (:class:`cua_bench.cli.main.CuaBenchGroup`). This module imports
nothing heavy itself, so the guard is in place before anything slow starts.
"""

from __future__ import annotations

import signal
import sys


def main() -> None:
    try:
        from cua_bench.cli.main import main as group
    except KeyboardInterrupt:
        sys.stderr.write("error: interrupted\n")
        raise SystemExit(130) from None
    try:
        group(prog_name="cua-bench")
    finally:
        # The command is over (its exit code is set): a Ctrl-C while the interpreter
        # shuts down must not turn it into death by SIGINT.
        signal.signal(signal.SIGINT, signal.SIG_IGN)
