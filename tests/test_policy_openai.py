"""The ``openai:MODEL@BASE_URL`` policy against a scripted local server: the messages it
sends (prompt, history, screenshot), UI-TARS replies in each coordinate space, a failed
request ending only its episode, and its spec refusals."""

from __future__ import annotations

import json

import numpy as np
import pytest

from cua_bench.errors import CuaBenchError
from cua_bench.policies import check_policy_spec, make_policy
from cua_bench.policies.remote import OpenAIPolicy, parse_spec

from chatserver import Reply, Server, completion
from conftest import run_cli

pytest.importorskip("openai")
SHOT = np.zeros((400, 640, 3), dtype=np.uint8)


@pytest.fixture
def server():
    srv = Server()
    yield srv
    srv.close()


def task():
    from cua_bench.resources import default_catalog_dir
    from cua_bench.tasks import generate_tasks, load_catalog

    return next(iter(generate_tasks(load_catalog(default_catalog_dir()), apps=["calculator"])))


def test_specs_are_checked_before_any_worker_starts():
    model, url, opts = parse_spec("openai:ByteDance-Seed/UI-TARS-1.5-7B@http://h:8000/v1#history=2")
    assert (model, url, opts["history"], opts["space"]) == (
        "ByteDance-Seed/UI-TARS-1.5-7B", "http://h:8000/v1", 2, "uitars-1.5",
    )  # fmt: skip
    for bad, why in [
        ("openai:model-only", "expected openai:MODEL@BASE_URL"),
        ("openai:m@http://h/v1#space=pixels", "space must be one of"),
        ("openai:m@http://h/v1#colour=red", "unknown option"),
        ("openai:m@http://h/v1#history=many", "is not int"),
        ("openai:m@http://h/v1#api_key_env=sk-123", "must name an environment variable"),
    ]:
        with pytest.raises(CuaBenchError, match=why):
            check_policy_spec(bad)
    assert "sk-123" not in str(pytest.raises(CuaBenchError, parse_spec, "openai:m@http://h/v1#api_key_env=sk-123").value)  # fmt: skip


@pytest.mark.parametrize(
    ("space", "reply", "expected"),
    [
        ("uitars-1.5", "click(point='<point>320 200</point>')", None),
        ("relative", "click(point='<point>500 500</point>')", (320.0, 200.0)),
        ("screen", "click(point='<point>10 20</point>')", (10.0, 20.0)),
    ],
)
def test_replies_map_to_the_screen_in_the_named_space(server, space, reply, expected):
    server.script = lambda n, seen: Reply(body=completion(f"Thought: go.\nAction: {reply}"))
    policy = make_policy(f"openai:ui-tars@{server.url}#space={space}")
    assert isinstance(policy, OpenAIPolicy)
    policy.reset(task(), None, 0)
    out = policy.act({"screenshot": SHOT, "instruction": "x"})
    assert out.action.kind == "click" and out.thought == "go." and out.parse_error is None
    if expected is None:  # smart-resize pixels: 640x400 -> the model's resized image
        from cua_bench.actions import CoordinateSpace

        expected = CoordinateSpace.resized(640, 400).to_screen(320, 200)
    assert (out.action.x, out.action.y) == pytest.approx(expected)


def test_messages_hold_prompt_history_and_the_current_screenshot(server):
    replies = ["Thought: a\nAction: click(point='<point>1 1</point>')", "garbage", "Action: finished(content='ok')"]  # fmt: skip
    server.script = lambda n, seen: Reply(body=completion(replies[n]))
    policy = make_policy(f"openai:ui-tars@{server.url}#history=1,temperature=0.5")
    t = task()
    policy.reset(t, None, 0)
    outs = [policy.act({"screenshot": SHOT + i, "instruction": t.instruction}) for i in range(3)]
    assert [o.action.kind for o in outs] == ["click", "noop", "finished"]
    assert outs[1].parse_error and outs[1].raw_output == "garbage"
    first, third = server.seen[0].body, server.seen[2].body
    assert first["model"] == "ui-tars" and first["temperature"] == 0.5
    assert t.instruction in first["messages"][0]["content"]
    assert [m["role"] for m in first["messages"]] == ["user", "user"]
    # history=1: the prompt, the previous step (screenshot and reply), the current one
    assert [m["role"] for m in third["messages"]] == ["user", "user", "assistant", "user"]
    assert third["messages"][2]["content"] == "garbage"
    urls = [m["content"][0]["image_url"]["url"] for m in third["messages"][1::2]]
    assert len(set(urls)) == 2 and all(u.startswith("data:image/png;base64,") for u in urls)
    assert policy.config["prompt_version"] == "uitars-computer-v1"


def test_a_dead_server_ends_the_episode_as_an_error_and_the_run_goes_on(server, tmp_path, catalog):
    from cua_bench.logs import LogReader
    from cua_bench.splits import build_splits

    server.script = lambda n, seen: Reply(status=400, body="{}")
    build_splits(tmp_path / "tasks", catalog, apps=["calculator"])
    res = run_cli(
        "rollout", "--tasks", str(tmp_path / "tasks"), "--split", "rl_train", "--os", "linux",
        "--limit", "2", "--width", "640", "--height", "400", "--max-steps", "2",
        "--policy", f"openai:ui-tars@{server.url}#retries=0", "--out", str(tmp_path / "logs"),
    )  # fmt: skip
    assert res.returncode == 0, res.stderr
    eps = LogReader(tmp_path / "logs").episodes()
    assert [e.outcome for e in eps] == ["error", "error"]
    assert "HTTP 400" in eps[0].error and "policy openai" in eps[0].error
    manifest = json.loads((tmp_path / "logs" / "manifest.json").read_text())["manifest"]
    assert manifest["policy_config"]["base_url"] == server.url
