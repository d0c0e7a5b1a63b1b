"""The ocr judge: target extraction, normalization, real RapidOCR on frames drawn with
Pillow, its caches, and that the ground-truth fields never reach a verdict."""

from __future__ import annotations

import io
import json
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest
from PIL import Image, ImageDraw, ImageFont

from cua_bench.errors import CuaBenchError
from cua_bench.judges import JudgeArgError, JudgeInput, OCRJudge, judge_names, make_judge
from cua_bench.judges import ocr_judge as oj
from cua_bench.logs import LogReader, LogWriter
from cua_bench.schema import Episode

from conftest import run_cli
from logfixtures import TASK

pytest.importorskip("rapidocr_onnxruntime", reason="needs pip install 'cua-bench[models]'")


def frame(text: str = "") -> bytes:
    """A 640x200 white PNG with ``text`` in large black letters (Pillow's own font)."""
    img = Image.new("RGB", (640, 200), "white")
    if text:
        ImageDraw.Draw(img).text((20, 75), text, fill="black", font=ImageFont.load_default(size=40))
    buf = io.BytesIO()
    img.save(buf, "PNG")
    return buf.getvalue()


class CountingEngine:
    """Wraps a RapidOCR engine, counting the frames it is asked to read."""

    def __init__(self, engine: Any) -> None:
        self.engine, self.calls = engine, 0

    def __call__(self, img: Any) -> Any:
        self.calls += 1
        return self.engine(img)


@pytest.fixture(scope="module")
def engine() -> Any:
    from rapidocr_onnxruntime import RapidOCR

    return RapidOCR(text_score=0.0)  # as the judge builds it


@pytest.fixture(scope="module")
def shared_cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """One disk cache for the module: each test frame is read by the engine once."""
    return tmp_path_factory.mktemp("ocr-cache")


def ocr(engine: Any, cache: Path | None = None, *args: str) -> OCRJudge:
    """An ocr judge built by the registry, sharing the module's engine."""
    full = [*args, f"cache_dir={cache}"] if cache is not None else list(args)
    judge = make_judge("ocr", full)
    assert isinstance(judge, OCRJudge)
    judge._ocr = CountingEngine(engine)
    return judge


def item(instruction: str, frames: list[bytes], **kw: Any) -> JudgeInput:
    return JudgeInput("ep-1", instruction, "linux", frames, app="notes", **kw)


# ---------------------------------------------------------------- targets


@pytest.mark.parametrize(
    ("instruction", "targets"),
    [
        ('Create a note titled "Groceries".', ["Groceries"]),
        ("Rename the file to 'report.txt'.", ["report.txt"]),
        ("Name it “Q3 Plan” and file it under ‘Work’.", ["Q3 Plan", "Work"]),
        ('Replace "foo" with "bar" in every file.', ["foo", "bar"]),
        ("In Code's user settings, don't change 'editor.tabSize'.", ["editor.tabSize"]),
        ("Don't close it; it's fine. Type 'Bob's list' now.", ["Bob's list"]),
        ('Type "don\'t panic" in the box.', ["don't panic"]),
        ("Don’t rename Ann’s file to ‘Ann’s notes’.", ["Ann’s notes"]),
        ('Jot this down under the title "Trip": "Pack the tent"', ["Trip", "Pack the tent"]),
        ('Say "Hi" and then "hi" again, and "  spaced  ".', ["Hi", "spaced"]),  # one per key
        ('Quoted punctuation "..." says nothing; "OK" does.', ["OK"]),
        ("Empty quotes '' and \"\" give nothing.", []),
        ("Add a note", []),
        ("It's the users' notes, isn't it?", []),
        ('An open quote "never closes', []),
        ('Two lines "first\nsecond" are not one target', []),
    ],
)
def test_targets_are_the_quoted_strings_of_the_instruction(instruction, targets):
    assert oj.extract_targets(instruction) == targets


def test_an_instruction_without_targets_abstains_without_reading_a_frame(engine):
    judge = ocr(engine)
    (out,) = judge.judge([item("Add a note", [frame("Add a note")])])
    assert out.verdict == "abstain" and out.probability is None
    assert json.loads(out.raw_output)["targets"] == []
    assert judge._ocr.calls == 0


# ---------------------------------------------------------------- normalization


@pytest.mark.parametrize(
    ("shown", "target"),
    [
        ("Hello  World", "helloworld"),
        ("HELLO WORLD", "Hello world"),
        ("Straße", "STRASSE"),  # casefold
        ("ﬁle Ｎｏｔｅｓ ①", "file Notes 1"),  # NFKC: ligature, full width, circled digit
        ("report.txt, saved!", "report txt saved"),
        ("a\u00a0b\tc\n d", "abcd"),
        ("price: $5 + tax", "$5+tax"),  # symbols stay
    ],
)
def test_normalized_text_matches_across_spacing_case_and_width(shown, target):
    assert oj.normalize(target) in oj.normalize(shown)


def test_normalization_keeps_letters_digits_and_symbols():
    assert oj.normalize("A-1 = b_2 ?") == "a1=b2"
    assert oj.normalize("2+2") != oj.normalize("22")


# ---------------------------------------------------------------- real OCR


def test_text_on_screen_is_yes_and_missing_text_is_no(engine, shared_cache):
    judge = ocr(engine, shared_cache)
    shown = frame("Hello World 42")
    outs = judge.judge(
        [
            item('Write "hello world" and "42".', [shown]),
            item('Write "Hello World" and "Goodbye".', [shown]),
            item('Write "Hello World".', [frame()]),
        ]
    )
    assert [o.verdict for o in outs] == ["yes", "no", "no"]
    assert all(o.probability is None for o in outs)
    raw = json.loads(outs[1].raw_output)
    assert raw == {
        "engine": judge.engine,
        "targets": ["Hello World", "Goodbye"],
        "found": [True, False],
    }
    assert judge.engine.startswith("rapidocr-onnxruntime==")


def test_min_score_drops_lines_the_engine_is_unsure_of(engine, shared_cache):
    shown = [frame("Hello World 42")]
    assert ocr(engine, shared_cache).judge([item('"Hello"', shown)])[0].verdict == "yes"
    strict = ocr(engine, shared_cache, "min_score=1.0")  # no line is that sure
    assert strict.judge([item('"Hello"', shown)])[0].verdict == "no"
    assert strict._ocr.calls == 0  # the disk cache keeps every score


def test_a_frame_is_read_once_in_memory_and_once_on_disk(engine, tmp_path):
    cache = tmp_path / "cache"
    judge = ocr(engine, cache)
    shown = frame("Cache me")
    batch = [item('"Cache me"', [shown]), item('"cache"', [shown])]
    assert [o.verdict for o in judge.judge(batch)] == ["yes", "yes"]
    assert judge.judge(batch)[0].verdict == "yes"
    assert judge._ocr.calls == 1  # the second and later calls hit the memory cache
    files = sorted(p.name for p in cache.iterdir())
    assert files == [f"{oj.hashlib.sha256(shown).hexdigest()}.json"]  # no temp file left
    again = ocr(engine, cache)  # a new judge (a rerun) reads the disk cache
    assert again.judge(batch)[1].verdict == "yes" and again._ocr.calls == 0
    # a damaged or other-engine file is read again and rewritten, never trusted
    (cache / files[0]).write_text("{not json")
    third = ocr(engine, cache)
    assert third.judge(batch)[0].verdict == "yes" and third._ocr.calls == 1
    assert json.loads((cache / files[0]).read_text())["engine"] == third.engine


def test_frames_k_looks_at_the_last_k_frames_and_any_may_show_a_target(engine, shared_cache):
    frames = [frame("Alpha"), frame("Beta"), frame()]
    one = ocr(engine, shared_cache)
    two = ocr(engine, shared_cache, "frames=2")
    three = ocr(engine, shared_cache, "frames=3")
    assert one.judge([item('"Beta"', frames)])[0].verdict == "no"  # final frame is blank
    assert two.judge([item('"Beta"', frames)])[0].verdict == "yes"
    assert two.judge([item('"Alpha"', frames)])[0].verdict == "no"  # three frames back
    both = item('Type "Alpha", then "Beta".', frames)
    assert [j.judge([both])[0].verdict for j in (two, three)] == ["no", "yes"]
    assert two.judge([item('"Beta"', frames[1:2])])[0].verdict == "yes"  # fewer frames


def test_no_frame_or_an_unreadable_frame_abstains(engine):
    judge = ocr(engine)
    outs = judge.judge([item('"x"', []), item('"x"', [b"not an image"])])
    assert [o.verdict for o in outs] == ["abstain", "abstain"]
    assert "not a readable image" in json.loads(outs[1].raw_output)["abstain"]


# ---------------------------------------------------------------- no ground truth


class Spy:
    """A JudgeInput that records which fields the judge reads."""

    def __init__(self, inner: JudgeInput) -> None:
        self._inner, self.read = inner, set()

    def __getattr__(self, name: str) -> Any:
        self.read.add(name)
        return getattr(self._inner, name)


def test_the_ground_truth_fields_never_change_a_verdict(engine, shared_cache):
    judge = ocr(engine, shared_cache, "frames=2")
    base = [
        item('Write "Hello World".', [frame("Alpha"), frame("Hello World 42")]),
        item('Write "Goodbye".', [frame("Hello World 42")]),
        item("Add a note", [frame("Hello World 42")]),
    ]
    truths = [
        dict(success=None, checks_passed=None, checks_total=None),
        dict(success=True, checks_passed=3, checks_total=3),
        dict(success=False, checks_passed=0, checks_total=3),
    ]
    runs = [judge.judge([replace(b, **t) for b in base]) for t in truths]
    assert runs[0] == runs[1] == runs[2]
    assert [o.verdict for o in runs[0]] == ["yes", "no", "abstain"]
    spies = [Spy(replace(b, success=True, checks_passed=1, checks_total=2)) for b in base]
    judge.judge(spies)  # type: ignore[arg-type]
    assert not set().union(*(s.read for s in spies)) & {"success", "checks_passed", "checks_total"}


# ---------------------------------------------------------------- registry and identity


def test_the_registry_builds_it_with_typed_arguments_and_a_stable_identity():
    assert "ocr" in judge_names()
    judge = make_judge("ocr", ["frames=3", "min_score=0.7", "abstain_as=drop"])
    assert isinstance(judge, OCRJudge) and judge.needs_frames
    assert (judge.frames, judge.min_score) == (3, 0.7) and judge.judged_frame() == "last:3"
    ident = judge.identity()
    assert ident.model == judge.engine and ident.prompt_version == "ocr-targets-v1"
    assert ident.abstain_as == "drop" and ident.extra["frames"] == 3
    assert ident.extra["min_score"] == 0.7 and ident.extra["normalize"] == oj.NORMALIZE_RULE
    default = make_judge("ocr")
    assert (
        "frames" not in default.identity().extra and default.judged_frame() == "final_observation"
    )
    assert default.judge_id() == make_judge("ocr").judge_id() == OCRJudge().judge_id()
    assert default.judge_id().startswith(f"{judge.engine}@")
    ids = {
        make_judge("ocr", args).judge_id()
        for args in ([], ["min_score=0.6"], ["frames=2"], ["abstain_as=yes"])
    }
    assert len(ids) == 4
    # the cache directory changes no verdict, so it leaves the identity alone
    assert make_judge("ocr", ["cache_dir=/tmp/x"]).judge_id() == default.judge_id()
    assert default._ocr is None  # building and naming it reads no frame, loads no model


@pytest.mark.parametrize(
    ("arg", "message"),
    [
        ("frames=0", "frames: 0 is below 1"),
        ("frames=17", "frames: 17 is above 16"),
        ("min_score=1.5", "min_score: 1.5 is above 1"),
        ("min_score=high", "not a number"),
        ("abstain_as=maybe", "not no, yes or drop"),
        ("model=x", "unknown judge argument 'model'"),
    ],
)
def test_bad_arguments_are_refused_naming_the_key(arg, message):
    with pytest.raises(JudgeArgError, match=message):
        make_judge("ocr", [arg])


def test_a_missing_package_is_one_line_naming_the_extra(monkeypatch):
    def missing(name: str) -> str:
        raise oj.metadata.PackageNotFoundError(name)

    monkeypatch.setattr(oj.metadata, "version", missing)
    with pytest.raises(CuaBenchError, match=r"pip install 'cua-bench\[models\]'"):
        make_judge("ocr")
    monkeypatch.undo()
    judge = make_judge("ocr")
    monkeypatch.setitem(__import__("sys").modules, "rapidocr_onnxruntime", None)
    with pytest.raises(CuaBenchError, match=r"pip install 'cua-bench\[models\]'"):
        judge.judge([item('"x"', [frame()])])


# ---------------------------------------------------------------- CLI


def test_cli_judges_a_small_log_offline(engine, shared_cache, tmp_path):
    logs = tmp_path / "logs"
    cases = [
        ('Create a note titled "Hello World".', frame("Hello World 42"), "yes"),
        ('Create a note titled "Goodbye".', frame("Hello World 42"), "no"),
        ("Add a note", frame("Hello World 42"), "abstain"),
    ]
    with LogWriter(logs) as w:
        for i, (instruction, shot, _) in enumerate(cases):
            task = TASK.model_copy(update={"split": "calibration", "instruction": instruction})
            ep = Episode(
                episode_id=f"r/{task.task_id}#{i}",
                task=task,
                env_id="cua-bench/sim-v0",
                policy_id="oracle",
                seed=i,
                num_steps=0,
                outcome="finished",
                success=True,  # never read: "Goodbye" is still no
                final_screenshot=shot,
            )
            w.write_episode(ep, [])
    res = run_cli(
        "judge", "--logs", str(logs), "--judge", "ocr", "--judge-arg", f"cache_dir={shared_cache}"
    )
    assert res.returncode == 0, res.stderr
    assert "3 judged" in res.stdout and "(1 yes, 1 abstain)" in res.stdout
    verdicts = sorted(LogReader(logs).verdicts(), key=lambda v: v.episode_id)
    assert [v.verdict for v in verdicts] == [c[2] for c in cases]
    assert {v.judge_id for v in verdicts} == {make_judge("ocr").judge_id()}
    assert all(v.probability is None for v in verdicts)
