"""The trainer's environment slots on Ray actors (``--ray ADDRESS``), for environments
spread over a cluster, and :func:`make_pool`, which picks the trainer's pool.

Same protocol as :class:`~cua_bench.finetune.envpool.ProcessPool`: slot i lives on actor
i mod W, every actor gets its commands before the learner waits for any, and an actor
that dies (``kill -9`` of its process included) or stops answering stops the run with
:class:`~cua_bench.rollout.WorkerFailed`, naming it. The policy stays in the learner:
actors only step environments and return the downscaled screens.
"""

from __future__ import annotations

import contextlib
import os
import signal
from typing import Any

from cua_bench.errors import first_line
from cua_bench.finetune.envpool import (
    EnvSlot,
    LocalPool,
    ProcessPool,
    Reply,
    SlotSpec,
    by_owner,
)
from cua_bench.rollout.ray_pool import connect_ray, import_ray
from cua_bench.rollout.supervisor import WorkerFailed


class EnvSlotsActor:
    """The slots of one actor (made a Ray actor class by :class:`RayPool`)."""

    def __init__(self, spec: SlotSpec, slots: list[int]) -> None:
        # the learner stops its actors; a Ctrl-C to the process group is its business
        with contextlib.suppress(ValueError):  # not the actor's main thread
            signal.signal(signal.SIGINT, signal.SIG_IGN)
        self.envs = {i: EnvSlot(spec) for i in slots}

    def pid(self) -> int:
        return os.getpid()

    def handle(self, commands: dict[int, tuple[Any, ...]]) -> dict[int, Reply]:
        return {i: self.envs[i].handle(cmd) for i, cmd in commands.items()}


class RayPool:
    """Slots spread over ``workers`` Ray actors of one CPU each."""

    def __init__(
        self, spec: SlotSpec, slots: int, workers: int, address: str, *, timeout: float = 600.0
    ) -> None:
        self.ray = import_ray()
        self.n, self.timeout = slots, timeout
        self.started_here = connect_ray(address, workers)
        self.owner = [i % workers for i in range(slots)]
        actor_cls = self.ray.remote(num_cpus=1)(EnvSlotsActor)
        self.actors = [
            actor_cls.remote(spec, [i for i in range(slots) if self.owner[i] == w])
            for w in range(workers)
        ]
        self.pids: list[int | None] = [None] * workers
        for w, actor in enumerate(self.actors):
            self.pids[w] = self._get(w, actor.pid.remote(), "starting")

    def __len__(self) -> int:
        return self.n

    def _fail(self, w: int, what: str) -> WorkerFailed:
        self.close()
        return WorkerFailed(f"environment actor {w} (pid {self.pids[w]}) {what}")

    def _get(self, w: int, ref: Any, doing: str) -> Any:
        exc = self.ray.exceptions
        try:
            return self.ray.get(ref, timeout=self.timeout)
        except exc.GetTimeoutError:
            raise self._fail(w, f"stopped answering ({self.timeout:.0f} s {doing})") from None
        except exc.RayError as err:
            raise self._fail(w, f"died {doing} ({first_line(err)})") from None

    def run(self, commands: dict[int, tuple[Any, ...]]) -> dict[int, Reply]:
        parts = by_owner(self.owner, commands)
        refs = {w: self.actors[w].handle.remote(part) for w, part in parts.items()}
        out: dict[int, Reply] = {}
        for w, ref in refs.items():
            out.update(self._get(w, ref, f"stepping slots {sorted(parts[w])}"))
        return out

    def close(self) -> None:
        for actor in self.actors:
            with contextlib.suppress(Exception):
                self.ray.kill(actor)
        self.actors = []
        if self.started_here:
            with contextlib.suppress(Exception):
                self.ray.shutdown()
            self.started_here = False


def make_pool(
    spec: SlotSpec, slots: int, workers: int, *, timeout: float = 600.0, ray: str = ""
) -> Any:
    """The trainer's pool: a :class:`~cua_bench.finetune.envpool.LocalPool` (``workers``
    0), a :class:`~cua_bench.finetune.envpool.ProcessPool`, or with ``ray`` (an address,
    ``auto`` or ``local``) a :class:`RayPool` of ``workers`` actors (at least one)."""
    if ray:
        return RayPool(spec, slots, max(1, min(workers, slots)), ray, timeout=timeout)
    if workers <= 0:
        return LocalPool(spec, slots)
    return ProcessPool(spec, slots, min(workers, slots), timeout=timeout)


__all__ = ["EnvSlotsActor", "RayPool", "make_pool"]
