"""The openai judge, its prompts and its reply parser, against a scripted local server."""

from __future__ import annotations

import base64
import importlib.util
import json
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cua_bench.errors import CuaBenchError
from cua_bench.judges import (
    JudgeArgError,
    JudgeInput,
    JudgeRequestError,
    OpenAIJudge,
    Prompt,
    PromptError,
    judge_names,
    load_prompt,
    make_judge,
    parse_verdict,
    prompt_versions,
)
from cua_bench.judges import openai_judge as oj
from cua_bench.logs import LogReader, LogWriter
from cua_bench.schema import Episode

from chatserver import Reply, Seen, Server, completion  # noqa: F401 (Seen: type of requests)
from conftest import run_cli
from logfixtures import TASK, png

KEY = "sk-test-SECRET-0123456789abcdef"
needs_openai = pytest.mark.skipif(
    importlib.util.find_spec("openai") is None, reason="needs pip install 'cua-bench[models]'"
)


# ---------------------------------------------------------------- prompts


def test_paper_prompt_is_shipped_versioned_and_fills_in_the_os():
    prompt = load_prompt()
    assert (prompt.name, prompt.version) == ("paper", "paper-v1")
    assert load_prompt("paper-v1") == prompt and "paper-v1" in prompt_versions()
    assert prompt.identity.startswith("paper-v1@") and len(prompt.identity) == len("paper-v1@") + 12
    for os_id, shown in [("macos", "macOS"), ("windows", "Windows"), ("linux", "Linux")]:
        text = prompt.render("Rename the file to {{OS}} notes", os_id)
        assert f"running {shown}." in text
        assert "Rename the file to {{OS}} notes" in text  # one pass: no injection
        assert "{{" not in text.replace("{{OS}} notes", "")
    assert '{"completed": 0 or 1, "reason":' in prompt.text
    assert "unsure" in prompt.text and "partly done" in prompt.text
    with pytest.raises(PromptError, match="unknown OS 'beos'"):
        prompt.render("x", "beos")


def test_prompt_text_is_package_data():
    from importlib import resources

    names = [p.name for p in resources.files("cua_bench.judges.prompts").iterdir()]
    assert "paper-v1.txt" in names
    # hatch ships every file under the package directory; nothing ignores .txt
    gitignore = (Path(__file__).parent.parent / ".gitignore").read_text()
    assert "*.txt" not in gitignore


@pytest.mark.parametrize("name", ["nope", "paper-v9", "paper-v"])
def test_unknown_prompts_are_refused_listing_the_shipped_ones(name):
    with pytest.raises(PromptError, match="shipped: paper, paper-v1"):
        load_prompt(name)
    with pytest.raises(JudgeArgError, match="judge argument prompt: unknown prompt"):
        make_judge("openai", ["base_url=http://h/v1", "model=m", f"prompt={name}"])


@needs_openai
def test_editing_the_prompt_text_changes_the_judge_id(monkeypatch):
    args = ["base_url=http://h/v1", "model=m"]
    before = make_judge("openai", args).judge_id()
    assert make_judge("openai", args).judge_id() == before
    shipped = load_prompt()
    edited = Prompt(shipped.name, shipped.version, shipped.text + "Be brief.\n")
    assert edited.identity != shipped.identity
    monkeypatch.setattr(oj, "load_prompt", lambda name: edited)
    assert make_judge("openai", args).judge_id() != before


# ---------------------------------------------------------------- parsing


YES_VALUES = ["1", "true", '"1"', '"yes"', '"Yes"', "1.0", '"true"', '" 1 "']
NO_VALUES = ["0", "false", '"0"', '"no"', '"NO"', "0.0", '"false"']
WRAPS = [
    "{}",
    "```json\n{}\n```",
    "```\n{}\n```",
    "Sure! Here is my answer:\n{}\nHope that helps.",
    "I looked at the screenshot {{not json}} and decided: {}",
    "  {}  ",
]


@pytest.mark.parametrize("wrap", WRAPS)
@pytest.mark.parametrize("value", YES_VALUES + NO_VALUES)
def test_json_replies_parse_in_fences_and_prose(wrap, value):
    obj = '{"completed": ' + value + ', "reason": "the note {is} there"}'
    parsed = parse_verdict(wrap.replace("{}", obj))
    assert parsed.how == "json"
    assert parsed.verdict == ("yes" if value in YES_VALUES else "no")
    assert parsed.reason == "the note {is} there"


@pytest.mark.parametrize(
    "text, verdict, how",
    [
        ('{"Completed": 1, "justification": "done"}', "yes", "json"),
        ('{"result": {"completed": 0, "reason": "r"}}', "no", "json"),
        ('{"other": 1} then {"completed": 1}', "yes", "json"),
        ('{"completed": 2} completed: 0', "no", "fallback"),
        ("{'completed': 1, 'reason': 'python dict'}", "yes", "fallback"),
        ('"completed":true', "yes", "fallback"),
        ("completed: 1", "yes", "fallback"),
        ("Completed = no", "no", "fallback"),
        ("**Completed**: yes\nreason: fine", "yes", "fallback"),
        ('{"completed": 1, "reason": "unterminated', "yes", "fallback"),
        ('{"completed": 0 or 1, "reason": "<one short sentence>"}', "abstain", "none"),
        ("completed: 0/1", "abstain", "none"),
        ("The task was completed.", "abstain", "none"),
        ("uncompleted: 1", "abstain", "none"),
        ('{"completed": null}', "abstain", "none"),
        ('{"completed": "maybe"}', "abstain", "none"),
        ("completed: 10", "abstain", "none"),
        ("", "abstain", "none"),
        (None, "abstain", "none"),
        ("{" * 5000 + '"completed": 1', "yes", "fallback"),
        ("[" * 100_000, "abstain", "none"),
        ('{"a": ' + "[" * 2000 + "]" * 2000 + ', "completed": 1}', "yes", "fallback"),
        ('{"x": "__import__(\'os\')", "completed": 1}', "yes", "json"),
    ],
)
def test_variants_and_fallbacks(text, verdict, how):
    parsed = parse_verdict(text)
    assert (parsed.verdict, parsed.how) == (verdict, how)


def test_the_prompt_echoed_back_is_no_answer():
    assert parse_verdict(load_prompt().render("Add a note", "linux")).verdict == "abstain"


prose = st.text(st.characters(blacklist_characters="{}"), max_size=60).filter(
    lambda s: "completed" not in s.lower()
)


@settings(max_examples=150, deadline=None)
@given(
    before=prose,
    after=prose,
    yes=st.booleans(),
    form=st.sampled_from(["int", "bool", "str", "word"]),
    reason=st.text(max_size=30),
    fence=st.booleans(),
)
def test_property_any_wrapping_of_a_valid_object_parses(before, after, yes, form, reason, fence):
    value = {"int": int(yes), "bool": yes, "str": str(int(yes)), "word": "yes" if yes else "no"}
    obj = json.dumps({"completed": value[form], "reason": reason})
    body = f"```json\n{obj}\n```" if fence else obj
    parsed = parse_verdict(f"{before}\n{body}\n{after}")
    assert (parsed.verdict, parsed.reason, parsed.how) == ("yes" if yes else "no", reason, "json")


@settings(max_examples=300, deadline=None)
@given(st.text(max_size=300))
def test_property_arbitrary_text_never_raises(text):
    parsed = parse_verdict(text)
    assert parsed.verdict in ("yes", "no", "abstain")
    if "completed" not in text.lower():
        assert parsed.verdict == "abstain" and parsed.how == "none"


# ---------------------------------------------------------------- a scripted server


def ok(completed: int, reason: str = "seen") -> Reply:
    return Reply(body=completion(json.dumps({"completed": completed, "reason": reason})))


@pytest.fixture
def server(monkeypatch) -> Iterator[Server]:
    monkeypatch.setenv("OPENAI_API_KEY", KEY)
    srv = Server()
    srv.script = lambda n, seen: ok(1)  # a judge's answer unless a test scripts another
    yield srv
    srv.close()


def judge_of(server: Server, *extra: str) -> OpenAIJudge:
    judge = make_judge(
        "openai", [f"base_url={server.url}", "model=Qwen/Qwen2-VL-7B-Instruct", *extra]
    )
    assert isinstance(judge, OpenAIJudge)
    return judge


def item(i: int, os_: str = "macos", frames: list[bytes] | None = None) -> JudgeInput:
    return JudgeInput(
        episode_id=f"ep-{i}",
        instruction=f"Add a note titled task-{i}",
        os=os_,
        frames=[png(1), png(100 + i)] if frames is None else frames,
        success=True,  # ground truth a real judge must not read
    )


def assert_no_key(*texts: str) -> None:
    for text in texts:
        assert KEY not in text and KEY[3:15] not in text


# ---------------------------------------------------------------- the judge


def test_without_the_openai_package_the_judge_says_how_to_install_it(monkeypatch):
    monkeypatch.setitem(sys.modules, "openai", None)  # import openai -> ImportError
    with pytest.raises(CuaBenchError, match=r"pip install 'cua-bench\[models\]'"):
        make_judge("openai", ["base_url=http://h/v1", "model=m"])
    assert "openai" in judge_names()  # registered all the same


@needs_openai
def test_registered_with_typed_arguments_and_refusals():
    assert "openai" in judge_names()
    judge = make_judge("openai", ["base_url=http://h:8000/v1/", "model=m", "concurrency=2"])
    assert judge.args["concurrency"] == 2 and judge.args["timeout"] == 60.0
    assert judge.args["retries"] == 3 and judge.args["max_tokens"] == 128
    assert judge.identity().extra["base_url"] == "http://h:8000/v1"  # trailing / dropped
    for args, message in [
        (["model=m"], "base_url is required"),
        (["base_url=http://h/v1"], "model is required"),
        (["base_url=u", "model=m", "concurrency=0"], "concurrency"),
        (["base_url=u", "model=m", "timeout=x"], "timeout"),
        (["base_url=u", "model=m", "abstain_as=maybe"], "abstain_as"),
        (["base_url=u", "model=m", "api_key=sk-1"], "unknown judge argument 'api_key'"),
    ]:
        with pytest.raises(JudgeArgError, match=message):
            make_judge("openai", args)
    with pytest.raises(JudgeArgError, match="NAME of the variable") as err:
        make_judge("openai", ["base_url=u", "model=m", f"api_key_env={KEY}"])
    assert_no_key(str(err.value))


@needs_openai
def test_identity_holds_model_prompt_decoding_and_url_but_never_the_key(server):
    judge = judge_of(server, "temperature=0.5", "max_tokens=64", "abstain_as=drop")
    ident = judge.identity()
    assert ident.model == "Qwen/Qwen2-VL-7B-Instruct"
    assert ident.prompt_version == load_prompt().identity
    assert ident.decoding == {"temperature": 0.5, "max_tokens": 64}
    assert ident.abstain_as == "drop" and ident.extra["base_url"] == server.url
    assert judge.judge_id().startswith("Qwen2-VL-7B-Instruct@")
    assert_no_key(ident.model_dump_json(), judge.judge_id(), repr(judge), str(vars(judge)))
    # the key is not part of the identity: another key, same judge id
    assert (
        judge_of(
            server, "temperature=0.5", "max_tokens=64", "abstain_as=drop", "api_key_env=NOPE"
        ).judge_id()
        == judge.judge_id()
    )
    # settings that change no verdict leave the id alone; those that do change it
    assert (
        judge_of(server).judge_id()
        == judge_of(server, "concurrency=9", "retries=0", "timeout=5").judge_id()
    )
    assert judge_of(server).judge_id() != judge_of(server, "max_tokens=64").judge_id()


@needs_openai
def test_requests_carry_model_frame_prompt_and_key_and_outputs_keep_input_order(server):
    # later requests answer first, so order comes from the judge, not the server
    server.script = lambda n, seen: Reply(
        body=ok(int("task-1" in seen.text or "task-3" in seen.text)).body,
        delay=0.3 - 0.05 * int(seen.text.split("task-")[1][0]),
    )
    batch = [item(i, os_) for i, os_ in enumerate(["macos", "windows", "linux", "macos", "linux"])]
    outputs = judge_of(server, "concurrency=5").judge(batch)
    assert [o.verdict for o in outputs] == ["no", "yes", "no", "yes", "no"]
    assert all(o.probability is None for o in outputs)
    assert json.loads(outputs[1].raw_output) == {"completed": 1, "reason": "seen"}
    assert len(server.seen) == 5
    by_task = {s.text.split("task-")[1][0]: s for s in server.seen}
    for i, it in enumerate(batch):
        seen = by_task[str(i)]
        assert seen.path == "/v1/chat/completions"
        assert seen.body["model"] == "Qwen/Qwen2-VL-7B-Instruct"
        assert seen.body["temperature"] == 0 and seen.body["max_tokens"] == 128
        assert seen.headers["authorization"] == f"Bearer {KEY}"
        assert seen.image_url == "data:image/png;base64," + base64.b64encode(it.frames[-1]).decode()
        assert seen.text == load_prompt().render(it.instruction, it.os)
        shown = {"macos": "macOS", "windows": "Windows", "linux": "Linux"}[it.os]
        assert f"running {shown}." in seen.text and f"task-{i}" in seen.text


@needs_openai
def test_a_429_with_retry_after_is_waited_out_then_succeeds(server):
    server.script = lambda n, seen: (
        Reply(429, '{"error": "slow down"}', {"Retry-After": "1"}) if n == 0 else ok(1)
    )
    [out] = judge_of(server, "backoff=0").judge([item(0)])
    assert out.verdict == "yes" and len(server.seen) == 2
    assert server.seen[1].at - server.seen[0].at >= 0.9


@needs_openai
def test_5xx_is_retried_with_backoff_then_succeeds(server):
    server.script = lambda n, seen: Reply(503, "busy") if n < 2 else ok(0)
    [out] = judge_of(server, "backoff=0.05").judge([item(0)])
    assert out.verdict == "no" and len(server.seen) == 3
    judge = judge_of(server, "backoff=0.05")
    delays = [judge._delay("ep-0", a, None) for a in (1, 2, 3)]
    assert delays == [judge._delay("ep-0", a, None) for a in (1, 2, 3)]  # seeded
    assert all(0.025 * 2**k <= d <= 0.05 * 2**k for k, d in enumerate(delays))
    assert judge._delay("ep-0", 1, 7.0) == 7.0
    assert oj.retry_after_seconds("3") == 3.0 and oj.retry_after_seconds("junk") is None
    assert oj.retry_after_seconds("99999") == oj.MAX_RETRY_AFTER
    assert oj.retry_after_seconds("Wed, 21 Oct 2015 07:28:00 GMT") == 0.0


@needs_openai
def test_a_server_slower_than_the_timeout_fails_naming_url_and_episode_not_key(server):
    server.script = lambda n, seen: Reply(body=ok(1).body, delay=0.8)
    judge = judge_of(server, "timeout=0.2", "retries=1", "backoff=0")
    start = time.monotonic()
    with pytest.raises(JudgeRequestError) as err:
        judge.judge([item(7)])
    assert time.monotonic() - start < 1.5 and len(server.seen) == 2
    message = str(err.value)
    assert isinstance(err.value, CuaBenchError)
    assert server.url in message and "ep-7" in message and "after 2 attempt(s)" in message
    assert "timed out after 0.2 s" in message and "\n" not in message
    assert_no_key(message, repr(err.value), repr(judge))


@needs_openai
@pytest.mark.parametrize("status, attempts", [(503, 3), (500, 3), (429, 3), (400, 1), (401, 1)])
def test_http_failures_name_the_status_and_client_errors_are_not_retried(server, status, attempts):
    server.script = lambda n, seen: Reply(status, json.dumps({"error": f"bad key {KEY}"}))
    with pytest.raises(JudgeRequestError, match=f"HTTP {status}") as err:
        judge_of(server, "retries=2", "backoff=0").judge([item(3)])
    assert server.url in str(err.value) and "episode ep-3" in str(err.value)
    assert f"after {attempts} attempt(s)" in str(err.value)
    assert_no_key(str(err.value))
    assert len(server.seen) == attempts


@needs_openai
def test_an_unset_key_variable_sends_a_placeholder(server, monkeypatch):
    monkeypatch.delenv("OPENAI_API_KEY")
    [out] = judge_of(server).judge([item(0)])
    assert out.verdict == "yes" and server.seen[0].headers["authorization"] == "Bearer EMPTY"


@needs_openai
def test_a_refused_connection_fails_with_one_line():
    srv = Server()
    url = srv.url
    srv.close()
    judge = make_judge("openai", [f"base_url={url}", "model=m", "retries=0"])
    with pytest.raises(JudgeRequestError, match="connection failed") as err:
        judge.judge([item(0)])
    assert url in str(err.value)


@needs_openai
@pytest.mark.parametrize(
    "reply, verdict, raw",
    [
        (
            Reply(body="not json at all", headers={"content-type": "text/plain"}),
            "abstain",
            "not json at all",
        ),
        (Reply(body='{"choices": []}'), "abstain", '{"choices": []}'),
        (Reply(body='{"error": {"message": "oops"}}'), "abstain", '{"error": {"message": "oops"}}'),
        (Reply(body=json.dumps({"choices": [{"message": {"content": None}}]})), "abstain", None),
        (
            Reply(body=completion("I cannot tell from this image.")),
            "abstain",
            "I cannot tell from this image.",
        ),
        (
            Reply(
                body=completion(
                    'The note is there.\n```json\n{"completed": 1, "reason": "note"}\n```'
                )
            ),
            "yes",
            None,
        ),
        (Reply(body=completion("Completed: 0 (the dialog is still open)")), "no", None),
    ],
)
def test_malformed_and_prose_replies_abstain_or_parse_keeping_the_raw_text(
    server, reply, verdict, raw
):
    server.script = lambda n, seen: reply
    [out] = judge_of(server, "retries=0").judge([item(0)])
    assert out.verdict == verdict and out.raw_output is not None
    if raw is not None:
        assert out.raw_output == raw


@needs_openai
def test_episodes_without_a_frame_abstain_without_a_request(server):
    outputs = judge_of(server).judge([item(0, frames=[]), item(1)])
    assert [o.verdict for o in outputs] == ["abstain", "yes"] and len(server.seen) == 1
    assert judge_of(server).judge([]) == []


# ---------------------------------------------------------------- the CLI end to end


def write_logs(root: Path, n: int) -> None:
    calib = TASK.model_copy(update={"split": "calibration"})
    with LogWriter(root) as w:
        for i in range(n):
            ep = Episode(
                episode_id=f"r/{calib.task_id}#{i}",
                task=calib,
                env_id="cua-bench/sim-v0",
                policy_id="oracle",
                seed=i,
                num_steps=0,
                outcome="finished",
                success=i % 2 == 0,
                final_screenshot=png(i),
            )
            w.write_episode(ep, [])


@needs_openai
def test_cli_writes_verdicts_then_stops_in_one_line_keeping_earlier_batches(server, tmp_path):
    logs = tmp_path / "logs"
    write_logs(logs, 4)
    args = [
        "judge",
        "--logs",
        str(logs),
        "--judge",
        "openai",
        "--judge-arg",
        f"base_url={server.url}",
    ]
    args += ["--judge-arg", "model=judge-model", "--judge-arg", "retries=0", "--batch-size", "1"]
    env = {"OPENAI_API_KEY": KEY}
    # request 2 (the third episode) fails: two batches are written, then one line, exit 2
    server.script = lambda n, seen: Reply(500, "down") if n == 2 else ok(1)
    failed = run_cli(*args, "--judge-arg", "concurrency=1", env=env)
    assert failed.returncode == 2, failed.stderr
    assert len(failed.stderr.strip().splitlines()) == 1
    assert (
        server.url in failed.stderr
        and "HTTP 500" in failed.stderr
        and "episode r/" in failed.stderr
    )
    assert_no_key(failed.stdout, failed.stderr)
    assert len(LogReader(logs).verdicts()) == 2
    # a rerun judges the rest; the judge id is the one built in-process
    server.script = lambda n, seen: ok(1)
    rest = run_cli(*args, env=env)
    assert rest.returncode == 0, rest.stderr
    assert "2 judged, 2 skipped as already judged" in rest.stdout
    verdicts = LogReader(logs).verdicts()
    judge_id = make_judge("openai", [f"base_url={server.url}", "model=judge-model"]).judge_id()
    assert len(verdicts) == 4 and {v.judge_id for v in verdicts} == {judge_id}
    assert {v.verdict for v in verdicts} == {"yes"}
    assert all(json.loads(v.raw_output)["completed"] == 1 for v in verdicts)
    assert all(
        v.judge.model == "judge-model" and v.judge.extra["base_url"] == server.url for v in verdicts
    )
    assert_no_key(*(v.model_dump_json() for v in verdicts))
    assert all(s.headers["authorization"] == f"Bearer {KEY}" for s in server.seen)
    assert len(server.seen) == 3 + 2


# ---------------------------------------------------------------- last K frames


def test_last_k_frames_change_the_identity_and_show_k_images_oldest_first(server):
    one, three = judge_of(server), judge_of(server, "frames=3")
    assert "frames" not in one.identity().extra  # K = 1 keeps the identity it always had
    assert one.judged_frame() == "final_observation" and three.judged_frame() == "last:3"
    assert three.judge_id() != one.judge_id() and three.identity().extra["frames"] == 3
    frames = [png(10), png(11), png(12), png(13)]
    (content,) = [m["content"] for m in three.messages(item(0, frames=frames))]
    urls = [p["image_url"]["url"] for p in content if p["type"] == "image_url"]
    assert urls == [oj.image_data_url(f) for f in frames[-3:]]
    assert content[-1]["text"].startswith("You are shown the last 3 screenshots")
    short = three.messages(item(0, frames=[png(12), png(13)]))[0]["content"]
    assert sum(p["type"] == "image_url" for p in short) == 2  # fewer steps: fewer frames


def _log_with_steps(root: Path, screenshots: bool) -> None:
    from cua_bench.schema import Action, Step

    calib = TASK.model_copy(update={"split": "calibration"})
    with LogWriter(root) as w:
        for i in range(2):
            eid = f"run42/{calib.task_id}#{i}"
            steps = [
                Step(
                    episode_id=eid,
                    index=j,
                    screenshot=png(40 + 10 * i + j) if screenshots else None,
                    action=Action(kind="click", x=1.0, y=2.0),
                )
                for j in range(4)
            ]
            ep = Episode(
                episode_id=eid,
                task=calib,
                env_id="cua-bench/sim-v0",
                policy_id="oracle",
                seed=i,
                num_steps=4,
                outcome="finished",
                success=True,
                final_screenshot=png(90 + i),
            )
            w.write_episode(ep, steps)


@needs_openai
def test_cli_judges_the_last_k_frames_and_refuses_logs_without_step_screenshots(server, tmp_path):
    logs = tmp_path / "logs"
    _log_with_steps(logs, screenshots=True)
    args = ["judge", "--logs", str(logs), "--judge", "openai", "--judge-arg"]
    args += [f"base_url={server.url}", "--judge-arg", "model=m", "--judge-arg", "frames=3"]
    server.script = lambda n, seen: ok(1)
    res = run_cli(*args, env={"OPENAI_API_KEY": KEY})
    assert res.returncode == 0, res.stderr
    verdicts = LogReader(logs).verdicts()
    assert {v.judged_frame for v in verdicts} == {"last:3"} and len(verdicts) == 2
    sent = sorted(
        [
            p["image_url"]["url"]
            for p in s.body["messages"][0]["content"]
            if p["type"] == "image_url"
        ]
        for s in server.seen
    )
    expected = sorted(
        [
            oj.image_data_url(png(40 + 10 * i + 2)),
            oj.image_data_url(png(40 + 10 * i + 3)),
            oj.image_data_url(png(90 + i)),
        ]
        for i in range(2)
    )
    assert sent == expected  # the last two step screenshots, then the final frame
    bare = tmp_path / "bare"
    _log_with_steps(bare, screenshots=False)
    res = run_cli(*[a if a != str(logs) else str(bare) for a in args], env={"OPENAI_API_KEY": KEY})
    assert res.returncode == 2 and "run run42" in res.stderr and "step screenshots" in res.stderr
    assert not LogReader(bare).verdicts()
