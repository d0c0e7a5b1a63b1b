"""The ``openai`` judge: a vision-language model behind an OpenAI-compatible chat
completions server (vLLM, SGLang, TGI, or OpenAI itself).

Each episode is one request: a user message holding the judged frame (the last one, as a
base64 data URL) and the rendered prompt (instruction and OS filled in). The reply is
read by :func:`cua_bench.judges.parsing.parse_verdict`; a reply with no verdict, a body
that is not a chat completion, or an episode with no frame is an abstention (the raw text
is kept), never a crash. A request that still fails after its retries (a timeout, a
refused connection, HTTP 429 / 5xx; other 4xx at once) raises a :class:`CuaBenchError`
naming the base URL, the HTTP status and the episode, so ``cua-bench judge`` stops with
one line and the batches written before stay written.

Arguments (``--judge-arg KEY=VALUE``): ``base_url`` (required, e.g.
``http://localhost:8000/v1``), ``model`` (required), ``prompt`` (``paper``),
``concurrency`` (4 requests in flight), ``timeout`` (60 s per request), ``retries`` (3),
``backoff`` (1 s: the first retry's delay, doubled each retry, with jitter seeded by the
episode id; a 429's ``Retry-After`` replaces it), ``api_key_env`` (``OPENAI_API_KEY``:
the NAME of the variable holding the key), ``temperature`` (0), ``max_tokens`` (128),
``abstain_as`` (``no``, as the paper counts unparseable output).

The identity holds what changes a verdict: the model, the prompt's identity (version
and text hash), the decoding, ``abstain_as``, the base URL and the message layout. The
key is read once, sent only as the Bearer header, and kept out of the identity, the
``repr`` and every message; concurrency, timeout and retries change no verdict, so a
rerun with other values resumes the same verdicts.
"""

from __future__ import annotations

import base64
import json
import re
from concurrent.futures import ThreadPoolExecutor
from typing import Any

from cua_bench.chat import (  # noqa: F401 (re-exported: the judge's tests use them)
    MAX_RETRY_AFTER,
    NO_KEY,
    ChatClient,
    ChatRequestError,
    retry_after_seconds,
)
from cua_bench.judges.base import BaseJudge, JudgeInput, JudgeOutput
from cua_bench.judges.parsing import parse_verdict
from cua_bench.judges.prompts import PromptError, load_prompt
from cua_bench.judges.registry import JudgeArgError, Param, parse_args, register_judge
from cua_bench.schema import JudgeIdentity
from cua_bench.screenshots import image_format, viewable

MESSAGE_LAYOUT = "user[image_url(final frame),text(prompt)]-v1"
"""How a request is laid out (in the identity: changing it may change verdicts)."""
MULTI_FRAME_LAYOUT = "user[image_url x K (oldest first),text(frames note + prompt)]-v1"
"""The layout with ``frames`` = K > 1."""
FRAMES_NOTE = (
    "You are shown the last {k} screenshots of the episode, oldest first; the last one is "
    "the screen after the agent's last action. Where the rules below say 'the "
    "screenshot', use all of them.\n\n"
)
MAX_RAW = 4000
"""Characters of a malformed response body kept as the raw output."""

_ENV_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


class JudgeRequestError(ChatRequestError):
    """A judge request failed after its retries (or at once, for a client error)."""


def image_data_url(frame: bytes) -> str:
    """``data:image/...;base64,...`` of a frame: PNG, WebP and JPEG as they are, any
    other format (a ``qoi`` or ``tga`` log's frames) converted to PNG, which every server takes."""
    data = viewable(frame)
    mime = f"image/{image_format(data)}"
    return f"data:{mime};base64,{base64.b64encode(data).decode('ascii')}"


def reply_text(body: str) -> str | None:
    """The first choice's message text of a chat completion body, or None when the body
    is not one (not JSON, no choices, no text content)."""
    try:
        data = json.loads(body)
    except (ValueError, RecursionError):
        return None
    if not isinstance(data, dict):
        return None
    choices = data.get("choices")
    if not isinstance(choices, list) or not choices or not isinstance(choices[0], dict):
        return None
    message = choices[0].get("message")
    content = message.get("content") if isinstance(message, dict) else None
    if isinstance(content, list):  # some servers return content parts
        parts = [p.get("text") for p in content if isinstance(p, dict)]
        content = "".join(p for p in parts if isinstance(p, str)) if parts else None
    return content if isinstance(content, str) else None


@register_judge("openai")
class OpenAIJudge(BaseJudge):
    """A model behind an OpenAI-compatible chat completions server (module docstring)."""

    name = "openai"
    needs_frames = True
    params = (
        Param("base_url", str, help="server URL ending in /v1 (required)"),
        Param("model", str, help="model name the server serves (required)"),
        Param("prompt", str, default="paper", help="prompt name or version (paper-v1)"),
        Param("concurrency", int, default=4, lo=1, hi=256, help="requests in flight"),
        Param("timeout", float, default=60.0, lo=0.001, hi=3600.0, help="seconds per request"),
        Param("retries", int, default=3, lo=0, hi=20, help="retries of a failed request"),
        Param("backoff", float, default=1.0, lo=0.0, hi=60.0, help="first retry delay (s)"),
        Param("api_key_env", str, default="OPENAI_API_KEY", help="NAME of the key variable"),
        Param("temperature", float, default=0.0, lo=0.0, hi=2.0, help="sampling temperature"),
        Param("max_tokens", int, default=128, lo=1, hi=32768, help="reply token limit"),
        Param("abstain_as", str, default="no", help="no, yes or drop"),
        Param("frames", int, default=1, lo=1, hi=16, help="last K frames shown (1: final only)"),
    )

    def __init__(self, args: dict[str, Any] | None = None) -> None:
        self.args = {**parse_args(self.params, {}), **(args or {})}
        for key in ("base_url", "model"):
            if not self.args.get(key):
                raise JudgeArgError(f"judge openai: {key} is required (--judge-arg {key}=...)")
        if self.args["abstain_as"] not in ("no", "yes", "drop"):
            raise JudgeArgError(
                f"judge argument abstain_as: {self.args['abstain_as']!r} is not no, yes or drop"
            )
        if not _ENV_NAME.match(self.args["api_key_env"]):
            # Never echo the value: a user may have pasted the key itself here.
            raise JudgeArgError(
                "judge argument api_key_env: not an environment variable name "
                "(give the NAME of the variable that holds the key, not the key)"
            )
        try:
            self.prompt = load_prompt(self.args["prompt"])
        except PromptError as err:
            raise JudgeArgError(f"judge argument prompt: {err}") from None
        self.base_url = self.args["base_url"].rstrip("/")
        self.model = self.args["model"]
        self.frames = self.args["frames"]
        extra: dict[str, Any] = {
            "base_url": self.base_url,
            "api": "chat.completions",
            "layout": MESSAGE_LAYOUT,
        }
        if self.frames > 1:  # K = 1 keeps the identity (and verdicts) it always had
            extra.update(frames=self.frames, layout=MULTI_FRAME_LAYOUT)
        self._identity = JudgeIdentity(
            model=self.model,
            prompt_version=self.prompt.identity,
            decoding={
                "temperature": self.args["temperature"],
                "max_tokens": self.args["max_tokens"],
            },
            abstain_as=self.args["abstain_as"],
            extra=extra,
        )
        self._chat = ChatClient(
            self.base_url,
            self.model,
            api_key_env=self.args["api_key_env"],
            timeout=self.args["timeout"],
            retries=self.args["retries"],
            backoff=self.args["backoff"],
            who="judge openai",
            error=JudgeRequestError,
        )

    def __repr__(self) -> str:
        return f"OpenAIJudge(base_url={self.base_url!r}, model={self.model!r}, prompt={self.prompt.identity!r})"

    def identity(self) -> JudgeIdentity:
        return self._identity

    def judge_id(self) -> str:
        return self._identity.judge_id()

    def messages(self, item: JudgeInput) -> list[dict[str, Any]]:
        """The chat messages of one episode (its last frame must exist)."""
        text = self.prompt.render(item.instruction, item.os)
        shown = item.frames[-self.frames :]
        if len(shown) > 1:
            text = FRAMES_NOTE.format(k=len(shown)) + text
        images = [{"type": "image_url", "image_url": {"url": image_data_url(f)}} for f in shown]
        return [{"role": "user", "content": [*images, {"type": "text", "text": text}]}]

    def judge(self, batch: list[JudgeInput]) -> list[JudgeOutput]:
        if not batch:
            return []
        pool = ThreadPoolExecutor(min(self.args["concurrency"], len(batch)), "openai-judge")
        futures = [pool.submit(self._one, item) for item in batch]
        try:
            outputs = [f.result() for f in futures]
        except BaseException:
            # Stop at the first failure: queued episodes are not sent.
            pool.shutdown(wait=False, cancel_futures=True)
            raise
        pool.shutdown()
        return outputs

    def _one(self, item: JudgeInput) -> JudgeOutput:
        if not item.frames:
            return JudgeOutput("abstain", None, None)
        body = self._request(item)
        text = reply_text(body)
        if text is None:
            return JudgeOutput("abstain", None, body[:MAX_RAW])
        return JudgeOutput(parse_verdict(text).verdict, None, text)

    def _request(self, item: JudgeInput) -> str:
        """The response body of one episode's request, retried as the arguments say."""
        return self._chat.complete(
            self.messages(item),
            key=item.episode_id,
            what=f"episode {item.episode_id}",
            temperature=self.args["temperature"],
            max_tokens=self.args["max_tokens"],
        )

    def _delay(self, episode_id: str, attempt: int, retry_after: float | None) -> float:
        return self._chat.delay(episode_id, attempt, retry_after)
