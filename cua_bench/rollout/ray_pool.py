"""Rollout workers as Ray actors, for runs spread over a cluster."""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator
from typing import Any

from cua_bench.errors import CuaBenchError, first_line
from cua_bench.rollout.supervisor import RolloutInterrupted, WorkerFailed
from cua_bench.rollout.worker import EpisodeSummary, RayEpisodeWorker, RolloutConfig, WorkItem


def import_ray() -> Any:
    """The ray module, or a clear error naming the extra that installs it."""
    try:
        import ray
    except ImportError:
        raise CuaBenchError("--ray needs Ray: pip install 'cua-bench[ray]'") from None
    return ray


def connect_ray(address: str, workers: int) -> bool:
    """Connect to Ray (a cluster address, ``auto``, or ``local`` to start one here with
    ``workers`` CPUs); True when this call started the connection (the caller shuts it
    down), False when one was already open."""
    ray = import_ray()
    if ray.is_initialized():
        return False
    try:
        ray.init(
            address=None if address == "local" else address,
            num_cpus=workers if address == "local" else None,
            include_dashboard=False,
            log_to_driver=False,
            ignore_reinit_error=True,
        )
    except (ConnectionError, RuntimeError, ValueError) as err:
        raise CuaBenchError(
            f"--ray {address}: cannot connect to a Ray cluster ({first_line(err)}); "
            "start one with `ray start --head`, or use --ray local"
        ) from None
    return True


@contextlib.contextmanager
def ray_session(address: str, workers: int) -> Iterator[None]:
    """:func:`connect_ray` before anything is written; shut down what it started."""
    started_here = connect_ray(address, workers)
    try:
        yield
    finally:
        if started_here:
            import_ray().shutdown()


def run_ray(
    config: RolloutConfig,
    items: list[WorkItem],
    workers: int,
    on_done: Callable[[EpisodeSummary], None],
) -> None:
    """Run ``items`` on ``workers`` Ray actors (inside :func:`ray_session`)."""
    ray = import_ray()
    from ray.util import ActorPool

    actor_cls = ray.remote(num_cpus=1)(RayEpisodeWorker)
    actors = [actor_cls.remote(config) for _ in range(workers)]
    try:
        for summary in ActorPool(actors).map_unordered(lambda a, item: a.run.remote(item), items):
            on_done(summary)
    except KeyboardInterrupt:
        raise RolloutInterrupted("interrupted") from None
    except ray.exceptions.RayError as err:
        raise WorkerFailed(f"a Ray worker failed: {first_line(err)}") from None
    finally:
        # dead actors' partial shards are finished by the next resume
        with contextlib.suppress(Exception):
            ray.get([a.close.remote() for a in actors], timeout=30)
