"""The paper authors' UI-TARS run folders (``session_log.json`` + ``step_NNN.png``) into
trajectory logs, so their trajectories can be judged, labelled and calibrated.

Their agent (``agents/UI-TARS/agent_core.py``) writes one folder per session::

    <session>/step_000.png ...   the screen before each action
    <session>/session_log.json   {"task": ..., "steps": [{"step", "screenshot_path",
                                  "model_reply", "thought", "parsed_action",
                                  "status_after_action"}]}

``screenshot_path`` is the path the agent saved to, relative to *its* working directory
(``sessions/<session>/step_000.png``) or absolute; their evaluator resolves a relative
one against the session folder. We do that, and when it misses we take the file name in
the session folder if the path ends in ``<session>/<file>`` (the agent's own layout), so
moved folders import. Nothing outside the session folder is ever read.

Their logs have no frame after the last action, so an episode's final screenshot is the
last step's (``env_config.final_frame = "before_last_action"``) and ``success`` is null:
labels supply the truth. ``model_reply`` is parsed with the UI-TARS parser in screen
pixels (their agent hands the numbers to pyautogui as they are); the first action is
the step's action, as their agent executed only that one.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import re
import warnings
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from PIL import Image, UnidentifiedImageError

from cua_bench import __version__
from cua_bench.actions import CoordinateSpace, parse_uitars
from cua_bench.importers.apps import AppIndex
from cua_bench.importers.base import (
    PUBLISH_OPT_IN_KEY,
    ImportDataError,
    ImportIssue,
    clean_text,
)
from cua_bench.importers.dedup import dedup_key
from cua_bench.schema import SCHEMA_VERSION, Action, Episode, Step, Task

if TYPE_CHECKING:
    from cua_bench.rollout.manifest import RunManifest

SOURCE = "session-log"
ENV_ID = "session-log"
LOG_NAME = "session_log.json"
SESSION_LOG_VERSION = "1.0"
"""Written to ``Task.generator_version``; bump it when the same folders would give
different records (it is part of the run id)."""
FINAL_FRAME = "before_last_action"
FINISHED_STATUSES = ("FINISHED", "DONE")
MAX_IMAGE_BYTES = 50 * 2**20
MAX_IMAGE_SIDE = 8192
_HASH_CHARS = 12


class SessionLogError(ImportDataError):
    """A session folder that cannot be imported; the message names the file."""


@dataclass(frozen=True)
class LoggedStep:
    """One entry of ``steps``, its screenshot found and checked."""

    screenshot: Path
    model_reply: str | None
    thought: str | None
    status: str | None


@dataclass(frozen=True)
class Session:
    """One session folder, read and checked (screenshots not kept in memory)."""

    name: str
    folder: Path
    instruction: str
    agent: str | None
    steps: list[LoggedStep]
    digest: str
    """sha256 of the session_log.json bytes and every screenshot's bytes."""


@dataclass
class SessionImport:
    """What an import wrote, and the sessions it left out under ``skip_bad``."""

    out: Path
    run_id: str
    episodes: int
    steps: int
    outcomes: dict[str, int]
    skipped: list[ImportIssue] = field(default_factory=list)


# --------------------------------------------------------------------------- reading


def find_sessions(path: Path) -> list[Path]:
    """``path`` itself when it holds session_log.json, else its session subfolders."""
    path = Path(os.path.abspath(path))  # so '.' has a name (the session's), links kept
    if not path.exists():
        raise SessionLogError("not found; expected a session folder or a folder of them", file=path)
    if not path.is_dir():
        raise SessionLogError(
            "not a folder; expected a session folder or a folder of them", file=path
        )
    if (path / LOG_NAME).exists():
        return [path]
    folders = sorted(p for p in path.iterdir() if p.is_dir() and not p.name.startswith("."))
    if not folders:
        raise SessionLogError(f"no {LOG_NAME} and no session folders here", file=path)
    return folders


def read_session(folder: Path) -> Session:
    """Read and check one session folder; raises :class:`SessionLogError` naming the file."""
    log_path = folder / LOG_NAME
    if not log_path.is_file():
        raise SessionLogError(f"{LOG_NAME} not found in this session folder", file=log_path)
    if not log_path.resolve().is_relative_to(folder.resolve()):
        raise SessionLogError("a link to outside the session folder; refused", file=log_path)
    raw = log_path.read_bytes()
    try:
        data = json.loads(raw.decode("utf-8"))
    except UnicodeDecodeError as err:
        raise SessionLogError(f"not UTF-8 text: {err.reason}", file=log_path) from None
    except json.JSONDecodeError as err:
        raise SessionLogError(
            f"invalid JSON: {err.msg} (line {err.lineno}, column {err.colno})", file=log_path
        ) from None
    if not isinstance(data, dict):
        raise SessionLogError("expected a JSON object with 'task' and 'steps'", file=log_path)
    task = data.get("task")
    if not isinstance(task, str) or not clean_text(task):
        raise SessionLogError("'task' is missing or empty (no instruction)", file=log_path)
    entries = data.get("steps")
    if not isinstance(entries, list):
        raise SessionLogError("'steps' is missing or not a list", file=log_path)
    if not entries:
        raise SessionLogError("no steps: 'steps' is empty", file=log_path)
    digest = hashlib.sha256(raw)
    steps = []
    for i, entry in enumerate(entries):
        where = f"step {i}"
        if not isinstance(entry, dict):
            raise SessionLogError("expected a JSON object", file=log_path, where=where)
        shot = resolve_screenshot(folder, entry.get("screenshot_path"), log_path, where)
        try:
            digest.update(hashlib.sha256(read_png(shot)).digest())
        except SessionLogError as err:  # say which step, too
            raise SessionLogError(err.problem, file=err.file, where=where) from None
        steps.append(
            LoggedStep(
                screenshot=shot,
                model_reply=_text(entry, "model_reply", log_path, where),
                thought=_text(entry, "thought", log_path, where),
                status=_text(entry, "status_after_action", log_path, where),
            )
        )
    agent = next((data[k] for k in ("agent", "model") if isinstance(data.get(k), str)), None)
    return Session(
        name=folder.name,
        folder=folder,
        instruction=clean_text(task),
        agent=agent or None,
        steps=steps,
        digest=digest.hexdigest(),
    )


def _text(entry: dict[str, Any], key: str, file: Path, where: str) -> str | None:
    value = entry.get(key)
    if value is not None and not isinstance(value, str):
        raise SessionLogError(f"{key!r} must be a string or null", file=file, where=where)
    return value


_ABSOLUTE = re.compile(r"^(?:[\\/]|[A-Za-z]:)")


def resolve_screenshot(folder: Path, given: object, file: Path, where: str) -> Path:
    """The screenshot file ``given`` names, inside ``folder`` or refused."""
    if not isinstance(given, str) or not given.strip() or "\0" in given:
        raise SessionLogError(
            "'screenshot_path' is missing, empty or not a path", file=file, where=where
        )
    root = folder.resolve()
    parts = [p for p in re.split(r"[\\/]+", given.strip()) if p]  # Windows runs write '\'
    candidates = []
    if not _ABSOLUTE.match(given.strip()):
        candidates.append(folder.joinpath(*parts))
    if len(parts) >= 2 and parts[-2] == folder.name:  # the agent's sessions/<session>/<file>
        candidates.append(folder / parts[-1])
    for candidate in candidates:
        if candidate.exists():  # through any symlink: where it lands must be inside too
            if not candidate.resolve().is_relative_to(root):
                break
            if candidate.is_file():
                return candidate
    else:
        inside = [c for c in candidates if c.resolve().is_relative_to(root)]
        if inside:
            raise SessionLogError(
                f"screenshot {inside[-1]} not found (screenshot_path {given!r})",
                file=file,
                where=where,
            )
    raise SessionLogError(
        f"screenshot_path {given!r} is outside the session folder; refused",
        file=file,
        where=where,
    )


def read_png(path: Path) -> bytes:
    """PNG bytes of an image file: a PNG as it is, anything else re-encoded.

    Refused, naming the file: over MAX_IMAGE_BYTES, not an image PIL opens, a side over
    MAX_IMAGE_SIDE, or a decompression bomb (PIL's warning is an error here)."""
    return _load_image(path)[0]


def _load_image(path: Path) -> tuple[bytes, tuple[int, int]]:
    size = path.stat().st_size
    if size > MAX_IMAGE_BYTES:
        raise SessionLogError(
            f"image of {size} bytes is over the {MAX_IMAGE_BYTES} byte limit", file=path
        )
    data = path.read_bytes()
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error", Image.DecompressionBombWarning)
            with Image.open(io.BytesIO(data)) as img:
                width, height = img.size
                if max(width, height) > MAX_IMAGE_SIDE:
                    raise SessionLogError(
                        f"image of {width}x{height} is over the "
                        f"{MAX_IMAGE_SIDE}x{MAX_IMAGE_SIDE} limit",
                        file=path,
                    )
                img.load()  # decode now, so a truncated file fails here
                if img.format != "PNG":
                    buf = io.BytesIO()
                    alpha = "A" in img.mode or "transparency" in img.info
                    frame = img.convert("RGBA" if alpha else "RGB")
                    frame.save(buf, "PNG")
                    data = buf.getvalue()
    except SessionLogError:
        raise
    except (
        UnidentifiedImageError,
        Image.DecompressionBombWarning,
        Image.DecompressionBombError,
        OSError,
        SyntaxError,
        ValueError,
    ) as err:
        raise SessionLogError(f"not an image PIL can open: {err}", file=path) from None
    return data, (width, height)


# --------------------------------------------------------------------------- mapping


@dataclass(frozen=True)
class ImportOptions:
    """The options that, with the input, decide the records (and so the run id)."""

    os: str
    app: str | None = None
    split: str = "calibration"


def session_task(instruction: str, options: ImportOptions, apps: AppIndex) -> Task:
    """The Task of an instruction: ids from the OS, the app and a hash of its text."""
    if options.app:
        match = apps.match(options.app, os=options.os)
        app, app_name, category = match.app, match.app_name, match.category
    else:
        app, app_name, category = "unknown", "", "other"
    digest = hashlib.sha256(dedup_key(instruction).encode()).hexdigest()[:_HASH_CHARS]
    source_id = f"{options.os}.{app}.{digest}"
    return Task(
        task_id=f"{SOURCE}.{source_id}",
        logical_task_id=f"{SOURCE}.{app}.{digest}",  # one instruction on every OS
        os=options.os,
        app=app,
        app_name=app_name,
        category=category,
        instruction=instruction,
        source=SOURCE,
        source_id=source_id,
        split=options.split,
        generator_version=SESSION_LOG_VERSION,
        license="unknown",
        source_meta={"license_status": "not stated upstream", PUBLISH_OPT_IN_KEY: True},
    )


def make_manifest(options: ImportOptions, sessions: list[Session]) -> RunManifest:
    """The run's manifest: import options plus a digest of every session imported."""
    # imported here: cua_bench.importers loads at build time, the rollout stack need not
    from cua_bench.logs import LOG_FORMAT_VERSION
    from cua_bench.rollout.manifest import RunManifest

    inputs = hashlib.sha256()
    for s in sessions:
        inputs.update(f"{s.name}\0{s.digest}\n".encode())
    return RunManifest(
        env=SOURCE,
        env_id=ENV_ID,
        env_config={"final_frame": FINAL_FRAME},
        policy=SOURCE,
        policy_config={},
        max_steps=max(len(s.steps) for s in sessions),
        seed=0,
        toolkit_version=__version__,
        schema_version=SCHEMA_VERSION,
        log_format=LOG_FORMAT_VERSION,
        extra={
            "importer": SOURCE,
            "importer_version": SESSION_LOG_VERSION,
            "os": options.os,
            "app": options.app,
            "split": options.split,
            "sessions": len(sessions),
            "input_sha256": inputs.hexdigest(),
        },
    )


def session_records(
    session: Session, task: Task, *, episode_id: str, run_id: str
) -> tuple[Episode, list[Step]]:
    """One session as an Episode and its Steps."""
    steps = []
    shot = b""
    for index, logged in enumerate(session.steps):
        shot, (width, height) = _load_image(logged.screenshot)
        reply = logged.model_reply
        if reply is None:
            action, thought, error = Action(kind="noop"), None, "no model_reply in the log"
        else:
            parsed = parse_uitars(reply, CoordinateSpace.screen(width, height))
            action, thought, error = parsed.actions[0], parsed.thought, parsed.error
        steps.append(
            Step(
                episode_id=episode_id,
                index=index,
                screenshot=shot,
                action=action,
                raw_output=reply,
                thought=logged.thought or thought,  # their extract_thought gives "" for none
                parse_error=error,
            )
        )
    status = (session.steps[-1].status or "").strip().upper()
    episode = Episode(
        episode_id=episode_id,
        run_id=run_id,
        task=task,
        env_id=ENV_ID,
        env_config={"final_frame": FINAL_FRAME, "source_dir": session.name},
        policy_id=session.agent or SOURCE,
        seed=0,
        num_steps=len(steps),
        final_screenshot=shot,  # no frame after the last action exists
        outcome="finished" if status in FINISHED_STATUSES else "truncated",
        success=None,
    )
    return episode, steps


# --------------------------------------------------------------------------- import


def import_session_logs(
    path: str | Path,
    out: str | Path,
    options: ImportOptions,
    *,
    skip_bad: bool = False,
    overwrite: bool = False,
    apps: AppIndex | None = None,
) -> SessionImport:
    """Convert the session folder(s) at ``path`` into a log directory ``out``.

    Every session is read and checked before anything is written; the log is written
    into a temporary directory beside ``out`` and renamed when complete. A bad session
    stops the import unless ``skip_bad`` (then it is left out and listed)."""
    from cua_bench.io import atomic_directory
    from cua_bench.logs import LogWriter
    from cua_bench.rollout.manifest import write_manifest

    path, out = Path(path), Path(out)
    if out.exists() and not overwrite:
        raise SessionLogError("already exists; pass --overwrite to replace it", file=out)
    apps = apps or AppIndex.load()
    sessions: list[Session] = []
    skipped: list[ImportIssue] = []
    for folder in find_sessions(path):
        try:
            sessions.append(read_session(folder))
        except SessionLogError as err:
            if not skip_bad:
                raise
            skipped.append(
                ImportIssue(SOURCE, err.file or str(folder), err.where, "bad_session", err.problem)
            )
    if not sessions:
        raise SessionLogError(f"no session could be imported ({len(skipped)} bad)", file=path)
    manifest = make_manifest(options, sessions)
    seen: Counter[str] = Counter()
    outcomes: Counter[str] = Counter()
    steps = 0
    with atomic_directory(out, overwrite=overwrite) as tmp:
        write_manifest(tmp, manifest)
        with LogWriter(tmp) as writer:
            for session in sessions:
                task = session_task(session.instruction, options, apps)
                episode_id = manifest.episode_id(task.task_id, seen[task.task_id])
                seen[task.task_id] += 1
                episode, records = session_records(
                    session, task, episode_id=episode_id, run_id=manifest.run_id
                )
                writer.write_episode(episode, records)
                outcomes[episode.outcome] += 1
                steps += len(records)
    return SessionImport(
        out=out,
        run_id=manifest.run_id,
        episodes=len(sessions),
        steps=steps,
        outcomes=dict(sorted(outcomes.items())),
        skipped=skipped,
    )
