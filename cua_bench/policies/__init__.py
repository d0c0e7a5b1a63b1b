"""Policies: scripted ones for data collection (oracle, random, near miss) and policies
named by a spec, each built once per worker: ``pixel:CHECKPOINT`` (the pixel
actor-critic of ``cua_bench.policies.pixel``), ``openai:MODEL@BASE_URL`` (a UI-TARS
model behind vLLM, :mod:`cua_bench.policies.remote`) and ``module:callable`` (any Python
agent, :mod:`cua_bench.policies.external`)."""

from __future__ import annotations

from typing import Any

from cua_bench.policies.base import Policy, PolicyOutput
from cua_bench.policies.external import SPEC, CallablePolicy, load_callable
from cua_bench.policies.remote import OpenAIPolicy, parse_spec
from cua_bench.policies.scripted import NearMissPolicy, OraclePolicy, RandomPolicy
from cua_bench.policies.text import TextPolicy, replay
from cua_bench.tasks.perturb import perturb_task

POLICIES = ("oracle", "random", "near-miss")
MODEL_POLICIES = ("pixel:CHECKPOINT", "openai:MODEL@BASE_URL", "module:callable")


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
    if kind == "openai" and sep:
        parse_spec(spec)  # a malformed spec is named before any worker starts
        return spec
    if sep and SPEC.match(spec):
        load_callable(spec)  # a missing module or attribute is named now, not per worker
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
    if name.startswith("openai:"):
        return OpenAIPolicy(name)
    if SPEC.match(name):
        return CallablePolicy(name)
    known = ", ".join((*POLICIES, *MODEL_POLICIES))
    raise ValueError(f"unknown policy {name!r}; choose from {known}")


__all__ = [
    "CallablePolicy",
    "MODEL_POLICIES",
    "POLICIES",
    "check_policy_spec",
    "NearMissPolicy",
    "OpenAIPolicy",
    "OraclePolicy",
    "Policy",
    "PolicyOutput",
    "RandomPolicy",
    "TextPolicy",
    "make_policy",
    "perturb_task",
    "replay",
]
