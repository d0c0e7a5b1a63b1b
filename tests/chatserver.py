"""A scripted OpenAI-compatible chat-completions server on 127.0.0.1, for the tests of
the ``openai`` judge and the ``openai:`` policy."""

from __future__ import annotations

import json
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any


@dataclass
class Reply:
    """What the server does with one request."""

    status: int = 200
    body: str = ""
    headers: dict[str, str] = field(default_factory=dict)
    delay: float = 0.0


def completion(content: str) -> str:
    return json.dumps(
        {
            "id": "x",
            "object": "chat.completion",
            "choices": [
                {
                    "index": 0,
                    "message": {"role": "assistant", "content": content},
                    "finish_reason": "stop",
                }
            ],
        }  # fmt: skip
    )


@dataclass
class Seen:
    """One request the server received."""

    path: str
    headers: dict[str, str]
    body: dict[str, Any]
    at: float

    @property
    def text(self) -> str:
        return next(p["text"] for p in self.body["messages"][0]["content"] if p["type"] == "text")

    @property
    def image_url(self) -> str:
        parts = self.body["messages"][0]["content"]
        return next(p["image_url"]["url"] for p in parts if p["type"] == "image_url")


class Server:
    """``/v1/chat/completions`` on 127.0.0.1: ``script(n, request) -> Reply`` for the
    n-th request (0-based)."""

    def __init__(self) -> None:
        self.script: Callable[[int, Seen], Reply] = lambda n, seen: Reply(body=completion("ok"))
        self.seen: list[Seen] = []
        self.lock = threading.Lock()
        server = self

        class Handler(BaseHTTPRequestHandler):
            def do_POST(self) -> None:  # noqa: N802 (http.server's name)
                length = int(self.headers.get("content-length", 0))
                seen = Seen(
                    self.path,
                    {k.lower(): v for k, v in self.headers.items()},
                    json.loads(self.rfile.read(length)),
                    time.monotonic(),
                )
                with server.lock:
                    n = len(server.seen)
                    server.seen.append(seen)
                reply = (
                    server.script(n, seen)
                    if self.path == "/v1/chat/completions"
                    else Reply(404, "{}")
                )
                time.sleep(reply.delay)
                try:
                    data = reply.body.encode()
                    self.send_response(reply.status)
                    headers = {"content-type": "application/json", **reply.headers}
                    for key, value in headers.items():
                        self.send_header(key, value)
                    self.send_header("content-length", str(len(data)))
                    self.end_headers()
                    self.wfile.write(data)
                except OSError:  # the client gave up (a timeout test)
                    pass

            def log_message(self, *args: Any) -> None:
                pass

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.httpd.daemon_threads = True
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"
        self.thread = threading.Thread(target=self.httpd.serve_forever, args=(0.05,), daemon=True)
        self.thread.start()

    def close(self) -> None:
        self.httpd.shutdown()
        self.httpd.server_close()
