"""Policies: scripted ones for data collection; model policies come with the trainer."""

from __future__ import annotations

from typing import Any

from cua_bench.policies.base import Policy, PolicyOutput
from cua_bench.policies.scripted import NearMissPolicy, OraclePolicy, RandomPolicy
from cua_bench.policies.text import TextPolicy, replay
from cua_bench.tasks.perturb import perturb_task

POLICIES = ("oracle", "random", "near-miss")


def make_policy(
    name: str, *, epsilon: float = 0.0, max_steps: int | None = None, **_: Any
) -> Policy:
    """A policy by its CLI name."""
    if name == "oracle":
        return OraclePolicy(epsilon=epsilon)
    if name == "random":
        return RandomPolicy()
    if name == "near-miss":
        return NearMissPolicy(max_steps=max_steps)
    raise ValueError(f"unknown policy {name!r}; choose from {', '.join(POLICIES)}")


__all__ = [
    "POLICIES",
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
