"""Policies: scripted ones for data collection (oracle, random, near miss) and model
policies named by a spec: ``pixel:CHECKPOINT`` (the pixel actor-critic of
``cua_bench.policies.pixel``, loaded once per worker)."""

from __future__ import annotations

from typing import Any

from cua_bench.policies.base import Policy, PolicyOutput
from cua_bench.policies.scripted import NearMissPolicy, OraclePolicy, RandomPolicy
from cua_bench.policies.text import TextPolicy, replay
from cua_bench.tasks.perturb import perturb_task

POLICIES = ("oracle", "random", "near-miss")
MODEL_POLICIES = ("pixel:CHECKPOINT",)


def check_policy_spec(spec: str) -> str:
    """``spec`` if it names a policy (a scripted name or ``pixel:PATH`` of an existing
    checkpoint directory), else a CuaBenchError listing what is accepted."""
    from pathlib import Path

    from cua_bench.errors import CuaBenchError

    if spec in POLICIES:
        return spec
    kind, sep, rest = spec.partition(":")
    if kind == "pixel" and sep and rest:
        if not (Path(rest) / "config.json").is_file():
            raise CuaBenchError(f"--policy {spec}: {rest} is not a pixel policy checkpoint")
        return spec
    known = ", ".join((*POLICIES, *MODEL_POLICIES))
    raise CuaBenchError(f"--policy {spec!r}: unknown policy; choose from {known}")


def make_policy(
    name: str, *, epsilon: float = 0.0, max_steps: int | None = None, **_: Any
) -> Policy:
    """A policy by its CLI name or spec (``pixel:CHECKPOINT``)."""
    if name == "oracle":
        return OraclePolicy(epsilon=epsilon)
    if name == "random":
        return RandomPolicy()
    if name == "near-miss":
        return NearMissPolicy(max_steps=max_steps)
    if name.startswith("pixel:"):
        from cua_bench.policies.pixel import PixelPolicy

        return PixelPolicy.load(name.split(":", 1)[1], max_steps=max_steps)
    known = ", ".join((*POLICIES, *MODEL_POLICIES))
    raise ValueError(f"unknown policy {name!r}; choose from {known}")


__all__ = [
    "MODEL_POLICIES",
    "POLICIES",
    "check_policy_spec",
    "NearMissPolicy",
    "OraclePolicy",
    "Policy",
    "PolicyOutput",
    "RandomPolicy",
    "TextPolicy",
    "make_policy",
    "perturb_task",
    "replay",
]
