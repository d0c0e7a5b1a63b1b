"""``module:callable``: any Python agent as a policy.

The spec names an importable module and an attribute of it (``my_agents:agent``,
``pkg.agents:Agent``). A class is instantiated once (with no arguments) per worker, a
function is used as it is. Each step it is called with the observation
(``{"screenshot": HxWx3 uint8 array, "instruction": str}``) and returns an
:class:`~cua_bench.schema.Action`, a dict of its fields, or text in the UI-TARS action
format (``click(point='<point>x y</point>')``, ...), whose coordinates are pixels of the
screenshot it was given. If the agent has a ``reset(task)`` method, it is called at
the start of every episode with the :class:`~cua_bench.schema.Task`.

Only code the user names runs here; nothing read from a dataset is ever imported.
"""

from __future__ import annotations

import importlib
import re
from typing import Any

from cua_bench.actions import CoordinateSpace, parse_action
from cua_bench.errors import CuaBenchError
from cua_bench.policies.base import PolicyOutput
from cua_bench.schema import Action, Task

SPEC = re.compile(r"(?P<module>[A-Za-z_][\w.]*):(?P<attr>[A-Za-z_][\w.]*)\Z")


def load_callable(spec: str) -> Any:
    """The object ``module:attr`` names (a clear error when it cannot be imported)."""
    match = SPEC.match(spec)
    if not match:
        raise CuaBenchError(f"--policy {spec!r}: not a module:callable spec")
    try:
        target: Any = importlib.import_module(match["module"])
    except ImportError as err:
        raise CuaBenchError(f"--policy {spec}: cannot import {match['module']} ({err})") from None
    for part in match["attr"].split("."):
        if not hasattr(target, part):
            raise CuaBenchError(f"--policy {spec}: {match['module']} has no {match['attr']}")
        target = getattr(target, part)
    if not callable(target):
        raise CuaBenchError(f"--policy {spec}: {match['attr']} is not callable")
    return target


class CallablePolicy:
    """A Python agent named ``module:callable`` (see the module docstring)."""

    def __init__(self, spec: str) -> None:
        target = load_callable(spec)
        self.agent = target() if isinstance(target, type) else target
        self.policy_id = spec
        self.config: dict[str, Any] = {"policy": "callable", "spec": spec}
        self._queue: list[PolicyOutput] = []

    def reset(self, task: Task, env: Any, seed: int) -> None:
        self._queue = []
        reset = getattr(self.agent, "reset", None)
        if callable(reset):
            reset(task)

    def act(self, observation: dict[str, Any]) -> PolicyOutput:
        if self._queue:
            return self._queue.pop(0)
        answer = self.agent(observation)
        if isinstance(answer, Action):
            return PolicyOutput(answer)
        if isinstance(answer, dict):
            try:
                return PolicyOutput(Action.model_validate(answer))
            except ValueError as err:
                return PolicyOutput(Action(kind="noop"), parse_error=f"bad action dict: {err}")
        if isinstance(answer, str):
            h, w = observation["screenshot"].shape[:2]
            parsed = parse_action(answer, "uitars", CoordinateSpace.screen(w, h))
            first, *rest = parsed.actions
            self._queue = [PolicyOutput(a, raw_output=answer, thought=parsed.thought) for a in rest]
            return PolicyOutput(
                first, raw_output=answer, thought=parsed.thought, parse_error=parsed.error
            )
        return PolicyOutput(
            Action(kind="noop"),
            parse_error=f"the agent returned {type(answer).__name__}, not an Action or text",
        )
