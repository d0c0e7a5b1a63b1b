"""The ``ocr`` judge: an offline baseline that reads the screen and looks for the quoted
strings of the instruction.

Targets come from the instruction alone (:func:`extract_targets`): every string in
straight or curly quotes (``"..."``, ``'...'``, ``“...”``, ``‘...’``); an apostrophe
inside a word (``don't``, ``Code's``) is not a quote. Nothing else a judge could not
see is used: never the task's checker or setup, never the ground-truth fields of
:class:`~cua_bench.judges.base.JudgeInput`. An instruction with no target is an
abstention (the CLI counts them; ``abstain_as`` says how they score).

Text is read with RapidOCR (``rapidocr-onnxruntime``, its ONNX models ship inside the
wheel, so nothing is downloaded); lines below ``min_score`` confidence are dropped. OCR
drops and adds spaces and misreads punctuation, so both sides are compared after
:func:`normalize` (NFKC, casefold, no whitespace, no punctuation). A frame's text is its
lines joined in the engine's reading order, so a target the engine split into two boxes
of one line still matches (a short target may also match across two unrelated boxes).

The verdict is yes when every target occurs in the text of the judged frames, else no.
With ``frames`` = K > 1 each target may occur in any of the last K frames (a different
frame per target is fine): text typed and then scrolled off, or a dialog that closed,
still counts; text that was shown and then deleted counts too. There is no probability
(the share of targets found is not P(success)), so ``probability`` is None; the raw
output is a short JSON of the targets, which were found, and the engine.

It is a weak baseline with honest errors: it says no for tasks whose outcome shows no
quoted text, yes when the text was only typed into a field and never saved, and it
wants every quoted string on screen, including one the task replaces ("replace 'a'
with 'b'").

OCR results are cached by the sha256 of the frame bytes: in memory per judge, and with
``cache_dir`` on disk as one JSON file per frame (written atomically; lines are kept
with their scores, so one cache serves every ``min_score``).

Arguments: ``frames`` (1..16, default 1), ``min_score`` (0..1, default 0.5),
``cache_dir`` (not in the identity: it changes no verdict), ``abstain_as`` (``no``).
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import tempfile
import unicodedata
from importlib import metadata
from pathlib import Path
from typing import Any

from cua_bench.errors import CuaBenchError
from cua_bench.judges.base import BaseJudge, JudgeInput, JudgeOutput
from cua_bench.judges.registry import JudgeArgError, Param, parse_args, register_judge
from cua_bench.schema import JudgeIdentity
from cua_bench.screenshots import viewable

PACKAGE = "rapidocr-onnxruntime"
TARGET_RULE = "ocr-targets-v1"
"""Name of the target-extraction rule (the identity's ``prompt_version``)."""
NORMALIZE_RULE = "nfkc-casefold-no-space-no-punct-v1"
MATCH_RULE = "all-targets-any-of-k-frames-v1"
INSTALL_HINT = f"judge ocr needs the {PACKAGE} package: pip install 'cua-bench[models]'"

# One alternative per quote style. A straight or curly single quote opens only where no
# word character comes before it and closes only where none comes after it, so the
# apostrophes of "don't" and "Code's" are never quotes; content never spans a line.
_QUOTED = re.compile(
    r'"(?P<d>[^"\n]+)"'
    r"|“(?P<cd>[^”\n]+)”"
    r"|(?<!\w)‘(?P<cs>[^\n]+?)’(?!\w)"
    r"|(?<!\w)'(?P<s>[^\n]+?)'(?!\w)"
)


def extract_targets(instruction: str) -> list[str]:
    """The quoted strings of an instruction, in order, stripped, without repeats and
    without those that normalize to nothing (a quoted "..." says nothing to look for)."""
    targets: list[str] = []
    seen: set[str] = set()
    for match in _QUOTED.finditer(instruction):
        text = next(g for g in match.groups() if g is not None).strip()
        key = normalize(text)
        if key and key not in seen:
            seen.add(key)
            targets.append(text)
    return targets


def normalize(text: str) -> str:
    """NFKC, casefold, then drop whitespace, punctuation (Unicode P*) and control
    characters; letters, digits and symbols (+ = $ ...) stay."""
    text = unicodedata.normalize("NFKC", text).casefold()
    return "".join(
        ch for ch in text if not ch.isspace() and unicodedata.category(ch)[0] not in "PC"
    )


def engine_version() -> str:
    """``rapidocr-onnxruntime==X`` from the installed package's metadata (no import)."""
    try:
        return f"{PACKAGE}=={metadata.version(PACKAGE)}"
    except metadata.PackageNotFoundError:
        raise CuaBenchError(INSTALL_HINT) from None


class UnreadableFrame(ValueError):
    """A frame's bytes are not an image the OCR engine can read."""


Lines = list[tuple[str, float]]
"""OCR lines of one frame in reading order: (text, confidence)."""


@register_judge("ocr")
class OCRJudge(BaseJudge):
    """Quoted instruction strings looked up in the OCR text of the screen (module doc)."""

    name = "ocr"
    needs_frames = True
    params = (
        Param("frames", int, default=1, lo=1, hi=16, help="last K frames read (1: final only)"),
        Param("min_score", float, default=0.5, lo=0.0, hi=1.0, help="OCR confidence floor"),
        Param("cache_dir", str, default="", help="directory of cached OCR results (optional)"),
        Param("abstain_as", str, default="no", help="no, yes or drop"),
    )

    def __init__(self, args: dict[str, Any] | None = None) -> None:
        self.args = {**parse_args(self.params, {}), **(args or {})}
        if self.args["abstain_as"] not in ("no", "yes", "drop"):
            raise JudgeArgError(
                f"judge argument abstain_as: {self.args['abstain_as']!r} is not no, yes or drop"
            )
        self.frames = self.args["frames"]
        self.min_score = self.args["min_score"]
        self.cache_dir = Path(self.args["cache_dir"]) if self.args["cache_dir"] else None
        self.engine = engine_version()
        extra: dict[str, Any] = {
            "normalize": NORMALIZE_RULE,
            "match": MATCH_RULE,
            "min_score": self.min_score,
        }
        if self.frames > 1:
            extra["frames"] = self.frames
        self._identity = JudgeIdentity(
            model=self.engine,
            prompt_version=TARGET_RULE,
            abstain_as=self.args["abstain_as"],
            extra=extra,
        )
        self._ocr: Any = None  # built on first use: judge_id() stays cheap
        self._cache: dict[str, Lines] = {}

    def __repr__(self) -> str:
        return f"OCRJudge(engine={self.engine!r}, frames={self.frames}, min_score={self.min_score})"

    def identity(self) -> JudgeIdentity:
        return self._identity

    def judge_id(self) -> str:
        return self._identity.judge_id()

    def judge(self, batch: list[JudgeInput]) -> list[JudgeOutput]:
        return [self._one(item) for item in batch]

    def _one(self, item: JudgeInput) -> JudgeOutput:
        # Only the instruction and the frames are read: never success / checks_*.
        targets = extract_targets(item.instruction)
        if not targets:
            return self._abstain(targets, "no quoted target string in the instruction")
        shown = item.frames[-self.frames :]
        if not shown:
            return self._abstain(targets, "no frame")
        texts: list[str] = []
        for frame in shown:
            try:
                lines = self.read(frame)
            except UnreadableFrame as err:
                return self._abstain(targets, str(err))
            texts.append(normalize("".join(t for t, s in lines if s >= self.min_score)))
        found = [any(normalize(t) in text for text in texts) for t in targets]
        raw = {"engine": self.engine, "targets": targets, "found": found}
        return JudgeOutput("yes" if all(found) else "no", None, json.dumps(raw, ensure_ascii=False))

    def _abstain(self, targets: list[str], reason: str) -> JudgeOutput:
        raw = {"engine": self.engine, "targets": targets, "abstain": reason}
        return JudgeOutput("abstain", None, json.dumps(raw, ensure_ascii=False))

    def read(self, frame: bytes) -> Lines:
        """OCR lines of a frame (every score), from the caches when it was read before;
        :class:`UnreadableFrame` when the bytes are not an image."""
        key = hashlib.sha256(frame).hexdigest()
        if key in self._cache:
            return self._cache[key]
        lines = self._load(key)
        if lines is None:
            lines = self._run_ocr(frame)
            self._store(key, lines)
        self._cache[key] = lines
        return lines

    def _run_ocr(self, frame: bytes) -> Lines:
        if self._ocr is None:
            try:
                from rapidocr_onnxruntime import RapidOCR
            except ImportError:
                raise CuaBenchError(INSTALL_HINT) from None
            # Score 0: keep every line, so min_score is ours and one cache serves all.
            self._ocr = RapidOCR(text_score=0.0)
        try:
            # the engine reads PNG, JPEG and WebP (OpenCV), not a qoi or tga log's frames
            result, _ = self._ocr(viewable(frame))
        except Exception as err:  # the engine raises its own LoadImageError
            raise UnreadableFrame(f"frame is not a readable image ({type(err).__name__})") from None
        return [(str(text), float(score)) for _box, text, score in result or []]

    def _path(self, key: str) -> Path | None:
        return self.cache_dir / f"{key}.json" if self.cache_dir is not None else None

    def _load(self, key: str) -> Lines | None:
        path = self._path(key)
        if path is None or not path.is_file():
            return None
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
            if data.get("engine") != self.engine:  # another version may read differently
                return None
            return [(str(t), float(s)) for t, s in data["lines"]]
        except (OSError, ValueError, TypeError, KeyError, AttributeError):
            return None  # unreadable: read the frame again and rewrite it

    def _store(self, key: str, lines: Lines) -> None:
        path = self._path(key)
        if path is None:
            return
        path.parent.mkdir(parents=True, exist_ok=True)
        blob = json.dumps({"engine": self.engine, "sha256": key, "lines": lines})
        # Write then rename: a killed run never leaves half a file under the final name.
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{key}.", suffix=".tmp")
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as fh:
                fh.write(blob)
            os.replace(tmp, path)
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise
