"""``python -m cua_bench.cli`` runs the ``cua-bench`` command."""

from cua_bench.console import main

main()
