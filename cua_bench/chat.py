"""One chat-completions request to an OpenAI-compatible server (vLLM, SGLang, TGI,
OpenAI), with the retries the ``openai`` judge and the ``openai:`` policy share.

A request that fails with a timeout, a refused connection or HTTP 408 / 409 / 429 / 5xx
is retried ``retries`` times: the first retry after ``backoff`` seconds, doubled each
time, with jitter seeded by the request's key (so a rerun waits the same), a 429's
``Retry-After`` replacing it. Other 4xx fail at once. The last failure raises a
:class:`ChatRequestError` naming the URL, what the request was for and the reason;
the API key (read from the variable ``api_key_env`` names, ``EMPTY`` when unset, as
vLLM expects) is sent only as the Bearer header and never appears in a message.
"""

from __future__ import annotations

import hashlib
import os
import random
import time
from datetime import datetime, timezone
from email.utils import parsedate_to_datetime
from typing import Any

from cua_bench.errors import CuaBenchError

NO_KEY = "EMPTY"
"""Bearer token sent when the key variable is unset (vLLM's convention for no key)."""
MAX_RETRY_AFTER = 120.0
"""Longest wait honoured from a ``Retry-After`` header, in seconds."""
RETRY_STATUSES = frozenset({408, 409, 429, 500, 502, 503, 504})


class ChatRequestError(CuaBenchError):
    """A request failed after its retries (or at once, for a client error)."""


def retry_after_seconds(value: str | None) -> float | None:
    """Seconds a ``Retry-After`` header asks for (delta seconds or an HTTP date), capped
    at :data:`MAX_RETRY_AFTER`; None when absent or unreadable."""
    if not value:
        return None
    try:
        seconds = float(value.strip())
    except ValueError:
        try:
            when = parsedate_to_datetime(value)
        except (TypeError, ValueError):
            return None
        if when.tzinfo is None:
            when = when.replace(tzinfo=timezone.utc)
        seconds = (when - datetime.now(timezone.utc)).total_seconds()
    if seconds != seconds:  # NaN
        return None
    return min(max(seconds, 0.0), MAX_RETRY_AFTER)


class ChatClient:
    """Posts chat completions to ``base_url`` for ``model`` (see the module docstring).
    ``who`` starts every error message (``judge openai``, ``policy openai``)."""

    def __init__(
        self,
        base_url: str,
        model: str,
        *,
        api_key_env: str = "OPENAI_API_KEY",
        timeout: float = 60.0,
        retries: int = 3,
        backoff: float = 1.0,
        who: str = "openai",
        error: type[CuaBenchError] = ChatRequestError,
    ) -> None:
        self.base_url = base_url.rstrip("/")
        self.model = model
        self.timeout, self.retries, self.backoff = timeout, retries, backoff
        self.who, self.error = who, error
        key = os.environ.get(api_key_env) or NO_KEY
        try:
            import openai
        except ImportError:
            raise CuaBenchError(
                f"{who} needs the openai package: pip install 'cua-bench[models]'"
            ) from None
        # Retries are ours (seeded jitter, Retry-After, one clear error at the end).
        self.client = openai.OpenAI(
            base_url=self.base_url, api_key=key, timeout=timeout, max_retries=0
        )

    def complete(
        self, messages: list[dict[str, Any]], *, key: str, what: str, **params: Any
    ) -> str:
        """The response body of one request (``params``: temperature, max_tokens, ...);
        ``key`` seeds the retry jitter, ``what`` says what the request was for."""
        import openai

        attempts = self.retries + 1
        for attempt in range(1, attempts + 1):
            retry_after = None
            try:
                raw = self.client.chat.completions.with_raw_response.create(
                    model=self.model, messages=messages, **params
                )
                return raw.text
            except openai.APIStatusError as err:
                status = err.status_code
                reason = f"HTTP {status}"
                if status not in RETRY_STATUSES:
                    raise self._failure(what, attempt, reason) from None
                if status == 429:
                    retry_after = retry_after_seconds(err.response.headers.get("retry-after"))
            except openai.APITimeoutError:
                reason = f"timed out after {self.timeout:g} s"
            except openai.APIConnectionError as err:
                cause = type(err.__cause__).__name__ if err.__cause__ else "no response"
                reason = f"connection failed ({cause})"
            if attempt == attempts:
                raise self._failure(what, attempt, reason)
            time.sleep(self.delay(key, attempt, retry_after))
        raise AssertionError("the loop returns or raises")

    def delay(self, key: str, attempt: int, retry_after: float | None) -> float:
        """Seconds before retry ``attempt`` + 1: the server's Retry-After if it gave one,
        else exponential backoff with jitter seeded by (key, attempt)."""
        if retry_after is not None:
            return retry_after
        seed = hashlib.sha256(f"{key}\x1f{attempt}".encode()).digest()
        jitter = 0.5 + 0.5 * random.Random(seed).random()
        return self.backoff * 2 ** (attempt - 1) * jitter

    def _failure(self, what: str, attempts: int, reason: str) -> CuaBenchError:
        message = (
            f"{self.who}: POST {self.base_url}/chat/completions for {what} failed after "
            f"{attempts} attempt(s): {reason}"
        )
        key = self.client.api_key  # a URL could hold it; it never reaches a message
        if isinstance(key, str) and key and key != NO_KEY:
            message = message.replace(key, "***")
        return self.error(message)
