"""Environments by the short names the CLI uses, with their versioned gymnasium ids.

An environment may be named by its short name (``sim``), its gymnasium id
(``cua-bench/sim-v0``) or that id without the namespace (``sim-v0``).
"""

from __future__ import annotations

from typing import Any

from cua_bench.errors import CuaBenchError

ENVIRONMENTS = {"sim": "cua-bench/sim-v0"}


def resolve_env(name: str) -> str:
    """The short name of an environment given by any of its names."""
    for short, gym_id in ENVIRONMENTS.items():
        if name in (short, gym_id, gym_id.split("/", 1)[-1]):
            return short
    choices = ", ".join(f"{short} ({gym_id})" for short, gym_id in ENVIRONMENTS.items())
    raise CuaBenchError(f"unknown environment {name!r}; choose from {choices}")


def env_id(name: str) -> str:
    return ENVIRONMENTS[resolve_env(name)]


def make_env(name: str, **kwargs: Any) -> Any:
    """A fresh environment (unwrapped: rollouts enforce their own step budget)."""
    if resolve_env(name) == "sim":
        from cua_bench.envs.sim import SimDesktopEnv

        return SimDesktopEnv(**kwargs)
    raise CuaBenchError(f"environment {name!r} is registered but cannot be built here")


def supported_apps(name: str) -> tuple[str, ...]:
    """The apps whose tasks environment ``name`` can run."""
    if resolve_env(name) == "sim":
        from cua_bench.envs.sim import SUPPORTED_APPS

        return tuple(sorted(SUPPORTED_APPS))
    return ()


def supports(name: str, app: str) -> bool:
    """Whether environment ``name`` can run tasks of ``app``."""
    return app in supported_apps(name)
