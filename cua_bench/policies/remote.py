"""``openai:MODEL@BASE_URL``: a UI-TARS-style model behind an OpenAI-compatible server
(a UI-TARS 1.5 checkpoint served by vLLM is the paper's policy).

Each step is one chat request: our wording of UI-TARS's computer-use prompt with the
instruction, then the last ``history`` steps (each screenshot as a user turn and the
model's reply as an assistant turn), then the current screenshot. The reply is parsed
by the UI-TARS parser (``Thought: ...`` / ``Action: click(point='<point>x y</point>')``,
...) in an explicit coordinate space; an unparseable reply is a ``noop`` step with its
parse error. A request that fails after its retries ends the episode as an error
(recorded, never scored; ``rollout --resume --retry-errors`` runs it again).

Options follow the URL after ``#``, comma-separated:
``openai:ByteDance-Seed/UI-TARS-1.5-7B@http://localhost:8000/v1#space=uitars-1.5,history=5``

- ``space``: ``uitars-1.5`` (default: absolute pixels of the image as Qwen2.5-VL's
  smart_resize gives it to the model, UI-TARS 1.5's min/max pixels), ``relative``
  (0-1000, UI-TARS v1) or ``screen`` (screenshot pixels);
- ``history`` (5), ``temperature`` (0), ``max_tokens`` (512), ``timeout`` (120 s),
  ``retries`` (3), ``api_key_env`` (``OPENAI_API_KEY``: the NAME of the variable).
"""

from __future__ import annotations

import re
from collections import deque
from typing import Any

from cua_bench.actions import CoordinateSpace, parse_action
from cua_bench.errors import CuaBenchError
from cua_bench.policies.base import PolicyOutput
from cua_bench.schema import Task

PROMPT_VERSION = "uitars-computer-v1"
PROMPT = """You are a GUI agent. You are given a task, your recent screenshots and actions, \
and the current screenshot. Choose the next action that brings the task closer to done.

## Output Format
Thought: a short plan, then the next action and its target element in one sentence.
Action: one action from the action space.

## Action Space
click(point='<point>x y</point>')
left_double(point='<point>x y</point>')
right_single(point='<point>x y</point>')
drag(start_point='<point>x1 y1</point>', end_point='<point>x2 y2</point>')
hotkey(key='ctrl c')
type(content='text')  # end the content with \\n to submit it
scroll(point='<point>x y</point>', direction='down or up or right or left')
wait()  # wait 5 s and look again
finished(content='a short summary')  # the task is done

## User Instruction
{instruction}
"""
SPACES = ("uitars-1.5", "relative", "screen")
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")
_DEFAULTS: dict[str, Any] = {
    "space": "uitars-1.5",
    "history": 5,
    "temperature": 0.0,
    "max_tokens": 512,
    "timeout": 120.0,
    "retries": 3,
    "api_key_env": "OPENAI_API_KEY",
}


def parse_spec(spec: str) -> tuple[str, str, dict[str, Any]]:
    """(model, base URL, options) of ``openai:MODEL@BASE_URL[#k=v,...]``."""
    body = spec.removeprefix("openai:")
    target, _, extra = body.partition("#")
    model, sep, base_url = target.partition("@")
    if not (model and sep and base_url.startswith(("http://", "https://"))):
        raise CuaBenchError(
            f"--policy {spec!r}: expected openai:MODEL@BASE_URL (e.g. "
            "openai:ByteDance-Seed/UI-TARS-1.5-7B@http://localhost:8000/v1)"
        )
    options = dict(_DEFAULTS)
    for item in filter(None, (p.strip() for p in extra.split(","))):
        key, eq, value = item.partition("=")
        if not eq or key not in _DEFAULTS:
            raise CuaBenchError(
                f"--policy {spec!r}: unknown option {item!r}; options: {', '.join(_DEFAULTS)}"
            )
        kind = type(_DEFAULTS[key])
        try:
            options[key] = kind(value)
        except ValueError:
            raise CuaBenchError(
                f"--policy {spec!r}: {key}={value!r} is not {kind.__name__}"
            ) from None
    if options["space"] not in SPACES:
        raise CuaBenchError(f"--policy {spec!r}: space must be one of {', '.join(SPACES)}")
    if not _NAME.match(options["api_key_env"]):
        # never echo it: a user may have pasted the key itself
        raise CuaBenchError("--policy: api_key_env must name an environment variable")
    return model, base_url, options


def space_for(name: str, width: int, height: int) -> CoordinateSpace:
    if name == "relative":
        return CoordinateSpace.relative(width, height)
    if name == "screen":
        return CoordinateSpace.screen(width, height)
    return CoordinateSpace.resized(width, height)


class OpenAIPolicy:
    """A model behind an OpenAI-compatible server (see the module docstring); built once
    per worker, reset per episode."""

    def __init__(self, spec: str) -> None:
        from cua_bench.chat import ChatClient

        self.model, self.base_url, self.options = parse_spec(spec)
        o = self.options
        self.chat = ChatClient(
            self.base_url, self.model, api_key_env=o["api_key_env"], timeout=o["timeout"],
            retries=o["retries"], who="policy openai",
        )  # fmt: skip
        self.policy_id = self.model
        self.config: dict[str, Any] = {
            "policy": "openai",
            "model": self.model,
            "base_url": self.base_url,
            "prompt_version": PROMPT_VERSION,
            **{k: v for k, v in o.items() if k not in ("timeout", "retries", "api_key_env")},
        }
        self._task: Task | None = None
        self._turns: deque[tuple[str, str]] = deque(maxlen=max(0, o["history"]))
        self._queue: list[PolicyOutput] = []
        self._step = 0

    def reset(self, task: Task, env: Any, seed: int) -> None:
        self._task, self._queue, self._step = task, [], 0
        self._turns.clear()

    def messages(self, image_url: str) -> list[dict[str, Any]]:
        assert self._task is not None, "act before reset"
        out: list[dict[str, Any]] = [
            {"role": "user", "content": PROMPT.format(instruction=self._task.instruction)}
        ]
        for shot, reply in self._turns:
            out.append({"role": "user", "content": [_image(shot)]})
            out.append({"role": "assistant", "content": reply})
        out.append({"role": "user", "content": [_image(image_url)]})
        return out

    def act(self, observation: dict[str, Any]) -> PolicyOutput:
        if self._queue:
            return self._queue.pop(0)
        from cua_bench.chat import ChatRequestError
        from cua_bench.judges.openai_judge import image_data_url, reply_text
        from cua_bench.screenshots import png_bytes

        shot = observation["screenshot"]
        url = image_data_url(png_bytes(shot))
        body = self.chat.complete(
            self.messages(url),
            key=f"{self._task.task_id if self._task else ''}#{self._step}",
            what=f"step {self._step}",
            temperature=self.options["temperature"],
            max_tokens=self.options["max_tokens"],
        )
        self._step += 1
        text = reply_text(body)
        if text is None:
            raise ChatRequestError(f"policy openai: {self.base_url} sent no chat completion")
        h, w = shot.shape[:2]
        parsed = parse_action(text, "uitars", space_for(self.options["space"], w, h))
        self._turns.append((url, text))
        first, *rest = parsed.actions
        self._queue = [PolicyOutput(a, raw_output=text, thought=parsed.thought) for a in rest]
        return PolicyOutput(
            first, raw_output=text, thought=parsed.thought, parse_error=parsed.error
        )


def _image(url: str) -> dict[str, Any]:
    return {"type": "image_url", "image_url": {"url": url}}
