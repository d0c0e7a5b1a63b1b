"""A judge for kill tests: the simulated judge (same identity, same verdicts) that sleeps
CUA_TEST_JUDGE_SLEEP seconds per batch, and `cua-bench` run with it registered."""

from __future__ import annotations

import os
import sys
import time

from cua_bench.judges import register_judge
from cua_bench.judges.simulated import SimulatedJudge


@register_judge("slow-simulated")
class SlowSimulatedJudge(SimulatedJudge):
    def judge(self, batch):
        time.sleep(float(os.environ.get("CUA_TEST_JUDGE_SLEEP", "0")))
        return super().judge(batch)


if __name__ == "__main__":
    from cua_bench.cli.main import main

    sys.argv[0] = "cua-bench"
    main()
